// SPDX-License-Identifier: GPL-3.0-or-later
#include "measures/stratification.h"

#include <cmath>
#include <vector>

namespace fpo::gen::analysis {
namespace {

bool power_of_two(std::size_t n) { return n != 0 && (n & (n - 1)) == 0; }

unsigned log2_exact(std::size_t n) {
  unsigned m = 0;
  while ((std::size_t{1} << m) < n) ++m;
  return m;
}

template <class StratumOf>
bool one_per_stratum(const PointList& points, std::size_t strata, StratumOf stratum_of) {
  if (points.size() != strata) return false;
  std::vector<unsigned char> seen(strata);
  for (const Point2& p : points) {
    const std::size_t s = stratum_of(p);
    if (s >= strata || seen[s]) return false;
    seen[s] = 1;
  }
  return true;
}

}  // namespace

std::size_t exact_stratum(double x, std::size_t n) {
  const double nd = static_cast<double>(n);
  double j = std::floor(x * nd);
  // x*n - j with one rounding: its sign is exact.
  if (std::fma(x, nd, -j) < 0)
    j -= 1;
  else if (std::fma(x, nd, -(j + 1)) >= 0)
    j += 1;
  return static_cast<std::size_t>(j);
}

bool is_stratified_x(const PointList& points) {
  const std::size_t n = points.size();
  return n > 0 && one_per_stratum(points, n, [n](const Point2& p) { return exact_stratum(p.x, n); });
}

bool is_stratified_y(const PointList& points) {
  const std::size_t n = points.size();
  return n > 0 && one_per_stratum(points, n, [n](const Point2& p) { return exact_stratum(p.y, n); });
}

int first_failing_net_shape(const PointList& points) {
  const std::size_t n = points.size();
  if (!power_of_two(n)) return -2;
  const unsigned m = log2_exact(n);
  for (unsigned k = 0; k <= m; ++k) {
    const std::size_t nx = std::size_t{1} << k, ny = std::size_t{1} << (m - k);
    // Powers of two scale doubles exactly: floor(x * 2^k) is exact.
    const bool ok = one_per_stratum(points, n, [nx, ny](const Point2& p) {
      return static_cast<std::size_t>(p.x * static_cast<double>(nx)) * ny +
             static_cast<std::size_t>(p.y * static_cast<double>(ny));
    });
    if (!ok) return static_cast<int>(k);
  }
  return -1;
}

bool is_dyadic_net(const PointList& points) { return first_failing_net_shape(points) == -1; }

}  // namespace fpo::gen::analysis
