// SPDX-License-Identifier: MIT
// The fpo command end to end: generate, export, stats; stored statistics
// against brute force; determinism; and bad input that must fail cleanly
// (exit 2, one line, the store untouched).
#include <gtest/gtest.h>
#include <sqlite3.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>

#include "support/brute_force.h"
#include "support/cli_runner.h"
#include "support/shared_store_suite.h"
#include "support/test_helpers.h"

using fpo_test::CliRun;
using fpo_test::parse_txt;
using fpo_test::read_file;
using fpo_test::TempDir;
using fpo_test::write_file;

namespace {

CliRun fpo_cli(const std::string& args, const TempDir& dir) { return fpo_test::run_fpo(args, dir); }

struct StoredSet {
  std::int64_t n = 0, seed = 0;
  double delta_min = 0, delta_avg = 0, d_min = 0, d_avg = 0;
  std::string blob;
};

std::vector<StoredSet> stored_sets(const std::string& path) {
  sqlite3* db = nullptr;
  sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr);
  sqlite3_stmt* stmt = nullptr;
  sqlite3_prepare_v2(db, "SELECT n, seed, delta_min, delta_avg, d_min, d_avg, points FROM point_set ORDER BY n, seed",
                     -1, &stmt, nullptr);
  std::vector<StoredSet> sets;
  while (stmt && sqlite3_step(stmt) == SQLITE_ROW) {
    StoredSet s;
    s.n = sqlite3_column_int64(stmt, 0);
    s.seed = sqlite3_column_int64(stmt, 1);
    s.delta_min = sqlite3_column_double(stmt, 2);
    s.delta_avg = sqlite3_column_double(stmt, 3);
    s.d_min = sqlite3_column_double(stmt, 4);
    s.d_avg = sqlite3_column_double(stmt, 5);
    s.blob.assign(static_cast<const char*>(sqlite3_column_blob(stmt, 6)),
                  static_cast<std::size_t>(sqlite3_column_bytes(stmt, 6)));
    sets.push_back(s);
  }
  sqlite3_finalize(stmt);
  sqlite3_close(db);
  return sets;
}

std::string count_lines(const std::string& text) { return std::to_string(std::count(text.begin(), text.end(), '\n')); }

// One small store shared by the tests that only read it.
class CliStore : public fpo_test::SharedStoreSuite<CliStore> {
 protected:
  static void SetUpTestSuite() {
    make_suite_dir("store.sqlite");
    const CliRun run = fpo_cli("generate --store " + store_ + " --n 256,1024 --seeds 0-1 --jobs 2 --quiet", *dir_);
    ASSERT_EQ(run.exit_code, 0) << run.err;
  }
};

}  // namespace

TEST_F(CliStore, StoredStatisticsEqualBruteForceOnExportedPoints) {
  const auto sets = stored_sets(store_);
  ASSERT_EQ(sets.size(), 4u);
  for (const StoredSet& s : sets) {
    const CliRun run = fpo_cli(
        "export --store " + store_ + " --n " + std::to_string(s.n) + " --stored-seed " + std::to_string(s.seed), *dir_);
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const std::vector<double> xy = parse_txt(run.out);
    ASSERT_EQ(xy.size(), static_cast<std::size_t>(2 * s.n));
    // The text export is lossless: it equals the BLOB bit for bit.
    ASSERT_EQ(s.blob.size(), xy.size() * 8);
    EXPECT_EQ(std::memcmp(s.blob.data(), xy.data(), s.blob.size()), 0) << "little-endian host assumed";
    const auto brute = fpo_test::brute_force_quality(xy.data(), static_cast<std::size_t>(s.n));
    const double d_max = fpo_test::brute_d_max(static_cast<std::size_t>(s.n));
    EXPECT_EQ(s.d_min, brute.d_min);
    EXPECT_NEAR(s.d_avg, brute.d_avg, 1e-15);
    EXPECT_NEAR(s.delta_min, brute.d_min / d_max, 1e-14);
    EXPECT_NEAR(s.delta_avg, brute.d_avg / d_max, 1e-14);
    EXPECT_GE(s.delta_min, 0.925) << "n=" << s.n << " seed=" << s.seed;
  }
}

TEST_F(CliStore, RerunSkipsStoredSetsAndLeavesTheFileAlone) {
  const std::string before = read_file(store_);
  const CliRun run = fpo_cli("generate --store " + store_ + " --n 256,1024 --seeds 0-1", *dir_);
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("generated 0 sets, skipped 4"), std::string::npos) << run.out;
  EXPECT_TRUE(read_file(store_) == before);
}

TEST_F(CliStore, SameSeedGivesByteIdenticalBlobsDifferentSeedsDiffer) {
  TempDir other;
  const std::string path = other.file("again.sqlite");
  ASSERT_EQ(fpo_cli("generate --store " + path + " --n 256 --seeds 0-1 --quiet", other).exit_code, 0);
  const auto mine = stored_sets(store_), theirs = stored_sets(path);
  ASSERT_EQ(theirs.size(), 2u);
  EXPECT_EQ(theirs[0].blob, mine[0].blob);  // n=256 seed 0
  EXPECT_EQ(theirs[1].blob, mine[1].blob);  // n=256 seed 1
  EXPECT_NE(mine[0].blob, mine[1].blob);
}

TEST_F(CliStore, ExportFormatsAndPointFileStats) {
  const CliRun csv = fpo_cli("export --store " + store_ + " --n 256 --stored-seed 1 --format csv", *dir_);
  ASSERT_EQ(csv.exit_code, 0);
  EXPECT_EQ(csv.out.rfind("x,y\n", 0), 0u);
  EXPECT_EQ(count_lines(csv.out), "257");
  const CliRun json = fpo_cli("export --store " + store_ + " --n 256 --stored-seed 1 --format json", *dir_);
  ASSERT_EQ(json.exit_code, 0);
  EXPECT_EQ(json.out.rfind("{\"set_id\":", 0), 0u);
  EXPECT_NE(json.out.find("\"method\":\"fpo-global\",\"n\":256,\"seed\":1,\"points\":[["), std::string::npos);

  const std::string file = dir_->file("points.csv");
  write_file(file, csv.out);
  const CliRun stats = fpo_cli("stats --points " + file, *dir_);
  ASSERT_EQ(stats.exit_code, 0) << stats.err;
  const auto sets = stored_sets(store_);
  char expected[64];
  std::snprintf(expected, sizeof expected, "d_min      %.17g", sets[1].d_min);
  EXPECT_NE(stats.out.find(expected), std::string::npos) << stats.out;
}

TEST_F(CliStore, QualityTableAndViewsAnswerFromSql) {
  const CliRun table = fpo_cli("stats --store " + store_, *dir_);
  ASSERT_EQ(table.exit_code, 0);
  EXPECT_NE(table.out.find("fpo-global"), std::string::npos);
  sqlite3* db = nullptr;
  sqlite3_open_v2(store_.c_str(), &db, SQLITE_OPEN_READONLY, nullptr);
  int rows = 0;
  sqlite3_exec(
      db, "SELECT set_id, method, n, seed, passes, delta_min, delta_avg, seconds FROM set_quality",
      [](void* count, int, char**, char**) { return ++*static_cast<int*>(count), 0; }, &rows, nullptr);
  EXPECT_EQ(rows, 4);
  rows = 0;
  sqlite3_exec(
      db, "SELECT method, n, sets FROM quality_summary WHERE sets = 2",
      [](void* count, int, char**, char**) { return ++*static_cast<int*>(count), 0; }, &rows, nullptr);
  EXPECT_EQ(rows, 2);
  sqlite3_close(db);
}

TEST_F(CliStore, BadInputFailsWithOneLineAndExitTwoLeavingTheStoreIntact) {
  const std::string before = read_file(store_);
  const std::string s = " --store " + store_;
  for (const std::string& args :
       std::vector<std::string>{"generate" + s + " --n 1",
                                "generate" + s + " --n 12x",
                                "generate" + s + " --n 100..102:",
                                "generate" + s + " --n 5-2",
                                "generate" + s + " --n 64 --seeds a",
                                "generate" + s + " --n 64 --jobs 0",
                                "generate" + s + " --n 64 --bogus",
                                "generate" + s + " --n 64 --variant nope",
                                "generate" + s + " --n 64 --method fpo-anything",
                                "generate" + s + " --n 64 --method fpo-local --variant hybrid",
                                "generate" + s + " --n 64 --stop-mindist -1",
                                "generate" + s + " --n 256 --threads 2",
                                "generate" + s + " --n 256 --order strips --threads 0",
                                "generate" + s + " --n 256 --order strips --triangulation cgal",
                                "generate" + s + " --n 256 --order zigzag",
                                "generate" + s,
                                "generate --n 64",
                                "export" + s + " --n 1 --stored-seed 0",
                                "export" + s + " --n 300 --stored-seed 0",
                                "export" + s + " --n 256 --stored-seed 0 --format xml",
                                "stats",
                                "stats" + s + " --points x",
                                "frobnicate"}) {
    const CliRun run = fpo_cli(args, *dir_);
    EXPECT_EQ(run.exit_code, 2) << args << "\n" << run.err;
    EXPECT_EQ(count_lines(run.err), "1") << args << "\n" << run.err;
    EXPECT_EQ(run.out, "") << args;
  }
  EXPECT_TRUE(read_file(store_) == before);
}

// A method name that names a variant makes that variant, never another.
TEST(Cli, AnFpoMethodNameMakesThatVariant) {
  TempDir dir;
  const std::string store = dir.file("local.sqlite");
  ASSERT_EQ(fpo_cli("generate --store " + store + " --n 128 --max-passes 5 --method fpo-local --quiet", dir).exit_code,
            0);
  ASSERT_EQ(
      fpo_cli("generate --store " + store + " --n 128 --max-passes 5 --method fpo-hybrid --variant hybrid --quiet", dir)
          .exit_code,
      0);
  const CliRun stats = fpo_cli("stats --store " + store + " --sets", dir);
  EXPECT_NE(stats.out.find("fpo-local"), std::string::npos) << stats.out;
  EXPECT_NE(stats.out.find("fpo-hybrid"), std::string::npos) << stats.out;
  EXPECT_EQ(stats.out.find("fpo-global"), std::string::npos) << stats.out;
}

// Below n = 128 the small-n engine makes global moves only: a local variant
// is refused with the reason, not stored as fpo-local.
TEST(Cli, OptionsTheSmallNEngineCannotHonourAreRefused) {
  TempDir dir;
  const std::string store = dir.file("small.sqlite");
  const std::pair<const char*, const char*> cases[] = {{"--variant local", "searches globally only"},
                                                       {"--variant hybrid", "searches globally only"},
                                                       {"--triangulation cgal", "below n = 128"},
                                                       {"--order strips", "local passes"}};
  for (const auto& [options, reason] : cases) {
    const CliRun run = fpo_cli("generate --store " + store + " --n 64 --quiet " + options, dir);
    EXPECT_EQ(run.exit_code, 2) << options;
    EXPECT_NE(run.err.find(reason), std::string::npos) << options << ": " << run.err;
  }
}

TEST(Cli, UnusableStoresAreRefusedUntouched) {
  TempDir dir;
  const std::string text = dir.file("notes.txt");
  write_file(text, "not a database\n");
  const std::string future = dir.file("future.sqlite");
  ASSERT_EQ(fpo_cli("generate --store " + future + " --n 16 --quiet", dir).exit_code, 0);
  sqlite3* db = nullptr;
  sqlite3_open(future.c_str(), &db);
  sqlite3_exec(db, "PRAGMA user_version = 99", nullptr, nullptr, nullptr);
  sqlite3_close(db);
  const std::string text_before = read_file(text), future_before = read_file(future);

  for (const std::string& path : {text, future, dir.file("missing.sqlite")}) {
    for (const std::string& args :
         std::vector<std::string>{"export --store " + path + " --n 16 --stored-seed 0", "stats --store " + path}) {
      const CliRun run = fpo_cli(args, dir);
      EXPECT_EQ(run.exit_code, 2) << args;
      EXPECT_EQ(count_lines(run.err), "1") << run.err;
    }
  }
  for (const std::string& path : {text, future}) {
    const CliRun run = fpo_cli("generate --store " + path + " --n 16", dir);
    EXPECT_EQ(run.exit_code, 2) << run.err;
    EXPECT_EQ(count_lines(run.err), "1") << run.err;
  }
  EXPECT_NE(fpo_cli("stats --store " + future, dir).err.find("newer"), std::string::npos);
  EXPECT_NE(fpo_cli("stats --store " + text, dir).err.find("not an fpo-tiles store"), std::string::npos);
  EXPECT_TRUE(read_file(text) == text_before);
  EXPECT_TRUE(read_file(future) == future_before);
  EXPECT_FALSE(std::ifstream(dir.file("missing.sqlite")));
}

TEST(Cli, EveryCommandHasHelp) {
  TempDir dir;
  for (const std::string command : {"generate", "export", "stats", "upgrade"}) {
    const CliRun run = fpo_cli(command + " --help", dir);
    EXPECT_EQ(run.exit_code, 0) << command;
    EXPECT_EQ(run.out.rfind("usage: fpo " + command, 0), 0u) << run.out;
  }
  const CliRun top = fpo_cli("--help", dir);
  EXPECT_EQ(top.exit_code, 0);
  EXPECT_NE(top.out.find("generate"), std::string::npos);
}
