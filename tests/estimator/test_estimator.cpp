// SPDX-License-Identifier: MIT
// The estimator demo: trajectory splitting with stored FPO sets.
//
// A pixel's trajectory splits into k = 4 shading points p_j on a receiver
// (normal +z); split j estimates the irradiance at p_j from a uniformly
// emitting square light at height 1, partly hidden by a square occluder at
// height 1/2, by sampling the light by area with its own m = n / k of the
// pixel's n samples. The exact answer has a closed form (below), so every
// estimator's error is known. Compared at equal sample counts:
//   random     n independent uniform samples
//   jittered   per split, a jittered grid of m strata
//   FPO        per split, its own m-point FPO set under its own random shift
//   FPO+part   one n-point FPO set split into k subsets (a partition), one
//              random toroidal shift for all splits: each subset is blue
//              noise, and so is their union
// Checks: each estimator is unbiased (mean error within 3 standard errors of
// zero over many independent shifts), and FPO beats random.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "fpo/fpo.h"
#include "fpo/fpo.hpp"
#include "support/runtime_store_builder.h"
#include "support/test_helpers.h"

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr uint32_t kSplits = 4;
constexpr uint32_t kEstimates = 1024;
const uint32_t kSizes[] = {128, 256, 1024};  // n; m = n / 4 = 32, 64, 256

// ---- The scene and its closed form ----------------------------------------

struct Rect {
  double x0, x1, y0, y1;
};
constexpr double kLightZ = 1.0, kOccluderZ = 0.5;
constexpr Rect kLight = {-0.3, 0.7, -0.4, 0.6};
constexpr Rect kOccluder = {0.0, 0.35, -0.1, 0.25};

struct Point2 {
  double x, y;
};

Point2 shading_point(uint32_t j) {
  const double a = 2 * kPi * j / kSplits + 0.3;
  return {0.25 + 0.01 * std::cos(a), 0.05 + 0.01 * std::sin(a)};  // within one pixel's footprint
}

// Irradiance at the origin (normal +z) from the unit-radiance rectangle
// [0,a] x [0,b] at height h: the integral of h^2 / r^4, in closed form (the
// differential-area-to-parallel-rectangle form factor times pi). Odd in a
// and in b, so signed corners compose any rectangle.
double corner(double a, double b, double h) {
  const double ra = std::sqrt(a * a + h * h), rb = std::sqrt(b * b + h * h);
  return 0.5 * (a / ra * std::atan(b / ra) + b / rb * std::atan(a / rb));
}

double rect_irradiance(Point2 p, const Rect& r, double h) {
  if (r.x1 <= r.x0 || r.y1 <= r.y0) return 0.0;
  return corner(r.x1 - p.x, r.y1 - p.y, h) - corner(r.x0 - p.x, r.y1 - p.y, h) - corner(r.x1 - p.x, r.y0 - p.y, h) +
         corner(r.x0 - p.x, r.y0 - p.y, h);
}

// The occluder's shadow on the light's plane, seen from p, clipped to the light.
Rect shadow(Point2 p) {
  const double s = kLightZ / kOccluderZ;
  return {std::max(kLight.x0, p.x + s * (kOccluder.x0 - p.x)), std::min(kLight.x1, p.x + s * (kOccluder.x1 - p.x)),
          std::max(kLight.y0, p.y + s * (kOccluder.y0 - p.y)), std::min(kLight.y1, p.y + s * (kOccluder.y1 - p.y))};
}

double exact_irradiance(Point2 p) {
  return rect_irradiance(p, kLight, kLightZ) - rect_irradiance(p, shadow(p), kLightZ);
}

double exact_pixel() {
  double sum = 0;
  for (uint32_t j = 0; j < kSplits; ++j) sum += exact_irradiance(shading_point(j));
  return sum / kSplits;
}

// The integrand over the light-sample domain [0,1)^2: the light point, its
// geometry term times the light's area, and the occluder's visibility.
double integrand(Point2 p, double s, double t, bool occluder = true) {
  const double wx = kLight.x1 - kLight.x0, wy = kLight.y1 - kLight.y0;
  const double lx = kLight.x0 + s * wx, ly = kLight.y0 + t * wy;
  const double f = kOccluderZ / kLightZ;  // where the segment crosses the occluder's plane
  const double ox = p.x + f * (lx - p.x), oy = p.y + f * (ly - p.y);
  if (occluder && ox >= kOccluder.x0 && ox < kOccluder.x1 && oy >= kOccluder.y0 && oy < kOccluder.y1) return 0.0;
  const double dx = lx - p.x, dy = ly - p.y;
  const double r2 = dx * dx + dy * dy + kLightZ * kLightZ;
  return wx * wy * kLightZ * kLightZ / (r2 * r2);
}

// Split j's estimate from m points (interleaved) in [0,1)^2.
double split_estimate(uint32_t j, const double* pts, size_t m) {
  const Point2 p = shading_point(j);
  double sum = 0;
  for (size_t i = 0; i < m; ++i) sum += integrand(p, pts[2 * i], pts[2 * i + 1]);
  return sum / static_cast<double>(m);
}

// ---- The estimators ---------------------------------------------------------
// All randomness comes from fpo_pixel_offset(a, b, dim, seed): estimate r
// of size n uses words (r, ...) so every estimate is independent.

double unit_pair(uint32_t a, uint32_t b, uint32_t dim, uint64_t seed, double* uv) {
  fpo_pixel_offset(a, b, dim, seed, &uv[0], &uv[1]);
  return uv[0];
}

double estimate_random(uint32_t n, uint32_t r) {
  const uint32_t m = n / kSplits;
  std::vector<double> pts(2 * size_t{m});
  double sum = 0;
  for (uint32_t j = 0; j < kSplits; ++j) {
    for (uint32_t i = 0; i < m; ++i) unit_pair(j * m + i, r, 10, n, &pts[2 * size_t{i}]);
    sum += split_estimate(j, pts.data(), m);
  }
  return sum / kSplits;
}

double estimate_jittered(uint32_t n, uint32_t r) {
  const uint32_t m = n / kSplits;
  uint32_t ax = 1;
  while (ax * ax < m) ax *= 2;
  const uint32_t ay = m / ax;  // m is a power of two: ax x ay strata
  std::vector<double> pts(2 * size_t{m});
  double sum = 0;
  for (uint32_t j = 0; j < kSplits; ++j) {
    for (uint32_t i = 0; i < m; ++i) {
      double uv[2];
      unit_pair(j * m + i, r, 11, n, uv);
      pts[2 * i] = ((i % ax) + uv[0]) / ax;
      pts[2 * i + 1] = ((i / ax) + uv[1]) / ay;
    }
    sum += split_estimate(j, pts.data(), m);
  }
  return sum / kSplits;
}

// Split j uses its own m-point set (seed index (r + j) mod count) and shift.
double estimate_fpo_independent(const std::vector<fpo::PointSet>& small, uint32_t n, uint32_t r) {
  const uint32_t m = n / kSplits;
  std::vector<double> pts;
  double sum = 0;
  for (uint32_t j = 0; j < kSplits; ++j) {
    const fpo::PointSet& set = small[(r + j) % small.size()];
    double uv[2];
    unit_pair(r, j, 12, n, uv);
    fpo::shift(set, uv[0], uv[1], pts);
    sum += split_estimate(j, pts.data(), m);
  }
  return sum / kSplits;
}

// One n-point set in subset order, one shift; subset j drives split j.
double estimate_fpo_partition(const std::vector<fpo::PointSet>& parts, uint32_t n, uint32_t r) {
  const fpo::PointSet& set = parts[r % parts.size()];
  double uv[2];
  unit_pair(r, 0, 13, n, uv);
  std::vector<double> pts;
  fpo::shift(set, uv[0], uv[1], pts);
  double sum = 0;
  for (uint32_t j = 0; j < kSplits; ++j) {
    const fpo::Range sub = set.subset(j);
    sum += split_estimate(j, pts.data() + 2 * sub.first, sub.count);
  }
  return sum / kSplits;
}

struct Stats {
  double mean = 0, se = 0, mse = 0;
};

template <class Estimate>
Stats error_stats(Estimate estimate) {
  const double exact = exact_pixel();
  double sum = 0, sum2 = 0;
  for (uint32_t r = 0; r < kEstimates; ++r) {
    const double e = estimate(r) - exact;
    sum += e;
    sum2 += e * e;
  }
  Stats s;
  s.mean = sum / kEstimates;
  s.mse = sum2 / kEstimates;
  const double var = (sum2 - kEstimates * s.mean * s.mean) / (kEstimates - 1);
  s.se = std::sqrt(var / kEstimates);
  return s;
}

// ---- Stores -----------------------------------------------------------------

// Greedy partition into k subsets: subsets take turns picking the unassigned
// point farthest (toroidally) from their own points. Used when the generator
// cannot partition yet.
std::vector<uint32_t> greedy_partition(const double* pts, uint32_t n, uint32_t k) {
  const auto d2 = [&](uint32_t a, uint32_t b) {
    double dx = std::fabs(pts[2 * a] - pts[2 * b]), dy = std::fabs(pts[2 * a + 1] - pts[2 * b + 1]);
    dx = std::min(dx, 1 - dx);
    dy = std::min(dy, 1 - dy);
    return dx * dx + dy * dy;
  };
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<std::vector<double>> dist(k, std::vector<double>(n, inf));
  std::vector<double> any(n, inf);  // to the nearest assigned point, for first picks
  std::vector<bool> used(n, false);
  std::vector<std::vector<uint32_t>> subsets(k);
  for (uint32_t round = 0; round < n / k; ++round)
    for (uint32_t j = 0; j < k; ++j) {
      const std::vector<double>& key = subsets[j].empty() ? any : dist[j];
      uint32_t best = n;
      for (uint32_t i = 0; i < n; ++i)
        if (!used[i] && (best == n || key[i] > key[best])) best = i;
      used[best] = true;
      subsets[j].push_back(best);
      for (uint32_t i = 0; i < n; ++i) {
        const double d = d2(i, best);
        dist[j][i] = std::min(dist[j][i], d);
        any[i] = std::min(any[i], d);
      }
    }
  std::vector<uint32_t> perm;
  for (const auto& s : subsets) perm.insert(perm.end(), s.begin(), s.end());
  return perm;
}

std::string capture(const std::string& command) {
  std::string out;
  if (FILE* p = ::popen(command.c_str(), "r")) {
    char buf[512];
    while (std::fgets(buf, sizeof buf, p)) out += buf;
    ::pclose(p);
  }
  return out;
}

class Estimator : public testing::Test {
 protected:
  static void SetUpTestSuite() {
    const std::string exe = FPO_EXE_PATH;
    if (exe.empty()) return;
    dir_ = new fpo_test::TempDir;
    const std::string gen = dir_->file("generated.fpo");
    // The m-point sets of the FPO baseline, and the n-point sets to split.
    // Small n converge slowly, so they get fewer passes (delta_min >= 0.91).
    const bool can_partition = capture(exe + " generate --help").find("--subsets") != std::string::npos;
    const std::string base = exe + " generate --store " + gen + " --seeds 0-1 --jobs 2 --quiet";
    std::string big = base + " --n 128,256,1024 --max-passes 60";
    if (can_partition) big += " --subsets 1,4";
    for (const std::string& cmd : {base + " --n 32,64 --max-passes 15", big})
      if (std::system(cmd.c_str()) != 0) {
        setup_error_ = "failed: " + cmd;
        return;
      }
    try {
      open_stores(gen);
    } catch (const std::exception& e) {
      setup_error_ = e.what();
      delete store_;
      store_ = nullptr;
    }
  }

  static void open_stores(const std::string& gen) {
    store_ = new fpo::Store(fpo::Store::open(gen));
    // Partitions: the generator's, else computed here and written to a store
    // of our own, so that either way they are read back through the library.
    bool have = true;
    try {
      store_->lookup(fpo::Query(128).subset_count(kSplits));
    } catch (const fpo::Error&) {
      have = false;
    }
    partition_source_ = have ? "fpo generate --subsets" : "greedy partition computed in the test";
    if (!have) {
      const std::string own = dir_->file("partitioned.fpo");
      {
        fpo_rt::StoreBuilder b(own);
        for (uint32_t n : kSizes)
          for (uint32_t seed = 0; seed < 2; ++seed) {
            const fpo::PointSet set = store_->find(n, seed);
            const std::vector<double> pts(set.data(), set.data() + 2 * n);
            const int64_t id = b.add_points(pts, static_cast<int64_t>(seed));
            b.add_partition(id, kSplits, "greedy", 0.0, greedy_partition(pts.data(), n, kSplits));
          }
      }
      part_store_ = new fpo::Store(fpo::Store::open(own));
    }
  }
  static void TearDownTestSuite() {
    delete part_store_;
    delete store_;
    delete dir_;
    part_store_ = store_ = nullptr;
    dir_ = nullptr;
  }
  void SetUp() override {
    if (std::string(FPO_EXE_PATH).empty()) GTEST_SKIP() << "needs the fpo generator (FPO_BUILD_GENERATOR)";
    ASSERT_NE(store_, nullptr) << setup_error_;
  }

  static std::vector<fpo::PointSet> sets(uint32_t n, uint32_t k) {
    const fpo::Store& s = (k > 1 && part_store_ != nullptr) ? *part_store_ : *store_;
    return {s.lookup(fpo::Query(n).subset_count(k).seed_index(0)),
            s.lookup(fpo::Query(n).subset_count(k).seed_index(1))};
  }

  static fpo_test::TempDir* dir_;
  static fpo::Store *store_, *part_store_;
  static std::string partition_source_, setup_error_;
};

fpo_test::TempDir* Estimator::dir_ = nullptr;
fpo::Store* Estimator::store_ = nullptr;
fpo::Store* Estimator::part_store_ = nullptr;
std::string Estimator::partition_source_;
std::string Estimator::setup_error_;

}  // namespace

// The closed form against brute-force quadrature.
TEST(EstimatorScene, ClosedFormMatchesQuadrature) {
  constexpr int kGrid = 1500;
  for (uint32_t j : {0u, 2u}) {
    const Point2 p = shading_point(j);
    double sum = 0, open = 0;
    for (int a = 0; a < kGrid; ++a)
      for (int b = 0; b < kGrid; ++b) {
        sum += integrand(p, (a + 0.5) / kGrid, (b + 0.5) / kGrid);
        open += integrand(p, (a + 0.5) / kGrid, (b + 0.5) / kGrid, false);
      }
    const double cells = double{kGrid} * kGrid;
    // Smooth: the midpoint rule is accurate to O(1/grid^2).
    EXPECT_NEAR(open / cells, rect_irradiance(p, kLight, kLightZ), 1e-6) << "split " << j;
    // The shadow's edges make it O(1/grid).
    EXPECT_NEAR(sum / cells, exact_irradiance(p), 1e-3 * exact_irradiance(p)) << "split " << j;
    // The occluder matters: the unoccluded light gives more.
    EXPECT_GT(rect_irradiance(p, kLight, kLightZ), 1.2 * exact_irradiance(p));
  }
}

TEST_F(Estimator, UnbiasedAndFpoBeatsRandom) {
  std::printf("\nTrajectory splitting, k = %u splits, %u estimates per cell; partitions: %s\n", kSplits, kEstimates,
              partition_source_.c_str());
  std::printf("exact pixel irradiance %.6f\n", exact_pixel());
  std::printf("%6s %6s | %12s %12s %12s %12s | %s\n", "n", "m", "random", "jittered", "FPO", "FPO+part",
              "MSE vs random");
  for (uint32_t n : kSizes) {
    const uint32_t m = n / kSplits;
    const std::vector<fpo::PointSet> small = sets(m, 1);
    const std::vector<fpo::PointSet> parts = sets(n, kSplits);
    for (const fpo::PointSet& s : parts) {
      ASSERT_EQ(s.subset_count(), kSplits);
      ASSERT_EQ(s.subset_size(), m);
    }
    const Stats st[4] = {
        error_stats([&](uint32_t r) { return estimate_random(n, r); }),
        error_stats([&](uint32_t r) { return estimate_jittered(n, r); }),
        error_stats([&](uint32_t r) { return estimate_fpo_independent(small, n, r); }),
        error_stats([&](uint32_t r) { return estimate_fpo_partition(parts, n, r); }),
    };
    const char* names[4] = {"random", "jittered", "FPO", "FPO+part"};
    for (int e = 0; e < 4; ++e)
      EXPECT_LE(std::fabs(st[e].mean), 3 * st[e].se)
          << names[e] << " n " << n << ": mean error " << st[e].mean << ", SE " << st[e].se;
    EXPECT_LT(st[2].mse, st[0].mse) << "FPO vs random, n " << n;
    EXPECT_LT(st[3].mse, st[0].mse) << "FPO+part vs random, n " << n;
    std::printf("%6u %6u | %12.3e %12.3e %12.3e %12.3e | 1 : %.2f : %.2f : %.2f\n", n, m, st[0].mse, st[1].mse,
                st[2].mse, st[3].mse, st[1].mse / st[0].mse, st[2].mse / st[0].mse, st[3].mse / st[0].mse);
  }
}

// Samples per pixel of a stored FPO set over a T x T tile: mean n / T^2, and
// the blue-noise spacing keeps the counts close to it.
TEST(EstimatorTiles, SamplesPerPixel) {
  const std::string exe = FPO_EXE_PATH;
  if (exe.empty()) GTEST_SKIP() << "needs the fpo generator (FPO_BUILD_GENERATOR)";
  fpo_test::TempDir dir;
  const std::string cmd = exe + " generate --store " + dir.file("t.fpo") + " --n 1024 --quiet";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const fpo::PointSet set = fpo::Store::open(dir.file("t.fpo")).find(1024);
  std::printf("\nn = 1024 FPO set over T x T pixels: samples per pixel\n");
  for (uint32_t T : {4u, 8u, 16u, 32u}) {
    const fpo::Tile tile(set, T);
    size_t lo = set.size(), hi = 0, sum = 0;
    for (uint32_t p = 0; p < T * T; ++p) {
      const size_t c = tile.pixel(p % T, p / T).count;
      lo = std::min(lo, c);
      hi = std::max(hi, c);
      sum += c;
    }
    EXPECT_EQ(sum, set.size());
    const double mean = 1024.0 / (T * T);
    std::printf("  T = %2u: mean %6.2f, min %3zu, max %3zu\n", T, mean, lo, hi);
    EXPECT_GE(static_cast<double>(lo), 0.5 * mean - 1);
    EXPECT_LE(static_cast<double>(hi), 1.5 * mean + 2);
  }
}
