// SPDX-License-Identifier: GPL-3.0-or-later
// Text from the user (an argument, a jobs-file string, a file's bytes, a
// name read from a store) as it may appear inside a one-line message.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

namespace fpo::gen {

// The length of the well-formed UTF-8 sequence starting at text[i] (shortest
// form, no surrogate, at most U+10FFFF), or 0 if none starts there.
inline std::size_t utf8_sequence_length(std::string_view text, std::size_t i) {
  const auto c = static_cast<unsigned char>(text[i]);
  const std::size_t length = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xe ? 3 : (c >> 3) == 0x1e ? 4 : 0;
  if (length == 0 || i + length > text.size()) return 0;
  std::uint32_t code = length == 1 ? c : c & (0x7fu >> length);
  for (std::size_t j = 1; j < length; ++j) {
    const auto next = static_cast<unsigned char>(text[i + j]);
    if ((next >> 6) != 0x2) return 0;
    code = (code << 6) | (next & 0x3fu);
  }
  constexpr std::uint32_t kShortest[] = {0, 0, 0x80, 0x800, 0x10000};
  if (code < kShortest[length] || code > 0x10ffff || (code >= 0xd800 && code <= 0xdfff)) return 0;
  return length;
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
