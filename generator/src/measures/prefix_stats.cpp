// SPDX-License-Identifier: GPL-3.0-or-later
#include "measures/prefix_stats.h"

#include <algorithm>

namespace fpo::gen {

WorstPrefix worst_prefix(const std::vector<PrefixQuality>& prefixes) {
  if (prefixes.empty()) return {};
  const std::uint32_t from = std::min<std::uint32_t>(16, prefixes.back().m);
  WorstPrefix worst{2.0, 2.0};
  for (const PrefixQuality& p : prefixes) {
    if (p.m < from) continue;
    worst.delta_min = std::min(worst.delta_min, p.quality.delta_min);
    worst.delta_avg = std::min(worst.delta_avg, p.quality.delta_avg);
  }
  return worst;
}

}  // namespace fpo::gen
