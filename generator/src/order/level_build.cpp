// SPDX-License-Identifier: GPL-3.0-or-later
#include "order/level_build.h"

#include <algorithm>

#include "optimizer/optimize.h"
#include "order/progressive_relax.h"
#include "torus/point_grid.h"
#include "torus/random_points.h"

namespace fpo::gen {

PointList build_levels(std::uint32_t n, std::uint64_t seed, const LevelBuildOptions& options) {
  const std::uint32_t first = std::min(options.first, n);
  StopRule rule;
  rule.min_delta.reset();
  rule.converged_eps = 1e-9;
  PointList points =
      first >= 2 ? optimize(uniform_random_points(first, seed), rule).points : uniform_random_points(first, seed);
  points.reserve(n);
  std::uint64_t draw = 0;
  while (points.size() < n) {
    const auto fixed = static_cast<std::uint32_t>(points.size());
    const auto next = static_cast<std::uint32_t>(std::min<std::size_t>(2 * points.size(), n));
    // Best candidate: each new point the farthest of `candidates` hashed ones.
    PointList grown = points;
    grown.resize(next);
    TorusGrid grid(grown, next);
    for (std::uint32_t i = 0; i < fixed; ++i) grid.insert(i);
    for (std::uint32_t i = fixed; i < next; ++i) {
      double best = -1;
      for (std::uint32_t c = 0; c < options.candidates; ++c, ++draw) {
        const Point2 q{to_unit_double(hash_mix(seed ^ 0x9e3779b97f4a7c15ULL, draw, 0)),
                       to_unit_double(hash_mix(seed ^ 0x9e3779b97f4a7c15ULL, draw, 1))};
        const double d2 = grid.nearest(q).distance2;
        if (d2 > best) {
          best = d2;
          grown[i] = q;
        }
      }
      grid.insert(i);
    }
    RelaxOptions relax;
    relax.flat = true;
    relax.first_free = fixed;
    relax.passes = options.passes;
    relax.spread_passes = 0;
    points = relax_nested(grown, relax).points;
  }
  return points;
}

}  // namespace fpo::gen
