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

}  // namespace fpo::internal
