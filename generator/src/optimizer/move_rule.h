// SPDX-License-Identifier: GPL-3.0-or-later
// What the three back-ends (flat, CGAL, tiled) share of a move, so that they
// decide alike: when a point moves (the circle queue's order: circle_queue.h).
#pragma once

#include <cstdint>

namespace fpo::gen {

// Moves that would raise a point's mindist by less than this relative amount
// are skipped: at a fixed point, rounding noise must not keep points jittering.
inline constexpr double kMinRelativeGain = 1e-13;

// The paper's step 3: re-insert at the largest empty circle's centre if its
// radius^2 exceeds the point's nearest-neighbour distance^2 by the gain.
inline bool move_gains(double circle_radius2, double mindist2) {
  return circle_radius2 > mindist2 * (1 + 2 * kMinRelativeGain);
}

}  // namespace fpo::gen
