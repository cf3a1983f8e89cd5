// SPDX-License-Identifier: MIT
// The promises of fpo.h's preamble ("Conventions"), one test each, and the
// store promises an attack on damaged stores found broken: a nested-order
// lookup never truncates a stored n, a column declared with another type is
// corrupt, the catalogue lists only what lookups serve, and a read-only open
// writes only what fpo_store_open() documents.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "fpo/fpo.h"
#include "support/runtime_store_builder.h"
#include "support/test_helpers.h"

namespace {

using fpo_rt::SetRow;
using fpo_rt::StoreBuilder;

// A store of two seeds of n = 64 (a partition into 4 and a nested order each).
std::string small_store(const fpo_test::TempDir& dir, const std::string& name = "s.fpo") {
  const std::string path = dir.file(name);
  StoreBuilder b(path);
  for (int64_t seed = 0; seed < 2; ++seed) {
    const int64_t id = b.add_set(SetRow{"fpo-global", 64, seed});
    b.add_partition(id, 4, "greedy", 0.5, fpo_rt::permutation_for(64, 3));
    b.add_order(id, "greedy", 0.5, fpo_rt::permutation_for(64, 4));
  }
  return path;
}

fpo_store* open_store(const std::string& path) {
  fpo_store* s = nullptr;
  EXPECT_EQ(fpo_store_open(path.c_str(), nullptr, &s), FPO_OK) << fpo_open_errmsg();
  return s;
}

// "Every function that can fail returns an int result code ... fpo_errstr()
// names a code": each code has its own name; unknown codes one fixed text.
TEST(ApiPromises, EveryResultCodeHasItsOwnName) {
  std::set<std::string> names;
  for (int code = FPO_OK; code <= FPO_BUSY; ++code) {
    const char* s = fpo_errstr(code);
    ASSERT_NE(s, nullptr);
    EXPECT_STRNE(s, "unknown result code") << code;
    names.insert(s);
  }
  EXPECT_EQ(names.size(), static_cast<size_t>(FPO_BUSY + 1));
  for (int code : {-1, FPO_BUSY + 1, 1000}) EXPECT_STREQ(fpo_errstr(code), "unknown result code");
}

// "fpo_store_errmsg() gives the detailed message of a store's last failure,
// fpo_open_errmsg() that of a failed open".
TEST(ApiPromises, EveryFailureHasAMessage) {
  fpo_test::TempDir dir;
  fpo_store* s = nullptr;
  EXPECT_EQ(fpo_store_open(dir.file("missing.fpo").c_str(), nullptr, &s), FPO_CANNOT_OPEN);
  EXPECT_STRNE(fpo_open_errmsg(), "");
  s = open_store(small_store(dir));
  EXPECT_STREQ(fpo_open_errmsg(), "");
  fpo_set* set = nullptr;
  EXPECT_EQ(fpo_store_find(s, nullptr, 65, 0, &set), FPO_NOT_FOUND);
  EXPECT_NE(std::string(fpo_store_errmsg(s)).find("65"), std::string::npos) << fpo_store_errmsg(s);
  EXPECT_STREQ(fpo_store_errmsg(nullptr), "");
  fpo_store_close(s);
}

// "Closing, releasing or destroying NULL is a no-op."
TEST(ApiPromises, EndingNullIsANoOp) {
  fpo_store_close(nullptr);
  fpo_set_release(nullptr);
  EXPECT_EQ(fpo_set_retain(nullptr), nullptr);
  fpo_tile_destroy(nullptr);
  fpo_catalog_destroy(nullptr);
  fpo_sampler_destroy(nullptr);
}

// "Options come in a struct with an fpo_*_init() function that fills in the
// defaults" (the sampler's defaults: SamplerTest.*), NULL a no-op.
TEST(ApiPromises, InitFunctionsFillInTheDefaults) {
  fpo_open_options o;
  std::memset(&o, 0x5a, sizeof o);
  fpo_open_options_init(&o);
  EXPECT_EQ(o.flags, FPO_OPEN_DEFAULT);
  EXPECT_EQ(o.cache_bytes, FPO_DEFAULT_CACHE_BYTES);
  fpo_query q;
  std::memset(&q, 0x5a, sizeof q);
  fpo_query_init(&q, 300);
  EXPECT_EQ(q.n, 300u);
  EXPECT_EQ(q.subset_count, 1u);
  EXPECT_EQ(q.seed_index, 0u);
  EXPECT_EQ(q.method, nullptr);
  EXPECT_EQ(q.partition_method, nullptr);
  EXPECT_EQ(q.missing_n, FPO_MISSING_N_FAIL);
  EXPECT_EQ(q.nested, 0);
  EXPECT_EQ(q.order_method, nullptr);
  fpo_sampler_options so;
  std::memset(&so, 0x5a, sizeof so);
  fpo_sampler_options_init(&so, 16);
  EXPECT_EQ(so.spp, 16u);
  EXPECT_EQ(so.seed, 0u);
  fpo_open_options_init(nullptr);
  fpo_query_init(nullptr, 1);
  fpo_sampler_options_init(nullptr, 1);
}

// "One function per job": the two old names kept for one release are the
// same functions as their new names (ApiNames.DeprecatedAliasesStillWork
// uses them; here they fail alike too).
TEST(ApiPromises, DeprecatedNamesAreTheSameFunctions) {
  fpo_test::TempDir dir;
#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wdeprecated-declarations"
#endif
  fpo_store* s = reinterpret_cast<fpo_store*>(&dir);
  EXPECT_EQ(fpo_store_open_v2(dir.file("missing.fpo").c_str(), nullptr, &s), FPO_CANNOT_OPEN);
  EXPECT_EQ(s, nullptr);
  const std::string v2_message = fpo_open_errmsg();
  EXPECT_EQ(fpo_store_open(dir.file("missing.fpo").c_str(), nullptr, &s), FPO_CANNOT_OPEN);
  EXPECT_EQ(v2_message, fpo_open_errmsg());
  fpo_catalog_release(nullptr);
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif
}

// "Output ... set on every path where it is not NULL: ... NULL, 0 or all
// zeros on failure." Every function with such an output, made to fail with
// its outputs holding other values first.
TEST(ApiPromises, OutputsAreSetOnEveryFailurePath) {
  fpo_test::TempDir dir;
  fpo_store* s = open_store(small_store(dir));
  void* junk = &dir;  // a non-NULL pointer value the calls must overwrite

  fpo_store* out_store = static_cast<fpo_store*>(junk);
  EXPECT_NE(fpo_store_open(nullptr, nullptr, &out_store), FPO_OK);
  EXPECT_EQ(out_store, nullptr);
  int version = 7;
  EXPECT_EQ(fpo_store_schema_version(nullptr, &version), FPO_INVALID_HANDLE);
  EXPECT_EQ(version, 0);
  fpo_cache_stats stats;
  std::memset(&stats, 0x5a, sizeof stats);
  EXPECT_EQ(fpo_store_cache_stats(nullptr, &stats), FPO_INVALID_HANDLE);
  EXPECT_EQ(stats.hits + stats.misses + stats.evictions + stats.sets + stats.bytes + stats.limit, 0u);

  fpo_set* set = static_cast<fpo_set*>(junk);
  EXPECT_EQ(fpo_store_find(s, nullptr, 65, 0, &set), FPO_NOT_FOUND);
  EXPECT_EQ(set, nullptr);
  set = static_cast<fpo_set*>(junk);
  EXPECT_EQ(fpo_store_lookup(nullptr, nullptr, &set), FPO_INVALID_HANDLE);
  EXPECT_EQ(set, nullptr);
  uint32_t count = 7, below = 7, above = 7;
  EXPECT_EQ(fpo_store_count(nullptr, nullptr, 64, &count), FPO_INVALID_HANDLE);
  EXPECT_EQ(count, 0u);
  EXPECT_EQ(fpo_store_nearest(nullptr, nullptr, 64, &below, &above), FPO_INVALID_HANDLE);
  EXPECT_EQ(below + above, 0u);
  fpo_catalog* cat = static_cast<fpo_catalog*>(junk);
  EXPECT_EQ(fpo_store_catalog(nullptr, &cat), FPO_INVALID_HANDLE);
  EXPECT_EQ(cat, nullptr);

  size_t first = 7, size = 7;
  EXPECT_EQ(fpo_set_subset(nullptr, 0, &first, &size), FPO_INVALID_HANDLE);
  EXPECT_EQ(first + size, 0u);
  double u = 7, v = 7;
  EXPECT_EQ(fpo_pixel_offset(0, 0, 0, 0, nullptr, &v), FPO_INVALID_ARGUMENT);
  EXPECT_EQ(fpo_pixel_offset(0, 0, 0, 0, &u, nullptr), FPO_INVALID_ARGUMENT);
  EXPECT_EQ(u + v, 0.0);

  fpo_tile* tile = static_cast<fpo_tile*>(junk);
  EXPECT_EQ(fpo_tile_create(nullptr, 4, &tile), FPO_INVALID_HANDLE);
  EXPECT_EQ(tile, nullptr);
  const double* points = static_cast<const double*>(junk);
  const uint32_t* indices = static_cast<const uint32_t*>(junk);
  size_t in_pixel = 7;
  EXPECT_EQ(fpo_tile_pixel(nullptr, 0, 0, &points, &indices, &in_pixel), FPO_INVALID_HANDLE);
  EXPECT_EQ(points, nullptr);
  EXPECT_EQ(indices, nullptr);
  EXPECT_EQ(in_pixel, 0u);
  in_pixel = 7;
  EXPECT_EQ(fpo_tile_pixel_shifted(nullptr, 0, 0, 0.5, 0.5, nullptr, nullptr, 0, &in_pixel), FPO_INVALID_HANDLE);
  EXPECT_EQ(in_pixel, 0u);

  fpo_sampler* sampler = static_cast<fpo_sampler*>(junk);
  EXPECT_EQ(fpo_sampler_create(nullptr, nullptr, &sampler), FPO_INVALID_HANDLE);
  EXPECT_EQ(sampler, nullptr);
  float xy[2] = {7.0f, 7.0f}, x = 7.0f;
  EXPECT_EQ(fpo_sampler_sample_2d(nullptr, 0, 0, 0, 0, xy), FPO_INVALID_HANDLE);
  EXPECT_EQ(fpo_sampler_sample_1d(nullptr, 0, 0, 0, 0, &x), FPO_INVALID_HANDLE);
  EXPECT_EQ(xy[0] + xy[1] + x, 0.0f);
  fpo_sampler_info info;
  std::memset(&info, 0x5a, sizeof info);
  EXPECT_EQ(fpo_sampler_get_info(nullptr, &info), FPO_INVALID_HANDLE);
  EXPECT_EQ(info.spp + info.n + info.subset_count + info.sets + info.seed + info.flags, 0u);
  const float* table = static_cast<const float*>(junk);
  size_t words = 7;
  EXPECT_EQ(fpo_sampler_table(nullptr, &table, &words), FPO_INVALID_HANDLE);
  EXPECT_EQ(table, nullptr);
  EXPECT_EQ(words, 0u);
  words = 7;
  EXPECT_EQ(fpo_store_sample_table(nullptr, nullptr, nullptr, 0, nullptr, 0, &words), FPO_INVALID_HANDLE);
  EXPECT_EQ(words, 0u);

  fpo_quality q;
  std::memset(&q, 0x5a, sizeof q);
  const double bad[4] = {0.5, 1.5, 0.25, 0.25};
  EXPECT_EQ(fpo_measure(bad, 2, &q, nullptr), FPO_INVALID_ARGUMENT);
  EXPECT_EQ(q.d_min + q.d_avg + q.d_max + q.delta_min + q.delta_avg, 0.0);
  fpo_store_close(s);
}

// A sampler made to fail on a sound store: index >= spp zeroes the output.
TEST(ApiPromises, SamplerOutputsAreZeroOnAnIndexAboveSpp) {
  fpo_test::TempDir dir;
  fpo_store* s = open_store(small_store(dir));
  fpo_sampler_options o;
  fpo_sampler_options_init(&o, 64);
  o.method = "fpo-global";
  o.strata = FPO_STRATA_NONE;
  fpo_sampler* sampler = nullptr;
  ASSERT_EQ(fpo_sampler_create(s, &o, &sampler), FPO_OK) << fpo_store_errmsg(s);
  float xy[2] = {7.0f, 7.0f}, x = 7.0f;
  EXPECT_EQ(fpo_sampler_sample_2d(sampler, 0, 0, 64, 0, xy), FPO_INVALID_ARGUMENT);
  EXPECT_EQ(fpo_sampler_sample_1d(sampler, 0, 0, 64, 0, &x), FPO_INVALID_ARGUMENT);
  EXPECT_EQ(xy[0] + xy[1] + x, 0.0f);
  fpo_sampler_destroy(sampler);
  fpo_store_close(s);
}

// A nested-order lookup reads the next larger n like fpo_store_nearest()
// does: a stored n of 2^32 + 64 is damage, never served as a set of 64.
TEST(StorePromises, NestedLookupNeverTruncatesAStoredN) {
  fpo_test::TempDir dir;
  const std::string path = small_store(dir);
  {
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
    ASSERT_EQ(sqlite3_exec(db,
                           "PRAGMA ignore_check_constraints = ON;"
                           " UPDATE point_set SET n = 4294967360 WHERE seed = 1",
                           nullptr, nullptr, nullptr),
              SQLITE_OK);
    sqlite3_close(db);
  }
  fpo_store* s = open_store(path);
  fpo_query q;
  fpo_query_init(&q, 65);
  q.nested = 1;
  q.missing_n = FPO_MISSING_N_NEAREST_ABOVE;
  fpo_set* set = nullptr;
  EXPECT_EQ(fpo_store_lookup(s, &q, &set), FPO_CORRUPT) << fpo_store_errmsg(s);
  EXPECT_EQ(set, nullptr);
  EXPECT_NE(std::string(fpo_store_errmsg(s)).find("4294967360"), std::string::npos) << fpo_store_errmsg(s);
  // As the catalogue and fpo_store_nearest() say.
  uint32_t below = 0, above = 0;
  EXPECT_EQ(fpo_store_nearest(s, nullptr, 65, &below, &above), FPO_CORRUPT);
  fpo_catalog* cat = nullptr;
  EXPECT_EQ(fpo_store_catalog(s, &cat), FPO_CORRUPT);
  fpo_store_close(s);
}

// Rewrites the declared type of one column through writable_schema.
void redeclare(const std::string& path, const std::string& table, const std::string& from, const std::string& to) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  const std::string sql = "PRAGMA writable_schema = ON; UPDATE sqlite_master SET sql = replace(sql, '" + from + "', '" +
                          to + "') WHERE name = '" + table + "'; PRAGMA writable_schema = OFF;";
  char* err = nullptr;
  ASSERT_EQ(sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &err), SQLITE_OK) << (err ? err : "");
  sqlite3_close(db);
}

// A column declared with another type makes SQLite compare by other rules
// (n as TEXT: every lookup misses, the catalogue still lists the seeds).
TEST(StorePromises, AColumnDeclaredWithAnotherTypeIsCorrupt) {
  struct Case {
    const char *table, *from, *to;
  } cases[] = {
      {"point_set", "n                 INTEGER NOT NULL", "n                 TEXT NOT NULL"},
      {"point_set", "seed              INTEGER", "seed              TEXT"},
      {"point_set", "points            BLOB", "points            TEXT"},
      {"point_set", "delta_avg         REAL", "delta_avg         TEXT"},
      {"point_partition", "k                     INTEGER", "k                     TEXT"},
      {"point_order", "method                 TEXT", "method                 INTEGER"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(std::string(c.table) + ": " + c.to);
    fpo_test::TempDir dir;
    const std::string path = small_store(dir);
    redeclare(path, c.table, c.from, c.to);
    fpo_store* s = nullptr;
    EXPECT_EQ(fpo_store_open(path.c_str(), nullptr, &s), FPO_CORRUPT);
    EXPECT_EQ(s, nullptr);
    EXPECT_NE(std::string(fpo_open_errmsg()).find("declared"), std::string::npos) << fpo_open_errmsg();
    fpo_store_close(s);
  }
  // Another spelling of the same type is no change.
  fpo_test::TempDir dir;
  const std::string path = small_store(dir);
  redeclare(path, "point_set", "n                 INTEGER NOT NULL", "n                 int NOT NULL");
  fpo_store* s = open_store(path);
  uint32_t count = 0;
  EXPECT_EQ(fpo_store_count(s, nullptr, 64, &count), FPO_OK);
  EXPECT_EQ(count, 2u);
  fpo_store_close(s);
}

// Runs `sql` on a finished store (check constraints off: damage gets in).
void damage(const std::string& path, const std::string& sql) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  char* err = nullptr;
  const std::string all = "PRAGMA ignore_check_constraints = ON; " + sql;
  ASSERT_EQ(sqlite3_exec(db, all.c_str(), nullptr, nullptr, &err), SQLITE_OK) << (err ? err : "");
  sqlite3_close(db);
}

// The catalogue lists only what lookups serve: a partition whose k does not
// divide n is left out (lookups: FPO_PARTITION_NOT_FOUND), and a method name
// the API cannot hand out whole is corrupt in both.
TEST(StorePromises, TheCatalogueListsOnlyWhatLookupsServe) {
  for (const char* k : {"3", "2048"}) {
    SCOPED_TRACE(std::string("k = ") + k);
    fpo_test::TempDir dir;
    const std::string path = small_store(dir);
    damage(path, std::string("UPDATE point_partition SET k = ") + k);
    fpo_store* s = open_store(path);
    fpo_catalog* cat = nullptr;
    ASSERT_EQ(fpo_store_catalog(s, &cat), FPO_OK) << fpo_store_errmsg(s);
    for (size_t i = 0; i < fpo_catalog_size(cat); ++i) {
      const fpo_catalog_entry* e = fpo_catalog_entry_at(cat, i);
      EXPECT_EQ(e->n % e->subset_count, 0u) << "listed k = " << e->subset_count << " of n = " << e->n;
      fpo_query q;
      fpo_query_init(&q, e->n);
      q.subset_count = e->subset_count;
      fpo_set* set = nullptr;
      EXPECT_EQ(fpo_store_lookup(s, &q, &set), FPO_OK) << fpo_store_errmsg(s);
      fpo_set_release(set);
    }
    EXPECT_EQ(fpo_catalog_size(cat), 1u);  // n = 64, k = 1 alone
    fpo_catalog_destroy(cat);
    fpo_query q;
    fpo_query_init(&q, 64);
    q.subset_count = static_cast<uint32_t>(std::stoul(k));
    fpo_set* set = nullptr;
    EXPECT_EQ(fpo_store_lookup(s, &q, &set), FPO_PARTITION_NOT_FOUND);
    fpo_store_close(s);
  }
  const struct {
    const char *what, *sql;
    bool lookups_corrupt;  // a lookup of n = 64 (any FPO method) reaches the row
  } names[] = {
      {"a NUL inside", "UPDATE point_set SET method = 'fpo-global' || char(0) || 'x' WHERE seed = 0", true},
      {"not UTF-8", "UPDATE point_set SET method = CAST(x'66706f2dff' AS TEXT) WHERE seed = 0", true},
      {"NULL",
       "PRAGMA writable_schema = ON; UPDATE sqlite_master SET sql = replace(sql, 'method            TEXT    NOT NULL',"
       " 'method            TEXT') WHERE name = 'point_set'; PRAGMA writable_schema = OFF",
       false},
      {"a partition's, not UTF-8", "UPDATE point_partition SET method = CAST(x'c0af' AS TEXT)", true},
  };
  for (const auto& c : names) {
    SCOPED_TRACE(c.what);
    fpo_test::TempDir dir;
    const std::string path = small_store(dir);
    damage(path, c.sql);
    if (std::strcmp(c.what, "NULL") == 0) damage(path, "UPDATE point_set SET method = NULL WHERE seed = 0");
    fpo_store* s = open_store(path);
    fpo_catalog* cat = nullptr;
    EXPECT_EQ(fpo_store_catalog(s, &cat), FPO_CORRUPT);
    EXPECT_NE(std::string(fpo_store_errmsg(s)).find("method"), std::string::npos) << fpo_store_errmsg(s);
    EXPECT_EQ(cat, nullptr);
    fpo_query q;
    fpo_query_init(&q, 64);
    q.subset_count = std::strstr(c.what, "partition") ? 4 : 1;
    fpo_set* set = nullptr;
    const int rc = fpo_store_lookup(s, &q, &set);
    if (c.lookups_corrupt) {
      EXPECT_EQ(rc, FPO_CORRUPT) << fpo_store_errmsg(s);
    } else {
      EXPECT_EQ(rc, FPO_OK) << fpo_store_errmsg(s);  // the other seed
      EXPECT_STREQ(fpo_set_method(set), "fpo-global");
    }
    fpo_set_release(set);
    fpo_store_close(s);
  }
}

std::set<std::string> names_in(const std::string& dir) {
  std::set<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) names.insert(entry.path().filename().string());
  return names;
}

// Opens, looks up and closes; the store file's bytes and the directory's
// other files before and after.
void read_once(const std::string& path, int flags) {
  fpo_open_options o;
  fpo_open_options_init(&o);
  o.flags = flags;
  fpo_store* s = nullptr;
  ASSERT_EQ(fpo_store_open(path.c_str(), &o, &s), FPO_OK) << fpo_open_errmsg();
  fpo_set* set = nullptr;
  EXPECT_EQ(fpo_store_find(s, nullptr, 64, 1, &set), FPO_OK) << fpo_store_errmsg(s);
  fpo_set_release(set);
  fpo_store_close(s);
}

// What fpo_store_open() says it writes, and nothing else: nothing at all for
// a store in rollback mode (every store fpo writes); for a store in WAL mode,
// an empty -wal and a -shm beside it, the store file unchanged; with
// FPO_OPEN_IMMUTABLE nothing.
TEST(StorePromises, AReadOnlyOpenWritesOnlyWhatItDocuments) {
  fpo_test::TempDir dir;
  const std::string rollback = small_store(dir, "rollback.fpo");
  const std::string before = fpo_test::read_file(rollback);
  read_once(rollback, FPO_OPEN_DEFAULT);
  EXPECT_EQ(names_in(dir.file("")), (std::set<std::string>{"rollback.fpo"}));
  EXPECT_EQ(fpo_test::read_file(rollback), before);

  fpo_test::TempDir wal_dir;
  const std::string wal = small_store(wal_dir, "wal.fpo");
  {
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(wal.c_str(), &db), SQLITE_OK);
    ASSERT_EQ(sqlite3_exec(db, "PRAGMA journal_mode = WAL", nullptr, nullptr, nullptr), SQLITE_OK);
    sqlite3_close(db);  // the last connection: the -wal and -shm go
  }
  ASSERT_EQ(names_in(wal_dir.file("")), (std::set<std::string>{"wal.fpo"}));
  const std::string wal_before = fpo_test::read_file(wal);
  read_once(wal, FPO_OPEN_IMMUTABLE);
  EXPECT_EQ(names_in(wal_dir.file("")), (std::set<std::string>{"wal.fpo"}));
  read_once(wal, FPO_OPEN_DEFAULT);
  EXPECT_EQ(names_in(wal_dir.file("")), (std::set<std::string>{"wal.fpo", "wal.fpo-shm", "wal.fpo-wal"}));
  EXPECT_EQ(std::filesystem::file_size(wal + "-wal"), 0u);
  EXPECT_EQ(fpo_test::read_file(wal), wal_before);
}

}  // namespace
