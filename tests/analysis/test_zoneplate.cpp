// SPDX-License-Identifier: MIT
// The zone plate: its exact references, and the render's error statistics.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "measures/quadrature.h"
#include "measures/zoneplate.h"
#include "methods/baselines/baselines.h"
#include "support/fpo_sets.h"

namespace {

using fpo::gen::PointList;
using namespace fpo::gen::analysis;

// A plate whose local frequency reaches 2 cycles per pixel at the edges, so
// pixel integrals are far from point values.
const ZonePlate kPlate = ZonePlate::with_edge_frequency(32, 2.0);

// The midpoint rule over [x0, x1] x [y0, y1] with m x m cells of w(x, y) f
// and of w: a brute-force estimate independent of the separable quadrature.
template <class Weight>
double midpoint_average(const ZonePlate& plate, double x0, double x1, double y0, double y1, int m, Weight w) {
  double sum = 0, weights = 0;
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < m; ++i) {
      const double x = x0 + (i + 0.5) * (x1 - x0) / m, y = y0 + (j + 0.5) * (y1 - y0) / m;
      sum += w(x, y) * plate.value(x, y);
      weights += w(x, y);
    }
  return sum / weights;
}

TEST(Quadrature, GaussLegendreIsExactToDegreeTwoMMinusOne) {
  for (int m : {1, 2, 5, 16, 40}) {
    const GaussLegendreRule rule = gauss_legendre(m);
    for (int degree = 0; degree <= 2 * m - 1; degree += std::max(1, m / 3)) {
      const double exact = degree % 2 ? 0.0 : 2.0 / (degree + 1);
      const double got = integrate(rule, -1, 1, 1, [&](double x) { return std::pow(x, degree); });
      EXPECT_NEAR(got, exact, 1e-14) << "m = " << m << ", degree " << degree;
    }
  }
  EXPECT_THROW(gauss_legendre(0), std::invalid_argument);
}

TEST(Quadrature, OscillatingIntegralMatchesSimpson) {
  // int_0^7 cos(3 x^2) dx by composite Simpson with 2e5 panels (error ~ 1e-12).
  const int panels = 200000;
  const double h = 7.0 / panels;
  double simpson = 0;
  for (int i = 0; i <= panels; ++i) {
    const double x = i * h;
    simpson += (i == 0 || i == panels ? 1 : i % 2 ? 4 : 2) * std::cos(3 * x * x);
  }
  simpson *= h / 3;
  const double gl = integrate(gauss_legendre(16), 0, 7, 200, [](double x) { return std::cos(3 * x * x); });
  EXPECT_NEAR(gl, simpson, 1e-10);
}

TEST(ZonePlate, BoxReferenceIsThePixelAverage) {
  const std::vector<double> reference = box_reference(kPlate);
  ASSERT_EQ(reference.size(), 32u * 32u);
  for (auto [px, py] : {std::pair{0, 0}, {16, 16}, {31, 5}, {20, 27}, {31, 31}}) {
    const double estimate = midpoint_average(kPlate, px, px + 1, py, py + 1, 600, [](double, double) { return 1.0; });
    EXPECT_NEAR(reference[static_cast<std::size_t>(py * 32 + px)], estimate, 2e-6) << px << ' ' << py;
  }
}

TEST(ZonePlate, GaussianReferenceIsTheWeightedAverage) {
  const GaussianFilter g;
  const std::vector<double> reference = gaussian_reference(kPlate, g);
  for (auto [px, py] : {std::pair{0, 0}, {16, 16}, {31, 5}, {20, 27}}) {
    const double cx = px + 0.5, cy = py + 0.5;
    const double x0 = std::max(0.0, cx - g.radius), x1 = std::min(32.0, cx + g.radius);
    const double y0 = std::max(0.0, cy - g.radius), y1 = std::min(32.0, cy + g.radius);
    const double estimate = midpoint_average(kPlate, x0, x1, y0, y1, 1500, [&](double x, double y) {
      return std::exp(-((x - cx) * (x - cx) + (y - cy) * (y - cy)) / (2 * g.sigma * g.sigma));
    });
    EXPECT_NEAR(reference[static_cast<std::size_t>(py * 32 + px)], estimate, 2e-6) << px << ' ' << py;
  }
}

TEST(ZonePlate, HighSppRenderConvergesToTheReference) {
  // Jittered sampling's error falls as spp^(-3/2) for smooth integrands: 16x
  // the samples should cut the MSE about 64x. A reference off by a bias b
  // would stall the MSE at b^2 instead.
  const ZonePlateRender low = render_zoneplate(kPlate, {jittered_points(256, 1)});
  const ZonePlateRender high = render_zoneplate(kPlate, {jittered_points(4096, 1)});
  EXPECT_EQ(high.spp, 4096u);
  EXPECT_LT(high.box_mse, 1e-6);
  EXPECT_GT(low.box_mse / high.box_mse, 30);
  // The Gaussian is a ratio of sums over overlapping pixels: it converges too.
  EXPECT_LT(high.gaussian_mse, 1e-6);
  EXPECT_GT(low.gaussian_mse / high.gaussian_mse, 10);
}

TEST(ZonePlate, RandomSamplingErrorIsThePixelVarianceOverN) {
  // For n independent uniform samples, E (box - reference)^2 is the pixel's
  // variance of f over n. With f = (1 + cos t) / 2, f^2 = (3 + 4 cos t +
  // cos 2t) / 8, and the average of cos 2t is the reference of a plate of
  // twice the alpha.
  const ZonePlate plate = ZonePlate::with_edge_frequency(64, 0.75);
  ZonePlate doubled = plate;
  doubled.alpha *= 2;
  const std::vector<double> mean = box_reference(plate), twice = box_reference(doubled);
  double expected = 0;
  for (std::size_t i = 0; i < mean.size(); ++i) {
    const double cos1 = 2 * mean[i] - 1, cos2 = 2 * twice[i] - 1;
    expected += (3 + 4 * cos1 + cos2) / 8 - mean[i] * mean[i];
  }
  const std::size_t n = 16;
  expected /= static_cast<double>(mean.size() * n);
  std::vector<PointList> sets;
  for (std::uint64_t s = 0; s < 64; ++s) sets.push_back(fpo::gen::uniform_random_points(n, s));
  const ZonePlateRender render = render_zoneplate(plate, sets);
  EXPECT_NEAR(render.box_mse / expected, 1.0, 0.08);
}

TEST(ZonePlate, PerPixelShiftsMakeTheBoxEstimateUnbiased) {
  const ZonePlate plate = ZonePlate::with_edge_frequency(64, 1.0);
  const ZonePlateRender render = render_zoneplate(plate, {fpo::gen::uniform_random_points(16, 3)});
  double bias = 0;
  for (std::size_t i = 0; i < render.box.size(); ++i) bias += render.box[i] - render.box_reference[i];
  bias /= static_cast<double>(render.box.size());
  EXPECT_LT(std::fabs(bias), 5 * std::sqrt(render.box_mse / static_cast<double>(render.box.size())));
}

TEST(ZonePlate, FpoBeatsRandom) {
  const ZonePlate plate = ZonePlate::with_edge_frequency(64);
  for (std::size_t spp : {16u, 64u}) {
    const std::vector<PointList> fpo = fpo_test::fpo_sets(spp, 4);
    std::vector<PointList> random;
    for (std::uint64_t s = 0; s < 4; ++s) random.push_back(fpo::gen::uniform_random_points(spp, s));
    const ZonePlateRender a = render_zoneplate(plate, fpo), b = render_zoneplate(plate, random);
    for (Reconstruction filter : {Reconstruction::Box, Reconstruction::Gaussian})
      EXPECT_LT(a.mse(filter), b.mse(filter)) << "spp " << spp << ", " << reconstruction_name(filter);
    EXPECT_LT(a.box_mse, 0.5 * b.box_mse) << "spp " << spp;
  }
}

TEST(ZonePlate, ImagesHoldTheEstimatesAndErrors) {
  const ZonePlateRender render =
      render_zoneplate(ZonePlate::with_edge_frequency(16), {fpo::gen::uniform_random_points(4, 0)});
  const ExrImage image = zoneplate_image(render), error = zoneplate_error_image(render);
  EXPECT_EQ(image.width, 16);
  EXPECT_EQ(image.channels.size(), 4u);
  EXPECT_EQ(error.channels.size(), 2u);
  for (std::size_t i = 0; i < render.box.size(); ++i) {
    EXPECT_EQ(image.channel("box.Y").values[i], static_cast<float>(render.box[i]));
    EXPECT_EQ(image.channel("reference_gaussian.Y").values[i], static_cast<float>(render.gaussian_reference[i]));
    EXPECT_EQ(error.channel("gaussian.Y").values[i],
              static_cast<float>(render.gaussian[i] - render.gaussian_reference[i]));
  }
}

TEST(ZonePlate, RejectsBadArguments) {
  EXPECT_THROW(render_zoneplate(kPlate, {}), std::invalid_argument);
  EXPECT_THROW(render_zoneplate(kPlate, {fpo::gen::uniform_random_points(4, 0), fpo::gen::uniform_random_points(5, 0)}),
               std::invalid_argument);
  ZonePlateOptions narrow;
  narrow.gaussian.radius = 0.25;
  EXPECT_THROW(render_zoneplate(kPlate, {fpo::gen::uniform_random_points(4, 0)}, narrow), std::invalid_argument);
  EXPECT_THROW(ZonePlate::with_edge_frequency(0), std::invalid_argument);
}

}  // namespace
