// SPDX-License-Identifier: GPL-3.0-or-later
// Owen-scrambled 2D Sobol points by Burley's hash-based nested uniform
// scrambling (B. Burley, "Practical Hash-based Owen Scrambling", JCGT 9(4),
// 2020), a reference sampler for the stratified FPO sets.
//
// Header-only and free of dependencies (no CGAL, no SQLite), so a renderer or
// the runtime sampler can include it as it is.
//
// The construction:
//   - Sobol dimension 0 is the van der Corput sequence: the bits of the index
//     reversed. Dimension 1 is the Sobol dimension of the primitive polynomial
//     x + 1: direction numbers V_0 = 2^31, V_(b+1) = V_b ^ (V_b >> 1) (bit
//     31 - r of V_b is C(b, r) mod 2), XORed over the set bits of the index.
//     The two together are a (0,2)-sequence in base 2: every aligned block of
//     2^m consecutive indices is a (0,m,2)-net.
//   - nested_uniform_scramble: Laine and Karras's permutation (x += seed, then
//     x ^= x * c for four even constants, Burley's constants) changes each bit
//     depending only on the bits below it; applied between two bit reversals
//     each bit of a binary fraction is flipped depending only on the digits
//     above it, which is an Owen (nested uniform) scramble. It is a bijection
//     on every elementary interval, so it keeps every net property exactly.
//   - owen_sobol_point scrambles the index too (Burley's shuffle): indices
//     [0, 2^m) map onto one aligned block of 2^m Sobol indices, so every
//     prefix of 2^m points is still a (0,m,2)-net, and seeds decorrelate.
//   - The 32 scrambled bits are the top bits of each coordinate; the 21 bits
//     below them (a double has 53) are hashed per point, as a scramble of
//     unbounded depth would make them: uniform inside the point's 2^-32 cell.
//
// The seeds of the index and both axes are derived from one 64-bit seed by
// splitmix64's finalizer (Steele, Lea, Flood 2014; its published constants).
#pragma once

#include <cstdint>

namespace fpo::gen::analysis {

inline std::uint32_t reverse_bits32(std::uint32_t x) {
  x = ((x >> 1) & 0x55555555u) | ((x & 0x55555555u) << 1);
  x = ((x >> 2) & 0x33333333u) | ((x & 0x33333333u) << 2);
  x = ((x >> 4) & 0x0f0f0f0fu) | ((x & 0x0f0f0f0fu) << 4);
  x = ((x >> 8) & 0x00ff00ffu) | ((x & 0x00ff00ffu) << 8);
  return (x >> 16) | (x << 16);
}

// Sobol dimension 0 of index i as a 32-bit binary fraction.
inline std::uint32_t sobol_dim0_bits(std::uint32_t index) { return reverse_bits32(index); }

// Sobol dimension 1 (polynomial x + 1) of index i as a 32-bit binary fraction.
inline std::uint32_t sobol_dim1_bits(std::uint32_t index) {
  std::uint32_t result = 0;
  for (std::uint32_t v = 1u << 31; index != 0; index >>= 1, v ^= v >> 1)
    if (index & 1u) result ^= v;
  return result;
}

// Laine-Karras: bit k of the result depends on bits 0..k of x only.
inline std::uint32_t laine_karras_permutation(std::uint32_t x, std::uint32_t seed) {
  x += seed;
  x ^= x * 0x6c50b47cu;
  x ^= x * 0xb82f1e52u;
  x ^= x * 0xc7afe638u;
  x ^= x * 0x8d22f6e6u;
  return x;
}

// Owen scramble of a 32-bit binary fraction: bit k (from the top) is flipped
// depending only on the bits above it and the seed.
inline std::uint32_t nested_uniform_scramble(std::uint32_t x, std::uint32_t seed) {
  return reverse_bits32(laine_karras_permutation(reverse_bits32(x), seed));
}

inline std::uint64_t splitmix64_mix(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

struct ScrambledPoint2 {
  double x = 0;
  double y = 0;
};

// Point `index` of the Owen-scrambled, shuffled 2D Sobol sequence of `seed`,
// in [0,1)^2. Points [0, 2^m) form a (0,m,2)-net for every m <= 32; the
// floor(x * 2^k) of a coordinate is exact for k <= 32 (the scrambled bits).
inline ScrambledPoint2 owen_sobol_point(std::uint32_t index, std::uint64_t seed) {
  const std::uint64_t s0 = splitmix64_mix(seed + 0x9e3779b97f4a7c15ull);
  const std::uint64_t s1 = splitmix64_mix(s0 + 0x9e3779b97f4a7c15ull);
  const std::uint32_t i = nested_uniform_scramble(index, static_cast<std::uint32_t>(s0));
  const std::uint32_t bx = nested_uniform_scramble(sobol_dim0_bits(i), static_cast<std::uint32_t>(s0 >> 32));
  const std::uint32_t by = nested_uniform_scramble(sobol_dim1_bits(i), static_cast<std::uint32_t>(s1));
  // The digits below the 32nd: one hash of (seed, shuffled index), 21 bits each.
  const std::uint64_t low = splitmix64_mix(s1 ^ (std::uint64_t{i} * 0xd1b54a32d192ed03ull));
  const double x = (static_cast<double>(bx) + static_cast<double>(low & 0x1fffffu) * 0x1p-21) * 0x1p-32;
  const double y = (static_cast<double>(by) + static_cast<double>((low >> 21) & 0x1fffffu) * 0x1p-21) * 0x1p-32;
  return {x, y};
}

}  // namespace fpo::gen::analysis
