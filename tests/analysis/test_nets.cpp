// SPDX-License-Identifier: MIT
// Owen-scrambled Sobol and pmj02: the (0,m,2)-net property checked exactly
// on every power-of-two prefix, determinism, and the exact stratum test.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "measures/stratification.h"
#include "methods/baselines/owen_sobol.h"
#include "methods/baselines/pmj02.h"
#include "methods/baselines/stratified_sets.h"

namespace {

using fpo::gen::PointList;
using namespace fpo::gen::analysis;

// Independent of stratification.cpp: counts of every elementary interval by
// the 32 top bits of each coordinate (exact for multiples of 2^-53 and for
// the Owen-Sobol points, whose top 32 bits are the scrambled digits).
void expect_net(const PointList& points, unsigned m) {
  ASSERT_GE(points.size(), std::size_t{1} << m);
  const std::size_t n = std::size_t{1} << m;
  for (unsigned k = 0; k <= m; ++k) {
    std::vector<int> count(n);
    for (std::size_t i = 0; i < n; ++i) {
      const auto bx = static_cast<std::uint64_t>(std::ldexp(points[i].x, 32));
      const auto by = static_cast<std::uint64_t>(std::ldexp(points[i].y, 32));
      ++count[((bx >> (32 - k)) << (m - k)) | (by >> (32 - (m - k)))];
    }
    for (std::size_t c = 0; c < n; ++c) ASSERT_EQ(count[c], 1) << "m " << m << " shape " << k << " interval " << c;
  }
}

void expect_in_unit_square(const PointList& points) {
  for (const fpo::gen::Point2& p : points) ASSERT_TRUE(p.x >= 0 && p.x < 1 && p.y >= 0 && p.y < 1) << p.x << ' ' << p.y;
}

TEST(OwenSobol, UnscrambledDimensionsAreSobol) {
  // Sobol's first points: (0,0), (1/2,1/2), (1/4,3/4), (3/4,1/4), (1/8,5/8) in natural order.
  const double expect[5][2] = {{0, 0}, {0.5, 0.5}, {0.25, 0.75}, {0.75, 0.25}, {0.125, 0.625}};
  for (std::uint32_t i = 0; i < 5; ++i) {
    EXPECT_EQ(sobol_dim0_bits(i) * 0x1p-32, expect[i][0]) << i;
    EXPECT_EQ(sobol_dim1_bits(i) * 0x1p-32, expect[i][1]) << i;
  }
}

TEST(OwenSobol, ScrambleIsNestedBijection) {
  // Bit k (from the top) may depend only on the bits above it: two values
  // sharing their top t bits keep sharing their top t bits.
  for (std::uint32_t seed : {0u, 1u, 0xdeadbeefu}) {
    for (std::uint32_t x = 0; x < 4096; ++x) {
      const std::uint32_t a = x << 20, b = a | 0xfffffu;
      EXPECT_EQ(nested_uniform_scramble(a, seed) >> 20, nested_uniform_scramble(b, seed) >> 20);
    }
    // A bijection on the top 12 bits.
    std::vector<int> seen(4096);
    for (std::uint32_t x = 0; x < 4096; ++x) ++seen[nested_uniform_scramble(x << 20, seed) >> 20];
    for (int s : seen) EXPECT_EQ(s, 1);
  }
}

TEST(OwenSobol, EveryPowerOfTwoPrefixIsANet) {
  for (std::uint64_t seed : {0ull, 1ull, 7ull, 123456789ull}) {
    const PointList points = owen_sobol_points(4096, seed);
    expect_in_unit_square(points);
    for (unsigned m = 0; m <= 12; ++m) {
      expect_net(points, m);
      const PointList prefix(points.begin(), points.begin() + (std::ptrdiff_t{1} << m));
      EXPECT_TRUE(is_dyadic_net(prefix)) << m;
      EXPECT_TRUE(is_stratified_x(prefix) && is_stratified_y(prefix)) << m;
    }
  }
}

TEST(OwenSobol, DeterministicAndSeedsDiffer) {
  EXPECT_EQ(owen_sobol_points(256, 5), owen_sobol_points(256, 5));
  const PointList a = owen_sobol_points(256, 5), b = owen_sobol_points(256, 6);
  int same = 0;
  for (std::size_t i = 0; i < a.size(); ++i) same += a[i] == b[i];
  EXPECT_EQ(same, 0);
}

TEST(Pmj02, EveryPowerOfTwoPrefixIsANet) {
  for (std::uint64_t seed : {0ull, 1ull, 2ull, 3ull}) {
    Pmj02Report report;
    const PointList points = pmj02_points(1024, seed, &report);
    expect_in_unit_square(points);
    // Every point found room in the subquadrant the paper prescribes.
    EXPECT_EQ(report.subquadrant_fallbacks, 0u);
    EXPECT_EQ(report.level_retries, 0u);
    for (unsigned m = 0; m <= 10; ++m) {
      expect_net(points, m);
      const PointList prefix(points.begin(), points.begin() + (std::ptrdiff_t{1} << m));
      EXPECT_TRUE(is_dyadic_net(prefix)) << m;
    }
  }
}

TEST(Pmj02, SquarePrefixesAreJitteredAndSequencesAreProgressive) {
  const PointList points = pmj02_points(1024, 9);
  // 4^h prefixes: one point in every 2^-h square (the net's square shape).
  for (unsigned h = 0; h <= 5; ++h) {
    const std::size_t s = std::size_t{1} << h;
    std::vector<int> count(s * s);
    for (std::size_t i = 0; i < s * s; ++i)
      ++count[static_cast<std::size_t>(points[i].x * static_cast<double>(s)) * s +
              static_cast<std::size_t>(points[i].y * static_cast<double>(s))];
    for (int c : count) EXPECT_EQ(c, 1) << h;
  }
  // A shorter request is a prefix of a longer one; same seed, same points.
  const PointList shorter = pmj02_points(300, 9);
  EXPECT_EQ(shorter, PointList(points.begin(), points.begin() + 300));
  EXPECT_EQ(pmj02_points(1024, 9), points);
  EXPECT_NE(pmj02_points(1024, 10), points);
}

TEST(Stratification, ExactStratumAtBoundaries) {
  EXPECT_EQ(exact_stratum(0.0, 10), 0u);
  // 0.3 as a double lies just below 3/10: column 2, though 0.3 * 10 rounds to 3.
  EXPECT_EQ(0.3 * 10, 3.0);
  EXPECT_EQ(exact_stratum(0.3, 10), 2u);
  EXPECT_EQ(exact_stratum(std::nextafter(1.0, 0.0), 10), 9u);
  EXPECT_EQ(exact_stratum(0.5, 2), 1u);
  EXPECT_EQ(exact_stratum(std::nextafter(0.5, 0.0), 2), 0u);
}

TEST(Stratification, DetectsBrokenSets) {
  PointList points = owen_sobol_points(64, 3);
  ASSERT_TRUE(is_dyadic_net(points));
  // Swap two y coordinates: x columns stay, some elementary interval breaks.
  std::swap(points[0].y, points[1].y);
  EXPECT_TRUE(is_stratified_x(points));
  EXPECT_TRUE(is_stratified_y(points));
  EXPECT_FALSE(is_dyadic_net(points));
  points[2].x = points[3].x;
  EXPECT_FALSE(is_stratified_x(points));
  points.pop_back();
  EXPECT_EQ(first_failing_net_shape(points), -2);
}

}  // namespace
