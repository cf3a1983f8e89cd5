// SPDX-License-Identifier: MIT
// The screen-space measurement: the blur and the spectrum against brute-force
// DFTs, the screen integrands' references, ZSobol's block-net property, and
// that the screen-keys sampler keeps every sample uniform while its optimised
// keys cancel neighbouring errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdint>
#include <memory>
#include <random>
#include <set>
#include <vector>

#include "analysis/render_screen.h"
#include "analysis/render_screen_keys.h"

namespace {

using fpo::gen::Point2;
using fpo::gen::PointList;
using namespace fpo::gen::analysis;

const double kPi = std::acos(-1.0);

std::vector<double> random_image(int width, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<double> image(static_cast<std::size_t>(width) * width);
  for (double& v : image) v = unit(rng);
  return image;
}

// The 2D DFT by its definition, sign -1 (forward) or +1 (unnormalised inverse).
std::vector<std::complex<double>> dft2(const std::vector<std::complex<double>>& in, int w, int sign) {
  std::vector<std::complex<double>> out(in.size());
  for (int ky = 0; ky < w; ++ky)
    for (int kx = 0; kx < w; ++kx) {
      std::complex<double> sum = 0;
      for (int y = 0; y < w; ++y)
        for (int x = 0; x < w; ++x)
          sum += in[static_cast<std::size_t>(y * w + x)] * std::polar(1.0, sign * 2 * kPi * (kx * x + ky * y) / w);
      out[static_cast<std::size_t>(ky * w + kx)] = sum;
    }
  return out;
}

double signed_frequency(int k, int w) { return static_cast<double>(k <= w / 2 ? k : k - w) / w; }

TEST(ScreenMeasures, BlurIsTheGaussianResponseInFrequency) {
  const int w = 8;
  for (const double sigma : {0.5, 1.0, 2.0}) {
    const std::vector<double> image = random_image(w, 3);
    std::vector<std::complex<double>> f = dft2({image.begin(), image.end()}, w, -1);
    for (int ky = 0; ky < w; ++ky)
      for (int kx = 0; kx < w; ++kx) {
        const double fx = signed_frequency(kx, w), fy = signed_frequency(ky, w);
        f[static_cast<std::size_t>(ky * w + kx)] *= std::exp(-2 * kPi * kPi * sigma * sigma * (fx * fx + fy * fy));
      }
    const std::vector<std::complex<double>> back = dft2(f, w, +1);
    const std::vector<double> blurred = periodic_blur(image, w, sigma);
    for (std::size_t i = 0; i < image.size(); ++i) EXPECT_NEAR(blurred[i], back[i].real() / (w * w), 1e-12);
  }
}

TEST(ScreenMeasures, SpectrumIsTheRadialMeanOfTheDftPower) {
  const int w = 8;
  const std::vector<double> image = random_image(w, 5);
  const std::vector<std::complex<double>> f = dft2({image.begin(), image.end()}, w, -1);
  std::vector<double> sums(w / 2, 0.0), counts(w / 2, 0.0);
  for (int ky = 0; ky < w; ++ky)
    for (int kx = 0; kx < w; ++kx) {
      const double r = std::hypot(signed_frequency(kx, w) * w, signed_frequency(ky, w) * w);
      const auto bin = static_cast<std::size_t>(std::lround(r));
      if (bin >= sums.size()) continue;
      sums[bin] += std::norm(f[static_cast<std::size_t>(ky * w + kx)]) / (w * w);
      counts[bin] += 1;
    }
  const std::vector<double> spectrum = radial_power_spectrum(image, w);
  ASSERT_EQ(spectrum.size(), sums.size());
  for (std::size_t r = 0; r < sums.size(); ++r) EXPECT_NEAR(spectrum[r], sums[r] / counts[r], 1e-12);
  // A pure cosine along x of k cycles puts all its power at radius k.
  std::vector<double> wave(static_cast<std::size_t>(w * w));
  for (int y = 0; y < w; ++y)
    for (int x = 0; x < w; ++x) wave[static_cast<std::size_t>(y * w + x)] = std::cos(2 * kPi * 2 * x / w);
  const std::vector<double> s = radial_power_spectrum(wave, w);
  for (std::size_t r = 0; r < s.size(); ++r) {
    if (r != 2) {
      EXPECT_NEAR(s[r], 0.0, 1e-20);
    }
  }
  EXPECT_GT(s[2], 0.1);
}

TEST(ScreenIntegrands, ReferencesMatchAFineMidpointRule) {
  const int w = 64, grid = 256;
  for (const std::string& name : screen_integrand_names()) {
    const auto integrand = make_screen_integrand(name, w);
    for (const std::size_t pixel : {std::size_t{0}, std::size_t{w * 20 + 11}, std::size_t{w * 31 + 54},
                                    std::size_t{w * 47 + 33}, std::size_t{w * 10 + 32}}) {
      double sum = 0;
      for (int j = 0; j < grid; ++j)
        for (int i = 0; i < grid; ++i) {
          const Point2 s{(i + 0.5) / grid, (j + 0.5) / grid};
          sum += integrand->value(pixel, &s);
        }
      EXPECT_NEAR(sum / (grid * grid), integrand->reference(pixel), 4.0 / grid) << name << " pixel " << pixel;
    }
  }
  // The disc's edge crosses pixels: some references are strictly between 0 and 1.
  const auto disc = make_screen_integrand("screen-disc", w);
  int partial = 0;
  for (std::size_t p = 0; p < disc->pixels(); ++p) partial += disc->reference(p) > 0.01 && disc->reference(p) < 0.99;
  EXPECT_GT(partial, 50);
  EXPECT_THROW(make_screen_integrand("nope", w), std::invalid_argument);
}

TEST(ZSobol, PixelIndexIsABijectionKeepingAlignedBlocks) {
  const int levels = 3, side = 1 << levels;
  for (const std::uint64_t key : {0ull, 7ull, 123456789ull}) {
    std::set<std::uint32_t> seen;
    for (std::uint32_t y = 0; y < side; ++y)
      for (std::uint32_t x = 0; x < side; ++x) seen.insert(zsobol_pixel_index(x, y, levels, key));
    EXPECT_EQ(seen.size(), static_cast<std::size_t>(side * side));
    EXPECT_LT(*seen.rbegin(), static_cast<std::uint32_t>(side * side));
    for (int j = 1; j <= levels; ++j)  // every aligned 2^j block: indices of one aligned 4^j block
      for (std::uint32_t by = 0; by < side; by += 1u << j)
        for (std::uint32_t bx = 0; bx < side; bx += 1u << j) {
          std::set<std::uint32_t> blocks;
          for (std::uint32_t y = by; y < by + (1u << j); ++y)
            for (std::uint32_t x = bx; x < bx + (1u << j); ++x)
              blocks.insert(zsobol_pixel_index(x, y, levels, key) >> (2 * j));
          EXPECT_EQ(blocks.size(), 1u);
        }
  }
}

// Every elementary interval 2^-a x 2^-(m-a) holds exactly one of the 2^m points.
bool is_net(const std::vector<Point2>& points) {
  int m = 0;
  while ((std::size_t{1} << m) < points.size()) ++m;
  if ((std::size_t{1} << m) != points.size()) return false;
  for (int a = 0; a <= m; ++a) {
    std::vector<int> count(points.size(), 0);
    for (const Point2& p : points) {
      const auto cx = static_cast<std::size_t>(p.x * (1 << a)), cy = static_cast<std::size_t>(p.y * (1 << (m - a)));
      if (++count[cy * (std::size_t{1} << a) + cx] > 1) return false;
    }
  }
  return true;
}

TEST(ZSobol, AlignedPixelBlocksAreNets) {
  const int w = 8;
  const SamplerSpec spec = zsobol_sampler(w);
  for (const std::uint32_t spp : {1u, 2u, 4u}) {
    for (const std::uint64_t seed : {0ull, 5ull}) {
      const auto sampler = spec.make(spp, seed);
      for (int j = 0; j <= 3; ++j)
        for (int by = 0; by < w; by += 1 << j)
          for (int bx = 0; bx < w; bx += 1 << j) {
            std::vector<Point2> points;
            for (int y = by; y < by + (1 << j); ++y)
              for (int x = bx; x < bx + (1 << j); ++x)
                for (std::uint32_t i = 0; i < spp; ++i)
                  points.push_back(sampler->sample(static_cast<std::uint32_t>(x), static_cast<std::uint32_t>(y), 1, i));
            EXPECT_TRUE(is_net(points)) << "spp " << spp << " block " << (1 << j) << " at " << bx << "," << by;
          }
    }
  }
  EXPECT_THROW(spec.make(3, 0), std::invalid_argument);
}

TEST(ScreenKeys, HalfPlaneAreaMatchesAGrid) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const int grid = 400;
  for (int t = 0; t < 20; ++t) {
    const Point2 q{unit(rng), unit(rng)};
    const double a = 2 * kPi * unit(rng);
    const Point2 n{std::cos(a), std::sin(a)};
    int inside = 0;
    for (int j = 0; j < grid; ++j)
      for (int i = 0; i < grid; ++i) inside += ((i + 0.5) / grid - q.x) * n.x + ((j + 0.5) / grid - q.y) * n.y < 0;
    EXPECT_NEAR(half_plane_square_area(q, n), static_cast<double>(inside) / (grid * grid), 3.0 / grid);
  }
}

std::vector<PointList> small_sets() {
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<PointList> sets(3, PointList(4));
  for (PointList& s : sets)
    for (int i = 0; i < 4; ++i) s[static_cast<std::size_t>(i)] = {(i % 2 + unit(rng)) / 2, (i / 2 + unit(rng)) / 2};
  return sets;
}

TEST(ScreenKeys, OptimisedKeysLowerTheHeldOutBlurredError) {
  ScreenKeysOptions options;
  options.tile = 16;
  options.integrands = 128;
  options.sweeps = 30;
  const std::vector<PointList> sets = small_sets();
  const ScreenKeysResult result = optimise_screen_keys(sets, options);
  ASSERT_EQ(result.keys.size(), 256u);
  EXPECT_LT(result.objective_end, result.objective_start);
  ScreenKeysOptions held_out = options;
  held_out.seed = 99;
  std::vector<ScreenKey> shuffled = result.keys;
  std::mt19937_64 rng(4);
  std::shuffle(shuffled.begin(), shuffled.end(), rng);
  // Same keys, same per-pixel errors: only their arrangement differs.
  EXPECT_LT(screen_keys_objective(sets, result.keys, held_out), 0.8 * screen_keys_objective(sets, shuffled, held_out));
  // Deterministic: the same options give the same keys.
  const ScreenKeysResult again = optimise_screen_keys(sets, options);
  for (std::size_t i = 0; i < result.keys.size(); ++i) {
    EXPECT_EQ(again.keys[i].set, result.keys[i].set);
    EXPECT_EQ(again.keys[i].offset, result.keys[i].offset);
  }
  EXPECT_THROW(optimise_screen_keys({}, options), std::invalid_argument);
  options.tile = 12;
  EXPECT_THROW(optimise_screen_keys(sets, options), std::invalid_argument);
}

TEST(ScreenKeys, TheDigitalShiftKeepsNets) {
  const auto sampler = zsobol_sampler(4).make(16, 3);
  std::vector<Point2> net;
  for (std::uint32_t i = 0; i < 16; ++i) net.push_back(sampler->sample(0, 0, 0, i));
  ASSERT_TRUE(is_net(net));
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int t = 0; t < 20; ++t) {
    const Point2 offset{unit(rng), unit(rng)};
    std::vector<Point2> shifted, toroidal;
    for (const Point2& p : net) {
      shifted.push_back(apply_screen_shift(ScreenKeyShift::Xor, p, offset));
      toroidal.push_back(apply_screen_shift(ScreenKeyShift::Toroidal, p, offset));
      EXPECT_NEAR(toroidal.back().x, std::fmod(p.x + offset.x, 1.0), 1e-15);
    }
    EXPECT_TRUE(is_net(shifted));
    // XOR twice with the same digits is the identity.
    for (std::size_t i = 0; i < net.size(); ++i)
      EXPECT_NEAR(apply_screen_shift(ScreenKeyShift::Xor, shifted[i], offset).x, net[i].x, 1e-15);
  }
}

class ScreenKeysUniform : public ::testing::TestWithParam<ScreenKeyShift> {};
INSTANTIATE_TEST_SUITE_P(Shifts, ScreenKeysUniform, ::testing::Values(ScreenKeyShift::Toroidal, ScreenKeyShift::Xor));

TEST_P(ScreenKeysUniform, EverySampleIsUniformOverSeeds) {
  auto sets = std::make_shared<SetsBySpp>();
  (*sets)[4] = small_sets();
  ScreenKeysOptions options;
  options.tile = 8;
  options.integrands = 32;
  options.sweeps = 5;
  options.shift = GetParam();
  const SamplerSpec spec = screen_keys_sampler(sets, options);
  EXPECT_THROW(spec.make(8, 0), std::invalid_argument);  // no sets of n = 8
  for (const std::uint32_t spp : {1u, 4u}) {
    const int cells = 8, seeds = 3200;
    for (const std::uint32_t pixel : {0u, 13u, 63u}) {
      std::vector<int> count(cells * cells, 0);
      for (int s = 0; s < seeds; ++s) {
        const Point2 p = spec.make(spp, static_cast<std::uint64_t>(s))->sample(pixel % 8, pixel / 8 + 9, 0, spp - 1);
        ASSERT_GE(p.x, 0.0);
        ASSERT_LT(p.x, 1.0);
        ++count[static_cast<std::size_t>(static_cast<int>(p.y * cells) * cells + static_cast<int>(p.x * cells))];
      }
      const double expected = static_cast<double>(seeds) / (cells * cells);
      double chi2 = 0;
      for (const int c : count) chi2 += (c - expected) * (c - expected) / expected;
      EXPECT_LT(chi2, 110.0) << "spp " << spp << " pixel " << pixel;  // 63 degrees of freedom: p ~ 2e-4
    }
  }
}

}  // namespace
