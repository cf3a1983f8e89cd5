// SPDX-License-Identifier: GPL-3.0-or-later
#include "measures/spectrum.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <map>
#include <ostream>
#include <stdexcept>
#include <string>
#include <utility>

namespace fpo::gen::analysis {
namespace {

const double kTwoPi = 2 * std::acos(-1.0);

// exp(-2 pi i k x) for k in [-S/2, S/2), point-major: table[j * S + k + S/2].
// The phase k x is reduced to [-1/2, 1/2] cycles first, so cos and sin see
// small arguments and exp(0) is exactly 1.
void fill_exponentials(const PointList& points, bool y, int size, std::vector<double>& re, std::vector<double>& im) {
  const std::size_t s = static_cast<std::size_t>(size);
  re.resize(points.size() * s);
  im.resize(points.size() * s);
  for (std::size_t j = 0; j < points.size(); ++j) {
    const double x = y ? points[j].y : points[j].x;
    for (int k = -size / 2; k < size / 2; ++k) {
      const double cycles = k * x;
      const double angle = kTwoPi * (cycles - std::nearbyint(cycles));
      re[j * s + static_cast<std::size_t>(k + size / 2)] = std::cos(angle);
      im[j * s + static_cast<std::size_t>(k + size / 2)] = -std::sin(angle);
    }
  }
}

// Adds |F(k)|^2 / n * weight to `power` for one set, F(kx, ky) = sum_j
// ex_j(kx) ey_j(ky). Rows of ky go in blocks so the block's accumulators stay
// in cache while the x table streams past; the inner loop over kx vectorizes.
void accumulate_set(const PointList& points, int size, double weight, std::vector<double>& power) {
  std::vector<double> xre, xim, yre, yim;
  fill_exponentials(points, false, size, xre, xim);
  fill_exponentials(points, true, size, yre, yim);
  const std::size_t s = static_cast<std::size_t>(size), n = points.size();
  constexpr std::size_t kBlock = 8;
  std::vector<double> fre(kBlock * s), fim(kBlock * s);
  for (std::size_t row0 = 0; row0 < s; row0 += kBlock) {
    const std::size_t rows = std::min(kBlock, s - row0);
    std::fill(fre.begin(), fre.end(), 0.0);
    std::fill(fim.begin(), fim.end(), 0.0);
    for (std::size_t j = 0; j < n; ++j) {
      const double* ar = &xre[j * s];
      const double* ai = &xim[j * s];
      for (std::size_t b = 0; b < rows; ++b) {
        const double br = yre[j * s + row0 + b], bi = yim[j * s + row0 + b];
        double* fr = &fre[b * s];
        double* fi = &fim[b * s];
        for (std::size_t kx = 0; kx < s; ++kx) {
          fr[kx] += ar[kx] * br - ai[kx] * bi;
          fi[kx] += ar[kx] * bi + ai[kx] * br;
        }
      }
    }
    for (std::size_t b = 0; b < rows; ++b)
      for (std::size_t kx = 0; kx < s; ++kx) {
        const double f2 = fre[b * s + kx] * fre[b * s + kx] + fim[b * s + kx] * fim[b * s + kx];
        power[(row0 + b) * s + kx] += weight * f2 / static_cast<double>(n);
      }
  }
}

}  // namespace

double Periodogram::at(int kx, int ky) const {
  if (kx < -size / 2 || kx >= size / 2 || ky < -size / 2 || ky >= size / 2)
    throw std::out_of_range("periodogram: frequency outside [-S/2, S/2)^2");
  return power[static_cast<std::size_t>(ky + size / 2) * static_cast<std::size_t>(size) +
               static_cast<std::size_t>(kx + size / 2)];
}

Periodogram periodogram(const std::vector<PointList>& sets, int size) {
  if (size < 2 || size > 4096 || size % 2 != 0)
    throw std::invalid_argument("periodogram: the size must be even, in [2, 4096], not " + std::to_string(size));
  if (sets.empty()) throw std::invalid_argument("periodogram: no point sets");
  const std::size_t n = sets.front().size();
  for (const PointList& set : sets)
    if (set.size() != n || n == 0) throw std::invalid_argument("periodogram: every set needs the same n >= 1");
  Periodogram p;
  p.size = size;
  p.points = n;
  p.sets = sets.size();
  p.power.assign(static_cast<std::size_t>(size) * static_cast<std::size_t>(size), 0.0);
  for (const PointList& set : sets) accumulate_set(set, size, 1.0 / static_cast<double>(sets.size()), p.power);
  return p;
}

double periodogram_at(const PointList& points, int kx, int ky) {
  std::complex<double> sum = 0;
  for (const Point2& q : points) sum += std::polar(1.0, -kTwoPi * (kx * q.x + ky * q.y));
  return std::norm(sum) / static_cast<double>(points.size());
}

std::vector<SpectrumRing> radial_spectrum(const Periodogram& p) {
  const int half = p.size / 2;
  // Calls visit(ring, P(k)) for every k in a complete ring.
  const auto for_each_frequency = [&](auto visit) {
    for (int ky = -half; ky < half; ++ky)
      for (int kx = -half; kx < half; ++kx) {
        const long r = std::lround(std::sqrt(static_cast<double>(kx * kx + ky * ky)));
        if (r < half) visit(static_cast<std::size_t>(r), p.at(kx, ky));
      }
  };
  std::vector<SpectrumRing> rings(static_cast<std::size_t>(half));
  std::vector<double> sum(rings.size(), 0.0), squares(rings.size(), 0.0);
  // Two passes: the ring means, then the spread around them.
  for_each_frequency([&](std::size_t r, double v) {
    ++rings[r].count;
    sum[r] += v;
  });
  for (std::size_t r = 0; r < rings.size(); ++r) rings[r].mean_power = sum[r] / static_cast<double>(rings[r].count);
  for_each_frequency(
      [&](std::size_t r, double v) { squares[r] += (v - rings[r].mean_power) * (v - rings[r].mean_power); });

  const double root_n = std::sqrt(static_cast<double>(p.points));
  for (std::size_t r = 0; r < rings.size(); ++r) {
    SpectrumRing& ring = rings[r];
    ring.radius = static_cast<int>(r);
    ring.frequency = static_cast<double>(r) / root_n;
    const double variance = squares[r] / static_cast<double>(ring.count - 1);
    ring.anisotropy_db = ring.count < 2 || ring.mean_power <= 0
                             ? std::numeric_limits<double>::quiet_NaN()
                             : 10 * std::log10(variance / (ring.mean_power * ring.mean_power));
  }
  return rings;
}

EffectiveNyquist effective_nyquist(const Periodogram& p, double threshold) {
  const int half = p.size / 2;
  // Sum and count of P per |k|^2, over the complete disk |k| < S/2.
  std::map<long, std::pair<double, std::size_t>> by_radius2;
  for (int ky = -half; ky < half; ++ky)
    for (int kx = -half; kx < half; ++kx) {
      const long r2 = long{kx} * kx + long{ky} * ky;
      if (r2 == 0 || r2 >= long{half} * half) continue;
      auto& entry = by_radius2[r2];
      entry.first += p.at(kx, ky);
      ++entry.second;
    }
  const double root_n = std::sqrt(static_cast<double>(p.points));
  double sum = 0;
  std::size_t count = 0;
  for (const auto& [r2, entry] : by_radius2) {
    sum += entry.first;
    count += entry.second;
    if (sum >= threshold * static_cast<double>(count)) return {std::sqrt(static_cast<double>(r2)) / root_n, true};
  }
  return {half / root_n, false};
}

Oscillation oscillation_strength(const std::vector<SpectrumRing>& rings) {
  Oscillation best;
  for (const SpectrumRing& ring : rings)
    if (ring.radius >= 1 && ring.mean_power > best.peak) best = {ring.mean_power, ring.radius, ring.frequency};
  return best;
}

ExrImage periodogram_image(const Periodogram& p) {
  ExrImage image;
  image.width = image.height = p.size;
  ExrChannel channel{"Y", std::vector<float>(p.power.size())};
  // power is already laid out with ky + S/2 as the row and kx + S/2 as the column.
  std::transform(p.power.begin(), p.power.end(), channel.values.begin(),
                 [](double v) { return static_cast<float>(v); });
  image.channels.push_back(std::move(channel));
  return image;
}

void write_spectrum_csv(std::ostream& out, const std::vector<SpectrumRing>& rings) {
  const auto precision = out.precision(10);
  out << "ring,frequency,count,raps,anisotropy_db\n";
  for (const SpectrumRing& ring : rings) {
    out << ring.radius << ',' << ring.frequency << ',' << ring.count << ',' << ring.mean_power << ',';
    if (!std::isnan(ring.anisotropy_db)) out << ring.anisotropy_db;
    out << '\n';
  }
  out.precision(precision);
}

}  // namespace fpo::gen::analysis
