// SPDX-License-Identifier: MIT
// The store's promises at the edges, end to end (docs/store-promises.md): one
// self-contained file when fpo exits even while a reader holds the store, a
// store fpo could not create is not left behind, a store that cannot be
// written is refused before any work, a file-size limit is an error message
// (not a killing signal), and a refused request leaves an older store as it was.
#include <gtest/gtest.h>
#include <sqlite3.h>
#include <sys/mount.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <fstream>
#include <thread>

#include "fpo/fpo.h"
#include "support/cli_runner.h"
#include "support/test_helpers.h"

using fpo_test::read_file;
using fpo_test::run_fpo;
using fpo_test::TempDir;

namespace {

std::string query_text(const std::string& path, const std::string& sql) {
  sqlite3* db = nullptr;
  std::string value = "(cannot open)";
  if (sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr) == SQLITE_OK) {
    sqlite3_stmt* stmt = nullptr;
    sqlite3_prepare_v2(db, sql.c_str(), -1, &stmt, nullptr);
    value = stmt && sqlite3_step(stmt) == SQLITE_ROW && sqlite3_column_text(stmt, 0)
                ? reinterpret_cast<const char*>(sqlite3_column_text(stmt, 0))
                : "(no row)";
    sqlite3_finalize(stmt);
  }
  sqlite3_close(db);
  return value;
}

bool exists(const std::string& path) { return std::ifstream(path).good(); }

// A renderer holds the store open and reads from it the whole time fpo
// generate writes. fpo still exits with one self-contained file: no -wal,
// and the main file alone (copied elsewhere) holds every set.
TEST(StorePromisesCli, AReaderHoldingTheStoreStillLeavesOneSelfContainedFile) {
  TempDir dir;
  const std::string store = dir.file("held.sqlite");
  ASSERT_EQ(run_fpo("generate --store " + store + " --n 64 --max-passes 20 --quiet", dir).exit_code, 0);

  fpo_open_options options;
  fpo_open_options_init(&options);
  options.cache_bytes = 0;  // every lookup reads the file
  fpo_store* reader = nullptr;
  ASSERT_EQ(fpo_store_open(store.c_str(), &options, &reader), FPO_OK) << fpo_open_errmsg();
  std::atomic<bool> stop{false};
  std::atomic<long> reads{0}, failures{0};
  std::thread reading([&] {
    while (!stop) {
      fpo_query q;
      fpo_query_init(&q, 64);
      fpo_set* set = nullptr;
      const int rc = fpo_store_lookup(reader, &q, &set);
      if (rc == FPO_OK)
        ++reads;
      else if (rc != FPO_BUSY)
        ++failures;
      fpo_set_release(set);
    }
  });
  const auto run = run_fpo("generate --store " + store + " --n 64..512:64 --seeds 0-1 --max-passes 20 --quiet", dir);
  const bool wal_while_held = exists(store + "-wal");
  stop = true;
  reading.join();
  fpo_store_close(reader);

  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_GT(reads.load(), 0);
  EXPECT_EQ(failures.load(), 0);
  EXPECT_FALSE(wal_while_held) << "fpo exited leaving its writes in " << store << "-wal";
  const std::string copy = dir.file("copy.sqlite");
  fpo_test::write_file(copy, read_file(store));
  EXPECT_EQ(query_text(copy, "SELECT count(*) FROM point_set"), "16") << "the main file alone holds every set";
  EXPECT_EQ(query_text(copy, "PRAGMA journal_mode"), "delete");
  EXPECT_EQ(query_text(copy, "PRAGMA integrity_check"), "ok");
}

// A disk full while creating the store: a failure while working (exit 1),
// and no empty file that later commands would take for a store.
TEST(StorePromisesCli, FullDiskAtCreationFailsWithExitOneAndLeavesNoFile) {
  TempDir dir;
  const std::string mount_point = dir.file("full-disk");
  std::system(("mkdir -p " + mount_point).c_str());
  if (mount("tmpfs", mount_point.c_str(), "tmpfs", 0, "size=64k") != 0)
    GTEST_SKIP() << "cannot mount a small tmpfs to fill (needs root with CAP_SYS_ADMIN)";
  std::system(("dd if=/dev/zero of=" + mount_point + "/fill bs=4k 2>/dev/null").c_str());
  const std::string store = mount_point + "/new.sqlite";
  const auto run = run_fpo("generate --store " + store + " --n 64 --method random --quiet", dir);
  const bool left = exists(store);
  umount(mount_point.c_str());
  EXPECT_EQ(run.exit_code, 1) << run.err;
  EXPECT_NE(run.err.find("full"), std::string::npos) << run.err;
  EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
  EXPECT_FALSE(left) << "a store fpo could not initialise is removed";
}

// A directory fpo cannot create files in (its journal goes there) is refused
// at once, before any set is optimized, not after the whole batch.
TEST(StorePromisesCli, ReadOnlyDirectoryIsRefusedBeforeAnyWork) {
  TempDir dir;
  const std::string sub = dir.file("locked");
  std::system(("mkdir -p " + sub).c_str());
  const std::string store = sub + "/s.sqlite";
  ASSERT_EQ(run_fpo("generate --store " + store + " --n 64 --method random --quiet", dir).exit_code, 0);
  if (std::system(("chattr +i " + sub + " 2>/dev/null").c_str()) != 0)
    GTEST_SKIP() << "chattr +i is not available here (needs root and a file system with the immutable flag)";
  const std::string before = read_file(store);
  const auto run = run_fpo("generate --store " + store + " --n 1024 --seeds 0-3", dir);
  std::system(("chattr -i " + sub).c_str());
  EXPECT_EQ(run.exit_code, 2) << run.err;
  EXPECT_NE(run.err.find("directory"), std::string::npos) << run.err;
  EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << "no set was optimized first: " << run.err;
  EXPECT_EQ(read_file(store), before);
}

// ulimit -f: the write fails and is reported like a full disk (exit 1, one
// line), instead of SIGXFSZ killing fpo silently; the stored sets are whole.
TEST(StorePromisesCli, FileSizeLimitIsAnErrorMessageNotASignal) {
  TempDir dir;
  const std::string store = dir.file("limited.sqlite");
  const std::string err = dir.file("err.txt");
  // 1024 blocks of 512 bytes: 512 KiB, the schema and a few random sets of n >= 1000.
  const std::string command = "ulimit -f 1024; exec " + std::string(FPO_EXE_PATH) + " generate --store " + store +
                              " --method random --n 1000..8000:500 --quiet 2>" + err;
  const int status = std::system(("sh -c '" + command + "'").c_str());
  ASSERT_TRUE(WIFEXITED(status)) << "fpo was killed by a signal";
  const std::string message = read_file(err);
  EXPECT_EQ(WEXITSTATUS(status), 1) << message;
  EXPECT_NE(message.find("cannot write to store"), std::string::npos) << message;
  EXPECT_EQ(std::count(message.begin(), message.end(), '\n'), 1) << message;
  EXPECT_EQ(query_text(store, "PRAGMA integrity_check"), "ok");
}

// fpo spectrum / zoneplate asking for a set the store lacks: refused (exit
// 2), and a version 1 store stays version 1, byte for byte.
TEST(StorePromisesCli, RefusedAnalysisRequestLeavesAnOlderStoreAsItWas) {
  TempDir dir;
  const std::string store = dir.file("v1.sqlite");
  {
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(store.c_str(), &db), SQLITE_OK);
    const std::string schema = read_file(std::string(FPO_TEST_DATA_DIR) + "/schema-v1.sql");
    ASSERT_EQ(sqlite3_exec(db, schema.c_str(), nullptr, nullptr, nullptr), SQLITE_OK) << sqlite3_errmsg(db);
    sqlite3_close(db);
  }
  ASSERT_EQ(query_text(store, "PRAGMA user_version"), "1");
  const std::string before = read_file(store);
  for (const std::string& args : {"spectrum --store " + store + " --method fpo --n 256 --out " + dir.file("s.exr"),
                                  "zoneplate --store " + store + " --method fpo --spp 16 --out " + dir.file("z.exr")}) {
    const auto run = run_fpo(args, dir);
    EXPECT_EQ(run.exit_code, 2) << args << "\n" << run.err;
    EXPECT_TRUE(read_file(store) == before) << args << ": the store changed";
  }
  EXPECT_EQ(query_text(store, "PRAGMA user_version"), "1");
}

// One rule for every command and the library: a store argument is a file
// path, never an SQLite URI. "file:u.sqlite" is a file of that name.
TEST(StorePromisesCli, AStoreArgumentIsAlwaysAPathNeverAUri) {
  TempDir dir;
  const std::string in_dir = "cd " + dir.file("") + " && " + std::string(FPO_EXE_PATH) + " ";
  ASSERT_EQ(std::system((in_dir + "generate --store file:u.sqlite --n 64 --max-passes 5 --quiet >/dev/null").c_str()),
            0);
  EXPECT_TRUE(exists(dir.file("file:u.sqlite"))) << "the store is the file named by the path";
  EXPECT_FALSE(exists(dir.file("u.sqlite"))) << "the path was read as an SQLite URI";
  EXPECT_EQ(std::system((in_dir + "export --store file:u.sqlite --n 64 --stored-seed 0 >/dev/null").c_str()), 0);
  fpo_store* store = nullptr;
  EXPECT_EQ(fpo_store_open(dir.file("file:u.sqlite").c_str(), FPO_OPEN_DEFAULT, &store), FPO_OK) << fpo_open_errmsg();
  fpo_store_close(store);
  // A URI's query is part of the name too: nothing of it reaches SQLite.
  ASSERT_EQ(std::system(
                (in_dir + "generate --store 'v.sqlite?mode=memory' --n 64 --method random --quiet >/dev/null").c_str()),
            0);
  EXPECT_TRUE(exists(dir.file("v.sqlite?mode=memory")));
}

}  // namespace

// fpo stats --points: a finite number too small for a double is that number
// rounded (0), and every bad file is one line naming the problem, exit 2.
TEST(StorePromisesCli, PointFileIsParsedExactlyAndEveryBadFileIsOneLine) {
  TempDir dir;
  const std::string tiny = dir.file("tiny.txt");
  fpo_test::write_file(tiny, "1e-400 0.5\n0.5 0.25\n0.25,1e-320\n");
  const auto ok = run_fpo("stats --points " + tiny, dir);
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_NE(ok.out.find("n          3\n"), std::string::npos) << ok.out;

  struct Bad {
    std::string name, contents, expected;
  };
  const std::vector<Bad> bad = {
      {"empty-field.txt", "0.5,0.5\n0.1,,0.2\n", "bad.txt:2: empty field"},
      {"trailing-comma.txt", "0.1,0.2,\n0.3,0.4\n", "bad.txt:1: empty field"},
      {"three.txt", "0.1 0.2 0.3\n0.3 0.4\n", "bad.txt:1: expected two numbers"},
      {"nul.txt", std::string("0.5 0.5\n0.1\0x 0.2\n", 18), "bad.txt:2: '0.1\\x00x': not a number"},
      {"huge.txt", "0.5 0.5\n1e400 0.2\n", "bad.txt:2: '1e400': too large"},
      {"outside.txt", "0.5 0.5\n1 0.2\n", "bad.txt:2: point outside [0,1)^2"},
      {"nan.txt", "0.5 0.5\nnan 0.2\n", "bad.txt:2: 'nan': not a finite number"},
      {"one.txt", "0.5 0.5\n", "holds fewer than 2 points"},
  };
  for (const Bad& b : bad) {
    const std::string file = dir.file("bad.txt");
    fpo_test::write_file(file, b.contents);
    const auto run = run_fpo("stats --points " + file, dir);
    EXPECT_EQ(run.exit_code, 2) << b.name << ": " << run.err;
    EXPECT_NE(run.err.find(b.expected), std::string::npos) << b.name << ": " << run.err;
    EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << b.name << ": " << run.err;
    EXPECT_EQ(run.out, "") << b.name;
  }
  for (const std::string& path : {dir.file(""), dir.file("missing.txt")}) {
    const auto run = run_fpo("stats --points " + path, dir);
    EXPECT_EQ(run.exit_code, 2) << path << ": " << run.err;
    EXPECT_NE(run.err.find(path == dir.file("") ? "is a directory" : "no such file"), std::string::npos) << run.err;
    EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
  }
}

// fpo partition splits the stored sets of every method (a baseline's split is
// a comparison, as fpo generate --subsets makes for any method), and
// --method picks one; the help says so.
TEST(StorePromisesCli, PartitionSplitsSetsOfEveryMethodOrTheOneAsked) {
  TempDir dir;
  const std::string store = dir.file("methods.sqlite");
  for (const char* method : {"random", "jittered"})
    ASSERT_EQ(run_fpo("generate --store " + store + " --n 64 --method " + method + " --quiet", dir).exit_code, 0);
  const auto all = run_fpo("partition --store " + store + " --n 64 --subsets 2 --partition-method greedy --quiet", dir);
  ASSERT_EQ(all.exit_code, 0) << all.err;
  const auto split_sets = [&](int k) {
    return query_text(store,
                      "SELECT group_concat(x, ' ') FROM (SELECT s.method || ':' || p.k AS x FROM point_partition p "
                      "JOIN point_set s USING (set_id) WHERE p.k = " +
                          std::to_string(k) + " ORDER BY s.method)");
  };
  EXPECT_EQ(split_sets(2), "jittered:2 random:2");
  const auto one = run_fpo(
      "partition --store " + store + " --n 64 --subsets 4 --method jittered --partition-method greedy --quiet", dir);
  ASSERT_EQ(one.exit_code, 0) << one.err;
  EXPECT_EQ(split_sets(4), "jittered:4");

  const std::string before = read_file(store);
  const auto none = run_fpo("partition --store " + store + " --n 64 --subsets 2 --method fpo-global", dir);
  EXPECT_EQ(none.exit_code, 2) << none.err;
  EXPECT_NE(none.err.find("no set with n = 64 of method 'fpo-global'"), std::string::npos) << none.err;
  EXPECT_EQ(std::count(none.err.begin(), none.err.end(), '\n'), 1) << none.err;
  EXPECT_TRUE(read_file(store) == before);
  const auto help = run_fpo("partition --help", dir);
  EXPECT_NE(help.out.find("whatever method made it"), std::string::npos) << help.out;
  EXPECT_NE(help.out.find("--method M"), std::string::npos) << help.out;
}

void exec_sql(const std::string& path, const std::string& sql) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  EXPECT_EQ(sqlite3_exec(db, sql.c_str(), nullptr, nullptr, nullptr), SQLITE_OK) << sql << ": " << sqlite3_errmsg(db);
  sqlite3_close(db);
}

std::size_t lines(const std::string& text) { return std::count(text.begin(), text.end(), '\n'); }

// A store in WAL mode (an older fpo, another tool) is switched back to one
// file by the next writing command. While another connection holds it, the
// command says so in one line and exits 1; fpo upgrade finishes it later.
TEST(StorePromisesCli, AWalStoreIsSwitchedBackOrTheCommandSaysWhoHoldsIt) {
  TempDir dir;
  const std::string store = dir.file("wal.sqlite");
  ASSERT_EQ(run_fpo("generate --store " + store + " --n 64 --method random --quiet", dir).exit_code, 0);
  exec_sql(store, "PRAGMA journal_mode = WAL");
  ASSERT_EQ(query_text(store, "PRAGMA journal_mode"), "wal");
  const auto free_run = run_fpo("generate --store " + store + " --n 96 --method random --quiet", dir);
  EXPECT_EQ(free_run.exit_code, 0) << free_run.err;
  EXPECT_EQ(query_text(store, "PRAGMA journal_mode"), "delete");

  exec_sql(store, "PRAGMA journal_mode = WAL");
  sqlite3* holder = nullptr;  // a renderer that opened the WAL store and keeps it
  ASSERT_EQ(sqlite3_open_v2(store.c_str(), &holder, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(holder, "SELECT count(*) FROM point_set", nullptr, nullptr, nullptr), SQLITE_OK);
  const auto held = run_fpo("generate --store " + store + " --n 128 --method random --quiet", dir);
  EXPECT_EQ(held.exit_code, 1) << held.err;
  EXPECT_NE(held.err.find("still in WAL mode"), std::string::npos) << held.err;
  EXPECT_NE(held.err.find("fpo upgrade --store " + store), std::string::npos) << held.err;
  EXPECT_EQ(lines(held.err), 1u) << held.err;
  sqlite3_close(holder);

  const auto upgraded = run_fpo("upgrade --store " + store, dir);
  EXPECT_EQ(upgraded.exit_code, 0) << upgraded.err;
  EXPECT_FALSE(exists(store + "-wal"));
  const std::string copy = dir.file("copy.sqlite");
  fpo_test::write_file(copy, read_file(store));
  EXPECT_EQ(query_text(copy, "PRAGMA journal_mode"), "delete");
  EXPECT_EQ(query_text(copy, "SELECT group_concat(n, ' ') FROM (SELECT n FROM point_set ORDER BY n)"), "64 96 128");
}

// A writer killed mid-transaction: fpo's read-only commands refuse the store
// with one line (exit 2) naming the cure, and the cure, any writing command,
// rolls it back to the store as it was.
TEST(StorePromisesCli, AStoreLeftMidWriteIsRefusedByReadersAndRecoveredByAWriter) {
  TempDir dir;
  const std::string store = dir.file("killed.sqlite");
  ASSERT_EQ(run_fpo("generate --store " + store + " --n 64 --method random --quiet", dir).exit_code, 0);
  const std::string before = run_fpo("export --store " + store + " --n 64 --stored-seed 0", dir).out;
  const pid_t child = fork();
  ASSERT_NE(child, -1);
  if (child == 0) {
    sqlite3* db = nullptr;
    sqlite3_open(store.c_str(), &db);
    sqlite3_exec(db,
                 "PRAGMA cache_size = 2; BEGIN IMMEDIATE;"
                 " WITH RECURSIVE i(x) AS (SELECT 1 UNION ALL SELECT x + 1 FROM i WHERE x < 200)"
                 " INSERT INTO store_info (key, value) SELECT 'filler ' || x, randomblob(5000) FROM i;"
                 " UPDATE point_set SET points = randomblob(length(points))",
                 nullptr, nullptr, nullptr);
    _exit(0);  // killed: no rollback
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(exists(store + "-journal"));
  for (const std::string& args : {"export --store " + store + " --n 64 --stored-seed 0", "stats --store " + store}) {
    const auto run = run_fpo(args, dir);
    EXPECT_EQ(run.exit_code, 2) << args << ": " << run.err;
    EXPECT_NE(run.err.find("mid-write"), std::string::npos) << args << ": " << run.err;
    EXPECT_NE(run.err.find("fpo upgrade"), std::string::npos) << args << ": " << run.err;
    EXPECT_EQ(lines(run.err), 1u) << args << ": " << run.err;
    EXPECT_EQ(run.out, "") << args;
  }
  const auto recovered = run_fpo("upgrade --store " + store, dir);
  EXPECT_EQ(recovered.exit_code, 0) << recovered.err;
  EXPECT_FALSE(exists(store + "-journal"));
  EXPECT_EQ(query_text(store, "PRAGMA integrity_check"), "ok");
  EXPECT_EQ(run_fpo("export --store " + store + " --n 64 --stored-seed 0", dir).out, before);
}

// Read-only media: a finished store on a read-only mount opens in the runtime
// (default flags) and in fpo's read-only commands; writing commands refuse it
// with exit 2 and leave it as it was.
TEST(StorePromisesCli, AFinishedStoreIsReadFromAReadOnlyMount) {
  TempDir dir;
  const std::string mount_point = dir.file("media");
  std::system(("mkdir -p " + mount_point).c_str());
  if (mount("tmpfs", mount_point.c_str(), "tmpfs", 0, "size=4m") != 0)
    GTEST_SKIP() << "cannot mount a tmpfs (needs root with CAP_SYS_ADMIN)";
  const std::string store = mount_point + "/s.sqlite";
  const auto made = run_fpo("generate --store " + store + " --n 64 --max-passes 5 --quiet", dir);
  const bool remounted = mount("tmpfs", mount_point.c_str(), "tmpfs", MS_REMOUNT | MS_RDONLY, nullptr) == 0;
  fpo_store* opened = nullptr;
  const int open_rc = remounted ? fpo_store_open(store.c_str(), FPO_OPEN_DEFAULT, &opened) : -1;
  const std::string open_message = fpo_open_errmsg();
  int lookup_rc = -1;
  if (opened != nullptr) {
    fpo_query q;
    fpo_query_init(&q, 64);
    fpo_set* set = nullptr;
    lookup_rc = fpo_store_lookup(opened, &q, &set);
    fpo_set_release(set);
    fpo_store_close(opened);
  }
  const auto exported = run_fpo("export --store " + store + " --n 64 --stored-seed 0", dir);
  const auto stats = run_fpo("stats --store " + store, dir);
  const auto write = run_fpo("generate --store " + store + " --n 96 --method random --quiet", dir);
  umount(mount_point.c_str());
  ASSERT_EQ(made.exit_code, 0) << made.err;
  ASSERT_TRUE(remounted) << "remounting read-only failed";
  EXPECT_EQ(open_rc, FPO_OK) << open_message;
  EXPECT_EQ(lookup_rc, FPO_OK);
  EXPECT_EQ(exported.exit_code, 0) << exported.err;
  EXPECT_EQ(lines(exported.out), 64u);
  EXPECT_EQ(stats.exit_code, 0) << stats.err;
  EXPECT_EQ(write.exit_code, 2) << write.err;
  EXPECT_EQ(lines(write.err), 1u) << write.err;
}
