// SPDX-License-Identifier: GPL-3.0-or-later
#include "torus/random_points.h"

namespace fpo::gen {

std::uint64_t hash_mix(std::uint64_t seed, std::uint64_t index, std::uint32_t dimension) {
  return fpo_hash(static_cast<std::uint32_t>(index), static_cast<std::uint32_t>(index >> 32), dimension, seed);
}

double to_unit_double(std::uint64_t bits) { return static_cast<double>(bits >> 11) * 0x1.0p-53; }

double hashed_unit(std::uint64_t seed, std::uint64_t index, std::uint32_t dimension) {
  return to_unit_double(hash_mix(seed, index, dimension));
}

Point2 hashed_point(std::uint64_t seed, std::uint64_t index) {
  return {hashed_unit(seed, index, 0), hashed_unit(seed, index, 1)};
}

PointList uniform_random_points(std::uint64_t n, std::uint64_t seed) {
  PointList points(n);
  for (std::uint64_t i = 0; i < n; ++i) points[i] = hashed_point(seed, i);
  return points;
}

}  // namespace fpo::gen
