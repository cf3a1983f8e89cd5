// SPDX-License-Identifier: MIT
// The sampler's prefix rule against the prefix balance (fpo.h, "Missing
// spp"): a nested order is served only when every seed's chosen order has a
// stored worst_prefix_balance within kPrefixBalanceBound; above it the
// stored order serves, measured when the table is built, and fails when it
// is unbalanced too; an unknown balance (NULL, a version 4 store) fails
// naming fpo upgrade.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "fpo/fpo.h"
#include "fpo/sample.h"
#include "prefix_balance.h"
#include "support/runtime_store_builder.h"
#include "support/sql_rows.h"
#include "support/test_helpers.h"

namespace {

using fpo::detail::kPrefixBalanceBound;

constexpr uint32_t kN = 64, kSpp = 40;

// One point in each cell of the 8 x 8 grid (at a hashed place inside it),
// listed in a shuffled order: every prefix is a random subset of a
// stratified set, balanced as random points are or better.
std::vector<double> stratified_points(uint64_t seed) {
  const std::vector<double> jitter = fpo_rt::points_for(kN, seed);
  const std::vector<uint32_t> order = fpo_rt::permutation_for(kN, seed);
  std::vector<double> xy(2 * kN);
  for (uint32_t i = 0; i < kN; ++i) {
    const uint32_t cell = order[i];
    xy[2 * i] = (cell % 8 + jitter[2 * i]) / 8;
    xy[2 * i + 1] = (cell / 8 + jitter[2 * i + 1]) / 8;
  }
  return xy;
}

// The same points sorted by x: every prefix crowds the left of the square.
std::vector<double> swept_points(uint64_t seed) {
  std::vector<double> xy = stratified_points(seed);
  std::vector<std::pair<double, double>> pairs;
  for (uint32_t i = 0; i < kN; ++i) pairs.emplace_back(xy[2 * i], xy[2 * i + 1]);
  std::sort(pairs.begin(), pairs.end());
  for (uint32_t i = 0; i < kN; ++i) xy[2 * i] = pairs[i].first, xy[2 * i + 1] = pairs[i].second;
  return xy;
}

struct Served {
  int rc = FPO_OK;
  std::string message;
  fpo_sample_entry entry{};
  std::vector<float> table;
};

Served prefix_table(const std::string& path, uint32_t spp = kSpp, uint32_t k = 1) {
  Served s;
  fpo_store* store = nullptr;
  EXPECT_EQ(fpo_store_open(path.c_str(), FPO_OPEN_DEFAULT, &store), FPO_OK) << fpo_open_errmsg();
  fpo_sampler_options o;
  fpo_sampler_options_init(&o, spp);
  o.strata = FPO_STRATA_NONE;
  o.missing_spp = FPO_MISSING_SPP_PREFIX;
  o.method = "fpo-global";
  o.subset_count = k;
  std::size_t words = 0;
  s.rc = fpo_store_sample_table(store, &o, &spp, 1, nullptr, 0, &words);
  if (s.rc == FPO_BUFFER_TOO_SMALL) {
    s.table.resize(words);
    s.rc = fpo_store_sample_table(store, &o, &spp, 1, s.table.data(), words, &words);
    if (s.rc == FPO_OK) s.entry = fpo_sample_entry_at(s.table.data(), 0);
  }
  if (s.rc != FPO_OK) s.message = fpo_store_errmsg(store);
  fpo_store_close(store);
  return s;
}

class PrefixBalanceRule : public testing::Test {
 protected:
  // Two seeds of n = 64, each with a greedy-named order of the given stored
  // balances ("NULL" for none), the sets' points from `points`.
  // With split_k >= 2 each set also has a partition into split_k (the
  // identity permutation: subset j is the points j m .. (j + 1) m - 1).
  std::string make_store(const std::vector<std::string>& balances,
                         std::vector<double> (*points)(uint64_t) = stratified_points, uint32_t split_k = 0) {
    const std::string path = dir_.file("store-" + std::to_string(++stores_) + ".fpo");
    fpo_rt::StoreBuilder b(path);
    std::vector<uint32_t> identity(kN);
    for (uint32_t i = 0; i < kN; ++i) identity[i] = i;
    for (uint64_t seed = 0; seed < balances.size(); ++seed) {
      const int64_t set = b.add_points(points(seed), static_cast<int64_t>(seed));
      if (split_k >= 2) b.add_partition(set, split_k, "greedy", 0.5, identity);
      if (balances[seed].empty()) continue;
      const int64_t order = b.add_order(set, "greedy", 0.7, fpo_rt::permutation_for(kN, seed + 5));
      b.exec("UPDATE point_order SET worst_prefix_balance = " + balances[seed] +
             " WHERE order_id = " + std::to_string(order));
    }
    return path;
  }
  fpo_test::TempDir dir_;
  int stores_ = 0;
};

}  // namespace

TEST_F(PrefixBalanceRule, AnOrderWithinTheBoundIsServedNested) {
  for (const char* balance : {"2.0", "5.0"}) {  // the bound itself is within
    const Served s = prefix_table(make_store({balance, balance}));
    ASSERT_EQ(s.rc, FPO_OK) << s.message;
    EXPECT_EQ(s.entry.flags, FPO_SAMPLE_FLAG_PREFIX | FPO_SAMPLE_FLAG_NESTED) << balance;
    EXPECT_EQ(s.entry.sets, 2u);
  }
}

// One seed's order above the bound refuses the nested entry: the stored
// order serves every seed, its prefixes balanced.
TEST_F(PrefixBalanceRule, AnOrderAboveTheBoundIsRefusedForTheStoredOrder) {
  const std::string path = make_store({"2.0", "5.01"});
  const Served s = prefix_table(path);
  ASSERT_EQ(s.rc, FPO_OK) << s.message;
  EXPECT_EQ(s.entry.flags, FPO_SAMPLE_FLAG_PREFIX);
  ASSERT_EQ(s.entry.sets, 2u);
  for (uint64_t seed = 0; seed < 2; ++seed) {
    const std::vector<double> stored = stratified_points(seed);
    for (uint32_t i = 0; i < 2 * kN; ++i)
      ASSERT_EQ(s.table[s.entry.offset + 2 * kN * seed + i], static_cast<float>(stored[i])) << seed;
    const float* served = &s.table[s.entry.offset + 2 * kN * seed];
    const uint32_t* as_served = nullptr;
    EXPECT_LE(fpo::detail::prefix_balance(served, as_served, kSpp).worst(), kPrefixBalanceBound);
  }
}

// Sets stored swept along x: their stored order is no prefix to serve
// either, with or without a (refused) order, whole sets or split in two.
TEST_F(PrefixBalanceRule, AnUnbalancedStoredOrderIsNeverServed) {
  const Served refused = prefix_table(make_store({"9.5", "9.5"}, swept_points));
  EXPECT_EQ(refused.rc, FPO_NOT_FOUND);
  EXPECT_NE(refused.message.find("(stored order)"), std::string::npos) << refused.message;
  EXPECT_NE(refused.message.find("'greedy' nested order 1 misses a half or quarter by 9.50"), std::string::npos)
      << refused.message;
  EXPECT_NE(refused.message.find("FPO_MISSING_SPP_ROUND_UP"), std::string::npos) << refused.message;
  const Served plain = prefix_table(make_store({"", ""}, swept_points));
  EXPECT_EQ(plain.rc, FPO_NOT_FOUND);
  EXPECT_NE(plain.message.find("set 0 of the sets of 64 points"), std::string::npos) << plain.message;
  // As subsets: the first 28 of a 32-point subset (all in the left half).
  const Served subsets = prefix_table(make_store({"", ""}, swept_points, 2), 28, 2);
  EXPECT_EQ(subsets.rc, FPO_NOT_FOUND);
  EXPECT_NE(subsets.message.find("subset 0 of the sets of 64 points split into 2"), std::string::npos)
      << subsets.message;
  // Rounded up instead, the whole sets serve.
  EXPECT_EQ(prefix_table(make_store({"", ""}, swept_points), kN).rc, FPO_OK);
}

TEST_F(PrefixBalanceRule, AnUnknownBalanceNamesFpoUpgrade) {
  const std::string path = make_store({"NULL", "2.0"});
  const Served null_balance = prefix_table(path);
  EXPECT_EQ(null_balance.rc, FPO_NOT_FOUND);
  EXPECT_NE(null_balance.message.find("worst_prefix_balance is NULL"), std::string::npos) << null_balance.message;
  EXPECT_NE(null_balance.message.find("fpo upgrade --store " + path), std::string::npos) << null_balance.message;
  fpo_test::execute(path, "ALTER TABLE point_order DROP COLUMN worst_prefix_balance; PRAGMA user_version = 4");
  const Served v4 = prefix_table(path);
  EXPECT_EQ(v4.rc, FPO_NOT_FOUND);
  EXPECT_NE(v4.message.find("a schema version 4 store"), std::string::npos) << v4.message;
  EXPECT_EQ(v4.message.find('\n'), std::string::npos) << v4.message;
  // The nested lookup itself is unchanged: it serves the order.
  fpo_store* store = nullptr;
  ASSERT_EQ(fpo_store_open(path.c_str(), FPO_OPEN_DEFAULT, &store), FPO_OK);
  fpo_query q;
  fpo_query_init(&q, kN);
  q.nested = 1;
  fpo_set* set = nullptr;
  EXPECT_EQ(fpo_store_lookup(store, &q, &set), FPO_OK) << fpo_store_errmsg(store);
  fpo_set_release(set);
  fpo_store_close(store);
}

// A balance that is not a number >= 0 is damage.
TEST_F(PrefixBalanceRule, AMalformedBalanceIsCorrupt) {
  for (const char* bad : {"'high'", "-1", "x'00'"}) {
    const Served s = prefix_table(make_store({bad, bad}));
    EXPECT_EQ(s.rc, FPO_CORRUPT) << bad;
    EXPECT_NE(s.message.find("worst_prefix_balance is not a number >= 0"), std::string::npos) << s.message;
  }
}
