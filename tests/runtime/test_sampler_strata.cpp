// SPDX-License-Identifier: MIT
// The sampler with strata (fpo_sampler_options.strata, fpo/sample.h "2D with
// strata"): a pixel's samples of one dimension are exactly n-rooks, the
// estimates unbiased and the dimensions independent, the header over an
// exported table gives the library's bits, the stratum-keeping shift is the
// toroidal one but for the wrapped points, and the errors (missing spp, sets
// that are not n-rooks, k >= 2, bad tables).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "fpo/fpo.h"
#include "fpo/fpo.hpp"
#include "fpo/sample.h"
#include "support/runtime_store_builder.h"
#include "support/sample_table_builder.h"
#include "support/test_helpers.h"

// sample_c99.c: the header compiled as C99.
extern "C" void fpo_test_sample_2d_c99(const float* table, uint32_t e, uint32_t px, uint32_t py, uint32_t index,
                                       uint32_t dim, uint32_t seed, float* out);

namespace {

using fpo_test::Stats;

// n-rooks points: x = (i + a_i) / n, y = (p(i) + b_i) / n, offsets in
// [0.02, 0.98) so that float32 rounding keeps every point in its stratum.
std::vector<double> nrooks_points(uint32_t n, uint64_t seed) {
  const std::vector<uint32_t> perm = fpo_rt::permutation_for(n, seed);
  const std::vector<double> off = fpo_rt::points_for(n, seed + 99);
  std::vector<double> pts(2 * size_t{n});
  for (uint32_t i = 0; i < n; ++i) {
    pts[2 * i] = (i + 0.02 + 0.96 * off[2 * i]) / n;
    pts[2 * i + 1] = (perm[i] + 0.02 + 0.96 * off[2 * i + 1]) / n;
  }
  return pts;
}

// n-rooks points a double's rounding below the top of their strata (as
// fpo-nrooks stores some): float32 rounding alone would move them up.
std::vector<double> top_edge_points(uint32_t n, uint64_t seed) {
  const std::vector<uint32_t> perm = fpo_rt::permutation_for(n, seed);
  std::vector<double> pts(2 * size_t{n});
  for (uint32_t i = 0; i < n; ++i) {
    pts[2 * i] = std::nextafter(static_cast<double>(i + 1) / n, 0.0);
    pts[2 * i + 1] = std::nextafter(static_cast<double>(perm[i] + 1) / n, 0.0);
    if (std::floor(pts[2 * i] * n) != i) pts[2 * i] = std::nextafter(pts[2 * i], 0.0);
    if (std::floor(pts[2 * i + 1] * n) != perm[i]) pts[2 * i + 1] = std::nextafter(pts[2 * i + 1], 0.0);
  }
  return pts;
}

// The exact (real-arithmetic) stratum of z: z n is exact in double.
uint32_t stratum(float z, uint32_t n) { return static_cast<uint32_t>(std::floor(static_cast<double>(z) * n)); }

// fpo-nrooks sets of n = 2, 3, 5, 16, 24, 64, 100 (3 seeds each; none of
// 32..99), of n = 8 and 12 on the top edges of their strata (2 seeds), and
// plain FPO sets (not n-rooks) of n = 16.
class StrataTest : public testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fpo_test::TempDir;
    fpo_rt::StoreBuilder b(dir_->file("s.fpo"));
    b.exec("BEGIN");
    for (uint32_t n : {2u, 3u, 5u, 16u, 24u, 64u, 100u})
      for (int64_t seed = 0; seed < 3; ++seed) b.add_points(nrooks_points(n, 10 + seed), seed, "fpo-nrooks");
    for (uint32_t n : {8u, 12u})
      for (int64_t seed = 0; seed < 2; ++seed) b.add_points(top_edge_points(n, 20 + seed), seed, "fpo-nrooks");
    for (int64_t seed = 0; seed < 2; ++seed) b.add_set(fpo_rt::SetRow{"fpo-global", 16, seed});
    b.exec("COMMIT");
  }
  static void TearDownTestSuite() { delete dir_; }
  void SetUp() override { store_ = fpo::Store::open(dir_->file("s.fpo")); }

  static fpo_sampler_options options(uint32_t spp, int strata, uint32_t seed = 5) {
    fpo_sampler_options o;
    fpo_sampler_options_init(&o, spp);
    o.strata = strata;
    o.seed = seed;
    o.method = "fpo-nrooks";  // the additive shift (fpo-net would take the XOR shift)
    return o;
  }
  int create(const fpo_sampler_options& o, fpo_sampler** s) { return fpo_sampler_create(store_.handle(), &o, s); }

  static fpo_test::TempDir* dir_;
  fpo::Store store_;
};
fpo_test::TempDir* StrataTest::dir_ = nullptr;

constexpr uint32_t kPixelDim = FPO_SAMPLE_PIXEL_DIM;
constexpr const char* kNRooks = "fpo-nrooks";

// Every pixel of a 32 x 32 block: the spp samples of each stratified
// dimension hold every column and every row once, exactly.
TEST_F(StrataTest, APixelsSamplesOfADimensionAreExactlyNRooks) {
  for (int mode : {FPO_STRATA_PIXEL, FPO_STRATA_ALL})
    for (uint32_t spp : {2u, 3u, 5u, 8u, 12u, 16u, 24u, 64u}) {
      fpo_sampler* s = nullptr;
      ASSERT_EQ(create(options(spp, mode), &s), FPO_OK) << fpo_store_errmsg(store_.handle());
      fpo_sampler_info info{};
      ASSERT_EQ(fpo_sampler_get_info(s, &info), FPO_OK);
      EXPECT_EQ(info.n, spp);
      EXPECT_EQ(info.sets, spp == 8 || spp == 12 ? 2u : 3u);
      EXPECT_EQ(info.flags, mode == FPO_STRATA_ALL ? FPO_SAMPLE_FLAG_STRATA_ALL : FPO_SAMPLE_FLAG_STRATA_PIXEL);
      std::vector<uint32_t> dims = {kPixelDim};
      if (mode == FPO_STRATA_ALL) dims.insert(dims.end(), {0u, 1u, 2u, 7u});
      std::vector<int> cols(spp), rows(spp);
      for (uint32_t py = 0; py < 32; ++py)
        for (uint32_t px = 0; px < 32; ++px)
          for (uint32_t dim : dims) {
            std::fill(cols.begin(), cols.end(), 0);
            std::fill(rows.begin(), rows.end(), 0);
            for (uint32_t i = 0; i < spp; ++i) {
              float xy[2];
              ASSERT_EQ(fpo_sampler_sample_2d(s, px, py, i, dim, xy), FPO_OK);
              ASSERT_TRUE(xy[0] >= 0.0f && xy[0] < 1.0f && xy[1] >= 0.0f && xy[1] < 1.0f);
              ++cols[stratum(xy[0], spp)];
              ++rows[stratum(xy[1], spp)];
            }
            for (uint32_t k = 0; k < spp; ++k) {
              ASSERT_EQ(cols[k], 1) << "spp " << spp << " pixel " << px << "," << py << " dim " << dim;
              ASSERT_EQ(rows[k], 1) << "spp " << spp << " pixel " << px << "," << py << " dim " << dim;
            }
          }
      fpo_sampler_destroy(s);
    }
}

// The stratum-keeping shift is the toroidal shift of the same point except
// that a point which would carry into the next stratum wraps inside its
// own: the difference is 0 or exactly one stratum, up to float rounding.
// With FPO_STRATA_PIXEL the other dimensions are the toroidal samples.
TEST_F(StrataTest, TheShiftIsToroidalButForTheWrappedPoints) {
  for (uint32_t spp : {3u, 16u, 64u}) {
    fpo_sampler *all = nullptr, *pixel = nullptr, *none = nullptr;
    fpo_sampler_options o = options(spp, FPO_STRATA_ALL);
    ASSERT_EQ(create(o, &all), FPO_OK);
    o.strata = FPO_STRATA_PIXEL;
    ASSERT_EQ(create(o, &pixel), FPO_OK);
    o.strata = FPO_STRATA_NONE;
    o.method = "fpo-nrooks";
    ASSERT_EQ(create(o, &none), FPO_OK);
    size_t wrapped = 0, total = 0;
    for (uint32_t px = 0; px < 40; ++px)
      for (uint32_t dim : {0u, 3u, kPixelDim})
        for (uint32_t i = 0; i < spp; ++i) {
          float a[2], p[2], t[2];
          ASSERT_EQ(fpo_sampler_sample_2d(all, px, 1, i, dim, a), FPO_OK);
          ASSERT_EQ(fpo_sampler_sample_2d(pixel, px, 1, i, dim, p), FPO_OK);
          ASSERT_EQ(fpo_sampler_sample_2d(none, px, 1, i, dim, t), FPO_OK);
          if (dim == kPixelDim)
            ASSERT_EQ(std::memcmp(a, p, sizeof a), 0);
          else
            ASSERT_EQ(std::memcmp(p, t, sizeof p), 0) << "pixel mode, dim " << dim;
          for (int c = 0; c < 2; ++c) {
            double d = static_cast<double>(a[c]) - t[c];
            d -= std::floor(d + 0.5);  // the toroidal difference in [-1/2, 1/2)
            const bool same = std::fabs(d) < 1e-5, one_back = std::fabs(d + 1.0 / spp) < 1e-5;
            ASSERT_TRUE(same || one_back) << "spp " << spp << " difference " << d;
            wrapped += one_back && !same;
            ++total;
          }
        }
    // A wrap happens when the in-stratum offset and the shift's fraction
    // add up to 1 or more: about half the time for uniform offsets.
    EXPECT_GT(wrapped, total / 4) << "spp " << spp;
    EXPECT_LT(wrapped, 3 * total / 4) << "spp " << spp;
    fpo_sampler_destroy(all);
    fpo_sampler_destroy(pixel);
    fpo_sampler_destroy(none);
  }
}

// Known integrals over many pixels, within 3 standard errors, in every
// dimension (the pixel one included) and for products across dimensions,
// through the pbrt-style flow.
TEST_F(StrataTest, EstimatesAreUnbiasedAndDimensionsIndependent) {
  const uint32_t spp = 16, dims = 3, side = 96;
  const fpo::Sampler sampler(store_, fpo::SamplerOptions(spp).seed(21).strata(FPO_STRATA_ALL).method(kNRooks));
  fpo::PixelSampler ps(sampler);
  const double pi = 3.14159265358979323846;
  auto f0 = [](double x, double) { return x; };
  auto f1 = [](double x, double y) { return x * x * y; };                       // 1/6
  auto f2 = [pi](double x, double y) { return std::sin(pi * x) * (y < 0.3); };  // 0.6/pi
  constexpr uint32_t D = dims + 1;                                              // [dims] is the pixel
  Stats single[D][3], cross[D][D], mixed[D];
  for (uint32_t py = 0; py < side; ++py)
    for (uint32_t px = 0; px < side; ++px) {
      double est[D][3] = {}, prod[D][D] = {}, m1d[D] = {};
      for (uint32_t i = 0; i < spp; ++i) {
        float s[D][2], s1[D];
        ps.start_pixel_sample(px, py, i);
        for (uint32_t d = 0; d <= dims; ++d) {
          const auto xy = d == dims ? ps.get_pixel_2d() : ps.get_2d();
          s[d][0] = xy.first;
          s[d][1] = xy.second;
        }
        for (uint32_t d = 0; d <= dims; ++d) s1[d] = ps.get_1d();
        for (uint32_t d = 0; d <= dims; ++d) {
          est[d][0] += f0(s[d][0], s[d][1]);
          est[d][1] += f1(s[d][0], s[d][1]);
          est[d][2] += f2(s[d][0], s[d][1]);
          m1d[d] += (s1[d] - 0.5) * (s[d][1] - 0.5);
        }
        for (uint32_t a = 0; a <= dims; ++a)
          for (uint32_t b = a + 1; b <= dims; ++b)
            prod[a][b] += (s[a][0] - 0.5) * (s[b][0] - 0.5) + (s[a][1] - 0.5) * (s[b][0] - 0.5);
      }
      for (uint32_t d = 0; d <= dims; ++d) {
        for (int f = 0; f < 3; ++f) single[d][f].add(est[d][f] / spp);
        mixed[d].add(m1d[d] / spp);
        for (uint32_t b = d + 1; b <= dims; ++b) cross[d][b].add(prod[d][b] / spp);
      }
    }
  const double exact[3] = {0.5, 1.0 / 6.0, 0.6 / pi};
  for (uint32_t d = 0; d <= dims; ++d) {
    for (int f = 0; f < 3; ++f)
      EXPECT_LT(std::fabs(single[d][f].mean() - exact[f]), 3 * single[d][f].standard_error())
          << "dim " << d << " integrand " << f << " mean " << single[d][f].mean();
    EXPECT_LT(std::fabs(mixed[d].mean()), 3 * mixed[d].standard_error()) << "1D x 2D, dim " << d;
    for (uint32_t b = d + 1; b <= dims; ++b)
      EXPECT_LT(std::fabs(cross[d][b].mean()), 3 * cross[d][b].standard_error())
          << "dims " << d << " x " << b << " mean " << cross[d][b].mean();
  }
}

// fpo/sample.h over the sampler's table (compiled as C++ and as C99) and
// over one exported table gives the library's bits; PixelSampler's
// get_pixel_2d is the pixel dimension.
TEST_F(StrataTest, HeaderAndLibraryAgreeBitForBit) {
  const std::vector<uint32_t> list = {2, 3, 5, 16, 24, 64};
  for (int mode : {FPO_STRATA_PIXEL, FPO_STRATA_ALL}) {
    fpo_sampler_options o = options(1, mode);
    size_t words = 0;
    ASSERT_EQ(fpo_store_sample_table(store_.handle(), &o, list.data(), list.size(), nullptr, 0, &words),
              FPO_BUFFER_TOO_SMALL);
    std::vector<float> exported(words);
    ASSERT_EQ(fpo_store_sample_table(store_.handle(), &o, list.data(), list.size(), exported.data(), words, &words),
              FPO_OK)
        << fpo_store_errmsg(store_.handle());
    ASSERT_EQ(fpo_sample_table_check(exported.data(), exported.size()), 0);
    EXPECT_EQ(exported[0], 2.0f);  // strata tables are version 2
    for (uint32_t spp : list) {
      const fpo::Sampler sampler(store_, fpo::SamplerOptions(spp).seed(9).strata(mode).method(kNRooks));
      fpo::PixelSampler ps(sampler);
      const auto own = sampler.table();
      ASSERT_EQ(fpo_sample_table_check(own.first, own.second), 0);
      const int32_t e = fpo_sample_find(exported.data(), spp);
      ASSERT_GE(e, 0);
      for (uint32_t py = 0; py < 24; ++py)
        for (uint32_t px = 0; px < 24; ++px)
          for (uint32_t i = 0; i < spp; ++i) {
            ps.start_pixel_sample(px, py, i);
            const auto pix = ps.get_pixel_2d();
            for (uint32_t dim : {kPixelDim, 0u, 1u, 2u, 3u}) {
              float lib[2], mine[2], ext[2];
              ASSERT_EQ(fpo_sampler_sample_2d(sampler.handle(), px, py, i, dim, lib), FPO_OK);
              fpo_sample_2d(own.first, 0, px, py, i, dim, 9, mine);
              fpo_sample_2d(exported.data(), static_cast<uint32_t>(e), px, py, i, dim, 9, ext);
              ASSERT_EQ(std::memcmp(lib, mine, sizeof lib), 0) << "spp " << spp << " dim " << dim;
              fpo_test_sample_2d_c99(own.first, 0, px, py, i, dim, 9, mine);
              ASSERT_EQ(std::memcmp(lib, mine, sizeof lib), 0) << "C99, spp " << spp << " dim " << dim;
              ASSERT_EQ(std::memcmp(lib, ext, sizeof lib), 0) << "spp " << spp << " dim " << dim;
              if (dim == kPixelDim) {
                ASSERT_EQ(lib[0], pix.first);
                ASSERT_EQ(lib[1], pix.second);
              } else {
                const auto xy = ps.get_2d();
                ASSERT_EQ(lib[0], xy.first);
                ASSERT_EQ(lib[1], xy.second);
              }
            }
          }
    }
  }
}

// Strata need n-rooks sets of exactly spp points.
TEST_F(StrataTest, FailsClearlyWithoutNRooksSetsOfSpp) {
  fpo_sampler* s = nullptr;
  // A prefix of a larger n-rooks set is not n-rooks: no prefix, whatever
  // missing_spp says.
  for (int missing : {FPO_MISSING_SPP_PREFIX, FPO_MISSING_SPP_FAIL}) {
    fpo_sampler_options o = options(32, FPO_STRATA_PIXEL);
    o.missing_spp = missing;
    EXPECT_EQ(create(o, &s), FPO_NOT_FOUND);
    EXPECT_EQ(s, nullptr);
    const std::string msg = fpo_store_errmsg(store_.handle());
    EXPECT_NE(msg.find("32 points"), std::string::npos) << msg;
    EXPECT_NE(msg.find("fpo-nrooks"), std::string::npos) << msg;
    if (missing == FPO_MISSING_SPP_PREFIX) {
      EXPECT_NE(msg.find("prefix"), std::string::npos) << msg;
    }
  }
  // Without strata the same spp is served as a prefix of n = 64.
  fpo_sampler_options plain = options(32, FPO_STRATA_NONE);
  plain.method = "fpo-nrooks";
  ASSERT_EQ(create(plain, &s), FPO_OK);
  fpo_sampler_destroy(s);
  // Sets that are not n-rooks.
  fpo_sampler_options o = options(16, FPO_STRATA_ALL);
  o.method = "fpo-global";
  EXPECT_EQ(create(o, &s), FPO_NOT_FOUND);
  EXPECT_NE(std::string(fpo_store_errmsg(store_.handle())).find("not n-rooks"), std::string::npos)
      << fpo_store_errmsg(store_.handle());
  // No n-rooks sets this large at all.
  EXPECT_EQ(create(options(200, FPO_STRATA_ALL), &s), FPO_NOT_FOUND);
  // Subsets, unknown modes.
  o = options(16, FPO_STRATA_PIXEL);
  o.subset_count = 2;
  EXPECT_EQ(create(o, &s), FPO_INVALID_ARGUMENT);
  EXPECT_EQ(create(options(16, 3), &s), FPO_INVALID_ARGUMENT);
  EXPECT_EQ(create(options(16, -1), &s), FPO_INVALID_ARGUMENT);
  EXPECT_EQ(s, nullptr);
  EXPECT_THROW(
      fpo::Sampler(store_, fpo::SamplerOptions(32).strata(FPO_STRATA_ALL).method(kNRooks).fail_on_missing_spp()),
      fpo::Error);
  EXPECT_THROW(fpo::Sampler(store_, fpo::SamplerOptions(32).missing_spp(FPO_MISSING_SPP_PREFIX)), fpo::Error);
}

// Rounded up (the default), a missing spp takes the next stored n-rooks
// sets whole: spp becomes their n, and the samples keep their strata.
TEST_F(StrataTest, RoundUpServesTheNextNRooksSetsWhole) {
  const fpo::Sampler sampler(store_, fpo::SamplerOptions(32).method(kNRooks));
  const fpo_sampler_info info = sampler.info();
  EXPECT_EQ(info.spp, 64u);
  EXPECT_EQ(info.requested_spp, 32u);
  EXPECT_EQ(info.n, 64u);
  EXPECT_TRUE(sampler.rounded_up());
  EXPECT_EQ(info.flags & FPO_SAMPLE_FLAG_PREFIX, 0u);
  EXPECT_NE(info.flags & FPO_SAMPLE_FLAG_STRATA_ALL, 0u);
  for (uint32_t dim : {0u, 5u}) {
    std::vector<int> cols(64), rows(64);
    for (uint32_t i = 0; i < 64; ++i) {
      const auto s = sampler.sample_2d(3, 4, i, dim);
      ++cols[stratum(s.first, 64)], ++rows[stratum(s.second, 64)];
    }
    EXPECT_EQ(std::count(cols.begin(), cols.end(), 1), 64);
    EXPECT_EQ(std::count(rows.begin(), rows.end(), 1), 64);
  }
  // No n-rooks sets this large at all: the message says what to generate.
  fpo_sampler* s = nullptr;
  fpo_sampler_options o = options(200, FPO_STRATA_ALL);
  o.missing_spp = FPO_MISSING_SPP_ROUND_UP;
  EXPECT_EQ(create(o, &s), FPO_NOT_FOUND);
  const std::string msg = fpo_store_errmsg(store_.handle());
  EXPECT_NE(msg.find("fpo generate"), std::string::npos) << msg;
  EXPECT_NE(msg.find("--method fpo-nrooks --n 200"), std::string::npos) << msg;
}

// The table check knows strata entries: version 2, bounds exact.
TEST_F(StrataTest, TheTableCheckValidatesStrataEntries) {
  const fpo::Sampler sampler(store_, fpo::SamplerOptions(24).strata(FPO_STRATA_ALL));
  const auto t = sampler.table();
  const std::vector<float> good(t.first, t.first + t.second);
  ASSERT_EQ(fpo_sample_table_check(good.data(), good.size()), 0);
  const fpo_sample_entry e = fpo_sample_entry_at(good.data(), 0);
  EXPECT_EQ(e.bounds + 2 * 24, good.size());
  for (uint32_t k = 0; k < 24; ++k) {  // lo[k] is the first float of stratum k, hi[k] the last
    const float lo = good[e.bounds + 2 * k], hi = good[e.bounds + 2 * k + 1];
    EXPECT_EQ(stratum(lo, 24), k);
    EXPECT_EQ(stratum(hi, 24), k);
    if (k > 0) {
      EXPECT_EQ(stratum(std::nextafter(lo, 0.0f), 24), k - 1);
    }
    EXPECT_EQ(stratum(std::nextafter(hi, 1.0f), 24), k + 1);
  }
  std::vector<float> bad = good;
  bad[0] = 1.0f;  // a version-1 reader would serve toroidal samples
  EXPECT_EQ(fpo_sample_table_check(bad.data(), bad.size()), 2);
  bad = good;
  bad[e.bounds + 7] = std::nextafter(bad[e.bounds + 7], 0.0f);  // hi[3] one float short
  EXPECT_EQ(fpo_sample_table_check(bad.data(), bad.size()), 10);
  bad = good;
  bad[e.bounds + 8] = std::nextafter(bad[e.bounds + 8], 0.0f);  // lo[4] in stratum 3
  EXPECT_EQ(fpo_sample_table_check(bad.data(), bad.size()), 10);
  bad = good;
  bad[FPO_SAMPLE_HEADER_WORDS + 5] = static_cast<float>(FPO_SAMPLE_FLAG_STRATA);  // both flags
  EXPECT_EQ(fpo_sample_table_check(bad.data(), bad.size()), 10);
  bad = good;
  bad.resize(bad.size() - 2);  // the bounds do not fit
  bad[1] = static_cast<float>(bad.size());
  EXPECT_EQ(fpo_sample_table_check(bad.data(), bad.size()), 10);
}

}  // namespace
