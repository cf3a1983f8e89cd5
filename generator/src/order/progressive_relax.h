// SPDX-License-Identifier: GPL-3.0-or-later
// Moving the points of a nested set so that every power-of-two prefix and the
// whole set are well spaced at once: a maximin relaxation on distances
// weighted by the coarsest prefix a pair shares.
#pragma once

#include <cstdint>
#include <string>

#include "torus/point.h"

namespace fpo::gen {

// Where a progressive set starts: the FPO set in farthest-point order, or
// the jittered nested square lattice of lattice_start.h (no FPO stage).
enum class ProgressiveStart { Fpo, Lattice };

// "fpo", "lattice"; parse throws std::invalid_argument naming the known ones.
const char* progressive_start_name(ProgressiveStart start);
ProgressiveStart parse_progressive_start(const std::string& name);

struct RelaxOptions {
  // Targets of delta_X for the prefixes and for the whole set: only their
  // ratio shapes the result (the weights of pairs between levels).
  double prefix_target = 0.80;
  double full_target = 0.90;
  std::uint32_t passes = 60;  // at most; a pass that moves nothing ends it
  // Then passes that raise the prefixes' average mindists without letting
  // any pair below the worst weighted distance reached.
  std::uint32_t spread_passes = 0;
  ProgressiveStart start = ProgressiveStart::Fpo;
  double jitter = 0.2;  // the lattice start's jitter, in lattice cells
  // For building level by level (level_build.h), not stored: only positions
  // >= first_free move, and with `flat` every pair weighs the same (plain
  // local FPO of the free points among the fixed ones).
  std::uint32_t first_free = 0;
  bool flat = false;

  // The canonical JSON of these options, stored with the order and the set
  // ("start" and "jitter" only for the lattice start, so the FPO start's
  // JSON is what it was before the lattice start existed).
  std::string params_json() const;
};

struct RelaxResult {
  PointList points;  // in the same nested order as the input
  std::uint32_t passes = 0;
  double worst_ratio = 0;  // min over prefixes of delta_X(prefix) / target, by the weights
};

// `nested` holds a set in nested order (position i belongs to every prefix of
// size > i). Pair (i, j) must keep distance >= s * w(max(level i, level j))
// with w(l) = max over l' >= l of target(l') * d_max(size l'); each point in
// turn moves to the best of: its position, the circumcentres of triples of
// its most constraining neighbours, refined by a compass search, if that
// raises its own s (the smallest weighted distance to the others). Then
// `spread_passes` passes move each point, by compass search, to raise the sum
// over the prefixes it belongs to of its nearest-neighbour distance there
// over (d_max * size) (its share of each prefix's delta-bar), keeping every
// pair's weighted distance at or above the worst reached before.
// Deterministic.
RelaxResult relax_nested(const PointList& nested, const RelaxOptions& options);

}  // namespace fpo::gen
