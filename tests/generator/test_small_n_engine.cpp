// SPDX-License-Identifier: MIT
// The small-n engine (optimizer/small_n_engine.h): the flat torus
// triangulation under its small-circle condition, with the tiled engine where
// that does not hold. Delaunay after every move (exact local checks, and
// empty circles by brute force), the tiled engine's moves, hand-overs both
// ways, and refusals that change nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "optimizer/farthest_point_optimizer.h"
#include "optimizer/flat_optimizer.h"
#include "optimizer/fpo_engine.h"
#include "optimizer/optimize.h"
#include "optimizer/small_n_engine.h"
#include "optimizer/tiled_optimizer.h"
#include "support/brute_force.h"
#include "support/empty_circles.h"
#include "torus/random_points.h"
#include "triangulation/torus_predicates.h"
#include "triangulation/torus_triangulation.h"

using namespace fpo::gen;
using fpo_test::brute_force_empty_circles;

namespace {

// The largest circle of a flat triangulation and the brute-force nearest
// distance from its centre: an empty circle has no point closer than its radius.
void expect_largest_circle_empty(const TorusTriangulation& t) {
  double r2 = -1;
  Point2 centre{};
  for (std::uint32_t f = 0; f < t.face_capacity(); ++f) {
    if (!t.face_alive(f)) continue;
    const TorusCircle c = t.circle(f);
    if (c.radius2 > r2) {
      r2 = c.radius2;
      centre = {wrap01(c.center.x), wrap01(c.center.y)};
    }
  }
  double nearest2 = 1e300;
  for (const Point2& p : t.points())
    nearest2 = std::min(nearest2, fpo_test::torus_distance2(p.x, p.y, centre.x, centre.y));
  EXPECT_NEAR(std::sqrt(nearest2), std::sqrt(r2), 1e-12);
}

}  // namespace

TEST(SmallNEngine, EveryMoveIsDelaunayByBruteForce) {
  std::uint64_t flat_moves = 0;
  for (const std::uint32_t n : {8u, 10u, 12u, 16u, 17u, 24u, 32u})
    for (std::uint64_t seed = 0; seed < 2; ++seed) {
      SmallNEngine engine(uniform_random_points(n, seed));
      ASSERT_EQ(engine.check_invariants(), "") << "n=" << n << " at the start";
      for (int pass = 0; pass < 8; ++pass) {
        for (std::uint32_t i = 0; i < n; ++i) {
          engine.move_point(i);
          ASSERT_EQ(engine.check_invariants(), "")
              << "n=" << n << " seed " << seed << " pass " << pass << " point " << i;
          if (engine.on_flat()) {
            ASSERT_EQ(brute_force_empty_circles(engine.flat()->triangulation()), "")
                << "n=" << n << " seed " << seed << " pass " << pass << " point " << i;
            expect_largest_circle_empty(engine.flat()->triangulation());
          }
        }
        // What run_pass does after its moves: the hand-over to flat.
        engine.run_pass(std::vector<std::uint32_t>{});
        ASSERT_EQ(engine.check_invariants(), "");
      }
      flat_moves += engine.counters().flat_moves;
    }
  EXPECT_GT(flat_moves, 0u);
}

// Up to rounding the flat triangulation makes the moves of the tiled engine
// (the same largest empty circles of the torus).
TEST(SmallNEngine, MakesTheTiledEnginesMoves) {
  for (const std::uint32_t n : {10u, 12u, 16u, 24u, 48u, 100u, 127u})
    for (std::uint64_t seed = 0; seed < 2; ++seed) {
      const PointList start = uniform_random_points(n, seed);
      SmallNEngine engine(start);
      TiledFarthestPointOptimizer tiled(start);
      for (int pass = 0; pass < 4; ++pass) {
        for (std::uint32_t i = 0; i < n; ++i) {
          const MoveReport a = engine.move_point(i), b = tiled.move_point(i);
          ASSERT_EQ(a.moved, b.moved) << "n=" << n << " seed " << seed << " pass " << pass << " point " << i;
          ASSERT_NEAR(a.mindist_after, b.mindist_after, 1e-12);
          ASSERT_NEAR(engine.points()[i].x, tiled.points()[i].x, 1e-12);
          ASSERT_NEAR(engine.points()[i].y, tiled.points()[i].y, 1e-12);
        }
        engine.run_pass(std::vector<std::uint32_t>{});
        tiled.end_pass();
      }
      if (n >= 12) {
        EXPECT_GT(engine.counters().flat_moves, 0u) << "n=" << n << " never ran on the flat triangulation";
      }
      const EdgeMindists a = engine.edge_mindists(), b = tiled.edge_mindists();
      EXPECT_NEAR(a.d_min, b.d_min, 1e-12);
      EXPECT_NEAR(a.d_avg, b.d_avg, 1e-12);
    }
}

// From n = 128 the default variant runs on the small-n engine
// (choose_engine): it starts on the flat triangulation and makes
// FpoEngine's moves bit for bit, so the sets are those of before.
TEST(SmallNEngine, MakesFpoEnginesMovesFrom128To256) {
  auto engine_for = [](std::size_t n, Variant variant) {
    OptimizeOptions options;
    options.variant = variant;
    return choose_engine(n, options);
  };
  EXPECT_EQ(engine_for(256, Variant::Global), Engine::SmallN);
  EXPECT_EQ(engine_for(257, Variant::Global), Engine::Fpo);
  EXPECT_EQ(engine_for(128, Variant::Local), Engine::Fpo);
  EXPECT_EQ(engine_for(200, Variant::Hybrid), Engine::Fpo);
  EXPECT_EQ(engine_for(127, Variant::Local), Engine::SmallN);
  for (const std::uint32_t n : {128u, 161u, 200u, 256u})
    for (std::uint64_t seed = 0; seed < 2; ++seed) {
      const PointList start = uniform_random_points(n, seed);
      SmallNEngine engine(start);
      FpoEngine reference(start, SearchScope::Global);
      ASSERT_TRUE(engine.on_flat()) << "n=" << n;
      for (int pass = 0; pass < 10; ++pass) {
        for (std::uint32_t i = 0; i < n; ++i) {
          const MoveReport a = engine.move_point(i), b = reference.move_point(i);
          ASSERT_EQ(a.moved, b.moved) << "n=" << n << " seed " << seed << " pass " << pass << " point " << i;
          ASSERT_EQ(a.mindist_after, b.mindist_after);
          ASSERT_EQ(engine.points()[i], reference.points()[i]);
        }
        engine.run_pass(std::vector<std::uint32_t>{});
        ASSERT_EQ(engine.check_invariants(), "") << "n=" << n << " pass " << pass;
        if (pass % 5 == 4) {
          ASSERT_EQ(brute_force_empty_circles(engine.flat()->triangulation()), "") << "n=" << n << " pass " << pass;
        }
      }
      EXPECT_EQ(engine.counters().to_tiled, 0u) << "n=" << n;
      EXPECT_EQ(engine.points(), reference.points());
    }
}

// A clustered start is far from the small-circle condition: the tiled engine
// runs until the points have spread, then the flat triangulation takes over.
TEST(SmallNEngine, HandsOverToFlatOnceThePointsSpread) {
  PointList start = uniform_random_points(32, 4);
  for (Point2& p : start) p = {0.2 * p.x, 0.2 * p.y};
  SmallNEngine engine(start);
  EXPECT_FALSE(engine.on_flat());
  for (int pass = 0; pass < 10 && !engine.on_flat(); ++pass) engine.run_pass();
  EXPECT_TRUE(engine.on_flat());
  EXPECT_EQ(engine.counters().to_flat, 1u);
  for (int pass = 0; pass < 3; ++pass) engine.run_pass();
  EXPECT_EQ(engine.check_invariants(), "");
  EXPECT_EQ(brute_force_empty_circles(engine.flat()->triangulation()), "");
}

// Small n hands back to the tiled engine in the moves the flat triangulation
// refuses; the runs stay valid and match a tiled run.
TEST(SmallNEngine, HandsBackToTiledWhereFlatRefuses) {
  std::uint32_t to_tiled = 0;
  for (const std::uint32_t n : {9u, 10u, 11u})
    for (std::uint64_t seed = 0; seed < 8; ++seed) {
      const PointList start = uniform_random_points(n, seed);
      SmallNEngine engine(start);
      TiledFarthestPointOptimizer tiled(start);
      for (int pass = 0; pass < 10; ++pass) {
        engine.run_pass();
        tiled.run_pass();
        ASSERT_EQ(engine.check_invariants(), "") << "n=" << n << " seed " << seed << " pass " << pass;
      }
      to_tiled += engine.counters().to_tiled;
      for (std::uint32_t i = 0; i < n; ++i) {
        EXPECT_NEAR(engine.points()[i].x, tiled.points()[i].x, 1e-9) << "n=" << n << " seed " << seed;
        EXPECT_NEAR(engine.points()[i].y, tiled.points()[i].y, 1e-9) << "n=" << n << " seed " << seed;
      }
    }
  EXPECT_GT(to_tiled, 0u) << "no run handed back: pick smaller n";
}

// With a circle of radius >= 1/4 the small-circle flat triangulation refuses
// a move before changing anything.
TEST(SmallNEngine, FlatRefusesLargeCirclesWithoutChange) {
  // Three columns of three points, the middle column missing a point: a big hole.
  PointList points;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (!(i == 1 && j == 1)) points.push_back({0.05 + i / 3.0 + 0.01 * j, 0.1 + j / 3.0 + 0.003 * i});
  TiledFarthestPointOptimizer tiled(points);
  std::vector<TorusFace> faces;
  ASSERT_TRUE(tiled.export_faces(faces));
  FlatOptimizer flat(tiled.points(), faces, SearchScope::Global, TorusTriangulation::Validity::SmallCircles);
  ASSERT_EQ(flat.check_invariants(), "");
  ASSERT_GE(flat.largest_radius2_bound(), FlatOptimizer::kSmallCircleLimit2);
  const PointList before = flat.points();
  EXPECT_THROW(flat.move_point(0), FlatOptimizer::LeavesValidity);
  EXPECT_EQ(flat.points(), before);
  EXPECT_EQ(flat.check_invariants(), "");
  EXPECT_THROW(FlatOptimizer(tiled.points(), faces, SearchScope::Local, TorusTriangulation::Validity::SmallCircles),
               std::invalid_argument);
}

TEST(SmallNEngine, TiledStartWithAMarginKeepsInvariants) {
  const PointList start = uniform_random_points(40, 2);
  TiledFarthestPointOptimizer wide(start);
  for (int pass = 0; pass < 5; ++pass) wide.run_pass();
  // A margin below what it needs grows at once; moves match the wide engine's.
  for (const double margin : {0.2, 0.5, 1.0}) {
    TiledFarthestPointOptimizer narrow(wide.points(), margin);
    EXPECT_EQ(narrow.check_invariants(), "") << "margin " << margin;
    TiledFarthestPointOptimizer copy(wide.points());
    for (std::uint32_t i = 0; i < 40; ++i) {
      const MoveReport a = narrow.move_point(i), b = copy.move_point(i);
      ASSERT_EQ(a.moved, b.moved);
      ASSERT_NEAR(narrow.points()[i].x, copy.points()[i].x, 1e-12);
      ASSERT_NEAR(narrow.points()[i].y, copy.points()[i].y, 1e-12);
      ASSERT_EQ(narrow.check_invariants(), "");
    }
  }
  PointList repeated = start;
  repeated[1] = repeated[0];
  EXPECT_THROW(TiledFarthestPointOptimizer(repeated, 0.5), std::invalid_argument);
  EXPECT_NO_THROW(TiledFarthestPointOptimizer(repeated, 1.0));
}

// Once the set is spread, the flat triangulation's global search runs in its
// bound mode (no heap: a hole circle above the bound of every other face is
// the top, else a scan): the same moves as CGAL's queue, move by move.
TEST(FlatBoundMode, MakesCgalsMovesMoveByMove) {
  for (const std::uint32_t n : {256u, 400u}) {
    const PointList start = uniform_random_points(n, 1);
    FarthestPointOptimizer cgal(start, SearchScope::Global);
    std::vector<TorusFace> faces;
    ASSERT_TRUE(cgal.export_faces(faces));
    FlatOptimizer flat(cgal.points(), faces, SearchScope::Global);
    for (int pass = 0; pass < 25; ++pass)
      for (std::uint32_t i = 0; i < n; ++i) {
        const MoveReport a = cgal.move_point(i), b = flat.move_point(i);
        ASSERT_EQ(a.moved, b.moved) << "n=" << n << " pass " << pass << " point " << i;
        ASSERT_EQ(a.mindist_after, b.mindist_after);
        ASSERT_EQ(cgal.points()[i], flat.points()[i]);
        if (i % 16 == 0) {
          ASSERT_EQ(flat.check_invariants(), "") << "n=" << n << " pass " << pass << " point " << i;
        }
      }
    EXPECT_GT(flat.counters().bound_moves, 5u * n) << "n=" << n << ": bound mode hardly used";
    EXPECT_GT(flat.counters().hole_choices, 20u * n);
    EXPECT_EQ(flat.points(), cgal.points());
  }
}

// The flat engine starts from a plain Delaunay triangulation of the points
// and their copies within a margin from empty_circle_radius_bound(): the
// same triangulation as CGAL's periodic one.
TEST(FlatStart, FromTheTiledTriangulationEqualsCgals) {
  for (const std::uint32_t n : {128u, 256u, 1024u})
    for (std::uint64_t seed = 0; seed < 3; ++seed) {
      const PointList start = uniform_random_points(n, seed);
      const FpoEngine engine(start, SearchScope::Global);
      ASSERT_NE(engine.flat(), nullptr) << "n=" << n;
      const FarthestPointOptimizer cgal(start, SearchScope::Global);
      std::vector<TorusFace> faces;
      ASSERT_TRUE(cgal.export_faces(faces));
      EXPECT_EQ(engine.flat()->triangulation().edges(), TorusTriangulation::edges_of(faces)) << "n=" << n;
      EXPECT_EQ(engine.check_invariants(), "");
    }
}

TEST(FlatStart, EmptyCircleBoundHolds) {
  for (const std::uint32_t n : {16u, 64u, 300u})
    for (std::uint64_t seed = 0; seed < 4; ++seed) {
      TiledFarthestPointOptimizer tiled(uniform_random_points(n, seed));
      std::vector<TorusFace> faces;
      const double bound = empty_circle_radius_bound(tiled.points());
      ASSERT_TRUE(tiled.export_faces(faces));
      FlatOptimizer flat(tiled.points(), faces, SearchScope::Global, TorusTriangulation::Validity::OneSheet);
      EXPECT_LT(std::sqrt(flat.largest_radius2_bound()), bound) << "n=" << n << " seed " << seed;
    }
  EXPECT_EQ(empty_circle_radius_bound(PointList{{0.1, 0.1}, {0.6, 0.6}}), 1.0);
}

// The block bound (empty_circle_radius_bound) holds against the largest empty
// circle of the tiled engine with all nine copies, on random, clustered and
// lattice-like sets, and is tighter than the full-grid bound on random sets.
TEST(FlatStart, BlockBoundHoldsAndIsTighterThanTheFullGrids) {
  double block_sum = 0, grid_sum = 0;
  for (const std::uint32_t n : {2u, 3u, 5u, 9u, 16u, 40u, 64u, 128u, 200u, 256u, 700u})
    for (std::uint64_t seed = 0; seed < 4; ++seed)
      for (int shape = 0; shape < 3; ++shape) {
        PointList points = uniform_random_points(n, seed);
        if (shape == 1)  // clustered: a few points spread over the square
          for (std::size_t i = 0; i < points.size(); ++i)
            if (i % 8 != 0) points[i] = {0.3 * points[i].x, 0.3 * points[i].y};
        if (shape == 2)  // a jittered lattice
          for (std::size_t i = 0; i < points.size(); ++i) {
            const auto k = static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(n))));
            points[i] = {(static_cast<double>(i % k) + 0.5 + 0.2 * (points[i].x - 0.5)) / static_cast<double>(k),
                         (static_cast<double>(i / k) + 0.5 + 0.2 * (points[i].y - 0.5)) / static_cast<double>(k)};
          }
        const TiledFarthestPointOptimizer tiled(points);
        const double largest = tiled.largest_circle_radius();
        const double block = empty_circle_radius_bound(points), grid = full_grid_radius_bound(points);
        EXPECT_GT(block, largest) << "n=" << n << " seed " << seed << " shape " << shape;
        EXPECT_GT(grid, largest) << "n=" << n << " seed " << seed << " shape " << shape;
        if (shape == 0 && n >= 64) {
          block_sum += block;
          grid_sum += grid;
        }
      }
  EXPECT_LT(block_sum, 0.85 * grid_sum) << "the block bound should be clearly tighter on random sets";
}

// A start straight on the flat triangulation (plain_torus_faces with the
// block bound's margin, no tiled engine): CGAL's periodic triangulation,
// empty circles by brute force; a margin too small or repeated points are
// refused or caught by the exact check, never taken.
TEST(FlatStart, SmallNEngineStartsFlatFromPlainFaces) {
  for (const std::uint32_t n : {64u, 100u, 128u, 200u, 256u})
    for (std::uint64_t seed = 0; seed < 2; ++seed) {
      const PointList start = uniform_random_points(n, seed);
      const SmallNEngine engine(start);
      ASSERT_TRUE(engine.on_flat()) << "n=" << n << " seed " << seed;
      EXPECT_EQ(engine.counters().to_flat, 1u);
      const FarthestPointOptimizer cgal(start, SearchScope::Global);
      std::vector<TorusFace> faces;
      ASSERT_TRUE(cgal.export_faces(faces));
      EXPECT_EQ(engine.flat()->triangulation().edges(), TorusTriangulation::edges_of(faces)) << "n=" << n;
      EXPECT_EQ(engine.check_invariants(), "");
      EXPECT_EQ(brute_force_empty_circles(engine.flat()->triangulation()), "") << "n=" << n;

      // Too small a margin: no faces, or faces the exact check refuses.
      std::vector<TorusFace> thin;
      if (plain_torus_faces(start, 0.02, thin)) {
        try {
          const TorusTriangulation t(start, thin, TorusTriangulation::Validity::SmallCircles);
          EXPECT_NE(t.check(), "") << "n=" << n << ": a margin of 0.02 cannot show every face";
        } catch (const std::invalid_argument&) {
        }
      }
    }
  PointList repeated = uniform_random_points(100, 1);
  repeated[7] = repeated[3];
  std::vector<TorusFace> faces;
  EXPECT_FALSE(plain_torus_faces(repeated, 0.5, faces));
  EXPECT_TRUE(faces.empty());
  EXPECT_FALSE(plain_torus_faces(uniform_random_points(100, 1), 1.0, faces));
  // The engine still starts (tiled, which spreads the repeat) and hands over.
  SmallNEngine engine(repeated);
  EXPECT_EQ(engine.check_invariants(), "");
}
