// SPDX-License-Identifier: GPL-3.0-or-later
#include "partition/neighbour_lists.h"

#include <algorithm>
#include <cmath>

namespace fpo::gen {

NeighbourLists::NeighbourLists(const PointList& points, double radius)
    : radius2_(radius * radius), offsets_(points.size() + 1, 0) {
  const auto n = static_cast<std::uint32_t>(points.size());
  // Buckets a little wider than the radius, so that a point's neighbours lie
  // in its bucket's 3 x 3 block (with room for rounding); below 3 buckets a
  // side the block would wrap onto itself, so one bucket holds everything.
  const double per_side = radius > 0 ? std::floor(0.999 / radius) : 1024.0;
  const int g = per_side >= 3 ? static_cast<int>(std::min(per_side, 1024.0)) : 1;
  auto bucket_coord = [g](double c) {
    const int b = static_cast<int>(c * g);
    return b < g ? b : g - 1;
  };
  const std::size_t buckets = static_cast<std::size_t>(g) * static_cast<std::size_t>(g);
  std::vector<std::uint32_t> start(buckets + 1, 0), members(n);
  std::vector<std::uint32_t> bucket_of(n);
  for (std::uint32_t i = 0; i < n; ++i) {
    bucket_of[i] = static_cast<std::uint32_t>(bucket_coord(points[i].y) * g + bucket_coord(points[i].x));
    ++start[bucket_of[i] + 1];
  }
  for (std::size_t b = 0; b < buckets; ++b) start[b + 1] += start[b];
  std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
  for (std::uint32_t i = 0; i < n; ++i) members[fill[bucket_of[i]]++] = i;

  // About pi r^2 n neighbours each: one allocation, not a growing vector.
  const double expected = std::min(1.0, 3.2 * radius2_) * n;
  entries_.reserve(static_cast<std::size_t>(expected * 1.1 + 8) * n);
  auto wrap = [g](int c) { return c < 0 ? c + g : c >= g ? c - g : c; };
  for (std::uint32_t i = 0; i < n; ++i) {
    const std::size_t first = entries_.size();
    const int bx = static_cast<int>(bucket_of[i] % static_cast<std::uint32_t>(g));
    const int by = static_cast<int>(bucket_of[i] / static_cast<std::uint32_t>(g));
    const int reach = g >= 3 ? 1 : 0;
    for (int dy = -reach; dy <= reach; ++dy)
      for (int dx = -reach; dx <= reach; ++dx) {
        const std::size_t b = static_cast<std::size_t>(wrap(by + dy) * g + wrap(bx + dx));
        for (std::uint32_t slot = start[b]; slot < start[b + 1]; ++slot) {
          const std::uint32_t j = members[slot];
          if (j == i) continue;
          const double d2 = torus_distance2(points[i], points[j]);
          if (d2 <= radius2_) entries_.push_back({d2, j});
        }
      }
    std::sort(entries_.begin() + static_cast<std::ptrdiff_t>(first), entries_.end(),
              [](const Neighbour& a, const Neighbour& b) {
                return a.distance2 < b.distance2 || (a.distance2 == b.distance2 && a.index < b.index);
              });
    offsets_[i + 1] = entries_.size();
  }
}

}  // namespace fpo::gen
