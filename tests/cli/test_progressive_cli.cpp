// SPDX-License-Identifier: MIT
// Nested orders end to end: `fpo order` and `fpo generate --progressive`
// store them with prefix statistics equal to brute force on the exported
// prefixes, `fpo export --progressive` prints the nested order, the runtime
// serves it (fpo_query.nested), and bad requests exit 2 leaving the store
// byte for byte as it was.
#include <fpo/fpo.h>
#include <fpo/sample.h>
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>

#include "order/nested_order.h"
#include "store/store.h"
#include "support/brute_force.h"
#include "support/cli_runner.h"
#include "support/shared_store_suite.h"
#include "support/sql_rows.h"
#include "support/test_helpers.h"

using fpo_test::parse_txt;
using fpo_test::query;
using fpo_test::read_file;
using fpo_test::Rows;
using fpo_test::run_fpo;
using fpo_test::TempDir;

namespace {

// Sets of n = 64 and 128, seeds 0-1, with greedy and halving orders, and
// progressive sets of n = 64, seeds 0-1.
class OrderStore : public fpo_test::SharedStoreSuite<OrderStore> {
 protected:
  static void SetUpTestSuite() {
    make_suite_dir("store.sqlite");
    for (const std::string& args :
         {"generate --store " + store_ + " --n 64,128 --seeds 0-1 --quiet",
          "order --store " + store_ + " --n 64,128 --quiet",
          "order --store " + store_ + " --n 64,128 --order-method halving --quiet",
          "generate --store " + store_ + " --n 64 --seeds 0-1 --progressive --relax-passes 10 --quiet"}) {
      const auto run = run_fpo(args, *dir_);
      ASSERT_EQ(run.exit_code, 0) << args << ": " << run.err;
    }
  }
};

}  // namespace

TEST_F(OrderStore, OneOrderPerSetAndMethod) {
  const Rows counts = query(store_,
                            "SELECT s.method, s.n, o.method, count(*) FROM point_order AS o JOIN point_set AS s "
                            "USING (set_id) GROUP BY 1, 2, 3 ORDER BY 1, 2, 3");
  const Rows expected = {{"fpo-global", "64", "greedy", "2"},
                         {"fpo-global", "64", "halving", "2"},
                         {"fpo-global", "128", "greedy", "2"},
                         {"fpo-global", "128", "halving", "2"},
                         {"fpo-progressive", "64", "progressive", "2"}};
  EXPECT_EQ(counts, expected);
  const auto again = run_fpo("order --store " + store_ + " --n 128", *dir_);
  EXPECT_EQ(again.exit_code, 0);
  EXPECT_NE(again.out.find("0 orders written"), std::string::npos) << again.out;
}

TEST_F(OrderStore, StoredPrefixStatisticsEqualBruteForceOnTheExportedOrder) {
  const Rows orders = query(store_,
                            "SELECT o.order_id, s.set_id, s.n, o.method, o.worst_prefix_delta_min, "
                            "o.worst_prefix_delta_avg FROM point_order AS o JOIN point_set AS s USING (set_id)");
  ASSERT_EQ(orders.size(), 10u);
  for (const auto& o : orders) {
    const auto n = static_cast<std::size_t>(std::stoul(o[2]));
    const auto exported =
        run_fpo("export --store " + store_ + " --set-id " + o[1] + " --progressive --order-method " + o[3], *dir_);
    ASSERT_EQ(exported.exit_code, 0) << exported.err;
    const std::vector<double> xy = parse_txt(exported.out);
    ASSERT_EQ(xy.size(), 2 * n);
    const Rows prefixes = query(store_,
                                "SELECT m, d_min, delta_min, d_avg, delta_avg FROM order_prefix WHERE "
                                "order_id = " +
                                    o[0] + " ORDER BY m");
    ASSERT_EQ(prefixes.size(), static_cast<std::size_t>(std::log2(static_cast<double>(n))));  // 2, 4, ..., n
    double worst_min = 1e300, worst_avg = 1e300;
    for (const auto& p : prefixes) {
      const auto m = static_cast<std::size_t>(std::stoul(p[0]));
      const auto brute = fpo_test::brute_force_quality(xy.data(), m);
      const double d_max = fpo_test::brute_d_max(m);
      EXPECT_DOUBLE_EQ(std::stod(p[1]), brute.d_min) << o[3] << " m=" << m;
      EXPECT_NEAR(std::stod(p[2]), brute.d_min / d_max, 1e-14);
      EXPECT_NEAR(std::stod(p[3]), brute.d_avg, 1e-15);
      EXPECT_NEAR(std::stod(p[4]), brute.d_avg / d_max, 1e-14);
      if (m >= 16) {
        worst_min = std::min(worst_min, brute.d_min / d_max);
        worst_avg = std::min(worst_avg, brute.d_avg / d_max);
      }
    }
    EXPECT_NEAR(std::stod(o[4]), worst_min, 1e-14);
    EXPECT_NEAR(std::stod(o[5]), worst_avg, 1e-14);
  }
  // The view answers per (set, order method, m).
  const Rows view = query(store_, "SELECT count(*), min(m), max(m) FROM prefix_quality WHERE order_method = 'greedy'");
  EXPECT_EQ(view, (Rows{{"26", "2", "128"}}));  // 2 seeds x (6 prefixes of 64 + 7 of 128)
}

TEST_F(OrderStore, ExportPrintsThePointsInOrder) {
  const Rows row = query(store_,
                         "SELECT s.set_id, s.points, o.permutation FROM point_order AS o JOIN point_set AS s "
                         "USING (set_id) WHERE s.n = 128 AND s.seed = 1 AND o.method = 'halving'");
  ASSERT_EQ(row.size(), 1u);
  const fpo::gen::PointList points = fpo::gen::decode_points(row[0][1], 128);
  const fpo::gen::Permutation order = fpo::gen::decode_permutation(row[0][2], 128);
  const auto run =
      run_fpo("export --store " + store_ + " --n 128 --stored-seed 1 --progressive --order-method halving", *dir_);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::vector<double> xy = parse_txt(run.out);
  ASSERT_EQ(xy.size(), 256u);
  for (std::size_t i = 0; i < 128; ++i) {
    EXPECT_EQ(xy[2 * i], points[order[i]].x);
    EXPECT_EQ(xy[2 * i + 1], points[order[i]].y);
  }
  const auto json = run_fpo("export --store " + store_ + " --n 64 --stored-seed 0 --progressive --format json", *dir_);
  ASSERT_EQ(json.exit_code, 0);
  EXPECT_NE(json.out.find("\"method\":\"fpo-progressive\",\"n\":64,\"seed\":0,\"order_method\":\"progressive\""),
            std::string::npos)
      << json.out.substr(0, 200);
}

TEST_F(OrderStore, ProgressiveSetsAreDeterministic) {
  TempDir other;
  const std::string copy = other.file("again.sqlite");
  ASSERT_EQ(run_fpo("generate --store " + copy + " --n 64 --seeds 0 --progressive --relax-passes 10 --quiet", other)
                .exit_code,
            0);
  const Rows a = query(store_, "SELECT points, params FROM point_set WHERE method = 'fpo-progressive' AND seed = 0");
  const Rows b = query(copy, "SELECT points, params FROM point_set WHERE method = 'fpo-progressive'");
  ASSERT_EQ(a.size(), 1u);
  EXPECT_EQ(a, b);
  EXPECT_NE(a[0][1].find("\"progressive\":{\"prefix-target\":0.80000000000000004"), std::string::npos) << a[0][1];
}

TEST_F(OrderStore, RuntimeServesTheNestedOrder) {
  fpo_store* store = nullptr;
  ASSERT_EQ(fpo_store_open(store_.c_str(), FPO_OPEN_DEFAULT, &store), FPO_OK) << fpo_open_errmsg();
  fpo_query q;
  fpo_query_init(&q, 64);
  q.nested = 1;
  fpo_set* set = nullptr;
  ASSERT_EQ(fpo_store_lookup(store, &q, &set), FPO_OK) << fpo_store_errmsg(store);
  // The best worst prefix among the seed's orders: the progressive set's.
  EXPECT_STREQ(fpo_set_order_method(set), "progressive");
  EXPECT_STREQ(fpo_set_method(set), "fpo-progressive");
  const auto exported = run_fpo("export --store " + store_ + " --n 64 --stored-seed 0 --progressive", *dir_);
  const std::vector<double> xy = parse_txt(exported.out);
  ASSERT_EQ(xy.size(), 128u);
  for (std::size_t i = 0; i < 128; ++i) EXPECT_EQ(fpo_set_points(set)[i], xy[i]);
  fpo_set_release(set);

  q.order_method = "greedy";
  q.seed_index = 1;
  ASSERT_EQ(fpo_store_lookup(store, &q, &set), FPO_OK) << fpo_store_errmsg(store);
  EXPECT_STREQ(fpo_set_order_method(set), "greedy");
  const auto greedy =
      run_fpo("export --store " + store_ + " --n 64 --stored-seed 1 --progressive --order-method greedy", *dir_);
  const std::vector<double> gxy = parse_txt(greedy.out);
  ASSERT_EQ(gxy.size(), 128u);
  for (std::size_t i = 0; i < 128; ++i) EXPECT_EQ(fpo_set_points(set)[i], gxy[i]);
  fpo_set_release(set);

  // A missing n is a prefix of the next larger nested set only when asked.
  fpo_query_init(&q, 32);
  q.nested = 1;
  EXPECT_EQ(fpo_store_lookup(store, &q, &set), FPO_ORDER_NOT_FOUND);
  EXPECT_EQ(set, nullptr);
  EXPECT_NE(std::string(fpo_store_errmsg(store)).find("fpo order"), std::string::npos);
  q.missing_n = FPO_MISSING_N_NEAREST_ABOVE;
  ASSERT_EQ(fpo_store_lookup(store, &q, &set), FPO_OK) << fpo_store_errmsg(store);
  EXPECT_EQ(fpo_set_size(set), 64u);
  EXPECT_STREQ(fpo_set_order_method(set), "progressive");
  fpo_set_release(set);

  fpo_query_init(&q, 128);
  q.nested = 1;
  q.order_method = "progressive";
  EXPECT_EQ(fpo_store_lookup(store, &q, &set), FPO_ORDER_NOT_FOUND);
  q.order_method = nullptr;
  q.subset_count = 2;
  EXPECT_EQ(fpo_store_lookup(store, &q, &set), FPO_INVALID_ARGUMENT);
  // Without nested the stored order, as before.
  fpo_query_init(&q, 64);
  ASSERT_EQ(fpo_store_lookup(store, &q, &set), FPO_OK);
  EXPECT_STREQ(fpo_set_order_method(set), "");
  fpo_set_release(set);
  EXPECT_STREQ(fpo_errstr(FPO_ORDER_NOT_FOUND), "nested order not found");
  fpo_store_close(store);
}

double prefix_delta_min(const float* xy, std::size_t m) {
  const std::vector<double> points(xy, xy + 2 * m);
  fpo_quality q{};
  EXPECT_EQ(fpo_measure(points.data(), m, &q, nullptr), FPO_OK);
  return q.delta_min;
}

// The missing spp rule serves a prefix of the next larger sets in their
// nested order when they have one: the same points as the nested lookup,
// and a prefix much better spaced than the bound any subset keeps.
TEST_F(OrderStore, SamplerServesMissingSppAsANestedPrefix) {
  fpo_store* store = nullptr;
  ASSERT_EQ(fpo_store_open(store_.c_str(), FPO_OPEN_DEFAULT, &store), FPO_OK) << fpo_open_errmsg();
  // Any m of n points keep delta_X >= delta_X(n) sqrt(m / n): the order
  // matters for small m / n.
  for (const std::uint32_t spp : {12u, 16u}) {
    const std::uint32_t n = 64;
    fpo_sampler_options o;
    fpo_sampler_options_init(&o, spp);
    o.strata = FPO_STRATA_NONE;  // a prefix for the spp the sets lack
    o.missing_spp = FPO_MISSING_SPP_PREFIX;
    o.method = "fpo-global";  // one method per sampler (the store also holds fpo-progressive sets)
    fpo_sampler* sampler = nullptr;
    ASSERT_EQ(fpo_sampler_create(store, &o, &sampler), FPO_OK) << fpo_store_errmsg(store);
    fpo_sampler_info info{};
    ASSERT_EQ(fpo_sampler_get_info(sampler, &info), FPO_OK);
    EXPECT_EQ(info.n, n);
    EXPECT_EQ(info.flags, FPO_SAMPLE_FLAG_PREFIX | FPO_SAMPLE_FLAG_NESTED) << "spp " << spp;
    EXPECT_EQ(info.sets, 2u);  // seeds 0 and 1 have orders
    const float* table = nullptr;
    std::size_t words = 0;
    ASSERT_EQ(fpo_sampler_table(sampler, &table, &words), FPO_OK);
    const fpo_sample_entry entry = fpo_sample_entry_at(table, 0);
    EXPECT_EQ(entry.flags, info.flags);
    for (std::uint32_t seed_index = 0; seed_index < info.sets; ++seed_index) {
      const float* served = table + entry.offset + 2 * std::size_t{seed_index} * n;
      fpo_query q;
      fpo_query_init(&q, n);
      q.nested = 1;
      q.seed_index = seed_index;
      q.method = o.method;
      fpo_set* nested = nullptr;
      ASSERT_EQ(fpo_store_lookup(store, &q, &nested), FPO_OK) << fpo_store_errmsg(store);
      EXPECT_EQ(std::memcmp(served, fpo_set_points_f32(nested), 2 * std::size_t{n} * sizeof(float)), 0)
          << "spp " << spp << " seed index " << seed_index;
      fpo_set_release(nested);
      const double served_delta = prefix_delta_min(served, spp);
      // Measured: 0.67 (12) and 0.64-0.66 (16), against the bound
      // 0.93 sqrt(m / n) that any subset of these sets keeps (0.40, 0.47).
      EXPECT_GT(served_delta, 0.6) << "spp " << spp << " seed index " << seed_index;
      EXPECT_GT(served_delta, 0.93 * std::sqrt(double(spp) / n) + 0.15)
          << "spp " << spp << " seed index " << seed_index;
    }
    fpo_sampler_destroy(sampler);
  }

  // An exact spp keeps the stored order; a table of both holds both orders.
  const std::uint32_t spp_list[] = {32, 64};
  fpo_sampler_options o;
  fpo_sampler_options_init(&o, 32);
  o.strata = FPO_STRATA_NONE;
  o.missing_spp = FPO_MISSING_SPP_PREFIX;
  std::size_t words = 0;
  ASSERT_EQ(fpo_store_sample_table(store, &o, spp_list, 2, nullptr, 0, &words), FPO_BUFFER_TOO_SMALL);
  std::vector<float> table(words);
  ASSERT_EQ(fpo_store_sample_table(store, &o, spp_list, 2, table.data(), table.size(), &words), FPO_OK);
  const fpo_sample_entry prefix = fpo_sample_entry_at(table.data(), 0), exact = fpo_sample_entry_at(table.data(), 1);
  EXPECT_EQ(prefix.flags, FPO_SAMPLE_FLAG_PREFIX | FPO_SAMPLE_FLAG_NESTED);
  EXPECT_EQ(exact.flags, 0u);
  EXPECT_EQ(prefix.n, 64u);
  EXPECT_EQ(exact.n, 64u);
  EXPECT_NE(prefix.offset, exact.offset);
  fpo_set* stored = nullptr;
  ASSERT_EQ(fpo_store_find(store, nullptr, 64, 0, &stored), FPO_OK);
  EXPECT_EQ(std::memcmp(table.data() + exact.offset, fpo_set_points_f32(stored), 128 * sizeof(float)), 0);
  fpo_set_release(stored);
  fpo_store_close(store);
}

// The lattice start: no FPO stage, its own params, the same order storage.
TEST(ProgressiveLatticeCli, StoresTheRelaxedLatticeWithItsOrder) {
  TempDir dir;
  const std::string store = dir.file("lattice.sqlite");
  const std::string args = "generate --store " + store +
                           " --n 64,128 --seeds 0 --progressive --progressive-start lattice --relax-passes 10 "
                           "--prefix-target 0.85 --quiet";
  const auto run = run_fpo(args, dir);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const Rows rows = query(store,
                          "SELECT s.method, s.params, o.method, o.worst_prefix_delta_min, s.delta_min FROM point_set s "
                          "JOIN point_order o USING (set_id) WHERE s.n = 64");
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0][0], "fpo-progressive");
  EXPECT_EQ(rows[0][1],
            "{\"progressive\":{\"prefix-target\":0.84999999999999998,\"full-target\":0.90000000000000002,"
            "\"passes\":10,\"spread-passes\":0,\"start\":\"lattice\",\"jitter\":0.20000000000000001}}");
  EXPECT_EQ(rows[0][2], "progressive");
  EXPECT_GT(std::stod(rows[0][3]), 0.75);  // the worst prefix m >= 16, the whole set included
  EXPECT_GT(std::stod(rows[0][4]), 0.85);
  // Stored again: skipped; exported in its order.
  EXPECT_NE(run_fpo(args, dir).out.find("skipped 2"), std::string::npos);
  const auto exported = run_fpo("export --store " + store + " --n 64 --stored-seed 0 --progressive", dir);
  EXPECT_EQ(exported.exit_code, 0) << exported.err;
  EXPECT_EQ(parse_txt(exported.out).size(), 128u);

  const std::vector<std::pair<std::string, std::string>> bad = {
      {"--n 48 --progressive --progressive-start lattice", "needs n a power of two >= 4 (got 48)"},
      {"--n 64 --progressive --progressive-start grid", "unknown progressive start 'grid'"},
      {"--n 64 --progressive --lattice-jitter 0.2", "--lattice-jitter applies to --progressive-start lattice only"},
      {"--n 64 --progressive --progressive-start lattice --lattice-jitter 2", "--lattice-jitter must lie in [0, 1]"},
      {"--n 128 --progressive --progressive-start lattice --variant local", "does not apply to --progressive-start"},
      {"--n 64 --progressive-start lattice", "--progressive-start applies to --progressive only"},
  };
  const std::string before = read_file(store);
  for (const auto& [options, message] : bad) {
    const auto refused = run_fpo("generate --store " + store + " " + options, dir);
    EXPECT_EQ(refused.exit_code, 2) << options;
    EXPECT_NE(refused.err.find(message), std::string::npos) << options << ": " << refused.err;
  }
  EXPECT_TRUE(read_file(store) == before);
}

TEST_F(OrderStore, BadRequestsExitTwoAndLeaveTheStoreAsItWas) {
  const std::string before = read_file(store_);
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"order --store " + store_ + " --n 99", "no set with n = 99"},
      {"order --store " + store_ + " --n 64 --order-method progressive", "fpo generate --progressive"},
      {"order --store " + store_ + " --n 64 --order-method spiral", "unknown order method 'spiral'"},
      {"order --store " + store_ + " --n 1", "n must be at least 2"},
      {"order --store " + store_, "--n"},
      {"export --store " + store_ + " --n 64 --stored-seed 0 --progressive --subsets 2",
       "either --progressive or --subsets"},
      {"export --store " + store_ + " --n 64 --stored-seed 0 --order-method greedy",
       "--order-method needs --progressive"},
      {"export --store " + store_ +
           " --n 64 --stored-seed 0 --method fpo-global --progressive --order-method progressive",
       "no set with"},
      {"generate --store " + store_ + " --n 64 --method random --progressive",
       "--progressive applies to --method fpo only"},
      {"generate --store " + store_ + " --n 64 --prefix-target 0.8", "--prefix-target applies to --progressive only"},
      {"generate --store " + store_ + " --n 64 --progressive --full-target 0", "--full-target must lie in"},
  };
  for (const auto& [args, message] : cases) {
    const auto run = run_fpo(args, *dir_);
    EXPECT_EQ(run.exit_code, 2) << args;
    EXPECT_NE(run.err.find(message), std::string::npos) << args << ": " << run.err;
    EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << args << ": " << run.err;
  }
  EXPECT_TRUE(read_file(store_) == before);
  // A set without an order: exit 2 naming the fix.
  TempDir other;
  const std::string plain = other.file("plain.sqlite");
  ASSERT_EQ(run_fpo("generate --store " + plain + " --n 32 --quiet", other).exit_code, 0);
  const auto none = run_fpo("export --store " + plain + " --n 32 --stored-seed 0 --progressive", other);
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_NE(none.err.find("no set with"), std::string::npos) << none.err;
  const auto by_id = run_fpo("export --store " + plain + " --set-id 1 --progressive", other);
  EXPECT_EQ(by_id.exit_code, 2);
  EXPECT_NE(by_id.err.find("fpo order"), std::string::npos) << by_id.err;
}
