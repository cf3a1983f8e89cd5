// SPDX-License-Identifier: MIT
// sample.h's 2D and 1D samples for many lanes at once, stage by stage.
//
// fpo/sample.h computes one sample per call: a chain of dependent integer
// multiplies and a cycle walk, about 25 M samples/s. Here the same formulas
// run over blocks of lanes, one stage per loop (keys, the permutation's
// rounds, the rotation, set and shifts, the gather), so that the compiler
// vectorizes every stage but the gather. The results
// are the header's bit for bit (tests/python/test_sampler.py compares them
// with fpo_sample_2d()/fpo_sample_1d() and with the library's fpo_sampler).
#pragma once

#include <cstddef>
#include <cstdint>

#include "fpo/sample.h"

namespace fpotiles {

// Lane i of an input of length N or 1 (stride 0).
struct Lanes {
  const uint32_t* data;
  size_t stride;
  uint32_t operator[](size_t i) const { return data[i * stride]; }
};

#if defined(__GNUC__) && defined(__x86_64__) && !defined(__clang__)
#define FPOTILES_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define FPOTILES_CLONES
#endif

// dims == 2: out holds 2N floats (x, y per lane); dims == 1: N floats.
// Returns the first lane whose index is >= spp (nothing written from that
// block on), or N when every lane is a sample.
template <int dims>
FPOTILES_CLONES size_t sample_lanes(const float* __restrict table, fpo_sample_entry e, uint32_t seed, size_t n,
                                    Lanes px, Lanes py, Lanes index, Lanes dim, float* __restrict out) {
  constexpr size_t B = 512;
  uint32_t X[B], Y[B], J[B], D[B], H[B], I[B], A[B];
  float U[B], V[B];
  const uint32_t l = e.spp;
  uint32_t m = l - 1u;
  m |= m >> 1;
  m |= m >> 2;
  m |= m >> 4;
  m |= m >> 8;
  m |= m >> 16;
  const uint32_t seed_key = fpo_sample_mix(seed + FPO_SAMPLE_GOLDEN);
  for (size_t b = 0; b < n; b += B) {
    const size_t c = n - b < B ? n - b : B;
    // Strided (broadcast) inputs into contiguous block arrays, so every
    // later stage is a plain loop over k.
    for (size_t k = 0; k < c; ++k) {
      X[k] = px[b + k];
      Y[k] = py[b + k];
      J[k] = index[b + k];
      D[k] = dim[b + k];
    }
    for (size_t k = 0; k < c; ++k)
      if (J[k] >= l) return b + k;
    for (size_t k = 0; k < c; ++k) {  // H = dim_key(pixel_key(px, py, seed), dim)
      uint32_t h = fpo_sample_mix(seed_key ^ (X[k] + 2u * FPO_SAMPLE_GOLDEN));
      h = fpo_sample_mix(h ^ (Y[k] + 3u * FPO_SAMPLE_GOLDEN));
      H[k] = fpo_sample_mix(h ^ (D[k] + 4u * FPO_SAMPLE_GOLDEN));
    }
    for (size_t k = 0; k < c; ++k) I[k] = fpo_sample_permute_round(J[k], H[k], m);
    if (l != m + 1u) {  // cycle walking: two vectorized rounds on every lane, then the rare rest
      for (int round = 0; round < 2; ++round)
        for (size_t k = 0; k < c; ++k) I[k] = I[k] >= l ? fpo_sample_permute_round(I[k], H[k], m) : I[k];
      for (size_t k = 0; k < c; ++k)
        while (I[k] >= l) I[k] = fpo_sample_permute_round(I[k], H[k], m);
    }
    for (size_t k = 0; k < c; ++k) {  // the rotation by ((p >> 16) l) >> 16, then a = mix(H ^ salt_u)
      const uint32_t i = I[k] + (((H[k] >> 16) * l) >> 16);
      I[k] = i >= l ? i - l : i;
      A[k] = fpo_sample_mix(H[k] ^ FPO_SAMPLE_SALT_U);
      U[k] = static_cast<float>(A[k] >> 8) * (1.0f / 16777216.0f);
    }
    if constexpr (dims == 1) {
      for (size_t k = 0; k < c; ++k) {
        const float x = (static_cast<float>(I[k]) + U[k]) * e.inv_spp;
        out[b + k] = x < FPO_SAMPLE_BELOW_ONE ? x : FPO_SAMPLE_BELOW_ONE;
      }
    } else {
      for (size_t k = 0; k < c; ++k) {  // b = mix(H ^ salt_v); the set from 8 bits of a and of b
        const uint32_t b2 = fpo_sample_mix(H[k] ^ FPO_SAMPLE_SALT_V);
        const uint32_t s = ((((A[k] & 0xffu) << 8) | (b2 & 0xffu)) * e.sets) >> 16;
        V[k] = static_cast<float>(b2 >> 8) * (1.0f / 16777216.0f);
        A[k] = e.offset + 2u * (s * e.n + I[k]);  // A now: the point's word
      }
      if ((e.flags & FPO_SAMPLE_FLAG_STRATA) == 0) {
        for (size_t k = 0; k < c; ++k) {
          out[2 * (b + k)] = fpo_sample_wrap(table[A[k]] + U[k]);
          out[2 * (b + k) + 1] = fpo_sample_wrap(table[A[k] + 1] + V[k]);
        }
      } else {  // strata entries: the stratum-keeping shift where the dimension asks for it
        for (size_t k = 0; k < c; ++k) {
          if (fpo_sample_uses_strata(e, D[k])) {
            const uint32_t wu = fpo_sample_mix(H[k] ^ FPO_SAMPLE_SALT_U), wv = fpo_sample_mix(H[k] ^ FPO_SAMPLE_SALT_V);
            out[2 * (b + k)] = fpo_sample_strata_shift(table + e.bounds, e, table[A[k]], wu);
            out[2 * (b + k) + 1] = fpo_sample_strata_shift(table + e.bounds, e, table[A[k] + 1], wv);
          } else {
            out[2 * (b + k)] = fpo_sample_wrap(table[A[k]] + U[k]);
            out[2 * (b + k) + 1] = fpo_sample_wrap(table[A[k] + 1] + V[k]);
          }
        }
      }
    }
  }
  return n;
}

}  // namespace fpotiles
