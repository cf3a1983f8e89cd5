// SPDX-License-Identifier: GPL-3.0-or-later
// Progressive multi-jittered (0,2) points, pmj02 (P. Christensen, A. Kensler,
// C. Kilpatrick, "Progressive Multi-Jittered Sample Sequences", EGSR 2018),
// implemented from the paper's description.
//
// The sequence doubles level by level. Going from c = 2^l points to 2c, the
// new point c + i is placed relative to old point i in the grid of square
// cells that holds one (c = 4^h) or two (c = 2 * 4^h) points per cell:
//   - c = 4^h: in the subquadrant of i's cell diagonally opposite i;
//   - c = 2 * 4^h: the cell's two points sit in diagonal subquadrants; the two
//     new points take the other two, i's partner one of the two subquadrants
//     next to i (chosen by the seed's hash, the other one if it has no room).
// Inside its subquadrant the point goes into a fine cell of side 1/(2c) that
// lies in an unoccupied elementary interval of every shape 2^-k x 2^-(l+1-k),
// chosen uniformly (by hash) among those; then uniformly inside the fine
// cell. So every prefix of 2^m points is a (0,m,2)-net in base 2, and every
// prefix of 4^h points is also jittered on the 2^h x 2^h grid.
//
// Where a subquadrant has no valid fine cell (the paper's random search would
// never terminate there), the point takes a valid fine cell anywhere; the
// count of such points is reported. Deterministic: coordinates and choices
// come from the project's counter-based hash (torus/random_points.h: hash_mix).
#pragma once

#include <cstddef>
#include <cstdint>

#include "torus/point.h"

namespace fpo::gen::analysis {

struct Pmj02Report {
  // Points placed outside their pmj subquadrant because it had no valid cell.
  std::size_t subquadrant_fallbacks = 0;
  // Levels redone because a point found no valid cell anywhere.
  std::size_t level_retries = 0;
};

// The first n points of the pmj02 sequence of `seed`, in [0,1)^2. Coordinates
// are multiples of 2^-53, so floor(x * 2^k) is exact. n <= 2^26 (the
// occupancy tables grow with n); larger n throws std::invalid_argument.
PointList pmj02_points(std::size_t n, std::uint64_t seed, Pmj02Report* report = nullptr);

}  // namespace fpo::gen::analysis
