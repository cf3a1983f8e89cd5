// SPDX-License-Identifier: GPL-3.0-or-later
#include "measures/quadrature.h"

#include <cmath>
#include <stdexcept>

namespace fpo::gen::analysis {

GaussLegendreRule gauss_legendre(int m) {
  if (m < 1 || m > 64) throw std::invalid_argument("Gauss-Legendre: 1 <= m <= 64");
  const double pi = std::acos(-1.0);
  GaussLegendreRule rule;
  rule.nodes.resize(m);
  rule.weights.resize(m);
  for (int i = 0; i < m; ++i) {
    // Root i of P_m, from the classical cosine guess; Newton converges in a
    // few steps. Recurrence: (j+1) P_{j+1} = (2j+1) x P_j - j P_{j-1}.
    double x = std::cos(pi * (i + 0.75) / (m + 0.5));
    double derivative = 0;
    for (int step = 0; step < 100; ++step) {
      double p0 = 1, p1 = x;
      for (int j = 1; j < m; ++j) {
        const double p2 = ((2 * j + 1) * x * p1 - j * p0) / (j + 1);
        p0 = p1;
        p1 = p2;
      }
      derivative = m * (x * p1 - p0) / (x * x - 1);
      const double dx = p1 / derivative;
      x -= dx;
      if (std::fabs(dx) < 1e-15) break;  // converged quadratically: x is exact to rounding
    }
    // cos guesses run from +1 down; store ascending.
    rule.nodes[m - 1 - i] = x;
    rule.weights[m - 1 - i] = 2 / ((1 - x * x) * derivative * derivative);
  }
  return rule;
}

}  // namespace fpo::gen::analysis
