// SPDX-License-Identifier: MIT
// The prefix balance (lib/src/shared/prefix_balance.h): its incremental
// counts equal a recount of every prefix from scratch, bit for bit, and
// uniform random points meet the sampler's bound in at least 99 % of trials.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "prefix_balance.h"
#include "support/split_mix64.h"

namespace {

using fpo::detail::balance_deviation;
using fpo::detail::kPrefixBalanceBound;
using fpo::detail::PrefixBalance;

// Whether z lies in the half-open arc [lo, lo + 1/2) of the unit circle.
bool in_arc(double z, double lo) { return lo + 0.5 <= 1.0 ? z >= lo && z < lo + 0.5 : z >= lo || z < lo - 0.5; }

// The worst deviation of the first m points, recounted from scratch: every
// half [a, a + 1/2) along x and y and every quarter of every 2 x 2 grid, at
// the offsets a = 0 and 1/4 and the cells' arcs starting at a and a + 1/2.
double recount(const std::vector<double>& xy, uint32_t m) {
  double worst = 0;
  const double count_m = m;
  for (const double a : {0.0, 0.25}) {
    for (int axis = 0; axis < 2; ++axis) {
      uint32_t inside = 0;
      for (uint32_t i = 0; i < m; ++i) inside += in_arc(xy[2 * i + axis], a) ? 1 : 0;
      worst = std::max(worst, balance_deviation(inside, count_m, 0.5));
    }
    for (const double b : {0.0, 0.25})
      for (const double cx : {a, a + 0.5})
        for (const double cy : {b, b + 0.5}) {
          uint32_t inside = 0;
          for (uint32_t i = 0; i < m; ++i) inside += in_arc(xy[2 * i], cx) && in_arc(xy[2 * i + 1], cy) ? 1 : 0;
          worst = std::max(worst, balance_deviation(inside, count_m, 0.25));
        }
  }
  return worst;
}

// Random points, some of them on the splits' edges (0, 1/4, 1/2, 3/4) and
// just below them, where a count could go to the wrong side.
std::vector<double> test_points(uint32_t n, uint64_t seed) {
  fpo_test::SplitMix64 rng{seed};
  const double edges[] = {
      0.0, 0.25, 0.5, 0.75, 0x1.fffffffffffffp-3, 0x1.fffffffffffffp-2, 0x1.7ffffffffffffp-1, 0x1.fffffffffffffp-1};
  std::vector<double> xy(2 * size_t{n});
  for (double& z : xy) z = rng.next() % 4 == 0 ? edges[rng.next() % 8] : rng.unit();
  return xy;
}

TEST(PrefixBalance, EveryPrefixEqualsARecountBitForBit) {
  for (uint64_t seed = 0; seed < 40; ++seed) {
    const uint32_t n = 1 + static_cast<uint32_t>(seed % 7) * 11;
    const std::vector<double> xy = test_points(n, seed);
    PrefixBalance balance;
    double worst = 0;
    uint32_t worst_m = 0;
    for (uint32_t m = 1; m <= n; ++m) {
      const double incremental = balance.add(xy[2 * (m - 1)], xy[2 * (m - 1) + 1]);
      const double scratch = recount(xy, m);
      ASSERT_EQ(incremental, scratch) << "seed " << seed << ", m " << m;  // exact: the same counts
      ASSERT_EQ(balance.current(), scratch);
      if (m >= 2 && scratch > worst) worst = scratch, worst_m = m;
    }
    EXPECT_EQ(balance.size(), n);
    EXPECT_EQ(balance.worst(), worst) << "seed " << seed;
    EXPECT_EQ(balance.worst_m(), worst_m) << "seed " << seed;
    // The whole-sequence helper, in an order and as the points come.
    std::vector<uint32_t> order(n);
    for (uint32_t i = 0; i < n; ++i) order[i] = n - 1 - i;
    std::vector<double> reversed(xy.size());
    for (uint32_t i = 0; i < n; ++i) reversed[2 * i] = xy[2 * order[i]], reversed[2 * i + 1] = xy[2 * order[i] + 1];
    const double in_order = fpo::detail::prefix_balance(xy.data(), order.data(), n).worst();
    const uint32_t* as_they_come = nullptr;
    EXPECT_EQ(in_order, fpo::detail::prefix_balance(reversed.data(), as_they_come, n).worst());
  }
}

// The definition's units: one point has no worst (m >= 2); two points in one
// quarter of every grid miss its share of 1/2 by 1.5 / sqrt(2 * 3/16).
TEST(PrefixBalance, SmallPrefixesInUnitsOfRandomPoints) {
  PrefixBalance balance;
  balance.add(0.3, 0.3);
  EXPECT_EQ(balance.worst(), 0.0);
  EXPECT_EQ(balance.worst_m(), 0u);
  balance.add(0.3, 0.3);
  EXPECT_DOUBLE_EQ(balance.worst(), 1.5 / std::sqrt(2 * 3.0 / 16));
  EXPECT_EQ(balance.worst_m(), 2u);
  // Four points, one per quarter of every grid: every count is on its share.
  PrefixBalance spread;
  for (const double x : {0.1, 0.6})
    for (const double y : {0.4, 0.9}) spread.add(x, y);
  EXPECT_DOUBLE_EQ(spread.current(), 0.0);
}

// Uniform random points stay within the sampler's bound in at least 99 % of
// trials at every n the test tries (the 99th percentile it stands for).
TEST(PrefixBalance, UniformRandomPointsMeetTheBound) {
  for (const uint32_t n : {16u, 64u, 600u, 1024u}) {
    const int trials = 400;
    int within = 0;
    double largest = 0;
    for (int t = 0; t < trials; ++t) {
      fpo_test::SplitMix64 rng{n * 7919u + static_cast<uint64_t>(t)};
      PrefixBalance balance;
      for (uint32_t i = 0; i < n; ++i) {
        const double x = rng.unit();
        balance.add(x, rng.unit());
      }
      within += balance.worst() <= kPrefixBalanceBound ? 1 : 0;
      largest = std::max(largest, balance.worst());
    }
    EXPECT_GE(within, trials * 99 / 100) << "n " << n << ": the largest of " << trials << " is " << largest;
  }
}

}  // namespace
