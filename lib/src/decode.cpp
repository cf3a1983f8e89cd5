// SPDX-License-Identifier: MIT
// BLOB decoding. Bytes are assembled explicitly, so the host byte order does
// not matter, and every value is checked: a store is input, not trusted.
#include "decode.h"

#include <cstdio>
#include <cstring>

#include "internal.h"

namespace fpo::internal {

namespace {

// A coordinate as text that round-trips ("1.5", "nan").
std::string exact(double c) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", c);
  return buf;
}

std::string length_error(const char* what, size_t bytes, uint64_t expected) {
  return std::string(what) + " BLOB has " + std::to_string(bytes) + " bytes, expected " + std::to_string(expected);
}

}  // namespace

std::string decode_points(const unsigned char* blob, size_t bytes, uint32_t n, std::vector<double>& points,
                          std::vector<float>& points_f32) {
  const uint64_t expected = 16 * uint64_t{n};
  if (bytes != expected) return length_error("points", bytes, expected);
  const size_t count = 2 * size_t{n};
  points.resize(count);
  points_f32.resize(count);
  for (size_t i = 0; i < count; ++i) {
    uint64_t bits = 0;
    for (int b = 7; b >= 0; --b) bits = (bits << 8) | blob[8 * i + static_cast<size_t>(b)];
    double c;
    std::memcpy(&c, &bits, sizeof c);
    if (!(c >= 0.0 && c < 1.0))  // also rejects NaN
      return "coordinate " + std::to_string(i) + " (point " + std::to_string(i / 2) + ") is " + exact(c) +
             ", outside [0,1)";
    points[i] = c;
    points_f32[i] = to_f32_below_one(c);
  }
  return "";
}

std::string decode_permutation(const unsigned char* blob, size_t bytes, uint32_t n, std::vector<uint32_t>& perm) {
  const uint64_t expected = 4 * uint64_t{n};
  if (bytes != expected) return length_error("permutation", bytes, expected);
  perm.resize(n);
  std::vector<bool> seen(n, false);
  for (size_t i = 0; i < n; ++i) {
    const unsigned char* p = blob + 4 * i;
    const uint32_t v = uint32_t{p[0]} | uint32_t{p[1]} << 8 | uint32_t{p[2]} << 16 | uint32_t{p[3]} << 24;
    if (v >= n)
      return "permutation entry " + std::to_string(i) + " is " + std::to_string(v) +
             ", not below n = " + std::to_string(n);
    if (seen[v]) return "permutation lists point " + std::to_string(v) + " twice (entry " + std::to_string(i) + ")";
    seen[v] = true;
    perm[i] = v;
  }
  return "";
}

namespace {

// Whether bytes [at, at + count) continue a UTF-8 sequence (10xxxxxx each).
bool continuation(const unsigned char* s, size_t at, size_t count, size_t bytes) {
  if (at + count > bytes) return false;
  for (size_t i = at; i < at + count; ++i)
    if ((s[i] & 0xc0) != 0x80) return false;
  return true;
}

// Well-formed UTF-8 (RFC 3629): no overlong forms, no surrogates, at most
// U+10FFFF, which is what strict decoders (Python's among them) accept.
bool valid_utf8(const unsigned char* s, size_t bytes) {
  for (size_t i = 0; i < bytes;) {
    const unsigned char c = s[i];
    size_t more = 0;
    uint32_t cp = 0, least = 0;
    if (c < 0x80) {
      ++i;
      continue;
    } else if ((c & 0xe0) == 0xc0) {
      more = 1, cp = c & 0x1fu, least = 0x80;
    } else if ((c & 0xf0) == 0xe0) {
      more = 2, cp = c & 0x0fu, least = 0x800;
    } else if ((c & 0xf8) == 0xf0) {
      more = 3, cp = c & 0x07u, least = 0x10000;
    } else {
      return false;
    }
    if (!continuation(s, i + 1, more, bytes)) return false;
    for (size_t j = 1; j <= more; ++j) cp = (cp << 6) | (s[i + j] & 0x3fu);
    if (cp < least || cp > 0x10ffff || (cp >= 0xd800 && cp <= 0xdfff)) return false;
    i += more + 1;
  }
  return true;
}

}  // namespace

std::string name_error(const unsigned char* text, size_t bytes) {
  if (text == nullptr) return "is NULL";
  if (bytes == 0) return "is empty";
  if (std::memchr(text, 0, bytes) != nullptr) return "holds a NUL byte";
  if (!valid_utf8(text, bytes)) return "is not UTF-8";
  return "";
}

}  // namespace fpo::internal
