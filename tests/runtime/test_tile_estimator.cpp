// SPDX-License-Identifier: MIT
// Image-plane tiles give a varying number of samples per pixel. Dividing a
// pixel's sum by the expected count n / T^2 is unbiased; dividing by the
// actual count is not, because where the count is high the points sit in
// particular places. Shown on a structured set (rows of a hexagonal-like
// lattice, 64 points over 3 x 3 pixels: 5 to 9 samples per pixel) with one
// hashed shift per tile over 100 000 tiles.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "fpo/fpo.h"
#include "fpo/fpo.hpp"
#include "support/runtime_store_builder.h"
#include "support/sample_table_builder.h"
#include "support/test_helpers.h"

namespace {

TEST(TileEstimator, DivideByTheExpectedCountNotTheActualOne) {
  fpo_test::TempDir dir;
  const int K = 8;
  std::vector<double> pts;
  for (int j = 0; j < K; ++j)
    for (int i = 0; i < K; ++i) {
      pts.push_back(std::fmod((i + 0.5 * (j % 2)) / K, 1.0));
      pts.push_back((j + 0.5) / K);
    }
  {
    fpo_rt::StoreBuilder b(dir.file("t.fpo"));
    b.add_points(pts, 0);
  }
  const fpo::Store store = fpo::Store::open(dir.file("t.fpo"));
  const uint32_t T = 3;
  const fpo::Tile tile(store.find(64), T);
  const double expected_count = 64.0 / (T * T);
  auto f = [](double lx, double) { return lx * lx; };  // over the pixel: 1/3
  fpo_test::Stats by_expected, by_actual;
  std::vector<double> local;
  size_t fewest = 1000, most = 0;
  for (uint32_t ty = 0; ty < 250; ++ty)
    for (uint32_t tx = 0; tx < 400; ++tx) {
      // One pixel per tile, so that the estimates are independent.
      const auto [u, v] = fpo::pixel_offset(tx, ty, 0, 5);
      tile.pixel_shifted(T * tx + 1, T * ty + 2, u, v, local);
      const size_t count = local.size() / 2;
      double sum = 0;
      for (size_t i = 0; i < count; ++i) sum += f(local[2 * i], local[2 * i + 1]);
      by_expected.add(sum / expected_count);
      if (count > 0) by_actual.add(sum / static_cast<double>(count));
      fewest = std::min(fewest, count);
      most = std::max(most, count);
    }
  EXPECT_LT(most - fewest, 6u);
  EXPECT_GE(fewest, 1u);  // so the actual-count estimator is always defined
  const double exact = 1.0 / 3.0;
  EXPECT_LT(std::fabs(by_expected.mean() - exact), 3 * by_expected.standard_error()) << by_expected.mean();
  EXPECT_GT(std::fabs(by_actual.mean() - exact), 6 * by_actual.standard_error())
      << by_actual.mean() << " +- " << by_actual.standard_error();
}

}  // namespace
