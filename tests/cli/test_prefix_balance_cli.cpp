// SPDX-License-Identifier: MIT
// The prefix balance of nested orders end to end: every order the generator
// stores carries the balance of its exported points (prefix_balance.h), the
// sampler serves a nested prefix only within the bound random points meet
// (a greedy order of n = 1024 is refused at spp 600, a lattice-start
// progressive set is served), never serves an unbalanced stored order
// instead, and a version 4 store keeps its data through `fpo upgrade`, which
// measures the orders it had.
#include <fpo/fpo.h>
#include <fpo/sample.h>
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <cstring>
#include <filesystem>
#include <numeric>
#include <string>
#include <vector>

#include "prefix_balance.h"
#include "store/store.h"
#include "support/cli_runner.h"
#include "support/shared_store_suite.h"
#include "support/sql_rows.h"
#include "support/test_helpers.h"

using fpo::detail::kPrefixBalanceBound;
using fpo::detail::PrefixBalance;
using fpo_test::parse_txt;
using fpo_test::query;
using fpo_test::Rows;
using fpo_test::run_fpo;

namespace {

// FPO sets of n = 1024, seeds 0-1, in greedy order, and lattice-start
// progressive sets of n = 1024, seeds 0-1 (about a second in all).
class BalanceStore : public fpo_test::SharedStoreSuite<BalanceStore> {
 protected:
  static void SetUpTestSuite() {
    make_suite_dir("store.sqlite");
    for (const std::string& args :
         {"generate --store " + store_ + " --n 1024 --seeds 0-1 --quiet",
          "order --store " + store_ + " --n 1024 --quiet",
          "generate --store " + store_ +
              " --n 1024 --seeds 0-1 --progressive --progressive-start lattice --prefix-target 0.85 "
              "--relax-passes 15 --quiet"}) {
      const auto run = run_fpo(args, *dir_);
      ASSERT_EQ(run.exit_code, 0) << args << ": " << run.err;
    }
  }
};

// The points of a stored order as `fpo export --progressive` prints them.
std::vector<double> exported_order(const std::string& store, const std::string& set_id, const std::string& method,
                                   const fpo_test::TempDir& dir) {
  const auto run =
      run_fpo("export --store " + store + " --set-id " + set_id + " --progressive --order-method " + method, dir);
  EXPECT_EQ(run.exit_code, 0) << run.err;
  return parse_txt(run.out);
}

struct Served {
  int rc = FPO_OK;
  std::string message;
  fpo_sample_entry entry{};
  std::vector<float> table;
};

// The sampler table of one spp under the prefix rule (no strata).
Served prefix_table(const std::string& path, const char* method, uint32_t spp) {
  Served s;
  fpo_store* store = nullptr;
  EXPECT_EQ(fpo_store_open(path.c_str(), FPO_OPEN_DEFAULT, &store), FPO_OK) << fpo_open_errmsg();
  fpo_sampler_options o;
  fpo_sampler_options_init(&o, spp);
  o.strata = FPO_STRATA_NONE;
  o.missing_spp = FPO_MISSING_SPP_PREFIX;
  o.method = method;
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

void write_blob(const std::string& path, const std::string& sql, const std::string& blob) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  sqlite3_stmt* stmt = nullptr;
  ASSERT_EQ(sqlite3_prepare_v2(db, sql.c_str(), -1, &stmt, nullptr), SQLITE_OK) << sqlite3_errmsg(db);
  sqlite3_bind_blob(stmt, 1, blob.data(), static_cast<int>(blob.size()), SQLITE_TRANSIENT);
  EXPECT_EQ(sqlite3_step(stmt), SQLITE_DONE) << sqlite3_errmsg(db);
  sqlite3_finalize(stmt);
  sqlite3_close(db);
}

}  // namespace

// The stored value is the statistic of the exported order, to the bit.
TEST_F(BalanceStore, EveryStoredOrderCarriesTheBalanceOfItsPoints) {
  const Rows orders = query(store_, "SELECT set_id, method, worst_prefix_balance FROM point_order ORDER BY order_id");
  ASSERT_EQ(orders.size(), 4u);
  for (const auto& o : orders) {
    const std::vector<double> xy = exported_order(store_, o[0], o[1], *dir_);
    ASSERT_EQ(xy.size(), 2048u);
    const uint32_t* as_exported = nullptr;
    EXPECT_EQ(std::stod(o[2]), fpo::detail::prefix_balance(xy.data(), as_exported, 1024).worst()) << o[1];
  }
}

// Greedy orders of FPO sets miss the halves between powers of two: at 600
// points of 1024 by more than random points ever do. The sampler refuses
// them and serves the stored order's prefix, which is balanced.
TEST_F(BalanceStore, AnUnbalancedGreedyOrderIsRefused) {
  const Rows greedy = query(store_, "SELECT set_id, worst_prefix_balance FROM point_order WHERE method = 'greedy'");
  ASSERT_EQ(greedy.size(), 2u);
  for (const auto& g : greedy) {
    EXPECT_GT(std::stod(g[1]), kPrefixBalanceBound);
    const std::vector<double> xy = exported_order(store_, g[0], "greedy", *dir_);
    PrefixBalance at_600;
    for (std::size_t i = 0; i < 600; ++i) at_600.add(xy[2 * i], xy[2 * i + 1]);
    EXPECT_GT(at_600.current(), kPrefixBalanceBound) << "set " << g[0];
  }
  const Served served = prefix_table(store_, "fpo-global", 600);
  ASSERT_EQ(served.rc, FPO_OK) << served.message;
  EXPECT_EQ(served.entry.flags, FPO_SAMPLE_FLAG_PREFIX) << "not NESTED: the stored order";
  EXPECT_EQ(served.entry.n, 1024u);
  ASSERT_EQ(served.entry.sets, 2u);
  for (uint32_t s = 0; s < served.entry.sets; ++s) {
    const float* points = served.table.data() + served.entry.offset + 2 * std::size_t{1024} * s;
    const uint32_t* as_served = nullptr;
    EXPECT_LE(fpo::detail::prefix_balance(points, as_served, 600).worst(), kPrefixBalanceBound);
  }
}

// The lattice start's orders are balanced at every prefix: served nested.
TEST_F(BalanceStore, ABalancedProgressiveOrderIsServed) {
  const Rows rows =
      query(store_, "SELECT worst_prefix_balance FROM point_order WHERE method = 'progressive' ORDER BY order_id");
  ASSERT_EQ(rows.size(), 2u);
  for (const auto& r : rows) EXPECT_LE(std::stod(r[0]), kPrefixBalanceBound);
  const Served served = prefix_table(store_, "fpo-progressive", 600);
  ASSERT_EQ(served.rc, FPO_OK) << served.message;
  EXPECT_EQ(served.entry.flags, FPO_SAMPLE_FLAG_PREFIX | FPO_SAMPLE_FLAG_NESTED);
  EXPECT_EQ(served.entry.sets, 2u);
}

// A set whose stored order is itself the refused greedy order (its points
// rewritten in that order, the order made the identity): no prefix of it is
// served, and the message names the order and what to do.
TEST_F(BalanceStore, AnUnbalancedStoredOrderIsNotServedInstead) {
  fpo_test::TempDir dir;
  const std::string copy = dir.file("greedy-stored.sqlite");
  std::filesystem::copy_file(store_, copy);
  const Rows set = query(copy,
                         "SELECT s.set_id, s.points, o.permutation, o.order_id FROM point_set AS s JOIN point_order "
                         "AS o USING (set_id) WHERE o.method = 'greedy' ORDER BY s.seed LIMIT 1");
  ASSERT_EQ(set.size(), 1u);
  const fpo::gen::PointList points = fpo::gen::decode_points(set[0][1], 1024);
  const fpo::gen::Permutation order = fpo::gen::decode_permutation(set[0][2], 1024);
  fpo::gen::PointList reordered;
  for (const std::uint32_t i : order) reordered.push_back(points[i]);
  fpo::gen::Permutation identity(1024);
  std::iota(identity.begin(), identity.end(), 0u);
  write_blob(copy, "UPDATE point_set SET points = ?1 WHERE set_id = " + set[0][0], fpo::gen::encode_points(reordered));
  write_blob(copy, "UPDATE point_order SET permutation = ?1 WHERE order_id = " + set[0][3],
             fpo::gen::encode_permutation(identity));
  const Served served = prefix_table(copy, "fpo-global", 600);
  EXPECT_EQ(served.rc, FPO_NOT_FOUND);
  EXPECT_NE(served.message.find("'greedy' nested order " + set[0][3]), std::string::npos) << served.message;
  EXPECT_NE(served.message.find("(stored order)"), std::string::npos) << served.message;
  EXPECT_NE(served.message.find("FPO_MISSING_SPP_ROUND_UP"), std::string::npos) << served.message;
  EXPECT_EQ(served.message.find('\n'), std::string::npos) << served.message;
}

// A version 5 store taken back to version 4: without version 5's tables and
// column (what the v5 migration adds).
constexpr const char* kToVersion4 =
    "DROP TABLE screen_keys_set; DROP TABLE screen_keys; "
    "ALTER TABLE point_order DROP COLUMN worst_prefix_balance; PRAGMA user_version = 4; ";

// A version 4 store (the column dropped): the sampler will not guess a
// nested order's balance and names the command that measures it; `fpo
// upgrade` keeps every row and fills the balance with the values a new store
// holds, after which the sampler answers as on the new store. A NULL in a
// version 5 store is treated the same.
TEST_F(BalanceStore, AVersion4StoreIsUpgradedWithItsOrdersMeasured) {
  fpo_test::TempDir dir;
  const std::string v4 = dir.file("v4.sqlite");
  std::filesystem::copy_file(store_, v4);
  fpo_test::execute(v4, kToVersion4);
  const std::string sets = "SELECT * FROM point_set ORDER BY set_id";
  const std::string orders =
      "SELECT order_id, set_id, method, params, generator_version, seconds, created_at, worst_prefix_delta_min, "
      "worst_prefix_delta_avg, permutation FROM point_order ORDER BY order_id";
  const std::string prefixes = "SELECT * FROM order_prefix ORDER BY order_id, m";
  const Rows sets_before = query(v4, sets), orders_before = query(v4, orders), prefixes_before = query(v4, prefixes);
  ASSERT_EQ(orders_before.size(), 4u);

  const Served unknown = prefix_table(v4, "fpo-global", 600);
  EXPECT_EQ(unknown.rc, FPO_NOT_FOUND);
  EXPECT_NE(unknown.message.find("a schema version 4 store"), std::string::npos) << unknown.message;
  EXPECT_NE(unknown.message.find("fpo upgrade --store " + v4), std::string::npos) << unknown.message;

  const auto upgrade = run_fpo("upgrade --store " + v4, dir);
  ASSERT_EQ(upgrade.exit_code, 0) << upgrade.err;
  EXPECT_EQ(query(v4, "PRAGMA user_version"), (Rows{{std::to_string(FPO_STORE_SCHEMA_VERSION)}}));
  EXPECT_EQ(query(v4, sets), sets_before);
  EXPECT_EQ(query(v4, orders), orders_before);
  EXPECT_EQ(query(v4, prefixes), prefixes_before);
  const std::string balances = "SELECT order_id, worst_prefix_balance FROM point_order ORDER BY order_id";
  EXPECT_EQ(query(v4, balances), query(store_, balances));
  const Served upgraded = prefix_table(v4, "fpo-global", 600), fresh = prefix_table(store_, "fpo-global", 600);
  ASSERT_EQ(upgraded.rc, FPO_OK) << upgraded.message;
  EXPECT_EQ(upgraded.entry.flags, fresh.entry.flags);
  EXPECT_EQ(upgraded.table, fresh.table);

  fpo_test::execute(v4, "UPDATE point_order SET worst_prefix_balance = NULL");
  const Served null_balance = prefix_table(v4, "fpo-progressive", 600);
  EXPECT_EQ(null_balance.rc, FPO_NOT_FOUND);
  EXPECT_NE(null_balance.message.find("worst_prefix_balance is NULL"), std::string::npos) << null_balance.message;
  ASSERT_EQ(run_fpo("upgrade --store " + v4, dir).exit_code, 0);
  EXPECT_EQ(query(v4, balances), query(store_, balances));
}

// A damaged order does not stop the upgrade: it keeps a NULL (its lookups
// report the damage), the others are measured.
TEST_F(BalanceStore, AnUpgradeLeavesADamagedOrderUnmeasured) {
  fpo_test::TempDir dir;
  const std::string v4 = dir.file("v4-damaged.sqlite");
  std::filesystem::copy_file(store_, v4);
  fpo_test::execute(v4, std::string(kToVersion4) + "UPDATE point_order SET permutation = x'0102' WHERE order_id = 1;");
  const auto upgrade = run_fpo("upgrade --store " + v4, dir);
  ASSERT_EQ(upgrade.exit_code, 0) << upgrade.err;
  const std::string balances = "SELECT order_id, worst_prefix_balance FROM point_order ORDER BY order_id";
  Rows expected = query(store_, balances);
  ASSERT_EQ(expected.size(), 4u);
  expected[0][1] = "";  // NULL
  EXPECT_EQ(query(v4, balances), expected);
}

// The orders a jobs file stores (a progressive group) carry it as well.
TEST(PrefixBalanceCli, AJobsFileStoresTheBalanceOfItsOrders) {
  fpo_test::TempDir dir;
  const std::string store = dir.file("jobs.sqlite"), jobs = dir.file("jobs.json");
  fpo_test::write_file(jobs, R"({"groups": [{"n": [64], "seeds": "0-1", "progressive": true, "relax-passes": 5}]})");
  const auto run = run_fpo("generate --store " + store + " --jobs-file " + jobs + " --quiet", dir);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const Rows orders = query(store, "SELECT set_id, method, worst_prefix_balance FROM point_order ORDER BY order_id");
  ASSERT_EQ(orders.size(), 2u);
  for (const auto& o : orders) {
    const std::vector<double> xy = exported_order(store, o[0], o[1], dir);
    ASSERT_EQ(xy.size(), 128u);
    const uint32_t* as_exported = nullptr;
    EXPECT_EQ(std::stod(o[2]), fpo::detail::prefix_balance(xy.data(), as_exported, 64).worst());
  }
}

// fpo merge carries the balance with the order, and measures a shard's NULL.
TEST_F(BalanceStore, AMergeKeepsOrMeasuresTheBalance) {
  fpo_test::TempDir dir;
  const std::string shard = dir.file("shard.sqlite"), target = dir.file("target.sqlite");
  std::filesystem::copy_file(store_, shard);
  fpo_test::execute(shard, "UPDATE point_order SET worst_prefix_balance = NULL WHERE method = 'greedy'");
  const auto merge = run_fpo("merge --into " + target + " " + shard, dir);
  ASSERT_EQ(merge.exit_code, 0) << merge.err;
  const std::string balances =
      "SELECT s.method, s.seed, o.method, o.worst_prefix_balance FROM point_order AS o JOIN point_set AS s "
      "USING (set_id) ORDER BY 1, 2, 3";
  const Rows expected = query(store_, balances);
  ASSERT_EQ(expected.size(), 4u);
  EXPECT_EQ(query(target, balances), expected);
}
