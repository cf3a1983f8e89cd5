// SPDX-License-Identifier: MIT
// fpo_measure: the grid search must agree exactly with a brute-force loop.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "fpo/fpo.h"
#include "fpo/fpo.hpp"
#include "support/split_mix64.h"

using fpo_test::SplitMix64;

namespace {

// The documented formula, written independently of the library.
double dist2(const double* a, const double* b) {
  double dx = std::fabs(a[0] - b[0]);
  double dy = std::fabs(a[1] - b[1]);
  dx = std::min(dx, 1.0 - dx);
  dy = std::min(dy, 1.0 - dy);
  return dx * dx + dy * dy;
}

struct Brute {
  std::vector<double> local;
  double d_min = 0, d_avg = 0;
};

Brute brute_force(const std::vector<double>& pts) {
  const size_t n = pts.size() / 2;
  Brute b;
  b.local.resize(n);
  double min_d2 = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < n; ++i) {
    double best = std::numeric_limits<double>::infinity();
    for (size_t j = 0; j < n; ++j)
      if (j != i) best = std::min(best, dist2(&pts[2 * i], &pts[2 * j]));
    b.local[i] = std::sqrt(best);
    min_d2 = std::min(min_d2, best);
  }
  double sum = 0;
  for (double d : b.local) sum += d;
  b.d_min = std::sqrt(min_d2);
  b.d_avg = sum / static_cast<double>(n);
  return b;
}

// Measures `pts` and checks every statistic against the brute force.
void expect_matches_brute_force(const std::vector<double>& pts) {
  const size_t n = pts.size() / 2;
  std::vector<double> local(n, -1.0);
  fpo_quality q;
  ASSERT_EQ(fpo_measure(pts.data(), n, &q, local.data()), FPO_OK);
  const Brute b = brute_force(pts);
  EXPECT_EQ(q.d_min, b.d_min);
  EXPECT_NEAR(q.d_avg, b.d_avg, 1e-15 * b.d_avg);
  for (size_t i = 0; i < n; ++i) ASSERT_EQ(local[i], b.local[i]) << "point " << i << " of " << n;
  EXPECT_EQ(q.d_max, std::sqrt(2.0 / (std::sqrt(3.0) * static_cast<double>(n))));
  EXPECT_EQ(q.delta_min, q.d_min / q.d_max);
  EXPECT_EQ(q.delta_avg, q.d_avg / q.d_max);
}

std::vector<double> random_set(size_t n, uint64_t seed) {
  SplitMix64 rng{seed};
  std::vector<double> pts(2 * n);
  for (double& c : pts) c = rng.unit();
  return pts;
}

// Maps t in [0,1) into [lo, lo + width) on the torus.
double around(double lo, double width, double t) {
  double c = lo + width * t;
  c -= std::floor(c);
  return c < 1.0 ? c : 0.0;
}

}  // namespace

TEST(Measure, RandomSetsMatchBruteForce) {
  for (size_t n : {2, 3, 10, 100, 1000, 5000})
    for (uint64_t seed = 1; seed <= 3; ++seed) {
      SCOPED_TRACE(testing::Message() << "n = " << n << ", seed " << seed);
      expect_matches_brute_force(random_set(n, seed));
    }
}

TEST(Measure, JitteredGridsMatchBruteForce) {
  SplitMix64 rng{42};
  for (size_t side : {2, 7, 32, 50}) {
    std::vector<double> pts;
    for (size_t i = 0; i < side; ++i)
      for (size_t j = 0; j < side; ++j) {
        pts.push_back((static_cast<double>(i) + 0.2 + 0.6 * rng.unit()) / static_cast<double>(side));
        pts.push_back((static_cast<double>(j) + 0.2 + 0.6 * rng.unit()) / static_cast<double>(side));
      }
    SCOPED_TRACE(testing::Message() << "side " << side);
    expect_matches_brute_force(pts);
  }
}

// An exact lattice: many equal distances, points on cell boundaries.
TEST(Measure, ExactLatticeMatchesBruteForce) {
  for (size_t side : {4, 16, 45}) {
    std::vector<double> pts;
    for (size_t i = 0; i < side; ++i)
      for (size_t j = 0; j < side; ++j) {
        pts.push_back(static_cast<double>(i) / static_cast<double>(side));
        pts.push_back(static_cast<double>(j) / static_cast<double>(side));
      }
    SCOPED_TRACE(testing::Message() << "side " << side);
    expect_matches_brute_force(pts);
    fpo_quality q;
    ASSERT_EQ(fpo_measure(pts.data(), side * side, &q, nullptr), FPO_OK);
    EXPECT_NEAR(q.d_min, 1.0 / static_cast<double>(side), 1e-15);
  }
}

TEST(Measure, DuplicatedPointsHaveZeroMindist) {
  std::vector<double> pts = random_set(500, 7);
  // Points 3 and 4 copy point 10; point 400 copies point 0.
  pts[6] = pts[8] = pts[20];
  pts[7] = pts[9] = pts[21];
  pts[800] = pts[0];
  pts[801] = pts[1];
  expect_matches_brute_force(pts);

  std::vector<double> local(500);
  fpo_quality q;
  ASSERT_EQ(fpo_measure(pts.data(), 500, &q, local.data()), FPO_OK);
  EXPECT_EQ(q.d_min, 0.0);
  for (size_t i : {0, 3, 4, 10, 400}) EXPECT_EQ(local[i], 0.0) << "point " << i;
}

TEST(Measure, AllPointsCoincident) {
  const std::vector<double> pts(2 * 50, 0.25);
  std::vector<double> local(50, -1.0);
  fpo_quality q;
  ASSERT_EQ(fpo_measure(pts.data(), 50, &q, local.data()), FPO_OK);
  EXPECT_EQ(q.d_min, 0.0);
  EXPECT_EQ(q.d_avg, 0.0);
  for (double d : local) EXPECT_EQ(d, 0.0);
}

// Coincident points share one grid cell; each must stop at its first
// coincident neighbour, or n of them cost n^2 distances (200,000 points:
// minutes). Mixed with scattered points the results stay exact.
TEST(Measure, ManyCoincidentPointsTakeLinearTime) {
  const size_t n = 200000;
  std::vector<double> pts(2 * n, 0.625);
  std::vector<double> local(n, -1.0);
  fpo_quality q;
  const auto start = std::chrono::steady_clock::now();
  ASSERT_EQ(fpo_measure(pts.data(), n, &q, local.data()), FPO_OK);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LT(seconds, 5.0);  // about 0.05 s; quadratic, it would take minutes
  EXPECT_EQ(q.d_min, 0.0);
  EXPECT_EQ(q.d_avg, 0.0);
  EXPECT_EQ(std::count(local.begin(), local.end(), 0.0), static_cast<std::ptrdiff_t>(n));

  SplitMix64 rng{21};
  std::vector<double> mixed(2 * 3000);
  for (size_t i = 0; i < 3000; ++i) {
    const bool stacked = i % 3 != 0;  // two thirds on a few shared spots
    mixed[2 * i] = stacked ? 0.1 * static_cast<double>(i % 4) : rng.unit();
    mixed[2 * i + 1] = stacked ? 0.5 : rng.unit();
  }
  mixed[2] = 0.9;  // point 1 alone on its spot, far from every other
  mixed[3] = 0.05;
  expect_matches_brute_force(mixed);
}

// Dense clusters leave most grid cells empty and force wide ring searches.
TEST(Measure, CornerClusterMatchesBruteForce) {
  SplitMix64 rng{9};
  std::vector<double> pts(2 * 2000);
  for (double& c : pts) c = 0.01 * rng.unit();
  expect_matches_brute_force(pts);
}

TEST(Measure, ClusterAcrossTheWrapMatchesBruteForce) {
  SplitMix64 rng{11};
  std::vector<double> pts(2 * 2000);
  for (double& c : pts) c = around(0.995, 0.01, rng.unit());  // straddles 0 on both axes
  expect_matches_brute_force(pts);
}

TEST(Measure, TwoDistantClustersMatchBruteForce) {
  SplitMix64 rng{13};
  std::vector<double> pts;
  for (int i = 0; i < 1500; ++i) {
    const double cx = i % 2 ? 0.25 : 0.75;
    pts.push_back(around(cx, 0.02, rng.unit()));
    pts.push_back(around(cx, 0.02, rng.unit()));
  }
  pts.push_back(0.5);  // a lone point far from both
  pts.push_back(0.0);
  expect_matches_brute_force(pts);
}

TEST(Measure, ExtremeCoordinatesMatchBruteForce) {
  const double top = 0x1.fffffffffffffp-1;  // 1 - 2^-53
  std::vector<double> pts = random_set(300, 5);
  const double extremes[][2] = {{0.0, 0.0}, {top, top}, {0.0, top}, {top, 0.0}, {0.5, top}};
  for (const auto& p : extremes) {
    pts.push_back(p[0]);
    pts.push_back(p[1]);
  }
  expect_matches_brute_force(pts);
}

TEST(Measure, DistanceWrapsAroundTheTorus) {
  const double pts[] = {0.001, 0.5, 0.999, 0.5};
  fpo_quality q;
  ASSERT_EQ(fpo_measure(pts, 2, &q, nullptr), FPO_OK);
  EXPECT_NEAR(q.d_min, 0.002, 1e-15);
  EXPECT_NEAR(q.d_avg, 0.002, 1e-15);

  const double diagonal[] = {0.001, 0.001, 0.999, 0.999};
  ASSERT_EQ(fpo_measure(diagonal, 2, &q, nullptr), FPO_OK);
  EXPECT_NEAR(q.d_min, std::sqrt(2.0) * 0.002, 1e-15);
}

TEST(Measure, LocalMindistIsOptional) {
  const std::vector<double> pts = random_set(1000, 3);
  fpo_quality with, without;
  std::vector<double> local(1000);
  ASSERT_EQ(fpo_measure(pts.data(), 1000, &with, local.data()), FPO_OK);
  ASSERT_EQ(fpo_measure(pts.data(), 1000, &without, nullptr), FPO_OK);
  EXPECT_EQ(with.d_min, without.d_min);
  EXPECT_EQ(with.d_avg, without.d_avg);
}

TEST(Measure, RejectsBadInput) {
  fpo_quality q;
  double local[3];
  const double two[] = {0.1, 0.2, 0.3, 0.4};
  EXPECT_EQ(fpo_measure(two, 1, &q, nullptr), FPO_INVALID_ARGUMENT);
  EXPECT_EQ(fpo_measure(two, 0, &q, nullptr), FPO_INVALID_ARGUMENT);
  EXPECT_EQ(fpo_measure(nullptr, 2, &q, nullptr), FPO_INVALID_ARGUMENT);
  EXPECT_EQ(fpo_measure(two, 2, nullptr, local), FPO_INVALID_ARGUMENT);

  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (double bad : {nan, inf, -inf, 1.0, 1.5, -1e-300, -0.5}) {
    for (int slot = 0; slot < 4; ++slot) {
      double pts[] = {0.1, 0.2, 0.3, 0.4};
      pts[slot] = bad;
      EXPECT_EQ(fpo_measure(pts, 2, &q, nullptr), FPO_INVALID_ARGUMENT) << "coordinate " << slot << " = " << bad;
    }
  }
}

// -0.0 == 0.0, so it is inside [0,1) and measures as the coordinate 0.
TEST(Measure, NegativeZeroIsZero) {
  const double neg[] = {-0.0, -0.0, 0.25, 0.0};
  const double pos[] = {0.0, 0.0, 0.25, 0.0};
  fpo_quality qn, qp;
  ASSERT_EQ(fpo_measure(neg, 2, &qn, nullptr), FPO_OK);
  ASSERT_EQ(fpo_measure(pos, 2, &qp, nullptr), FPO_OK);
  EXPECT_EQ(qn.d_min, qp.d_min);
  EXPECT_EQ(qn.d_min, 0.25);
}

TEST(Measure, DMax) {
  EXPECT_EQ(fpo_d_max(0), 0.0);
  EXPECT_EQ(fpo_d_max(1), std::sqrt(2.0 / std::sqrt(3.0)));
  EXPECT_NEAR(fpo_d_max(1024), std::sqrt(2.0 / (std::sqrt(3.0) * 1024.0)), 1e-18);
  EXPECT_EQ(fpo::d_max(4096), fpo_d_max(4096));
}

// O(n) in practice: 262144 points in well under a second (a quadratic
// search would take minutes). Sampled points are checked by brute force.
TEST(Measure, LargeSetIsFastAndExact) {
  const size_t n = 262144;
  const std::vector<double> pts = random_set(n, 2024);
  std::vector<double> local(n);
  fpo_quality q;
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_EQ(fpo_measure(pts.data(), n, &q, local.data()), FPO_OK);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_LT(seconds, 5.0);  // generous for sanitizer builds; ~0.05 s optimized
  RecordProperty("seconds", std::to_string(seconds));

  SplitMix64 rng{1};
  for (int s = 0; s < 100; ++s) {
    const size_t i = static_cast<size_t>(rng.next() % n);
    double best = std::numeric_limits<double>::infinity();
    for (size_t j = 0; j < n; ++j)
      if (j != i) best = std::min(best, dist2(&pts[2 * i], &pts[2 * j]));
    ASSERT_EQ(local[i], std::sqrt(best)) << "point " << i;
  }
  EXPECT_EQ(q.d_min, *std::min_element(local.begin(), local.end()));
}

TEST(Measure, CppWrapper) {
  const std::vector<double> pts = random_set(100, 8);
  const fpo::Quality q = fpo::measure(pts.data(), 100);
  std::vector<double> local;
  const fpo::Quality q2 = fpo::measure(pts.data(), 100, local);
  EXPECT_EQ(local.size(), 100u);
  EXPECT_EQ(q.d_min, q2.d_min);
  EXPECT_EQ(q.d_min, brute_force(pts).d_min);
  try {
    fpo::measure(pts.data(), 1);
    FAIL() << "expected fpo::Error";
  } catch (const fpo::Error& e) {
    EXPECT_EQ(e.code(), FPO_INVALID_ARGUMENT);
  }
}
