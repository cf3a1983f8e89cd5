// SPDX-License-Identifier: GPL-3.0-or-later
#include "measures/irregularity.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <limits>
#include <stdexcept>
#include <vector>

#include "measures/spectrum.h"

namespace fpo::gen::analysis {
namespace {

constexpr int kNeighbours = 6;

struct Neighbour {
  double d2;
  std::uint32_t index;
  double dx, dy;
  bool operator<(const Neighbour& o) const { return d2 != o.d2 ? d2 < o.d2 : index < o.index; }
};

double wrapped_delta(double d) {
  if (d > 0.5) return d - 1;
  if (d < -0.5) return d + 1;
  return d;
}

}  // namespace

HexaticOrder hexatic_order(const PointList& points) {
  const std::size_t n = points.size();
  if (n < kNeighbours + 1) throw std::invalid_argument("hexatic order needs at least 7 points");
  // A bucket grid of about 2 points per cell; rings of cells are scanned until
  // the sixth nearest is closer than any unscanned cell can be.
  const int cells = std::max(1, static_cast<int>(std::sqrt(static_cast<double>(n) / 2)));
  std::vector<std::vector<std::uint32_t>> bucket(static_cast<std::size_t>(cells) * cells);
  auto cell_of = [cells](double c) { return std::min(cells - 1, static_cast<int>(c * cells)); };
  for (std::uint32_t i = 0; i < n; ++i)
    bucket[static_cast<std::size_t>(cell_of(points[i].y)) * cells + cell_of(points[i].x)].push_back(i);
  const double side = 1.0 / cells;
  std::complex<double> sum_psi = 0;
  double sum_abs = 0;
  std::vector<Neighbour> found;
  for (std::uint32_t j = 0; j < n; ++j) {
    const Point2& p = points[j];
    const int cx = cell_of(p.x), cy = cell_of(p.y);
    found.clear();
    auto visit = [&](int x, int y) {
      x = ((x % cells) + cells) % cells;
      y = ((y % cells) + cells) % cells;
      for (const std::uint32_t k : bucket[static_cast<std::size_t>(y) * cells + x]) {
        if (k == j) continue;
        const double dx = wrapped_delta(points[k].x - p.x), dy = wrapped_delta(points[k].y - p.y);
        found.push_back({dx * dx + dy * dy, k, dx, dy});
      }
    };
    for (int r = 0;; ++r) {
      if (2 * r + 1 >= cells) {  // rings would wrap: take every point
        found.clear();
        for (int y = 0; y < cells; ++y)
          for (int x = 0; x < cells; ++x) visit(x, y);
        break;
      }
      for (int dx = -r; dx <= r; ++dx) {
        visit(cx + dx, cy - r);
        if (r > 0) visit(cx + dx, cy + r);
      }
      for (int dy = -r + 1; dy <= r - 1; ++dy) {
        visit(cx - r, cy + dy);
        visit(cx + r, cy + dy);
      }
      if (found.size() >= kNeighbours) {
        std::nth_element(found.begin(), found.begin() + (kNeighbours - 1), found.end());
        const double reach = r * side;
        if (found[kNeighbours - 1].d2 <= reach * reach) break;
      }
    }
    std::partial_sort(found.begin(), found.begin() + kNeighbours, found.end());
    std::complex<double> psi = 0;
    for (int k = 0; k < kNeighbours; ++k) psi += std::polar(1.0, 6 * std::atan2(found[k].dy, found[k].dx));
    psi /= kNeighbours;
    sum_psi += psi;
    sum_abs += std::abs(psi);
  }
  return {std::abs(sum_psi) / static_cast<double>(n), sum_abs / static_cast<double>(n)};
}

double spectrum_peak_ratio(const PointList& points, int size) {
  const Periodogram p = periodogram({points}, size);
  const std::vector<SpectrumRing> rings = radial_spectrum(p);
  double peak = 0;
  const int half = size / 2;
  for (int ky = -half; ky < half; ++ky)
    for (int kx = -half; kx < half; ++kx) {
      const auto r = static_cast<int>(std::lround(std::sqrt(static_cast<double>(kx * kx + ky * ky))));
      if (r < 1 || r >= half) continue;
      const double mean = rings[static_cast<std::size_t>(r)].mean_power;
      if (mean > 0) peak = std::max(peak, p.at(kx, ky) / mean);
    }
  return peak;
}

int spectrum_peak_size(std::size_t n) {
  const auto s = static_cast<int>(std::ceil(4 * std::sqrt(static_cast<double>(n))));
  return std::clamp(s + (s & 1), 16, 256);
}

}  // namespace fpo::gen::analysis
