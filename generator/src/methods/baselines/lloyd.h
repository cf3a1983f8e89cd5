// SPDX-License-Identifier: GPL-3.0-or-later
// Lloyd's algorithm on the unit torus: every iteration moves each point to the
// centroid of its toroidal Voronoi cell, computed exactly (up to rounding)
// from CGAL's periodic Delaunay triangulation (lloyd.cpp, this library's only
// CGAL translation unit).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "torus/point.h"

namespace fpo::gen::analysis {

// The Voronoi cells of points on the unit torus. Each cell is the polygon of
// the circumcentres of the Delaunay faces around its point, in order; the
// areas sum to 1.
struct VoronoiCells {
  std::vector<Point2> centroids;  // wrapped into [0,1)
  std::vector<double> areas;
};

// Needs n >= 1 distinct points in [0,1)^2; coincident points throw
// std::invalid_argument (they would share one vertex).
VoronoiCells toroidal_voronoi_cells(const PointList& points);

// `iterations` Lloyd steps from `start` (0 returns start). Each step rebuilds
// the triangulation, O(n log n): about 3 ms per iteration at n = 1024 and 7 ms
// at n = 4096.
PointList lloyd_relax(PointList start, std::uint32_t iterations);

// The `lloyd` baseline: lloyd_relax(uniform_random_points(n, seed), iterations).
PointList lloyd_points(std::size_t n, std::uint64_t seed, std::uint32_t iterations = 1000);

}  // namespace fpo::gen::analysis
