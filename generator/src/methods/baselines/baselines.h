// SPDX-License-Identifier: GPL-3.0-or-later
// Baseline point sets on the unit torus, to compare FPO against (the paper's
// table): uniform random, jittered, Mitchell's best candidate, dart throwing.
// Lloyd's algorithm is in lloyd.h.
//
// Every generator is a pure function of its arguments: coordinates come from
// the project's counter-based hash (torus/random_points.h, the runtime's
// fpo_hash), so a seed gives the same set on every platform. Points are
// in [0,1)^2. Invalid arguments throw std::invalid_argument.
#pragma once

#include <cstddef>
#include <cstdint>

#include "torus/point.h"

namespace fpo::gen::analysis {

// The `random` baseline is uniform_random_points (torus/random_points.h), the
// FPO start of the same seed.

// One uniform point in each of the m x m strata [a/m, (a+1)/m) x [b/m, (b+1)/m),
// m = sqrt(n); stratum (a, b) holds point b*m + a, so floor(x*m) = a and
// floor(y*m) = b hold in floating point. n must be a perfect square.
PointList jittered_points(std::size_t n, std::uint64_t seed);

// Mitchell's best-candidate sampling (1991): point 0 is uniform; point i >= 1
// is, among k*i uniform candidates, the one farthest from points 0..i-1
// (toroidally; ties to the first). k >= 1. Cost O(k n^2) candidate tests,
// pruned by a grid (k = 10: n = 1024 about 0.4 s, n = 4096 about 5 s).
PointList best_candidate_points(std::size_t n, std::uint64_t seed, std::uint32_t k = 10);

struct DartThrowingOptions {
  // The radius r = relative_radius * d_max(n), d_max = sqrt(2 / (sqrt(3) n))
  // (fpo_d_max). In (0, 1]: no n points on the unit torus keep a mindist
  // above d_max. Random sequential addition jams near 0.78 (packing fraction
  // about 0.547), so radii close to that need many darts.
  double relative_radius = 0.75;
  // Give up once this many darts in a row were rejected.
  std::uint64_t max_consecutive_misses = 10'000'000;
};

// Dart throwing (random sequential addition): uniform darts are accepted when
// no accepted point lies closer than r, until n are placed, so every pair is
// at least r apart. Dart j is (u(h(seed, j, 0)), u(h(seed, j, 1))) over all
// darts thrown. A grid of cells of side >= r checks the 3 x 3 cells around a
// dart. Throws std::runtime_error (naming how many points were placed) when
// max_consecutive_misses darts in a row are rejected.
PointList dart_throwing_points(std::size_t n, std::uint64_t seed, const DartThrowingOptions& options = {});

}  // namespace fpo::gen::analysis
