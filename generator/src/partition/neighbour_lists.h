// SPDX-License-Identifier: GPL-3.0-or-later
// Every point's neighbours within one fixed radius on the torus, nearest
// first, in flat arrays: the refined partitioner's points never move (only
// their subsets change), so its radius queries become prefix scans of a list
// instead of grid walks.
#pragma once

#include <cstdint>
#include <vector>

#include "torus/point.h"

namespace fpo::gen {

class NeighbourLists {
 public:
  struct Neighbour {
    double distance2;  // torus_distance2(point i, point index)
    std::uint32_t index;
  };
  struct Range {
    const Neighbour* first;
    const Neighbour* last;
    const Neighbour* begin() const { return first; }
    const Neighbour* end() const { return last; }
  };

  // Point i's list holds every other point j with torus_distance2(i, j) <=
  // radius * radius, by ascending (distance2, index).
  NeighbourLists(const PointList& points, double radius);

  double radius2() const { return radius2_; }
  Range of(std::uint32_t i) const { return {entries_.data() + offsets_[i], entries_.data() + offsets_[i + 1]}; }

 private:
  double radius2_;
  std::vector<std::size_t> offsets_;  // point i's entries: [offsets_[i], offsets_[i + 1])
  std::vector<Neighbour> entries_;
};

}  // namespace fpo::gen
