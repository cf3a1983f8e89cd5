// SPDX-License-Identifier: GPL-3.0-or-later
// The nested square-lattice start of a progressive set: a hierarchy whose
// every power-of-two prefix is a square lattice (axis-aligned or at 45
// degrees), jittered, for the relaxation of progressive_relax.h to shape.
#pragma once

#include <cstdint>

#include "torus/point.h"

namespace fpo::gen {

// True if n is a power of two >= 4: the sizes the hierarchy exists for.
bool has_lattice_start(std::uint32_t n);

// n points in nested order. n = 4^k: the s x s lattice, s = 2^k, cell size
// h = 1/s; n = 2 * 4^k: its checkerboard half. The 2^j-prefix is the
// sub-lattice the point belongs to: position 0 the coarsest point, then the
// lattices of 2, 4, 8, ... points, each the previous one plus its cell
// centres (a square lattice of n/2^t points is at 45 degrees to the one of
// n/2^(t-1)), so every power-of-two prefix is a square lattice of
// delta_X = 0.9306 (= 1 / (h sqrt n * d_max(1))). Each point then moves
// by `jitter` * h * (a uniform point of the unit disc), and the whole set by
// a uniform toroidal shift, both from hash_mix of `seed`. Throws
// std::invalid_argument unless has_lattice_start(n). Deterministic.
PointList lattice_start(std::uint32_t n, std::uint64_t seed, double jitter);

}  // namespace fpo::gen
