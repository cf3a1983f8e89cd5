// SPDX-License-Identifier: GPL-3.0-or-later
// Reproducible uniform starting points.
#pragma once

#include <fpo/fpo.h>

#include <cstdint>

#include "torus/point.h"

namespace fpo::gen {

// A 64-bit mix of (seed, index, dimension): the runtime's documented fpo_hash
// with the index in place of the pixel (px = low 32 bits, py = high 32 bits),
// so the generator's randomness and the runtime's are one hash. Counter-based:
// point i does not depend on how many points came before it.
std::uint64_t hash_mix(std::uint64_t seed, std::uint64_t index, std::uint32_t dimension);

// The top 53 bits of a hash as a double in [0,1): exact, identical on every
// platform (no std::uniform_real_distribution, whose output varies by library).
double to_unit_double(std::uint64_t bits);

// to_unit_double(hash_mix(seed, index, dimension)): a uniform number in [0,1).
double hashed_unit(std::uint64_t seed, std::uint64_t index, std::uint32_t dimension);
// (hashed_unit(seed, index, 0), hashed_unit(seed, index, 1)).
Point2 hashed_point(std::uint64_t seed, std::uint64_t index);

// n points, coordinate d of point i = to_unit_double(hash_mix(seed, i, d)):
// the FPO start of a seed and the `random` baseline.
PointList uniform_random_points(std::uint64_t n, std::uint64_t seed);

}  // namespace fpo::gen
