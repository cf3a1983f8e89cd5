// SPDX-License-Identifier: MIT
// The render benchmark: exact references, the samplers' properties, and that
// every estimator is unbiased (mean error within 3 standard errors).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fpo/fpo.hpp>
#include <map>
#include <memory>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "analysis/disc_square_area.h"
#include "analysis/render_bench.h"
#include "analysis/render_library_sampler.h"
#include "measures/quadrature.h"
#include "methods/baselines/index_permutation.h"
#include "methods/baselines/multi_jittered.h"
#include "store/store.h"
#include "support/fpo_sets.h"
#include "torus/random_points.h"

namespace {

using fpo::gen::hashed_unit;
using fpo::gen::Point2;
using namespace fpo::gen::analysis;

const double kPi = std::acos(-1.0);

// The disc's chord length inside the square at x, integrated by composite
// Simpson: a numerical check independent of the closed form's pieces.
double simpson_disc_area(double cx, double cy, double r) {
  const int panels = 200000;
  const double h = 1.0 / panels;
  double sum = 0;
  for (int i = 0; i <= panels; ++i) {
    const double u = i * h - cx;
    const double s = u * u < r * r ? std::sqrt(r * r - u * u) : -1;
    const double len = s < 0 ? 0 : std::max(0.0, std::min(1.0, cy + s) - std::max(0.0, cy - s));
    sum += (i == 0 || i == panels ? 1 : i % 2 ? 4 : 2) * len;
  }
  return sum * h / 3;
}

TEST(DiscSquareArea, KnownCases) {
  EXPECT_NEAR(disc_square_area(0.5, 0.5, 0.3), kPi * 0.09, 1e-15);      // inside
  EXPECT_NEAR(disc_square_area(0.5, 0.5, 0.8), 1.0, 1e-15);             // covers the square
  EXPECT_NEAR(disc_square_area(0.5, 0.0, 0.4), kPi * 0.08, 1e-15);      // half on an edge
  EXPECT_NEAR(disc_square_area(1.0, 1.0, 0.7), kPi * 0.49 / 4, 1e-15);  // a quarter at a corner
  EXPECT_EQ(disc_square_area(3.0, 0.5, 1.0), 0.0);                      // outside
  EXPECT_EQ(disc_square_area(0.5, 0.5, 0.0), 0.0);
}

TEST(DiscSquareArea, MatchesSimpsonOnRandomDiscs) {
  for (int i = 0; i < 24; ++i) {
    const double cx = -0.5 + 2 * std::fmod(0.618034 * (i + 1), 1.0), cy = -0.5 + 2 * std::fmod(0.414214 * (i + 3), 1.0);
    const double r = 0.1 + 1.2 * std::fmod(0.732051 * (i + 2), 1.0);
    EXPECT_NEAR(disc_square_area(cx, cy, r), simpson_disc_area(cx, cy, r), 2e-7) << cx << " " << cy << " " << r;
  }
}

TEST(IndexPermutation, IsABijectionForEveryN) {
  for (std::uint32_t n = 1; n <= 70; ++n)
    for (std::uint64_t key : {0ull, 1ull, 0xdeadbeefcafeull}) {
      std::set<std::uint32_t> seen;
      for (std::uint32_t i = 0; i < n; ++i) seen.insert(permute_index(i, n, key));
      ASSERT_EQ(seen.size(), n) << "n = " << n;
      EXPECT_LT(*seen.rbegin(), n);
    }
  // Keys give different orders.
  int same = 0;
  for (std::uint32_t i = 0; i < 64; ++i) same += permute_index(i, 64, 1) == permute_index(i, 64, 2);
  EXPECT_LT(same, 16);
}

// Optimized once for the whole test program.
std::shared_ptr<const SetsBySpp> test_sets() {
  static const std::shared_ptr<const SetsBySpp> sets = [] {
    auto made = std::make_shared<SetsBySpp>();
    for (std::uint32_t n : {4u, 16u}) (*made)[n] = fpo_test::fpo_sets(n, 3);
    return made;
  }();
  return sets;
}

// n-rooks sets for the stratum-keeping randomisation: a jittered n-rooks
// pattern (the points of a random permutation, one per column and row).
std::shared_ptr<const SetsBySpp> n_rooks_sets() {
  auto sets = std::make_shared<SetsBySpp>();
  for (std::uint32_t n : {4u, 16u})
    for (std::uint32_t s = 0; s < 3; ++s) {
      fpo::gen::PointList points;
      for (std::uint32_t i = 0; i < n; ++i) {
        const std::uint32_t row = permute_index(i, n, 77 + s);
        points.push_back({(i + 0.5) / n, (row + 0.25) / n});
      }
      (*sets)[n].push_back(points);
    }
  return sets;
}

// Multi-jittered sets: the spaced construction with few sweeps.
std::shared_ptr<const SetsBySpp> mj_sets() {
  static const std::shared_ptr<const SetsBySpp> sets = [] {
    auto made = std::make_shared<SetsBySpp>();
    for (std::uint32_t n : {4u, 16u})
      for (std::uint64_t s = 0; s < 2; ++s) (*made)[n].push_back(mj_spaced_set(n, s, 2));
    return made;
  }();
  return sets;
}

// Base-2 (0,k,2)-nets: Hammersley points (i / n, bit reversal of i / n), the
// x coordinates moved inside their cells so the sets differ.
std::shared_ptr<const SetsBySpp> net_sets() {
  auto sets = std::make_shared<SetsBySpp>();
  for (const auto& [n, bits] : {std::pair<std::uint32_t, int>{4, 2}, {16, 4}})
    for (std::uint32_t s = 0; s < 2; ++s) {
      fpo::gen::PointList points;
      for (std::uint32_t i = 0; i < n; ++i) {
        std::uint32_t r = 0;
        for (int b = 0; b < bits; ++b) r |= ((i >> b) & 1u) << (bits - 1 - b);
        points.push_back({(i + 0.25 + 0.5 * s) / n, (r + 0.5) / n});
      }
      (*sets)[n].push_back(points);
    }
  return sets;
}

// The 1/n columns, 1/n rows and m x m cells (n = m^2) a pattern's points are in.
struct Occupancy {
  std::set<int> columns, rows, cells;
};
Occupancy occupancy(const std::vector<Point2>& p, int m) {
  Occupancy o;
  const int n = m * m;
  for (const Point2& q : p) {
    o.columns.insert(static_cast<int>(q.x * n));
    o.rows.insert(static_cast<int>(q.y * n));
    o.cells.insert(static_cast<int>(q.x * m) * m + static_cast<int>(q.y * m));
  }
  return o;
}

// A store holding test_sets() as fpo-global sets (seed = position), written
// once per test program and removed at exit: what the library sampler reads.
class TestStore {
 public:
  TestStore() : path_(::testing::TempDir() + "render_bench_" + std::to_string(getpid()) + ".sqlite") {
    std::remove(path_.c_str());
    fpo::gen::Store store = fpo::gen::Store::open(path_, fpo::gen::Store::Mode::CreateOrOpen);
    insert_sets(store, "fpo-global", *test_sets());
    // For the library's strata option: n-rooks sets (its default), and net sets (fpo-net).
    insert_sets(store, "fpo-nrooks", *n_rooks_sets());
    insert_sets(store, "fpo-net", *net_sets());
  }
  // Stores every set of `by_spp` as `method`, seed = its index, with its exact quality.
  static void insert_sets(fpo::gen::Store& store, const char* method, const SetsBySpp& by_spp) {
    for (const auto& [n, sets] : by_spp)
      for (std::size_t s = 0; s < sets.size(); ++s) {
        fpo::gen::SetRecord r;
        r.method = method;
        r.n = n;
        r.seed = s;
        r.params = "{}";
        r.generator_version = "test";
        r.stop_reason = "test";
        r.points = sets[s];
        std::vector<double> flat;
        for (const Point2& p : r.points) flat.insert(flat.end(), {p.x, p.y});
        EXPECT_EQ(fpo_measure(flat.data(), n, &r.quality, nullptr), FPO_OK);
        store.insert(r);
      }
  }
  ~TestStore() { std::remove(path_.c_str()); }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

const std::string& library_store() {
  static const TestStore store;
  return store.path();
}

std::vector<SamplerSpec> all_samplers(const std::shared_ptr<const SetsBySpp>& sets) {
  const SamplerSpec fpo = stored_sets_sampler("set:fpo-global", sets);
  return {random_sampler(),
          jittered_sampler(),
          owen_sobol_sampler(),
          pmj02_sampler(),
          fpo,
          with_symmetries(fpo),
          with_baker(fpo),
          stored_sets_sampler("n-rooks+strata", n_rooks_sets(), SetRandomisation::Strata),
          library_sampler("fpo-sampler", library_store(), "fpo-global"),
          latin_sampler(),
          cmj_sampler(),
          mj_spaced_sampler(2),
          stored_sets_sampler("mj+mj", mj_sets(), SetRandomisation::MultiJitter),
          stored_sets_sampler("net+owen", net_sets(), SetRandomisation::Owen),
          stored_sets_sampler("net+xor", net_sets(), SetRandomisation::DigitalShift),
          stored_sets_sampler("net+xor-wrap", net_sets(), SetRandomisation::DigitalShiftWrap)};
}

#ifdef FPO_STRATA_ALL
// The library's strata option as a row: its samples are fpo::Sampler's with
// that option, each pixel's 16 samples of a dimension are n-rooks, and
// estimates stay unbiased on every integrand.
TEST(RenderSamplers, LibraryStrataRowTakesTheLibrarysStratifiedSamples) {
  const auto row = library_sampler("fpo-sampler+strata", library_store(), "", LibraryStrata::All).make(16, 3);
  const fpo::Store store = fpo::Store::open(library_store().c_str());
  const fpo::Sampler sampler(store, fpo::SamplerOptions(16).seed(3).strata(FPO_STRATA_ALL).fail_on_missing_spp());
  for (std::uint32_t dim = 0; dim < 3; ++dim) {
    std::set<int> columns, rows;
    for (std::uint32_t i = 0; i < 16; ++i) {
      const Point2 p = row->sample(4, 9, dim, i);
      const auto q = sampler.sample_2d(4, 9, i, library_dimension(dim));
      EXPECT_EQ(p.x, static_cast<double>(q.first));
      EXPECT_EQ(p.y, static_cast<double>(q.second));
      columns.insert(static_cast<int>(p.x * 16));
      rows.insert(static_cast<int>(p.y * 16));
    }
    EXPECT_EQ(columns.size(), 16u) << dim;
    EXPECT_EQ(rows.size(), 16u) << dim;
  }
  std::vector<std::unique_ptr<RenderIntegrand>> fs;
  for (const std::string& name : render_integrand_names()) fs.push_back(make_render_integrand(name, 16, 1));
  RenderBenchOptions options;
  options.spp = {4, 16};
  const std::vector<SamplerSpec> samplers = {
      library_sampler("fpo-sampler+strata", library_store(), "", LibraryStrata::All),
      library_sampler("fpo-sampler+strata-pixel", library_store(), "fpo-nrooks", LibraryStrata::Pixel)};
  for (const RenderBenchCell& c : run_render_bench(fs, samplers, options))
    EXPECT_LE(std::fabs(c.mean_error), 3 * c.mean_error_stderr) << c.integrand << " " << c.sampler << " " << c.spp;
}
#endif

// The fpo-sampler row's samples are the library's, taken as a renderer takes
// them in pbrt-v4's flow: dimension 0 is get_pixel_2d(), dimension 1 get_2d().
TEST(RenderSamplers, LibrarySamplerRowTakesTheLibrarysSamples) {
  const auto row = library_sampler("fpo-sampler", library_store(), "fpo-global").make(16, 7);
  const fpo::Store store = fpo::Store::open(library_store().c_str());
  const fpo::Sampler sampler(
      store, fpo::SamplerOptions(16).seed(7).method("fpo-global").strata(FPO_STRATA_NONE).fail_on_missing_spp());
  fpo::PixelSampler ps(sampler);
  for (std::uint32_t i = 0; i < 16; ++i) {
    ps.start_pixel_sample(3, 5, i);
    const auto pixel = ps.get_pixel_2d();
    const auto light = ps.get_2d();
    const Point2 a = row->sample(3, 5, 0, i), b = row->sample(3, 5, 1, i);
    EXPECT_EQ(a.x, static_cast<double>(pixel.first)) << i;
    EXPECT_EQ(a.y, static_cast<double>(pixel.second)) << i;
    EXPECT_EQ(b.x, static_cast<double>(light.first)) << i;
    EXPECT_EQ(b.y, static_cast<double>(light.second)) << i;
    const auto c = sampler.sample_2d(3, 5, i, 0xffffffffu);
    EXPECT_EQ(a.x, static_cast<double>(c.first));
  }
  EXPECT_EQ(library_dimension(0), fpo::PixelSampler::kPixelDimension);
  EXPECT_EQ(library_dimension(2), 1u);
  // Another seed is another image.
  EXPECT_NE(library_sampler("fpo-sampler", library_store(), "fpo-global").make(16, 8)->sample(3, 5, 1, 0).x,
            row->sample(3, 5, 1, 0).x);
  // No stored set of n = 64, no sets of another method: refused with the library's message.
  EXPECT_THROW(library_sampler("fpo-sampler", library_store(), "fpo-global").make(64, 0), std::invalid_argument);
  EXPECT_THROW(library_sampler("fpo-sampler", library_store(), "fpo-local").make(16, 0), std::invalid_argument);
  EXPECT_THROW(library_sampler("fpo-sampler", ::testing::TempDir() + "no-such-store.sqlite", "fpo-global"),
               std::invalid_argument);
  // With missing_prefix an spp the store lacks (8) is the library's default: a prefix of n = 16.
  const auto prefix =
      library_sampler("fpo-sampler", library_store(), "fpo-global", LibraryStrata::None, true).make(8, 2);
  const fpo::Sampler prefix_sampler(
      store,
      fpo::SamplerOptions(8).seed(2).method("fpo-global").strata(FPO_STRATA_NONE).missing_spp(FPO_MISSING_SPP_PREFIX));
  EXPECT_TRUE(prefix_sampler.serves_prefix());
  for (std::uint32_t i = 0; i < 8; ++i) {
    const auto q = prefix_sampler.sample_2d(6, 1, i, 0);
    EXPECT_EQ(prefix->sample(6, 1, 1, i).x, static_cast<double>(q.first));
    EXPECT_EQ(prefix->sample(6, 1, 1, i).y, static_cast<double>(q.second));
  }
  EXPECT_THROW(library_sampler("fpo-sampler", library_store(), "fpo-global").make(8, 0), std::invalid_argument);
  if (!library_has_strata()) {
    EXPECT_THROW(library_sampler("fpo-sampler+strata", library_store(), "", LibraryStrata::All), std::invalid_argument);
  }
}

TEST(RenderSamplers, SamplesLieInTheUnitSquareAndJitteredIsStratified) {
  const auto sets = test_sets();
  for (const SamplerSpec& spec : all_samplers(sets)) {
    const auto sampler = spec.make(16, 3);
    for (std::uint32_t dim = 0; dim < 3; ++dim) {
      std::set<int> cells;
      for (std::uint32_t i = 0; i < 16; ++i) {
        const Point2 p = sampler->sample(5, 7, dim, i);
        ASSERT_TRUE(p.x >= 0 && p.x < 1 && p.y >= 0 && p.y < 1) << spec.name;
        cells.insert(static_cast<int>(p.x * 4) * 4 + static_cast<int>(p.y * 4));
      }
      if (spec.name == "jittered") {
        EXPECT_EQ(cells.size(), 16u);
      }
      if (spec.name == "cmj" || spec.name == "mj-spaced" || spec.name == "mj+mj" || spec.name == "net+owen" ||
          spec.name == "net+xor" || spec.name == "net+xor-wrap" || spec.name == "latin") {
        std::vector<Point2> pattern;
        for (std::uint32_t i = 0; i < 16; ++i) pattern.push_back(sampler->sample(5, 7, dim, i));
        const Occupancy o = occupancy(pattern, 4);
        EXPECT_EQ(o.columns.size(), 16u) << spec.name;
        EXPECT_EQ(o.rows.size(), 16u) << spec.name;
        if (spec.name != "latin") {
          EXPECT_EQ(o.cells.size(), 16u) << spec.name;  // multi-jittered
        }
        if (spec.name.rfind("net+", 0) == 0)  // and the 1/2 x 1/8 and 1/8 x 1/2 intervals of a net
          for (int a : {1, 3}) {
            std::set<int> intervals;
            for (const Point2& q : pattern)
              intervals.insert(static_cast<int>(q.x * (1 << a)) * 16 + static_cast<int>(q.y * (1 << (4 - a))));
            EXPECT_EQ(intervals.size(), 16u) << a;
          }
      }
      if (spec.name == "n-rooks+strata") {  // one sample in each 1/16 column
        std::set<int> columns;
        for (std::uint32_t i = 0; i < 16; ++i) columns.insert(static_cast<int>(sampler->sample(5, 7, dim, i).x * 16));
        EXPECT_EQ(columns.size(), 16u);
      }
    }
  }
}

TEST(RenderSamplers, FpoSamplerServesEachPixelOneShiftedSet) {
  const auto sets = test_sets();
  const auto sampler = stored_sets_sampler("set:fpo-global", sets).make(16, 0);
  // The 16 samples of a pixel are one stored set under one toroidal shift:
  // their toroidal distances are a stored set's distances.
  std::vector<Point2> s;
  for (std::uint32_t i = 0; i < 16; ++i) s.push_back(sampler->sample(2, 9, 1, i));
  const auto torus_d2 = [](const Point2& a, const Point2& b) {
    double dx = std::fabs(a.x - b.x), dy = std::fabs(a.y - b.y);
    dx = std::min(dx, 1 - dx);
    dy = std::min(dy, 1 - dy);
    return dx * dx + dy * dy;
  };
  const auto min_d2 = [&](const std::vector<Point2>& p) {
    double m = 2;
    for (std::size_t i = 0; i < p.size(); ++i)
      for (std::size_t j = i + 1; j < p.size(); ++j) m = std::min(m, torus_d2(p[i], p[j]));
    return m;
  };
  bool matched = false;
  for (const auto& set : sets->at(16)) matched |= std::fabs(min_d2(set) - min_d2(s)) < 1e-12;
  EXPECT_TRUE(matched);
}

TEST(RenderSamplers, RefuseWhatTheyCannotServe) {
  const auto sets = test_sets();
  EXPECT_THROW(jittered_sampler().make(8, 0), std::invalid_argument);
  EXPECT_THROW(stored_sets_sampler("set:fpo-global", sets).make(64, 0), std::invalid_argument);
  EXPECT_THROW(stored_sets_sampler("set:fpo-global", sets, SetRandomisation::Strata).make(16, 0),
               std::invalid_argument);
  EXPECT_THROW(stored_sets_sampler("set:fpo-global", sets, SetRandomisation::MultiJitter).make(16, 0),
               std::invalid_argument);
  EXPECT_THROW(stored_sets_sampler("n-rooks+owen", n_rooks_sets(), SetRandomisation::Owen).make(16, 0),
               std::invalid_argument);
  EXPECT_THROW(mj_spaced_sampler().make(8, 0), std::invalid_argument);
  EXPECT_THROW(stored_sets_sampler("set:fpo-global+xor", sets, SetRandomisation::DigitalShift).make(16, 0),
               std::invalid_argument);
  EXPECT_NO_THROW(stored_sets_sampler("n-rooks+xor", n_rooks_sets(), SetRandomisation::DigitalShift).make(16, 0));
  EXPECT_THROW(make_render_integrand("teapot", 8, 0), std::invalid_argument);
  EXPECT_THROW(make_render_integrand("smooth", 0, 0), std::invalid_argument);
  std::vector<std::unique_ptr<RenderIntegrand>> fs;
  fs.push_back(make_render_integrand("smooth", 4, 0));
  RenderBenchOptions options;
  options.spp = {4};
  options.seeds = 1;
  EXPECT_THROW(run_render_bench(fs, {random_sampler()}, options), std::invalid_argument);
  options.seeds = 2;
  options.spp = {8};
  EXPECT_THROW(run_render_bench(fs, {random_sampler(), jittered_sampler()}, options), std::invalid_argument);
}

// The closed form of the parallel light against tensor Gauss-Legendre
// quadrature (the integrand is smooth on every rectangle).
TEST(CornellLight, ParallelLightIntegralMatchesQuadrature) {
  const GaussLegendreRule rule = gauss_legendre(16);
  for (int i = 0; i < 20; ++i) {
    const double cx = -0.5 + 2 * hashed_unit(7, i, 0), cy = -0.5 + 2 * hashed_unit(7, i, 1);
    const double d = 0.4 + 1.6 * hashed_unit(7, i, 2);
    const double xa = hashed_unit(7, i, 3) * 0.5, xb = 0.5 + hashed_unit(7, i, 4) * 0.5;
    const double ya = hashed_unit(7, i, 5) * 0.5, yb = 0.5 + hashed_unit(7, i, 6) * 0.5;
    const auto g = [&](double x, double y) {
      const double t = 1 / (1 + ((x - cx) * (x - cx) + (y - cy) * (y - cy)) / (d * d));
      return t * t;
    };
    const double quadrature = integrate(
        rule, xa, xb, 8, [&](double x) { return integrate(rule, ya, yb, 8, [&](double y) { return g(x, y); }); });
    EXPECT_NEAR(parallel_light_integral(cx, cy, d, xa, xb, ya, yb), quadrature, 1e-12) << i;
  }
  // The whole plane under a light at height d: pi d^2.
  EXPECT_NEAR(parallel_light_integral(0, 0, 0.5, -1e7, 1e7, -1e7, 1e7), kPi * 0.25, 1e-6);
}

// Every pixel's reference against brute force: 8 independent means of f
// through value() over a 4D jittered grid (16^4 cells, one random point
// each); their mean within 5 of their standard errors.
TEST(CornellLight, ReferenceMatchesBruteForce) {
  const auto f = make_render_integrand("cornell-light", 4, 3);
  const int k = 16, replicates = 8;
  for (std::size_t pixel = 0; pixel < f->pixels(); ++pixel) {
    std::vector<double> means;
    Point2 s[2];
    for (int r = 0; r < replicates; ++r) {
      double sum = 0;
      const std::uint64_t seed = pixel * replicates + r;
      for (int a = 0; a < k * k; ++a)
        for (int b = 0; b < k * k; ++b) {
          const std::uint64_t index = static_cast<std::uint64_t>(a) * k * k + b;
          s[0] = {(a % k + hashed_unit(seed, index, 0)) / k, (a / k + hashed_unit(seed, index, 1)) / k};
          s[1] = {(b % k + hashed_unit(seed, index, 2)) / k, (b / k + hashed_unit(seed, index, 3)) / k};
          sum += f->value(pixel, s);
        }
      means.push_back(sum / (k * k * k * k));
    }
    double mean = 0, var = 0;
    for (const double m : means) mean += m / replicates;
    for (const double m : means) var += (m - mean) * (m - mean) / (replicates - 1);
    const double se = std::sqrt(var / replicates);
    EXPECT_NEAR(mean, f->reference(pixel), 5 * se + 1e-12) << "pixel " << pixel;
    EXPECT_LT(se, 1e-3) << "pixel " << pixel;
  }
}

// Kensler's correlation: the fine x offset of a sample depends only on its
// coarse row and the fine y offset only on its coarse column (one row and
// one column permutation per pixel and dimension); an spp that is not a
// square uses m x (spp / m) cells.
TEST(RenderSamplers, CmjSharesOnePermutationPerAxis) {
  const auto sampler = cmj_sampler().make(16, 2);
  for (std::uint32_t dim = 0; dim < 2; ++dim) {
    std::map<int, std::set<int>> x_offsets_of_row, y_offsets_of_column;
    for (std::uint32_t i = 0; i < 16; ++i) {
      const Point2 p = sampler->sample(3, 4, dim, i);
      const int column = static_cast<int>(p.x * 4), row = static_cast<int>(p.y * 4);
      x_offsets_of_row[row].insert(static_cast<int>(p.x * 16) % 4);
      y_offsets_of_column[column].insert(static_cast<int>(p.y * 16) % 4);
    }
    for (const auto& [row, offsets] : x_offsets_of_row) EXPECT_EQ(offsets.size(), 1u) << row;
    for (const auto& [column, offsets] : y_offsets_of_column) EXPECT_EQ(offsets.size(), 1u) << column;
  }
  const auto twelve = cmj_sampler().make(12, 0);  // 3 x 4 cells, and 12-rooks
  std::set<int> cells, columns;
  for (std::uint32_t i = 0; i < 12; ++i) {
    const Point2 p = twelve->sample(1, 1, 0, i);
    cells.insert(static_cast<int>(p.x * 3) * 4 + static_cast<int>(p.y * 4));
    columns.insert(static_cast<int>(p.x * 12));
  }
  EXPECT_EQ(cells.size(), 12u);
  EXPECT_EQ(columns.size(), 12u);
}

// The spaced multi-jittered sets keep the structure and spread their points
// further apart than the arrangement they start from.
TEST(MultiJittered, SpacedSetsAreMultiJitteredAndSpacedApart) {
  // The construction's own objective: the repulsion energy over the
  // variants the +mj randomisation serves.
  const auto energy = [](const fpo::gen::PointList& p) {
    const MultiJitteredCells c = multi_jittered_cells(p);
    const multi_jittered_detail::Energy e(c.m);
    double total = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
      for (std::size_t j = i + 1; j < p.size(); ++j) total += e.pair(c, i, j);
    return total;
  };
  for (std::uint32_t n : {16u, 64u})
    for (std::uint64_t seed = 0; seed < 2; ++seed) {
      const fpo::gen::PointList set = mj_spaced_set(n, seed, n == 64 ? 2 : 12);
      EXPECT_EQ(multi_jittered_cells(set).m, square_side(n));
      EXPECT_EQ(set, mj_spaced_set(n, seed, n == 64 ? 2 : 12));  // deterministic
      EXPECT_LT(energy(set), 0.9 * energy(mj_spaced_set(n, seed, 0))) << n << " " << seed;
    }
  EXPECT_EQ(multi_jittered_cells(test_sets()->at(16)[0]).m, 0u);  // FPO sets are not multi-jittered
}

// Every (integrand, sampler, spp): the mean error over 256 pixels and 8
// images is within 3 standard errors of zero. This checks the samplers'
// uniformity, the independence of dimensions 0 and 1 (pixel-x-light's
// reference is a product) and every reference value at once.
TEST(RenderBench, EveryEstimatorIsUnbiased) {
  const auto sets = test_sets();
  std::vector<std::unique_ptr<RenderIntegrand>> fs;
  for (const std::string& name : render_integrand_names()) fs.push_back(make_render_integrand(name, 16, 1));
  RenderBenchOptions options;
  options.spp = {4, 16};
  options.seeds = 8;
  const std::vector<SamplerSpec> samplers = all_samplers(sets);
  const std::vector<RenderBenchCell> cells = run_render_bench(fs, samplers, options);
  ASSERT_EQ(cells.size(), fs.size() * options.spp.size() * samplers.size());
  for (const RenderBenchCell& c : cells) {
    EXPECT_LE(std::fabs(c.mean_error), 3 * c.mean_error_stderr)
        << c.integrand << " " << c.sampler << " spp " << c.spp << ": mean error " << c.mean_error;
    EXPECT_GT(c.mse, 0) << c.integrand << " " << c.sampler;
    EXPECT_EQ(c.width, 16);
    if (c.sampler == "random") {
      EXPECT_EQ(c.ratio_to_random, 1.0);
    }
  }
}

// MSE falls with spp for every sampler, and stratification beats random on
// a smooth integrand: properties any correct estimator shows.
TEST(RenderBench, ErrorFallsWithSamples) {
  const auto sets = test_sets();
  std::vector<std::unique_ptr<RenderIntegrand>> fs;
  fs.push_back(make_render_integrand("smooth", 16, 0));
  RenderBenchOptions options;
  options.spp = {4, 16};
  options.seeds = 4;
  const std::vector<RenderBenchCell> cells = run_render_bench(fs, all_samplers(sets), options);
  const std::size_t per_spp = cells.size() / 2;
  for (std::size_t i = 0; i < per_spp; ++i) {
    EXPECT_LT(cells[per_spp + i].mse, cells[i].mse / 2) << cells[i].sampler;
    if (cells[i].sampler != "random") {
      EXPECT_LT(cells[per_spp + i].ratio_to_random, 0.5) << cells[i].sampler;
    }
  }
}

}  // namespace
