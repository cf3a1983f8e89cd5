// SPDX-License-Identifier: GPL-3.0-or-later
// A strict reader for the JSON subset the jobs file needs: objects, arrays,
// strings (with the standard escapes), numbers, true, false and null.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace fpo::gen {

struct JsonValue {
  enum class Type { Null, Bool, Number, String, Array, Object };
  Type type = Type::Null;
  bool boolean = false;
  std::string text;                                        // a string's value, or a number's literal as written
  std::vector<JsonValue> items;                            // arrays
  std::vector<std::pair<std::string, JsonValue>> members;  // objects, in file order
};

// Throws std::invalid_argument("line L: reason") on anything but one valid
// JSON value (surrounded by whitespace only); duplicate keys are an error.
JsonValue parse_json(std::string_view text);

const char* json_type_name(JsonValue::Type type);

}  // namespace fpo::gen
