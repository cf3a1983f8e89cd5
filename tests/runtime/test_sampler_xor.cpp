// SPDX-License-Identifier: MIT
// The XOR (digital) shift of base-2 net sets (FPO_SAMPLE_FLAG_STRATA_XOR,
// fpo/sample.h "The XOR shift") of fpo-net sets, when a sampler names them:
// a pixel's samples of one dimension a (0,w,2)-net (so n-rooks) for
// every key, each sample uniform over keys, the library, the header (C++
// and C99), PixelSampler and an exported table bit for bit, the header's
// formulas for both shifts written out here again (so that the additive
// shift of the entries without the flag keeps its bits), index folding, and
// the refusals (sets that are not nets, bad XOR entries in a table).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "fpo/fpo.h"
#include "fpo/fpo.hpp"
#include "fpo/sample.h"
#include "support/runtime_store_builder.h"
#include "support/split_mix64.h"
#include "support/test_helpers.h"

extern "C" void fpo_test_sample_2d_c99(const float* table, uint32_t e, uint32_t px, uint32_t py, uint32_t index,
                                       uint32_t dim, uint32_t seed, float* out);

namespace {

constexpr uint32_t kPixelDim = FPO_SAMPLE_PIXEL_DIM;

uint32_t log2_of(uint32_t n) {
  uint32_t w = 0;
  while ((1u << w) < n) ++w;
  return w;
}

uint32_t reversed(uint32_t i, uint32_t w) {
  uint32_t r = 0;
  for (uint32_t b = 0; b < w; ++b) r |= ((i >> b) & 1u) << (w - 1 - b);
  return r;
}

// A (0,w,2)-net of n = 2^w points: Hammersley's (i, reverse(i)) strata,
// each XOR-shifted by a random w-bit word, in a random order, each point at
// a random offset in [0.02, 0.98) of its 1/n x 1/n cell.
std::vector<double> net_points(uint32_t n, uint64_t seed) {
  const uint32_t w = log2_of(n);
  fpo_test::SplitMix64 rng{seed * 7 + n};
  const uint32_t rx = static_cast<uint32_t>(rng.next()) & (n - 1), ry = static_cast<uint32_t>(rng.next()) & (n - 1);
  const std::vector<uint32_t> order = fpo_rt::permutation_for(n, seed + 5);
  std::vector<double> pts(2 * size_t{n});
  for (uint32_t i = 0; i < n; ++i) {
    const uint32_t j = order[i];
    pts[2 * i] = ((j ^ rx) + 0.02 + 0.96 * rng.unit()) / n;
    pts[2 * i + 1] = ((reversed(j, w) ^ ry) + 0.02 + 0.96 * rng.unit()) / n;
  }
  return pts;
}

// n-rooks points with random rows (in general not a net for n >= 4).
std::vector<double> nrooks_points(uint32_t n, uint64_t seed) {
  const std::vector<uint32_t> perm = fpo_rt::permutation_for(n, seed);
  fpo_test::SplitMix64 rng{seed * 13 + n};
  std::vector<double> pts(2 * size_t{n});
  for (uint32_t i = 0; i < n; ++i) {
    pts[2 * i] = (i + 0.02 + 0.96 * rng.unit()) / n;
    pts[2 * i + 1] = (perm[i] + 0.02 + 0.96 * rng.unit()) / n;
  }
  return pts;
}

// Whether n = 2^w points (x, y pairs) are a (0,w,2)-net in exact arithmetic:
// every box 2^-a wide and 2^-(w-a) high, a = 0 .. w, holds one point.
template <typename T>
bool is_net(const T* xy, uint32_t n) {
  const uint32_t w = log2_of(n);
  for (uint32_t a = 0; a <= w; ++a) {
    std::vector<int> seen(n, 0);
    for (uint32_t i = 0; i < n; ++i) {
      const auto cx = static_cast<uint32_t>(std::floor(static_cast<double>(xy[2 * i]) * (1u << a)));
      const auto cy = static_cast<uint32_t>(std::floor(static_cast<double>(xy[2 * i + 1]) * (1u << (w - a))));
      if (seen[(cx << (w - a)) | cy]++ != 0) return false;
    }
  }
  return true;
}

// sample.h's "2D with strata" for one coordinate, written out from its text:
// the additive shift (k = col(Z) + col(U) mod l) or the XOR one.
float reference_strata(const float* bounds, uint32_t l, float inv_l, float z0, uint32_t word, bool xor_shift) {
  const auto col = [l](uint32_t q) { return (((q >> 12) * l) + (((q & 0xfffu) * l) >> 12)) >> 12; };
  const uint32_t u = word >> 8, z = static_cast<uint32_t>(z0 * 16777216.0f);
  uint32_t k = xor_shift ? col(z) ^ col(u) : col(z) + col(u);
  if (k >= l) k -= l;
  const uint32_t r = ((z * l) + (u * l)) & 0xffffffu;
  const float x = (static_cast<float>(k) + static_cast<float>(r) * (1.0f / 16777216.0f)) * inv_l;
  return std::min(std::max(x, bounds[2 * k]), bounds[2 * k + 1]);
}

// Sample `index` of entry e with the stratum-keeping shift, from the
// reference formula above and the header's (unchanged) keys, set and index.
void reference_sample(const float* table, uint32_t e, uint32_t px, uint32_t py, uint32_t index, uint32_t dim,
                      uint32_t seed, bool xor_shift, float* out) {
  const fpo_sample_entry ent = fpo_sample_entry_at(table, e);
  const uint32_t h = fpo_sample_dim_key(fpo_sample_pixel_key(px, py, seed), dim);
  const uint32_t a = fpo_sample_mix(h ^ FPO_SAMPLE_SALT_U), b = fpo_sample_mix(h ^ FPO_SAMPLE_SALT_V);
  const uint32_t s = ((((a & 0xffu) << 8) | (b & 0xffu)) * ent.sets) >> 16;
  const float* p = table + ent.offset + 2 * (s * ent.n + fpo_sample_permute(index, ent.spp, h));
  out[0] = reference_strata(table + ent.bounds, ent.spp, ent.inv_spp, p[0], a, xor_shift);
  out[1] = reference_strata(table + ent.bounds, ent.spp, ent.inv_spp, p[1], b, xor_shift);
}

// fpo-net sets of n = 2, 4, 16, 64 (3 seeds each; none of 8, 32 or above
// 64) and fpo-nrooks sets of n = 3, 4, 5, 8, 16, 24 (2 seeds each).
class XorTest : public testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fpo_test::TempDir;
    fpo_rt::StoreBuilder b(dir_->file("s.fpo"));
    b.exec("BEGIN");
    for (uint32_t n : {2u, 4u, 16u, 64u})
      for (int64_t seed = 0; seed < 3; ++seed) b.add_points(net_points(n, 10 + seed), seed, "fpo-net");
    for (uint32_t n : {3u, 4u, 5u, 8u, 16u, 24u})
      for (int64_t seed = 0; seed < 2; ++seed) b.add_points(nrooks_points(n, 30 + seed), seed, "fpo-nrooks");
    b.exec("COMMIT");
  }
  static void TearDownTestSuite() { delete dir_; }
  void SetUp() override { store_ = fpo::Store::open(dir_->file("s.fpo")); }

  // The bit-identity check of HeaderLibraryAndReferenceAgreeBitForBit for one method and strata mode.
  void check_bit_identity(const char* method, int mode) {
    const bool xor_shift = method != nullptr;
    const std::vector<uint32_t> list =
        xor_shift ? std::vector<uint32_t>{4, 16} : std::vector<uint32_t>{3, 4, 5, 16, 24};
    fpo_sampler_options o;
    fpo_sampler_options_init(&o, 1);
    o.strata = mode;
    o.method = method;
    const std::vector<float> exported = table_for(o, list);
    ASSERT_EQ(fpo_sample_table_check(exported.data(), exported.size()), 0);
    EXPECT_EQ(exported[0], xor_shift ? 3.0f : 2.0f);
    for (uint32_t spp : list) {
      fpo::SamplerOptions options(spp);
      options.seed(9).strata(mode);
      if (method != nullptr) options.method(method);
      const fpo::Sampler sampler(store_, options);
      fpo::PixelSampler ps(sampler);
      const auto own = sampler.table();
      const int32_t e = fpo_sample_find(exported.data(), spp);
      ASSERT_GE(e, 0);
      EXPECT_EQ((fpo_sample_entry_at(exported.data(), e).flags & FPO_SAMPLE_FLAG_STRATA_XOR) != 0, xor_shift);
      for (uint32_t py = 0; py < 12; ++py)
        for (uint32_t px = 0; px < 12; ++px)
          for (uint32_t i = 0; i < spp; ++i) {
            ps.start_pixel_sample(px, py, i);
            const auto pix = ps.get_pixel_2d();
            for (uint32_t dim : {kPixelDim, 0u, 1u, 2u}) {
              float lib[2], mine[2], ext[2], c99[2], ref[2];
              ASSERT_EQ(fpo_sampler_sample_2d(sampler.handle(), px, py, i, dim, lib), FPO_OK);
              fpo_sample_2d(own.first, 0, px, py, i, dim, 9, mine);
              fpo_sample_2d(exported.data(), static_cast<uint32_t>(e), px, py, i, dim, 9, ext);
              fpo_test_sample_2d_c99(own.first, 0, px, py, i, dim, 9, c99);
              ASSERT_EQ(std::memcmp(lib, mine, sizeof lib), 0) << "spp " << spp << " dim " << dim;
              ASSERT_EQ(std::memcmp(lib, ext, sizeof lib), 0) << "spp " << spp << " dim " << dim;
              ASSERT_EQ(std::memcmp(lib, c99, sizeof lib), 0) << "spp " << spp << " dim " << dim;
              const auto pixel_sampler = dim == kPixelDim ? pix : ps.get_2d();
              ASSERT_EQ(lib[0], pixel_sampler.first);
              ASSERT_EQ(lib[1], pixel_sampler.second);
              if (dim == kPixelDim || mode == FPO_STRATA_ALL) {
                reference_sample(own.first, 0, px, py, i, dim, 9, xor_shift, ref);
                ASSERT_EQ(std::memcmp(lib, ref, sizeof lib), 0) << "spp " << spp << " dim " << dim;
              }
            }
          }
    }
  }

  std::vector<float> table_for(const fpo_sampler_options& o, const std::vector<uint32_t>& list) {
    size_t words = 0;
    EXPECT_EQ(fpo_store_sample_table(store_.handle(), &o, list.data(), list.size(), nullptr, 0, &words),
              FPO_BUFFER_TOO_SMALL);
    std::vector<float> t(words);
    EXPECT_EQ(fpo_store_sample_table(store_.handle(), &o, list.data(), list.size(), t.data(), words, &words), FPO_OK)
        << fpo_store_errmsg(store_.handle());
    return t;
  }

  static fpo_test::TempDir* dir_;
  fpo::Store store_;
};
fpo_test::TempDir* XorTest::dir_ = nullptr;

// The test's own sets are what they say (the net check below relies on it).
TEST(XorSets, TheTestsNetsAreNetsAndItsNRooksSetsAreNot) {
  for (uint32_t n : {2u, 4u, 16u, 64u}) {
    const std::vector<double> p = net_points(n, 3);
    EXPECT_TRUE(is_net(p.data(), n)) << n;
  }
  EXPECT_FALSE(is_net(nrooks_points(16, 30).data(), 16));
  EXPECT_FALSE(is_net(nrooks_points(64, 31).data(), 64));
}

// Method unset, strata on: fpo-nrooks with the additive shift at every spp,
// powers of two included; fpo-net named: the XOR shift (rounded up to the
// next stored net size when missing); without strata the nets get the
// toroidal shift.
TEST_F(XorTest, TheDefaultIsNRooksAndNamedNetsTakeTheXorShift) {
  struct Case {
    const char* method;
    uint32_t spp, served;
  };
  for (const Case c : {Case{nullptr, 4, 4}, Case{nullptr, 16, 16}, Case{nullptr, 3, 3}, Case{nullptr, 24, 24},
                       Case{"fpo-net", 2, 2}, Case{"fpo-net", 4, 4}, Case{"fpo-net", 16, 16}, Case{"fpo-net", 64, 64},
                       Case{"fpo-net", 8, 16}, Case{"fpo-net", 32, 64}}) {
    const bool xor_shift = c.method != nullptr;
    for (int mode : {FPO_STRATA_PIXEL, FPO_STRATA_ALL}) {
      fpo::SamplerOptions options(c.spp);
      options.strata(mode);
      if (c.method != nullptr) options.method(c.method);
      const fpo::Sampler s(store_, options);
      const fpo_sampler_info info = s.info();
      EXPECT_EQ(info.spp, c.served) << c.spp;
      const uint32_t scope = mode == FPO_STRATA_ALL ? FPO_SAMPLE_FLAG_STRATA_ALL : FPO_SAMPLE_FLAG_STRATA_PIXEL;
      EXPECT_EQ(info.flags, scope | (xor_shift ? FPO_SAMPLE_FLAG_STRATA_XOR : 0u)) << c.spp;
      EXPECT_EQ(s.table().first[0], xor_shift ? 3.0f : 2.0f) << c.spp;
      // The points served are the sets of the method asked for (fpo-nrooks by default).
      fpo_set* set = nullptr;
      ASSERT_EQ(fpo_store_find(store_.handle(), xor_shift ? "fpo-net" : "fpo-nrooks", c.served, 0, &set), FPO_OK);
      const fpo_sample_entry e = fpo_sample_entry_at(s.table().first, 0);
      EXPECT_EQ(std::memcmp(s.table().first + e.offset, fpo_set_points_f32(set), 2 * sizeof(float) * c.served), 0)
          << c.spp;
      fpo_set_release(set);
    }
  }
  const fpo::Sampler plain(store_, fpo::SamplerOptions(16).method("fpo-net").strata(FPO_STRATA_NONE));
  EXPECT_EQ(plain.info().flags, 0u);
  EXPECT_EQ(plain.table().first[0], 1.0f);
  // spp 1 is the one point, as before.
  EXPECT_EQ(fpo::Sampler(store_, fpo::SamplerOptions(1)).info().flags, FPO_SAMPLE_FLAG_STRATA_ALL);
}

// No net sets of the spp nor larger: the message names the method and the
// command that makes them, and the method that serves without them.
TEST_F(XorTest, MissingNetSetsSayWhatToGenerate) {
  fpo_sampler* s = nullptr;
  fpo_sampler_options o;
  fpo_sampler_options_init(&o, 128);
  o.method = "fpo-net";
  EXPECT_EQ(fpo_sampler_create(store_.handle(), &o, &s), FPO_NOT_FOUND);
  EXPECT_EQ(s, nullptr);
  const std::string msg = fpo_store_errmsg(store_.handle());
  EXPECT_NE(msg.find("fpo generate --store STORE --method fpo-net --n 128"), std::string::npos) << msg;
  o.missing_spp = FPO_MISSING_SPP_FAIL;
  o.spp = 8;
  EXPECT_EQ(fpo_sampler_create(store_.handle(), &o, &s), FPO_NOT_FOUND);
  EXPECT_NE(std::string(fpo_store_errmsg(store_.handle())).find("--method fpo-net --n 8"), std::string::npos);
}

// Every pixel of a 24 x 24 block, each stratified dimension: the spp
// samples are a (0,w,2)-net, hence n-rooks, exactly (real arithmetic).
TEST_F(XorTest, APixelsSamplesAreANetForEveryKey) {
  for (uint32_t spp : {2u, 4u, 16u, 64u})
    for (int mode : {FPO_STRATA_PIXEL, FPO_STRATA_ALL}) {
      const fpo::Sampler s(store_, fpo::SamplerOptions(spp).method("fpo-net").strata(mode).seed(spp));
      std::vector<uint32_t> dims = {kPixelDim};
      if (mode == FPO_STRATA_ALL) dims.insert(dims.end(), {0u, 1u, 6u});
      std::vector<float> xy(2 * size_t{spp});
      for (uint32_t py = 0; py < 24; ++py)
        for (uint32_t px = 0; px < 24; ++px)
          for (uint32_t dim : dims) {
            for (uint32_t i = 0; i < spp; ++i) {
              ASSERT_EQ(fpo_sampler_sample_2d(s.handle(), px, py, i, dim, &xy[2 * i]), FPO_OK);
              ASSERT_TRUE(xy[2 * i] >= 0.0f && xy[2 * i] < 1.0f && xy[2 * i + 1] >= 0.0f && xy[2 * i + 1] < 1.0f);
            }
            ASSERT_TRUE(is_net(xy.data(), spp)) << "spp " << spp << " pixel " << px << "," << py << " dim " << dim;
          }
    }
}

// Chi-square statistic of `count` cells against a uniform expectation.
double chi_square(const std::vector<int>& cells, double total) {
  const double expected = total / static_cast<double>(cells.size());
  double chi = 0;
  for (int c : cells) chi += (c - expected) * (c - expected) / expected;
  return chi;
}

// Kolmogorov-Smirnov distance of `z` from the uniform distribution on [0,1).
double ks_distance(std::vector<double> z) {
  std::sort(z.begin(), z.end());
  double d = 0;
  const double n = static_cast<double>(z.size());
  for (size_t i = 0; i < z.size(); ++i) {
    const double rank = static_cast<double>(i);
    d = std::max({d, (rank + 1) / n - z[i], z[i] - rank / n});
  }
  return d;
}

// For fixed (index, dimension), over 4096 keys (pixels), each sample is
// uniform in the square: chi-square over 8 x 8 cells and over 64 columns,
// and the KS distance of each coordinate, below their 0.01 % tails.
TEST_F(XorTest, EverySampleIsUniformOverKeys) {
  for (uint32_t spp : {4u, 16u, 64u}) {
    const fpo::Sampler s(store_, fpo::SamplerOptions(spp).method("fpo-net").seed(77));
    for (uint32_t index : {0u, spp / 2 + 1, spp - 1})
      for (uint32_t dim : {kPixelDim, 0u, 3u}) {
        std::vector<int> cells(64, 0), cols(64, 0);
        std::vector<double> xs, ys;
        for (uint32_t py = 0; py < 64; ++py)
          for (uint32_t px = 0; px < 64; ++px) {
            const auto xy = s.sample_2d(px, py, index, dim);
            ++cells[static_cast<int>(xy.first * 8) * 8 + static_cast<int>(xy.second * 8)];
            ++cols[static_cast<int>(xy.first * 64)];
            xs.push_back(xy.first);
            ys.push_back(xy.second);
          }
        // chi-square with 63 degrees of freedom: P(> 113.7) = 0.01 %.
        EXPECT_LT(chi_square(cells, 4096), 113.7) << "spp " << spp << " index " << index << " dim " << dim;
        EXPECT_LT(chi_square(cols, 4096), 113.7) << "spp " << spp << " index " << index << " dim " << dim;
        // KS: P(sqrt(N) D > 2.2) = 0.0125 %.
        EXPECT_LT(ks_distance(xs) * 64.0, 2.2) << "spp " << spp << " index " << index << " dim " << dim;
        EXPECT_LT(ks_distance(ys) * 64.0, 2.2) << "spp " << spp << " index " << index << " dim " << dim;
      }
  }
}

// A table of fpo-net sets of spp 4 and 16 (XOR entries, a version-3 table)
// and one of the default method at spp 3, 4, 5, 16, 24 (the additive shift,
// version 2). The library, the header as C++ and C99, PixelSampler and the
// exported table agree bit for bit, and each entry's samples are the
// reference formula of its shift: the entries without the flag keep the
// additive shift's bits.
TEST_F(XorTest, HeaderLibraryAndReferenceAgreeBitForBit) {
  for (const char* method : {"fpo-net", static_cast<const char*>(nullptr)})
    for (int mode : {FPO_STRATA_PIXEL, FPO_STRATA_ALL}) check_bit_identity(method, mode);
}

// The two shifts differ on XOR entries (the flag is what serves the net):
// the additive formula over the same table breaks the net in some pixel.
TEST_F(XorTest, TheAdditiveShiftWouldBreakTheNet) {
  const fpo::Sampler s(store_, fpo::SamplerOptions(16).method("fpo-net").seed(4));
  const float* t = s.table().first;
  size_t broken = 0, differ = 0;
  std::vector<float> add(32);
  for (uint32_t px = 0; px < 64; ++px) {
    for (uint32_t i = 0; i < 16; ++i) {
      float mine[2];
      reference_sample(t, 0, px, 0, i, 0, 4, false, &add[2 * i]);
      fpo_sample_2d(t, 0, px, 0, i, 0, 4, mine);
      differ += std::memcmp(mine, &add[2 * i], sizeof mine) != 0;
    }
    broken += !is_net(add.data(), 16);
  }
  EXPECT_GT(differ, 0u);
  EXPECT_GT(broken, 0u);
}

// An index >= spp folds into [0, spp) (here, spp a power of two, i mod spp)
// in the header and PixelSampler; the library call refuses it.
TEST_F(XorTest, IndexFoldingStillWorks) {
  const fpo::Sampler s(store_, fpo::SamplerOptions(16).method("fpo-net").seed(2));
  const float* t = s.table().first;
  fpo::PixelSampler ps(s);
  for (uint32_t i : {16u, 17u, 31u, 1000u, 0xffffffffu}) {
    for (uint32_t dim : {kPixelDim, 0u, 5u}) {
      float big[2], small[2];
      fpo_sample_2d(t, 0, 3, 4, i, dim, 2, big);
      fpo_sample_2d(t, 0, 3, 4, i % 16, dim, 2, small);
      ASSERT_EQ(std::memcmp(big, small, sizeof big), 0) << i;
    }
    ps.start_pixel_sample(3, 4, i);
    const auto folded = ps.get_pixel_2d();
    float small[2];
    fpo_sample_2d(t, 0, 3, 4, i % 16, kPixelDim, 2, small);
    EXPECT_EQ(folded.first, small[0]);
    EXPECT_EQ(folded.second, small[1]);
    float xy[2] = {1, 1};
    EXPECT_EQ(fpo_sampler_sample_2d(s.handle(), 3, 4, i, 0, xy), FPO_INVALID_ARGUMENT);
  }
}

// fpo-net sets that are n-rooks but not nets are refused, as sets that are
// not n-rooks are (FPO_NOT_FOUND, the reason in the message).
TEST(XorRefusals, SetsThatAreNotNetsAreRefused) {
  fpo_test::TempDir dir;
  {
    fpo_rt::StoreBuilder b(dir.file("bad.fpo"));
    b.add_points(nrooks_points(16, 30), 0, "fpo-net");
    b.add_points(net_points(16, 1), 1, "fpo-net");
  }
  const fpo::Store store = fpo::Store::open(dir.file("bad.fpo"));
  fpo_sampler_options o;
  fpo_sampler_options_init(&o, 16);
  o.method = "fpo-net";
  fpo_sampler* s = nullptr;
  EXPECT_EQ(fpo_sampler_create(store.handle(), &o, &s), FPO_NOT_FOUND);
  EXPECT_EQ(s, nullptr);
  const std::string msg = fpo_store_errmsg(store.handle());
  EXPECT_NE(msg.find("not base-2 nets"), std::string::npos) << msg;
  EXPECT_NE(msg.find("set 0"), std::string::npos) << msg;
  // Without strata the same sets serve (no net is needed).
  o.strata = FPO_STRATA_NONE;
  o.method = "fpo-net";
  ASSERT_EQ(fpo_sampler_create(store.handle(), &o, &s), FPO_OK);
  fpo_sampler_destroy(s);
}

// The table check: an XOR flag needs a STRATA scope flag, an spp that is a
// power of two and a version-3 table.
TEST_F(XorTest, TheTableCheckRefusesBadXorEntries) {
  fpo_sampler_options o;
  fpo_sampler_options_init(&o, 1);
  o.method = "fpo-net";
  const std::vector<float> good = table_for(o, {4});
  ASSERT_EQ(fpo_sample_table_check(good.data(), good.size()), 0);
  const size_t flags = FPO_SAMPLE_HEADER_WORDS + 5;
  ASSERT_EQ(good[flags], static_cast<float>(FPO_SAMPLE_FLAG_STRATA_ALL | FPO_SAMPLE_FLAG_STRATA_XOR));
  std::vector<float> bad = good;
  bad[flags] = static_cast<float>(FPO_SAMPLE_FLAG_STRATA_XOR);  // no scope
  EXPECT_EQ(fpo_sample_table_check(bad.data(), bad.size()), 10);
  for (float version : {1.0f, 2.0f, 4.0f}) {  // a version-2 reader would add instead of XOR
    bad = good;
    bad[0] = version;
    EXPECT_EQ(fpo_sample_table_check(bad.data(), bad.size()), 2) << version;
  }
  // An n-rooks table of spp 24: valid as version 2 and as version 3; with
  // the XOR flag refused (24 is not a power of two).
  const fpo::Sampler nrooks(store_, fpo::SamplerOptions(24));
  std::vector<float> v3(nrooks.table().first, nrooks.table().first + nrooks.table().second);
  EXPECT_EQ(v3[0], 2.0f);
  v3[0] = 3.0f;
  EXPECT_EQ(fpo_sample_table_check(v3.data(), v3.size()), 0);
  v3[flags] = static_cast<float>(FPO_SAMPLE_FLAG_STRATA_ALL | FPO_SAMPLE_FLAG_STRATA_XOR);
  EXPECT_EQ(fpo_sample_table_check(v3.data(), v3.size()), 10);
}

}  // namespace
