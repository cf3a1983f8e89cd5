// SPDX-License-Identifier: GPL-3.0-or-later
// A keyed permutation of the sample indices 0 .. n-1, one element at a time:
// the reference samplers of the render benchmark shuffle the order of their
// samples per (pixel, dimension) with it, so that pairing dimension d's sample
// i with dimension d''s sample i pairs independent strata.
//
// Construction (our own): w = the bits of n - 1 (at least 1), M = 2^w - 1.
// A round on w-bit words is x ^= k & M; x = (x * (k' | 1)) & M;
// x ^= x >> ceil(w/2), each step a bijection of [0, 2^w); four rounds with
// keys from SplitMix64 of `key` make a bijection of [0, 2^w) in which every
// bit depends on every bit. Cycle walking (apply it again while the value is
// >= n) restricts it to a bijection of [0, n); since n > 2^(w-1) the
// expected number of rounds is below 2. O(1) expected, no table.
#pragma once

#include <cstdint>

namespace fpo::gen::analysis {

inline std::uint64_t splitmix_finalize(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

// Element `index` (< n) of the permutation of [0, n) named by `key`; n >= 1.
inline std::uint32_t permute_index(std::uint32_t index, std::uint32_t n, std::uint64_t key) {
  if (n <= 1) return 0;
  int w = 0;
  while ((std::uint64_t{1} << w) < n) ++w;
  const std::uint32_t mask = static_cast<std::uint32_t>((std::uint64_t{1} << w) - 1);
  const int shift = (w + 1) / 2;
  std::uint32_t keys[8];
  std::uint64_t k = key;
  for (std::uint32_t& part : keys) part = static_cast<std::uint32_t>(k = splitmix_finalize(k + 0x9e3779b97f4a7c15ull));
  std::uint32_t x = index;
  do {
    for (int r = 0; r < 4; ++r) {
      x ^= keys[2 * r] & mask;
      x = (x * (keys[2 * r + 1] | 1u)) & mask;
      x ^= x >> shift;
    }
  } while (x >= n);
  return x;
}

}  // namespace fpo::gen::analysis
