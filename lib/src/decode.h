// SPDX-License-Identifier: MIT
// Checking and decoding the store's BLOBs (layouts: data-schema/README.md).
#ifndef FPO_SRC_DECODE_H
#define FPO_SRC_DECODE_H

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace fpo::internal {

// n points as 2n little-endian float64, each in [0,1). Fills `points` and
// `points_f32`; returns "" or why the BLOB breaks the format.
std::string decode_points(const unsigned char* blob, size_t bytes, uint32_t n, std::vector<double>& points,
                          std::vector<float>& points_f32);

// n little-endian uint32 forming a permutation of 0..n-1. Fills `perm`;
// returns "" or why the BLOB breaks the format.
std::string decode_permutation(const unsigned char* blob, size_t bytes, uint32_t n, std::vector<uint32_t>& perm);

// A stored name (a set's, partition's or order's method): "" when it is
// text the API can hand out as a C string, else why not (NULL, empty, a NUL
// byte inside, not UTF-8). `text` and `bytes` as sqlite3_column_text/_bytes give them.
std::string name_error(const unsigned char* text, size_t bytes);

}  // namespace fpo::internal

#endif  // FPO_SRC_DECODE_H
