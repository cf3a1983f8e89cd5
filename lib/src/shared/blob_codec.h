// SPDX-License-Identifier: MIT
// The store's BLOB layouts (data-schema/README.md), written by the generator
// and read by both it and the runtime: one codec, so the two can never
// disagree on a byte or on what a damaged BLOB is. Bytes are assembled
// explicitly, so the host byte order does not matter; a store is input, so
// every decoded value is checked. Header-only: the runtime hides its symbols.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace fpo::detail {

inline void store_u64_le(std::uint64_t v, unsigned char* p) noexcept {
  for (int b = 0; b < 8; ++b) p[b] = static_cast<unsigned char>(v >> (8 * b));
}

inline std::uint64_t load_u64_le(const unsigned char* p) noexcept {
  std::uint64_t v = 0;
  for (int b = 7; b >= 0; --b) v = (v << 8) | p[b];
  return v;
}

inline void store_u32_le(std::uint32_t v, unsigned char* p) noexcept {
  for (int b = 0; b < 4; ++b) p[b] = static_cast<unsigned char>(v >> (8 * b));
}

inline std::uint32_t load_u32_le(const unsigned char* p) noexcept {
  return std::uint32_t{p[0]} | std::uint32_t{p[1]} << 8 | std::uint32_t{p[2]} << 16 | std::uint32_t{p[3]} << 24;
}

// A coordinate as text that round-trips ("1.5", "nan").
inline std::string exact_text(double c) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", c);
  return buf;
}

// The BLOB lengths the format prescribes for n points.
constexpr std::uint64_t points_blob_bytes(std::uint32_t n) noexcept { return 16 * std::uint64_t{n}; }
constexpr std::uint64_t permutation_blob_bytes(std::uint32_t n) noexcept { return 4 * std::uint64_t{n}; }

inline std::string blob_length_error(const char* what, std::size_t bytes, std::uint64_t expected) {
  return std::string(what) + " BLOB has " + std::to_string(bytes) + " bytes, expected " + std::to_string(expected);
}

// `count` coordinates (x0, y0, x1, ...) as 8 * count bytes of little-endian
// binary64: the points BLOB of count / 2 points.
inline std::string encode_points(const double* coordinates, std::size_t count) {
  std::string blob(8 * count, '\0');
  auto* out = reinterpret_cast<unsigned char*>(blob.data());
  for (std::size_t i = 0; i < count; ++i) {
    std::uint64_t bits;
    std::memcpy(&bits, &coordinates[i], sizeof bits);
    store_u64_le(bits, out + 8 * i);
  }
  return blob;
}

// Decodes the points BLOB of n points: put(i, c) receives coordinate i
// (point i / 2, x for even i) once it is known to lie in [0,1). Returns ""
// or why the BLOB breaks the format (then `put` may have seen a prefix; a
// BLOB of the wrong length is refused before any).
template <class Put>
std::string decode_points(const unsigned char* blob, std::size_t bytes, std::uint32_t n, Put&& put) {
  if (bytes != points_blob_bytes(n)) return blob_length_error("points", bytes, points_blob_bytes(n));
  const std::size_t count = 2 * std::size_t{n};
  for (std::size_t i = 0; i < count; ++i) {
    const std::uint64_t bits = load_u64_le(blob + 8 * i);
    double c;
    std::memcpy(&c, &bits, sizeof c);
    if (!(c >= 0.0 && c < 1.0))  // also rejects NaN
      return "coordinate " + std::to_string(i) + " (point " + std::to_string(i / 2) + ") is " + exact_text(c) +
             (std::isfinite(c) ? ", outside [0,1)" : ", not a finite number");
    put(i, c);
  }
  return "";
}

// n point indices as 4 * n bytes of little-endian uint32.
inline std::string encode_permutation(const std::uint32_t* indices, std::size_t n) {
  std::string blob(4 * n, '\0');
  auto* out = reinterpret_cast<unsigned char*>(blob.data());
  for (std::size_t i = 0; i < n; ++i) store_u32_le(indices[i], out + 4 * i);
  return blob;
}

// Decodes a permutation BLOB of 0..n-1 into `out` (resized to n). Returns ""
// or why the BLOB breaks the format.
inline std::string decode_permutation(const unsigned char* blob, std::size_t bytes, std::uint32_t n,
                                      std::vector<std::uint32_t>& out) {
  if (bytes != permutation_blob_bytes(n)) return blob_length_error("permutation", bytes, permutation_blob_bytes(n));
  out.resize(n);
  std::vector<bool> seen(n, false);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t v = load_u32_le(blob + 4 * i);
    if (v >= n)
      return "permutation entry " + std::to_string(i) + " is " + std::to_string(v) +
             ", not below n = " + std::to_string(n);
    if (seen[v]) return "permutation lists point " + std::to_string(v) + " twice (entry " + std::to_string(i) + ")";
    seen[v] = true;
    out[i] = v;
  }
  return "";
}

}  // namespace fpo::detail
