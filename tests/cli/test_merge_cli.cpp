// SPDX-License-Identifier: MIT
// fpo merge end to end: shards merge into the store one run makes, merging
// twice adds nothing, and conflicts or unusable shards leave the target as it
// was.
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <algorithm>

#include "support/cli_runner.h"
#include "support/sql_rows.h"
#include "support/store_snapshot.h"
#include "support/test_helpers.h"

using fpo_test::execute;
using fpo_test::run_fpo;
using fpo_test::snapshot_store;
using fpo_test::TempDir;

namespace {

constexpr const char* kSets = "--n 16..64:16 --seeds 0-1 --max-passes 20 --subsets 2,4 --quiet";

// Swaps the first two points of a store's first set: same key, other points.
void alter_first_set(const std::string& path) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  sqlite3_stmt* read = nullptr;
  sqlite3_prepare_v2(db, "SELECT set_id, points FROM point_set ORDER BY set_id LIMIT 1", -1, &read, nullptr);
  ASSERT_EQ(sqlite3_step(read), SQLITE_ROW);
  const sqlite3_int64 set_id = sqlite3_column_int64(read, 0);
  std::string points(static_cast<const char*>(sqlite3_column_blob(read, 1)),
                     static_cast<std::size_t>(sqlite3_column_bytes(read, 1)));
  sqlite3_finalize(read);
  std::swap_ranges(points.begin(), points.begin() + 16, points.begin() + 16);
  sqlite3_stmt* write = nullptr;
  sqlite3_prepare_v2(db, "UPDATE point_set SET points = ?1 WHERE set_id = ?2", -1, &write, nullptr);
  sqlite3_bind_blob(write, 1, points.data(), static_cast<int>(points.size()), SQLITE_TRANSIENT);
  sqlite3_bind_int64(write, 2, set_id);
  EXPECT_EQ(sqlite3_step(write), SQLITE_DONE) << sqlite3_errmsg(db);
  sqlite3_finalize(write);
  sqlite3_close(db);
}

// The whole store and its two shards, made once; each test works on copies.
class MergeCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    made_ = new TempDir;
    ASSERT_EQ(run_fpo("generate --store " + made_->file("whole.sqlite") + " " + kSets + " --jobs 2", *made_).exit_code,
              0);
    for (int i = 0; i < 2; ++i) {
      const std::string shard = made_->file("shard" + std::to_string(i) + ".sqlite");
      const auto run =
          run_fpo("generate --store " + shard + " " + kSets + " --shard " + std::to_string(i) + "/2", *made_);
      ASSERT_EQ(run.exit_code, 0) << run.err;
    }
  }
  static void TearDownTestSuite() { delete made_; }
  void SetUp() override { ASSERT_EQ(std::system(("cp " + made_->file("*.sqlite") + " " + dir_.file("")).c_str()), 0); }
  std::string shard(int i) const { return dir_.file("shard" + std::to_string(i) + ".sqlite"); }

  static TempDir* made_;
  TempDir dir_;
  const std::string whole_ = dir_.file("whole.sqlite");
  const std::string target_ = dir_.file("target.sqlite");
};
TempDir* MergeCli::made_ = nullptr;

TEST_F(MergeCli, ShardsMergeIntoWhatOneRunMakes) {
  const auto run = run_fpo("merge --into " + target_ + " " + shard(0) + " " + shard(1), dir_);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("merged 8 sets and 16 partitions from 2 of 2 shards, skipped 0 identical, conflicts 0"),
            std::string::npos)
      << run.out;
  const auto merged = snapshot_store(target_);
  EXPECT_EQ(merged.integrity, "ok");
  EXPECT_EQ(merged, snapshot_store(whole_));
  // The runtime's subset statistics came along too.
  sqlite3* db = nullptr;
  sqlite3_open_v2(target_.c_str(), &db, SQLITE_OPEN_READONLY, nullptr);
  sqlite3_stmt* stmt = nullptr;
  sqlite3_prepare_v2(db, "SELECT count(*) FROM partition_subset", -1, &stmt, nullptr);
  sqlite3_step(stmt);
  EXPECT_EQ(sqlite3_column_int(stmt, 0), 8 * (2 + 4));
  sqlite3_finalize(stmt);
  sqlite3_close(db);

  // Again, and the whole store on top: identical duplicates, nothing added.
  const auto again = run_fpo("merge --into " + target_ + " " + shard(1) + " " + whole_, dir_);
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.out.find("merged 0 sets and 0 partitions from 2 of 2 shards, skipped 12 identical"),
            std::string::npos)
      << again.out;
  EXPECT_EQ(snapshot_store(target_), snapshot_store(whole_));
}

TEST_F(MergeCli, ConflictingSetIsReportedAndTheShardNotMerged) {
  ASSERT_EQ(run_fpo("merge --into " + target_ + " " + shard(0), dir_).exit_code, 0);
  const auto before = snapshot_store(target_);
  // Same key, other points: the first two points swapped.
  alter_first_set(shard(0));
  const auto run = run_fpo("merge --into " + target_ + " " + shard(1) + " " + shard(0), dir_);
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("conflict in '" + shard(0) + "': set fpo-global n="), std::string::npos) << run.err;
  EXPECT_NE(run.out.find("from 1 of 2 shards"), std::string::npos) << run.out;
  // shard1 went in; nothing of shard0 changed the target's sets.
  const auto after = snapshot_store(target_);
  for (const auto& [key, value] : before.sets) EXPECT_EQ(after.sets.at(key), value);
  EXPECT_EQ(after, snapshot_store(whole_));
}

TEST_F(MergeCli, UnusableShardIsRefusedBeforeAnyWrite) {
  fpo_test::write_file(dir_.file("not-a-store.sqlite"), "plain text, not SQLite");
  auto run = run_fpo("merge --into " + target_ + " " + shard(0) + " " + dir_.file("not-a-store.sqlite"), dir_);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("not-a-store.sqlite"), std::string::npos) << run.err;
  EXPECT_FALSE(std::ifstream(target_).good()) << "the target is not even created";

  execute(shard(1), "PRAGMA user_version = 99");
  run = run_fpo("merge --into " + target_ + " " + shard(0) + " " + shard(1), dir_);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("newer"), std::string::npos) << run.err;
  EXPECT_EQ(run_fpo("merge --into " + shard(0) + " " + shard(0), dir_).exit_code, 2);
  EXPECT_EQ(run_fpo("merge --into " + target_, dir_).exit_code, 2);
}

// A shard set the runtime would report corrupt (a NaN coordinate, a BLOB of
// the wrong length, a permutation that is not one) is not copied: the shard
// is refused as a whole, the target keeps what it had.
TEST_F(MergeCli, DamagedShardContentsAreRefused) {
  ASSERT_EQ(run_fpo("merge --into " + target_ + " " + shard(1), dir_).exit_code, 0);
  const auto before = snapshot_store(target_);
  struct Damage {
    const char* statement;
    const char* reason;  // what the message names
  };
  const Damage damage[] = {
      // The 3rd coordinate of the first set becomes a quiet NaN (bytes 16..23).
      {"UPDATE point_set SET points = substr(points, 1, 16) || x'000000000000F87F' || substr(points, 25) "
       "WHERE set_id = (SELECT min(set_id) FROM point_set)",
       "not a finite number"},
      {"UPDATE point_set SET points = substr(points, 1, length(points) - 16), "
       "n = n WHERE set_id = (SELECT max(set_id) FROM point_set)",
       "bytes, expected"},
      {"UPDATE point_partition SET permutation = zeroblob(length(permutation)) "
       "WHERE partition_id = (SELECT min(partition_id) FROM point_partition)",
       "damaged"}};
  for (const auto& [statement, reason] : damage) {
    SCOPED_TRACE(statement);
    const std::string copy = dir_.file("damaged.sqlite");
    ASSERT_EQ(std::system(("cp " + made_->file("shard0.sqlite") + " " + copy).c_str()), 0);
    execute(copy, std::string("PRAGMA ignore_check_constraints = 1; ") + statement);
    const auto run = run_fpo("merge --into " + target_ + " " + copy, dir_);
    EXPECT_EQ(run.exit_code, 1) << run.err;
    EXPECT_NE(run.err.find("damaged"), std::string::npos) << run.err;
    EXPECT_NE(run.err.find("not merged"), std::string::npos) << run.err;
    EXPECT_NE(run.err.find(reason), std::string::npos) << run.err;
    EXPECT_EQ(snapshot_store(target_), before);
  }
}

}  // namespace

// Nested orders (with their prefix statistics) and stratification measures
// describe a set, so they travel with it; a second merge adds nothing.
TEST_F(MergeCli, OrdersAndStratificationMeasuresComeAlong) {
  const std::string shard_path = dir_.file("described.sqlite");
  ASSERT_EQ(run_fpo("generate --store " + shard_path + " --n 16,32 --seeds 0 --max-passes 20 --quiet", dir_).exit_code,
            0);
  ASSERT_EQ(run_fpo("order --store " + shard_path + " --n 16,32 --quiet", dir_).exit_code, 0);
  ASSERT_EQ(run_fpo("stratification --store " + shard_path, dir_).exit_code, 0);
  const auto count = [](const std::string& path, const std::string& table) {
    return fpo_test::query_double(path, "SELECT count(*) FROM " + table);
  };
  const auto run = run_fpo("merge --into " + target_ + " " + shard_path, dir_);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  for (const char* table : {"point_order", "order_prefix", "set_stratification"}) {
    EXPECT_EQ(count(target_, table), count(shard_path, table)) << table;
    EXPECT_GT(count(target_, table), 0) << table;
  }
  const char* orders =
      "SELECT s.n, o.method, o.permutation FROM point_order AS o JOIN point_set AS s USING (set_id) "
      "ORDER BY s.n, o.method";
  EXPECT_EQ(fpo_test::query(target_, orders), fpo_test::query(shard_path, orders));
  const char* measures =
      "SELECT s.n, m.stratified_x, m.psi6 FROM set_stratification AS m JOIN point_set AS s "
      "USING (set_id) ORDER BY s.n";
  EXPECT_EQ(fpo_test::query(target_, measures), fpo_test::query(shard_path, measures));
  const auto again = run_fpo("merge --into " + target_ + " " + shard_path, dir_);
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(count(target_, "point_order"), count(shard_path, "point_order"));
  EXPECT_EQ(count(target_, "set_stratification"), count(shard_path, "set_stratification"));
}
