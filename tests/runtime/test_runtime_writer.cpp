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
#include <utility>

#include "fpo/fpo.h"
#include "fpo/fpo.hpp"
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

// A writer in another connection holding the store's exclusive lock (a
// commit in progress), until release().
class LockHolder {
 public:
  explicit LockHolder(const std::string& path) {
    EXPECT_EQ(sqlite3_open(path.c_str(), &db_), SQLITE_OK);
    EXPECT_EQ(sqlite3_exec(db_, "PRAGMA journal_mode = DELETE; BEGIN EXCLUSIVE", nullptr, nullptr, nullptr), SQLITE_OK)
        << sqlite3_errmsg(db_);
  }
  void release() {
    if (db_ != nullptr) sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
    sqlite3_close(db_);
    db_ = nullptr;
  }
  ~LockHolder() { release(); }
  LockHolder(const LockHolder&) = delete;
  LockHolder& operator=(const LockHolder&) = delete;

 private:
  sqlite3* db_ = nullptr;
};

// An open with busy_timeout_ms; its result, and how long it took in seconds.
std::pair<int, double> timed_open(const std::string& path, int busy_timeout_ms, fpo_store** store) {
  fpo_open_options o;
  fpo_open_options_init(&o);
  o.busy_timeout_ms = busy_timeout_ms;
  const auto start = std::chrono::steady_clock::now();
  const int rc = fpo_store_open(path.c_str(), &o, store);
  return {rc, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()};
}

std::string one_set_store(const fpo_test::TempDir& dir) {
  const std::string path = dir.file("locked.sqlite");
  fpo_rt::StoreBuilder b(path);
  b.add_set(fpo_rt::SetRow{"fpo-global", 64, 0});
  b.add_set(fpo_rt::SetRow{"fpo-global", 96, 0});
  return path;
}

// The busy timeout is an open option: an open of a store a writer holds
// locked waits about that long, then gives FPO_BUSY with one line; 0 fails
// at once. (The upper bounds leave room for a loaded machine.)
TEST(BusyTimeout, AnOpenWaitsTheTimeoutThenSaysBusyAndZeroFailsAtOnce) {
  fpo_test::TempDir dir;
  const std::string path = one_set_store(dir);
  fpo_open_options defaults;
  fpo_open_options_init(&defaults);
  EXPECT_EQ(defaults.busy_timeout_ms, FPO_DEFAULT_BUSY_TIMEOUT_MS);

  LockHolder writer(path);
  fpo_store* store = nullptr;
  const auto [waited_rc, waited] = timed_open(path, 400, &store);
  EXPECT_EQ(waited_rc, FPO_BUSY) << fpo_open_errmsg();
  EXPECT_EQ(store, nullptr);
  EXPECT_GE(waited, 0.38);
  EXPECT_LT(waited, 3.0);
  const std::string message = fpo_open_errmsg();
  EXPECT_NE(message.find("is being written"), std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;

  const auto [at_once_rc, at_once] = timed_open(path, 0, &store);
  EXPECT_EQ(at_once_rc, FPO_BUSY) << fpo_open_errmsg();
  EXPECT_LT(at_once, 0.2);
  EXPECT_LT(at_once, waited / 2);

  // The C++ wrapper passes the option through.
  try {
    fpo::Store::open(path, FPO_OPEN_DEFAULT, FPO_DEFAULT_CACHE_BYTES, 0);
    ADD_FAILURE() << "opened a locked store";
  } catch (const fpo::Error& e) {
    EXPECT_EQ(e.code(), FPO_BUSY) << e.what();
  }
}

// The open really waits: a writer that lets go within the timeout is waited
// for, and the open succeeds.
TEST(BusyTimeout, AWriterThatFinishesWithinTheTimeoutIsWaitedFor) {
  fpo_test::TempDir dir;
  const std::string path = one_set_store(dir);
  LockHolder writer(path);
  std::thread release([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    writer.release();
  });
  fpo_store* store = nullptr;
  const auto [rc, seconds] = timed_open(path, 20000, &store);
  release.join();
  EXPECT_EQ(rc, FPO_OK) << fpo_open_errmsg();
  EXPECT_GE(seconds, 0.15);
  fpo_store_close(store);
}

// The timeout holds for the store's later reads too, and a negative one is
// refused.
TEST(BusyTimeout, LookupsWaitTheSameTimeoutAndANegativeOneIsInvalid) {
  fpo_test::TempDir dir;
  const std::string path = one_set_store(dir);
  fpo_store* store = nullptr;
  ASSERT_EQ(timed_open(path, 300, &store).first, FPO_OK) << fpo_open_errmsg();
  {
    LockHolder writer(path);
    fpo_set* set = nullptr;
    const auto start = std::chrono::steady_clock::now();
    EXPECT_EQ(fpo_store_find(store, nullptr, 96, 0, &set), FPO_BUSY) << fpo_store_errmsg(store);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_GE(seconds, 0.28);
    EXPECT_LT(seconds, 3.0);
    EXPECT_EQ(set, nullptr);
  }
  fpo_set* set = nullptr;
  EXPECT_EQ(fpo_store_find(store, nullptr, 96, 0, &set), FPO_OK) << fpo_store_errmsg(store);
  fpo_set_release(set);
  fpo_store_close(store);

  EXPECT_EQ(timed_open(path, -1, &store).first, FPO_INVALID_ARGUMENT);
  EXPECT_EQ(store, nullptr);
  EXPECT_NE(std::string(fpo_open_errmsg()).find("busy_timeout_ms is -1"), std::string::npos) << fpo_open_errmsg();
}

}  // namespace
