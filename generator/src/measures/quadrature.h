// SPDX-License-Identifier: GPL-3.0-or-later
// Gauss–Legendre quadrature, composite over equal panels: the zone plate's
// analytic pixel integrals (zoneplate.cpp) are built from it.
#pragma once

#include <cstddef>
#include <vector>

namespace fpo::gen::analysis {

// The m-point rule on [-1, 1]: exact for polynomials of degree 2m - 1.
struct GaussLegendreRule {
  std::vector<double> nodes;    // ascending
  std::vector<double> weights;  // sum to 2
};

// Nodes by Newton's method on the Legendre polynomial P_m (to full double
// precision), 1 <= m <= 64; throws std::invalid_argument otherwise.
GaussLegendreRule gauss_legendre(int m);

// The integral of f over [a, b] by `rule` on each of `panels` equal panels.
template <class F>
auto integrate(const GaussLegendreRule& rule, double a, double b, int panels, F f) -> decltype(f(a)) {
  const double h = (b - a) / panels;
  decltype(f(a)) sum{};
  for (int p = 0; p < panels; ++p) {
    const double mid = a + (p + 0.5) * h;
    decltype(f(a)) panel{};
    for (std::size_t i = 0; i < rule.nodes.size(); ++i) panel += rule.weights[i] * f(mid + 0.5 * h * rule.nodes[i]);
    sum += 0.5 * h * panel;
  }
  return sum;
}

}  // namespace fpo::gen::analysis
