// SPDX-License-Identifier: MIT
// fpo hierarchy end to end: it stores one hierarchy per selected set with the
// statistics of every level (the stored permutation re-measured gives them),
// skips stored ones, refuses impossible shapes and missing sets in one line
// with the store byte for byte as it was, and upgrades a version 4 store with
// its sets intact.
#include <gtest/gtest.h>

#include "partition/hierarchy.h"
#include "store/store.h"
#include "support/cli_runner.h"
#include "support/sql_rows.h"
#include "support/test_helpers.h"

using fpo_test::execute;
using fpo_test::query;
using fpo_test::read_file;
using fpo_test::run_fpo;
using fpo_test::TempDir;

namespace {

std::string make_store(const TempDir& dir, const std::string& n) {
  const std::string store = dir.file("s.fpo");
  const auto made = run_fpo("generate --store " + store + " --n " + n + " --seeds 0-1 --quiet", dir);
  EXPECT_EQ(made.exit_code, 0) << made.err;
  return store;
}

}  // namespace

TEST(HierarchyCli, StoresEveryLevelOfEverySelectedSet) {
  TempDir dir;
  const std::string store = make_store(dir, "64");
  const auto run = run_fpo("hierarchy --store " + store + " --tile 4 --spp 4 --quiet", dir);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("2 hierarchies written"), std::string::npos) << run.out;
  const auto again = run_fpo("hierarchy --store " + store + " --tile 4 --spp 4 --quiet", dir);
  EXPECT_NE(again.out.find("0 hierarchies written"), std::string::npos) << again.out;
  // Levels 0 (4 points), 1 (16) and 2 (the set) per hierarchy.
  EXPECT_EQ(query(store, "SELECT count(*) FROM hierarchy_quality")[0][0], "6");
  for (const auto& row : query(store,
                               "SELECT h.hierarchy_id, s.points, h.permutation FROM point_hierarchy AS h "
                               "JOIN point_set AS s USING (set_id)")) {
    const auto points = fpo::gen::decode_points(row[1], 64);
    const auto order = fpo::gen::decode_permutation(row[2], 64);
    for (const auto& level : fpo::gen::measure_hierarchy(points, order, 4, 4)) {
      const std::string where =
          " FROM hierarchy_level WHERE hierarchy_id = " + row[0] + " AND level = " + std::to_string(level.level);
      EXPECT_EQ(std::stod(query(store, "SELECT delta_min_worst" + where)[0][0]), level.delta_min_worst);
      EXPECT_EQ(query(store, "SELECT block_points" + where)[0][0], std::to_string(level.block_points));
    }
  }
}

TEST(HierarchyCli, RefusesImpossibleShapesAndMissingSets) {
  TempDir dir;
  const std::string store = make_store(dir, "64");
  const std::string before = read_file(store);
  const std::pair<const char*, const char*> cases[] = {
      {"--tile 4 --spp 4 --n 63", "tile^2 * spp = 64"},
      {"--tile 6 --spp 2", "power of two"},
      {"--tile 4 --spp 0", "spp must be at least 1"},
      {"--spp 4", "--tile is required"},
      {"--tile 4", "--spp is required"},
      {"--tile 4 --spp 4 --partition-method best", "unknown partition method"},
      {"--tile 4 --spp 2", "no set with n = 32"},
  };
  for (const auto& [args, message] : cases) {
    const auto run = run_fpo(std::string("hierarchy --store ") + store + " " + args + " --quiet", dir);
    EXPECT_EQ(run.exit_code, 2) << args;
    EXPECT_NE(run.err.find(message), std::string::npos) << args << ": " << run.err;
    EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
    EXPECT_TRUE(read_file(store) == before) << args << ": the store changed";
  }
  // The same sets fit another shape: 8 x 8 pixels of 1 sample.
  const auto fits = run_fpo("hierarchy --store " + store + " --tile 8 --spp 1 --quiet", dir);
  EXPECT_EQ(fits.exit_code, 0) << fits.err;
}

TEST(HierarchyCli, UpgradesAVersionFourStoreWithItsSetsIntact) {
  TempDir dir;
  const std::string store = make_store(dir, "16");
  // A version 4 store: the current schema without the version 5 objects.
  execute(store,
          "DROP VIEW hierarchy_quality; DROP TABLE hierarchy_level; DROP TABLE point_hierarchy;"
          "PRAGMA user_version = 4;");
  const std::string sets_sql = "SELECT set_id, method, n, seed, points FROM point_set ORDER BY set_id";
  const auto sets = query(store, sets_sql);
  ASSERT_EQ(sets.size(), 2u);
  const auto stats = run_fpo("stats --store " + store, dir);
  EXPECT_EQ(stats.exit_code, 2);
  EXPECT_NE(stats.err.find("fpo upgrade"), std::string::npos) << stats.err;

  const auto run = run_fpo("hierarchy --store " + store + " --tile 2 --spp 4 --quiet", dir);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(query(store, "PRAGMA user_version")[0][0], std::to_string(FPO_STORE_SCHEMA_VERSION));
  EXPECT_EQ(query(store, sets_sql), sets);
  EXPECT_EQ(query(store, "SELECT count(*) FROM point_hierarchy")[0][0], "2");
}

TEST(HierarchyCli, HelpDescribesTheCommand) {
  TempDir dir;
  const auto run = run_fpo("hierarchy --help", dir);
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_EQ(run.out.rfind("usage: fpo hierarchy", 0), 0u) << run.out;
  EXPECT_NE(run_fpo("--help", dir).out.find("hierarchy"), std::string::npos);
}
