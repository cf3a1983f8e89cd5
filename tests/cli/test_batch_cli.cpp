// SPDX-License-Identifier: MIT
// fpo generate as a batch tool, end to end: jobs files, shards, a batch
// killed at random moments and rerun, two writers on one store, and stores
// that cannot be written (read-only, disk full).
#include <gtest/gtest.h>
#include <sys/mount.h>

#include <chrono>
#include <random>
#include <regex>
#include <thread>

#include "support/batch_process.h"
#include "support/cli_runner.h"
#include "support/store_snapshot.h"
#include "support/test_helpers.h"

using fpo_test::run_fpo;
using fpo_test::snapshot_store;
using fpo_test::TempDir;

namespace {

// Small, bounded sets with partitions: each is quick, and a batch takes long
// enough to be killed in the middle (the kills are timed from its duration).
constexpr const char* kJobs = R"({"groups": [
  {"n": "256..1536:256", "seeds": "0-1", "max-passes": 80, "subsets": [2, 4]},
  {"n": [36, 64], "seeds": [3], "method": "jittered"}
]})";
constexpr std::size_t kJobsSets = 14;

std::size_t summary_count(const std::string& out, const char* what) {
  std::smatch match;
  const std::regex pattern(std::string("(\\d+) ") + what);
  return std::regex_search(out, match, pattern) ? std::stoul(match[1]) : SIZE_MAX;
}

// One uninterrupted run of kJobs, made once for the whole suite.
class BatchCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    shared_dir_ = new TempDir;
    fpo_test::write_file(shared_dir_->file("jobs.json"), kJobs);
    const auto t0 = std::chrono::steady_clock::now();
    const auto run = run_fpo("generate --store " + shared_dir_->file("reference.sqlite") + " --jobs-file " +
                                 shared_dir_->file("jobs.json") + " --jobs 2",
                             *shared_dir_);
    ASSERT_EQ(run.exit_code, 0) << run.err;
    reference_ms_ = static_cast<int>(
        std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() - t0).count());
    reference_snapshot_ = snapshot_store(shared_dir_->file("reference.sqlite"));
  }
  static void TearDownTestSuite() { delete shared_dir_; }
  void SetUp() override {
    ASSERT_EQ(reference_snapshot_.sets.size(), kJobsSets);
    ASSERT_EQ(reference_snapshot_.partitions.size(), 24u);
  }

  static TempDir* shared_dir_;
  static fpo_test::StoreSnapshot reference_snapshot_;
  static int reference_ms_;  // the uninterrupted batch's wall time
  TempDir dir_;
  const std::string jobs_ = shared_dir_->file("jobs.json");
  const std::string reference_ = shared_dir_->file("reference.sqlite");
};
TempDir* BatchCli::shared_dir_ = nullptr;
fpo_test::StoreSnapshot BatchCli::reference_snapshot_;
int BatchCli::reference_ms_ = 0;

TEST_F(BatchCli, JobsFileEqualsTheCommandLineAndResumes) {
  const std::string store = dir_.file("cli.sqlite");
  auto run =
      run_fpo("generate --store " + store + " --n 256..1536:256 --seeds 0-1 --max-passes 80 --subsets 2,4", dir_);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  run = run_fpo("generate --store " + store + " --method jittered --n 36,64 --seeds 3", dir_);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(snapshot_store(store), reference_snapshot_);

  run = run_fpo("generate --store " + store + " --jobs-file " + jobs_ + " --quiet", dir_);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(summary_count(run.out, "sets"), 0u);
  EXPECT_EQ(summary_count(run.out, "already stored"), kJobsSets);
  // Not a terminal: one line per set, no bar; --quiet: none.
  EXPECT_EQ(run.err, "");
  run = run_fpo("generate --store " + dir_.file("fresh.sqlite") + " --jobs-file " + jobs_ + " --jobs 2", dir_);
  // One line saying how many sets the batch makes, then one per set.
  EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), static_cast<long>(kJobsSets) + 1);
  EXPECT_NE(run.err.find(std::to_string(kJobsSets) + " sets to make"), std::string::npos) << run.err;
  EXPECT_EQ(run.err.find('\r'), std::string::npos);
  EXPECT_NE(run.err.find("[14/14] "), std::string::npos);
}

TEST_F(BatchCli, BadJobsFileIsRefusedBeforeAnyWork) {
  const std::string store = dir_.file("bad.sqlite");
  fpo_test::write_file(dir_.file("bad.json"), R"({"groups": [{"n": 16}, {"n": 16, "subsets": 3}]})");
  const auto run = run_fpo("generate --store " + store + " --jobs-file " + dir_.file("bad.json"), dir_);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("jobs file '" + dir_.file("bad.json") + "': group 2: "), std::string::npos) << run.err;
  EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1);
  EXPECT_FALSE(std::ifstream(store).good()) << "no store may be created";
  EXPECT_EQ(run_fpo("generate --store " + store + " --jobs-file " + dir_.file("missing.json"), dir_).exit_code, 2);
  EXPECT_EQ(run_fpo("generate --store " + store + " --jobs-file " + jobs_ + " --seeds 1", dir_).exit_code, 2);
}

TEST_F(BatchCli, ShardsTogetherMakeTheWholeBatch) {
  const std::string store = dir_.file("sharded.sqlite");
  std::size_t generated = 0;
  for (int i = 0; i < 3; ++i) {
    const auto run = run_fpo(
        "generate --store " + store + " --jobs-file " + jobs_ + " --shard " + std::to_string(i) + "/3 --quiet", dir_);
    ASSERT_EQ(run.exit_code, 0) << run.err;
    generated += summary_count(run.out, "sets");
    if (i < 2) {
      EXPECT_LT(snapshot_store(store).sets.size(), kJobsSets);
    }
  }
  EXPECT_EQ(generated, kJobsSets);
  EXPECT_EQ(snapshot_store(store), reference_snapshot_);
}

TEST_F(BatchCli, KilledAtRandomMomentsThenRerunGivesTheUninterruptedStore) {
  const std::string store = dir_.file("killed.sqlite");
  const std::string log = dir_.file("killed.log");
  std::mt19937 random(20261215);
  // Most kills land while the batch is running; a few hit start-up. Each
  // rerun resumes, so the 12 kills together must come before the whole
  // batch could have finished: each within a sixth of its duration.
  std::uniform_int_distribution<int> delay_ms(5, std::max(20, reference_ms_ / 6));
  int interrupted = 0;
  for (int attempt = 0; attempt < 12; ++attempt) {
    const pid_t pid = fpo_test::start_fpo({"generate", "--store", store, "--jobs-file", jobs_, "--jobs", "2"}, log);
    std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms(random)));
    kill(pid, SIGKILL);
    if (fpo_test::wait_fpo(pid) == -SIGKILL) ++interrupted;
    const auto partial = snapshot_store(store, /*recover=*/true);
    if (partial.integrity != "cannot open") {
      EXPECT_EQ(partial.integrity, "ok");
    }
    // What is visible is complete: every stored set and its partitions.
    for (const auto& [key, blob] : partial.sets) EXPECT_EQ(reference_snapshot_.sets.at(key), blob);
  }
  EXPECT_GE(interrupted, 10);
  const auto run = run_fpo("generate --store " + store + " --jobs-file " + jobs_ + " --jobs 2", dir_);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto final_snapshot = snapshot_store(store);
  EXPECT_EQ(final_snapshot.integrity, "ok");
  EXPECT_EQ(final_snapshot, reference_snapshot_);
}

TEST_F(BatchCli, TwoWritersOnOneStoreLoseAndDuplicateNothing) {
  const std::string store = dir_.file("shared.sqlite");
  const std::vector<std::string> args = {"generate", "--store", store, "--jobs-file", jobs_};
  const pid_t a = fpo_test::start_fpo(args, dir_.file("a.log"));
  const pid_t b = fpo_test::start_fpo(args, dir_.file("b.log"));
  ASSERT_EQ(fpo_test::wait_fpo(a), 0) << fpo_test::read_file(dir_.file("a.log"));
  ASSERT_EQ(fpo_test::wait_fpo(b), 0) << fpo_test::read_file(dir_.file("b.log"));
  const std::size_t generated = summary_count(fpo_test::read_file(dir_.file("a.log")), "sets,") +
                                summary_count(fpo_test::read_file(dir_.file("b.log")), "sets,");
  EXPECT_EQ(generated, kJobsSets) << "each set is stored by exactly one writer";
  const auto shared = snapshot_store(store);
  EXPECT_EQ(shared.integrity, "ok");
  EXPECT_EQ(shared, reference_snapshot_);
  // Both left one self-contained file for read-only openers: no WAL, no
  // journal. (fpo used to switch stores to WAL and back at close; two
  // writers closing at the same moment each saw the other still open, and
  // under load the -wal file could stay behind: the old flake.)
  EXPECT_FALSE(std::ifstream(store + "-wal").good());
  EXPECT_FALSE(std::ifstream(store + "-journal").good());
}

TEST_F(BatchCli, ReadOnlyStoreIsAClearErrorAndStaysIntact) {
  const std::string store = dir_.file("readonly.sqlite");
  std::system(("cp " + reference_ + " " + store).c_str());
  if (std::system(("chattr +i " + store + " 2>/dev/null").c_str()) != 0)
    GTEST_SKIP() << "chattr +i is not available here (needs root and a file system with the immutable flag); "
                    "root ignores chmod, so there is no other way to write-protect the file";
  const std::string before = fpo_test::read_file(store);
  const auto run = run_fpo("generate --store " + store + " --n 256 --quiet", dir_);
  std::system(("chattr -i " + store).c_str());
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("is read-only"), std::string::npos) << run.err;
  EXPECT_EQ(fpo_test::read_file(store), before);
}

TEST_F(BatchCli, FullDiskIsAClearErrorAndTheStoreStaysIntact) {
  const std::string mount_point = dir_.file("small-disk");
  std::system(("mkdir -p " + mount_point).c_str());
  // 512 KiB: the empty version 4 schema plus the largest set (128 KB, twice
  // while WAL holds it) must fit once, and not the whole batch.
  if (mount("tmpfs", mount_point.c_str(), "tmpfs", 0, "size=512k") != 0)
    GTEST_SKIP() << "cannot mount a small tmpfs to fill (needs root with CAP_SYS_ADMIN)";
  const std::string store = mount_point + "/full.sqlite";
  // Random sets are instant and large: 16 bytes a point, soon more than 512 KiB.
  const auto run = run_fpo("generate --store " + store + " --method random --n 1000..8000:500 --quiet", dir_);
  const auto snapshot = snapshot_store(store);
  umount(mount_point.c_str());
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("cannot write to store"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("full"), std::string::npos) << run.err;
  EXPECT_EQ(snapshot.integrity, "ok");
  EXPECT_GT(snapshot.sets.size(), 0u);
  EXPECT_LT(snapshot.sets.size(), 15u);
  for (const auto& [key, value] : snapshot.sets) {
    const std::size_t n = std::stoul(key.substr(key.find('|') + 1));
    EXPECT_EQ(value.rfind('#'), 16 * n) << key << ": a stored set is complete";
  }
}

}  // namespace
