// SPDX-License-Identifier: MIT
// Farthest-point optimization: the quality it reaches, the invariants each
// move keeps, determinism, and robustness to degenerate starts.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "optimizer/farthest_point_optimizer.h"
#include "optimizer/optimize.h"
#include "support/brute_force.h"
#include "torus/random_points.h"

using namespace fpo::gen;

namespace {

double brute_local_mindist(const PointList& points, std::size_t i) {
  double best = 1e300;
  for (std::size_t j = 0; j < points.size(); ++j)
    if (j != i) best = std::min(best, fpo_test::torus_distance2(points[i].x, points[i].y, points[j].x, points[j].y));
  return std::sqrt(best);
}

std::size_t distinct_points(const PointList& points) {
  std::set<std::pair<double, double>> seen;
  for (const Point2& p : points) seen.insert({p.x, p.y});
  return seen.size();
}

}  // namespace

TEST(RandomPoints, AreReproducibleUniformAndInUnitSquare) {
  const PointList a = uniform_random_points(10000, 7), b = uniform_random_points(10000, 7);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, uniform_random_points(10000, 8));
  double sum_x = 0, sum_y = 0;
  for (const Point2& p : a) {
    ASSERT_TRUE(p.x >= 0 && p.x < 1 && p.y >= 0 && p.y < 1);
    sum_x += p.x;
    sum_y += p.y;
  }
  // Mean of 10^4 uniforms: standard error 0.0029; 5 sigma.
  EXPECT_NEAR(sum_x / 1e4, 0.5, 0.015);
  EXPECT_NEAR(sum_y / 1e4, 0.5, 0.015);
  // Point i does not depend on n.
  EXPECT_EQ(uniform_random_points(5, 7)[4], a[4]);
}

TEST(RandomPoints, UnitDoubleUsesTop53Bits) {
  EXPECT_EQ(to_unit_double(0), 0.0);
  EXPECT_EQ(to_unit_double(~0ULL), kOneMinusEpsilon);
}

TEST(Wrap, StaysBelowOne) {
  EXPECT_EQ(wrap01(-1e-300), kOneMinusEpsilon);  // -tiny + 1 rounds to 1.0
  EXPECT_EQ(wrap01(1.0), 0.0);
  EXPECT_EQ(wrap01(1.25), 0.25);
  EXPECT_EQ(wrap01(-0.25), 0.75);
}

class FpoQuality : public ::testing::TestWithParam<std::tuple<std::string, std::uint32_t>> {};

// The paper's figure: FPO reaches a global mindist of ~0.93 d_max; the
// default rule stops at 0.925 and every variant must get there for every seed.
TEST_P(FpoQuality, DefaultRuleReachesMindistTarget) {
  OptimizeOptions options;
  options.variant = parse_variant(std::get<0>(GetParam()));
  const std::uint32_t n = std::get<1>(GetParam());
  for (std::uint64_t seed = 0; seed < 2; ++seed) {
    const OptimizeResult result = optimize(uniform_random_points(n, seed), StopRule{}, options);
    EXPECT_EQ(result.reason, StopReason::MindistReached) << "n=" << n << " seed=" << seed;
    EXPECT_GE(result.quality.delta_min, 0.925);
    EXPECT_GE(result.quality.delta_avg, 0.925);
    const auto brute = fpo_test::brute_force_quality(interleaved(result.points), n);
    EXPECT_EQ(result.quality.d_min, brute.d_min);
    EXPECT_NEAR(result.quality.d_avg, brute.d_avg, 1e-15);
  }
}

const auto kQualityCaseName = [](const auto& info) {
  return std::get<0>(info.param) + "_" + std::to_string(std::get<1>(info.param));
};
INSTANTIATE_TEST_SUITE_P(SmallSets, FpoQuality,
                         ::testing::Combine(::testing::Values("global", "hybrid"), ::testing::Values(256u, 1024u)),
                         kQualityCaseName);
INSTANTIATE_TEST_SUITE_P(LocalVariant, FpoQuality,
                         ::testing::Combine(::testing::Values("local"), ::testing::Values(1024u)), kQualityCaseName);

TEST(Fpo, LocalVariantMayStallAtSmallNWhereHybridDoesNot) {
  // A known limit, measured: from a random start the local variant reaches
  // a fixed point below 0.925 for about half the seeds at n = 256 (its moves
  // never cross to a distant hole). It must stop cleanly, close to the target;
  // the hybrid variant, global first, gets there.
  OptimizeOptions local, hybrid;
  local.variant = Variant::Local;
  hybrid.variant = Variant::Hybrid;
  for (std::uint64_t seed = 0; seed < 2; ++seed) {
    const PointList start = uniform_random_points(256, seed);
    const OptimizeResult stalled = optimize(start, StopRule{}, local);
    EXPECT_TRUE(stalled.reason == StopReason::MindistReached || stalled.reason == StopReason::FixedPoint);
    EXPECT_GE(stalled.quality.delta_min, 0.92);
    EXPECT_EQ(optimize(start, StopRule{}, hybrid).reason, StopReason::MindistReached);
  }
}

TEST(Fpo, HolesScopeMovesKeepInvariants) {
  // The local variant: same per-move guarantees, no circle queue.
  FarthestPointOptimizer optimizer(uniform_random_points(150, 4), SearchScope::Local);
  for (int pass = 0; pass < 12; ++pass) {
    for (std::uint32_t i = 0; i < optimizer.size(); ++i) {
      const MoveReport move = optimizer.move_point(i);
      ASSERT_GE(move.mindist_after, move.mindist_before * (1 - 1e-12));
      ASSERT_NEAR(move.mindist_after, brute_local_mindist(optimizer.points(), i), 1e-12);
    }
    ASSERT_EQ(optimizer.check_invariants(), "") << "after pass " << pass;
  }
  optimizer.set_scope(SearchScope::Global);  // builds the queue
  optimizer.run_pass();
  EXPECT_EQ(optimizer.check_invariants(), "");
}

TEST(Fpo, SquareLatticeIsAFixedPoint) {
  // Every circumcircle of a square lattice is co-circular with radius a/sqrt(2)
  // < a: no move improves, so the first pass moves nothing. (Its delta_X is
  // already 0.9306, so the mindist rule is switched off.)
  PointList lattice;
  for (int i = 0; i < 16; ++i)
    for (int j = 0; j < 16; ++j) lattice.push_back({(i + 0.5) / 16, (j + 0.5) / 16});
  for (const char* variant : {"global", "local"}) {
    OptimizeOptions options;
    options.variant = parse_variant(variant);
    StopRule rule;
    rule.min_delta.reset();
    rule.converged_eps = 1e-9;
    const OptimizeResult result = optimize(lattice, rule, options);
    EXPECT_EQ(result.reason, StopReason::FixedPoint) << variant;
    EXPECT_EQ(result.passes, 1u);
    EXPECT_EQ(distinct_points(result.points), lattice.size());
  }
}

TEST(Fpo, CollinearAndClusteredStartsLoseNoPoint) {
  PointList line, cluster;
  // From n = 128, where every variant runs (check_engine_options).
  for (int i = 0; i < 128; ++i) line.push_back({0.5, i / 128.0});
  const PointList random = uniform_random_points(130, 9);
  for (const Point2& p : random) cluster.push_back({0.5 + p.x * 0.01, 0.25 + p.y * 0.01});
  for (const PointList* start : {&line, &cluster}) {
    for (const char* variant : {"global", "local", "hybrid"}) {
      OptimizeOptions options;
      options.variant = parse_variant(variant);
      StopRule rule;
      rule.max_passes = 60;
      const OptimizeResult result = optimize(*start, rule, options);
      EXPECT_EQ(distinct_points(result.points), start->size()) << variant;
      EXPECT_GT(result.passes, 0u);
      const auto brute = fpo_test::brute_force_quality(interleaved(result.points), start->size());
      EXPECT_EQ(result.quality.d_min, brute.d_min);
      EXPECT_GT(result.quality.delta_min, 0.5) << variant << ": the set did not spread out";
    }
  }
}

TEST(Fpo, EveryMoveKeepsInvariants) {
  // After each move: the moved point's mindist did not shrink, and the
  // reported value is its true (brute-force) mindist. After each pass: the
  // triangulation is valid, no point lost, the circle queue exact.
  FarthestPointOptimizer optimizer(uniform_random_points(150, 3));
  ASSERT_EQ(optimizer.check_invariants(), "");
  for (int pass = 0; pass < 12; ++pass) {
    for (std::uint32_t i = 0; i < optimizer.size(); ++i) {
      const MoveReport move = optimizer.move_point(i);
      ASSERT_GE(move.mindist_after, move.mindist_before * (1 - 1e-12)) << "pass " << pass << " point " << i;
      ASSERT_NEAR(move.mindist_after, brute_local_mindist(optimizer.points(), i), 1e-12);
    }
    ASSERT_EQ(optimizer.check_invariants(), "") << "after pass " << pass;
    ASSERT_EQ(distinct_points(optimizer.points()), optimizer.size());
  }
}

TEST(Fpo, SmallSetsSurviveSheetChanges) {
  // At small n CGAL switches between its 1- and 9-sheeted coverings.
  for (std::uint32_t n : {2u, 3u, 5u, 16u, 40u}) {
    FarthestPointOptimizer optimizer(uniform_random_points(n, 11));
    for (int pass = 0; pass < 20; ++pass) optimizer.run_pass();
    EXPECT_EQ(optimizer.check_invariants(), "") << "n=" << n;
    EXPECT_EQ(distinct_points(optimizer.points()), n);
    EXPECT_GT(measure_quality(optimizer.points()).delta_min, 0.5) << "n=" << n;
  }
}

TEST(Fpo, CoincidentStartPointsAreSpreadOut) {
  PointList start(60, Point2{0.5, 0.5});
  start[1] = {0.25, 0.75};
  FarthestPointOptimizer optimizer(start);
  EXPECT_EQ(optimizer.counters().start_duplicates, 58u);  // 59 at one spot: 1 inserted, 58 repeats
  EXPECT_EQ(optimizer.check_invariants(), "");
  EXPECT_EQ(distinct_points(optimizer.points()), start.size());
  const OptimizeResult result = optimize(start, StopRule{});
  EXPECT_EQ(distinct_points(result.points), start.size());
  EXPECT_GT(result.quality.delta_min, 0.8);
}

TEST(Fpo, SameSeedSameBitsDifferentSeedDifferentSet) {
  const StopRule rule;
  for (const Variant variant : {Variant::Global, Variant::Local, Variant::Hybrid}) {
    OptimizeOptions options;
    options.variant = variant;
    const OptimizeResult a = optimize(uniform_random_points(300, 5), rule, options);
    const OptimizeResult b = optimize(uniform_random_points(300, 5), rule, options);
    const OptimizeResult c = optimize(uniform_random_points(300, 6), rule, options);
    EXPECT_EQ(a.points, b.points) << options.method();
    EXPECT_EQ(a.passes, b.passes);
    EXPECT_NE(a.points, c.points);
  }
}

TEST(Fpo, EdgeMindistsEqualBruteForceInBothCoverings) {
  // The stop rules read mindists off the Delaunay edges; at n = 5 CGAL is in
  // its 9-sheeted covering, at n = 500 in the 1-sheeted one.
  for (const std::uint32_t n : {5u, 500u}) {
    FarthestPointOptimizer optimizer(uniform_random_points(n, 2));
    for (int pass = 0; pass < 3; ++pass) {
      const EdgeMindists edges = optimizer.edge_mindists();
      const auto brute = fpo_test::brute_force_quality(interleaved(optimizer.points()), n);
      EXPECT_NEAR(edges.d_min, brute.d_min, 1e-15) << "n=" << n;
      EXPECT_NEAR(edges.d_avg, brute.d_avg, 1e-15) << "n=" << n;
      optimizer.run_pass();
    }
  }
}

TEST(Fpo, ConvergedRuleStopsAndImprovesOnMindistRule) {
  StopRule converged;
  converged.min_delta.reset();
  converged.converged_eps = 1e-6;
  const OptimizeResult result = optimize(uniform_random_points(256, 2), converged);
  EXPECT_TRUE(result.reason == StopReason::Converged || result.reason == StopReason::FixedPoint);
  EXPECT_LT(result.passes, converged.max_passes);
  EXPECT_GE(result.quality.delta_avg, 0.93);
}

TEST(Fpo, MaxPassesCapsTheRun) {
  StopRule capped;
  capped.max_passes = 3;
  const OptimizeResult result = optimize(uniform_random_points(500, 1), capped);
  EXPECT_EQ(result.passes, 3u);
  EXPECT_EQ(result.reason, StopReason::MaxPasses);
}

TEST(Fpo, RejectsBadStarts) {
  EXPECT_THROW(FarthestPointOptimizer(PointList{{0.5, 0.5}}), std::invalid_argument);
  EXPECT_THROW(FarthestPointOptimizer(PointList{{0.5, 0.5}, {1.0, 0.5}}), std::invalid_argument);
}

TEST(StopRule, ParamsAreCanonicalJson) {
  StopRule rule;
  const OptimizeOptions global;
  EXPECT_EQ(global.params_json(rule),
            R"({"max_passes":5000,"order":"index","stop_converged":null,"stop_mindist":0.925})");
  rule.converged_eps = 1e-9;
  rule.min_delta.reset();
  EXPECT_EQ(global.params_json(rule),
            R"({"max_passes":5000,"order":"index","stop_converged":1e-09,"stop_mindist":null})");
  EXPECT_EQ(global.method(), "fpo-global");
  OptimizeOptions hybrid;
  hybrid.variant = Variant::Hybrid;
  hybrid.order = VisitOrder::Hilbert;
  EXPECT_EQ(hybrid.method(), "fpo-hybrid");
  EXPECT_EQ(hybrid.params_json(StopRule{}),
            R"({"hybrid_switch":0.93,"max_passes":5000,"order":"hilbert","stop_converged":null,"stop_mindist":0.925})");
  EXPECT_THROW(parse_variant("nope"), std::invalid_argument);
}
