// SPDX-License-Identifier: GPL-3.0-or-later
// What the three back-ends (flat, CGAL, tiled) share of a move, so that they
// decide alike: when a point moves (the circle queue's order: circle_queue.h).
#pragma once

#include <cstdint>

namespace fpo::gen {

// Moves that would raise a point's mindist by less than this relative amount
// are skipped: at a fixed point, rounding noise must not keep points jittering.
inline constexpr double kMinRelativeGain = 1e-13;

// The rule of every mover (FPO's back-ends, and the stratified and
// progressive methods' own moves, which keep their own thresholds): a new
// squared spacing replaces the old only if it beats it by the relative gain
// `relative2` (of the square; twice the gain in distance).
inline bool gains_by(double after2, double before2, double relative2) { return after2 > before2 * (1 + relative2); }

// The paper's step 3: re-insert at the largest empty circle's centre if its
// radius^2 exceeds the point's nearest-neighbour distance^2 by the gain.
inline bool move_gains(double circle_radius2, double mindist2) {
  return gains_by(circle_radius2, mindist2, 2 * kMinRelativeGain);
}

}  // namespace fpo::gen
