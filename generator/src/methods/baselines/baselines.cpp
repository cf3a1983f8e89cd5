// SPDX-License-Identifier: GPL-3.0-or-later
#include "methods/baselines/baselines.h"

#include <fpo/fpo.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "torus/point_grid.h"
#include "torus/random_points.h"

namespace fpo::gen::analysis {
namespace {

// Integer square root, exact for every size_t.
std::size_t isqrt(std::size_t n) {
  auto r = static_cast<std::size_t>(std::sqrt(static_cast<double>(n)));
  while (r * r > n) --r;
  while ((r + 1) * (r + 1) <= n) ++r;
  return r;
}

// (stratum + u) / m, nudged by an ulp where rounding would leave the stratum.
double in_stratum(std::size_t stratum, double u, std::size_t m) {
  const double md = static_cast<double>(m);
  const double lo = static_cast<double>(stratum);
  double x = (lo + u) / md;
  while (x * md >= lo + 1) x = std::nextafter(x, 0.0);
  while (x * md < lo) x = std::nextafter(x, 1.0);
  return x;
}

// A grid resolution that keeps about two points per cell.
int cells_for(std::size_t points) { return std::max(1, static_cast<int>(std::sqrt(static_cast<double>(points) / 2))); }

}  // namespace

PointList jittered_points(std::size_t n, std::uint64_t seed) {
  const std::size_t m = isqrt(n);
  if (m * m != n)
    throw std::invalid_argument("jittered sampling needs a square n (m x m strata); " + std::to_string(n) +
                                " is not one (nearest squares: " + std::to_string(m * m) + " and " +
                                std::to_string((m + 1) * (m + 1)) + ")");
  PointList points(n);
  for (std::size_t b = 0; b < m; ++b)
    for (std::size_t a = 0; a < m; ++a) {
      const std::size_t i = b * m + a;
      points[i] = {in_stratum(a, hashed_unit(seed, i, 0), m), in_stratum(b, hashed_unit(seed, i, 1), m)};
    }
  return points;
}

PointList best_candidate_points(std::size_t n, std::uint64_t seed, std::uint32_t k) {
  if (k < 1) throw std::invalid_argument("best candidate: k must be at least 1");
  PointList points;
  points.reserve(n);
  if (n == 0) return points;
  TorusGrid grid(points, 1);
  std::uint64_t candidate = 0;  // counter over all candidates of the set
  points.push_back(hashed_point(seed, candidate++));
  grid.insert(0);
  for (std::size_t i = 1; i < n; ++i) {
    if (cells_for(i) >= 2 * grid.cells_per_side()) grid.set_cells_per_side(cells_for(i));
    const std::uint64_t candidates = std::uint64_t{k} * i;
    Point2 best{};
    double best2 = -1;
    for (std::uint64_t c = 0; c < candidates; ++c) {
      const Point2 p = hashed_point(seed, candidate++);
      // A candidate no farther than the current best cannot win: stop its
      // search at the first point within best2.
      const double d2 = grid.nearest_distance2(p, std::max(best2, 0.0));
      if (d2 > best2) {
        best2 = d2;
        best = p;
      }
    }
    points.push_back(best);
    grid.insert(static_cast<std::uint32_t>(i));
  }
  return points;
}

PointList dart_throwing_points(std::size_t n, std::uint64_t seed, const DartThrowingOptions& options) {
  const double rho = options.relative_radius;
  if (!(rho > 0 && rho <= 1)) throw std::invalid_argument("dart throwing: the relative radius must be in (0, 1]");
  if (n < 2) throw std::invalid_argument("dart throwing: n must be at least 2");
  const double r = rho * fpo_d_max(n);
  const double r2 = r * r;
  // Cells of side >= r: a conflicting point is in the dart's 3 x 3 cells.
  PointList points;
  points.reserve(n);
  TorusGrid grid(points, 1);
  grid.set_cells_per_side(std::max(1, static_cast<int>(1 / r)));
  std::uint64_t dart = 0, misses = 0;
  while (points.size() < n) {
    const Point2 p = hashed_point(seed, dart++);
    if (grid.any_closer_than(p, r2)) {
      if (++misses >= options.max_consecutive_misses)
        throw std::runtime_error("dart throwing: " + std::to_string(misses) + " darts in a row missed after " +
                                 std::to_string(points.size()) + " of " + std::to_string(n) +
                                 " points at relative radius " + std::to_string(rho) +
                                 "; lower the radius or raise the miss limit");
      continue;
    }
    misses = 0;
    points.push_back(p);
    grid.insert(static_cast<std::uint32_t>(points.size() - 1));
  }
  return points;
}

}  // namespace fpo::gen::analysis
