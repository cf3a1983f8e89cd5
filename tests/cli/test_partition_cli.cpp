// SPDX-License-Identifier: MIT
// Partitions end to end: `generate --subsets` and `fpo partition` store
// them, the stored statistics equal brute force on the stored subsets,
// export prints subsets, the views answer the worst subset in one query, bad
// input leaves the store byte for byte as it was, and version-1 stores are
// migrated with their sets intact. Also the permutation BLOB layout and the
// store's all-or-nothing writes of a set with its partitions.
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <algorithm>
#include <cstring>
#include <map>
#include <sstream>

#include "store/store.h"
#include "support/brute_force.h"
#include "support/cli_runner.h"
#include "support/shared_store_suite.h"
#include "support/sql_rows.h"
#include "support/test_helpers.h"

using fpo_test::execute;
using fpo_test::query;
using fpo_test::read_file;
using fpo_test::Rows;
using fpo_test::run_fpo;
using fpo_test::TempDir;

namespace {

double real(const std::string& text) { return std::stod(text); }

std::string lines(const std::string& text) { return std::to_string(std::count(text.begin(), text.end(), '\n')); }

struct StoredPartition {
  std::int64_t partition_id, set_id;
  std::uint32_t n, k;
  std::string method;
  fpo::gen::PointList points;
  fpo::gen::Permutation permutation;
};

std::vector<StoredPartition> stored_partitions(const std::string& path) {
  std::vector<StoredPartition> partitions;
  for (const auto& row : query(path,
                               "SELECT p.partition_id, p.set_id, s.n, p.k, p.method, s.points, p.permutation "
                               "FROM point_partition AS p JOIN point_set AS s USING (set_id) ORDER BY partition_id")) {
    StoredPartition p;
    p.partition_id = std::stoll(row[0]);
    p.set_id = std::stoll(row[1]);
    p.n = static_cast<std::uint32_t>(std::stoul(row[2]));
    p.k = static_cast<std::uint32_t>(std::stoul(row[3]));
    p.method = row[4];
    p.points = fpo::gen::decode_points(row[5], p.n);
    p.permutation = fpo::gen::decode_permutation(row[6], p.n);
    partitions.push_back(std::move(p));
  }
  return partitions;
}

// A store of two sizes and two seeds with refined partitions from generate
// and greedy ones from fpo partition, shared by the tests that only read it.
class PartitionStore : public fpo_test::SharedStoreSuite<PartitionStore> {
 protected:
  static void SetUpTestSuite() {
    make_suite_dir("store.sqlite");
    const auto made = run_fpo("generate --store " + store_ +
                                  " --n 256,512 --seeds 0-1 --jobs 2 --quiet"
                                  " --subsets 1,2,4,8,16",
                              *dir_);
    ASSERT_EQ(made.exit_code, 0) << made.err;
    const auto split = run_fpo("partition --store " + store_ +
                                   " --n 256,512 --subsets 4,8,16 --partition-method greedy"
                                   " --jobs 2 --quiet",
                               *dir_);
    ASSERT_EQ(split.exit_code, 0) << split.err;
    EXPECT_NE(split.out.find("12 partitions written"), std::string::npos) << split.out;
  }
};

}  // namespace

TEST_F(PartitionStore, OnePartitionPerSetKAndMethodNoneForKOne) {
  const Rows counts =
      query(store_, "SELECT method, k, count(*) FROM point_partition GROUP BY method, k ORDER BY method, k");
  const Rows expected = {{"greedy", "4", "4"},  {"greedy", "8", "4"},  {"greedy", "16", "4"}, {"refined", "2", "4"},
                         {"refined", "4", "4"}, {"refined", "8", "4"}, {"refined", "16", "4"}};
  EXPECT_EQ(counts, expected);
  for (const StoredPartition& p : stored_partitions(store_)) {
    std::vector<std::uint32_t> sorted = p.permutation;
    std::sort(sorted.begin(), sorted.end());
    for (std::uint32_t i = 0; i < p.n; ++i) ASSERT_EQ(sorted[i], i) << "partition " << p.partition_id;
  }
}

TEST_F(PartitionStore, StoredSubsetStatisticsEqualBruteForce) {
  for (const StoredPartition& p : stored_partitions(store_)) {
    const std::size_t m = p.n / p.k;
    const Rows subsets = query(store_,
                               "SELECT subset, d_min, delta_min, d_avg, delta_avg FROM partition_subset "
                               "WHERE partition_id = " +
                                   std::to_string(p.partition_id) + " ORDER BY subset");
    ASSERT_EQ(subsets.size(), p.k);
    double worst = 1e300, sum_min = 0, sum_avg = 0, worst_avg = 1e300;
    for (std::uint32_t j = 0; j < p.k; ++j) {
      std::vector<double> xy;
      for (std::size_t i = j * m; i < (j + 1) * m; ++i) {
        xy.push_back(p.points[p.permutation[i]].x);
        xy.push_back(p.points[p.permutation[i]].y);
      }
      const auto brute = fpo_test::brute_force_quality(xy.data(), m);
      const double d_max = fpo_test::brute_d_max(m);
      EXPECT_EQ(std::stoul(subsets[j][0]), j);
      EXPECT_EQ(real(subsets[j][1]), brute.d_min);
      EXPECT_NEAR(real(subsets[j][2]), brute.d_min / d_max, 1e-14);
      EXPECT_NEAR(real(subsets[j][3]), brute.d_avg, 1e-15);
      EXPECT_NEAR(real(subsets[j][4]), brute.d_avg / d_max, 1e-14);
      worst = std::min(worst, brute.d_min / d_max);
      worst_avg = std::min(worst_avg, brute.d_avg / d_max);
      sum_min += brute.d_min / d_max;
      sum_avg += brute.d_avg / d_max;
    }
    const Rows summary = query(store_,
                               "SELECT subset_delta_min_min, subset_delta_min_mean, subset_delta_avg_min, "
                               "subset_delta_avg_mean FROM point_partition WHERE partition_id = " +
                                   std::to_string(p.partition_id));
    EXPECT_NEAR(real(summary[0][0]), worst, 1e-14);
    EXPECT_NEAR(real(summary[0][1]), sum_min / p.k, 1e-14);
    EXPECT_NEAR(real(summary[0][2]), worst_avg, 1e-14);
    EXPECT_NEAR(real(summary[0][3]), sum_avg / p.k, 1e-14);
  }
}

TEST_F(PartitionStore, RefinedBeatsGreedysWorstSubsetOnEverySet) {
  const Rows pairs = query(store_,
                           "SELECT g.set_id, g.k, g.subset_delta_min_min, r.subset_delta_min_min, "
                           "g.subset_delta_avg_mean, r.subset_delta_avg_mean "
                           "FROM point_partition AS g JOIN point_partition AS r USING (set_id, k) "
                           "WHERE g.method = 'greedy' AND r.method = 'refined'");
  ASSERT_EQ(pairs.size(), 12u);
  for (const auto& row : pairs) {
    EXPECT_GT(real(row[3]), real(row[2])) << "set " << row[0] << " k=" << row[1];
    EXPECT_GE(real(row[5]), real(row[4])) << "set " << row[0] << " k=" << row[1];
  }
}

TEST_F(PartitionStore, TheWorstSubsetPerSizeKAndMethodIsOneQuery) {
  const Rows worst = query(store_,
                           "SELECT partitions, worst_subset_delta_min FROM partition_summary "
                           "WHERE n = 512 AND k = 16 AND method = 'refined'");
  ASSERT_EQ(worst.size(), 1u);
  EXPECT_EQ(worst[0][0], "2");
  const Rows each = query(store_,
                          "SELECT min(subset_delta_min_min) FROM partition_quality "
                          "WHERE n = 512 AND k = 16 AND method = 'refined'");
  EXPECT_EQ(worst[0][1], each[0][0]);
  EXPECT_EQ(query(store_, "SELECT count(*) FROM partition_summary")[0][0], "14");
}

TEST_F(PartitionStore, ExportPrintsASubsetOrTheWholeSetInSubsetOrder) {
  const StoredPartition p = [] {
    for (StoredPartition& q : stored_partitions(store_))
      if (q.n == 256 && q.k == 4 && q.method == "refined") return q;
    return StoredPartition{};
  }();
  ASSERT_EQ(p.k, 4u);
  const std::string which = "export --store " + store_ + " --set-id " + std::to_string(p.set_id) + " --subsets 4";
  const auto whole = run_fpo(which + " --format csv --partition-method refined", *dir_);
  ASSERT_EQ(whole.exit_code, 0) << whole.err;
  std::istringstream csv(whole.out);
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "x,y,subset");
  for (std::size_t i = 0; i < 256; ++i) {
    ASSERT_TRUE(std::getline(csv, line));
    const fpo::gen::Point2 point = p.points[p.permutation[i]];
    char expected[96];
    std::snprintf(expected, sizeof expected, "%.17g,%.17g,%zu", point.x, point.y, i / 64);
    ASSERT_EQ(line, expected);
  }
  const auto subset = run_fpo(which + " --subset 2 --partition-method refined", *dir_);
  ASSERT_EQ(subset.exit_code, 0) << subset.err;
  std::istringstream txt(subset.out);
  std::vector<double> xy;
  for (double v; txt >> v;) xy.push_back(v);
  ASSERT_EQ(xy.size(), 128u);
  for (std::size_t i = 0; i < 64; ++i) {
    EXPECT_EQ(xy[2 * i], p.points[p.permutation[128 + i]].x);
    EXPECT_EQ(xy[2 * i + 1], p.points[p.permutation[128 + i]].y);
  }
  const auto json = run_fpo(which + " --subset 2 --format json", *dir_);
  ASSERT_EQ(json.exit_code, 0) << json.err;
  EXPECT_NE(json.out.find("\"k\":4,\"partition_method\":"), std::string::npos) << json.out.substr(0, 200);
  EXPECT_NE(json.out.find(",\"subset\":2,\"points\":[["), std::string::npos);
  // k = 1 is the set itself.
  const auto itself = run_fpo("export --store " + store_ + " --set-id " + std::to_string(p.set_id), *dir_);
  EXPECT_EQ(run_fpo(which.substr(0, which.size() - 1) + "1", *dir_).out, itself.out);
}

TEST_F(PartitionStore, RerunWritesNothingAndLeavesTheFileAlone) {
  const std::string before = read_file(store_);
  const auto again = run_fpo("partition --store " + store_ + " --n 512 --subsets 2,16 --quiet", *dir_);
  EXPECT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.out.find("0 partitions written"), std::string::npos) << again.out;
  EXPECT_TRUE(read_file(store_) == before) << "the store changed";
}

TEST_F(PartitionStore, SameSeedGivesTheSamePermutations) {
  TempDir other;
  const std::string path = other.file("again.sqlite");
  ASSERT_EQ(run_fpo("generate --store " + path + " --n 256 --seeds 1 --subsets 4,16 --quiet", other).exit_code, 0);
  const std::string sql =
      "SELECT p.k, p.permutation FROM point_partition AS p JOIN point_set AS s USING (set_id) "
      "WHERE s.n = 256 AND s.seed = 1 AND p.method = 'refined' AND p.k IN (4, 16) ORDER BY p.k";
  const Rows mine = query(store_, sql), theirs = query(path, sql);
  ASSERT_EQ(theirs.size(), 2u);
  EXPECT_EQ(theirs, mine);
}

TEST_F(PartitionStore, BadInputFailsWithOneLineAndExitTwoLeavingTheStoreIntact) {
  const std::string before = read_file(store_);
  const std::string s = " --store " + store_;
  for (const std::string& args : std::vector<std::string>{
           "partition" + s + " --n 256 --subsets 3", "partition" + s + " --n 256 --subsets 0",
           "partition" + s + " --n 256 --subsets 512", "partition" + s + " --n 256 --subsets 256",
           "partition" + s + " --n 256,512 --subsets 512", "partition" + s + " --n 384 --subsets 4",
           "partition" + s + " --n 256 --subsets 4 --seeds 9",
           "partition" + s + " --n 256 --subsets 4 --partition-method best", "partition" + s + " --n 256",
           "partition" + s + " --subsets 4",
           "partition --store " + dir_->file("missing.sqlite") + " --n 256 --subsets 4",
           "generate" + s + " --n 256,96 --subsets 64", "generate" + s + " --n 256 --subsets x",
           "generate" + s + " --n 256 --subsets 4 --partition-method none",
           "export" + s + " --n 256 --stored-seed 0 --subsets 3",
           "export" + s + " --n 256 --stored-seed 0 --subsets 4 --subset 4",
           "export" + s + " --n 256 --stored-seed 0 --subset 0", "export" + s + " --n 256 --stored-seed 0 --subsets 32",
           "export" + s + " --n 256 --stored-seed 0 --subsets 4 --partition-method best"}) {
    const auto run = run_fpo(args, *dir_);
    EXPECT_EQ(run.exit_code, 2) << args << "\n" << run.err;
    EXPECT_EQ(lines(run.err), "1") << args << "\n" << run.err;
    EXPECT_EQ(run.out, "") << args;
  }
  EXPECT_TRUE(read_file(store_) == before) << "the store changed";
}

// The columns of a version 1 point_set (later versions add more).
const std::string kV1SetColumns =
    "set_id, method, n, seed, params, generator_version, passes, stop_reason, seconds, created_at, d_min, "
    "delta_min, d_avg, delta_avg, points";

TEST_F(PartitionStore, VersionOneStoresAreMigratedWithTheirSetsIntact) {
  TempDir dir;
  const std::string v1 = dir.file("v1.sqlite");
  execute(v1, read_file(std::string(FPO_TEST_DATA_DIR) + "/schema-v1.sql") +
                  "INSERT INTO store_info VALUES ('created_by', 'fpo 0.1.0');"
                  "ATTACH '" +
                  store_ +
                  "' AS current;"
                  "INSERT INTO point_set SELECT " +
                  kV1SetColumns + " FROM current.point_set;");
  const std::string sets_sql = "SELECT " + kV1SetColumns + " FROM point_set ORDER BY set_id";
  const Rows sets = query(v1, sets_sql);
  ASSERT_EQ(sets.size(), 4u);
  ASSERT_EQ(query(v1, "PRAGMA user_version")[0][0], "1");
  const std::string copy = dir.file("v1-copy.sqlite");
  fpo_test::write_file(copy, read_file(v1));

  // Asking for a missing set, or reading, changes nothing.
  const std::string original = read_file(v1);
  EXPECT_EQ(run_fpo("partition --store " + v1 + " --n 384 --subsets 4", dir).exit_code, 2);
  const auto stats = run_fpo("stats --store " + v1, dir);
  EXPECT_EQ(stats.exit_code, 2);
  EXPECT_NE(stats.err.find("fpo upgrade"), std::string::npos) << stats.err;
  EXPECT_TRUE(read_file(v1) == original) << "the store changed";

  const auto upgraded = run_fpo("upgrade --store " + v1, dir);
  ASSERT_EQ(upgraded.exit_code, 0) << upgraded.err;
  EXPECT_EQ(query(v1, "PRAGMA user_version")[0][0], std::to_string(FPO_STORE_SCHEMA_VERSION));
  EXPECT_EQ(query(v1, sets_sql), sets);
  EXPECT_EQ(query(v1, "SELECT count(*) FROM point_partition")[0][0], "0");
  const auto split = run_fpo("partition --store " + v1 + " --n 256 --subsets 4 --quiet", dir);
  ASSERT_EQ(split.exit_code, 0) << split.err;
  EXPECT_EQ(query(v1, "SELECT count(*) FROM partition_quality WHERE k = 4")[0][0], "2");
  EXPECT_EQ(query(v1, sets_sql), sets);

  const auto generated = run_fpo("generate --store " + copy + " --n 256 --seeds 0-1 --quiet", dir);
  ASSERT_EQ(generated.exit_code, 0) << generated.err;
  EXPECT_NE(generated.out.find("skipped 2"), std::string::npos) << generated.out;
  EXPECT_EQ(query(copy, "PRAGMA user_version")[0][0], std::to_string(FPO_STORE_SCHEMA_VERSION));
  EXPECT_EQ(query(copy, sets_sql), sets);
}

TEST(PartitionCli, HelpDescribesTheCommand) {
  TempDir dir;
  const auto run = run_fpo("partition --help", dir);
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_EQ(run.out.rfind("usage: fpo partition", 0), 0u) << run.out;
  EXPECT_NE(run_fpo("--help", dir).out.find("partition"), std::string::npos);
  EXPECT_NE(run_fpo("export --help", dir).out.find("--subset J"), std::string::npos);
  EXPECT_NE(run_fpo("generate --help", dir).out.find("--subsets LIST"), std::string::npos);
}

TEST(PermutationBlob, IsLittleEndianUint32AndRejectsDamage) {
  const std::string blob = fpo::gen::encode_permutation({2, 0, 0x01020304u, 1});
  EXPECT_EQ(blob, std::string("\x02\0\0\0\0\0\0\0\x04\x03\x02\x01\x01\0\0\0", 16));
  EXPECT_EQ(fpo::gen::decode_permutation(fpo::gen::encode_permutation({2, 0, 3, 1}), 4),
            (fpo::gen::Permutation{2, 0, 3, 1}));
  EXPECT_THROW(fpo::gen::decode_permutation(fpo::gen::encode_permutation({2, 0, 3, 1}), 5),
               fpo::gen::StoreError);  // size
  EXPECT_THROW(fpo::gen::decode_permutation(fpo::gen::encode_permutation({2, 0, 2, 1}), 4),
               fpo::gen::StoreError);  // repeat
  EXPECT_THROW(fpo::gen::decode_permutation(fpo::gen::encode_permutation({2, 0, 4, 1}), 4),
               fpo::gen::StoreError);  // range
}

TEST(PartitionStoreApi, ASetAndItsPartitionsAreWrittenTogetherOrNotAtAll) {
  TempDir dir;
  fpo::gen::SetRecord set;
  set.method = "fpo-global";
  set.n = 4;
  set.params = "{}";
  set.generator_version = "test";
  set.stop_reason = "mindist";
  set.points = {{0.1, 0.1}, {0.6, 0.1}, {0.1, 0.6}, {0.6, 0.6}};
  fpo::gen::PartitionRecord split;
  split.k = 2;
  split.method = "greedy";
  split.params = "{}";
  split.generator_version = "test";
  split.permutation = {0, 3, 1, 2};
  split.quality = fpo::gen::measure_partition(set.points, split.permutation, 2);
  const std::string path = dir.file("s.sqlite");
  fpo::gen::Store store = fpo::gen::Store::open(path, fpo::gen::Store::Mode::CreateOrOpen);
  const std::int64_t id = store.insert(set, {split});
  ASSERT_GT(id, 0);
  const auto found = store.find_partition(id, 2, "");
  ASSERT_TRUE(found);
  EXPECT_EQ(found->permutation, split.permutation);
  EXPECT_EQ(found->method, "greedy");
  EXPECT_TRUE(store.contains_partition(id, 2, "greedy", "{}"));
  EXPECT_FALSE(store.find_partition(id, 2, "refined"));
  // The same set again is not stored, and neither are partitions with it.
  split.method = "refined";
  EXPECT_EQ(store.insert(set, {split}), 0);
  EXPECT_FALSE(store.contains_partition(id, 2, "refined", "{}"));
  EXPECT_EQ(store.insert_partitions(id, {split}), 1u);
  EXPECT_EQ(store.insert_partitions(id, {split}), 0u) << "already stored";
  // A partition that does not fit its set rolls the whole write back.
  fpo::gen::PartitionRecord wrong = split;
  wrong.k = 4;
  wrong.method = "other";
  EXPECT_THROW(store.insert_partitions(id, {split, wrong}), std::invalid_argument);
  set.seed = 1;
  EXPECT_THROW(store.insert(set, {wrong}), std::invalid_argument);
  EXPECT_FALSE(store.find("", 4, 1)) << "the set was rolled back with its partition";
}
