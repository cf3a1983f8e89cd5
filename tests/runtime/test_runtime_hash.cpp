// SPDX-License-Identifier: MIT
// fpo_hash and fpo_pixel_offset: exactly the formula in fpo.h, pinned values
// (the same on every platform), and uniform, decorrelated offsets.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <set>
#include <utility>

#include "fpo/fpo.h"
#include "fpo/fpo.hpp"

namespace {

// The documented formula, written independently of the library.
uint64_t mix(uint64_t z) {
  z ^= z >> 30;
  z *= 0xbf58476d1ce4e5b9ULL;
  z ^= z >> 27;
  z *= 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}
constexpr uint64_t G = 0x9e3779b97f4a7c15ULL;

uint64_t documented_hash(uint32_t px, uint32_t py, uint32_t dim, uint64_t seed) {
  uint64_t h = mix(seed + G);
  h = mix(h ^ (((uint64_t)py << 32 | px) + 2 * G));
  return mix(h ^ (dim + 3 * G));
}

std::pair<double, double> documented_offset(uint32_t px, uint32_t py, uint32_t dim, uint64_t seed) {
  const uint64_t h = documented_hash(px, py, dim, seed);
  return {static_cast<double>(mix(h ^ (4 * G)) >> 11) * 0x1p-53,
          static_cast<double>(mix(h ^ (4 * G + 1)) >> 11) * 0x1p-53};
}

}  // namespace

TEST(Hash, MatchesTheDocumentedFormula) {
  const uint32_t coords[] = {0, 1, 2, 255, 1920, 65535, 0x80000000u, 0xffffffffu};
  for (uint32_t px : coords)
    for (uint32_t py : coords)
      for (uint32_t dim : {0u, 1u, 7u, 0xffffffffu})
        for (uint64_t seed : {0ULL, 1ULL, 42ULL, ~0ULL}) {
          ASSERT_EQ(fpo_hash(px, py, dim, seed), documented_hash(px, py, dim, seed));
          double u = -1, v = -1;
          ASSERT_EQ(fpo_pixel_offset(px, py, dim, seed, &u, &v), FPO_OK);
          const auto expected = documented_offset(px, py, dim, seed);
          ASSERT_EQ(u, expected.first);
          ASSERT_EQ(v, expected.second);
        }
}

// Pinned outputs: a change here changes every renderer's noise pattern.
TEST(Hash, PinnedValues) {
  EXPECT_EQ(fpo_hash(0, 0, 0, 0), 0x1e35cdb4bf4f6f16ULL);
  EXPECT_EQ(fpo_hash(17, 4, 2, 1234), 0x2c40282ccfb26c7aULL);
  const auto uv = fpo::pixel_offset(640, 360, 1, 7);
  EXPECT_EQ(uv.first, 0x1.1384a676898f8p-4);
  EXPECT_EQ(uv.second, 0x1.8b824c618124p-6);
}

TEST(Hash, OffsetsAreUniformAndDistinct) {
  // 2^16 pixels: each coordinate's 16-bin histogram, and the pairwise mean.
  constexpr int kSide = 256, kBins = 16;
  int hist_u[kBins] = {}, hist_v[kBins] = {};
  double sum_u = 0, sum_v = 0, sum_uv = 0;
  std::set<uint64_t> hashes;
  for (uint32_t y = 0; y < kSide; ++y)
    for (uint32_t x = 0; x < kSide; ++x) {
      double u, v;
      ASSERT_EQ(fpo_pixel_offset(x, y, 3, 99, &u, &v), FPO_OK);
      ASSERT_TRUE(u >= 0.0 && u < 1.0 && v >= 0.0 && v < 1.0);
      ++hist_u[static_cast<int>(u * kBins)];
      ++hist_v[static_cast<int>(v * kBins)];
      sum_u += u;
      sum_v += v;
      sum_uv += u * v;
      hashes.insert(fpo_hash(x, y, 3, 99));
    }
  const double n = kSide * kSide;
  EXPECT_EQ(hashes.size(), static_cast<size_t>(n));  // no collisions among 2^16
  // Means within 5 standard errors (sd of U(0,1) is 0.2887).
  EXPECT_NEAR(sum_u / n, 0.5, 5 * 0.2887 / std::sqrt(n));
  EXPECT_NEAR(sum_v / n, 0.5, 5 * 0.2887 / std::sqrt(n));
  EXPECT_NEAR(sum_uv / n, 0.25, 0.005);  // u and v uncorrelated
  double chi_u = 0, chi_v = 0;
  const double expected = n / kBins;
  for (int b = 0; b < kBins; ++b) {
    chi_u += (hist_u[b] - expected) * (hist_u[b] - expected) / expected;
    chi_v += (hist_v[b] - expected) * (hist_v[b] - expected) / expected;
  }
  EXPECT_LT(chi_u, 40.0);  // chi-square, 15 degrees of freedom: p < 0.001 above 37.7
  EXPECT_LT(chi_v, 40.0);
}

TEST(Hash, EveryInputChangesTheOffset) {
  const auto base = fpo::pixel_offset(10, 20, 1, 5);
  EXPECT_NE(fpo::pixel_offset(11, 20, 1, 5), base);
  EXPECT_NE(fpo::pixel_offset(10, 21, 1, 5), base);
  EXPECT_NE(fpo::pixel_offset(10, 20, 2, 5), base);
  EXPECT_NE(fpo::pixel_offset(10, 20, 1, 6), base);
  EXPECT_NE(fpo::pixel_offset(20, 10, 1, 5), base);  // x and y are not symmetric
  EXPECT_NE(fpo_hash(1, 0, 0, 0), fpo_hash(0, 1, 0, 0));
}

TEST(Hash, NullOutputs) {
  double u = 0;
  EXPECT_EQ(fpo_pixel_offset(0, 0, 0, 0, &u, nullptr), FPO_INVALID_ARGUMENT);
  EXPECT_EQ(fpo_pixel_offset(0, 0, 0, 0, nullptr, &u), FPO_INVALID_ARGUMENT);
}
