// SPDX-License-Identifier: GPL-3.0-or-later
// A nested order's prefix statistics as the store keeps them: each
// prefix's exact quality, and the worst over the prefixes that rank an order.
// Measured by order/prefix_quality.h; stored and read by store/store.h.
#pragma once

#include <fpo/fpo.h>

#include <cstdint>
#include <vector>

namespace fpo::gen {

struct PrefixQuality {
  std::uint32_t m = 0;    // the first m points of the order
  fpo_quality quality{};  // by fpo_measure, normalized by d_max of m points
};

// The worst delta_X and delta-bar over the prefixes with m >= min(16, n) (the
// whole set included): what the store keeps per order and ranks orders by.
struct WorstPrefix {
  double delta_min = 0;
  double delta_avg = 0;
};
WorstPrefix worst_prefix(const std::vector<PrefixQuality>& prefixes);

}  // namespace fpo::gen
