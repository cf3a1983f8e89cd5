// SPDX-License-Identifier: GPL-3.0-or-later
#include "methods/baselines/stratified_sets.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

#include "measures/stratification.h"
#include "methods/baselines/owen_sobol.h"
#include "torus/random_points.h"

namespace fpo::gen::analysis {

PointList owen_sobol_points(std::size_t n, std::uint64_t seed) {
  if (n > (std::size_t{1} << 32))
    throw std::invalid_argument("sobol-owen: n = " + std::to_string(n) + " is above 2^32");
  PointList points(n);
  for (std::size_t i = 0; i < n; ++i) {
    const ScrambledPoint2 p = owen_sobol_point(static_cast<std::uint32_t>(i), seed);
    points[i] = {p.x, p.y};
  }
  return points;
}

namespace {

// (s + o) / n inside [s/n, (s+1)/n) exactly.
double in_stratum(std::uint64_t s, double o, std::uint32_t n) {
  double x = (static_cast<double>(s) + o) / n;
  while (x >= 1 || exact_stratum(x, n) > s) x = std::nextafter(x, 0.0);
  while (exact_stratum(x, n) < s) x = std::nextafter(x, 1.0);
  return x;
}

}  // namespace

std::uint32_t best_rank1_generator(std::uint32_t n) {
  if (n < 2) throw std::invalid_argument("lattice: n must be at least 2");
  // In integer units of 1/n: point i is (i, i g mod n); the mindist is the
  // shortest toroidal vector from the origin to a point i >= 1.
  std::uint32_t best_g = 1;
  std::uint64_t best = 0;
  for (std::uint32_t g = 1; g < n; ++g) {
    if (std::gcd(g, n) != 1) continue;
    std::uint64_t shortest = UINT64_MAX;
    for (std::uint64_t i = 1; i < n && shortest > best; ++i) {
      const std::uint64_t x = std::min<std::uint64_t>(i, n - i);
      const std::uint64_t yi = i * g % n, y = std::min<std::uint64_t>(yi, n - yi);
      shortest = std::min(shortest, x * x + y * y);
    }
    if (shortest > best) {
      best = shortest;
      best_g = g;
    }
  }
  return best_g;
}

PointList rank1_lattice_points(std::uint32_t n, std::uint64_t seed) {
  const std::uint64_t g = best_rank1_generator(n);
  const double u = hashed_unit(seed, 0, 0), v = hashed_unit(seed, 0, 1);
  PointList points(n);
  for (std::uint64_t i = 0; i < n; ++i) points[i] = {in_stratum(i, u, n), in_stratum(i * g % n, v, n)};
  return points;
}

}  // namespace fpo::gen::analysis
