// SPDX-License-Identifier: MIT
// The generator's store: lossless point BLOBs, creation, refusal of files that
// are not stores, and writes that never touch what is already there; and its
// output files, which appear whole or not at all.
#include <gtest/gtest.h>
#include <sqlite3.h>
#include <sys/stat.h>

#include <cstdlib>

#include "store/store.h"
#include "support/test_helpers.h"
#include "torus/random_points.h"
#include "util/output_file.h"

using namespace fpo::gen;
using fpo_test::read_file;
using fpo_test::TempDir;
using fpo_test::write_file;

namespace {

SetRecord sample_record(std::uint32_t n, std::uint64_t seed) {
  SetRecord r;
  r.method = "fpo-global";
  r.n = n;
  r.seed = seed;
  r.params = "{}";
  r.generator_version = "test";
  r.stop_reason = "mindist";
  r.points = uniform_random_points(n, seed);
  r.quality.d_min = 0.01;
  r.quality.delta_min = 0.5;
  return r;
}

void run_sql(const std::string& path, const char* sql) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(db, sql, nullptr, nullptr, nullptr), SQLITE_OK) << sqlite3_errmsg(db);
  sqlite3_close(db);
}

}  // namespace

TEST(PointBlob, IsLittleEndianFloat64Interleaved) {
  const std::string blob = encode_points({{0.5, 0.25}});
  ASSERT_EQ(blob.size(), 16u);
  EXPECT_EQ(blob.substr(0, 8), std::string("\0\0\0\0\0\0\xe0\x3f", 8));  // 0.5
  EXPECT_EQ(blob.substr(8, 8), std::string("\0\0\0\0\0\0\xd0\x3f", 8));  // 0.25
}

TEST(PointBlob, RoundTripsBitExactly) {
  const PointList points = uniform_random_points(1000, 3);
  EXPECT_EQ(decode_points(encode_points(points), 1000), points);
}

TEST(PointBlob, DecodingRejectsDamage) {
  const std::string blob = encode_points(uniform_random_points(4, 1));
  EXPECT_THROW(decode_points(blob, 5), StoreError);
  EXPECT_THROW(decode_points(blob.substr(0, 60), 4), StoreError);
  EXPECT_THROW(decode_points(encode_points({{0.5, 1.0}, {0.1, 0.1}}), 2), StoreError);
  EXPECT_THROW(decode_points(encode_points({{0.5, std::nan("")}, {0.1, 0.1}}), 2), StoreError);
}

TEST(Store, CreatesAVersionedStoreAndFindsWhatItWrote) {
  TempDir dir;
  const std::string path = dir.file("s.sqlite");
  Store store = Store::open(path, Store::Mode::CreateOrOpen);
  EXPECT_EQ(store.schema_version(), FPO_STORE_SCHEMA_VERSION);
  const SetRecord record = sample_record(64, 9);
  EXPECT_FALSE(store.contains("fpo-global", 64, 9, "{}"));
  const auto id = store.insert(record);
  EXPECT_GT(id, 0);
  EXPECT_TRUE(store.contains("fpo-global", 64, 9, "{}"));
  EXPECT_FALSE(store.contains("fpo-global", 64, 9, "{\"other\":1}"));
  EXPECT_EQ(store.insert(record), 0) << "the same set twice is not stored twice";
  const auto found = store.find("", 64, 9);
  ASSERT_TRUE(found);
  EXPECT_EQ(found->points, record.points);
  EXPECT_EQ(found->set_id, id);
  EXPECT_FALSE(store.find("", 64, 10));
  EXPECT_EQ(store.list().size(), 1u);
}

TEST(Store, ReopensAnExistingStoreWithoutChangingIt) {
  TempDir dir;
  const std::string path = dir.file("s.sqlite");
  Store::open(path, Store::Mode::CreateOrOpen).insert(sample_record(32, 1));
  const std::string before = read_file(path);
  { Store again = Store::open(path, Store::Mode::CreateOrOpen); }
  { Store read_only = Store::open(path, Store::Mode::ReadOnly); }
  EXPECT_TRUE(read_file(path) == before);
}

TEST(Store, RefusesFilesThatAreNotStoresAndLeavesThemIntact) {
  TempDir dir;
  const std::string text = dir.file("notes.txt");
  write_file(text, "these are not the points you are looking for\n");
  EXPECT_THROW(Store::open(text, Store::Mode::CreateOrOpen), StoreError);
  EXPECT_EQ(read_file(text), "these are not the points you are looking for\n");

  const std::string foreign = dir.file("foreign.sqlite");
  run_sql(foreign, "CREATE TABLE t(x); INSERT INTO t VALUES (1); PRAGMA application_id = 42;");
  const std::string before = read_file(foreign);
  EXPECT_THROW(Store::open(foreign, Store::Mode::CreateOrOpen), StoreError);
  EXPECT_THROW(Store::open(foreign, Store::Mode::ReadOnly), StoreError);
  EXPECT_TRUE(read_file(foreign) == before);

  EXPECT_THROW(Store::open(dir.file("missing.sqlite"), Store::Mode::ReadOnly), StoreError);
  EXPECT_THROW(Store::open(dir.file("no/such/dir.sqlite"), Store::Mode::CreateOrOpen), StoreError);
}

TEST(Store, RefusesANewerSchemaVersion) {
  TempDir dir;
  const std::string path = dir.file("future.sqlite");
  Store::open(path, Store::Mode::CreateOrOpen).insert(sample_record(16, 0));
  run_sql(path, "PRAGMA user_version = 99;");
  const std::string before = read_file(path);
  try {
    Store::open(path, Store::Mode::CreateOrOpen);
    FAIL() << "a newer store was accepted";
  } catch (const StoreError& e) {
    EXPECT_NE(std::string(e.what()).find("newer"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(read_file(path) == before);
}

// A store argument is a path: "" and ":memory:" (SQLite's temporary and
// in-memory databases) are refused in every mode, before SQLite sees them.
TEST(Store, EmptyAndMemoryPathsAreRefused) {
  for (const std::string path : {"", ":memory:"}) {
    EXPECT_NE(store_path_problem(path), "");
    for (const Store::Mode mode : {Store::Mode::ReadOnly, Store::Mode::Inspect, Store::Mode::CreateOrOpen,
                                   Store::Mode::CreateOrOpenDeferUpgrade})
      EXPECT_THROW(Store::open(path, mode), StoreError) << "'" << path << "'";
  }
  EXPECT_EQ(store_path_problem("./:memory:"), "");
  EXPECT_EQ(store_path_problem("file:x.fpo"), "");
}

// A new store appears whole: nothing but the store is left in its directory
// (the temporary file it was built under is gone), and it is a current store.
TEST(Store, ANewStoreIsCreatedWholeUnderItsName) {
  TempDir dir;
  const std::string path = dir.file("new.fpo");
  { Store::open(path, Store::Mode::CreateOrOpen); }
  EXPECT_EQ(Store::open(path, Store::Mode::ReadOnly).schema_version(), FPO_STORE_SCHEMA_VERSION);
  const std::string listing = dir.file("listing.txt");
  std::system(("ls -A " + dir.file("") + " > " + listing).c_str());
  EXPECT_EQ(read_file(listing), "listing.txt\nnew.fpo\n");
}

// CreateOrOpenDeferUpgrade leaves an older store at its version until the
// caller upgrades it in its own transaction; a rolled-back upgrade leaves
// the file as it was.
TEST(Store, ADeferredUpgradeHappensOnlyInTheCallersTransaction) {
  TempDir dir;
  const std::string path = dir.file("v1.fpo");
  run_sql(path, read_file(std::string(FPO_TEST_DATA_DIR) + "/schema-v1.sql").c_str());
  const std::string before = read_file(path);
  {
    Store store = Store::open(path, Store::Mode::CreateOrOpenDeferUpgrade);
    EXPECT_EQ(store.schema_version(), 1);
    sqlite3_exec(store.db(), "BEGIN IMMEDIATE", nullptr, nullptr, nullptr);
    store.upgrade_in_transaction();
    EXPECT_EQ(store.schema_version(), FPO_STORE_SCHEMA_VERSION);
    sqlite3_exec(store.db(), "ROLLBACK", nullptr, nullptr, nullptr);
  }
  EXPECT_TRUE(read_file(path) == before);
  {
    Store store = Store::open(path, Store::Mode::CreateOrOpenDeferUpgrade);
    sqlite3_exec(store.db(), "BEGIN IMMEDIATE", nullptr, nullptr, nullptr);
    store.upgrade_in_transaction();
    sqlite3_exec(store.db(), "COMMIT", nullptr, nullptr, nullptr);
  }
  EXPECT_EQ(Store::open(path, Store::Mode::ReadOnly).schema_version(), FPO_STORE_SCHEMA_VERSION);
}

// The generator's output files appear whole or not at all.
TEST(OutputFile, AppearsOnlyOnCommitAndKeepsAReplacedFilesMode) {
  TempDir dir;
  const std::string path = dir.file("out.txt");
  write_file(path, "old");
  ::chmod(path.c_str(), 0640);
  {
    OutputFile file(path);
    file.write("new contents");
    EXPECT_EQ(read_file(path), "old") << "visible before the commit";
    file.commit();
  }
  EXPECT_EQ(read_file(path), "new contents");
  struct stat info {};
  ASSERT_EQ(::stat(path.c_str(), &info), 0);
  EXPECT_EQ(info.st_mode & 07777, 0640u);
  {
    OutputFile abandoned(path);
    abandoned.write("half");
  }  // no commit: as if a write had failed
  EXPECT_EQ(read_file(path), "new contents");
  const std::string listing = dir.file("listing.txt");
  std::system(("ls -A " + dir.file("") + " > " + listing).c_str());
  EXPECT_EQ(read_file(listing), "listing.txt\nout.txt\n") << "a temporary file was left";
}

TEST(OutputFile, AWriterByNameReportsTheFinalName) {
  TempDir dir;
  OutputFile file(dir.file("image.exr"), OutputFile::Use::ByName);
  EXPECT_NE(file.temp_path(), file.path());
  EXPECT_EQ(file.named("cannot write '" + file.temp_path() + "': disk full"),
            "cannot write '" + dir.file("image.exr") + "': disk full");
  write_file(file.temp_path(), "pixels");
  file.commit();
  EXPECT_EQ(read_file(dir.file("image.exr")), "pixels");
}
