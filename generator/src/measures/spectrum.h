// SPDX-License-Identifier: GPL-3.0-or-later
// Fourier analysis of point sets on the unit torus: the periodogram, its
// radial average (RAPS) and anisotropy, and two summary numbers.
//
// Units. Frequencies are the integer vectors k = (kx, ky) of the torus's
// Fourier series (cycles per unit length). Reported radii are in units of
// sqrt(n): nu = |k| / sqrt(n), so the hexagonal lattice of n points has its
// first peak at nu = sqrt(2 / sqrt(3)) ~ 1.075 and a square grid at nu = 1.
//
// Rings. Ring r >= 0 holds the frequencies with round(|k|) = r, i.e.
// r - 1/2 <= |k| < r + 1/2 (ring 0 is the DC term alone). A periodogram of
// size S has the complete rings 0 .. S/2 - 1; frequencies in the square's
// corners (|k| >= S/2 - 1/2) belong to no reported ring.
#pragma once

#include <cstddef>
#include <iosfwd>
#include <vector>

#include "measures/exr_image.h"
#include "torus/point.h"

namespace fpo::gen::analysis {

struct Periodogram {
  int size = 0;            // S, even: kx and ky each run over [-S/2, S/2)
  std::size_t points = 0;  // n of every set
  std::size_t sets = 0;    // how many periodograms were averaged
  // S * S values, power[(ky + S/2) * S + (kx + S/2)]; DC included (P(0) = n).
  std::vector<double> power;

  double at(int kx, int ky) const;
};

// P(k) = |sum_j exp(-2 pi i k . x_j)|^2 / n for k in [-S/2, S/2)^2, averaged
// over `sets` (all of the same n >= 1). Exact sums in double precision: each
// exponential is a product of exp(-2 pi i kx x_j) and exp(-2 pi i ky y_j),
// each from std::cos/std::sin of the phase reduced to [-1/2, 1/2] cycles, and
// the n terms are summed directly, so P(0) = n exactly. Cost: S^2 n complex
// multiply-adds per set, on one core (n = 4096, S = 256: about 0.3 s per set).
// Throws std::invalid_argument for no sets, mixed or zero n, or S odd, < 2
// or > 4096.
Periodogram periodogram(const std::vector<PointList>& sets, int size);

// P(k) of one set by the plain definition, one std::polar term per point: a
// slow reference for spot checks.
double periodogram_at(const PointList& points, int kx, int ky);

struct SpectrumRing {
  int radius = 0;         // r: round(|k|) = r
  double frequency = 0;   // r / sqrt(n)
  std::size_t count = 0;  // frequencies in the ring
  double mean_power = 0;  // RAPS(r): the mean of P over the ring
  // Ulichney's anisotropy, 10 log10(s^2 / RAPS(r)^2), s^2 the unbiased sample
  // variance of P over the ring: 0 dB for one unaveraged white-noise
  // periodogram, about -10 log10(K) dB when K are averaged. NaN when the ring
  // has one frequency or no power.
  double anisotropy_db = 0;
};

// Rings 0 .. S/2 - 1 of the (averaged) periodogram.
std::vector<SpectrumRing> radial_spectrum(const Periodogram& p);

struct EffectiveNyquist {
  // In units of sqrt(n): |k| / sqrt(n) of the first frequency (by |k|, k != 0)
  // at which the mean of P over the disk {0 < |k'| <= |k|} reaches the
  // threshold, so the disk mean stays below it for every smaller radius.
  double frequency = 0;
  // False when the disk mean stays below the threshold over the whole
  // complete disk |k| < S/2; frequency is then (S/2) / sqrt(n), a lower bound.
  bool within_range = true;
};

// The effective Nyquist frequency (threshold 0.1, after Heck, Schlömer and
// Deussen 2013, here on the disk mean over lattice frequencies).
EffectiveNyquist effective_nyquist(const Periodogram& p, double threshold = 0.1);

struct Oscillation {
  double peak = 0;       // max RAPS(r) over rings r >= 1
  int radius = 0;        // its ring
  double frequency = 0;  // its r / sqrt(n)
};

// The oscillation strength: the highest RAPS peak (DC excluded). Rings of
// unit width in |k|; narrower rings would resolve a sharper, higher peak.
Oscillation oscillation_strength(const std::vector<SpectrumRing>& rings);

// The periodogram as a one-channel ("Y") S x S image with DC at pixel
// (S/2, S/2): pixel (column c, row r) holds P(c - S/2, r - S/2).
ExrImage periodogram_image(const Periodogram& p);

// One line per ring, with a header:
//   ring,frequency,count,raps,anisotropy_db
// frequency is r / sqrt(n); an undefined anisotropy is an empty field.
void write_spectrum_csv(std::ostream& out, const std::vector<SpectrumRing>& rings);

}  // namespace fpo::gen::analysis
