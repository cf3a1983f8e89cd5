// SPDX-License-Identifier: MIT
// The documented per-pixel hash and offsets (formulas in fpo.h). Integer
// arithmetic modulo 2^64 only, so every platform gets the same bits.
#include "fpo/fpo.h"

namespace {

constexpr uint64_t kGolden = 0x9e3779b97f4a7c15ULL;

// The SplitMix64 finalizer: a bijection that mixes every input bit.
inline uint64_t mix(uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

inline double unit(uint64_t bits) { return static_cast<double>(bits >> 11) * 0x1p-53; }

}  // namespace

extern "C" uint64_t fpo_hash(uint32_t px, uint32_t py, uint32_t dim, uint64_t seed) {
  // Each word is mixed in before the next; the golden-ratio increments keep
  // all-zero inputs away from mix's fixed point 0.
  uint64_t h = mix(seed + kGolden);
  h = mix(h ^ ((uint64_t{py} << 32 | px) + 2 * kGolden));
  return mix(h ^ (dim + 3 * kGolden));
}

extern "C" int fpo_pixel_offset(uint32_t px, uint32_t py, uint32_t dim, uint64_t seed, double* out_u, double* out_v) {
  if (out_u != nullptr) *out_u = 0.0;
  if (out_v != nullptr) *out_v = 0.0;
  if (out_u == nullptr || out_v == nullptr) return FPO_INVALID_ARGUMENT;
  const uint64_t h = fpo_hash(px, py, dim, seed);
  *out_u = unit(mix(h ^ (4 * kGolden)));
  *out_v = unit(mix(h ^ (4 * kGolden + 1)));
  return FPO_OK;
}
