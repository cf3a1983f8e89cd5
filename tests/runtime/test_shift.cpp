// SPDX-License-Identifier: MIT
// fpo_shift / fpo_shift_f32: outputs stay in [0,1) and the torus geometry is kept.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include "fpo/fpo.h"
#include "fpo/fpo.hpp"
#include "support/split_mix64.h"

using fpo_test::SplitMix64;

namespace {

constexpr double kTop = 0x1.fffffffffffffp-1;  // 1 - 2^-53, the largest double < 1

// Random points plus the coordinates where rounding is worst.
std::vector<double> test_points() {
  std::vector<double> pts = {0.0, 0.0, kTop, kTop, 0.5, kTop, kTop, 0.0, 1.0 - 0x1p-25, 1.0 - 0x1p-24, 0x1p-60, 0.75};
  SplitMix64 rng{99};
  for (int i = 0; i < 200; ++i) pts.push_back(rng.unit());
  return pts;
}

// Shifts where u - floor(u) or x + u' rounds badly.
const double kShifts[] = {0.0,     0.5,   kTop,          -1e-300, 1e-300,
                          0x1p-60, -0.25, 1e300,         -1e300,  123456.789,
                          -7.0,    1.0,   1.0 - 0x1p-25, 0x1p-25, 4503599627370497.5,
                          -kTop};

double torus_dist(double xa, double ya, double xb, double yb) {
  double dx = std::fabs(xa - xb), dy = std::fabs(ya - yb);
  dx = std::min(dx, 1.0 - dx);
  dy = std::min(dy, 1.0 - dy);
  return std::sqrt(dx * dx + dy * dy);
}

bool in_unit(double c) { return c >= 0.0 && c < 1.0; }

}  // namespace

TEST(Shift, Float64StaysInUnitSquare) {
  const std::vector<double> pts = test_points();
  const size_t n = pts.size() / 2;
  std::vector<double> out(pts.size());
  for (double u : kShifts)
    for (double v : kShifts) {
      ASSERT_EQ(fpo_shift(pts.data(), n, u, v, out.data()), FPO_OK);
      for (size_t i = 0; i < out.size(); ++i)
        ASSERT_TRUE(in_unit(out[i])) << "u " << u << " v " << v << " coordinate " << i << " = " << out[i];
    }
}

TEST(Shift, Float32StaysInUnitSquare) {
  const std::vector<double> pts = test_points();
  const size_t n = pts.size() / 2;
  std::vector<float> out(pts.size());
  for (double u : kShifts)
    for (double v : kShifts) {
      ASSERT_EQ(fpo_shift_f32(pts.data(), n, u, v, out.data()), FPO_OK);
      for (size_t i = 0; i < out.size(); ++i)
        ASSERT_TRUE(out[i] >= 0.0f && out[i] < 1.0f)
            << "u " << u << " v " << v << " coordinate " << i << " = " << out[i];
    }
}

// The worst case for f32: a double just below 1 rounds to 1.0f and is clamped.
TEST(Shift, Float32ClampsBelowOne) {
  const double pts[] = {kTop, 1.0 - 0x1p-26};
  float out[2];
  ASSERT_EQ(fpo_shift_f32(pts, 1, 0.0, 0.0, out), FPO_OK);
  EXPECT_EQ(out[0], 0x1.fffffep-1f);
  EXPECT_EQ(out[1], 0x1.fffffep-1f);
}

TEST(Shift, PreservesToroidalDistances) {
  const std::vector<double> pts = test_points();
  const size_t n = pts.size() / 2;
  std::vector<double> out(pts.size());
  std::vector<float> out32(pts.size());
  for (double u : {0.3, kTop, -1e-300, 0.999, 1e300, -123.456})
    for (double v : {0.7, 0x1p-60, -0.5}) {
      ASSERT_EQ(fpo_shift(pts.data(), n, u, v, out.data()), FPO_OK);
      ASSERT_EQ(fpo_shift_f32(pts.data(), n, u, v, out32.data()), FPO_OK);
      for (size_t i = 0; i < n; ++i)
        for (size_t j = i + 1; j < n; ++j) {
          const double d = torus_dist(pts[2 * i], pts[2 * i + 1], pts[2 * j], pts[2 * j + 1]);
          ASSERT_NEAR(torus_dist(out[2 * i], out[2 * i + 1], out[2 * j], out[2 * j + 1]), d, 1e-15)
              << "u " << u << " v " << v << " pair " << i << ", " << j;
          // float32 rounding is 2^-25 per coordinate, plus the clamp.
          ASSERT_NEAR(torus_dist(out32[2 * i], out32[2 * i + 1], out32[2 * j], out32[2 * j + 1]), d, 3e-7);
        }
    }
}

TEST(Shift, IntegerShiftIsIdentity) {
  const std::vector<double> pts = test_points();
  const size_t n = pts.size() / 2;
  for (double u : {0.0, 1.0, -3.0, 1e300}) {
    std::vector<double> out(pts.size(), -1.0);
    ASSERT_EQ(fpo_shift(pts.data(), n, u, u, out.data()), FPO_OK);
    EXPECT_EQ(std::memcmp(out.data(), pts.data(), pts.size() * sizeof(double)), 0) << "u " << u;
  }
  std::vector<float> out32(pts.size());
  ASSERT_EQ(fpo_shift_f32(pts.data(), n, 0.0, 0.0, out32.data()), FPO_OK);
  for (size_t i = 0; i < pts.size(); ++i) EXPECT_EQ(out32[i], std::min(static_cast<float>(pts[i]), 0x1.fffffep-1f));
}

TEST(Shift, WrapsAsDocumented) {
  const double pts[] = {0.75, 0.25};
  double out[2];
  ASSERT_EQ(fpo_shift(pts, 1, 0.5, -0.5, out), FPO_OK);
  EXPECT_EQ(out[0], 0.25);
  EXPECT_EQ(out[1], 0.75);
  ASSERT_EQ(fpo_shift(pts, 1, 2.25, -2.75, out), FPO_OK);
  EXPECT_EQ(out[0], 0.0);
  EXPECT_EQ(out[1], 0.5);
}

TEST(Shift, InPlaceEqualsOutOfPlace) {
  std::vector<double> pts = test_points();
  const size_t n = pts.size() / 2;
  std::vector<double> expected(pts.size());
  ASSERT_EQ(fpo_shift(pts.data(), n, 0.37, 0.91, expected.data()), FPO_OK);
  ASSERT_EQ(fpo_shift(pts.data(), n, 0.37, 0.91, pts.data()), FPO_OK);
  EXPECT_EQ(pts, expected);
}

TEST(Shift, RejectsBadArguments) {
  const double pts[] = {0.1, 0.2};
  double out[2];
  float out32[2];
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (double bad : {nan, inf, -inf}) {
    EXPECT_EQ(fpo_shift(pts, 1, bad, 0.0, out), FPO_INVALID_ARGUMENT);
    EXPECT_EQ(fpo_shift(pts, 1, 0.0, bad, out), FPO_INVALID_ARGUMENT);
    EXPECT_EQ(fpo_shift_f32(pts, 1, bad, 0.0, out32), FPO_INVALID_ARGUMENT);
    EXPECT_EQ(fpo_shift_f32(pts, 1, 0.0, bad, out32), FPO_INVALID_ARGUMENT);
  }
  EXPECT_EQ(fpo_shift(nullptr, 1, 0.0, 0.0, out), FPO_INVALID_ARGUMENT);
  EXPECT_EQ(fpo_shift(pts, 1, 0.0, 0.0, nullptr), FPO_INVALID_ARGUMENT);
  EXPECT_EQ(fpo_shift_f32(nullptr, 1, 0.0, 0.0, out32), FPO_INVALID_ARGUMENT);
  EXPECT_EQ(fpo_shift_f32(pts, 1, 0.0, 0.0, nullptr), FPO_INVALID_ARGUMENT);
  // An empty shift has nothing to read or write.
  EXPECT_EQ(fpo_shift(nullptr, 0, 0.0, 0.0, nullptr), FPO_OK);
  EXPECT_EQ(fpo_shift_f32(nullptr, 0, 0.0, 0.0, nullptr), FPO_OK);
}

TEST(Shift, CppWrapper) {
  const std::vector<double> pts = test_points();
  const size_t n = pts.size() / 2;
  std::vector<double> a(pts.size()), b(pts.size());
  fpo::shift(pts.data(), n, 0.1, 0.2, a.data());
  ASSERT_EQ(fpo_shift(pts.data(), n, 0.1, 0.2, b.data()), FPO_OK);
  EXPECT_EQ(a, b);
  std::vector<float> f(pts.size());
  fpo::shift(pts.data(), n, 0.1, 0.2, f.data());
  EXPECT_EQ(f[0], static_cast<float>(b[0]));

  fpo::PointSet empty;
  std::vector<double> out(3);
  fpo::shift(empty, 0.5, 0.5, out);
  EXPECT_TRUE(out.empty());
  try {
    fpo::shift(pts.data(), n, std::nan(""), 0.0, a.data());
    FAIL() << "expected fpo::Error";
  } catch (const fpo::Error& e) {
    EXPECT_EQ(e.code(), FPO_INVALID_ARGUMENT);
  }
}
