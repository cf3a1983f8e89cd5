// SPDX-License-Identifier: GPL-3.0-or-later
#include "order/prefix_quality.h"

#include <algorithm>

#include "optimizer/optimize.h"
#include "order/nested_order.h"

namespace fpo::gen {

namespace {

PrefixQuality measure_prefix(const PointList& ordered, std::uint32_t m) {
  const PointList prefix(ordered.begin(), ordered.begin() + m);
  return {m, measure_quality(prefix)};
}

}  // namespace

std::vector<PrefixQuality> measure_prefixes(const PointList& points, const Permutation& order) {
  const PointList ordered = in_order(points, order);
  std::vector<PrefixQuality> out;
  for (const std::uint32_t m : prefix_sizes(static_cast<std::uint32_t>(ordered.size())))
    if (m >= 2) out.push_back(measure_prefix(ordered, m));
  return out;
}

std::vector<PrefixQuality> measure_all_prefixes(const PointList& points, const Permutation& order, std::uint32_t from) {
  const PointList ordered = in_order(points, order);
  std::vector<PrefixQuality> out;
  for (std::uint32_t m = std::max<std::uint32_t>(from, 2); m <= ordered.size(); ++m)
    out.push_back(measure_prefix(ordered, m));
  return out;
}

}  // namespace fpo::gen
