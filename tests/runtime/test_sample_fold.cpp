// SPDX-License-Identifier: MIT
// Every sample index returns, in the header (fpo/sample.h), the C sampler and
// fpo::PixelSampler: permute folds an index >= spp into [0, spp) before its
// cycle walk, which for an index below spp changes no bit. Without the fold an
// index >= spp could start on a cycle of the round that never comes below spp
// and the walk would not end (this file would then time out).
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "fpo/fpo.h"
#include "fpo/fpo.hpp"
#include "fpo/sample.h"
#include "support/runtime_store_builder.h"
#include "support/sample_table_builder.h"
#include "support/test_helpers.h"

namespace {

constexpr uint32_t kMaxSpp = 1024;

// permute as it was before the fold, for indices below l only (where the
// fold is the identity): the reference the folded permute must equal bit for
// bit. A copy of the specification's formula, not of the header's code path.
uint32_t permute_before_fold(uint32_t i, uint32_t l, uint32_t p) {
  uint32_t m = l - 1;
  m |= m >> 1;
  m |= m >> 2;
  m |= m >> 4;
  m |= m >> 8;
  m |= m >> 16;
  do {
    i ^= p;
    i *= 0xe170893du;
    i ^= p >> 16;
    i ^= (i & m) >> 4;
    i ^= p >> 8;
    i *= 0x0929eb3fu;
    i ^= p >> 23;
    i ^= (i & m) >> 1;
    i *= 1u | (p >> 27);
    i *= 0x6935fa69u;
    i ^= (i & m) >> 11;
    i *= 0x74dcb303u;
    i ^= (i & m) >> 2;
    i *= 0x9e501cc3u;
    i ^= (i & m) >> 2;
    i *= 0xc860a3dfu;
    i &= m;
    i ^= i >> 5;
  } while (i >= l);
  i += ((p >> 16) * l) >> 16;
  return i >= l ? i - l : i;
}

// The documented fold: i & m, minus l when that is still >= l.
uint32_t fold(uint32_t i, uint32_t l) {
  i &= fpo_sample_permute_mask(l);
  return i >= l ? i - l : i;
}

// Keys of (pixel, dimension) as a renderer makes them, plus the extremes.
std::vector<uint32_t> keys(size_t count) {
  std::vector<uint32_t> k = {0u, 1u, 0xffffffffu, 0x80000000u};
  for (uint32_t j = 0; k.size() < count; ++j)
    k.push_back(fpo_sample_dim_key(fpo_sample_pixel_key(j * 7u, j * 3u, j), j % 5u));
  return k;
}

TEST(SampleFold, PermuteReturnsForEveryIndexAndKeepsTheBitsBelowSpp) {
  const std::vector<uint32_t> ks = keys(24);
  for (uint32_t l = 1; l <= kMaxSpp; ++l)
    for (uint32_t key : ks)
      for (uint32_t i = 0; i <= 4 * l; ++i) {
        const uint32_t j = fpo_sample_permute(i, l, key);
        ASSERT_LT(j, l) << "l " << l << " key " << key << " i " << i;
        if (i < l)
          ASSERT_EQ(j, permute_before_fold(i, l, key)) << "l " << l << " key " << key << " i " << i;
        else
          ASSERT_EQ(j, fpo_sample_permute(fold(i, l), l, key)) << "l " << l << " key " << key << " i " << i;
      }
  // The index values of the report: the largest uint32 and one past spp.
  EXPECT_LT(fpo_sample_permute(0xffffffffu, 3, 0), 3u);
  for (uint32_t key : keys(2000)) {
    EXPECT_LT(fpo_sample_permute(0xffffffffu, 3, key), 3u);
    EXPECT_LT(fpo_sample_permute(24, 24, key), 24u);
    EXPECT_LT(fpo_sample_permute(48, 48, key), 48u);
  }
}

// A table with one entry per spp 1..1024 (n = spp, two sets each).
fpo_test::SampleTable table_of_every_spp() {
  std::vector<fpo_test::TableEntry> entries;
  for (uint32_t spp = 1; spp <= kMaxSpp; ++spp) entries.push_back({spp, spp, 2, false});
  return fpo_test::SampleTable(entries, 5);
}

bool in_unit(float x) { return x >= 0.0f && x < 1.0f; }

TEST(SampleFold, HeaderSamplesReturnForEveryIndexBelowFourTimesSpp) {
  const fpo_test::SampleTable t = table_of_every_spp();
  ASSERT_EQ(fpo_sample_table_check(t.data(), t.words.size()), 0);
  const uint32_t pixels[][3] = {{0, 0, 0}, {2, 0, 24}, {7, 11, 1}, {1000, 3, 0xffffffffu}};
  for (uint32_t e = 0; e < kMaxSpp; ++e) {
    const fpo_sample_entry ent = fpo_sample_entry_at(t.data(), e);
    const uint32_t spp = ent.spp;
    for (const auto& px : pixels)
      for (uint32_t seed : {0u, 1u}) {
        const uint32_t h = fpo_sample_dim_key(fpo_sample_pixel_key(px[0], px[1], seed), px[2]);
        const fpo_sample_dim_state d = fpo_sample_dim_state_of(ent, h);
        for (uint32_t i = 0; i <= 4 * spp; ++i) {
          float xy[2];
          fpo_sample_2d(t.data(), e, px[0], px[1], i, px[2], seed, xy);
          const float x1 = fpo_sample_1d(t.data(), e, px[0], px[1], i, px[2], seed);
          ASSERT_TRUE(in_unit(xy[0]) && in_unit(xy[1]) && in_unit(x1)) << "spp " << spp << " i " << i;
          // Below spp: the point the unfolded permutation chose, shifted.
          const uint32_t j = i < spp ? permute_before_fold(i, spp, h) : fpo_sample_permute(fold(i, spp), spp, h);
          const float* p = t.data() + d.points + 2u * j;
          ASSERT_EQ(xy[0], fpo_sample_wrap(p[0] + d.u)) << "spp " << spp << " i " << i;
          ASSERT_EQ(xy[1], fpo_sample_wrap(p[1] + d.v)) << "spp " << spp << " i " << i;
          ASSERT_EQ(x1, fpo_sample_1d_of(ent, j, d.u)) << "spp " << spp << " i " << i;
        }
      }
  }
  // The report's call: spp 24, pixel (2, 0), index 24.
  float xy[2];
  fpo_sample_2d(t.data(), 23, 2, 0, 24, 1, 0, xy);
  EXPECT_TRUE(in_unit(xy[0]) && in_unit(xy[1]));
}

// A store with one plain set of every n from 2 to 1024.
std::string store_of_every_n(const fpo_test::TempDir& dir) {
  const std::string path = dir.file("every-n.fpo");
  fpo_rt::StoreBuilder b(path);
  b.exec("BEGIN");
  for (uint32_t n = 2; n <= kMaxSpp; ++n) b.add_set(fpo_rt::SetRow{"fpo-global", n, 0});
  b.exec("COMMIT");
  return path;
}

fpo_sampler_options plain_options(uint32_t spp) {
  fpo_sampler_options o;
  fpo_sampler_options_init(&o, spp);
  o.method = "fpo-global";
  o.strata = FPO_STRATA_NONE;
  o.missing_spp = FPO_MISSING_SPP_PREFIX;
  return o;
}

// The C sampler refuses an index >= spp with FPO_INVALID_ARGUMENT (and a
// zeroed output); fpo::PixelSampler, unchecked, returns the folded sample.
TEST(SampleFold, CSamplerRefusesAndPixelSamplerFoldsEveryIndexAboveSpp) {
  fpo_test::TempDir dir;
  const std::string path = store_of_every_n(dir);
  fpo::Store store = fpo::Store::open(path);
  for (uint32_t want = 1; want <= kMaxSpp; ++want) {
    const fpo_sampler_options o = plain_options(want);
    fpo_sampler* c = nullptr;
    ASSERT_EQ(fpo_sampler_create(store.handle(), &o, &c), FPO_OK) << fpo_store_errmsg(store.handle());
    fpo_sampler_info info{};
    ASSERT_EQ(fpo_sampler_get_info(c, &info), FPO_OK);
    const uint32_t spp = info.spp;
    const float* table = nullptr;
    size_t words = 0;
    ASSERT_EQ(fpo_sampler_table(c, &table, &words), FPO_OK);
    for (uint32_t i = 0; i <= 4 * spp; ++i) {
      float xy[2] = {7.0f, 7.0f}, x = 7.0f;
      const int rc2 = fpo_sampler_sample_2d(c, 2, 0, i, 24, xy);
      const int rc1 = fpo_sampler_sample_1d(c, 2, 0, i, 24, &x);
      if (i < spp) {
        ASSERT_EQ(rc2, FPO_OK);
        ASSERT_EQ(rc1, FPO_OK);
        float ref[2];
        fpo_sample_2d(table, 0, 2, 0, i, 24, info.seed, ref);
        ASSERT_EQ(xy[0], ref[0]);
        ASSERT_EQ(xy[1], ref[1]);
      } else {
        ASSERT_EQ(rc2, FPO_INVALID_ARGUMENT) << "spp " << spp << " i " << i;
        ASSERT_EQ(rc1, FPO_INVALID_ARGUMENT) << "spp " << spp << " i " << i;
        ASSERT_EQ(xy[0], 0.0f);
        ASSERT_EQ(xy[1], 0.0f);
        ASSERT_EQ(x, 0.0f);
      }
    }
    fpo_sampler_destroy(c);
  }
}

TEST(SampleFold, PixelSamplerReturnsForEveryIndexBelowFourTimesSpp) {
  fpo_test::TempDir dir;
  const std::string path = store_of_every_n(dir);
  fpo::Store store = fpo::Store::open(path);
  for (uint32_t want = 1; want <= kMaxSpp; ++want) {
    const fpo::Sampler sampler(store, fpo::SamplerOptions(want).method("fpo-global").strata(FPO_STRATA_NONE));
    fpo::PixelSampler ps(sampler);
    const uint32_t spp = ps.samples_per_pixel();
    for (uint32_t px : {0u, 2u, 77u}) {
      std::vector<float> below;  // the 2D, 1D and pixel samples of index < spp
      for (uint32_t i = 0; i <= 4 * spp; ++i) {
        ps.start_pixel_sample(px, 0, i);
        const auto a = ps.get_2d();
        const float b = ps.get_1d();
        const auto c = ps.get_pixel_2d();
        ASSERT_TRUE(in_unit(a.first) && in_unit(a.second) && in_unit(b) && in_unit(c.first) && in_unit(c.second))
            << "spp " << spp << " i " << i;
        if (i < spp) {
          below.insert(below.end(), {a.first, a.second, b, c.first, c.second});
          continue;
        }
        const size_t at = 5 * size_t{fold(i, spp)};
        ASSERT_EQ(a.first, below[at]) << "spp " << spp << " i " << i;
        ASSERT_EQ(a.second, below[at + 1]);
        ASSERT_EQ(b, below[at + 2]);
        ASSERT_EQ(c.first, below[at + 3]);
        ASSERT_EQ(c.second, below[at + 4]);
      }
    }
  }
  // The report's call: spp 24, pixel (2, 0), index 24.
  const fpo::Sampler s24(store, fpo::SamplerOptions(24).method("fpo-global").strata(FPO_STRATA_NONE));
  fpo::PixelSampler ps(s24);
  ps.start_pixel_sample(2, 0, 24, 1);
  const auto xy = ps.get_2d();
  EXPECT_TRUE(in_unit(xy.first) && in_unit(xy.second));
}

}  // namespace
