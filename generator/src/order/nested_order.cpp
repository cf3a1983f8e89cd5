// SPDX-License-Identifier: GPL-3.0-or-later
#include "order/nested_order.h"

#include <algorithm>
#include <numeric>
#include <queue>
#include <stdexcept>

#include "optimizer/optimize.h"
#include "torus/point_grid.h"

namespace fpo::gen {

const char* order_method_name(OrderMethod method) {
  switch (method) {
    case OrderMethod::Greedy:
      return "greedy";
    case OrderMethod::Halving:
      return "halving";
    case OrderMethod::Progressive:
      return "progressive";
  }
  return "unknown";
}

OrderMethod parse_order_method(const std::string& name) {
  if (name == "greedy") return OrderMethod::Greedy;
  if (name == "halving") return OrderMethod::Halving;
  if (name == "progressive") return OrderMethod::Progressive;
  throw std::invalid_argument("unknown order method '" + name + "' (known: greedy, halving, progressive)");
}

std::vector<std::uint32_t> prefix_sizes(std::uint32_t n) {
  std::vector<std::uint32_t> sizes;
  for (std::uint64_t m = 1; m <= n; m *= 2) sizes.push_back(static_cast<std::uint32_t>(m));
  if (sizes.empty() || sizes.back() != n) sizes.push_back(n);
  return sizes;
}

PointList in_order(const PointList& points, const Permutation& order) {
  PointList out;
  out.reserve(order.size());
  for (const std::uint32_t i : order) out.push_back(points[i]);
  return out;
}

bool is_permutation_of(const Permutation& order, std::size_t n) {
  if (order.size() != n) return false;
  std::vector<bool> seen(n, false);
  for (const std::uint32_t i : order) {
    if (i >= n || seen[i]) return false;
    seen[i] = true;
  }
  return true;
}

namespace {

// Orders `candidates` farthest-first from the points already in `chosen`
// (which receives them too). Distances to the chosen set only shrink, so a
// max-heap with lazily refreshed keys is exact: an entry whose key is still
// its true distance when it surfaces is the farthest.
std::vector<std::uint32_t> farthest_first(const PointList& points, TorusGrid& chosen,
                                          const std::vector<std::uint32_t>& candidates) {
  struct Entry {
    double distance2;
    std::uint32_t index;
    bool operator<(const Entry& other) const {
      return distance2 < other.distance2 || (distance2 == other.distance2 && index > other.index);
    }
  };
  std::priority_queue<Entry> heap;
  for (const std::uint32_t i : candidates) heap.push({chosen.nearest(points[i]).distance2, i});
  std::vector<std::uint32_t> out;
  out.reserve(candidates.size());
  while (!heap.empty()) {
    Entry top = heap.top();
    heap.pop();
    const double now = chosen.nearest(points[top.index]).distance2;
    if (now < top.distance2) {
      heap.push({now, top.index});
      continue;
    }
    out.push_back(top.index);
    chosen.insert(top.index);
  }
  return out;
}

bool better(const fpo_quality& a, const fpo_quality& b) {
  return a.delta_min > b.delta_min || (a.delta_min == b.delta_min && a.delta_avg > b.delta_avg);
}

}  // namespace

Permutation order_greedy(const PointList& points, std::uint32_t first) {
  const std::size_t n = points.size();
  if (n == 0) return {};
  if (first >= n) throw std::invalid_argument("order_greedy: first point out of range");
  TorusGrid chosen(points, n);
  chosen.insert(first);
  std::vector<std::uint32_t> rest;
  for (std::uint32_t i = 0; i < n; ++i)
    if (i != first) rest.push_back(i);
  Permutation order{first};
  const std::vector<std::uint32_t> tail = farthest_first(points, chosen, rest);
  order.insert(order.end(), tail.begin(), tail.end());
  return order;
}

void order_within_levels(const PointList& points, Permutation& order) {
  const std::vector<std::uint32_t> sizes = prefix_sizes(static_cast<std::uint32_t>(order.size()));
  TorusGrid chosen(points, order.size());
  if (!order.empty()) chosen.insert(order[0]);
  for (std::size_t l = 1; l < sizes.size(); ++l) {
    const std::vector<std::uint32_t> level(order.begin() + sizes[l - 1], order.begin() + sizes[l]);
    const std::vector<std::uint32_t> sorted = farthest_first(points, chosen, level);
    std::copy(sorted.begin(), sorted.end(), order.begin() + sizes[l - 1]);
  }
}

Permutation order_halving(const PointList& points) {
  const std::uint32_t n = static_cast<std::uint32_t>(points.size());
  if (n == 0) return {};
  const std::vector<std::uint32_t> sizes = prefix_sizes(n);
  Permutation order(n);
  std::vector<std::uint32_t> current(n);
  std::iota(current.begin(), current.end(), 0u);
  for (std::size_t l = sizes.size() - 1; l >= 1; --l) {
    const std::uint32_t m = sizes[l - 1];
    std::vector<std::uint32_t> keep;
    if (sizes[l] != 2 * m || m < 2) {
      // n not a power of two (or the last split, 2 -> 1): farthest-point sampling picks.
      PointList sub = in_order(points, current);
      const Permutation fps = order_greedy(sub);
      for (std::uint32_t i = 0; i < m; ++i) keep.push_back(current[fps[i]]);
    } else {
      const PointList sub = in_order(points, current);
      fpo_quality best{};
      best.delta_min = -1;
      for (const PartitionMethod method : {PartitionMethod::Greedy, PartitionMethod::Refined}) {
        const Permutation split = partition_points(sub, 2, method);
        for (std::uint32_t half = 0; half < 2; ++half) {
          std::vector<std::uint32_t> candidate;
          for (std::uint32_t i = half * m; i < (half + 1) * m; ++i) candidate.push_back(current[split[i]]);
          const fpo_quality q = measure_quality(in_order(points, candidate));
          if (better(q, best)) {
            best = q;
            keep = std::move(candidate);
          }
        }
      }
    }
    std::sort(keep.begin(), keep.end());
    std::vector<std::uint32_t> dropped;
    std::set_difference(current.begin(), current.end(), keep.begin(), keep.end(), std::back_inserter(dropped));
    std::copy(dropped.begin(), dropped.end(), order.begin() + m);
    current = std::move(keep);
  }
  order[0] = current[0];
  order_within_levels(points, order);
  return order;
}

}  // namespace fpo::gen
