// SPDX-License-Identifier: MIT
// Image-plane tiles: every point in exactly one pixel, at the documented
// pixel-local position, shifted queries equal the torus shift pixel by pixel.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "fpo/fpo.h"
#include "fpo/fpo.hpp"
#include "support/runtime_store_builder.h"
#include "support/test_helpers.h"

namespace {

class TileTest : public testing::Test {
 protected:
  void SetUp() override {
    {
      fpo_rt::StoreBuilder b(dir_.file("t.fpo"));
      b.add_set(fpo_rt::SetRow{"fpo-global", 1024, 0});
      b.add_set(fpo_rt::SetRow{"fpo-global", 1000, 0});
    }
    store_ = fpo::Store::open(dir_.file("t.fpo"));
    set_ = store_.find(1024);
  }

  fpo_test::TempDir dir_;
  fpo::Store store_;
  fpo::PointSet set_;
};

double torus_diff(double a, double b) {
  const double d = std::fabs(a - b);
  return std::min(d, 1.0 - d);
}

}  // namespace

TEST_F(TileTest, EveryPointInExactlyOnePixelAtItsLocalPosition) {
  for (uint32_t T : {1u, 3u, 8u, 16u, 33u}) {
    fpo::Tile tile(set_, T);
    EXPECT_EQ(tile.size(), T);
    std::vector<int> seen(set_.size(), 0);
    size_t total = 0, max_pixel = 0;
    for (uint32_t py = 0; py < T; ++py)
      for (uint32_t px = 0; px < T; ++px) {
        const auto s = tile.pixel(px, py);
        const auto s32 = tile.pixel_f32(px, py);
        ASSERT_EQ(s32.count, s.count);
        total += s.count;
        max_pixel = std::max(max_pixel, s.count);
        for (size_t i = 0; i < s.count; ++i) {
          const uint32_t idx = s.indices[i];
          ASSERT_LT(idx, set_.size());
          ++seen[idx];
          if (i > 0) {
            ASSERT_LT(s.indices[i - 1], idx);  // set order within a pixel
          }
          const double gx = set_.x(idx) * T, gy = set_.y(idx) * T;
          ASSERT_EQ(std::floor(gx), px) << "T " << T << " point " << idx;
          ASSERT_EQ(std::floor(gy), py);
          ASSERT_EQ(s.points[2 * i], gx - px);
          ASSERT_EQ(s.points[2 * i + 1], gy - py);
          ASSERT_EQ(s32.points[2 * i], static_cast<float>(gx - px));
          ASSERT_TRUE(s.points[2 * i] >= 0.0 && s.points[2 * i] < 1.0);
          ASSERT_TRUE(s32.points[2 * i + 1] >= 0.0f && s32.points[2 * i + 1] < 1.0f);
        }
        // The tile repeats over the image.
        const auto far = tile.pixel(px + 5 * T, py + 7 * T);
        EXPECT_EQ(far.points, s.points);
        EXPECT_EQ(far.count, s.count);
      }
    EXPECT_EQ(total, set_.size());
    EXPECT_TRUE(std::all_of(seen.begin(), seen.end(), [](int c) { return c == 1; }));
    EXPECT_GE(tile.max_samples(), std::min<size_t>(max_pixel, set_.size()));
    EXPECT_LE(tile.max_samples(), set_.size());
  }
  EXPECT_EQ(fpo::Tile(set_, 1).pixel(123, 456).count, 1024u);
}

TEST_F(TileTest, ShiftedQueriesAreTheTorusShift) {
  const double top = 0x1.fffffffffffffp-1;
  const double shifts[][2] = {{0.0, 0.0},  {0.3, 0.7},       {0.125, 0.5},  {top, 1e-300},
                              {-0.2, 2.6}, {1e-17, top / 2}, {0.999, 0.001}};
  for (uint32_t T : {1u, 2u, 8u, 13u}) {
    fpo::Tile tile(set_, T);
    for (const auto& uv : shifts) {
      std::vector<double> expected;
      fpo::shift(set_, uv[0], uv[1], expected);
      std::vector<int> seen(set_.size(), 0);
      std::vector<double> out;
      std::vector<float> out32;
      std::vector<uint32_t> idx, idx32;
      for (uint32_t py = 0; py < T; ++py)
        for (uint32_t px = 0; px < T; ++px) {
          tile.pixel_shifted(px, py, uv[0], uv[1], out, &idx);
          tile.pixel_shifted(px + T, py + 2 * T, uv[0], uv[1], out32, &idx32);
          ASSERT_EQ(idx, idx32);
          ASSERT_LE(idx.size(), tile.max_samples());
          for (size_t i = 0; i < idx.size(); ++i) {
            ++seen[idx[i]];
            if (i > 0) {
              ASSERT_LT(idx[i - 1], idx[i]);
            }
            const double lx = out[2 * i], ly = out[2 * i + 1];
            ASSERT_TRUE(lx >= 0.0 && lx < 1.0 && ly >= 0.0 && ly < 1.0);
            ASSERT_TRUE(out32[2 * i] >= 0.0f && out32[2 * i] < 1.0f);
            // Back in tile units, the sample is the shifted point.
            EXPECT_LT(torus_diff((px + lx) / T, expected[2 * idx[i]]), 1e-14)
                << "T " << T << " u " << uv[0] << " point " << idx[i];
            EXPECT_LT(torus_diff((py + ly) / T, expected[2 * idx[i] + 1]), 1e-14);
          }
        }
      EXPECT_TRUE(std::all_of(seen.begin(), seen.end(), [](int c) { return c == 1; }))
          << "T " << T << " u " << uv[0] << " v " << uv[1];
    }
  }
}

TEST_F(TileTest, ZeroShiftEqualsThePlainQuery) {
  fpo::Tile tile(set_, 8);
  std::vector<double> out;
  std::vector<uint32_t> idx;
  for (uint32_t p = 0; p < 8; ++p) {
    tile.pixel_shifted(p, 7 - p, 0.0, 3.0, out, &idx);  // an integer shift is none
    const auto s = tile.pixel(p, 7 - p);
    ASSERT_EQ(idx.size(), s.count);
    for (size_t i = 0; i < s.count; ++i) {
      EXPECT_EQ(idx[i], s.indices[i]);
      EXPECT_EQ(out[2 * i], s.points[2 * i]);
      EXPECT_EQ(out[2 * i + 1], s.points[2 * i + 1]);
    }
  }
}

// Expected samples per pixel: n / T^2.
TEST_F(TileTest, MeanSamplesPerPixelIsNOverTSquared) {
  for (uint32_t T : {4u, 8u, 16u}) {
    fpo::Tile tile(set_, T);
    double sum = 0;
    for (uint32_t p = 0; p < T * T; ++p) sum += static_cast<double>(tile.pixel(p % T, p / T).count);
    EXPECT_DOUBLE_EQ(sum / (T * T), 1024.0 / (T * T));
  }
}

TEST_F(TileTest, SmallBuffersAndBadArguments) {
  fpo_tile* tile = nullptr;
  EXPECT_EQ(fpo_tile_create(set_.handle(), 0, &tile), FPO_INVALID_ARGUMENT);
  EXPECT_EQ(fpo_tile_create(set_.handle(), FPO_TILE_MAX_SIZE + 1, &tile), FPO_INVALID_ARGUMENT);
  EXPECT_EQ(fpo_tile_create(nullptr, 8, &tile), FPO_INVALID_HANDLE);
  EXPECT_EQ(fpo_tile_create(set_.handle(), 8, nullptr), FPO_INVALID_ARGUMENT);
  ASSERT_EQ(fpo_tile_create(set_.handle(), 4, &tile), FPO_OK);

  size_t count = 0;
  double buf[8];
  // Pixel (0,0) of a 4 x 4 tile holds about 64 points: 4 do not fit.
  EXPECT_EQ(fpo_tile_pixel_shifted(tile, 0, 0, 0.1, 0.2, buf, nullptr, 4, &count), FPO_BUFFER_TOO_SMALL);
  EXPECT_GT(count, 4u);
  std::vector<double> big(2 * count);
  EXPECT_EQ(fpo_tile_pixel_shifted(tile, 0, 0, 0.1, 0.2, big.data(), nullptr, count, &count), FPO_OK);
  EXPECT_EQ(fpo_tile_pixel_shifted(tile, 0, 0, std::nan(""), 0.2, buf, nullptr, 4, &count), FPO_INVALID_ARGUMENT);
  EXPECT_EQ(fpo_tile_pixel_shifted(nullptr, 0, 0, 0, 0, buf, nullptr, 4, &count), FPO_INVALID_HANDLE);
  const double* pts = buf;
  EXPECT_EQ(fpo_tile_pixel(tile, 0, 0, &pts, nullptr, nullptr), FPO_INVALID_ARGUMENT);
  EXPECT_EQ(pts, nullptr);
  EXPECT_EQ(fpo_tile_pixel(nullptr, 0, 0, &pts, nullptr, &count), FPO_INVALID_HANDLE);
  EXPECT_EQ(fpo_tile_size(nullptr), 0u);
  EXPECT_EQ(fpo_tile_max_samples(nullptr), 0u);
  fpo_tile_destroy(tile);
  fpo_tile_destroy(nullptr);
}

// The tile copies what it needs: the set may go first.
TEST_F(TileTest, TileOutlivesItsSet) {
  fpo::PointSet other = store_.find(1000);
  fpo::Tile tile(other, 10);
  const double x0 = other.x(0) * 10 - std::floor(other.x(0) * 10);
  other = fpo::PointSet();
  store_.set_cache_limit(0);
  size_t found = 0;
  for (uint32_t p = 0; p < 100; ++p) {
    const auto s = tile.pixel(p % 10, p / 10);
    for (size_t i = 0; i < s.count; ++i)
      if (s.indices[i] == 0) {
        EXPECT_EQ(s.points[0 + 2 * i], x0);
        ++found;
      }
  }
  EXPECT_EQ(found, 1u);
}
