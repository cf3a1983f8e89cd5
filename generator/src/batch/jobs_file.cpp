// SPDX-License-Identifier: GPL-3.0-or-later
#include "batch/jobs_file.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "util/json_reader.h"
#include "util/printable.h"

namespace fpo::gen {

namespace {

// No option value holds a control byte; refused here, quoted escaped, so a
// NUL or a newline from the file never reaches a message raw (or cut short).
const std::string& plain_text(const std::string& key, const std::string& text) {
  for (const unsigned char c : text)
    if (c < 0x20 || c == 0x7f)
      throw UsageError("\"" + printable(key) + "\" holds a control character: '" + printable(text) + "'");
  return text;
}

// A value as the command line would spell it: arrays become comma lists.
std::string option_text(const std::string& key, const JsonValue& value) {
  switch (value.type) {
    case JsonValue::Type::String:
    case JsonValue::Type::Number:
      return plain_text(key, value.text);
    case JsonValue::Type::Array: {
      if (value.items.empty()) throw UsageError("\"" + printable(key) + "\" is an empty array");
      std::string list;
      for (const JsonValue& item : value.items) {
        if (item.type != JsonValue::Type::Number && item.type != JsonValue::Type::String)
          throw UsageError("\"" + printable(key) + "\" holds " + json_type_name(item.type) +
                           "; use numbers or strings");
        list += (list.empty() ? "" : ",") + plain_text(key, item.text);
      }
      return list;
    }
    default:
      throw UsageError("\"" + printable(key) + "\" is " + json_type_name(value.type) +
                       "; use a string, number or array");
  }
}

// `note_where` prefixes the note of an old key ("partitions").
JobGroup parse_group(const JsonValue& object, const std::string& note_where) {
  if (object.type != JsonValue::Type::Object)
    throw UsageError(std::string("is ") + json_type_name(object.type) + ", not an object");
  std::vector<std::string> keys;
  for (const auto& member : object.members) keys.push_back(member.first);
  keys = with_new_names(keys, job_group_renamed_options(), note_where, NameStyle::Key);
  // The same option map the command line produces, so the same checks apply.
  std::vector<std::string> args;
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const std::string& key = keys[i];
    const JsonValue& value = object.members[i].second;
    const OptionSpec* spec = nullptr;
    for (const OptionSpec& s : job_group_option_specs())
      if (s.name == key) spec = &s;
    if (!spec) throw UsageError("unknown key \"" + printable(key) + "\"");
    if (!spec->takes_value) {
      // A command-line flag (--progressive) is a JSON boolean: true sets it, false leaves it out.
      if (value.type != JsonValue::Type::Bool)
        throw UsageError("\"" + key + "\" is " + json_type_name(value.type) + "; use true or false");
      if (value.boolean) args.push_back("--" + key);
      continue;
    }
    args.push_back("--" + key + "=" + option_text(key, value));
  }
  return parse_job_group(Options(args, job_group_option_specs()));
}

}  // namespace

std::vector<JobGroup> parse_jobs_text(const std::string& text, const std::string& path) {
  const std::string where = "jobs file '" + printable(path) + "': ";
  JsonValue root;
  try {
    root = parse_json(text);
  } catch (const std::invalid_argument& e) {
    throw UsageError(where + e.what());
  }
  if (root.type != JsonValue::Type::Object) throw UsageError(where + "the top level must be an object with \"groups\"");
  const JsonValue* groups = nullptr;
  for (const auto& [key, value] : root.members) {
    if (key == "groups")
      groups = &value;
    else
      throw UsageError(where + "unknown top-level key \"" + printable(key) + "\"");
  }
  if (!groups || groups->type != JsonValue::Type::Array || groups->items.empty())
    throw UsageError(where + "\"groups\" must be a non-empty array");
  std::vector<JobGroup> result;
  for (std::size_t i = 0; i < groups->items.size(); ++i) {
    const std::string group = "group " + std::to_string(i + 1);
    try {
      result.push_back(parse_group(groups->items[i], "fpo generate: " + where + group));
    } catch (const UsageError& e) {
      throw UsageError(where + group + ": " + e.what());
    }
  }
  return result;
}

std::vector<JobGroup> read_jobs_file(const std::string& path) {
  const std::string where = "jobs file '" + printable(path) + "': ";
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) throw UsageError(where + "cannot be read (" + std::strerror(errno) + ")");
  if (S_ISDIR(info.st_mode)) throw UsageError(where + "is a directory, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw UsageError(where + "cannot be read (" + std::strerror(errno) + ")");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw UsageError(where + "cannot be read");
  return parse_jobs_text(text.str(), path);
}

}  // namespace fpo::gen
