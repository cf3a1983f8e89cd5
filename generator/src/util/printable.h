// SPDX-License-Identifier: GPL-3.0-or-later
// Text from the user (an argument, a jobs-file string, a file's bytes, a
// name read from a store) as it may appear inside a one-line message.
#pragma once

#include <cstddef>
#include <cstdio>
#include <string>
#include <string_view>

#include "utf8.h"

namespace fpo::gen {

// The length of the well-formed UTF-8 sequence starting at text[i] (shortest
// form, no surrogate, at most U+10FFFF), or 0 if none starts there: the
// runtime's UTF-8 (utf8.h).
inline std::size_t utf8_sequence_length(std::string_view text, std::size_t i) {
  return fpo::detail::utf8_sequence_length(reinterpret_cast<const unsigned char*>(text.data()), text.size(), i);
}

// `text` with every control byte (NUL, newline, escape, DEL, ...) and every
// byte outside well-formed UTF-8 written as \xNN, so a message quoting it
// stays one line of text and cannot move the cursor or end early in a
// terminal or a log.
inline std::string printable(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    const std::size_t length = utf8_sequence_length(text, i);
    if (c < 0x20 || c == 0x7f || length == 0) {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\x%02x", c);
      out += escaped;
      ++i;
    } else {
      out.append(text.substr(i, length));
      i += length;
    }
  }
  return out;
}

}  // namespace fpo::gen
