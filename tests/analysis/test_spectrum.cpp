// SPDX-License-Identifier: MIT
// The periodogram and its ring statistics.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "measures/spectrum.h"
#include "methods/baselines/baselines.h"
#include "support/fpo_sets.h"

namespace {

using fpo::gen::PointList;
using namespace fpo::gen::analysis;

std::vector<PointList> random_sets(std::size_t n, std::uint64_t count) {
  std::vector<PointList> sets;
  for (std::uint64_t s = 0; s < count; ++s) sets.push_back(fpo::gen::uniform_random_points(n, 100 + s));
  return sets;
}

// The mean of P over 0 < |k|^2 <= radius2.
double disk_mean(const Periodogram& p, long radius2) {
  double sum = 0;
  int count = 0;
  for (int ky = -p.size / 2; ky < p.size / 2; ++ky)
    for (int kx = -p.size / 2; kx < p.size / 2; ++kx) {
      const long r2 = long{kx} * kx + long{ky} * ky;
      if (r2 > 0 && r2 <= radius2) sum += p.at(kx, ky), ++count;
    }
  return count ? sum / count : 0.0;
}

TEST(Spectrum, DcIsN) {
  for (std::size_t n : {1u, 17u, 1000u})
    EXPECT_EQ(periodogram({fpo::gen::uniform_random_points(n, 1)}, 16).at(0, 0), static_cast<double>(n));
}

TEST(Spectrum, MatchesTheDirectSum) {
  const PointList points = fpo::gen::uniform_random_points(300, 2);
  const Periodogram p = periodogram({points}, 64);
  for (int kx : {-32, -5, 0, 1, 31})
    for (int ky : {-32, -1, 0, 7, 31})
      EXPECT_NEAR(p.at(kx, ky), periodogram_at(points, kx, ky), 1e-10) << kx << ' ' << ky;
}

TEST(Spectrum, IsSymmetric) {
  const Periodogram p = periodogram({fpo::gen::uniform_random_points(200, 3)}, 32);
  for (int ky = -15; ky < 16; ++ky)
    for (int kx = -15; kx < 16; ++kx) EXPECT_NEAR(p.at(kx, ky), p.at(-kx, -ky), 1e-10);
}

TEST(Spectrum, RandomSetsAverageOne) {
  // E P(k) = 1 for k != 0 for independent uniform points.
  const Periodogram p = periodogram(random_sets(256, 10), 64);
  EXPECT_EQ(p.sets, 10u);
  double sum = 0;
  for (double v : p.power) sum += v;
  const double mean = (sum - p.at(0, 0)) / static_cast<double>(p.power.size() - 1);
  EXPECT_NEAR(mean, 1.0, 0.03);
}

TEST(Spectrum, JitteredHasNoPowerNearDc) {
  // E P(k) = 1 - sinc^2(kx / m) sinc^2(ky / m) (m = 32 strata per side) is
  // below 0.02 for |k| <= 2.
  std::vector<PointList> sets;
  for (std::uint64_t s = 0; s < 4; ++s) sets.push_back(jittered_points(1024, s));
  const Periodogram p = periodogram(sets, 16);
  for (int ky = -2; ky <= 2; ++ky)
    for (int kx = -2; kx <= 2; ++kx)
      if (kx * kx + ky * ky <= 4 && (kx || ky)) {
        EXPECT_LT(p.at(kx, ky), 0.1) << kx << ' ' << ky;
      }
  EXPECT_LT(disk_mean(p, 4), 0.03);
}

TEST(Spectrum, RingsPartitionTheInscribedDisk) {
  const Periodogram p = periodogram(random_sets(64, 2), 32);
  const std::vector<SpectrumRing> rings = radial_spectrum(p);
  ASSERT_EQ(rings.size(), 16u);
  EXPECT_EQ(rings[0].count, 1u);
  EXPECT_EQ(rings[0].mean_power, 64.0);
  EXPECT_TRUE(std::isnan(rings[0].anisotropy_db));
  EXPECT_EQ(rings[1].count, 8u);  // (+-1, 0), (0, +-1), (+-1, +-1): |k| < 1.5
  for (const SpectrumRing& ring : rings) {
    EXPECT_DOUBLE_EQ(ring.frequency, ring.radius / 8.0);
    std::size_t count = 0;
    for (int ky = -16; ky < 16; ++ky)
      for (int kx = -16; kx < 16; ++kx)
        if (std::hypot(kx, ky) >= ring.radius - 0.5 && std::hypot(kx, ky) < ring.radius + 0.5) ++count;
    EXPECT_EQ(ring.count, count) << "ring " << ring.radius;
  }
}

TEST(Spectrum, AveragedWhiteNoiseHasAnisotropyMinusTenLogK) {
  // Ulichney: K averaged white-noise periodograms give about -10 log10 K dB.
  const std::vector<SpectrumRing> rings = radial_spectrum(periodogram(random_sets(256, 8), 64));
  double sum = 0;
  int count = 0;
  for (const SpectrumRing& ring : rings)
    if (ring.radius >= 8) sum += ring.anisotropy_db, ++count;
  EXPECT_NEAR(sum / count, -10 * std::log10(8.0), 1.0);
}

TEST(Spectrum, EffectiveNyquistFollowsTheDiskMean) {
  const std::vector<PointList> fpo = fpo_test::fpo_sets(256, 4);
  const Periodogram p = periodogram(fpo, 64);
  const EffectiveNyquist nu = effective_nyquist(p);
  ASSERT_TRUE(nu.within_range);
  const double radius = nu.frequency * 16;  // sqrt(n) = 16
  const long radius2 = std::lround(radius * radius);
  EXPECT_NEAR(radius * radius, static_cast<double>(radius2), 1e-9);  // a lattice radius
  EXPECT_GE(disk_mean(p, radius2), 0.1);
  for (long r2 = 1; r2 < radius2; ++r2) EXPECT_LT(disk_mean(p, r2), 0.1) << "|k|^2 = " << r2;
  // FPO's low-frequency band is wide (psa reports ~0.9 for converged sets).
  EXPECT_GT(nu.frequency, 0.6);
  EXPECT_LT(nu.frequency, 1.1);
}

TEST(Spectrum, EffectiveNyquistOrdersTheMethods) {
  const double fpo = effective_nyquist(periodogram(fpo_test::fpo_sets(256, 2), 64)).frequency;
  const std::vector<PointList> jittered = {jittered_points(256, 0), jittered_points(256, 1)};
  const double jit = effective_nyquist(periodogram(jittered, 64)).frequency;
  const double rnd = effective_nyquist(periodogram(random_sets(256, 4), 64)).frequency;
  EXPECT_DOUBLE_EQ(rnd, 1.0 / 16);  // the first ring already averages ~1
  EXPECT_GT(jit, rnd);
  EXPECT_GT(fpo, jit);
}

TEST(Spectrum, EffectiveNyquistSaysWhenTheRangeIsTooSmall) {
  const EffectiveNyquist nu = effective_nyquist(periodogram(random_sets(256, 1), 16), 1e9);
  EXPECT_FALSE(nu.within_range);
  EXPECT_DOUBLE_EQ(nu.frequency, 8.0 / 16);
}

TEST(Spectrum, FpoOscillatesNearTheLatticePeak) {
  const std::vector<SpectrumRing> fpo = radial_spectrum(periodogram(fpo_test::fpo_sets(256, 4), 64));
  const Oscillation peak = oscillation_strength(fpo);
  EXPECT_GT(peak.peak, 2.0);
  EXPECT_GT(peak.frequency, 0.9);  // hexagonal lattice: 1.075
  EXPECT_LT(peak.frequency, 1.25);
  const Oscillation white = oscillation_strength(radial_spectrum(periodogram(random_sets(256, 8), 64)));
  EXPECT_LT(white.peak, peak.peak);
}

TEST(Spectrum, ImageHasDcAtTheCentre) {
  const Periodogram p = periodogram({fpo::gen::uniform_random_points(50, 1)}, 8);
  const ExrImage image = periodogram_image(p);
  ASSERT_EQ(image.width, 8);
  ASSERT_EQ(image.height, 8);
  const std::vector<float>& y = image.channel("Y").values;
  EXPECT_EQ(y[4 * 8 + 4], 50.0f);
  EXPECT_EQ(y[(4 + 3) * 8 + (4 - 2)], static_cast<float>(p.at(-2, 3)));
}

TEST(Spectrum, CsvHasOneLinePerRing) {
  const std::vector<SpectrumRing> rings = radial_spectrum(periodogram(random_sets(64, 2), 16));
  std::ostringstream out;
  write_spectrum_csv(out, rings);
  std::istringstream in(out.str());
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "ring,frequency,count,raps,anisotropy_db");
  std::getline(in, line);
  EXPECT_EQ(line, "0,0,1,64,");  // DC: P(0) = n, anisotropy undefined
  int lines = 1;
  while (std::getline(in, line)) {
    EXPECT_EQ(line.rfind(std::to_string(lines) + ",", 0), 0u) << line;
    ++lines;
  }
  EXPECT_EQ(lines, 8);
}

TEST(Spectrum, RejectsBadArguments) {
  EXPECT_THROW(periodogram({}, 16), std::invalid_argument);
  EXPECT_THROW(periodogram({fpo::gen::uniform_random_points(10, 0)}, 15), std::invalid_argument);
  EXPECT_THROW(periodogram({fpo::gen::uniform_random_points(10, 0), fpo::gen::uniform_random_points(11, 0)}, 16),
               std::invalid_argument);
  EXPECT_THROW(periodogram({fpo::gen::uniform_random_points(10, 0)}, 16).at(8, 0), std::out_of_range);
}

}  // namespace
