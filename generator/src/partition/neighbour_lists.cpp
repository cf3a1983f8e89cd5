// SPDX-License-Identifier: GPL-3.0-or-later
#include "partition/neighbour_lists.h"

#include <algorithm>
#include <cmath>

#include "torus/point_grid.h"

namespace fpo::gen {

NeighbourLists::NeighbourLists(const PointList& points, double radius)
    : radius2_(radius * radius), offsets_(points.size() + 1, 0) {
  // Cells about as wide as the radius: a query then walks a few cells.
  const double per_cell = radius > 0 ? 1.0 / (radius * radius) : static_cast<double>(points.size());
  TorusGrid grid(points, static_cast<std::size_t>(std::clamp(per_cell, 1.0, static_cast<double>(points.size()) + 1)));
  for (std::uint32_t i = 0; i < points.size(); ++i) grid.insert(i);
  for (std::uint32_t i = 0; i < points.size(); ++i) {
    const std::size_t start = entries_.size();
    // for_each_near keeps distance2 <= radius * radius, the bound promised.
    grid.for_each_near(points[i], radius, [&](std::uint32_t j, double d2) {
      if (j != i) entries_.push_back({d2, j});
    });
    std::sort(entries_.begin() + static_cast<std::ptrdiff_t>(start), entries_.end(),
              [](const Neighbour& a, const Neighbour& b) {
                return a.distance2 < b.distance2 || (a.distance2 == b.distance2 && a.index < b.index);
              });
    offsets_[i + 1] = entries_.size();
  }
}

}  // namespace fpo::gen
