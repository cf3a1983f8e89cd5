// SPDX-License-Identifier: MIT
// The generator's store: lossless point BLOBs, creation, refusal of files that
// are not stores, and writes that never touch what is already there; the
// codec, identity check and lock wait it shares with the runtime library; and
// its output files, which appear whole or not at all.
#include <gtest/gtest.h>
#include <sqlite3.h>
#include <sys/stat.h>

#include <algorithm>
#include <cstdlib>
#include <numeric>
#include <random>

#include "order/prefix_quality.h"
#include "store/merge.h"
#include "store/store.h"
#include "support/test_helpers.h"
#include "torus/random_points.h"
#include "util/output_file.h"
#include "util/printable.h"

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

// 0..n-1 in an order of `seed`.
Permutation shuffled(std::uint32_t n, unsigned seed) {
  Permutation permutation(n);
  std::iota(permutation.begin(), permutation.end(), 0u);
  std::shuffle(permutation.begin(), permutation.end(), std::mt19937(seed));
  return permutation;
}

// Runs `sql` with ?1 bound to `bytes` (as a BLOB, or as TEXT of any bytes),
// checks off, as a damaged writer would.
void bind_and_run(const std::string& path, const char* sql, const std::string& bytes, bool as_text) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  sqlite3_exec(db, "PRAGMA ignore_check_constraints = ON", nullptr, nullptr, nullptr);  // the schema's length checks
  sqlite3_stmt* stmt = nullptr;
  ASSERT_EQ(sqlite3_prepare_v2(db, sql, -1, &stmt, nullptr), SQLITE_OK) << sqlite3_errmsg(db);
  const int size = static_cast<int>(bytes.size());
  if (as_text)
    sqlite3_bind_text(stmt, 1, bytes.data(), size, SQLITE_TRANSIENT);
  else
    sqlite3_bind_blob(stmt, 1, bytes.data(), size, SQLITE_TRANSIENT);
  EXPECT_EQ(sqlite3_step(stmt), SQLITE_DONE) << sqlite3_errmsg(db);
  sqlite3_finalize(stmt);
  sqlite3_close(db);
}

void set_blob(const std::string& path, const char* sql, const std::string& blob) {
  bind_and_run(path, sql, blob, false);
}
void set_text(const std::string& path, const char* sql, const std::string& text) {
  bind_and_run(path, sql, text, true);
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

// The generator and the library share one codec (lib/src/shared/blob_codec.h):
// what the generator writes, the library serves bit for bit, as points, as a
// partition's subsets and as a nested order.
TEST(SharedCodec, TheLibraryServesTheGeneratorsBlobsBitForBit) {
  TempDir dir;
  const std::string path = dir.file("s.fpo");
  const SetRecord set = sample_record(96, 5);
  PartitionRecord partition;
  partition.k = 4;
  partition.method = "greedy";
  partition.permutation = shuffled(96, 1);
  partition.quality = measure_partition(set.points, partition.permutation, 4);
  OrderRecord order;
  order.method = "greedy";
  order.permutation = shuffled(96, 2);
  order.prefixes = measure_prefixes(set.points, order.permutation);
  Store::open(path, Store::Mode::CreateOrOpen).insert(set, {partition}, {order});

  fpo_store* store = nullptr;
  ASSERT_EQ(fpo_store_open(path.c_str(), nullptr, &store), FPO_OK) << fpo_open_errmsg();
  // The points the library serves for a query, in its order, as Point2s.
  const auto served = [&](std::uint32_t k, int nested, Permutation* permutation) {
    fpo_query query;
    fpo_query_init(&query, 96);
    query.subset_count = k;
    query.nested = nested;
    fpo_set* found = nullptr;
    EXPECT_EQ(fpo_store_lookup(store, &query, &found), FPO_OK) << fpo_store_errmsg(store);
    PointList points(fpo_set_size(found));
    const double* xy = fpo_set_points(found);
    for (std::size_t i = 0; i < points.size(); ++i) points[i] = {xy[2 * i], xy[2 * i + 1]};
    if (permutation != nullptr && fpo_set_permutation(found) != nullptr)
      permutation->assign(fpo_set_permutation(found), fpo_set_permutation(found) + points.size());
    fpo_set_release(found);
    return points;
  };
  const auto in_order = [&](const Permutation& permutation) {
    PointList points;
    for (const std::uint32_t i : permutation) points.push_back(set.points[i]);
    return points;
  };
  EXPECT_EQ(served(1, 0, nullptr), set.points);  // Point2's == compares the doubles exactly
  Permutation permutation;
  EXPECT_EQ(served(4, 0, &permutation), in_order(partition.permutation));
  EXPECT_EQ(permutation, partition.permutation);
  EXPECT_EQ(served(1, 1, nullptr), in_order(order.permutation));
  fpo_store_close(store);
}

// A damaged BLOB is refused by the generator for the reason the library gives.
TEST(SharedCodec, BothSidesRefuseADamagedBlobForTheSameReason) {
  PointList outside = uniform_random_points(64, 3);
  outside[7].y = 1.5;
  PointList not_a_number = uniform_random_points(64, 3);
  not_a_number[0].x = std::nan("");
  Permutation twice = shuffled(64, 4);
  twice[9] = twice[10];
  Permutation too_large = shuffled(64, 4);
  too_large[3] = 64;
  const struct {
    const char* what;
    std::string points, permutation;  // "" keeps the stored one
  } cases[] = {
      {"short points", encode_points(uniform_random_points(63, 3)), ""},
      {"a coordinate 1.5", encode_points(outside), ""},
      {"a NaN", encode_points(not_a_number), ""},
      {"short permutation", "", encode_permutation(shuffled(63, 4))},
      {"an index twice", "", encode_permutation(twice)},
      {"an index of n", "", encode_permutation(too_large)},
  };
  for (const auto& c : cases) {
    TempDir dir;
    const std::string path = dir.file("s.fpo");
    PartitionRecord partition;
    partition.k = 2;
    partition.method = "greedy";
    partition.permutation = shuffled(64, 4);
    partition.quality.subsets.resize(2);
    const std::int64_t id = Store::open(path, Store::Mode::CreateOrOpen).insert(sample_record(64, 3), {partition});
    if (!c.points.empty()) set_blob(path, "UPDATE point_set SET points = ?1", c.points);
    if (!c.permutation.empty()) set_blob(path, "UPDATE point_partition SET permutation = ?1", c.permutation);

    fpo_store* store = nullptr;
    ASSERT_EQ(fpo_store_open(path.c_str(), nullptr, &store), FPO_OK) << fpo_open_errmsg();
    fpo_query query;
    fpo_query_init(&query, 64);
    query.subset_count = c.points.empty() ? 2 : 1;
    fpo_set* found = nullptr;
    EXPECT_EQ(fpo_store_lookup(store, &query, &found), FPO_CORRUPT) << c.what;
    const std::string library = fpo_store_errmsg(store);
    fpo_store_close(store);

    const Store reader = Store::open(path, Store::Mode::ReadOnly);
    try {
      if (!c.points.empty())
        reader.find(id);
      else
        reader.find_partition(id, 2, "");
      ADD_FAILURE() << c.what << ": the generator read a damaged BLOB";
    } catch (const StoreError& e) {
      const std::string generator = e.what();
      const std::string reason = generator.substr(generator.find(": ") + 2);
      EXPECT_GT(reason.size(), 10u) << generator;
      EXPECT_NE(library.find(reason), std::string::npos)
          << c.what << "\n  library:   " << library << "\n  generator: " << generator;
    }
  }
}

// One application-id and schema-version check: the library's open and the
// generator, in every mode, refuse the same files in the same words (each
// names itself), and a refused write leaves the file as it was.
TEST(StoreIdentity, BothSidesRefuseForeignAndUnknownVersionsInOneWording) {
  const struct {
    const char* pragma;
    int library_code;
  } cases[] = {
      {"PRAGMA application_id = 42", FPO_NOT_A_STORE},       {"PRAGMA application_id = 0", FPO_NOT_A_STORE},
      {"PRAGMA user_version = 99", FPO_UNSUPPORTED_VERSION}, {"PRAGMA user_version = 0", FPO_UNSUPPORTED_VERSION},
      {"PRAGMA user_version = -3", FPO_UNSUPPORTED_VERSION},
  };
  for (const auto& c : cases) {
    TempDir dir;
    const std::string path = dir.file("s.fpo");
    Store::open(path, Store::Mode::CreateOrOpen).insert(sample_record(16, 0));
    run_sql(path, c.pragma);
    const std::string before = read_file(path);

    fpo_store* store = nullptr;
    EXPECT_EQ(fpo_store_open(path.c_str(), nullptr, &store), c.library_code) << c.pragma;
    std::string expected = fpo_open_errmsg();
    if (const auto at = expected.find("this library"); at != std::string::npos) expected.replace(at, 12, "this fpo");
    ASSERT_EQ(expected.rfind("'" + path + "' ", 0), 0u) << expected;

    for (const Store::Mode mode : {Store::Mode::ReadOnly, Store::Mode::Inspect, Store::Mode::CreateOrOpen,
                                   Store::Mode::CreateOrOpenDeferUpgrade}) {
      try {
        Store::open(path, mode);
        ADD_FAILURE() << c.pragma << ": opened in mode " << static_cast<int>(mode);
      } catch (const StoreError& e) {
        EXPECT_EQ(std::string(e.what()).rfind(expected, 0), 0u)
            << c.pragma << "\n  library:   " << expected << "\n  generator: " << e.what();
      }
    }
    EXPECT_TRUE(read_file(path) == before) << c.pragma;
  }
}

// One rule for stored names (lib/src/shared/utf8.h): a set method the library
// will not hand out (empty, a NUL inside, not well-formed UTF-8), fpo merge
// refuses to copy, for the same reason.
TEST(StoredNames, MergeRefusesTheNamesTheLibraryRefusesForTheSameReason) {
  const std::string names[] = {std::string(),  std::string("fpo-\0x", 6), "fpo-\xff",
                               "fpo-\xc0\x80", "fpo-\xed\xa0\x80",        "fpo-\xf4\x90\x80\x80"};
  for (const std::string& name : names) {
    TempDir dir;
    const std::string path = dir.file("s.fpo");
    Store::open(path, Store::Mode::CreateOrOpen).insert(sample_record(16, 0));
    set_text(path, "UPDATE point_set SET method = ?1", name);

    fpo_store* store = nullptr;
    ASSERT_EQ(fpo_store_open(path.c_str(), nullptr, &store), FPO_OK) << fpo_open_errmsg();
    fpo_catalog* catalog = nullptr;
    EXPECT_EQ(fpo_store_catalog(store, &catalog), FPO_CORRUPT) << printable(name);
    const std::string library = fpo_store_errmsg(store);
    fpo_store_close(store);

    const Store shard = Store::open(path, Store::Mode::ReadOnly);
    const std::vector<std::string> problems = damaged_store_contents(shard.db(), "main");
    ASSERT_EQ(problems.size(), 1u) << printable(name);
    const std::string reason = problems[0].substr(problems[0].find(" that ") + 6);
    EXPECT_NE(library.find("method " + reason), std::string::npos)
        << printable(name) << "\n  library: " << library << "\n  merge:   " << problems[0];
  }
  // A well-formed name of every sequence length passes both.
  TempDir dir;
  const std::string path = dir.file("s.fpo");
  Store::open(path, Store::Mode::CreateOrOpen).insert(sample_record(16, 0));
  set_text(path, "UPDATE point_set SET method = ?1", "fpo-\xc3\xa9\xe2\x82\xac\xf0\x9f\x99\x82");
  const Store shard = Store::open(path, Store::Mode::ReadOnly);
  EXPECT_TRUE(damaged_store_contents(shard.db(), "main").empty());
  fpo_store* store = nullptr;
  ASSERT_EQ(fpo_store_open(path.c_str(), nullptr, &store), FPO_OK) << fpo_open_errmsg();
  fpo_catalog* catalog = nullptr;
  EXPECT_EQ(fpo_store_catalog(store, &catalog), FPO_OK) << fpo_store_errmsg(store);
  fpo_catalog_destroy(catalog);
  fpo_store_close(store);
}

// One lock wait: the generator waits for another writer's lock as long as the
// library's open does by default.
TEST(Store, WaitsForLocksAsLongAsTheLibrarysDefault) {
  TempDir dir;
  const Store store = Store::open(dir.file("s.fpo"), Store::Mode::CreateOrOpen);
  sqlite3_stmt* timeout = nullptr;
  ASSERT_EQ(sqlite3_prepare_v2(store.db(), "PRAGMA busy_timeout", -1, &timeout, nullptr), SQLITE_OK);
  ASSERT_EQ(sqlite3_step(timeout), SQLITE_ROW);
  EXPECT_EQ(sqlite3_column_int(timeout, 0), FPO_DEFAULT_BUSY_TIMEOUT_MS);
  sqlite3_finalize(timeout);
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
