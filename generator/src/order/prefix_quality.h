// SPDX-License-Identifier: GPL-3.0-or-later
// The exact quality of a nested order's prefixes.
#pragma once

#include <fpo/fpo.h>

#include <cstdint>
#include <vector>

#include "partition/partition.h"
#include "torus/point.h"

namespace fpo::gen {

struct PrefixQuality {
  std::uint32_t m = 0;    // the first m points of the order
  fpo_quality quality{};  // by fpo_measure, normalized by d_max of m points
};

// Every prefix of prefix_sizes(n) with m >= 2, by the runtime's exact measure.
std::vector<PrefixQuality> measure_prefixes(const PointList& points, const Permutation& order);

// The same for every m in [from, n] (m >= 2): for the graceful-degradation
// figures, O(n^2) in total.
std::vector<PrefixQuality> measure_all_prefixes(const PointList& points, const Permutation& order, std::uint32_t from);

// The worst delta_X and delta-bar over the prefixes with m >= min(16, n) (the
// whole set included): what the store keeps per order and ranks orders by.
struct WorstPrefix {
  double delta_min = 0;
  double delta_avg = 0;
};
WorstPrefix worst_prefix(const std::vector<PrefixQuality>& prefixes);

}  // namespace fpo::gen
