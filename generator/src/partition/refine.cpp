// SPDX-License-Identifier: GPL-3.0-or-later
// The refined partitioner: greedy, then exchanges of points between subsets
// that walk from greedy's split towards a higher worst subset while the mean
// subset average mindist stays at least greedy's.
//
//   1. Greedy's split; its sum of nearest-neighbour distances within subsets
//      (n / k times the sum of subset delta-bars, up to d_max) is the bar.
//   2. Polish: hill climbing on that sum, never lowering the worst mindist.
//   3. Walk: ask for a worst mindist 1% above the current one, repair the
//      same-subset pairs closer than that (tabu search), polish again
//      around the changed points; a stage whose sum meets the bar is the
//      new result. Stop when a repair fails or the sum falls 1% below the
//      bar (later stages rarely win it back).
//
// Every step is deterministic, so equal input gives an equal split.
#include <algorithm>
#include <cmath>

#include "partition/conflict_repair.h"
#include "partition/neighbour_lists.h"
#include "partition/partition.h"
#include "partition/spacing_polish.h"
#include "partition/subset_labelling.h"

namespace fpo::gen {

namespace {

constexpr double kStep = 0.01;       // raise of the worst mindist asked per stage
constexpr double kTolerance = 0.01;  // how far below the bar the walk may go
constexpr double kSwapRadius = 1.5;  // repair swaps, in subset point spacings
constexpr double kWakeRadius = 1.0;  // polish re-queueing, in subset point spacings
constexpr std::uint64_t kRepairSwapsPerPoint = 5;

std::vector<std::uint32_t> labels_of(const Permutation& permutation, std::uint32_t k) {
  const std::size_t m = permutation.size() / k;
  std::vector<std::uint32_t> labels(permutation.size());
  for (std::size_t position = 0; position < permutation.size(); ++position)
    labels[permutation[position]] = static_cast<std::uint32_t>(position / m);
  return labels;
}

Permutation permutation_of(const std::vector<std::uint32_t>& labels, std::uint32_t k) {
  Permutation permutation;
  permutation.reserve(labels.size());
  for (std::uint32_t j = 0; j < k; ++j)
    for (std::uint32_t i = 0; i < labels.size(); ++i)
      if (labels[i] == j) permutation.push_back(i);
  return permutation;
}

}  // namespace

Permutation partition_refined(const PointList& points, std::uint32_t k) {
  const std::size_t n = points.size();
  const double spacing = fpo_d_max(n / k);
  // Every radius below is at most the swap radius (a subset's mindist stays
  // below its d_max), except a repair threshold in a degenerate case, which
  // then gets longer lists.
  NeighbourLists near(points, kSwapRadius * spacing);
  const double wake = kWakeRadius * spacing, wake2 = wake * wake;

  SubsetLabelling state(points, k, labels_of(partition_greedy(points, k, &near), k), &near);
  const double bar = state.sum_nearest();
  std::vector<std::uint32_t> everyone(n);
  for (std::uint32_t i = 0; i < n; ++i) everyone[i] = i;
  polish_spacing(state, near, everyone, state.worst2(), wake);
  std::vector<std::uint32_t> best = state.labels();

  std::vector<std::uint32_t> before, changed;
  std::vector<char> woken(n);
  while (true) {
    const double worst2 = state.worst2();
    before = state.labels();
    const double asked = std::sqrt(worst2) * (1 + kStep);
    if (asked * asked > near.radius2()) near = NeighbourLists(points, asked);
    if (!repair_conflicts(state, near, asked * asked, kSwapRadius * spacing, kRepairSwapsPerPoint * n)) break;
    // Coincident points (worst 0) could otherwise loop forever.
    if (!(state.worst2() > worst2)) break;
    // The moved points and those within the wake radius, ascending.
    std::fill(woken.begin(), woken.end(), 0);
    for (std::uint32_t i = 0; i < n; ++i)
      if (state.label(i) != before[i]) {
        woken[i] = 1;
        for (const auto& neighbour : near.of(i)) {
          if (!(neighbour.distance2 <= wake2)) break;
          woken[neighbour.index] = 1;
        }
      }
    changed.clear();
    for (std::uint32_t i = 0; i < n; ++i)
      if (woken[i]) changed.push_back(i);
    polish_spacing(state, near, changed, state.worst2(), wake);
    const double sum = state.sum_nearest();
    if (sum >= bar) best = state.labels();
    if (sum < bar * (1 - kTolerance)) break;
  }
  return permutation_of(best, k);
}

}  // namespace fpo::gen
