// SPDX-License-Identifier: MIT
// fpo generate with the stratified methods and fpo stratification end to
// end: the flags stored per set agree with each method's guarantee.
#include <gtest/gtest.h>

#include "support/cli_runner.h"
#include "support/sql_rows.h"

using fpo_test::query_double;
using fpo_test::run_fpo;
using fpo_test::TempDir;

TEST(StratificationCli, FlagsMatchEachMethodsGuarantee) {
  TempDir dir;
  const std::string store = dir.file("s.fpo");
  for (const char* method : {"fpo", "fpo-nrooks", "fpo-net", "fpo-clamped", "lattice", "sobol-owen", "pmj02"}) {
    const auto run = run_fpo("generate --store " + store + " --n 16,32 --seeds 0 --quiet --method " + method, dir);
    ASSERT_EQ(run.exit_code, 0) << method << ": " << run.err;
  }
  const auto run = run_fpo("stratification --store " + store, dir);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("measured 14 sets"), std::string::npos) << run.out;
  auto flag = [&](const char* method, const char* column) {
    return query_double(store, std::string("SELECT MIN(") + column +
                                   ") FROM set_stratification JOIN point_set "
                                   "USING (set_id) WHERE method = '" +
                                   method + "'");
  };
  for (const char* method : {"fpo-nrooks", "fpo-net", "fpo-clamped", "lattice", "sobol-owen", "pmj02"}) {
    EXPECT_EQ(flag(method, "stratified_x"), 1) << method;
    EXPECT_EQ(flag(method, "stratified_y"), 1) << method;
  }
  for (const char* method : {"fpo-net", "sobol-owen", "pmj02"}) EXPECT_EQ(flag(method, "net"), 1) << method;
  EXPECT_EQ(query_double(store,
                         "SELECT MAX(stratified_x + stratified_y) FROM set_stratification JOIN point_set "
                         "USING (set_id) WHERE method = 'fpo-global'"),
            0);
  EXPECT_EQ(query_double(store, "SELECT COUNT(*) FROM stratification_summary"), 14);
  // A second run measures nothing new.
  const auto again = run_fpo("stratification --store " + store, dir);
  EXPECT_NE(again.out.find("measured 0 sets"), std::string::npos) << again.out;
  // Bad input: one line on stderr, exit 2.
  const auto bad = run_fpo("generate --store " + store + " --n 100 --method fpo-net", dir);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("power of two"), std::string::npos) << bad.err;
  EXPECT_NE(run_fpo("stratification --store " + dir.file("missing.fpo"), dir).exit_code, 0);
}
