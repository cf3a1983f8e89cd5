// SPDX-License-Identifier: MIT
// Stratified FPO (fpo-nrooks, fpo-net), the rank clamp and the stratified
// baselines: exact stratification, validity, determinism, the local-maximin
// guarantee, and the irregularity measures on sets of known regularity.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "measures/irregularity.h"
#include "measures/stratification.h"
#include "methods/baselines/baselines.h"
#include "methods/baselines/stratified_sets.h"
#include "methods/set_method.h"
#include "methods/stratified_fpo.h"
#include "optimizer/optimize.h"
#include "torus/random_points.h"

namespace {

using namespace fpo::gen;

void expect_valid(const PointList& points, std::size_t n) {
  ASSERT_EQ(points.size(), n);
  for (const Point2& p : points) ASSERT_TRUE(p.x >= 0 && p.x < 1 && p.y >= 0 && p.y < 1) << p.x << ' ' << p.y;
}

GeneratedSet make(SetMethod method, std::uint32_t n, std::uint64_t seed) {
  MethodOptions options;
  options.method = method;
  return generate_set(options, n, seed);
}

TEST(StratifiedFpo, NrooksIsExactlyNrooksAndNeverBelowTheClamp) {
  for (const std::uint32_t n : {16u, 100u, 256u}) {
    for (const std::uint64_t seed : {0ull, 1ull}) {
      const GeneratedSet set = make(SetMethod::FpoNrooks, n, seed);
      expect_valid(set.points, n);
      EXPECT_TRUE(analysis::is_stratified_x(set.points)) << n;
      EXPECT_TRUE(analysis::is_stratified_y(set.points)) << n;
      // Local maximin moves never lower the global mindist of their start.
      const GeneratedSet clamped = make(SetMethod::FpoClamped, n, seed);
      EXPECT_TRUE(analysis::is_stratified_x(clamped.points) && analysis::is_stratified_y(clamped.points));
      EXPECT_GE(set.quality.delta_min, clamped.quality.delta_min) << n;
      EXPECT_GT(set.quality.delta_avg, clamped.quality.delta_avg) << n;
      EXPECT_EQ(set.quality.delta_min, measure_quality(set.points).delta_min);
    }
  }
}

// A coordinate stays in its stratum as a double and as the float32 a
// renderer holds, also for offsets within a float's rounding of an edge.
TEST(StratifiedFpo, StratumCoordinateStaysInsideInDoubleAndFloat) {
  const double offsets[] = {0.0, 1e-12, 0.25, 0.5, 1 - 1e-12, std::nextafter(1.0, 0.0)};
  for (const std::uint32_t n : {3u, 16u, 100u, 256u, 1000u, 4096u, 1u << 20}) {
    for (const std::uint32_t a : {0u, 1u, n / 3, n / 2, n - 2, n - 1}) {
      for (const double o : offsets) {
        const double x = stratum_coordinate(a, o, n);
        const float f = static_cast<float>(x);
        EXPECT_TRUE(x >= 0 && x < 1 && f < 1.0f) << n << ' ' << a << ' ' << o;
        EXPECT_EQ(analysis::exact_stratum(x, n), a) << n << ' ' << a << ' ' << o;
        EXPECT_EQ(analysis::exact_stratum(static_cast<double>(f), n), a) << n << ' ' << a << ' ' << o;
      }
    }
  }
}

TEST(StratifiedFpo, NetIsExactlyANetAndNeverBelowItsStart) {
  for (const std::uint32_t n : {16u, 64u, 256u, 1024u}) {
    for (const std::uint64_t seed : {0ull, 3ull}) {
      const GeneratedSet set = make(SetMethod::FpoNet, n, seed);
      expect_valid(set.points, n);
      EXPECT_TRUE(analysis::is_dyadic_net(set.points)) << n;
      const double start = measure_quality(analysis::owen_sobol_points(n, seed)).delta_min;
      EXPECT_GE(set.quality.delta_min, start) << n;
    }
  }
  MethodOptions options;
  options.method = SetMethod::FpoNet;
  EXPECT_THROW(options.check_n(100), std::invalid_argument);
  StratifiedReport report;
  EXPECT_THROW(optimize_net(uniform_random_points(64, 1), {}, report), std::invalid_argument);
}

TEST(StratifiedFpo, Deterministic) {
  for (const SetMethod method : {SetMethod::FpoNrooks, SetMethod::FpoNet, SetMethod::FpoClamped, SetMethod::Lattice,
                                 SetMethod::SobolOwen, SetMethod::Pmj02}) {
    const GeneratedSet a = make(method, 256, 5), b = make(method, 256, 5);
    EXPECT_EQ(a.points, b.points);
    EXPECT_EQ(a.passes, b.passes);
    EXPECT_EQ(a.stop_reason, b.stop_reason);
  }
  EXPECT_NE(make(SetMethod::FpoNrooks, 256, 5).points, make(SetMethod::FpoNrooks, 256, 6).points);
}

TEST(StratifiedFpo, MethodNamesRoundTrip) {
  for (const char* name : {"fpo-nrooks", "fpo-net", "fpo-clamped", "lattice", "sobol-owen", "pmj02"}) {
    MethodOptions options;
    options.method = parse_set_method(name);
    EXPECT_EQ(options.name(), name);
    EXPECT_FALSE(options.params_json(256).empty());
  }
}

TEST(StratifiedBaselines, LatticeIsTheBestRank1Lattice) {
  // The best rank-1 lattice of n = 1024 points: generator g = 271, delta_X = 0.9905.
  EXPECT_EQ(analysis::best_rank1_generator(1024), 271u);
  const PointList lattice = analysis::rank1_lattice_points(1024, 0);
  expect_valid(lattice, 1024);
  EXPECT_TRUE(analysis::is_stratified_x(lattice) && analysis::is_stratified_y(lattice));
  EXPECT_NEAR(measure_quality(lattice).delta_min, 0.9905, 5e-5);
  // Other seeds shift it inside the strata: the same spacing.
  const PointList shifted = analysis::rank1_lattice_points(1024, 9);
  EXPECT_NE(shifted, lattice);
  EXPECT_NEAR(measure_quality(shifted).delta_min, measure_quality(lattice).delta_min, 1e-12);
  // Brute force over g for a small n.
  for (const std::uint32_t n : {16u, 37u, 64u}) {
    double best = 0;
    for (std::uint32_t g = 1; g < n; ++g) {
      PointList p(n);
      for (std::uint32_t i = 0; i < n; ++i)
        p[i] = {(i + 0.5) / n, (static_cast<double>((std::uint64_t{i} * g) % n) + 0.5) / n};
      bool distinct = true;
      for (std::uint32_t i = 1; i < n && distinct; ++i) distinct = (std::uint64_t{i} * g) % n != 0;
      if (distinct) best = std::max(best, measure_quality(p).d_min);
    }
    EXPECT_NEAR(measure_quality(analysis::rank1_lattice_points(n, 0)).d_min, best, 1e-12) << n;
  }
}

TEST(Irregularity, LatticeIsOrderedRandomIsNot) {
  const analysis::HexaticOrder lattice = analysis::hexatic_order(analysis::rank1_lattice_points(1024, 0));
  EXPECT_GT(lattice.global, 0.99);
  EXPECT_GT(lattice.local, 0.99);
  const analysis::HexaticOrder random = analysis::hexatic_order(uniform_random_points(4096, 2));
  EXPECT_LT(random.global, 0.05);         // ~1/sqrt(n)
  EXPECT_NEAR(random.local, 0.36, 0.04);  // |mean of 6 random unit vectors|
  // The spectrum's peak: a lattice concentrates its power, random points do not.
  const int size = analysis::spectrum_peak_size(256);
  EXPECT_EQ(size, 64);
  EXPECT_GT(analysis::spectrum_peak_ratio(analysis::rank1_lattice_points(256, 0), size), 50);
  EXPECT_LT(analysis::spectrum_peak_ratio(uniform_random_points(256, 2), size), 20);
}

}  // namespace
