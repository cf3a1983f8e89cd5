// SPDX-License-Identifier: MIT
// The default store: fpo_store_open_default() / fpo_default_store_path() /
// fpo::Store::open_default() (the FPO_STORE override, its failure without
// fallback, bad arguments), and the shipped store itself with the default
// sampler options: every spp 1 .. 4096 is served from whole sets whose
// samples are balanced over halves and quarters of the square at least as
// well as uniform random points are.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <string>
#include <vector>

#include "fpo/fpo.h"
#include "fpo/fpo.hpp"
#include "fpo/sample.h"
#include "support/runtime_store_builder.h"
#include "support/split_mix64.h"
#include "support/test_helpers.h"

namespace {

// Sets FPO_STORE for one test and restores what it was.
class StoreVariable {
 public:
  explicit StoreVariable(const char* value) {
    if (const char* old = std::getenv("FPO_STORE")) old_ = old, had_ = true;
    if (value != nullptr)
      setenv("FPO_STORE", value, 1);
    else
      unsetenv("FPO_STORE");
  }
  ~StoreVariable() {
    if (had_)
      setenv("FPO_STORE", old_.c_str(), 1);
    else
      unsetenv("FPO_STORE");
  }
  StoreVariable(const StoreVariable&) = delete;
  StoreVariable& operator=(const StoreVariable&) = delete;

 private:
  std::string old_;
  bool had_ = false;
};

uint32_t catalog_n(fpo_store* store) {
  fpo_catalog* cat = nullptr;
  EXPECT_EQ(fpo_store_catalog(store, &cat), FPO_OK);
  const uint32_t n = fpo_catalog_size(cat) > 0 ? fpo_catalog_entry_at(cat, 0)->n : 0;
  fpo_catalog_destroy(cat);
  return n;
}

TEST(DefaultStore, FpoStoreNamesTheStoreToOpen) {
  fpo_test::TempDir dir;
  const std::string path = dir.file("mine.fpo");
  {
    fpo_rt::StoreBuilder b(path);
    b.add_set(fpo_rt::SetRow{"fpo-global", 37, 0});
  }
  const StoreVariable env(path.c_str());
  ASSERT_NE(fpo_default_store_path(), nullptr);
  EXPECT_EQ(std::string(fpo_default_store_path()), path);
  fpo_store* store = nullptr;
  ASSERT_EQ(fpo_store_open_default(nullptr, &store), FPO_OK) << fpo_open_errmsg();
  EXPECT_EQ(catalog_n(store), 37u);  // that store, not the shipped one
  fpo_store_close(store);
  const fpo::Store cpp = fpo::Store::open_default();
  EXPECT_EQ(cpp.catalog().at(0).n, 37u);
}

// A store the user named is never replaced by another when it fails.
TEST(DefaultStore, MissingFpoStoreFailsWithoutFallback) {
  fpo_test::TempDir dir;
  const std::string path = dir.file("absent.fpo");
  const StoreVariable env(path.c_str());
  fpo_store* store = reinterpret_cast<fpo_store*>(&store);
  EXPECT_EQ(fpo_store_open_default(nullptr, &store), FPO_CANNOT_OPEN);
  EXPECT_EQ(store, nullptr);
  EXPECT_NE(std::string(fpo_open_errmsg()).find("absent.fpo"), std::string::npos) << fpo_open_errmsg();
  try {
    fpo::Store::open_default();
    ADD_FAILURE() << "opened a missing FPO_STORE";
  } catch (const fpo::Error& e) {
    EXPECT_EQ(e.code(), FPO_CANNOT_OPEN);
  }
}

// An empty FPO_STORE counts as unset: the shipped store (the checkout's,
// unless one is installed).
TEST(DefaultStore, EmptyFpoStoreMeansTheShippedStore) {
  const StoreVariable env("");
  const char* path = fpo_default_store_path();
  ASSERT_NE(path, nullptr) << "the checkout has data/default-store.fpo";
  EXPECT_NE(std::string(path).find("default-store.fpo"), std::string::npos) << path;
  fpo_store* store = nullptr;
  ASSERT_EQ(fpo_store_open_default(nullptr, &store), FPO_OK) << fpo_open_errmsg();
  fpo_store_close(store);
}

TEST(DefaultStore, BadArguments) {
  const StoreVariable env(nullptr);
  EXPECT_EQ(fpo_store_open_default(nullptr, nullptr), FPO_INVALID_ARGUMENT);
  EXPECT_NE(std::string(fpo_open_errmsg()).find("out_store"), std::string::npos) << fpo_open_errmsg();
  fpo_open_options o;
  fpo_open_options_init(&o);
  o.flags = 0x40;
  fpo_store* store = reinterpret_cast<fpo_store*>(&store);
  EXPECT_EQ(fpo_store_open_default(&o, &store), FPO_INVALID_ARGUMENT);
  EXPECT_EQ(store, nullptr);
}

// ---- The shipped store with the default options -------------------------

// The worst count deviation of `count` points (x, y pairs in [0,1)) from
// their share, over the halves (strips of width 1/2 in x or in y) and the
// quarters (boxes of 1/2 x 1/2) of the torus at every offset on a 1/G grid:
// how unbalanced a sample set is at its coarsest scales.
double worst_deviation(const float* xy, size_t count) {
  constexpr int G = 32, H = G / 2;
  std::vector<int> cell(G * G, 0), col(G, 0), row(G, 0);
  for (size_t i = 0; i < count; ++i) {
    const int cx = std::min(G - 1, static_cast<int>(xy[2 * i] * G));
    const int cy = std::min(G - 1, static_cast<int>(xy[2 * i + 1] * G));
    ++cell[cy * G + cx], ++col[cx], ++row[cy];
  }
  const double n = static_cast<double>(count);
  double worst = 0;
  for (int a = 0; a < G; ++a) {
    int sx = 0, sy = 0;
    for (int d = 0; d < H; ++d) sx += col[(a + d) % G], sy += row[(a + d) % G];
    worst = std::max({worst, std::abs(sx - n / 2), std::abs(sy - n / 2)});
  }
  // Quarters by a summed-area table of the grid repeated 2 x 2 (the torus).
  std::vector<int> sat((2 * G + 1) * (2 * G + 1), 0);
  const auto at = [&](int x, int y) -> int& { return sat[y * (2 * G + 1) + x]; };
  for (int y = 1; y <= 2 * G; ++y)
    for (int x = 1; x <= 2 * G; ++x)
      at(x, y) = cell[((y - 1) % G) * G + (x - 1) % G] + at(x - 1, y) + at(x, y - 1) - at(x - 1, y - 1);
  for (int a = 0; a < G; ++a)
    for (int b = 0; b < G; ++b) {
      const int s = at(a + H, b + H) - at(a, b + H) - at(a + H, b) + at(a, b);
      worst = std::max(worst, std::abs(s - n / 4));
    }
  return worst;
}

// What uniform random points of `count` meet: the median worst deviation of
// 9 random sets (SplitMix64, fixed seeds).
double random_bound(size_t count) {
  std::vector<double> worst;
  std::vector<float> xy(2 * count);
  for (uint64_t trial = 0; trial < 9; ++trial) {
    fpo_test::SplitMix64 rng{count * 1000003u + trial};
    for (float& z : xy) z = static_cast<float>(rng.unit());
    worst.push_back(worst_deviation(xy.data(), count));
  }
  std::nth_element(worst.begin(), worst.begin() + 4, worst.end());
  return worst[4];
}

class ShippedStore : public testing::Test {
 protected:
  void SetUp() override { store_ = fpo::Store::open(FPO_DEFAULT_STORE_FILE); }
  fpo::Store store_;
};

// Every spp 1 .. 4096 is served by the default options, from whole sets
// (never a prefix), exact where stored and otherwise the next stored size.
TEST_F(ShippedStore, DefaultSamplerServesEverySpp) {
  for (uint32_t spp = 1; spp <= 4096; spp += spp < 300 ? 1 : 37) {
    const fpo::Sampler sampler(store_, fpo::SamplerOptions(spp).seed_count(1));
    const fpo_sampler_info info = sampler.info();
    uint32_t expected = spp;  // every spp up to 256 is stored, then the powers of two
    if (spp > 256)
      for (expected = 512; expected < spp;) expected *= 2;
    ASSERT_EQ(info.spp, expected) << spp;
    ASSERT_EQ(info.requested_spp, spp);
    ASSERT_EQ(info.n, info.spp) << "spp " << spp << ": whole sets";
    ASSERT_EQ(info.flags & (FPO_SAMPLE_FLAG_PREFIX | FPO_SAMPLE_FLAG_NESTED), 0u) << spp;
    ASSERT_NE(info.flags & FPO_SAMPLE_FLAG_STRATA_ALL, 0u) << spp;
    // n-rooks sets with the stratum-keeping shift at every spp (no XOR).
    ASSERT_EQ(info.flags & FPO_SAMPLE_FLAG_STRATA_XOR, 0u) << spp;
    ASSERT_EQ(sampler.rounded_up(), info.spp != spp);
  }
}

// One table of every spp in `spp` by `method` (NULL: the default): an entry
// per served size, each of whole sets (XOR entries iff fpo-net), and each
// served pattern (4 pixels x 2 dimensions, as fpo_sample_2d() gives it) at
// least as balanced over halves and quarters as random points of its size.
void expect_every_served_size_balanced(const fpo::Store& store, const char* method, const std::vector<uint32_t>& spp,
                                       uint32_t expected_entries) {
  fpo_sampler_options o;
  fpo_sampler_options_init(&o, 1);
  o.method = method;
  size_t words = 0;
  ASSERT_EQ(fpo_store_sample_table(store.handle(), &o, spp.data(), spp.size(), nullptr, 0, &words),
            FPO_BUFFER_TOO_SMALL);
  std::vector<float> table(words);
  ASSERT_EQ(fpo_store_sample_table(store.handle(), &o, spp.data(), spp.size(), table.data(), words, &words), FPO_OK)
      << fpo_store_errmsg(store.handle());
  const uint32_t entries = static_cast<uint32_t>(table[2]);
  ASSERT_EQ(entries, expected_entries);
  const bool nets = method != nullptr && std::string(method) == "fpo-net";
  std::vector<float> xy;
  for (uint32_t e = 0; e < entries; ++e) {
    const fpo_sample_entry entry = fpo_sample_entry_at(table.data(), e);
    ASSERT_EQ(entry.n, entry.spp);
    ASSERT_EQ(entry.flags & FPO_SAMPLE_FLAG_PREFIX, 0u);
    ASSERT_EQ((entry.flags & FPO_SAMPLE_FLAG_STRATA_XOR) != 0, nets && entry.spp >= 2);
    const double bound = std::max(random_bound(entry.spp), 1.0);
    xy.resize(2 * size_t{entry.spp});
    for (uint32_t pattern = 0; pattern < 8; ++pattern) {
      for (uint32_t i = 0; i < entry.spp; ++i)
        fpo_sample_2d(table.data(), e, pattern % 2, pattern / 2 % 2, i, pattern / 4, 0, &xy[2 * i]);
      ASSERT_LE(worst_deviation(xy.data(), entry.spp), bound) << "spp " << entry.spp << ", pattern " << pattern;
    }
  }
}

// Every spp 1 .. 4096 with the default options; the net sets at every
// power of two from 2 to 4096.
TEST_F(ShippedStore, EveryServedSizeIsBalanced) {
  std::vector<uint32_t> spp(4096);
  for (uint32_t i = 0; i < 4096; ++i) spp[i] = i + 1;
  expect_every_served_size_balanced(store_, nullptr, spp, 256u + 4u);  // 1 .. 256, 512, 1024, 2048, 4096
  std::vector<uint32_t> powers;
  for (uint32_t p = 2; p <= 4096; p *= 2) powers.push_back(p);
  expect_every_served_size_balanced(store_, "fpo-net", powers, 12u);
}

// Plain FPO (no strata) is served too, by round-up from the powers of two.
TEST_F(ShippedStore, PlainFpoIsServedByRoundUp) {
  for (uint32_t spp : {1u, 2u, 3u, 16u, 24u, 100u, 300u, 4096u}) {
    const fpo::Sampler sampler(store_, fpo::SamplerOptions(spp).strata(FPO_STRATA_NONE));
    uint32_t pow2 = 1;
    while (pow2 < spp) pow2 *= 2;
    EXPECT_EQ(sampler.spp(), pow2) << spp;
    EXPECT_EQ(sampler.info().n, pow2) << spp;
  }
}

}  // namespace
