// SPDX-License-Identifier: MIT
// Independent O(n^2) reference measures for tests: deliberately the simplest
// possible code, sharing nothing with the library's grid search.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace fpo_test {

inline double torus_distance2(double ax, double ay, double bx, double by) {
  double dx = std::fabs(ax - bx);
  double dy = std::fabs(ay - by);
  dx = std::min(dx, 1 - dx);
  dy = std::min(dy, 1 - dy);
  return dx * dx + dy * dy;
}

struct BruteQuality {
  double d_min = 0;
  double d_avg = 0;
  std::vector<double> local;  // per point: distance to its nearest other point
};

// `xy` holds n interleaved (x, y) pairs.
inline BruteQuality brute_force_quality(const double* xy, std::size_t n) {
  BruteQuality q;
  q.local.assign(n, std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j)
      if (i != j)
        q.local[i] = std::min(q.local[i], torus_distance2(xy[2 * i], xy[2 * i + 1], xy[2 * j], xy[2 * j + 1]));
  double sum = 0;
  q.d_min = std::numeric_limits<double>::infinity();
  for (double& d : q.local) {
    d = std::sqrt(d);
    q.d_min = std::min(q.d_min, d);
    sum += d;
  }
  q.d_avg = sum / static_cast<double>(n);
  return q;
}

inline double brute_d_max(std::size_t n) { return std::sqrt(2.0 / (std::sqrt(3.0) * static_cast<double>(n))); }

}  // namespace fpo_test
