// SPDX-License-Identifier: MIT
// Small n through the command: the store records passes, restarts and the
// stop reason of every set as generate_set makes it; bad restart parameters
// are refused (docs/internals/small-n.md).
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>

#include "methods/set_method.h"
#include "store/store.h"
#include "support/cli_runner.h"
#include "support/test_helpers.h"

using namespace fpo::gen;

namespace {

MethodOptions default_fpo() { return MethodOptions{}; }

}  // namespace

TEST(SmallNCli, StoreRecordsPassesRestartsAndStopReason) {
  fpo_test::TempDir dir;
  const std::string store = dir.file("s.sqlite");
  // n = 48, seeds 0-15: some need restarts (see RestartsContinueRunsThatStopShort).
  const auto run = fpo_test::run_fpo("generate --store " + store + " --n 48,3 --seeds 0-15 --quiet", dir);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const Store opened = Store::open(store, Store::Mode::ReadOnly);
  int with_restarts = 0;
  for (const SetRecord& listed : opened.list()) {
    const auto record = opened.find(listed.set_id);
    ASSERT_TRUE(record.has_value());
    EXPECT_LE(record->best_attempt, record->restarts);
    if (record->n == 48) {
      EXPECT_EQ(record->stop_reason, "mindist");
      EXPECT_GE(record->quality.delta_min, 0.925);
      with_restarts += record->restarts > 0 ? 1 : 0;
      // The stored set is the one generate_set makes.
      const GeneratedSet again = generate_set(default_fpo(), 48, record->seed);
      EXPECT_EQ(again.points, record->points);
      EXPECT_EQ(again.restarts, record->restarts);
      EXPECT_EQ(again.best_attempt, record->best_attempt);
      EXPECT_EQ(again.passes, record->passes);
    } else {
      EXPECT_EQ(record->stop_reason, "restart-budget");
      EXPECT_GT(record->restarts, 0u);
    }
  }
  EXPECT_GT(with_restarts, 0);
}

TEST(SmallNCli, BadRestartParametersAreRefused) {
  fpo_test::TempDir dir;
  const std::string store = dir.file("s.sqlite");
  for (const char* bad : {"--restarts -1", "--restarts x", "--restarts 100001", "--stall-passes 0", "--restart-shake 0",
                          "--restart-shake 2.5", "--restart-shake nan", "--method random --restarts 3",
                          "--stop-converged 1e-9 --stall-passes 5"}) {
    const auto run = fpo_test::run_fpo("generate --store " + store + " --n 16 " + bad, dir);
    EXPECT_EQ(run.exit_code, 2) << bad;
    EXPECT_NE(run.err.find("fpo"), std::string::npos) << bad << ": " << run.err;
    EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << bad << ": " << run.err;
  }
  EXPECT_NE(::access(store.c_str(), F_OK), 0) << "a refused run must not create the store";
}
