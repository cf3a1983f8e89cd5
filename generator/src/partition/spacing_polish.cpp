// SPDX-License-Identifier: GPL-3.0-or-later
#include "partition/spacing_polish.h"

#include <algorithm>
#include <deque>
#include <stdexcept>

namespace fpo::gen {

void polish_spacing(SubsetLabelling& state, const NeighbourLists& near, const std::vector<std::uint32_t>& start,
                    double floor2, double wake_radius) {
  const double wake2 = wake_radius * wake_radius;
  if (wake2 > near.radius2()) throw std::invalid_argument("polish_spacing: the neighbour lists are too short");
  std::vector<char> queued(state.labels().size(), 0);
  std::deque<std::uint32_t> queue;
  auto enqueue = [&](std::uint32_t x) {
    if (queued[x]) return;
    queued[x] = 1;
    queue.push_back(x);
  };
  for (const std::uint32_t x : start) enqueue(x);
  // A gain within rounding noise is none, so that the climb ends: the sum
  // grows by more than this with every swap.
  const double noise = 1e-12 * state.sum_nearest() / static_cast<double>(state.labels().size());
  std::vector<std::uint32_t> woken;
  while (!queue.empty()) {
    const std::uint32_t p = queue.front();
    queue.pop_front();
    queued[p] = 0;
    double best_gain = noise;
    std::uint32_t best_r = kNoPoint;
    for (std::uint32_t j = 0; j < state.subsets(); ++j) {
      if (j == state.label(p)) continue;
      const std::uint32_t r = state.nearest_member(j, p);
      const double gain = state.swap_gain(p, r, floor2, best_gain);
      if (gain > best_gain) {
        best_gain = gain;
        best_r = r;
      }
    }
    if (best_r == kNoPoint) continue;
    state.swap(p, best_r);
    // Sorted, so the queue order does not depend on the grid's layout.
    woken.clear();
    for (const std::uint32_t c : {p, best_r}) {
      woken.push_back(c);
      for (const auto& neighbour : near.of(c)) {
        if (!(neighbour.distance2 <= wake2)) break;
        woken.push_back(neighbour.index);
      }
    }
    std::sort(woken.begin(), woken.end());
    for (const std::uint32_t x : woken) enqueue(x);
  }
}

}  // namespace fpo::gen
