// SPDX-License-Identifier: MIT
// The store API against small stores built here from data-schema/schema.sql.
#include <gtest/gtest.h>
#include <sqlite3.h>
#include <unistd.h>  // getpid, for unique temp directories

#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "fpo/fpo.h"
#include "fpo/fpo.hpp"
#include "support/runtime_store_builder.h"

namespace fs = std::filesystem;

namespace {

// The shared builders' layouts and deterministic points.
using fpo_rt::encode;
using fpo_rt::points_for;
std::string read_file(const fs::path& path) { return fpo_rt::read_text(path.string()); }

struct Row {
  Row(std::string m, uint32_t count, int64_t s, double davg, std::string p = "{}", std::string b = "")
      : method(std::move(m)), n(count), seed(s), delta_avg(davg), params(std::move(p)), blob(std::move(b)) {}
  std::string method;
  uint32_t n;
  int64_t seed;
  double delta_avg;
  std::string params;
  std::string blob;  // empty: encode(points_for(n, seed))
};

void exec(sqlite3* db, const std::string& sql) {
  char* err = nullptr;
  const int rc = sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &err);
  const std::string msg = err ? err : "";
  sqlite3_free(err);
  ASSERT_EQ(rc, SQLITE_OK) << msg << "\nin: " << sql;
}

// Creates a store with the real schema and the given rows (the shared builder).
void make_store(const fs::path& path, const std::vector<Row>& rows, const std::string& extra_sql = "") {
  fpo_rt::StoreBuilder store(path.string());
  for (const Row& r : rows) {
    fpo_rt::SetRow row(r.method, r.n, r.seed, r.delta_avg);
    row.params = r.params;
    row.blob = r.blob;
    store.add_set(row);
  }
  if (!extra_sql.empty()) store.exec(extra_sql);
}

// Seeds inserted out of order; n = 512 has a second method and a non-FPO set.
std::vector<Row> standard_rows() {
  std::vector<Row> rows;
  for (int64_t seed : {3, 0, 2, 1}) rows.push_back({"fpo-global", 256, seed, 0.9});
  rows.push_back({"fpo-global", 512, 5, 0.9});
  rows.push_back({"fpo-local", 512, 7, 0.8});
  rows.push_back({"random", 512, 1, 0.3});
  rows.push_back({"fpo-global", 64, 0, 0.9});
  return rows;
}

class StoreTest : public testing::Test {
 protected:
  void SetUp() override {
    static std::atomic<int> counter{0};
    const auto* info = testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("fpo-runtime-test-" + std::to_string(::getpid()) + "-" + info->name() + "-" + std::to_string(counter++));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path path(const std::string& name) const { return dir_ / name; }

  // Opens a store, expecting success.
  fpo_store* open(const fs::path& p, int flags = FPO_OPEN_DEFAULT) {
    fpo_store* s = nullptr;
    fpo_open_options o;
    fpo_open_options_init(&o);
    o.flags = flags;
    EXPECT_EQ(fpo_store_open(p.c_str(), &o, &s), FPO_OK) << fpo_open_errmsg();
    return s;
  }

  // Opens a store, expecting `code`; returns the message.
  std::string open_fails(const fs::path& p, int code) {
    fpo_store* s = reinterpret_cast<fpo_store*>(this);  // must be reset to NULL
    EXPECT_EQ(fpo_store_open(p.c_str(), nullptr, &s), code) << fpo_open_errmsg();
    EXPECT_EQ(s, nullptr);
    fpo_store_close(s == reinterpret_cast<fpo_store*>(this) ? nullptr : s);
    return fpo_open_errmsg();
  }

  fs::path dir_;
};

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

}  // namespace

TEST_F(StoreTest, FindReturnsTheStoredPointsBitwise) {
  make_store(path("s.fpo"), standard_rows());
  fpo_store* store = open(path("s.fpo"));
  ASSERT_NE(store, nullptr);
  int version = 0;
  EXPECT_EQ(fpo_store_schema_version(store, &version), FPO_OK);
  EXPECT_EQ(version, FPO_STORE_SCHEMA_VERSION);

  fpo_set* set = nullptr;
  ASSERT_EQ(fpo_store_find(store, nullptr, 256, 2, &set), FPO_OK) << fpo_store_errmsg(store);
  ASSERT_EQ(fpo_set_size(set), 256u);
  EXPECT_EQ(fpo_set_stored_seed(set), 2u);
  EXPECT_STREQ(fpo_set_method(set), "fpo-global");
  const std::vector<double> expected = points_for(256, 2);
  EXPECT_EQ(std::memcmp(fpo_set_points(set), expected.data(), expected.size() * sizeof(double)), 0);
  fpo_set_release(set);
  fpo_store_close(store);
}

TEST_F(StoreTest, SeedIndexOrdersBySeed) {
  make_store(path("s.fpo"), standard_rows());
  fpo_store* store = open(path("s.fpo"));
  uint32_t count = 0;
  ASSERT_EQ(fpo_store_count(store, nullptr, 256, &count), FPO_OK);
  EXPECT_EQ(count, 4u);
  for (uint32_t i = 0; i < 4; ++i) {
    fpo_set* set = nullptr;
    ASSERT_EQ(fpo_store_find(store, nullptr, 256, i, &set), FPO_OK);
    EXPECT_EQ(fpo_set_stored_seed(set), i);  // stored seeds are 0..3, inserted shuffled
    fpo_set_release(set);
  }
  fpo_store_close(store);
}

TEST_F(StoreTest, MethodFilter) {
  make_store(path("s.fpo"), standard_rows());
  fpo_store* store = open(path("s.fpo"));
  uint32_t count = 0;
  // Any FPO method: fpo-global seed 5 and fpo-local seed 7, not "random".
  ASSERT_EQ(fpo_store_count(store, nullptr, 512, &count), FPO_OK);
  EXPECT_EQ(count, 2u);
  fpo_set* set = nullptr;
  ASSERT_EQ(fpo_store_find(store, nullptr, 512, 0, &set), FPO_OK);
  EXPECT_EQ(fpo_set_stored_seed(set), 5u);
  fpo_set_release(set);
  ASSERT_EQ(fpo_store_find(store, nullptr, 512, 1, &set), FPO_OK);
  EXPECT_EQ(fpo_set_stored_seed(set), 7u);
  EXPECT_STREQ(fpo_set_method(set), "fpo-local");
  fpo_set_release(set);

  ASSERT_EQ(fpo_store_find(store, "fpo-local", 512, 0, &set), FPO_OK);
  EXPECT_EQ(fpo_set_stored_seed(set), 7u);
  fpo_set_release(set);
  ASSERT_EQ(fpo_store_find(store, "random", 512, 0, &set), FPO_OK);
  EXPECT_EQ(fpo_set_stored_seed(set), 1u);
  EXPECT_STREQ(fpo_set_method(set), "random");
  fpo_set_release(set);
  ASSERT_EQ(fpo_store_count(store, "random", 512, &count), FPO_OK);
  EXPECT_EQ(count, 1u);
  ASSERT_EQ(fpo_store_count(store, "fpo-local", 256, &count), FPO_OK);
  EXPECT_EQ(count, 0u);
  fpo_store_close(store);
}

// Several sets per seed: the best delta_avg wins, ties go to the lower set_id.
TEST_F(StoreTest, OneSetPerSeedPrefersBestAverageMindist) {
  std::vector<Row> rows = {
      {"fpo-global", 128, 4, 0.85, "{\"a\":1}"},
      {"fpo-local", 128, 4, 0.95, "{}", encode(points_for(128, 1004))},  // best for seed 4
      {"fpo-global", 128, 4, 0.90, "{\"a\":2}"},
      {"fpo-global", 128, 9, 0.90, "{\"a\":1}", encode(points_for(128, 1009))},  // tie, first
      {"fpo-global", 128, 9, 0.90, "{\"a\":2}"},
  };
  make_store(path("s.fpo"), rows);
  fpo_store* store = open(path("s.fpo"));
  uint32_t count = 0;
  ASSERT_EQ(fpo_store_count(store, nullptr, 128, &count), FPO_OK);
  EXPECT_EQ(count, 2u);

  fpo_set* set = nullptr;
  ASSERT_EQ(fpo_store_find(store, nullptr, 128, 0, &set), FPO_OK);
  EXPECT_EQ(fpo_set_stored_seed(set), 4u);
  EXPECT_STREQ(fpo_set_method(set), "fpo-local");
  EXPECT_EQ(fpo_set_points(set)[0], points_for(128, 1004)[0]);
  fpo_set_release(set);
  ASSERT_EQ(fpo_store_find(store, nullptr, 128, 1, &set), FPO_OK);
  EXPECT_EQ(fpo_set_stored_seed(set), 9u);
  EXPECT_EQ(fpo_set_points(set)[0], points_for(128, 1009)[0]);
  fpo_set_release(set);

  // Within one method the same rule picks among parameter variants.
  ASSERT_EQ(fpo_store_find(store, "fpo-global", 128, 0, &set), FPO_OK);
  EXPECT_EQ(fpo_set_stored_seed(set), 4u);
  EXPECT_EQ(fpo_set_points(set)[0], points_for(128, 4)[0]);  // the 0.90 row
  fpo_set_release(set);
  fpo_store_close(store);
}

TEST_F(StoreTest, NotFoundSaysWhichKind) {
  make_store(path("s.fpo"), standard_rows());
  fpo_store* store = open(path("s.fpo"));
  fpo_set* set = reinterpret_cast<fpo_set*>(store);

  EXPECT_EQ(fpo_store_find(store, nullptr, 300, 0, &set), FPO_NOT_FOUND);
  EXPECT_EQ(set, nullptr);
  EXPECT_STREQ(fpo_store_errmsg(store), "no set with n = 300 (nearest stored: 256 below, 512 above)");

  EXPECT_EQ(fpo_store_find(store, nullptr, 256, 9, &set), FPO_NOT_FOUND);
  EXPECT_STREQ(fpo_store_errmsg(store), "only 4 sets with n = 256; seed index 9 requested");

  EXPECT_EQ(fpo_store_find(store, nullptr, 10, 0, &set), FPO_NOT_FOUND);
  EXPECT_STREQ(fpo_store_errmsg(store), "no set with n = 10 (nearest stored: 64 above)");
  EXPECT_EQ(fpo_store_find(store, nullptr, 100000, 0, &set), FPO_NOT_FOUND);
  EXPECT_STREQ(fpo_store_errmsg(store), "no set with n = 100000 (nearest stored: 512 below)");

  EXPECT_EQ(fpo_store_find(store, "fpo-local", 256, 0, &set), FPO_NOT_FOUND);
  EXPECT_STREQ(fpo_store_errmsg(store), "no set with n = 256 and method 'fpo-local' (nearest stored: 512 above)");
  EXPECT_EQ(fpo_store_find(store, "random", 512, 1, &set), FPO_NOT_FOUND);
  EXPECT_STREQ(fpo_store_errmsg(store), "only 1 set with n = 512 and method 'random'; seed index 1 requested");
  EXPECT_EQ(fpo_store_find(store, "nope", 512, 0, &set), FPO_NOT_FOUND);
  EXPECT_TRUE(contains(fpo_store_errmsg(store), "no sets of that method"));

  // A failure leaves its message; a later success does not erase it.
  ASSERT_EQ(fpo_store_find(store, nullptr, 64, 0, &set), FPO_OK);
  EXPECT_TRUE(contains(fpo_store_errmsg(store), "nope"));
  fpo_set_release(set);
  fpo_store_close(store);
}

TEST_F(StoreTest, EmptyStoreNotFound) {
  make_store(path("s.fpo"), {});
  fpo_store* store = open(path("s.fpo"));
  fpo_set* set = nullptr;
  EXPECT_EQ(fpo_store_find(store, nullptr, 256, 0, &set), FPO_NOT_FOUND);
  EXPECT_STREQ(fpo_store_errmsg(store), "no set with n = 256 (the store holds no FPO sets)");
  uint32_t count = 7;
  EXPECT_EQ(fpo_store_count(store, nullptr, 256, &count), FPO_OK);
  EXPECT_EQ(count, 0u);
  fpo_store_close(store);
}

TEST_F(StoreTest, NullHandlesAndArguments) {
  fpo_set* set = nullptr;
  uint32_t count = 0;
  int version = 0;
  EXPECT_EQ(fpo_store_find(nullptr, nullptr, 256, 0, &set), FPO_INVALID_HANDLE);
  EXPECT_EQ(fpo_store_count(nullptr, nullptr, 256, &count), FPO_INVALID_HANDLE);
  EXPECT_EQ(fpo_store_schema_version(nullptr, &version), FPO_INVALID_HANDLE);
  EXPECT_STREQ(fpo_store_errmsg(nullptr), "");
  fpo_store_close(nullptr);  // no-ops
  fpo_set_release(nullptr);
  EXPECT_EQ(fpo_set_size(nullptr), 0u);
  EXPECT_EQ(fpo_set_points(nullptr), nullptr);
  EXPECT_EQ(fpo_set_stored_seed(nullptr), 0u);
  EXPECT_STREQ(fpo_set_method(nullptr), "");

  make_store(path("s.fpo"), standard_rows());
  fpo_store* store = nullptr;
  EXPECT_EQ(fpo_store_open(path("s.fpo").c_str(), nullptr, nullptr), FPO_INVALID_ARGUMENT);
  EXPECT_EQ(fpo_store_open(nullptr, nullptr, &store), FPO_INVALID_ARGUMENT);
  EXPECT_EQ(store, nullptr);
  fpo_open_options bad_flags;
  fpo_open_options_init(&bad_flags);
  bad_flags.flags = 0x100;
  EXPECT_EQ(fpo_store_open(path("s.fpo").c_str(), &bad_flags, &store), FPO_INVALID_ARGUMENT);
  EXPECT_TRUE(contains(fpo_open_errmsg(), "flags"));

  store = open(path("s.fpo"));
  EXPECT_EQ(fpo_store_find(store, nullptr, 256, 0, nullptr), FPO_INVALID_ARGUMENT);
  EXPECT_TRUE(contains(fpo_store_errmsg(store), "out_set"));
  EXPECT_EQ(fpo_store_count(store, nullptr, 256, nullptr), FPO_INVALID_ARGUMENT);
  EXPECT_EQ(fpo_store_schema_version(store, nullptr), FPO_INVALID_ARGUMENT);
  fpo_store_close(store);
}

TEST_F(StoreTest, OpenErrmsgIsPerOpen) {
  make_store(path("s.fpo"), standard_rows());
  open_fails(path("missing.fpo"), FPO_CANNOT_OPEN);
  EXPECT_STRNE(fpo_open_errmsg(), "");
  fpo_store* store = open(path("s.fpo"));
  EXPECT_STREQ(fpo_open_errmsg(), "");  // the last open succeeded
  fpo_store_close(store);
  // The message is per thread: another thread sees its own (none).
  open_fails(path("missing.fpo"), FPO_CANNOT_OPEN);
  std::string other = "unset";
  std::thread([&] { other = fpo_open_errmsg(); }).join();
  EXPECT_EQ(other, "");
}

TEST_F(StoreTest, MissingPathCannotOpen) {
  const std::string msg = open_fails(path("missing.fpo"), FPO_CANNOT_OPEN);
  EXPECT_TRUE(contains(msg, path("missing.fpo").string())) << msg;
  EXPECT_FALSE(fs::exists(path("missing.fpo")));  // read-only: nothing created
  EXPECT_TRUE(contains(open_fails(dir_, FPO_CANNOT_OPEN), "directory"));
}

// "" and ":memory:" are SQLite's temporary and in-memory databases, never a
// store: refused as arguments, with one line, before any file is looked at.
// "file::memory:" stays a file name (a missing file here).
TEST_F(StoreTest, EmptyAndMemoryPathsAreInvalidArguments) {
  for (const char* bad : {"", ":memory:"}) {
    fpo_store* s = reinterpret_cast<fpo_store*>(&s);  // must be reset to NULL
    EXPECT_EQ(fpo_store_open(bad, nullptr, &s), FPO_INVALID_ARGUMENT) << "'" << bad << "'";
    EXPECT_EQ(s, nullptr);
    const std::string msg = fpo_open_errmsg();
    EXPECT_TRUE(contains(msg, "fpo_store_open: ")) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    EXPECT_TRUE(contains(msg, *bad ? "in-memory" : "empty")) << msg;
  }
  ASSERT_FALSE(fs::exists("file::memory:"));
  const std::string uri = open_fails("file::memory:", FPO_CANNOT_OPEN);
  EXPECT_TRUE(contains(uri, "no such file")) << uri;
  EXPECT_FALSE(fs::exists("file::memory:"));
}

TEST_F(StoreTest, NonSqliteFileIsNotAStore) {
  std::ofstream(path("text.fpo")) << "this is not an SQLite database, just some text\n";
  const std::string msg = open_fails(path("text.fpo"), FPO_NOT_A_STORE);
  EXPECT_TRUE(contains(msg, "'" + path("text.fpo").string() + "' is not an fpo-tiles store")) << msg;
  std::ofstream(path("empty.fpo")).close();  // SQLite reads an empty file as an empty db
  open_fails(path("empty.fpo"), FPO_NOT_A_STORE);
}

TEST_F(StoreTest, ForeignSqliteDatabaseIsNotAStore) {
  {
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(path("other.db").c_str(), &db), SQLITE_OK);
    exec(db,
         "PRAGMA application_id = 42; PRAGMA user_version = 1;"
         "CREATE TABLE point_set (x INTEGER);");
    sqlite3_close(db);
  }
  std::string msg = open_fails(path("other.db"), FPO_NOT_A_STORE);
  EXPECT_TRUE(contains(msg, "is not an fpo-tiles store")) << msg;

  {
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(path("tableless.db").c_str(), &db), SQLITE_OK);
    exec(db,
         "PRAGMA application_id = 1179668308; PRAGMA user_version = 1;"
         "CREATE TABLE something_else (x INTEGER);");
    sqlite3_close(db);
  }
  msg = open_fails(path("tableless.db"), FPO_NOT_A_STORE);
  EXPECT_TRUE(contains(msg, "point_set")) << msg;
}

TEST_F(StoreTest, NewerSchemaVersionIsUnsupported) {
  make_store(path("v99.fpo"), standard_rows(), "PRAGMA user_version = 99");
  const std::string msg = open_fails(path("v99.fpo"), FPO_UNSUPPORTED_VERSION);
  EXPECT_TRUE(contains(msg, "has store schema version 99, newer than this library supports (" +
                                std::to_string(FPO_STORE_SCHEMA_VERSION) + ")"))
      << msg;
  make_store(path("v0.fpo"), standard_rows(), "PRAGMA user_version = 0");
  open_fails(path("v0.fpo"), FPO_UNSUPPORTED_VERSION);
}

TEST_F(StoreTest, CorruptBlobs) {
  std::vector<double> nan_pts = points_for(64, 1);
  nan_pts[17] = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> big_pts = points_for(64, 2);
  big_pts[5] = 1.5;
  std::vector<double> one_pts = points_for(64, 3);
  one_pts[0] = 1.0;
  std::vector<Row> rows = {
      {"fpo-global", 64, 0, 0.9, "{}", encode(points_for(63, 0))},  // 16 bytes short
      {"fpo-global", 64, 1, 0.9, "{}", encode(nan_pts)},           {"fpo-global", 64, 2, 0.9, "{}", encode(big_pts)},
      {"fpo-global", 64, 3, 0.9, "{}", encode(one_pts)},           {"fpo-global", 64, 4, 0.9},
  };
  make_store(path("s.fpo"), rows);
  fpo_store* store = open(path("s.fpo"));
  fpo_set* set = nullptr;
  EXPECT_EQ(fpo_store_find(store, nullptr, 64, 0, &set), FPO_CORRUPT);
  EXPECT_TRUE(contains(fpo_store_errmsg(store), "1008 bytes, expected 1024")) << fpo_store_errmsg(store);
  EXPECT_EQ(fpo_store_find(store, nullptr, 64, 1, &set), FPO_CORRUPT);
  EXPECT_TRUE(contains(fpo_store_errmsg(store), "coordinate 17")) << fpo_store_errmsg(store);
  EXPECT_EQ(fpo_store_find(store, nullptr, 64, 2, &set), FPO_CORRUPT);
  EXPECT_TRUE(contains(fpo_store_errmsg(store), "is 1.5, outside [0,1)")) << fpo_store_errmsg(store);
  EXPECT_EQ(fpo_store_find(store, nullptr, 64, 3, &set), FPO_CORRUPT);
  EXPECT_EQ(set, nullptr);
  // A bad set does not spoil the others.
  EXPECT_EQ(fpo_store_find(store, nullptr, 64, 4, &set), FPO_OK);
  fpo_set_release(set);
  fpo_store_close(store);
}

TEST_F(StoreTest, ReadingLeavesTheFileUntouched) {
  make_store(path("s.fpo"), standard_rows());
  const std::string before = read_file(path("s.fpo"));
  for (int flags : {FPO_OPEN_DEFAULT, FPO_OPEN_IMMUTABLE}) {
    fpo_store* store = open(path("s.fpo"), flags);
    fpo_set* set = nullptr;
    ASSERT_EQ(fpo_store_find(store, nullptr, 256, 1, &set), FPO_OK);
    fpo_set_release(set);
    EXPECT_EQ(fpo_store_find(store, nullptr, 300, 0, &set), FPO_NOT_FOUND);
    fpo_store_close(store);
  }
  EXPECT_EQ(read_file(path("s.fpo")), before);
  size_t files = 0;
  for (const auto& entry : fs::directory_iterator(dir_)) {
    (void)entry;
    ++files;
  }
  EXPECT_EQ(files, 1u);  // no journal, WAL or shm file left behind
}

TEST_F(StoreTest, ImmutableOpenWorks) {
  make_store(path("s.fpo"), standard_rows());
  fpo_store* store = open(path("s.fpo"), FPO_OPEN_IMMUTABLE);
  ASSERT_NE(store, nullptr);
  fpo_set* set = nullptr;
  ASSERT_EQ(fpo_store_find(store, "fpo-global", 512, 0, &set), FPO_OK);
  EXPECT_EQ(fpo_set_stored_seed(set), 5u);
  fpo_set_release(set);
  fpo_store_close(store);
}

// '?', '#', '%' and spaces must survive the file: URI.
TEST_F(StoreTest, PathsWithUriCharacters) {
  fs::create_directories(path("odd dir?#%20"));
  const fs::path p = path("odd dir?#%20") / "st%ore #1?.fpo";
  make_store(p, standard_rows());
  for (int flags : {FPO_OPEN_DEFAULT, FPO_OPEN_IMMUTABLE}) {
    fpo_store* store = open(p, flags);
    ASSERT_NE(store, nullptr);
    uint32_t count = 0;
    EXPECT_EQ(fpo_store_count(store, nullptr, 256, &count), FPO_OK);
    EXPECT_EQ(count, 4u);
    fpo_store_close(store);
  }
  // A relative path works too.
  const fs::path cwd = fs::current_path();
  fs::current_path(path("odd dir?#%20"));
  fpo_store* store = open("st%ore #1?.fpo");
  EXPECT_NE(store, nullptr);
  fpo_store_close(store);
  fs::current_path(cwd);
}

TEST_F(StoreTest, SetsOutliveTheirStore) {
  make_store(path("s.fpo"), standard_rows());
  fpo_store* store = open(path("s.fpo"));
  fpo_set* set = nullptr;
  ASSERT_EQ(fpo_store_find(store, nullptr, 256, 0, &set), FPO_OK);
  fpo_store_close(store);
  EXPECT_EQ(fpo_set_size(set), 256u);
  EXPECT_EQ(fpo_set_points(set)[511], points_for(256, 0)[511]);
  EXPECT_STREQ(fpo_set_method(set), "fpo-global");
  fpo_set_release(set);
}

TEST_F(StoreTest, ConcurrentLookupsOnOneStore) {
  make_store(path("s.fpo"), standard_rows());
  fpo_store* store = open(path("s.fpo"));
  std::atomic<int> failures{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < 8; ++t)
    threads.emplace_back([&, t] {
      for (int i = 0; i < 200; ++i) {
        const uint32_t index = static_cast<uint32_t>((t + i) % 4);
        fpo_set* set = nullptr;
        if (fpo_store_find(store, nullptr, 256, index, &set) != FPO_OK || fpo_set_stored_seed(set) != index ||
            fpo_set_points(set)[7] != points_for(256, index)[7])
          ++failures;
        fpo_set_release(set);
        if (fpo_store_find(store, nullptr, 300, 0, &set) != FPO_NOT_FOUND) ++failures;
      }
    });
  for (auto& th : threads) th.join();
  EXPECT_EQ(failures.load(), 0);
  fpo_store_close(store);
}

TEST_F(StoreTest, CppWrapper) {
  make_store(path("s.fpo"), standard_rows());
  fpo::Store store = fpo::Store::open(path("s.fpo").string());
  EXPECT_EQ(store.schema_version(), FPO_STORE_SCHEMA_VERSION);
  EXPECT_EQ(store.count(256), 4u);
  EXPECT_EQ(store.count(512, "random"), 1u);

  fpo::PointSet set = store.find(256, 3);
  ASSERT_EQ(set.size(), 256u);
  EXPECT_EQ(set.stored_seed(), 3u);
  EXPECT_EQ(set.method(), "fpo-global");
  const std::vector<double> expected = points_for(256, 3);
  EXPECT_EQ(set.x(10), expected[20]);
  EXPECT_EQ(set.y(10), expected[21]);
  EXPECT_EQ(std::memcmp(set.data(), expected.data(), expected.size() * sizeof(double)), 0);

  std::vector<double> shifted;
  fpo::shift(set, 0.5, 0.25, shifted);
  EXPECT_EQ(shifted.size(), 512u);
  const fpo::Quality q = fpo::measure(set);
  EXPECT_GT(q.d_min, 0.0);

  fpo::PointSet moved = std::move(set);
  EXPECT_EQ(set.size(), 0u);  // NOLINT: a moved-from set is empty
  EXPECT_EQ(set.method(), "");
  EXPECT_EQ(moved.size(), 256u);

  try {
    store.find(300);
    FAIL() << "expected fpo::Error";
  } catch (const fpo::Error& e) {
    EXPECT_EQ(e.code(), FPO_NOT_FOUND);
    EXPECT_TRUE(contains(e.what(), "nearest stored: 256 below, 512 above")) << e.what();
  }
  try {
    fpo::Store::open(path("missing.fpo").string());
    FAIL() << "expected fpo::Error";
  } catch (const fpo::Error& e) {
    EXPECT_EQ(e.code(), FPO_CANNOT_OPEN);
    EXPECT_TRUE(contains(e.what(), "missing.fpo")) << e.what();
  }

  fpo::Store other = std::move(store);
  EXPECT_EQ(other.count(256), 4u);
  for (fpo::Store* s : {&store, &other}) {
    s->close();
    s->close();  // closing twice is harmless
    try {
      s->find(256);
      FAIL() << "expected fpo::Error";
    } catch (const fpo::Error& e) {
      EXPECT_EQ(e.code(), FPO_INVALID_HANDLE);
    }
    EXPECT_THROW(s->count(256), fpo::Error);
    EXPECT_THROW(s->schema_version(), fpo::Error);
  }
  EXPECT_EQ(moved.size(), 256u);  // still valid after the store closed
}

TEST_F(StoreTest, VersionsAgree) {
  EXPECT_STREQ(fpo_version(), FPO_VERSION_STRING);
  EXPECT_EQ(fpo_version_number(), FPO_VERSION_NUMBER);
  EXPECT_EQ(FPO_VERSION_NUMBER, FPO_VERSION_MAJOR * 10000 + FPO_VERSION_MINOR * 100 + FPO_VERSION_PATCH);
  EXPECT_EQ(std::string(fpo::version()), std::to_string(FPO_VERSION_MAJOR) + "." + std::to_string(FPO_VERSION_MINOR) +
                                             "." + std::to_string(FPO_VERSION_PATCH));
}

TEST_F(StoreTest, NearestAboveIsOptInAndSaysSo) {
  make_store(path("s.fpo"), standard_rows());
  fpo_store* store = open(path("s.fpo"));
  uint32_t below = 1, above = 1;
  ASSERT_EQ(fpo_store_nearest(store, nullptr, 300, &below, &above), FPO_OK);
  EXPECT_EQ(below, 256u);
  EXPECT_EQ(above, 512u);
  ASSERT_EQ(fpo_store_nearest(store, nullptr, 256, &below, &above), FPO_OK);
  EXPECT_EQ(below, 64u);  // strictly below and above, stored or not
  EXPECT_EQ(above, 512u);
  ASSERT_EQ(fpo_store_nearest(store, nullptr, 10, &below, &above), FPO_OK);
  EXPECT_EQ(below, 0u);
  EXPECT_EQ(above, 64u);
  EXPECT_EQ(fpo_store_nearest(store, nullptr, 10, nullptr, &above), FPO_INVALID_ARGUMENT);

  fpo_query q;
  fpo_query_init(&q, 300);
  fpo_set* set = nullptr;
  EXPECT_EQ(fpo_store_lookup(store, &q, &set), FPO_NOT_FOUND);  // the default never substitutes
  q.missing_n = FPO_MISSING_N_NEAREST_ABOVE;
  ASSERT_EQ(fpo_store_lookup(store, &q, &set), FPO_OK);
  EXPECT_EQ(fpo_set_size(set), 512u);
  EXPECT_EQ(fpo_set_stored_seed(set), 5u);
  fpo_set_release(set);
  q.n = 256;  // a stored n is used as is
  ASSERT_EQ(fpo_store_lookup(store, &q, &set), FPO_OK);
  EXPECT_EQ(fpo_set_size(set), 256u);
  fpo_set_release(set);
  q.n = 300;
  q.seed_index = 5;  // 512 has two FPO seeds
  EXPECT_EQ(fpo_store_lookup(store, &q, &set), FPO_NOT_FOUND);
  EXPECT_STREQ(fpo_store_errmsg(store), "only 2 sets with n = 512; seed index 5 requested");
  q.n = 1000;
  q.seed_index = 0;
  EXPECT_EQ(fpo_store_lookup(store, &q, &set), FPO_NOT_FOUND);
  EXPECT_STREQ(fpo_store_errmsg(store), "no set with n = 1000 (nearest stored: 512 below; none above to use)");
  q.missing_n = 7;
  EXPECT_EQ(fpo_store_lookup(store, &q, &set), FPO_INVALID_ARGUMENT);
  EXPECT_EQ(fpo_store_lookup(store, nullptr, &set), FPO_INVALID_ARGUMENT);
  EXPECT_EQ(fpo_store_lookup(nullptr, &q, &set), FPO_INVALID_HANDLE);

  fpo::Store s = fpo::Store::open(path("s.fpo").string());
  EXPECT_EQ(s.lookup(fpo::Query(100).nearest_above()).size(), 256u);
  EXPECT_EQ(s.nearest(300), std::make_pair(256u, 512u));
  fpo_store_close(store);
}

TEST_F(StoreTest, Float32PointsAreTheRoundedPoints) {
  std::vector<double> pts = points_for(64, 0);
  pts[0] = 0x1.fffffffffffffp-1;  // rounds to 1.0f: must be clamped
  make_store(path("s.fpo"), {{"fpo-global", 64, 0, 0.9, "{}", encode(pts)}});
  fpo::Store store = fpo::Store::open(path("s.fpo").string());
  const fpo::PointSet set = store.find(64);
  EXPECT_EQ(set.data_f32()[0], 0x1.fffffep-1f);
  for (size_t i = 1; i < 128; ++i) ASSERT_EQ(set.data_f32()[i], static_cast<float>(pts[i]));
}

TEST_F(StoreTest, CatalogueListsEveryMethodAndSize) {
  make_store(path("s.fpo"), standard_rows());
  fpo_store* store = open(path("s.fpo"));
  fpo_catalog* cat = nullptr;
  ASSERT_EQ(fpo_store_catalog(store, &cat), FPO_OK);
  std::vector<std::string> rows;
  for (size_t i = 0; i < fpo_catalog_size(cat); ++i) {
    const fpo_catalog_entry* e = fpo_catalog_entry_at(cat, i);
    rows.push_back(std::string(e->method) + " " + std::to_string(e->n) + " k" + std::to_string(e->subset_count) + " x" +
                   std::to_string(e->seed_count) + " '" + e->partition_methods + "'");
  }
  fpo_catalog_destroy(cat);
  const std::vector<std::string> expected = {"fpo-global 64 k1 x1 ''", "fpo-global 256 k1 x4 ''",
                                             "fpo-global 512 k1 x1 ''", "fpo-local 512 k1 x1 ''",
                                             "random 512 k1 x1 ''"};
  EXPECT_EQ(rows, expected);
  EXPECT_EQ(fpo_store_catalog(store, nullptr), FPO_INVALID_ARGUMENT);
  EXPECT_EQ(fpo_store_catalog(nullptr, &cat), FPO_INVALID_HANDLE);
  EXPECT_EQ(cat, nullptr);
  EXPECT_EQ(fpo_catalog_size(nullptr), 0u);
  EXPECT_EQ(fpo_catalog_entry_at(nullptr, 0), nullptr);
  fpo_catalog_destroy(nullptr);
  fpo_store_close(store);
}

TEST_F(StoreTest, OpenOptions) {
  make_store(path("s.fpo"), standard_rows());
  fpo_open_options o;
  fpo_open_options_init(&o);
  EXPECT_EQ(o.flags, FPO_OPEN_DEFAULT);
  EXPECT_EQ(o.cache_bytes, FPO_DEFAULT_CACHE_BYTES);
  o.flags = FPO_OPEN_IMMUTABLE;
  o.cache_bytes = 12345;
  fpo_store* store = nullptr;
  ASSERT_EQ(fpo_store_open(path("s.fpo").c_str(), &o, &store), FPO_OK);
  fpo_cache_stats st{};
  ASSERT_EQ(fpo_store_cache_stats(store, &st), FPO_OK);
  EXPECT_EQ(st.limit, 12345u);
  fpo_store_close(store);
  ASSERT_EQ(fpo_store_open(path("s.fpo").c_str(), nullptr, &store), FPO_OK);  // defaults
  ASSERT_EQ(fpo_store_cache_stats(store, &st), FPO_OK);
  EXPECT_EQ(st.limit, FPO_DEFAULT_CACHE_BYTES);
  fpo_store_close(store);
  o.flags = 2;
  EXPECT_EQ(fpo_store_open(path("s.fpo").c_str(), &o, &store), FPO_INVALID_ARGUMENT);
  EXPECT_EQ(store, nullptr);
}
