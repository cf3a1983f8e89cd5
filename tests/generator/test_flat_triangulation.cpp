// SPDX-License-Identifier: MIT
// The flat torus triangulation against CGAL's periodic Delaunay
// triangulation: Delaunay after every move (by local checks and by brute
// force), the same edges, the same moves, the same sets.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "optimizer/farthest_point_optimizer.h"
#include "optimizer/flat_optimizer.h"
#include "optimizer/fpo_engine.h"
#include "optimizer/optimize.h"
#include "support/empty_circles.h"
#include "torus/random_points.h"
#include "triangulation/torus_predicates.h"
#include "triangulation/torus_triangulation.h"

using namespace fpo::gen;
using fpo_test::brute_force_empty_circles;

namespace {

std::vector<TorusTriangulation::Edge> cgal_edges(const FarthestPointOptimizer& cgal) {
  std::vector<TorusFace> faces;
  EXPECT_TRUE(cgal.export_faces(faces));
  return TorusTriangulation::edges_of(faces);
}

// Runs the flat and the CGAL optimizer in lockstep and compares after every move.
void expect_same_moves(std::uint32_t n, std::uint64_t seed, SearchScope scope, int passes, bool brute_force) {
  const PointList start = uniform_random_points(n, seed);
  FarthestPointOptimizer cgal(start, scope);
  std::vector<TorusFace> faces;
  ASSERT_TRUE(cgal.export_faces(faces)) << "start not in the 1-sheeted covering";
  FlatOptimizer flat(cgal.points(), faces, scope);
  ASSERT_EQ(flat.check_invariants(), "");
  for (int pass = 0; pass < passes; ++pass)
    for (std::uint32_t i = 0; i < n; ++i) {
      const MoveReport a = cgal.move_point(i), b = flat.move_point(i);
      ASSERT_EQ(a.moved, b.moved) << "pass " << pass << " point " << i;
      ASSERT_EQ(a.mindist_before, b.mindist_before);
      ASSERT_EQ(a.mindist_after, b.mindist_after);
      ASSERT_EQ(cgal.points()[i], flat.points()[i]);
      ASSERT_EQ(flat.check_invariants(), "") << "pass " << pass << " point " << i;
      ASSERT_EQ(flat.triangulation().edges(), cgal_edges(cgal)) << "pass " << pass << " point " << i;
      if (brute_force) {
        ASSERT_EQ(brute_force_empty_circles(flat.triangulation()), "");
      }
    }
  EXPECT_EQ(flat.points(), cgal.points());
  EXPECT_EQ(flat.edge_mindists().d_min, cgal.edge_mindists().d_min);
  EXPECT_EQ(flat.edge_mindists().d_avg, cgal.edge_mindists().d_avg);
  EXPECT_EQ(flat.counters().moves_made, cgal.counters().moves_made);
}

}  // namespace

TEST(TorusPredicates, AreExactAcrossOffsets) {
  // A tiny x loses its bits when translated in floating point; the exact
  // predicate still sees (1e-30 + 1, 0), (1, 1), (0, 0) as a left turn.
  const Point2 tiny{1e-30, 0}, origin{0, 0};
  EXPECT_EQ(torus_orientation(tiny, origin, origin, {1, 0}, {1, 1}, {0, 0}), 1);
  EXPECT_EQ(torus_orientation(origin, origin, origin, {1, 0}, {1, 1}, {0, 0}), 1);
  EXPECT_EQ(torus_orientation(origin, origin, origin, {0, 0}, {1, 1}, {2, 2}), 0);
  // The unit square's corners are cocircular; the centre region is inside.
  const Point2 p{0, 0}, c{0.5, 0.5};
  EXPECT_EQ(torus_side_of_circle(p, p, p, p, {0, 0}, {1, 0}, {1, 1}, {0, 1}), 0);
  EXPECT_EQ(torus_side_of_circle(p, p, p, c, {0, 0}, {1, 0}, {1, 1}, {0, 0}), 1);
  EXPECT_EQ(torus_side_of_circle(p, p, p, c, {0, 0}, {1, 0}, {1, 1}, {1, 1}), -1);
}

// The predicates' static filter decides only where it is sure: on points of
// a coarse dyadic grid (exact in doubles, translations included) with many
// exact ties and near-ties, every sign equals the exact integer determinant.
TEST(TorusPredicates, FilterAgreesWithExactIntegerSigns) {
  constexpr int kGrid = 1 << 20;  // coordinates are multiples of 2^-20
  std::uint64_t state = 12345;
  auto next = [&] {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return state >> 33;
  };
  auto coordinate = [&] {
    // Mostly a coarse lattice (ties), sometimes one grid step off it (near-ties).
    const std::int64_t coarse = static_cast<std::int64_t>(next() % 4) * (kGrid / 4);
    const std::int64_t step = static_cast<std::int64_t>(next() % 3) - 1;
    return std::clamp<std::int64_t>(coarse + (next() % 4 == 0 ? step : 0), 0, kGrid - 1);
  };
  auto offset = [&] { return static_cast<std::int8_t>(static_cast<int>(next() % 4) - 1); };
  int decided[3] = {0, 0, 0};
  for (int trial = 0; trial < 20000; ++trial) {
    std::int64_t X[4], Y[4];
    Point2 p[4];
    TorusOffset o[4];
    for (int k = 0; k < 4; ++k) {
      const std::int64_t x = coordinate(), y = coordinate();
      o[k] = {offset(), offset()};
      p[k] = {static_cast<double>(x) / kGrid, static_cast<double>(y) / kGrid};
      X[k] = x + static_cast<std::int64_t>(o[k].x) * kGrid;
      Y[k] = y + static_cast<std::int64_t>(o[k].y) * kGrid;
    }
    __extension__ typedef __int128 I;  // exact: |terms| < 2^90
    const I ax = X[0] - X[2], ay = Y[0] - Y[2], bx = X[1] - X[2], by = Y[1] - Y[2];
    const I orient = ax * by - ay * bx;
    const int orient_sign = orient > 0 ? 1 : orient < 0 ? -1 : 0;
    ASSERT_EQ(torus_orientation(p[0], p[1], p[2], o[0], o[1], o[2]), orient_sign) << "trial " << trial;
    if (orient_sign <= 0) continue;  // the incircle sign is defined for counterclockwise triangles
    I d[3][2];
    for (int k = 0; k < 3; ++k) {
      d[k][0] = X[k] - X[3];
      d[k][1] = Y[k] - Y[3];
    }
    auto lift = [&](int k) { return d[k][0] * d[k][0] + d[k][1] * d[k][1]; };
    auto cross = [&](int i, int j) { return d[i][0] * d[j][1] - d[j][0] * d[i][1]; };
    const I det = lift(0) * cross(1, 2) + lift(1) * cross(2, 0) + lift(2) * cross(0, 1);
    const int side = det > 0 ? 1 : det < 0 ? -1 : 0;
    ASSERT_EQ(torus_side_of_circle(p[0], p[1], p[2], p[3], o[0], o[1], o[2], o[3]), side) << "trial " << trial;
    ASSERT_EQ(TorusCircleTest(p[0], p[1], p[2], o[0], o[1], o[2]).side(p[3], o[3]), side) << "trial " << trial;
    ++decided[side + 1];
  }
  // The grid makes every kind of answer occur, exact ties included.
  EXPECT_GT(decided[0], 100);
  EXPECT_GT(decided[1], 20);  // exact ties (57 of them)
  EXPECT_GT(decided[2], 100);
}

TEST(TorusTriangulation, BuildsFromCgalFacesWithTheSameEdges) {
  for (const std::uint32_t n : {40u, 300u}) {
    FarthestPointOptimizer cgal(uniform_random_points(n, 5), SearchScope::Local);
    std::vector<TorusFace> faces;
    ASSERT_TRUE(cgal.export_faces(faces));
    const TorusTriangulation t(cgal.points(), faces);
    EXPECT_EQ(t.check(), "");
    EXPECT_EQ(brute_force_empty_circles(t), "");
    EXPECT_EQ(t.edges(), TorusTriangulation::edges_of(faces));
    EXPECT_EQ(t.edges().size(), 3u * n);
  }
}

TEST(TorusTriangulation, RejectsFacesThatDoNotCloseUp) {
  FarthestPointOptimizer cgal(uniform_random_points(50, 1), SearchScope::Local);
  std::vector<TorusFace> faces;
  ASSERT_TRUE(cgal.export_faces(faces));
  std::vector<TorusFace> missing(faces.begin() + 1, faces.end());
  EXPECT_THROW(TorusTriangulation(cgal.points(), missing), std::invalid_argument);
  faces[0].offset[0].x = static_cast<std::int8_t>(faces[0].offset[0].x + 1);
  EXPECT_THROW(TorusTriangulation(cgal.points(), faces), std::invalid_argument);
}

TEST(FlatOptimizer, EveryMoveIsDelaunayByBruteForceAndMatchesCgal) {
  expect_same_moves(64, 0, SearchScope::Global, 3, true);
  expect_same_moves(64, 1, SearchScope::Local, 3, true);
}

TEST(FlatOptimizer, EveryMoveMatchesCgalEdgesAndPoints) {
  for (std::uint64_t seed = 0; seed < 2; ++seed) {
    expect_same_moves(256, seed, SearchScope::Global, 4, false);
    expect_same_moves(256, seed, SearchScope::Local, 4, false);
  }
}

// Late in a run most moves keep the point's neighbours and skip the removal
// (move_within_star); move by move they are still CGAL's moves, Delaunay by
// brute force, with CGAL's edges. Both scopes, the global one in bound mode.
TEST(FlatOptimizer, MovesThatKeepTheStarAreCgalsMoves) {
  for (const SearchScope scope : {SearchScope::Local, SearchScope::Global}) {
    const std::uint32_t n = 200;
    FarthestPointOptimizer cgal(uniform_random_points(n, 4), scope);
    for (int pass = 0; pass < 8; ++pass) cgal.run_pass();
    std::vector<TorusFace> faces;
    ASSERT_TRUE(cgal.export_faces(faces));
    FlatOptimizer flat(cgal.points(), faces, scope);
    for (int pass = 0; pass < 2; ++pass)
      for (std::uint32_t i = 0; i < n; ++i) {
        const MoveReport a = cgal.move_point(i), b = flat.move_point(i);
        ASSERT_EQ(a.moved, b.moved) << "pass " << pass << " point " << i;
        ASSERT_EQ(a.mindist_after, b.mindist_after);
        ASSERT_EQ(cgal.points()[i], flat.points()[i]);
        ASSERT_EQ(flat.check_invariants(), "") << "pass " << pass << " point " << i;
        ASSERT_EQ(flat.triangulation().edges(), cgal_edges(cgal)) << "pass " << pass << " point " << i;
        if (i % 25 == 0) {
          ASSERT_EQ(brute_force_empty_circles(flat.triangulation()), "");
        }
      }
    const OptimizerCounters& c = flat.counters();
    EXPECT_GT(c.stars_kept, c.moves_made * 8 / 10) << "most moves keep the star";
    EXPECT_LT(c.stars_kept, c.moves_made) << "and some do not: both paths run";
    if (scope == SearchScope::Global) {
      EXPECT_GT(c.bound_moves, c.moves_tried / 2) << "in bound mode";
    }
  }
}

// n = 256 and 512 here; scripts/compare-triangulations runs n = 256..4096.
class SameSets : public ::testing::TestWithParam<std::tuple<std::string, std::uint32_t>> {};

TEST_P(SameSets, FlatAndCgalGiveIdenticalSets) {
  OptimizeOptions options;
  options.variant = parse_variant(std::get<0>(GetParam()));
  const std::uint32_t n = std::get<1>(GetParam());
  for (std::uint64_t seed = 0; seed < 4; ++seed) {
    options.triangulation = TriangulationKind::Cgal;
    const OptimizeResult cgal = optimize(uniform_random_points(n, seed), StopRule{}, options);
    options.triangulation = TriangulationKind::Flat;
    const OptimizeResult flat = optimize(uniform_random_points(n, seed), StopRule{}, options);
    EXPECT_EQ(flat.points, cgal.points) << "n=" << n << " seed=" << seed;
    EXPECT_EQ(flat.passes, cgal.passes);
    EXPECT_EQ(flat.reason, cgal.reason);
    EXPECT_EQ(flat.quality.delta_min, cgal.quality.delta_min);
  }
}

INSTANTIATE_TEST_SUITE_P(Variants, SameSets,
                         ::testing::Combine(::testing::Values("global", "local", "hybrid"),
                                            ::testing::Values(256u, 512u)),
                         [](const auto& param_info) {
                           return std::get<0>(param_info.param) + "_" + std::to_string(std::get<1>(param_info.param));
                         });

// Small sets leave the 1-sheeted covering now and then: the flat
// triangulation hands the move over to CGAL, and the run stays the same.
TEST(FpoEngine, HandsOverToCgalWithoutChangingTheRun) {
  std::uint64_t handovers = 0, flat_starts = 0;
  for (const std::uint32_t n : {48u})
    for (std::uint64_t seed = 0; seed < 4; ++seed)
      for (const SearchScope scope : {SearchScope::Global, SearchScope::Local}) {
        const PointList start = uniform_random_points(n, seed);
        FpoEngine engine(start, scope, TriangulationKind::Flat);
        FarthestPointOptimizer cgal(start, scope);
        flat_starts += engine.on_flat() ? 1 : 0;
        for (int pass = 0; pass < 6; ++pass)
          for (std::uint32_t i = 0; i < n; ++i) {
            ASSERT_EQ(engine.move_point(i).moved, cgal.move_point(i).moved);
            ASSERT_EQ(engine.points(), cgal.points()) << "n=" << n << " seed=" << seed;
          }
        EXPECT_EQ(engine.check_invariants(), "");
        // Every move counted once, on whichever back-end made it.
        EXPECT_EQ(engine.counters().moves_tried, cgal.counters().moves_tried);
        EXPECT_EQ(engine.counters().moves_made, cgal.counters().moves_made);
        handovers += engine.counters().from_flat;
      }
  EXPECT_GT(flat_starts, 0u);
  EXPECT_GT(handovers, 0u);  // the path is exercised
}

TEST(FpoEngine, ParsesTriangulationNames) {
  EXPECT_EQ(parse_triangulation("flat"), TriangulationKind::Flat);
  EXPECT_EQ(parse_triangulation("cgal"), TriangulationKind::Cgal);
  EXPECT_STREQ(triangulation_name(TriangulationKind::Cgal), "cgal");
  EXPECT_THROW(parse_triangulation("cgal2"), std::invalid_argument);
}

// Cocircular points (every square of a lattice): no perturbation, yet the
// triangulation stays valid and Delaunay, and the lattice stays fixed.
TEST(FlatOptimizer, SquareLatticeStaysValidAndFixed) {
  PointList lattice;
  for (int i = 0; i < 16; ++i)
    for (int j = 0; j < 16; ++j) lattice.push_back({(i + 0.5) / 16, (j + 0.5) / 16});
  for (const SearchScope scope : {SearchScope::Global, SearchScope::Local}) {
    FpoEngine engine(lattice, scope, TriangulationKind::Flat);
    ASSERT_TRUE(engine.on_flat());
    EXPECT_EQ(engine.run_pass(), 0u);
    EXPECT_EQ(engine.points(), lattice);
    EXPECT_EQ(engine.check_invariants(), "");
    EXPECT_EQ(brute_force_empty_circles(engine.flat()->triangulation()), "");
  }
}
