// SPDX-License-Identifier: MIT
// The promises every fpo command keeps on bad input and failed writes
// (docs/reference/cli.md, "Rules every command keeps"): a store argument is
// a file path (never empty or :memory:); a failed write leaves no file; one
// exit-code rule; no silently ignored option; control characters escaped in
// messages; a bounded batch; a new store appears whole; merge refuses what
// the runtime would refuse, before it touches the target.
#include <dirent.h>
#include <fpo/fpo.h>
#include <gtest/gtest.h>
#include <sqlite3.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <set>
#include <string>
#include <vector>

#include "support/cli_runner.h"
#include "support/sql_rows.h"
#include "support/test_helpers.h"

using fpo_test::CliRun;
using fpo_test::execute;
using fpo_test::read_file;
using fpo_test::run_fpo;
using fpo_test::TempDir;
using fpo_test::write_file;

namespace {

long lines(const std::string& text) { return std::count(text.begin(), text.end(), '\n'); }

bool exists(const std::string& path) {
  struct stat info {};
  return ::stat(path.c_str(), &info) == 0;
}

// The names in a directory (without . and ..).
std::set<std::string> listing(const std::string& dir) {
  std::set<std::string> names;
  if (DIR* d = ::opendir(dir.c_str())) {
    while (const dirent* e = ::readdir(d))
      if (std::string(e->d_name) != "." && std::string(e->d_name) != "..") names.insert(e->d_name);
    ::closedir(d);
  }
  return names;
}

// fpo run by the shell in `cwd` (stderr captured beside, in `err_dir`).
CliRun run_in(const std::string& cwd, const std::string& args, const TempDir& err_dir) {
  const std::string err = err_dir.file("in-err.txt");
  return fpo_test::run_command("cd '" + cwd + "' && " + std::string(FPO_EXE_PATH) + " " + args + " 2>" + err, err);
}

// fpo under a file-size limit of `limit` bytes (setrlimit RLIMIT_FSIZE, as
// `ulimit -f` sets it), SIGXFSZ ignored so a write past it fails with EFBIG.
// stdout goes to /dev/null, stderr to a file of `err_dir` (short: under the limit).
CliRun run_limited(const std::string& args, rlim_t limit, const TempDir& err_dir) {
  const std::string err = err_dir.file("limited-err.txt");
  const std::string command = std::string(FPO_EXE_PATH) + " " + args + " >/dev/null 2>" + err;
  const pid_t child = fork();
  if (child == 0) {
    std::signal(SIGXFSZ, SIG_IGN);
    const rlimit size{limit, limit};
    setrlimit(RLIMIT_FSIZE, &size);
    execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  waitpid(child, &status, 0);
  CliRun run;
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  run.err = read_file(err);
  return run;
}

std::string query_text(const std::string& path, const std::string& sql) {
  const fpo_test::Rows rows = fpo_test::query(path, sql);
  return rows.empty() || rows[0].empty() ? "" : rows[0][0];
}

void make_v1_store(const std::string& path) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  const std::string schema = read_file(std::string(FPO_TEST_DATA_DIR) + "/schema-v1.sql");
  ASSERT_EQ(sqlite3_exec(db, schema.c_str(), nullptr, nullptr, nullptr), SQLITE_OK) << sqlite3_errmsg(db);
  sqlite3_close(db);
}

}  // namespace

// "" would be SQLite's temporary database and ":memory:" its in-memory one:
// both "succeeded" and wrote nothing. Every command taking a store refuses
// them in one line (exit 2) and writes nothing anywhere.
TEST(CliErrors, EmptyAndMemoryStorePathsAreRefusedByEveryCommand) {
  TempDir dir, cwd;
  const std::string shard = dir.file("shard.fpo");
  ASSERT_EQ(run_fpo("generate --store " + shard + " --n 16 --method random --quiet", dir).exit_code, 0);
  for (const std::string& store : {std::string("''"), std::string(":memory:")}) {
    for (const std::string& args :
         {"generate --store " + store + " --n 16 --method random --quiet", "merge --into " + store + " " + shard,
          "export --store " + store + " --n 16 --stored-seed 0",
          "export --store " + store + " --format c-header --spp 16", "stats --store " + store,
          "partition --store " + store + " --n 16 --subsets 2", "order --store " + store + " --n 16",
          "prefixes --store " + store, "spectrum --store " + store + " --method random --n 16 --out s.exr",
          "stratification --store " + store, "zoneplate --store " + store + " --method random --spp 16 --out z.exr",
          "upgrade --store " + store, "render-bench --store " + store + " --samplers random --quiet"}) {
      const CliRun run = run_in(cwd.file(""), args, dir);
      EXPECT_EQ(run.exit_code, 2) << args << ": " << run.err;
      EXPECT_EQ(lines(run.err), 1) << args << ": " << run.err;
      EXPECT_EQ(run.out.find("merged"), std::string::npos) << args << ": " << run.out;
      EXPECT_EQ(run.out.find("generated"), std::string::npos) << args << ": " << run.out;
      EXPECT_TRUE(listing(cwd.file("")).empty()) << args << " wrote a file";
    }
  }
  // A file named ":memory:" is still reachable as a path.
  const CliRun named = run_in(cwd.file(""), "generate --store ./:memory: --n 16 --method random --quiet", dir);
  EXPECT_EQ(named.exit_code, 0) << named.err;
  EXPECT_TRUE(exists(cwd.file(":memory:")));
}

// Under a file-size limit every export format, the spectrum's EXR and CSV and
// the zone plate's images fail with exit 1 and one line, and leave no file:
// neither a partial one under the given name nor a temporary one.
TEST(CliErrors, EveryFailedWriteExitsOneAndLeavesNoFile) {
  TempDir dir, out;
  const std::string store = dir.file("s.fpo");
  ASSERT_EQ(run_fpo("generate --store " + store + " --n 1024 --method random --quiet", dir).exit_code, 0);
  const std::string set = "export --store " + store + " --n 1024 --stored-seed 0 --method random";
  const std::string table = "export --store " + store + " --spp 1024 --method random";
  const std::vector<std::string> writes = {
      set + " --format npy --out " + out.file("p.npy"),
      set + " --format txt --out " + out.file("p.txt"),
      set + " --format csv --out " + out.file("p.csv"),
      set + " --format json --out " + out.file("p.json"),
      table + " --format table --out " + out.file("t.bin"),
      table + " --format c-header --out " + out.file("t.h"),
      "spectrum --store " + store + " --method random --n 1024 --size 64 --out " + out.file("sp.exr"),
      "zoneplate --store " + store + " --method random --spp 1024 --size 64 --out " + out.file("zp.exr")};
  for (const std::string& args : writes) {
    const CliRun run = run_limited(args, 4096, dir);
    EXPECT_EQ(run.exit_code, 1) << args << ": " << run.err;
    EXPECT_EQ(lines(run.err), 1) << args << ": " << run.err;
    EXPECT_NE(run.err.find("cannot write"), std::string::npos) << args << ": " << run.err;
    EXPECT_TRUE(listing(out.file("")).empty()) << args << " left a file";
  }
  // Without the limit the same commands write their files: the limit was the cause.
  for (const std::string& args : writes) {
    const CliRun run = run_fpo(args, dir);
    EXPECT_EQ(run.exit_code, 0) << args << ": " << run.err;
  }
  EXPECT_EQ(listing(out.file("")), (std::set<std::string>{"p.npy", "p.txt", "p.csv", "p.json", "t.bin", "t.h", "sp.exr",
                                                          "sp.csv", "zp.exr", "zp-error.exr"}));
  // A rewrite that fails leaves the previous file as it was.
  const std::string before = read_file(out.file("p.txt"));
  EXPECT_EQ(run_limited(writes[1], 4096, dir).exit_code, 1);
  EXPECT_EQ(read_file(out.file("p.txt")), before);
  // Standard output that cannot be written is a failure too.
  const CliRun full = run_fpo(set + " --format txt >/dev/full", dir);
  EXPECT_EQ(full.exit_code, 1) << full.err;
}

// One rule: 2 when the request cannot be served as given (a set, partition
// or spp the store lacks; a malformed store), 1 when the work failed.
TEST(CliErrors, ExitCodesFollowOneRule) {
  TempDir dir;
  const std::string store = dir.file("s.fpo");
  ASSERT_EQ(run_fpo("generate --store " + store + " --n 16,64 --method random --quiet", dir).exit_code, 0);
  for (const std::string& args :
       {"export --store " + store + " --format table --spp 4096 --method random --out " + dir.file("t.bin"),
        "export --store " + store + " --format table --spp 4096 --method random --fail-missing --out " +
            dir.file("t.bin"),
        "export --store " + store + " --format c-header --spp 16 --method nothing",
        "export --store " + store +
            " --format table --spp 16 --method random --subsets 2 --fail-missing "
            "--out " +
            dir.file("t.bin"),
        "export --store " + store + " --n 32 --stored-seed 0 --method random",
        "export --store " + store + " --n 16 --stored-seed 0 --method random --subsets 2",
        "partition --store " + store + " --n 32 --subsets 2", "order --store " + store + " --n 32",
        "export --store " + dir.file("missing.fpo") + " --format table --spp 16 --out " + dir.file("t.bin")}) {
    const CliRun run = run_fpo(args, dir);
    EXPECT_EQ(run.exit_code, 2) << args << ": " << run.err;
    EXPECT_EQ(lines(run.err), 1) << args << ": " << run.err;
    EXPECT_FALSE(exists(dir.file("t.bin"))) << args;
  }
  // A malformed store: the page of point_set overwritten.
  const std::string damaged = dir.file("damaged.fpo");
  write_file(damaged, read_file(store));
  const long root = std::stol(query_text(damaged, "SELECT rootpage FROM sqlite_schema WHERE name = 'point_set'"));
  const long page = std::stol(query_text(damaged, "PRAGMA page_size"));
  std::string bytes = read_file(damaged);
  bytes[static_cast<std::size_t>((root - 1) * page)] = 0x0d;
  bytes[static_cast<std::size_t>((root - 1) * page + 3)] = static_cast<char>(0xff);
  bytes[static_cast<std::size_t>((root - 1) * page + 4)] = static_cast<char>(0xff);
  write_file(damaged, bytes);
  for (const std::string& args : {"stats --store " + damaged, "stats --store " + damaged + " --sets",
                                  "export --store " + damaged + " --n 16 --stored-seed 0 --method random"}) {
    const CliRun run = run_fpo(args, dir);
    EXPECT_EQ(run.exit_code, 2) << args << ": " << run.err;
    EXPECT_EQ(lines(run.err), 1) << args << ": " << run.err;
  }
}

// Every subcommand: an unknown option and a missing store are exit 2, one
// line, and create nothing.
TEST(CliErrors, EveryCommandRefusesBadOptionsAndMissingStoresWithExitTwo) {
  TempDir dir;
  const std::string none = dir.file("none.fpo");
  const std::string points = dir.file("p.txt");
  write_file(points, "0.1 0.2\n0.6 0.7\n");
  const std::vector<std::string> missing_store = {
      "generate --store " + none + " --jobs-file " + dir.file("no-jobs.json"),
      "partition --store " + none + " --n 16 --subsets 2",
      "order --store " + none + " --n 16",
      "prefixes --store " + none,
      "merge --into " + dir.file("target.fpo") + " " + none,
      "export --store " + none + " --n 16 --stored-seed 0",
      "export --store " + none + " --format c-header --spp 16",
      "stats --store " + none,
      "spectrum --store " + none + " --method fpo --n 16 --out " + dir.file("s.exr"),
      "stratification --store " + none,
      "zoneplate --store " + none + " --method fpo --spp 16 --out " + dir.file("z.exr"),
      "render-bench --store " + none + " --samplers random --quiet",
      "upgrade --store " + none};
  for (const std::string& args : missing_store) {
    const CliRun run = run_fpo(args, dir);
    EXPECT_EQ(run.exit_code, 2) << args << ": " << run.err;
    EXPECT_EQ(lines(run.err), 1) << args << ": " << run.err;
    const std::string command = args.substr(0, args.find(' '));
    const CliRun unknown = run_fpo(command + " --no-such-option 1", dir);
    EXPECT_EQ(unknown.exit_code, 2) << command << ": " << unknown.err;
    EXPECT_EQ(lines(unknown.err), 1) << command << ": " << unknown.err;
  }
  EXPECT_EQ(listing(dir.file("")), (std::set<std::string>{"p.txt", "stderr.txt"}));
  EXPECT_EQ(run_fpo("stats --points " + points, dir).exit_code, 0);
}

// An option the chosen method or mode would never use is refused in one
// line, on the command line and in a jobs file; nothing is written.
TEST(CliErrors, OptionsThatWouldBeIgnoredAreRefused) {
  TempDir dir;
  const std::string store = dir.file("s.fpo");
  for (const char* options :
       {"--n 16 --candidates 5", "--n 16 --method dart --candidates 5", "--n 16 --dart-radius 0.5",
        "--n 16 --method random --dart-radius 0.5", "--n 16 --lloyd-iterations 5",
        "--n 16 --method best-candidate --lloyd-iterations 5", "--n 16 --partition-method greedy",
        "--n 16 --method random --partition-method refined"}) {
    const CliRun run = run_fpo("generate --store " + store + " " + std::string(options) + " --quiet", dir);
    EXPECT_EQ(run.exit_code, 2) << options << ": " << run.err;
    EXPECT_EQ(lines(run.err), 1) << options << ": " << run.err;
    EXPECT_NE(run.err.find("applies to"), std::string::npos) << options << ": " << run.err;
  }
  // The same in the other commands: an option of another mode is refused.
  ASSERT_EQ(run_fpo("generate --store " + store + " --n 16 --method random --quiet", dir).exit_code, 0);
  const std::string points = dir.file("points.txt");
  write_file(points, "0.1 0.2\n0.6 0.7\n");
  for (const std::string& args :
       {"export --store " + store + " --set-id 1 --method random",
        "export --store " + store + " --format table --spp 16 --name t --out " + dir.file("t"),
        "stats --points " + points + " --sets"}) {
    const CliRun run = run_fpo(args, dir);
    EXPECT_EQ(run.exit_code, 2) << args << ": " << run.err;
    EXPECT_EQ(lines(run.err), 1) << args << ": " << run.err;
  }
  EXPECT_FALSE(exists(dir.file("t")));
  std::remove(store.c_str());

  const std::string jobs = dir.file("jobs.json");
  write_file(jobs, R"({"groups": [{"n": 16, "method": "random"}, {"n": 16, "candidates": 4}]})");
  const CliRun in_file = run_fpo("generate --store " + store + " --jobs-file " + jobs + " --quiet", dir);
  EXPECT_EQ(in_file.exit_code, 2) << in_file.err;
  EXPECT_NE(in_file.err.find("group 2"), std::string::npos) << in_file.err;
  EXPECT_FALSE(exists(store));
  // With their own method they are taken.
  for (const char* options : {"--method best-candidate --candidates 5", "--method dart --dart-radius 0.5",
                              "--method lloyd --lloyd-iterations 5",
                              "--method random --subsets 2 "
                              "--partition-method greedy"}) {
    const CliRun run = run_fpo("generate --store " + store + " --n 16 " + options + " --quiet", dir);
    EXPECT_EQ(run.exit_code, 0) << options << ": " << run.err;
  }
}

// A newline, NUL or escape inside an argument or a jobs-file string (key or
// value) is shown as \xNN: the message stays one line and is not cut short.
TEST(CliErrors, ControlCharactersInArgumentsAndJobsFilesAreEscaped) {
  TempDir dir;
  const std::string store = dir.file("s.fpo");
  const CliRun argument = run_fpo("generate --store " + store + " --n 16 --method \"$(printf 'a\\nb\\033c')\"", dir);
  EXPECT_EQ(argument.exit_code, 2);
  EXPECT_EQ(lines(argument.err), 1) << argument.err;
  EXPECT_NE(argument.err.find("a\\x0ab\\x1bc"), std::string::npos) << argument.err;

  const std::string jobs = dir.file("jobs.json");
  for (const std::string& text :
       {std::string(R"({"groups": [{"n": 16, "method": "x\u0000y\nz"}]})"),
        std::string(R"({"groups": [{"n\u0000": 16}]})"), std::string(R"({"groups": [{"n": ["16", "3\u0000"]}]})")}) {
    write_file(jobs, text);
    const CliRun run = run_fpo("generate --store " + store + " --jobs-file " + jobs, dir);
    EXPECT_EQ(run.exit_code, 2) << text;
    EXPECT_EQ(lines(run.err), 1) << text << ": " << run.err;
    EXPECT_NE(run.err.find("\\x00"), std::string::npos) << text << ": " << run.err;
  }
  // A raw control byte in the file's JSON and in a jobs-file path too.
  write_file(jobs, std::string("{\"groups\": [\x01]}"));
  const CliRun raw = run_fpo("generate --store " + store + " --jobs-file " + jobs, dir);
  EXPECT_EQ(lines(raw.err), 1) << raw.err;
  EXPECT_NE(raw.err.find("\\x01"), std::string::npos) << raw.err;
  const CliRun path = run_fpo("generate --store " + store + " --jobs-file \"$(printf 'no\\nfile')\"", dir);
  EXPECT_EQ(path.exit_code, 2);
  EXPECT_EQ(lines(path.err), 1) << path.err;
  EXPECT_FALSE(exists(store));
}

// A batch names at most a million sets: a huge one is refused at once, in
// one line with its size, before any list of it is built; a batch says how
// many sets it makes before it starts; a jobs file that is a directory says so.
TEST(CliErrors, BatchesAreBoundedAndAnnouncedAndAJobsDirectoryIsNamed) {
  TempDir dir;
  const std::string store = dir.file("s.fpo");
  const auto start = std::chrono::steady_clock::now();
  const CliRun huge = run_fpo("generate --store " + store + " --n 2..999999 --seeds 0-999999", dir);
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(20));
  EXPECT_EQ(huge.exit_code, 2) << huge.err;
  EXPECT_EQ(lines(huge.err), 1) << huge.err;
  EXPECT_NE(huge.err.find("999998000000 sets"), std::string::npos) << huge.err;
  EXPECT_FALSE(exists(store));

  const CliRun small = run_fpo("generate --store " + store + " --n 16,32 --seeds 0-2 --method random", dir);
  EXPECT_EQ(small.exit_code, 0) << small.err;
  EXPECT_NE(small.err.find("6 sets to make"), std::string::npos) << small.err;
  const CliRun again = run_fpo("generate --store " + store + " --n 16,32 --seeds 0-3 --method random", dir);
  EXPECT_NE(again.err.find("2 sets to make (6 of this batch already stored)"), std::string::npos) << again.err;

  const CliRun directory = run_fpo("generate --store " + store + " --jobs-file " + dir.file(""), dir);
  EXPECT_EQ(directory.exit_code, 2);
  EXPECT_NE(directory.err.find("is a directory"), std::string::npos) << directory.err;
  EXPECT_EQ(directory.err.find("end of file"), std::string::npos) << directory.err;
}

// While fpo generate creates a store, a reader finds no file or a valid
// store: never a file that is not yet one (FPO_NOT_A_STORE).
TEST(CliErrors, ReadersOfAStoreBeingCreatedSeeNoFileOrAValidStore) {
  TempDir dir;
  int opened = 0;
  for (int cycle = 0; cycle < 25; ++cycle) {
    const std::string store = dir.file("new-" + std::to_string(cycle) + ".fpo");
    const pid_t child = fork();
    if (child == 0) {
      std::freopen("/dev/null", "w", stdout);
      execl(FPO_EXE_PATH, FPO_EXE_PATH, "generate", "--store", store.c_str(), "--n", "16", "--method", "random",
            "--quiet", static_cast<char*>(nullptr));
      _exit(127);
    }
    int status = 0;
    while (waitpid(child, &status, WNOHANG) == 0) {
      if (!exists(store)) continue;
      fpo_store* reader = nullptr;
      const int rc = fpo_store_open(store.c_str(), FPO_OPEN_DEFAULT, &reader);
      EXPECT_NE(rc, FPO_NOT_A_STORE) << "cycle " << cycle << ": " << fpo_open_errmsg();
      EXPECT_NE(rc, FPO_CORRUPT) << "cycle " << cycle << ": " << fpo_open_errmsg();
      EXPECT_NE(rc, FPO_UNSUPPORTED_VERSION) << "cycle " << cycle << ": " << fpo_open_errmsg();
      opened += rc == FPO_OK;
      fpo_store_close(reader);
    }
    ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "cycle " << cycle;
  }
  // Only the stores: no temporary file of a creation is left behind.
  for (const std::string& name : listing(dir.file("")))
    EXPECT_TRUE(name.rfind("new-", 0) == 0 || name == "stderr.txt") << name;
  RecordProperty("opened_while_writing", opened);
}

// What the runtime refuses, merge refuses: a partition whose k does not
// divide n or exceeds it, one whose subset rows are not k, a method name
// that is not clean text. Exit 1, nothing of that shard copied; with no
// mergeable shard the target is not created, and an existing target (of
// version 1 too) is left byte for byte.
TEST(CliErrors, MergeRefusesDamagedPartitionsAndLeavesTheTargetAsItWas) {
  TempDir dir;
  const std::string good = dir.file("good.fpo");
  ASSERT_EQ(
      run_fpo("generate --store " + good + " --n 64 --seeds 0-1 --method random --subsets 2,4 --quiet", dir).exit_code,
      0);
  const std::vector<std::string> damage = {
      "UPDATE point_partition SET k = 3 WHERE k = 2",
      "UPDATE point_partition SET k = 2048 WHERE k = 2",
      "UPDATE point_partition SET k = 64 WHERE k = 4",
      "DELETE FROM partition_subset WHERE subset = 1 AND partition_id = (SELECT min(partition_id) FROM "
      "point_partition)",
      "UPDATE point_partition SET permutation = substr(permutation, 1, 8) WHERE k = 2",
      "UPDATE point_partition SET method = CAST(x'ff41' AS TEXT) WHERE k = 2",
      "UPDATE point_set SET method = CAST(x'610062' AS TEXT) WHERE seed = 1"};
  const std::string v1 = dir.file("v1.fpo");
  make_v1_store(v1);
  const std::string v1_bytes = read_file(v1);
  const std::string current = dir.file("current.fpo");
  ASSERT_EQ(run_fpo("generate --store " + current + " --n 16 --method random --quiet", dir).exit_code, 0);
  const std::string current_bytes = read_file(current);
  for (std::size_t i = 0; i < damage.size(); ++i) {
    const std::string shard = dir.file("damaged-" + std::to_string(i) + ".fpo");
    write_file(shard, read_file(good));
    execute(shard, damage[i]);
    const std::string fresh = dir.file("fresh-" + std::to_string(i) + ".fpo");
    for (const std::string& target : {fresh, v1, current}) {
      const CliRun run = run_fpo("merge --into " + target + " " + shard, dir);
      EXPECT_EQ(run.exit_code, 1) << damage[i] << ": " << run.err;
      EXPECT_NE(run.err.find("not merged"), std::string::npos) << damage[i] << ": " << run.err;
      EXPECT_EQ(run.err.find('\xff'), std::string::npos) << "raw bytes in the message";
    }
    EXPECT_FALSE(exists(fresh)) << damage[i];
    EXPECT_TRUE(read_file(v1) == v1_bytes) << damage[i] << ": the version-1 target changed";
    EXPECT_TRUE(read_file(current) == current_bytes) << damage[i] << ": the target changed";
    // Beside a good shard: the good one is merged, the damaged one not.
    const std::string both = dir.file("both-" + std::to_string(i) + ".fpo");
    const CliRun mixed = run_fpo("merge --into " + both + " " + shard + " " + good, dir);
    EXPECT_EQ(mixed.exit_code, 1) << mixed.err;
    EXPECT_EQ(query_text(both, "SELECT count(*) FROM point_set"), "2") << damage[i];
    EXPECT_EQ(query_text(both, "SELECT count(*) FROM point_partition"), "4") << damage[i];
  }
  // A good shard upgrades a version-1 target and merges into it.
  const CliRun upgraded = run_fpo("merge --into " + v1 + " " + good, dir);
  EXPECT_EQ(upgraded.exit_code, 0) << upgraded.err;
  EXPECT_EQ(query_text(v1, "PRAGMA user_version"), std::to_string(FPO_STORE_SCHEMA_VERSION));
  EXPECT_EQ(query_text(v1, "SELECT count(*) FROM point_partition"), "4");
}

// A shard in conflict with a version-1 target (same set, other points) is
// refused inside the transaction that would have upgraded the target: the
// target stays version 1, byte for byte.
TEST(CliErrors, MergeConflictWithAVersionOneTargetLeavesItVersionOne) {
  TempDir dir;
  const std::string shard = dir.file("shard.fpo");
  ASSERT_EQ(run_fpo("generate --store " + shard + " --n 16 --method random --quiet", dir).exit_code, 0);
  const std::string v1 = dir.file("v1.fpo");
  make_v1_store(v1);
  execute(v1, "ATTACH '" + shard +
                  "' AS s; INSERT INTO point_set (method, n, seed, params, generator_version, passes, stop_reason, "
                  "seconds, created_at, d_min, delta_min, d_avg, delta_avg, points) SELECT method, n, seed, params, "
                  "generator_version, passes, stop_reason, seconds, created_at, d_min, delta_min, d_avg, delta_avg, "
                  "zeroblob(256) FROM s.point_set; DETACH s;");
  const std::string before = read_file(v1);
  const CliRun run = run_fpo("merge --into " + v1 + " " + shard, dir);
  EXPECT_EQ(run.exit_code, 1) << run.err;
  EXPECT_NE(run.err.find("other points"), std::string::npos) << run.err;
  EXPECT_EQ(query_text(v1, "PRAGMA user_version"), "1");
  EXPECT_TRUE(read_file(v1) == before) << "the version-1 target changed";
}
