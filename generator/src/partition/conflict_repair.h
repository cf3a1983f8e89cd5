// SPDX-License-Identifier: GPL-3.0-or-later
// Removing every pair of same-subset points closer than a threshold, by
// exchanging points between subsets.
#pragma once

#include <cstdint>

#include "partition/neighbour_lists.h"
#include "partition/subset_labelling.h"

namespace fpo::gen {

// Deterministic tabu search over swaps of two points of different subsets
// within `swap_radius` of each other, minimizing the number of same-subset
// pairs closer than sqrt(threshold2). True once there are none: the state
// then holds that labelling (its swaps applied in the search's order). False
// if `budget` swaps did not get there: the state is then unchanged. `near`
// must reach both radii (throws std::invalid_argument otherwise).
bool repair_conflicts(SubsetLabelling& state, const NeighbourLists& near, double threshold2, double swap_radius,
                      std::uint64_t budget);

}  // namespace fpo::gen
