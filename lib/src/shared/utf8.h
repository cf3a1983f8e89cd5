// SPDX-License-Identifier: MIT
// Well-formed UTF-8 (RFC 3629: shortest forms, no surrogates, at most
// U+10FFFF, what strict decoders such as Python's accept) and the rule for a
// stored name (a set's, partition's or order's method), which the runtime
// applies before it hands a name out and the generator before it merges one.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

namespace fpo::detail {

// The length of the well-formed UTF-8 sequence starting at s[i] (i < bytes),
// or 0 if none starts there.
inline std::size_t utf8_sequence_length(const unsigned char* s, std::size_t bytes, std::size_t i) noexcept {
  const unsigned char c = s[i];
  const std::size_t length = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xe ? 3 : (c >> 3) == 0x1e ? 4 : 0;
  if (length == 0 || i + length > bytes) return 0;
  std::uint32_t code = length == 1 ? c : c & (0x7fu >> length);
  for (std::size_t j = 1; j < length; ++j) {
    const unsigned char next = s[i + j];
    if ((next >> 6) != 0x2) return 0;
    code = (code << 6) | (next & 0x3fu);
  }
  constexpr std::uint32_t kShortest[] = {0, 0, 0x80, 0x800, 0x10000};
  if (code < kShortest[length] || code > 0x10ffff || (code >= 0xd800 && code <= 0xdfff)) return 0;
  return length;
}

inline bool valid_utf8(const unsigned char* s, std::size_t bytes) noexcept {
  for (std::size_t i = 0; i < bytes;) {
    const std::size_t length = utf8_sequence_length(s, bytes, i);
    if (length == 0) return false;
    i += length;
  }
  return true;
}

// A stored name: "" when it is text every reader can take as a C string,
// else why not ("is NULL", "is empty", "holds a NUL byte", "is not UTF-8").
// `text` and `bytes` as sqlite3_column_text/_bytes give them.
inline std::string stored_name_error(const unsigned char* text, std::size_t bytes) {
  if (text == nullptr) return "is NULL";
  if (bytes == 0) return "is empty";
  if (std::memchr(text, 0, bytes) != nullptr) return "holds a NUL byte";
  if (!valid_utf8(text, bytes)) return "is not UTF-8";
  return "";
}

}  // namespace fpo::detail
