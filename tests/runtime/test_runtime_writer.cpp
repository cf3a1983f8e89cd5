// SPDX-License-Identifier: MIT
// The runtime opening a store while another connection writes to it: every
// open reads one consistent state or says the store is busy, never that a
// healthy store is corrupt. The writer grows the file with each commit and,
// like fpo generate before 0.1's store hardening, switches the journal mode
// between WAL and DELETE, so the length check at open races both. Run under
// ThreadSanitizer with -DFPO_SANITIZE=thread.
#include <gtest/gtest.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <map>
#include <string>
#include <thread>

#include "fpo/fpo.h"
#include "support/runtime_store_builder.h"
#include "support/test_helpers.h"

namespace {

// Commits growing filler rows until `stop`, switching journal modes now and
// then. Its own connection, as another process would have.
void write_until(const std::string& path, const std::atomic<bool>& stop, std::atomic<long>& commits) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  sqlite3_busy_timeout(db, 5000);
  // No fsync: more commits per second, more chances for the race.
  sqlite3_exec(db, "PRAGMA synchronous = OFF", nullptr, nullptr, nullptr);
  for (long i = 0; !stop.load(); ++i) {
    // Mode switches fail while a reader holds the file; that is fine.
    if (i % 8 == 0)
      sqlite3_exec(db, i % 16 == 0 ? "PRAGMA journal_mode = WAL" : "PRAGMA journal_mode = DELETE", nullptr, nullptr,
                   nullptr);
    const std::string sql = "BEGIN IMMEDIATE; INSERT INTO store_info (key, value) VALUES ('filler " +
                            std::to_string(i) + "', randomblob(12000)); COMMIT";
    if (sqlite3_exec(db, sql.c_str(), nullptr, nullptr, nullptr) == SQLITE_OK)
      commits.fetch_add(1);
    else
      sqlite3_exec(db, "ROLLBACK", nullptr, nullptr, nullptr);
  }
  sqlite3_exec(db, "PRAGMA journal_mode = DELETE", nullptr, nullptr, nullptr);
  sqlite3_close(db);
}

TEST(StoreBeingWritten, OpensReadConsistentlyAndNeverReportCorrupt) {
  fpo_test::TempDir dir;
  const std::string path = dir.file("written.sqlite");
  {
    fpo_rt::StoreBuilder b(path);
    for (int64_t seed = 0; seed < 4; ++seed) b.add_set(fpo_rt::SetRow{"fpo-global", 64, seed});
  }
  std::atomic<bool> stop{false};
  std::atomic<long> commits{0};
  std::thread writer(write_until, path, std::cref(stop), std::ref(commits));

  std::map<int, long> codes;
  std::string corrupt_message;
  const auto start = std::chrono::steady_clock::now();
  long opens = 0;
  // At least 1.5 s and 400 commits (or 20 s on a very slow machine): the
  // race the old length check lost showed about once per thousand opens.
  while (true) {
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if ((elapsed > 1.5 && commits.load() >= 400) || elapsed > 20) break;
    fpo_store* store = nullptr;
    int rc = fpo_store_open(path.c_str(), FPO_OPEN_DEFAULT, &store);
    std::string message = rc != FPO_OK ? fpo_open_errmsg() : "";
    if (rc == FPO_OK) {
      fpo_query q;
      fpo_query_init(&q, 64);
      q.seed_index = static_cast<uint32_t>(opens % 4);
      fpo_set* set = nullptr;
      rc = fpo_store_lookup(store, &q, &set);
      if (rc != FPO_OK)
        message = fpo_store_errmsg(store);
      else
        EXPECT_EQ(fpo_set_size(set), 64u);
      fpo_set_release(set);
      fpo_store_close(store);
    }
    ++opens;
    ++codes[rc];
    if (rc == FPO_CORRUPT && corrupt_message.empty()) corrupt_message = message;
    if (rc != FPO_OK && rc != FPO_BUSY) ADD_FAILURE() << "open " << opens << ": " << fpo_errstr(rc) << ": " << message;
    if (::testing::Test::HasFailure()) break;
  }
  stop = true;
  writer.join();
  EXPECT_EQ(codes[FPO_CORRUPT], 0) << corrupt_message;
  EXPECT_GT(codes[FPO_OK], opens / 2) << "most opens while a writer works succeed";
  EXPECT_GT(commits.load(), 0);
  std::printf("%ld opens, %ld commits meanwhile\n", opens, commits.load());
}

// A store whose writer was killed mid-transaction: its hot journal beside it
// and, with the small page cache spilling, half the transaction in the file.
void leave_mid_write(const std::string& path) {
  {
    fpo_rt::StoreBuilder b(path);
    b.add_set(fpo_rt::SetRow{"fpo-global", 64, 0});
  }
  const pid_t child = fork();
  ASSERT_NE(child, -1);
  if (child == 0) {
    sqlite3* db = nullptr;
    sqlite3_open(path.c_str(), &db);
    sqlite3_exec(db,
                 "PRAGMA journal_mode = DELETE; PRAGMA cache_size = 2; BEGIN IMMEDIATE;"
                 " WITH RECURSIVE i(x) AS (SELECT 1 UNION ALL SELECT x + 1 FROM i WHERE x < 200)"
                 " INSERT INTO store_info (key, value) SELECT 'filler ' || x, randomblob(5000) FROM i;"
                 " UPDATE point_set SET points = randomblob(length(points))",
                 nullptr, nullptr, nullptr);
    _exit(0);  // killed: no rollback, no close
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(std::ifstream(path + "-journal").good()) << "the child left no hot journal";
}

int open_with(const std::string& path, int flags, fpo_store** store) {
  fpo_open_options o;
  fpo_open_options_init(&o);
  o.flags = flags;
  return fpo_store_open(path.c_str(), &o, store);
}

// A hot journal only a writer can roll back: a read-only opener says so with
// FPO_BUSY, and so does FPO_OPEN_IMMUTABLE, which would otherwise read the
// half-written file as it is. The store itself is not corrupt.
TEST(StoreBeingWritten, LeftMidWriteIsBusyWithAMessageImmutableToo) {
  fpo_test::TempDir dir;
  const std::string path = dir.file("killed.sqlite");
  leave_mid_write(path);
  if (HasFatalFailure()) return;
  for (const int flags : {FPO_OPEN_DEFAULT, FPO_OPEN_IMMUTABLE}) {
    fpo_store* store = nullptr;
    EXPECT_EQ(open_with(path, flags, &store), FPO_BUSY) << "flags " << flags << ": " << fpo_open_errmsg();
    EXPECT_EQ(store, nullptr);
    EXPECT_NE(std::string(fpo_open_errmsg()).find("mid-write"), std::string::npos) << fpo_open_errmsg();
    fpo_store_close(store);
  }
  EXPECT_STREQ(fpo_errstr(FPO_BUSY), "store busy");
  // A writer rolls the journal back; then the store opens as it was, both ways.
  {
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
    EXPECT_EQ(sqlite3_exec(db, "SELECT count(*) FROM point_set", nullptr, nullptr, nullptr), SQLITE_OK);
    sqlite3_close(db);
  }
  for (const int flags : {FPO_OPEN_DEFAULT, FPO_OPEN_IMMUTABLE}) {
    fpo_store* store = nullptr;
    ASSERT_EQ(open_with(path, flags, &store), FPO_OK) << fpo_open_errmsg();
    fpo_query q;
    fpo_query_init(&q, 64);
    fpo_set* set = nullptr;
    EXPECT_EQ(fpo_store_lookup(store, &q, &set), FPO_OK) << fpo_store_errmsg(store);
    fpo_set_release(set);
    fpo_store_close(store);
  }
}

// FPO_OPEN_IMMUTABLE does not read a -wal file: a store whose last commits
// are only there (left by a killed writer in WAL mode) is refused with
// FPO_BUSY, not served without them. A default open reads them.
TEST(StoreBeingWritten, ImmutableOpenRefusesCommitsOnlyInTheWal) {
  fpo_test::TempDir dir;
  const std::string path = dir.file("wal.sqlite");
  {
    fpo_rt::StoreBuilder b(path);
    b.add_set(fpo_rt::SetRow{"fpo-global", 64, 0});
  }
  const pid_t child = fork();
  ASSERT_NE(child, -1);
  if (child == 0) {
    sqlite3* db = nullptr;
    sqlite3_open(path.c_str(), &db);
    sqlite3_exec(db,
                 "PRAGMA journal_mode = WAL; PRAGMA wal_autocheckpoint = 0;"
                 " INSERT INTO store_info (key, value) VALUES ('only in the wal', 1)",
                 nullptr, nullptr, nullptr);
    _exit(0);  // killed: no checkpoint, no close
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(std::ifstream(path + "-wal").good()) << "the child left no -wal";
  fpo_store* store = nullptr;
  EXPECT_EQ(open_with(path, FPO_OPEN_IMMUTABLE, &store), FPO_BUSY) << fpo_open_errmsg();
  EXPECT_EQ(store, nullptr);
  EXPECT_NE(std::string(fpo_open_errmsg()).find("-wal"), std::string::npos) << fpo_open_errmsg();
  fpo_store_close(store);
  ASSERT_EQ(open_with(path, FPO_OPEN_DEFAULT, &store), FPO_OK) << fpo_open_errmsg();
  fpo_store_close(store);
}

}  // namespace
