// SPDX-License-Identifier: MIT
// The toroidal squared distance of the runtime's exact measure and of the
// generator (its optimizer, partitions, orders and analysis). One formula,
// inline everywhere: the measure the generator stores for a set is the
// library's to the bit, and the grid measure equals a brute-force loop.
#pragma once

#include <algorithm>
#include <cmath>

namespace fpo::detail {

// dx = min(|xa - xb|, 1 - |xa - xb|), likewise dy; returns dx^2 + dy^2.
inline double torus_dist2(double xa, double ya, double xb, double yb) noexcept {
  double dx = std::fabs(xa - xb);
  double dy = std::fabs(ya - yb);
  dx = std::min(dx, 1.0 - dx);
  dy = std::min(dy, 1.0 - dy);
  return dx * dx + dy * dy;
}

}  // namespace fpo::detail
