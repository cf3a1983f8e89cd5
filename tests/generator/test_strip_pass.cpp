// SPDX-License-Identifier: MIT
// Strip passes (optimizer/strip_pass.h): the same bits on any number of
// threads, zone moves that leave every other zone's faces alone, each point
// tried once a pass, and the quality of index-order passes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "optimizer/flat_optimizer.h"
#include "optimizer/fpo_engine.h"
#include "optimizer/optimize.h"
#include "optimizer/strip_pass.h"
#include "torus/random_points.h"

namespace {

using namespace fpo::gen;

bool same_bits(const PointList& a, const PointList& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Point2)) == 0;
}

// A spread set in the flat triangulation, local scope: global passes first,
// as the hybrid variant does before it turns local.
std::unique_ptr<FpoEngine> spread_engine(std::uint32_t n, std::uint64_t seed) {
  auto engine = std::make_unique<FpoEngine>(uniform_random_points(n, seed), SearchScope::Global);
  for (int i = 0; i < 12; ++i) engine->run_pass();
  engine->set_scope(SearchScope::Local);
  return engine;
}

TEST(StripPass, StripCountDependsOnNOnly) {
  EXPECT_EQ(strip_count(128), 2u);
  EXPECT_EQ(strip_count(4096), 4u);
  EXPECT_EQ(strip_count(65536), 16u);
  EXPECT_EQ(strip_count(1u << 24), 32u);
}

TEST(StripPass, SameBitsOnEveryThreadCount) {
  for (const std::uint32_t n : {512u, 4096u}) {
    PointList reference;
    for (const unsigned threads : {1u, 2u, 3u, 5u}) {
      auto engine = spread_engine(n, 7);
      for (int pass = 0; pass < 4; ++pass) {
        engine->run_strip_pass(threads);
        ASSERT_EQ(engine->check_invariants(), "") << "n " << n << " threads " << threads << " pass " << pass;
      }
      ASSERT_TRUE(engine->on_flat());
      if (threads == 1)
        reference = engine->points();
      else
        EXPECT_TRUE(same_bits(engine->points(), reference)) << "n " << n << " threads " << threads;
    }
  }
}

TEST(StripPass, TriesEveryPointOnceAPassAndDefersOnlyNearTheBorders) {
  const std::uint32_t n = 4096;
  auto engine = spread_engine(n, 3);
  FlatOptimizer& flat = const_cast<FlatOptimizer&>(*engine->flat());
  StripPass strips(flat, 2);
  for (int pass = 0; pass < 3; ++pass) {
    const std::uint64_t tried_before = flat.counters().moves_tried;
    std::size_t moved = 0;
    const std::vector<std::uint32_t> left = strips.run(flat, moved);
    for (const std::uint32_t i : left) flat.move_point(i);
    EXPECT_EQ(flat.counters().moves_tried - tried_before, n) << "pass " << pass;
    EXPECT_TRUE(std::is_sorted(left.begin(), left.end()));
    // Phase 1 defers the points within a few spacings of the 4 strips'
    // borders; phase 2's strips hold them in their middles.
    EXPECT_LT(strips.deferred_after_first(), n / 2) << "pass " << pass;
    EXPECT_LT(strips.deferred_after_second(), n / 100) << "pass " << pass;
    EXPECT_EQ(flat.check_invariants(), "");
  }
}

// One zone's moves change no face outside the zone and no point outside
// its strip (what lets the strips run at once).
TEST(StripPass, ZoneMovesLeaveOtherZonesAlone) {
  const std::uint32_t n = 2048;
  auto engine = spread_engine(n, 11);
  FlatOptimizer& flat = const_cast<FlatOptimizer&>(*engine->flat());
  const TorusTriangulation& tri = flat.triangulation();
  const std::uint32_t strips = strip_count(n);
  std::vector<std::uint32_t> strip_of(n), zone_of(tri.face_capacity(), 0xffffffffu);
  for (std::uint32_t i = 0; i < n; ++i) strip_of[i] = static_cast<std::uint32_t>(flat.points()[i].x * strips);
  for (std::uint32_t f = 0; f < tri.face_capacity(); ++f) {
    if (!tri.face_alive(f)) continue;
    const std::uint32_t s = strip_of[tri.vertex(f, 0)];
    if (strip_of[tri.vertex(f, 1)] == s && strip_of[tri.vertex(f, 2)] == s) zone_of[f] = s;
  }
  const std::uint32_t own = 1;
  struct Corner {
    std::uint32_t v;
    TorusOffset o;
  };
  std::vector<Corner> before;
  for (std::uint32_t f = 0; f < tri.face_capacity(); ++f)
    for (int i = 0; i < 3; ++i) before.push_back({tri.vertex(f, i), tri.offset(f, i)});
  const PointList points_before = flat.points();
  FlatOptimizer::ZoneScratch scratch = flat.make_zone_scratch();
  const TorusTriangulation::Zone zone{zone_of.data(), own};
  std::size_t moved = 0, deferred = 0;
  for (std::uint32_t i = 0; i < n; ++i) {
    if (strip_of[i] != own) continue;
    const FlatOptimizer::ZoneMove result = flat.move_point_in_zone(i, zone, scratch);
    moved += result == FlatOptimizer::ZoneMove::Moved ? 1 : 0;
    deferred += result == FlatOptimizer::ZoneMove::Deferred ? 1 : 0;
  }
  EXPECT_GT(moved, 0u);
  EXPECT_GT(deferred, 0u);  // the strip's border points
  EXPECT_EQ(tri.face_capacity() * 3, before.size()) << "zone moves never grow the arrays";
  for (std::uint32_t f = 0; f < tri.face_capacity(); ++f) {
    if (zone_of[f] == own) continue;
    for (int i = 0; i < 3; ++i) {
      EXPECT_EQ(tri.vertex(f, i), before[3 * f + i].v) << "face " << f;
      EXPECT_TRUE(tri.offset(f, i) == before[3 * f + i].o) << "face " << f;
    }
  }
  for (std::uint32_t i = 0; i < n; ++i)
    if (strip_of[i] != own) {
      EXPECT_TRUE(std::memcmp(&flat.points()[i], &points_before[i], sizeof(Point2)) == 0) << "point " << i;
    }
  EXPECT_EQ(flat.check_invariants(), "");
}

TEST(StripPass, ReachesTheTargetLikeIndexOrder) {
  StopRule rule;
  OptimizeOptions options;
  options.variant = Variant::Hybrid;
  options.order = VisitOrder::Strips;
  options.threads = 2;
  for (const std::uint64_t seed : {0u, 1u}) {
    const OptimizeResult result = optimize(uniform_random_points(1024, seed), rule, options);
    EXPECT_EQ(result.reason, StopReason::MindistReached) << "seed " << seed;
    EXPECT_GE(result.quality.delta_min, 0.925);
    EXPECT_GE(result.quality.delta_avg, 0.930);
  }
  EXPECT_NE(options.params_json(rule).find("\"order\":\"strips\""), std::string::npos);
  EXPECT_EQ(options.params_json(rule).find("threads"), std::string::npos) << "threads change no bit";
}

}  // namespace
