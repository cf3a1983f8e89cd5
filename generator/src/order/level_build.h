// SPDX-License-Identifier: GPL-3.0-or-later
// The level-by-level baseline of docs/progressive.md: a progressive set built
// level by level, each new half placed at the farthest points and optimized
// with the earlier points fixed.
#pragma once

#include <cstdint>

#include "torus/point.h"

namespace fpo::gen {

struct LevelBuildOptions {
  std::uint32_t first = 16;       // FPO on the first `first` points (a power of two)
  std::uint32_t candidates = 64;  // per new point: the farthest of this many hashed candidates
  std::uint32_t passes = 30;      // local FPO passes of each new half, earlier points fixed
};

// n points in nested order: positions [0, first) an FPO set of `first` points
// (from the uniform start of `seed`), each next level inserted by best
// candidate and relaxed with the earlier levels fixed. Deterministic.
PointList build_levels(std::uint32_t n, std::uint64_t seed, const LevelBuildOptions& options = {});

}  // namespace fpo::gen
