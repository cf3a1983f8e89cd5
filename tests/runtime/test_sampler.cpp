// SPDX-License-Identifier: MIT
// The library sampler (fpo_sampler, fpo::Sampler, fpo::PixelSampler): the
// same bits as fpo/sample.h over its table, the missing spp rule, every spp,
// determinism, thread safety, bad arguments, and unbiased estimates through
// the pbrt-style flow.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "fpo/fpo.h"
#include "fpo/fpo.hpp"
#include "fpo/sample.h"
#include "support/runtime_store_builder.h"
#include "support/sample_table_builder.h"
#include "support/test_helpers.h"

namespace {

using fpo_test::Stats;

// These tests serve plain FPO sets (strata none) and cover the prefix rule
// for a missing spp: the options that were the defaults before n-rooks sets
// with strata and round-up became them (test_default_store.cpp tests those).
void old_defaults(fpo_sampler_options& o) {
  o.strata = FPO_STRATA_NONE;
  o.missing_spp = FPO_MISSING_SPP_PREFIX;
}
fpo::SamplerOptions plain(uint32_t spp) {
  return fpo::SamplerOptions(spp).strata(FPO_STRATA_NONE).missing_spp(FPO_MISSING_SPP_PREFIX);
}

// Sets of n = 4, 8, 16, 24, 32, 64, 100 (3 seeds); n = 32 split into 2 and
// n = 64 into 2 and 4 for every seed; n = 48 stored but never split.
class SamplerTest : public testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fpo_test::TempDir;
    fpo_rt::StoreBuilder b(dir_->file("s.fpo"));
    b.exec("BEGIN");
    for (uint32_t n : {4u, 8u, 16u, 24u, 32u, 48u, 64u, 100u})
      for (int64_t seed = 0; seed < 3; ++seed) {
        const int64_t id = b.add_set(fpo_rt::SetRow{"fpo-global", n, 10 + seed});
        if (n == 32 || n == 64) b.add_partition(id, 2, "refined", 0.6, fpo_rt::permutation_for(n, 1 + seed));
        if (n == 64) b.add_partition(id, 4, "greedy", 0.5, fpo_rt::permutation_for(n, 5 + seed));
      }
    b.add_set(fpo_rt::SetRow{"lloyd", 12, 0});  // not an FPO method: never served by default
    b.exec("COMMIT");
  }
  static void TearDownTestSuite() { delete dir_; }
  void SetUp() override { store_ = fpo::Store::open(dir_->file("s.fpo")); }

  fpo_sampler* make(uint32_t spp, uint32_t k = 1, int missing = FPO_MISSING_SPP_PREFIX, uint32_t seed = 3) {
    fpo_sampler_options o;
    fpo_sampler_options_init(&o, spp);
    old_defaults(o);
    o.subset_count = k;
    o.missing_spp = missing;
    o.seed = seed;
    fpo_sampler* s = nullptr;
    const int rc = fpo_sampler_create(store_.handle(), &o, &s);
    EXPECT_EQ(rc, FPO_OK) << "spp " << spp << " k " << k << ": " << fpo_store_errmsg(store_.handle());
    return s;
  }
  int create_rc(uint32_t spp, uint32_t k, int missing) {
    fpo_sampler_options o;
    fpo_sampler_options_init(&o, spp);
    old_defaults(o);
    o.subset_count = k;
    o.missing_spp = missing;
    fpo_sampler* s = nullptr;
    const int rc = fpo_sampler_create(store_.handle(), &o, &s);
    EXPECT_EQ(rc == FPO_OK, s != nullptr);
    fpo_sampler_destroy(s);
    return rc;
  }
  static fpo_sampler_info info(const fpo_sampler* s) {
    fpo_sampler_info i{};
    EXPECT_EQ(fpo_sampler_get_info(s, &i), FPO_OK);
    return i;
  }

  static fpo_test::TempDir* dir_;
  fpo::Store store_;
};
fpo_test::TempDir* SamplerTest::dir_ = nullptr;

// The header over the sampler's own table, and over one table exported for
// spp 1 .. 64 at once, gives the library's bits: every pixel of a 64 x 64
// block, 4 dimensions, every sample index, every spp from 1 to 64.
TEST_F(SamplerTest, HeaderAndLibraryAgreeBitForBit) {
  std::vector<uint32_t> all;
  for (uint32_t spp = 1; spp <= 64; ++spp) all.push_back(spp);
  fpo_sampler_options o;
  fpo_sampler_options_init(&o, 1);
  old_defaults(o);
  size_t words = 0;
  ASSERT_EQ(fpo_store_sample_table(store_.handle(), &o, all.data(), all.size(), nullptr, 0, &words),
            FPO_BUFFER_TOO_SMALL);
  std::vector<float> exported(words);
  ASSERT_EQ(
      fpo_store_sample_table(store_.handle(), &o, all.data(), all.size(), exported.data(), exported.size(), &words),
      FPO_OK);
  ASSERT_EQ(fpo_sample_table_check(exported.data(), exported.size()), 0);
  const uint32_t seed = 3;
  for (uint32_t spp = 1; spp <= 64; ++spp) {
    fpo_sampler* s = make(spp, 1, FPO_MISSING_SPP_PREFIX, seed);
    ASSERT_NE(s, nullptr);
    const float* own = nullptr;
    size_t own_words = 0;
    ASSERT_EQ(fpo_sampler_table(s, &own, &own_words), FPO_OK);
    ASSERT_EQ(fpo_sample_table_check(own, own_words), 0);
    const int32_t e = fpo_sample_find(exported.data(), spp);
    ASSERT_GE(e, 0);
    for (uint32_t py = 0; py < 64; ++py)
      for (uint32_t px = 0; px < 64; ++px)
        for (uint32_t dim = 0; dim < 4; ++dim)
          for (uint32_t i = 0; i < spp; ++i) {
            float lib[2], mine[2], ext[2], lib1 = 0;
            ASSERT_EQ(fpo_sampler_sample_2d(s, px, py, i, dim, lib), FPO_OK);
            fpo_sample_2d(own, 0, px, py, i, dim, seed, mine);
            fpo_sample_2d(exported.data(), static_cast<uint32_t>(e), px, py, i, dim, seed, ext);
            ASSERT_EQ(std::memcmp(lib, mine, sizeof lib), 0) << "spp " << spp;
            ASSERT_EQ(std::memcmp(lib, ext, sizeof lib), 0) << "spp " << spp;
            ASSERT_EQ(fpo_sampler_sample_1d(s, px, py, i, dim, &lib1), FPO_OK);
            ASSERT_EQ(lib1, fpo_sample_1d(exported.data(), static_cast<uint32_t>(e), px, py, i, dim, seed));
          }
    fpo_sampler_destroy(s);
  }
}

TEST_F(SamplerTest, ServesStoredSetsAndPrefixesForMissingSpp) {
  struct Case {
    uint32_t spp, k, n, sets, flags;
  } cases[] = {
      {4, 1, 4, 3, 0},
      {24, 1, 24, 3, 0},
      {100, 1, 100, 3, 0},
      {1, 1, 1, 1, 0},  // one point serves spp 1, whatever the store holds
      {5, 1, 8, 3, FPO_SAMPLE_FLAG_PREFIX},
      {65, 1, 100, 3, FPO_SAMPLE_FLAG_PREFIX},
      {16, 2, 16, 6, FPO_SAMPLE_FLAG_SUBSETS},
      {32, 2, 32, 6, FPO_SAMPLE_FLAG_SUBSETS},
      {16, 4, 16, 12, FPO_SAMPLE_FLAG_SUBSETS},
      {9, 2, 16, 6, FPO_SAMPLE_FLAG_SUBSETS | FPO_SAMPLE_FLAG_PREFIX},
      {1, 4, 16, 12, FPO_SAMPLE_FLAG_SUBSETS | FPO_SAMPLE_FLAG_PREFIX},
  };
  for (const Case& c : cases) {
    fpo_sampler* s = make(c.spp, c.k);
    ASSERT_NE(s, nullptr);
    const fpo_sampler_info i = info(s);
    EXPECT_EQ(i.spp, c.spp);
    EXPECT_EQ(i.n, c.n) << "spp " << c.spp << " k " << c.k;
    EXPECT_EQ(i.subset_count, c.k);
    EXPECT_EQ(i.sets, c.sets) << "spp " << c.spp << " k " << c.k;
    EXPECT_EQ(i.flags, c.flags) << "spp " << c.spp << " k " << c.k;
    // The table holds exactly the stored points (float32), set after set,
    // subset order for k >= 2.
    const float* t = nullptr;
    size_t w = 0;
    ASSERT_EQ(fpo_sampler_table(s, &t, &w), FPO_OK);
    const fpo_sample_entry e = fpo_sample_entry_at(t, 0);
    for (uint32_t seed_index = 0; seed_index < 3 && c.n > 1; ++seed_index) {
      const fpo::PointSet set = store_.lookup(fpo::Query(c.n * c.k).subset_count(c.k).seed_index(seed_index));
      const float* first = t + e.offset + 2 * size_t{seed_index} * c.k * c.n;
      EXPECT_EQ(std::memcmp(first, set.data_f32(), 2 * set.size() * sizeof(float)), 0);
    }
    fpo_sampler_destroy(s);
  }
}

TEST_F(SamplerTest, MissingSppFailsWhenAskedOrWhenNothingIsLarger) {
  EXPECT_EQ(create_rc(101, 1, FPO_MISSING_SPP_PREFIX), FPO_NOT_FOUND);
  EXPECT_NE(std::string(fpo_store_errmsg(store_.handle())).find("none larger"), std::string::npos);
  EXPECT_EQ(create_rc(5, 1, FPO_MISSING_SPP_FAIL), FPO_NOT_FOUND);
  EXPECT_NE(std::string(fpo_store_errmsg(store_.handle())).find("n = 8"), std::string::npos)
      << fpo_store_errmsg(store_.handle());
  EXPECT_EQ(create_rc(24, 2, FPO_MISSING_SPP_FAIL), FPO_PARTITION_NOT_FOUND);  // n = 48 unsplit
  EXPECT_EQ(create_rc(24, 2, FPO_MISSING_SPP_PREFIX), FPO_OK);                 // 32 of 64 / 2
  EXPECT_EQ(create_rc(17, 4, FPO_MISSING_SPP_PREFIX), FPO_NOT_FOUND);
  EXPECT_EQ(create_rc(4, 3, FPO_MISSING_SPP_PREFIX), FPO_NOT_FOUND);
  // A method without the sizes: "lloyd" has only n = 12.
  fpo_sampler_options o;
  fpo_sampler_options_init(&o, 12);
  old_defaults(o);
  o.method = "lloyd";
  fpo_sampler* s = nullptr;
  ASSERT_EQ(fpo_sampler_create(store_.handle(), &o, &s), FPO_OK);
  EXPECT_EQ(info(s).flags, 0u);
  fpo_sampler_destroy(s);
  o.spp = 13;
  EXPECT_EQ(fpo_sampler_create(store_.handle(), &o, &s), FPO_NOT_FOUND);
  EXPECT_EQ(s, nullptr);
}

TEST_F(SamplerTest, SeedsOptionCapsTheSets) {
  fpo_sampler_options o;
  fpo_sampler_options_init(&o, 16);
  old_defaults(o);
  o.seed_count = 2;
  o.subset_count = 4;
  fpo_sampler* s = nullptr;
  ASSERT_EQ(fpo_sampler_create(store_.handle(), &o, &s), FPO_OK);
  EXPECT_EQ(info(s).sets, 8u);
  fpo_sampler_destroy(s);
}

TEST_F(SamplerTest, DeterministicAndSeeded) {
  fpo_sampler *a = make(24), *b = make(24), *c = make(24, 1, FPO_MISSING_SPP_PREFIX, 4);
  const float *ta = nullptr, *tb = nullptr;
  size_t wa = 0, wb = 0;
  ASSERT_EQ(fpo_sampler_table(a, &ta, &wa), FPO_OK);
  ASSERT_EQ(fpo_sampler_table(b, &tb, &wb), FPO_OK);
  ASSERT_EQ(wa, wb);
  EXPECT_EQ(std::memcmp(ta, tb, wa * sizeof(float)), 0);
  int differ = 0;
  for (uint32_t i = 0; i < 24; ++i) {
    float x[2], y[2], z[2];
    fpo_sampler_sample_2d(a, 5, 6, i, 2, x);
    fpo_sampler_sample_2d(b, 5, 6, i, 2, y);
    fpo_sampler_sample_2d(c, 5, 6, i, 2, z);
    EXPECT_EQ(std::memcmp(x, y, sizeof x), 0);
    differ += std::memcmp(x, z, sizeof x) != 0;
  }
  EXPECT_EQ(differ, 24);
  fpo_sampler_destroy(a);
  fpo_sampler_destroy(b);
  fpo_sampler_destroy(c);
}

TEST_F(SamplerTest, BadArgumentsGiveCodes) {
  fpo_sampler_options o;
  fpo_sampler_options_init(&o, 16);
  old_defaults(o);
  fpo_sampler* s = reinterpret_cast<fpo_sampler*>(&o);  // must be reset to NULL
  EXPECT_EQ(fpo_sampler_create(nullptr, &o, &s), FPO_INVALID_HANDLE);
  EXPECT_EQ(s, nullptr);
  EXPECT_EQ(fpo_sampler_create(store_.handle(), nullptr, &s), FPO_INVALID_ARGUMENT);
  EXPECT_EQ(fpo_sampler_create(store_.handle(), &o, nullptr), FPO_INVALID_ARGUMENT);
  o.spp = 0;
  EXPECT_EQ(fpo_sampler_create(store_.handle(), &o, &s), FPO_INVALID_ARGUMENT);
  o.spp = FPO_SAMPLER_MAX_SPP + 1;
  EXPECT_EQ(fpo_sampler_create(store_.handle(), &o, &s), FPO_INVALID_ARGUMENT);
  o.spp = 16;
  o.missing_spp = 7;
  EXPECT_EQ(fpo_sampler_create(store_.handle(), &o, &s), FPO_INVALID_ARGUMENT);
  EXPECT_NE(std::string(fpo_store_errmsg(store_.handle())).find("missing_spp"), std::string::npos);
  o.missing_spp = FPO_MISSING_SPP_PREFIX;
  o.subset_count = 1u << 30;
  EXPECT_EQ(fpo_sampler_create(store_.handle(), &o, &s), FPO_INVALID_ARGUMENT);
  EXPECT_EQ(s, nullptr);

  s = make(16);
  float xy[2] = {-1.0f, -1.0f}, x = -1.0f;
  EXPECT_EQ(fpo_sampler_sample_2d(nullptr, 0, 0, 0, 0, xy), FPO_INVALID_HANDLE);
  EXPECT_EQ(fpo_sampler_sample_2d(s, 0, 0, 16, 0, xy), FPO_INVALID_ARGUMENT);
  EXPECT_EQ(fpo_sampler_sample_2d(s, 0, 0, 0, 0, nullptr), FPO_INVALID_ARGUMENT);
  EXPECT_EQ(xy[0], 0.0f);  // outputs are 0 on failure (fpo.h, "Conventions")
  EXPECT_EQ(fpo_sampler_sample_1d(nullptr, 0, 0, 0, 0, &x), FPO_INVALID_HANDLE);
  EXPECT_EQ(fpo_sampler_sample_1d(s, 0, 0, 99, 0, &x), FPO_INVALID_ARGUMENT);
  EXPECT_EQ(fpo_sampler_sample_1d(s, 0, 0, 0, 0, nullptr), FPO_INVALID_ARGUMENT);
  EXPECT_EQ(x, 0.0f);
  fpo_sampler_info i;
  EXPECT_EQ(fpo_sampler_get_info(nullptr, &i), FPO_INVALID_HANDLE);
  EXPECT_EQ(fpo_sampler_get_info(s, nullptr), FPO_INVALID_ARGUMENT);
  const float* t = nullptr;
  size_t w = 0;
  EXPECT_EQ(fpo_sampler_table(nullptr, &t, &w), FPO_INVALID_HANDLE);
  EXPECT_EQ(fpo_sampler_table(s, nullptr, &w), FPO_INVALID_ARGUMENT);
  fpo_sampler_destroy(s);
  fpo_sampler_destroy(nullptr);

  const uint32_t list[] = {4, 0};
  size_t words = 0;
  fpo_sampler_options_init(&o, 1);
  old_defaults(o);
  EXPECT_EQ(fpo_store_sample_table(nullptr, &o, list, 1, nullptr, 0, &words), FPO_INVALID_HANDLE);
  EXPECT_EQ(fpo_store_sample_table(store_.handle(), &o, list, 2, nullptr, 0, &words),
            FPO_INVALID_ARGUMENT);  // spp 0
  EXPECT_EQ(fpo_store_sample_table(store_.handle(), &o, nullptr, 1, nullptr, 0, &words), FPO_INVALID_ARGUMENT);
  EXPECT_EQ(fpo_store_sample_table(store_.handle(), &o, list, 1, nullptr, 5, &words), FPO_INVALID_ARGUMENT);
  EXPECT_EQ(fpo_store_sample_table(store_.handle(), &o, list, 1, nullptr, 0, nullptr), FPO_INVALID_ARGUMENT);
  std::vector<float> small(10, 0.5f);
  EXPECT_EQ(fpo_store_sample_table(store_.handle(), &o, list, 1, small.data(), small.size(), &words),
            FPO_BUFFER_TOO_SMALL);
  EXPECT_GT(words, small.size());
  EXPECT_EQ(small[0], 0.5f);  // nothing written
}

TEST_F(SamplerTest, SamplerOutlivesItsStore) {
  fpo_sampler* s = make(16);
  float before[2], after[2];
  ASSERT_EQ(fpo_sampler_sample_2d(s, 1, 2, 3, 4, before), FPO_OK);
  store_.close();
  ASSERT_EQ(fpo_sampler_sample_2d(s, 1, 2, 3, 4, after), FPO_OK);
  EXPECT_EQ(std::memcmp(before, after, sizeof before), 0);
  fpo_sampler_destroy(s);
}

// PixelSampler follows pbrt-v4's flow and gives the Sampler's samples:
// get_1d / get_2d take dimensions 0, 1, 2, ... in call order, get_pixel_2d
// the reserved dimension without moving the counter.
TEST_F(SamplerTest, PixelSamplerFollowsTheDimensionCounter) {
  const fpo::Sampler sampler(store_, plain(16).seed(9));
  fpo::PixelSampler ps(sampler);
  EXPECT_EQ(ps.samples_per_pixel(), 16u);
  for (uint32_t i = 0; i < 16; ++i) {
    ps.start_pixel_sample(7, 8, i);
    const auto pixel = ps.get_pixel_2d();
    EXPECT_EQ(pixel, sampler.sample_2d(7, 8, i, fpo::PixelSampler::kPixelDimension));
    EXPECT_EQ(ps.dimension(), 0u);
    EXPECT_EQ(ps.get_1d(), sampler.sample_1d(7, 8, i, 0));
    EXPECT_EQ(ps.get_2d(), sampler.sample_2d(7, 8, i, 1));
    EXPECT_EQ(ps.get_2d(), sampler.sample_2d(7, 8, i, 2));
    EXPECT_EQ(ps.get_1d(), sampler.sample_1d(7, 8, i, 3));
    EXPECT_EQ(ps.dimension(), 4u);
    ps.start_pixel_sample(7, 8, i, 10);
    EXPECT_EQ(ps.get_2d(), sampler.sample_2d(7, 8, i, 10));
  }
  EXPECT_FALSE(sampler.serves_prefix());
  EXPECT_TRUE(fpo::Sampler(store_, plain(6)).serves_prefix());
  try {
    fpo::Sampler(store_, plain(6).fail_on_missing_spp());
    FAIL() << "no exception";
  } catch (const fpo::Error& e) {
    EXPECT_EQ(e.code(), FPO_NOT_FOUND);
    EXPECT_NE(std::string(e.what()).find("n = 8"), std::string::npos) << e.what();
  }
}

// PixelSampler keeps the per-dimension states of the current pixel; whatever
// the call order (pixels revisited or interleaved, a dimension drawn as 1D
// at one index and as 2D at another, dimensions past kCachedDimensions,
// start_pixel_sample at a dimension offset, a copy made mid-pixel) it gives
// the Sampler's bits.
TEST_F(SamplerTest, PixelSamplerCacheKeepsTheSamplersBits) {
  constexpr uint32_t kPixel = fpo::PixelSampler::kPixelDimension;
  const uint32_t dims = fpo::PixelSampler::kCachedDimensions + 5;
  const uint32_t pixels[][2] = {{0, 0}, {1, 0}, {0, 0}, {0, 1}, {5, 9}, {5, 9}, {1, 0}, {0xffffffffu, 3}};
  for (uint32_t spp : {16u, 24u}) {
    const fpo::Sampler sampler(store_, plain(spp).seed(3));
    fpo::PixelSampler ps(sampler);
    for (const auto& p : pixels)
      for (uint32_t i = 0; i < spp; i += 3) {
        const uint32_t px = p[0], py = p[1];
        ps.start_pixel_sample(px, py, i);
        for (uint32_t d = 0; d < dims; ++d) {
          if ((d + i) % 3 == 0) {
            EXPECT_EQ(ps.get_1d(), sampler.sample_1d(px, py, i, d)) << spp << " " << d;
          } else {
            EXPECT_EQ(ps.get_2d(), sampler.sample_2d(px, py, i, d)) << spp << " " << d;
          }
          if (d == 2) {
            EXPECT_EQ(ps.get_pixel_2d(), sampler.sample_2d(px, py, i, kPixel));
          }
        }
        fpo::PixelSampler copy = ps;
        copy.start_pixel_sample(px, py, i, 7);
        EXPECT_EQ(copy.get_2d(), sampler.sample_2d(px, py, i, 7));
        ps.start_pixel_sample(px, py, i, dims + 40);
        EXPECT_EQ(ps.get_2d(), sampler.sample_2d(px, py, i, dims + 40));
        EXPECT_EQ(ps.get_1d(), sampler.sample_1d(px, py, i, dims + 41));
        EXPECT_EQ(ps.get_pixel_2d(), sampler.sample_2d(px, py, i, kPixel));
      }
  }
}

// Unbiased through the renderer's flow: over many pixels, the mean of known
// integrals of the pixel sample, of 1D and 2D dimensions and of products
// across them lies within 3 standard errors of the exact value.
TEST_F(SamplerTest, PixelSamplerEstimatesAreUnbiased) {
  for (uint32_t spp : {4u, 24u}) {
    const fpo::Sampler sampler(store_, plain(spp).seed(1));
    fpo::PixelSampler ps(sampler);
    Stats pixel_x, lens_xy, light_1d, pixel_times_lens, lens_times_1d, dims_1d;
    for (uint32_t py = 0; py < 80; ++py)
      for (uint32_t px = 0; px < 80; ++px) {
        double a = 0, b = 0, c = 0, ab = 0, bc = 0, cc = 0;
        for (uint32_t i = 0; i < spp; ++i) {
          ps.start_pixel_sample(px, py, i);
          const auto p = ps.get_pixel_2d();
          const auto lens = ps.get_2d();
          const float l = ps.get_1d();
          const float l2 = ps.get_1d();
          a += p.first;
          b += lens.first * lens.second;                // 1/4
          c += l * l;                                   // 1/3
          ab += (p.first - 0.5) * (lens.second - 0.5);  // 0
          bc += (lens.first - 0.5) * (l - 0.5);         // 0
          cc += (l - 0.5) * (l2 - 0.5);                 // 0
        }
        pixel_x.add(a / spp);
        lens_xy.add(b / spp);
        light_1d.add(c / spp);
        pixel_times_lens.add(ab / spp);
        lens_times_1d.add(bc / spp);
        dims_1d.add(cc / spp);
      }
    auto near = [](const Stats& s, double exact) { return std::fabs(s.mean() - exact) < 3 * s.standard_error(); };
    EXPECT_TRUE(near(pixel_x, 0.5)) << spp << ": " << pixel_x.mean();
    EXPECT_TRUE(near(lens_xy, 0.25)) << spp << ": " << lens_xy.mean();
    EXPECT_TRUE(near(light_1d, 1.0 / 3.0)) << spp << ": " << light_1d.mean();
    EXPECT_TRUE(near(pixel_times_lens, 0.0)) << spp << ": " << pixel_times_lens.mean();
    EXPECT_TRUE(near(lens_times_1d, 0.0)) << spp << ": " << lens_times_1d.mean();
    EXPECT_TRUE(near(dims_1d, 0.0)) << spp << ": " << dims_1d.mean();
  }
}

// Immutable: two threads sampling one sampler see what one thread sees.
TEST_F(SamplerTest, ThreadsShareOneSampler) {
  fpo_sampler* s = make(32);
  auto run = [s](std::vector<float>& out) {
    for (uint32_t px = 0; px < 64; ++px)
      for (uint32_t i = 0; i < 32; ++i) {
        float xy[2];
        fpo_sampler_sample_2d(s, px, 3, i, px % 5, xy);
        out.push_back(xy[0]);
        out.push_back(xy[1]);
      }
  };
  std::vector<float> alone, a, b;
  run(alone);
  std::thread ta([&] { run(a); }), tb([&] { run(b); });
  ta.join();
  tb.join();
  EXPECT_EQ(a, alone);
  EXPECT_EQ(b, alone);
  fpo_sampler_destroy(s);
}

}  // namespace
