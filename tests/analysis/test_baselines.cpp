// SPDX-License-Identifier: MIT
// The baseline generators: their defining properties, and their statistics
// by the runtime's exact measure against brute force.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <stdexcept>
#include <utility>

#include "methods/baselines/baselines.h"
#include "methods/baselines/lloyd.h"
#include "methods/set_method.h"
#include "optimizer/optimize.h"
#include "support/brute_force.h"
#include "torus/point_grid.h"
#include "torus/random_points.h"

namespace {

using fpo::gen::PointList;
using namespace fpo::gen::analysis;

void expect_statistics_match_brute_force(const PointList& points) {
  const fpo_quality q = fpo::gen::measure_quality(points);
  const fpo_test::BruteQuality b = fpo_test::brute_force_quality(fpo::gen::interleaved(points), points.size());
  EXPECT_EQ(q.d_min, b.d_min);
  EXPECT_EQ(q.d_avg, b.d_avg);
  EXPECT_EQ(q.delta_min, b.d_min / fpo_test::brute_d_max(points.size()));
}

void expect_in_unit_square(const PointList& points) {
  for (const fpo::gen::Point2& p : points) {
    ASSERT_TRUE(p.x >= 0 && p.x < 1 && p.y >= 0 && p.y < 1) << p.x << ' ' << p.y;
  }
}

TEST(TorusGrid, BaselineQueriesAgreeWithBruteForce) {
  const PointList stored = fpo::gen::uniform_random_points(200, 8), queries = fpo::gen::uniform_random_points(300, 9);
  for (int cells : {1, 2, 3, 4, 7, 10, 16}) {
    fpo::gen::TorusGrid grid(stored, 1);
    grid.set_cells_per_side(cells);
    for (std::uint32_t i = 0; i < stored.size(); ++i) grid.insert(i);
    for (const fpo::gen::Point2& q : queries) {
      double exact = INFINITY;
      for (const fpo::gen::Point2& p : stored) exact = std::min(exact, fpo_test::torus_distance2(q.x, q.y, p.x, p.y));
      ASSERT_EQ(grid.nearest_distance2(q), exact) << "cells " << cells;
      // Above the cutoff the answer is exact; below it, some value below.
      const double cutoff = 0.8 * exact;
      ASSERT_EQ(grid.nearest_distance2(q, cutoff), exact);
      ASSERT_LT(grid.nearest_distance2(q, 1.2 * exact), 1.2 * exact);
      ASSERT_TRUE(grid.any_closer_than(q, 1.01 * exact));
      ASSERT_FALSE(grid.any_closer_than(q, exact));
    }
  }
}

// hash_mix is the runtime's fpo_hash with the index as the pixel; checked
// against the documented SplitMix64 chain written out here.
TEST(Baselines, HashIsTheDocumentedChain) {
  const auto mix = [](std::uint64_t z) {
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  };
  const std::uint64_t g = 0x9e3779b97f4a7c15ULL;
  for (std::uint64_t seed : {0ULL, 7ULL, ~0ULL})
    for (std::uint64_t index : {0ULL, 1ULL, 123456789ULL, (1ULL << 32) + 5, ~0ULL - 1})
      for (std::uint32_t dim : {0U, 1U, 9U}) {
        const std::uint64_t expected = mix(mix(mix(seed + g) ^ (index + 2 * g)) ^ (dim + 3 * g));
        EXPECT_EQ(fpo::gen::hash_mix(seed, index, dim), expected);
      }
}

TEST(Baselines, RandomIsTheFpoStart) {
  fpo::gen::MethodOptions random;
  random.method = fpo::gen::SetMethod::Random;
  for (std::uint64_t seed = 0; seed < 3; ++seed)
    EXPECT_EQ(fpo::gen::generate_set(random, 500, seed).points, fpo::gen::uniform_random_points(500, seed));
}

TEST(Baselines, StatisticsEqualBruteForce) {
  for (std::uint64_t seed = 0; seed < 2; ++seed) {
    expect_statistics_match_brute_force(fpo::gen::uniform_random_points(777, seed));
    expect_statistics_match_brute_force(jittered_points(1024, seed));
    expect_statistics_match_brute_force(best_candidate_points(600, seed));
    expect_statistics_match_brute_force(dart_throwing_points(1000, seed));
    expect_statistics_match_brute_force(lloyd_points(300, seed, 20));
  }
}

TEST(Baselines, SameSeedSameSetOtherSeedOtherSet) {
  EXPECT_EQ(jittered_points(256, 4), jittered_points(256, 4));
  EXPECT_EQ(best_candidate_points(200, 4), best_candidate_points(200, 4));
  EXPECT_EQ(dart_throwing_points(200, 4), dart_throwing_points(200, 4));
  EXPECT_EQ(lloyd_points(100, 4, 5), lloyd_points(100, 4, 5));
  EXPECT_NE(jittered_points(256, 4), jittered_points(256, 5));
  EXPECT_NE(best_candidate_points(200, 4), best_candidate_points(200, 5));
  EXPECT_NE(dart_throwing_points(200, 4), dart_throwing_points(200, 5));
}

TEST(Baselines, JitteredHasOnePointPerStratum) {
  for (std::size_t m : {1u, 2u, 7u, 32u}) {
    const PointList points = jittered_points(m * m, 11);
    ASSERT_EQ(points.size(), m * m);
    expect_in_unit_square(points);
    std::set<std::pair<std::size_t, std::size_t>> strata;
    for (const fpo::gen::Point2& p : points)
      strata.emplace(static_cast<std::size_t>(p.x * static_cast<double>(m)),
                     static_cast<std::size_t>(p.y * static_cast<double>(m)));
    EXPECT_EQ(strata.size(), m * m) << "m = " << m;
  }
}

TEST(Baselines, JitteredNeedsASquare) {
  try {
    jittered_points(1000, 0);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("961 and 1024"), std::string::npos) << e.what();
  }
}

TEST(Baselines, DartThrowingKeepsEveryPairApart) {
  for (double rho : {0.5, 0.75, 0.765}) {
    const std::size_t n = 1024;
    DartThrowingOptions options;
    options.relative_radius = rho;
    const PointList points = dart_throwing_points(n, 3, options);
    ASSERT_EQ(points.size(), n);
    expect_in_unit_square(points);
    const double r = rho * fpo_test::brute_d_max(n);
    const fpo_test::BruteQuality b = fpo_test::brute_force_quality(fpo::gen::interleaved(points), n);
    EXPECT_GE(b.d_min, r * (1 - 1e-15)) << "rho = " << rho;
  }
}

TEST(Baselines, DartThrowingReportsFailureInsteadOfLooping) {
  DartThrowingOptions options;
  options.relative_radius = 0.9;  // far above the jamming limit (about 0.78)
  options.max_consecutive_misses = 20000;
  EXPECT_THROW(dart_throwing_points(256, 0, options), std::runtime_error);
  options.relative_radius = 1.5;
  EXPECT_THROW(dart_throwing_points(256, 0, options), std::invalid_argument);
}

// Replays the candidates by their documented counter and checks by brute
// force that every point is the first farthest candidate: this covers the
// grid's pruned search.
TEST(Baselines, BestCandidatePicksTheFarthestCandidate) {
  const std::size_t n = 150;
  const std::uint32_t k = 3;
  const std::uint64_t seed = 21;
  const PointList points = best_candidate_points(n, seed, k);
  ASSERT_EQ(points.size(), n);
  std::uint64_t counter = 0;
  const auto candidate = [&] {
    const std::uint64_t c = counter++;
    return fpo::gen::Point2{fpo::gen::hashed_unit(seed, c, 0), fpo::gen::hashed_unit(seed, c, 1)};
  };
  EXPECT_EQ(points[0], candidate());
  for (std::size_t i = 1; i < n; ++i) {
    fpo::gen::Point2 best{};
    double best2 = -1;
    for (std::uint64_t c = 0; c < std::uint64_t{k} * i; ++c) {
      const fpo::gen::Point2 p = candidate();
      double d2 = INFINITY;
      for (std::size_t j = 0; j < i; ++j)
        d2 = std::min(d2, fpo_test::torus_distance2(p.x, p.y, points[j].x, points[j].y));
      if (d2 > best2) best2 = d2, best = p;
    }
    ASSERT_EQ(points[i], best) << "point " << i;
  }
}

TEST(Baselines, BestCandidateSpacesPointsLikeThePublishedFigures) {
  // Mitchell's method with k = 10 reaches delta_avg ~ 0.83 (n = 1024);
  // uniform random points ~ 0.5.
  const fpo_quality q = fpo::gen::measure_quality(best_candidate_points(1024, 1));
  EXPECT_GT(q.delta_avg, 0.80);
  EXPECT_LT(q.delta_avg, 0.87);
  EXPECT_GT(q.delta_min, 0.6);
}

TEST(Lloyd, VoronoiCellsTileTheTorus) {
  for (std::size_t n : {3u, 10u, 400u}) {
    const VoronoiCells cells = toroidal_voronoi_cells(fpo::gen::uniform_random_points(n, 5));
    double total = 0;
    for (double a : cells.areas) {
      EXPECT_GT(a, 0);
      total += a;
    }
    EXPECT_NEAR(total, 1.0, 1e-12) << "n = " << n;
    expect_in_unit_square(cells.centroids);
  }
}

TEST(Lloyd, AGridIsAFixedPoint) {
  // Square cells are centred on their points, including across the torus's
  // edges; m = 2 runs in CGAL's 9-sheeted covering.
  for (int m : {2, 8}) {
    PointList grid;
    for (int b = 0; b < m; ++b)
      for (int a = 0; a < m; ++a) grid.push_back({(a + 0.25) / m, (b + 0.25) / m});
    const VoronoiCells cells = toroidal_voronoi_cells(grid);
    for (std::size_t i = 0; i < grid.size(); ++i) {
      EXPECT_NEAR(cells.centroids[i].x, grid[i].x, 1e-12);
      EXPECT_NEAR(cells.centroids[i].y, grid[i].y, 1e-12);
      EXPECT_NEAR(cells.areas[i], 1.0 / static_cast<double>(grid.size()), 1e-12);
    }
  }
}

TEST(Lloyd, IterationsSpreadThePoints) {
  const PointList start = fpo::gen::uniform_random_points(256, 2);
  EXPECT_EQ(lloyd_relax(start, 0), start);
  const double before = fpo::gen::measure_quality(start).delta_avg;
  const double after = fpo::gen::measure_quality(lloyd_relax(start, 50)).delta_avg;
  EXPECT_LT(before, 0.6);
  EXPECT_GT(after, 0.88);  // 1000 iterations reach ~0.94
}

TEST(Lloyd, CoincidentPointsAreRejected) {
  EXPECT_THROW(toroidal_voronoi_cells({{0.5, 0.5}, {0.25, 0.5}, {0.5, 0.5}}), std::invalid_argument);
}

}  // namespace
