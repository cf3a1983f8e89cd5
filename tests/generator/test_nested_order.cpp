// SPDX-License-Identifier: MIT
// Nested orders and progressive sets (generator/src/order/): the orders are
// permutations, deterministic, keep their levels; the prefix statistics equal
// a brute-force measure; the relaxation never lowers the worst weighted
// distance it maximizes; the lattice start's prefixes are square lattices.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "optimizer/optimize.h"
#include "order/lattice_start.h"
#include "order/nested_order.h"
#include "order/order_records.h"
#include "order/prefix_quality.h"
#include "order/progressive_relax.h"
#include "support/brute_force.h"
#include "torus/random_points.h"

namespace {

using fpo::gen::Permutation;
using fpo::gen::PointList;

PointList optimized_set(std::uint32_t n, std::uint64_t seed) {
  fpo::gen::StopRule rule;
  return fpo::gen::optimize(fpo::gen::uniform_random_points(n, seed), rule).points;
}

std::vector<std::uint32_t> sorted_range(const Permutation& order, std::size_t from, std::size_t to) {
  std::vector<std::uint32_t> part(order.begin() + static_cast<std::ptrdiff_t>(from),
                                  order.begin() + static_cast<std::ptrdiff_t>(to));
  std::sort(part.begin(), part.end());
  return part;
}

// min over pairs of distance / w(max level), w as progressive_relax.h defines it.
double brute_weighted_ratio(const PointList& points, const fpo::gen::RelaxOptions& options) {
  const auto n = static_cast<std::uint32_t>(points.size());
  const std::vector<std::uint32_t> sizes = fpo::gen::prefix_sizes(n);
  std::vector<double> r(sizes.size()), w(sizes.size());
  for (std::size_t l = 0; l < sizes.size(); ++l)
    r[l] = (sizes[l] == n ? options.full_target : options.prefix_target) *
           fpo_test::brute_d_max(std::max<std::uint32_t>(sizes[l], 2));
  double running = 0;
  for (std::size_t l = sizes.size(); l-- > 0;) w[l] = running = std::max(running, r[l]);
  auto level = [&](std::uint32_t i) {
    std::size_t l = 0;
    while (i >= sizes[l]) ++l;
    return l;
  };
  double best = std::numeric_limits<double>::infinity();
  for (std::uint32_t i = 0; i < n; ++i)
    for (std::uint32_t j = i + 1; j < n; ++j) {
      const double d = std::sqrt(fpo_test::torus_distance2(points[i].x, points[i].y, points[j].x, points[j].y));
      best = std::min(best, d / w[std::max(level(i), level(j))]);
    }
  return best;
}

}  // namespace

TEST(NestedOrder, PrefixSizesArePowersOfTwoAndN) {
  EXPECT_EQ(fpo::gen::prefix_sizes(16), (std::vector<std::uint32_t>{1, 2, 4, 8, 16}));
  EXPECT_EQ(fpo::gen::prefix_sizes(100), (std::vector<std::uint32_t>{1, 2, 4, 8, 16, 32, 64, 100}));
  EXPECT_EQ(fpo::gen::prefix_sizes(2), (std::vector<std::uint32_t>{1, 2}));
}

TEST(NestedOrder, MethodNamesRoundTrip) {
  for (const auto m :
       {fpo::gen::OrderMethod::Greedy, fpo::gen::OrderMethod::Halving, fpo::gen::OrderMethod::Progressive})
    EXPECT_EQ(fpo::gen::parse_order_method(fpo::gen::order_method_name(m)), m);
  EXPECT_THROW(fpo::gen::parse_order_method("random"), std::invalid_argument);
}

TEST(NestedOrder, GreedyIsFarthestPointSampling) {
  const PointList points = fpo::gen::uniform_random_points(150, 3);
  const Permutation order = fpo::gen::order_greedy(points);
  ASSERT_TRUE(fpo::gen::is_permutation_of(order, points.size()));
  EXPECT_EQ(order[0], 0u);
  // Each point is at least as far from those before it as any later point.
  for (std::size_t i = 1; i < order.size(); ++i) {
    auto gap = [&](std::uint32_t p) {
      double best = std::numeric_limits<double>::infinity();
      for (std::size_t j = 0; j < i; ++j)
        best =
            std::min(best, fpo_test::torus_distance2(points[p].x, points[p].y, points[order[j]].x, points[order[j]].y));
      return best;
    };
    const double chosen = gap(order[i]);
    for (std::size_t later = i + 1; later < order.size(); ++later) ASSERT_GE(chosen, gap(order[later])) << i;
  }
}

TEST(NestedOrder, OrdersArePermutationsAndDeterministic) {
  for (const std::uint32_t n : {2u, 3u, 17u, 96u, 256u}) {
    const PointList points = fpo::gen::uniform_random_points(n, 7);
    for (const auto method : {fpo::gen::OrderMethod::Greedy, fpo::gen::OrderMethod::Halving}) {
      const fpo::gen::OrderRecord a = fpo::gen::make_order_record(points, method);
      const fpo::gen::OrderRecord b = fpo::gen::make_order_record(points, method);
      EXPECT_TRUE(fpo::gen::is_permutation_of(a.permutation, n)) << n;
      EXPECT_EQ(a.permutation, b.permutation) << n;
      ASSERT_FALSE(a.prefixes.empty());
      EXPECT_EQ(a.prefixes.back().m, n);
    }
  }
  EXPECT_FALSE(fpo::gen::is_permutation_of({0, 0, 1}, 3));
  EXPECT_FALSE(fpo::gen::is_permutation_of({0, 3, 1}, 3));
  EXPECT_THROW(fpo::gen::make_order_record(fpo::gen::uniform_random_points(8, 1), fpo::gen::OrderMethod::Progressive),
               std::invalid_argument);
}

TEST(NestedOrder, WithinLevelOrderKeepsEveryPowerOfTwoPrefix) {
  const PointList points = fpo::gen::uniform_random_points(200, 5);
  Permutation order(points.size());
  std::iota(order.begin(), order.end(), 0u);
  std::reverse(order.begin(), order.end());
  const Permutation before = order;
  fpo::gen::order_within_levels(points, order);
  ASSERT_TRUE(fpo::gen::is_permutation_of(order, points.size()));
  for (const std::uint32_t m : fpo::gen::prefix_sizes(200))
    EXPECT_EQ(sorted_range(order, 0, m), sorted_range(before, 0, m));
}

TEST(NestedOrder, PrefixStatisticsEqualBruteForce) {
  const PointList points = optimized_set(256, 2);
  const Permutation order = fpo::gen::order_halving(points);
  const PointList ordered = fpo::gen::in_order(points, order);
  const auto prefixes = fpo::gen::measure_prefixes(points, order);
  ASSERT_EQ(prefixes.size(), 8u);  // m = 2, 4, ..., 256
  for (const fpo::gen::PrefixQuality& p : prefixes) {
    const auto brute = fpo_test::brute_force_quality(&ordered[0].x, p.m);
    const double d_max = fpo_test::brute_d_max(p.m);
    EXPECT_DOUBLE_EQ(p.quality.d_min, brute.d_min) << p.m;
    EXPECT_NEAR(p.quality.d_avg, brute.d_avg, 1e-15) << p.m;
    EXPECT_NEAR(p.quality.delta_min, brute.d_min / d_max, 1e-14) << p.m;
    EXPECT_NEAR(p.quality.delta_avg, brute.d_avg / d_max, 1e-14) << p.m;
  }
  const auto all = fpo::gen::measure_all_prefixes(points, order, 16);
  ASSERT_EQ(all.size(), 256u - 15u);
  const auto brute = fpo_test::brute_force_quality(&ordered[0].x, 37);
  EXPECT_DOUBLE_EQ(all[37 - 16].quality.d_min, brute.d_min);
  // A converged set's halving prefixes are far better than random ones (0.02).
  for (const fpo::gen::PrefixQuality& p : prefixes) EXPECT_GT(p.quality.delta_min, 0.5) << p.m;
}

TEST(ProgressiveRelax, NeverLowersTheWorstWeightedDistance) {
  const PointList points = optimized_set(128, 4);
  const PointList nested = fpo::gen::in_order(points, fpo::gen::order_greedy(points));
  fpo::gen::RelaxOptions options;
  options.passes = 5;
  const double before = brute_weighted_ratio(nested, options);
  const fpo::gen::RelaxResult relaxed = fpo::gen::relax_nested(nested, options);
  const double after = brute_weighted_ratio(relaxed.points, options);
  EXPECT_GE(after, before * (1 - 1e-12));
  EXPECT_GT(after, before);  // a converged FPO set's prefixes have room to improve
  EXPECT_NEAR(relaxed.worst_ratio, after, 1e-12);
  for (const fpo::gen::Point2& p : relaxed.points) {
    EXPECT_TRUE(p.x >= 0 && p.x < 1 && p.y >= 0 && p.y < 1);
  }
  // Spreading passes keep every pair at or above the worst reached.
  options.spread_passes = 3;
  const fpo::gen::RelaxResult spread = fpo::gen::relax_nested(nested, options);
  EXPECT_FALSE(spread.points == relaxed.points);
  EXPECT_GE(brute_weighted_ratio(spread.points, options), after * (1 - 1e-12));
}

TEST(ProgressiveRelax, ProgressiveSetIsDeterministicAndMeasuredExactly) {
  const PointList points = optimized_set(256, 1);
  fpo::gen::RelaxOptions options;
  options.passes = 20;
  const fpo::gen::ProgressiveSet a = fpo::gen::make_progressive(points, options);
  const fpo::gen::ProgressiveSet b = fpo::gen::make_progressive(points, options);
  ASSERT_EQ(a.points.size(), 256u);
  EXPECT_TRUE(a.points == b.points);
  Permutation identity(256);
  std::iota(identity.begin(), identity.end(), 0u);
  EXPECT_EQ(a.order.permutation, identity);
  EXPECT_EQ(a.order.method, "progressive");
  EXPECT_EQ(a.order.params, options.params_json());
  for (const fpo::gen::PrefixQuality& p : a.order.prefixes) {
    const auto brute = fpo_test::brute_force_quality(&a.points[0].x, p.m);
    EXPECT_DOUBLE_EQ(p.quality.d_min, brute.d_min) << p.m;
  }
  // The trade the method makes, loosely: prefixes up, the whole set still good.
  const fpo::gen::WorstPrefix worst = fpo::gen::worst_prefix(a.order.prefixes);
  EXPECT_GT(worst.delta_min, 0.7);
  EXPECT_GT(a.quality.delta_min, 0.8);
}

TEST(LatticeStart, EveryPowerOfTwoPrefixIsASquareLattice) {
  // delta_X of a square lattice of m points, axis-aligned or at 45 degrees:
  // spacing 1/sqrt(m) over d_max(m) = sqrt(2 / (sqrt(3) m)).
  const double square = std::sqrt(std::sqrt(3.0) / 2);
  for (const std::uint32_t n : {16u, 32u, 64u, 128u, 256u}) {
    const PointList points = fpo::gen::lattice_start(n, 7, 0.0);
    ASSERT_EQ(points.size(), n);
    Permutation identity(n);
    std::iota(identity.begin(), identity.end(), 0u);
    for (const fpo::gen::PrefixQuality& p : fpo::gen::measure_prefixes(points, identity)) {
      EXPECT_NEAR(p.quality.delta_min, square, 1e-9) << "n " << n << " m " << p.m;
      EXPECT_NEAR(p.quality.delta_avg, square, 1e-9) << "n " << n << " m " << p.m;
    }
  }
  // Jittered: deterministic, every point within jitter cells of a site, so
  // the whole set keeps delta_X >= (1 - 2 jitter) * 0.9306.
  const PointList a = fpo::gen::lattice_start(256, 3, 0.2), b = fpo::gen::lattice_start(256, 3, 0.2);
  EXPECT_TRUE(a == b);
  EXPECT_FALSE(a == fpo::gen::lattice_start(256, 4, 0.2));
  EXPECT_GE(fpo::gen::measure_quality(a).delta_min, (1 - 2 * 0.2) * square - 1e-12);
  for (const std::uint32_t bad : {0u, 2u, 48u, 100u})
    EXPECT_THROW(fpo::gen::lattice_start(bad, 0, 0.3), std::invalid_argument) << bad;
}

TEST(LatticeStart, RelaxedPrefixesAndWholeSetAreWellSpacedAtOnce) {
  fpo::gen::RelaxOptions options;
  options.start = fpo::gen::ProgressiveStart::Lattice;
  options.prefix_target = 0.85;
  options.passes = 15;
  const fpo::gen::ProgressiveSet a = fpo::gen::make_progressive_lattice(256, 0, options);
  const fpo::gen::ProgressiveSet b = fpo::gen::make_progressive_lattice(256, 0, options);
  ASSERT_EQ(a.points.size(), 256u);
  EXPECT_TRUE(a.points == b.points);
  EXPECT_EQ(a.order.params, options.params_json());
  EXPECT_NE(a.order.params.find("\"start\":\"lattice\",\"jitter\":0.20000000000000001"), std::string::npos)
      << a.order.params;
  // Measured 0.855 / 0.906 (seed 0); the FPO start reaches 0.765 / 0.861 there.
  const fpo::gen::WorstPrefix worst = fpo::gen::worst_prefix(a.order.prefixes);
  EXPECT_GT(worst.delta_min, 0.8);
  EXPECT_GT(a.quality.delta_min, 0.88);
  // The FPO start's JSON is what it was before the lattice start existed.
  EXPECT_EQ(fpo::gen::RelaxOptions{}.params_json(),
            "{\"prefix-target\":0.80000000000000004,\"full-target\":0.90000000000000002,\"passes\":60,"
            "\"spread-passes\":0}");
}
