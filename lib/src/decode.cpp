// SPDX-License-Identifier: MIT
// BLOB decoding through the codec the generator writes with
// (shared/blob_codec.h), and the rule for stored names it merges by
// (shared/utf8.h).
#include "decode.h"

#include "internal.h"
#include "shared/blob_codec.h"
#include "shared/utf8.h"

namespace fpo::internal {

std::string decode_points(const unsigned char* blob, size_t bytes, uint32_t n, std::vector<double>& points,
                          std::vector<float>& points_f32) {
  if (bytes == fpo::detail::points_blob_bytes(n)) {  // else refused before any allocation
    points.resize(2 * size_t{n});
    points_f32.resize(2 * size_t{n});
  }
  return fpo::detail::decode_points(blob, bytes, n, [&](size_t i, double c) {
    points[i] = c;
    points_f32[i] = to_f32_below_one(c);
  });
}

std::string decode_permutation(const unsigned char* blob, size_t bytes, uint32_t n, std::vector<uint32_t>& perm) {
  return fpo::detail::decode_permutation(blob, bytes, n, perm);
}

std::string name_error(const unsigned char* text, size_t bytes) { return fpo::detail::stored_name_error(text, bytes); }

}  // namespace fpo::internal
