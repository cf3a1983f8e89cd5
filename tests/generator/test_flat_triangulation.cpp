// SPDX-License-Identifier: MIT
// The flat torus triangulation against CGAL's periodic Delaunay
// triangulation: Delaunay after every move (by local checks and by brute
// force), the same edges, the same moves, the same sets.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "optimizer/farthest_point_optimizer.h"
#include "optimizer/flat_optimizer.h"
#include "optimizer/fpo_engine.h"
#include "optimizer/optimize.h"
#include "optimizer/torus_predicates.h"
#include "optimizer/torus_triangulation.h"
#include "torus/random_points.h"

using namespace fpo::gen;

namespace {

std::vector<TorusTriangulation::Edge> cgal_edges(const FarthestPointOptimizer& cgal) {
  std::vector<TorusFace> faces;
  EXPECT_TRUE(cgal.export_faces(faces));
  return TorusTriangulation::edges_of(faces);
}

// Every face's circle, against every point in all nine copies around the
// face: none strictly inside (exact predicates). O(n^2).
std::string brute_force_empty_circles(const TorusTriangulation& t) {
  const PointList& points = t.points();
  for (std::uint32_t f = 0; f < t.face_capacity(); ++f) {
    if (!t.face_alive(f)) continue;
    for (std::uint32_t q = 0; q < points.size(); ++q)
      for (int dx = -1; dx <= 2; ++dx)
        for (int dy = -1; dy <= 2; ++dy) {
          const TorusOffset oq{static_cast<std::int8_t>(dx), static_cast<std::int8_t>(dy)};
          if (torus_side_of_circle(points[t.vertex(f, 0)], points[t.vertex(f, 1)], points[t.vertex(f, 2)], points[q],
                                   t.offset(f, 0), t.offset(f, 1), t.offset(f, 2), oq) > 0)
            return "point " + std::to_string(q) + " lies inside the circle of face " + std::to_string(f);
        }
  }
  return "";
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

TEST(TorusTriangulation, BuildsFromCgalFacesWithTheSameEdges) {
  for (const std::uint32_t n : {40u, 300u}) {
    FarthestPointOptimizer cgal(uniform_random_points(n, 5), SearchScope::Hole);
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
  FarthestPointOptimizer cgal(uniform_random_points(50, 1), SearchScope::Hole);
  std::vector<TorusFace> faces;
  ASSERT_TRUE(cgal.export_faces(faces));
  std::vector<TorusFace> missing(faces.begin() + 1, faces.end());
  EXPECT_THROW(TorusTriangulation(cgal.points(), missing), std::invalid_argument);
  faces[0].offset[0].x = static_cast<std::int8_t>(faces[0].offset[0].x + 1);
  EXPECT_THROW(TorusTriangulation(cgal.points(), faces), std::invalid_argument);
}

TEST(FlatOptimizer, EveryMoveIsDelaunayByBruteForceAndMatchesCgal) {
  expect_same_moves(64, 0, SearchScope::Global, 3, true);
  expect_same_moves(64, 1, SearchScope::Hole, 3, true);
}

TEST(FlatOptimizer, EveryMoveMatchesCgalEdgesAndPoints) {
  for (std::uint64_t seed = 0; seed < 2; ++seed) {
    expect_same_moves(256, seed, SearchScope::Global, 4, false);
    expect_same_moves(256, seed, SearchScope::Hole, 4, false);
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
  std::uint32_t handovers = 0, flat_starts = 0;
  for (const std::uint32_t n : {48u})
    for (std::uint64_t seed = 0; seed < 4; ++seed)
      for (const SearchScope scope : {SearchScope::Global, SearchScope::Hole}) {
        const PointList start = uniform_random_points(n, seed);
        FpoEngine engine(start, scope, TriangulationKind::Flat);
        FarthestPointOptimizer cgal(start, scope);
        flat_starts += engine.active() == TriangulationKind::Flat ? 1 : 0;
        for (int pass = 0; pass < 6; ++pass)
          for (std::uint32_t i = 0; i < n; ++i) {
            ASSERT_EQ(engine.move_point(i).moved, cgal.move_point(i).moved);
            ASSERT_EQ(engine.points(), cgal.points()) << "n=" << n << " seed=" << seed;
          }
        EXPECT_EQ(engine.check_invariants(), "");
        handovers += engine.handovers();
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
  for (const SearchScope scope : {SearchScope::Global, SearchScope::Hole}) {
    FpoEngine engine(lattice, scope, TriangulationKind::Flat);
    ASSERT_EQ(engine.active(), TriangulationKind::Flat);
    EXPECT_EQ(engine.run_pass(), 0u);
    EXPECT_EQ(engine.points(), lattice);
    EXPECT_EQ(engine.check_invariants(), "");
    EXPECT_EQ(brute_force_empty_circles(engine.flat()->triangulation()), "");
  }
}
