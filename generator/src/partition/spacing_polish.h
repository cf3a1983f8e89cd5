// SPDX-License-Identifier: GPL-3.0-or-later
// Raising the subsets' average mindist by exchanging points between subsets,
// without lowering their worst mindist.
#pragma once

#include <cstdint>
#include <vector>

#include "partition/neighbour_lists.h"
#include "partition/subset_labelling.h"

namespace fpo::gen {

// Hill climbing on state.sum_nearest(): each point in turn takes the swap
// that raises it most, with the nearest point of every other subset, among
// swaps that bring no two points of a subset closer than sqrt(floor2). Starts
// with the points `start`; each swap re-queues the points within
// `wake_radius` of the two swapped (`near` must reach that far; throws
// std::invalid_argument otherwise). Ends when no queued point has a gaining
// swap. Deterministic.
void polish_spacing(SubsetLabelling& state, const NeighbourLists& near, const std::vector<std::uint32_t>& start,
                    double floor2, double wake_radius);

}  // namespace fpo::gen
