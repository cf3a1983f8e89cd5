// SPDX-License-Identifier: GPL-3.0-or-later
// The exact quality of a nested order's prefixes.
#pragma once

#include <fpo/fpo.h>

#include <cstdint>
#include <vector>

#include "measures/prefix_stats.h"
#include "partition/partition.h"
#include "torus/point.h"

namespace fpo::gen {

// Every prefix of prefix_sizes(n) with m >= 2, by the runtime's exact measure.
std::vector<PrefixQuality> measure_prefixes(const PointList& points, const Permutation& order);

// The same for every m in [from, n] (m >= 2): for the graceful-degradation
// figures, O(n^2) in total.
std::vector<PrefixQuality> measure_all_prefixes(const PointList& points, const Permutation& order, std::uint32_t from);

}  // namespace fpo::gen
