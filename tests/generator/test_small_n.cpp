// SPDX-License-Identifier: MIT
// Small n: the tiled engine (optimizer/tiled_optimizer.h) against brute force, and
// the restarts below the delta_X target (optimizer/restarts.h): valid,
// deterministic sets that reach the target, bookkeeping in the store, bad
// parameters refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "methods/set_method.h"
#include "optimizer/optimize.h"
#include "optimizer/restarts.h"
#include "optimizer/tiled_optimizer.h"
#include "support/brute_force.h"
#include "support/test_helpers.h"
#include "torus/random_points.h"

using namespace fpo::gen;

namespace {

// The radius of the largest empty circle of the points on the torus, by
// brute force over every triple of the points and their eight copies: a
// circumcircle with its centre in [0,1)^2 that no point (or copy) enters.
double brute_largest_empty_circle(const PointList& points) {
  PointList copies;
  for (const Point2& p : points)
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy) copies.push_back({p.x + dx, p.y + dy});
  double best = 0;
  for (std::size_t i = 0; i < copies.size(); ++i)
    for (std::size_t j = i + 1; j < copies.size(); ++j)
      for (std::size_t k = j + 1; k < copies.size(); ++k) {
        const Point2 a = copies[i], b = copies[j], c = copies[k];
        const double bx = b.x - a.x, by = b.y - a.y, cx = c.x - a.x, cy = c.y - a.y;
        const double d = 2 * (bx * cy - by * cx);
        if (std::fabs(d) < 1e-14) continue;
        const double b2 = bx * bx + by * by, c2 = cx * cx + cy * cy;
        const double ux = (cy * b2 - by * c2) / d, uy = (bx * c2 - cx * b2) / d;
        const Point2 centre{a.x + ux, a.y + uy};
        if (centre.x < 0 || centre.x >= 1 || centre.y < 0 || centre.y >= 1) continue;
        const double r2 = ux * ux + uy * uy;
        if (r2 <= best * best) continue;
        bool empty = true;
        for (const Point2& p : points)
          if (fpo_test::torus_distance2(p.x, p.y, centre.x, centre.y) < r2 * (1 - 1e-9)) {
            empty = false;
            break;
          }
        if (empty) best = std::sqrt(r2);
      }
  return best;
}

std::size_t distinct_points(const PointList& points) {
  std::set<std::pair<double, double>> seen;
  for (const Point2& p : points) seen.insert({p.x, p.y});
  return seen.size();
}

MethodOptions default_fpo() { return MethodOptions{}; }

}  // namespace

TEST(TiledEngine, EveryMoveKeepsInvariants) {
  for (const std::uint32_t n : {2u, 3u, 5u, 16u, 48u, 127u}) {
    TiledFarthestPointOptimizer optimizer(uniform_random_points(n, 11));
    ASSERT_EQ(optimizer.check_invariants(), "") << "n=" << n << " at the start";
    for (int pass = 0; pass < 3; ++pass)
      for (std::uint32_t i = 0; i < n; ++i) {
        optimizer.move_point(i);
        ASSERT_EQ(optimizer.check_invariants(), "") << "n=" << n << " pass " << pass << " point " << i;
      }
  }
}

// Each move goes to the largest empty circle of the torus without the
// point: its radius, by brute force, is the point's new mindist.
TEST(TiledEngine, MovesFillTheLargestEmptyCircle) {
  for (const std::uint32_t n : {4u, 7u, 10u}) {
    TiledFarthestPointOptimizer optimizer(uniform_random_points(n, 3));
    int moves = 0;
    for (int pass = 0; pass < 2; ++pass)
      for (std::uint32_t i = 0; i < n; ++i) {
        PointList others = optimizer.points();
        others.erase(others.begin() + i);
        const double largest = brute_largest_empty_circle(others);
        const MoveReport report = optimizer.move_point(i);
        if (!report.moved) {
          EXPECT_LE(largest, report.mindist_before * (1 + 1e-9)) << "n=" << n << " point " << i;
          continue;
        }
        ++moves;
        EXPECT_NEAR(report.mindist_after, largest, 1e-12) << "n=" << n << " point " << i;
        double nearest2 = 1e300;
        for (const Point2& p : others)
          nearest2 =
              std::min(nearest2, fpo_test::torus_distance2(p.x, p.y, optimizer.points()[i].x, optimizer.points()[i].y));
        EXPECT_NEAR(std::sqrt(nearest2), largest, 1e-12);
      }
    EXPECT_GT(moves, 0) << "n=" << n;
  }
}

TEST(TiledEngine, EdgeMindistsEqualBruteForce) {
  for (const std::uint32_t n : {2u, 9u, 50u}) {
    TiledFarthestPointOptimizer optimizer(uniform_random_points(n, 5));
    optimizer.run_pass();
    const EdgeMindists edges = optimizer.edge_mindists();
    const auto brute = fpo_test::brute_force_quality(interleaved(optimizer.points()), n);
    EXPECT_DOUBLE_EQ(edges.d_min, brute.d_min) << "n=" << n;
    EXPECT_NEAR(edges.d_avg, brute.d_avg, 1e-15) << "n=" << n;
  }
}

TEST(TiledEngine, CoincidentAndClusteredStartsLoseNoPoint) {
  PointList start(12, Point2{0.25, 0.75});
  for (std::size_t i = 6; i < start.size(); ++i) start[i] = {0.5 + 1e-9 * static_cast<double>(i), 0.5};
  TiledFarthestPointOptimizer optimizer(start);
  EXPECT_EQ(optimizer.counters().start_duplicates, 5u);
  EXPECT_EQ(distinct_points(optimizer.points()), start.size());
  for (int pass = 0; pass < 5; ++pass) optimizer.run_pass();
  EXPECT_EQ(optimizer.check_invariants(), "");
  EXPECT_EQ(distinct_points(optimizer.points()), start.size());
}

TEST(TiledEngine, RejectsBadStarts) {
  EXPECT_THROW(TiledFarthestPointOptimizer(PointList{{0.5, 0.5}}), std::invalid_argument);
  EXPECT_THROW(TiledFarthestPointOptimizer(PointList{{0.5, 0.5}, {1.0, 0.5}}), std::invalid_argument);
  EXPECT_THROW(TiledFarthestPointOptimizer(PointList{{0.5, 0.5}, {-0.1, 0.5}}), std::invalid_argument);
}

// Every n of the small range gives n distinct points in [0,1)^2 whose
// stored statistics are the exact ones; n >= 16 reaches the target.
TEST(SmallN, SetsAreValidAndReachTheTarget) {
  for (std::uint32_t n = 2; n <= 40; n += (n < 16 ? 1 : 3)) {
    const GeneratedSet set = generate_set(default_fpo(), n, 1);
    ASSERT_EQ(set.points.size(), n);
    EXPECT_EQ(distinct_points(set.points), n) << "n=" << n;
    for (const Point2& p : set.points) ASSERT_TRUE(p.x >= 0 && p.x < 1 && p.y >= 0 && p.y < 1);
    const auto brute = fpo_test::brute_force_quality(interleaved(set.points), n);
    EXPECT_EQ(set.quality.d_min, brute.d_min) << "n=" << n;
    if (n >= 16) {
      EXPECT_GE(set.quality.delta_min, 0.925) << "n=" << n;
      EXPECT_EQ(set.stop_reason, "mindist") << "n=" << n;
    }
  }
}

TEST(SmallN, ReachesTheTargetForSeveralSeedsAtKeyN) {
  for (const std::uint32_t n : {16u, 25u, 48u, 100u})
    for (std::uint64_t seed = 0; seed < 4; ++seed) {
      const GeneratedSet set = generate_set(default_fpo(), n, seed);
      EXPECT_GE(set.quality.delta_min, 0.925) << "n=" << n << " seed=" << seed;
      EXPECT_EQ(set.stop_reason, "mindist");
      EXPECT_LE(set.best_attempt, set.restarts);
    }
}

TEST(SmallN, SameSeedSameBitsDifferentSeedDifferentSet) {
  for (const std::uint32_t n : {5u, 17u, 48u}) {
    const GeneratedSet a = generate_set(default_fpo(), n, 7), b = generate_set(default_fpo(), n, 7);
    EXPECT_EQ(a.points, b.points) << "n=" << n;
    EXPECT_EQ(a.passes, b.passes);
    EXPECT_EQ(a.restarts, b.restarts);
    EXPECT_NE(a.points, generate_set(default_fpo(), n, 8).points);
  }
}

// Without restarts a run that stops short stays short; with them it goes on
// from the first attempt, whose passes it counts, and keeps the best.
TEST(SmallN, RestartsContinueRunsThatStopShort) {
  MethodOptions off = default_fpo();
  off.restarts.max_restarts = 0;
  int short_runs = 0;
  for (std::uint64_t seed = 0; seed < 16 && short_runs < 2; ++seed) {
    const GeneratedSet single = generate_set(off, 48, seed);
    if (single.stop_reason == "mindist") continue;
    ++short_runs;
    const GeneratedSet restarted = generate_set(default_fpo(), 48, seed);
    EXPECT_GE(restarted.restarts, 1u) << "seed " << seed;
    EXPECT_GE(restarted.quality.delta_min, 0.925) << "seed " << seed;
    EXPECT_GT(restarted.quality.delta_min, single.quality.delta_min);
  }
  EXPECT_GT(short_runs, 0) << "no seed of n = 48 stops short without restarts any more; pick another n";
}

TEST(SmallN, UnreachableTargetsEndWithinTheBudget) {
  // n = 3: every seed and attempt ends at the same arrangement, delta_X 0.8344.
  MethodOptions options = default_fpo();
  options.restarts.max_restarts = 5;
  const GeneratedSet set = generate_set(options, 3, 0);
  EXPECT_EQ(set.stop_reason, "restart-budget");
  EXPECT_EQ(set.restarts, 5u);
  EXPECT_NEAR(set.quality.delta_min, 0.8344, 1e-3);
  options.restarts.max_restarts = 1000;
  const GeneratedSet patient = generate_set(options, 3, 0);
  EXPECT_EQ(patient.restarts, kRestartPatience);  // no attempt improves on the first
}

TEST(SmallN, SetsBelowThePromisedNRestartAtMostTheirCap) {
  // n = 10: no seed reaches 0.925, and the best delta_X creeps up attempt
  // after attempt (up to 44 restarts before the cap).
  MethodOptions options = default_fpo();
  options.restarts.max_restarts = 1000;
  for (std::uint64_t seed = 0; seed < 4; ++seed) {
    const GeneratedSet set = generate_set(options, 10, seed);
    EXPECT_EQ(set.stop_reason, "restart-budget") << "seed " << seed;
    EXPECT_LE(set.restarts, kMaxRestartsBelowPromise) << "seed " << seed;
  }
}

TEST(SmallN, ParamsNameTheRestartPolicyOnlyWhenItApplies) {
  MethodOptions options = default_fpo();
  const std::string before = R"({"max_passes":5000,"order":"index","stop_converged":null,"stop_mindist":0.925})";
  EXPECT_EQ(options.params_json(kRestartMaxN),
            R"({"max_passes":5000,"order":"index","restart_shake":0.5,"restarts":64,"stall_passes":12,)"
            R"("stop_converged":null,"stop_mindist":0.925})");
  EXPECT_EQ(options.params_json(2), options.params_json(kRestartMaxN));
  EXPECT_EQ(options.params_json(kRestartMaxN + 1), before);  // sets of larger n keep their params
  options.restarts.max_restarts = 0;
  EXPECT_EQ(options.params_json(16), before);
  options.restarts.max_restarts = 64;
  options.rule.min_delta.reset();
  options.rule.converged_eps = 1e-9;
  EXPECT_EQ(options.params_json(16),
            R"({"max_passes":5000,"order":"index","stop_converged":1e-09,"stop_mindist":null})");
}

// Below n = 128 the small-n engine searches globally on its own
// triangulations: a local or hybrid variant, or CGAL's triangulation, would
// be ignored there, so they are refused with the reason (and a stored
// method name always names the moves that made the set).
TEST(SmallN, OptionsTheSmallNEngineCannotHonourAreRefused) {
  auto refusal = [](std::uint32_t n, const MethodOptions& options) -> std::string {
    try {
      options.check_n(n);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  MethodOptions options;
  for (const Variant variant : {Variant::Local, Variant::Hybrid}) {
    options.fpo.variant = variant;
    EXPECT_NE(refusal(64, options).find("searches globally only"), std::string::npos) << refusal(64, options);
    EXPECT_EQ(refusal(128, options), "") << "FpoEngine makes local moves from n = 128";
    EXPECT_THROW(optimize(uniform_random_points(64, 0), StopRule{}, options.fpo), std::invalid_argument);
    for (const SetMethod method : {SetMethod::FpoNrooks, SetMethod::FpoClamped}) {
      MethodOptions stratified = options;
      stratified.method = method;
      EXPECT_NE(refusal(64, stratified), "") << "the FPO stage is the same run";
    }
  }
  options.fpo.variant = Variant::Global;
  EXPECT_EQ(refusal(2, options), "");
  EXPECT_EQ(refusal(127, options), "");
  options.fpo.triangulation = TriangulationKind::Cgal;
  EXPECT_NE(refusal(127, options).find("--triangulation cgal"), std::string::npos);
  EXPECT_EQ(refusal(128, options), "");
  options.fpo.triangulation = TriangulationKind::Flat;
  // Strips order local passes; the global variant has none at any n.
  options.fpo.order = VisitOrder::Strips;
  EXPECT_NE(refusal(64, options).find("--order strips"), std::string::npos);
  EXPECT_NE(refusal(4096, options).find("--order strips"), std::string::npos);
  options.fpo.variant = Variant::Hybrid;
  EXPECT_EQ(refusal(4096, options), "");
  // Baselines take no FPO option.
  MethodOptions random;
  random.method = SetMethod::Random;
  random.fpo.variant = Variant::Local;
  EXPECT_EQ(refusal(16, random), "");
}

// From n = 128 CGAL's periodic triangulation is honoured for the default
// variant too (FpoEngine instead of the small-n engine), and makes the same
// sets as the flat triangulation.
TEST(SmallN, CgalTriangulationRunsFrom128WithTheSameSets) {
  OptimizeOptions flat, cgal;
  cgal.triangulation = TriangulationKind::Cgal;
  EXPECT_EQ(choose_engine(200, flat), Engine::SmallN);
  EXPECT_EQ(choose_engine(200, cgal), Engine::Fpo);
  EXPECT_EQ(choose_engine(127, cgal), Engine::SmallN);
  const RestartPolicy policy;
  for (const std::uint32_t n : {128u, 171u}) {
    const PointList start = uniform_random_points(n, 1);
    const RestartedResult a = optimize_with_restarts(start, 1, StopRule{}, flat, policy);
    const RestartedResult b = optimize_with_restarts(start, 1, StopRule{}, cgal, policy);
    EXPECT_EQ(a.best.points, b.best.points) << "n=" << n;
    EXPECT_EQ(a.passes, b.passes);
    EXPECT_EQ(a.restarts, b.restarts);
  }
}
