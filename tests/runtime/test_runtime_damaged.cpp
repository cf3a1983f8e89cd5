// SPDX-License-Identifier: MIT
// A corpus of damaged stores. Every one must give an error code with a
// message, never a crash or a wrong answer passed off as right; run it under
// AddressSanitizer and UBSan with -DFPO_SANITIZE=address.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include "fpo/fpo.h"
#include "support/runtime_store_builder.h"
#include "support/test_helpers.h"

namespace {

using fpo_rt::points_for;
using fpo_rt::SetRow;
using fpo_rt::StoreBuilder;

constexpr size_t kPage = 4096;  // SQLite's default page size

// Sets of n = 64 (inline in a leaf page), 256 (one overflow page) and 1024
// (an overflow chain), with partitions.
void build_base(StoreBuilder& b) {
  for (int64_t seed = 0; seed < 3; ++seed) {
    const int64_t id = b.add_set(SetRow{"fpo-global", 64, seed});
    b.add_partition(id, 2, "greedy", 0.5, fpo_rt::permutation_for(64, 1 + static_cast<uint64_t>(seed)));
  }
  for (int64_t seed = 0; seed < 2; ++seed) {
    const int64_t id = b.add_set(SetRow{"fpo-global", 256, seed});
    b.add_partition(id, 4, "refined", 0.6, fpo_rt::permutation_for(256, 9));
  }
  b.add_set(SetRow{"fpo-global", 1024, 0});
  // A screen key tile over the three sets of n = 64 (T = 4), so that the
  // screen sampler's reads are exercised too.
  std::string keys;
  static const char* const kHex = "0123456789abcdef";
  for (int r = 0; r < 16; ++r) {
    const uint8_t bytes[10] = {static_cast<uint8_t>(r % 3),  0, static_cast<uint8_t>(17 * r), 1, 2, 3, 4, 5,
                               static_cast<uint8_t>(29 * r), 7};
    for (const uint8_t byte : bytes) keys += {kHex[byte >> 4], kHex[byte & 15]};
  }
  b.exec(
      "INSERT INTO screen_keys (keys_id, method, n, tile, shift, set_count, params, objective, "
      "objective_shuffled, generator_version, seconds, created_at, keys) VALUES (1, 'fpo-global', 64, 4, "
      "'toroidal', 3, '{}', 0.1, 0.2, 'test', 0.1, '2024-01-01T00:00:00Z', X'" +
      keys + "')");
  b.exec(
      "INSERT INTO screen_keys_set (keys_id, position, set_id) SELECT 1, seed, set_id FROM point_set "
      "WHERE n = 64");
}

std::string slurp(const std::string& path) { return fpo_rt::read_text(path); }
void spit(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
}

// What exercising a store produced: every code seen, and whether every
// failure came with a message.
struct Outcome {
  std::set<int> codes;
  bool messages_ok = true;
  bool points_ok = true;  // every served coordinate in [0,1)
  std::string first_message;

  void note(int rc, const char* message) {
    codes.insert(rc);
    if (rc != FPO_OK && (message == nullptr || *message == '\0')) messages_ok = false;
    if (rc != FPO_OK && first_message.empty() && message != nullptr) first_message = message;
  }
  bool failed() const { return codes.size() > 1 || codes.count(FPO_OK) == 0; }
};

void check_set(fpo_set* set, Outcome& out) {
  const size_t n = fpo_set_size(set);
  const double* p = fpo_set_points(set);
  for (size_t i = 0; i < 2 * n; ++i)
    if (!(p[i] >= 0.0 && p[i] < 1.0)) out.points_ok = false;
  fpo_tile* tile = nullptr;
  if (fpo_tile_create(set, 4, &tile) == FPO_OK) {
    const double* pts = nullptr;
    size_t count = 0;
    fpo_tile_pixel(tile, 1, 2, &pts, nullptr, &count);
  }
  fpo_tile_destroy(tile);
}

// The screen-key sampler of the base store's tile: built, and its samples in [0,1).
void exercise_screen_sampler(fpo_store* s, Outcome& out) {
  fpo_sampler_options o;
  fpo_sampler_options_init(&o, 64);
  o.method = "fpo-global";
  o.screen = FPO_SCREEN_KEYS;
  o.missing_spp = FPO_MISSING_SPP_FAIL;
  fpo_sampler* sampler = nullptr;
  const int rc = fpo_sampler_create(s, &o, &sampler);
  out.note(rc, fpo_store_errmsg(s));
  if ((rc == FPO_OK) != (sampler != nullptr)) out.messages_ok = false;
  for (uint32_t px = 0; sampler != nullptr && px < 8; ++px) {
    float xy[2] = {0, 0};
    out.note(fpo_sampler_sample_2d_frame(sampler, px, 3, px, 1, 2, xy), "sample");
    if (!(xy[0] >= 0.0f && xy[0] < 1.0f && xy[1] >= 0.0f && xy[1] < 1.0f)) out.points_ok = false;
  }
  fpo_sampler_destroy(sampler);
}

// Opens the store (both ways) and runs every kind of call on it.
Outcome exercise(const std::string& path) {
  Outcome out;
  for (int flags : {FPO_OPEN_DEFAULT, FPO_OPEN_IMMUTABLE}) {
    fpo_store* s = nullptr;
    fpo_open_options o;
    fpo_open_options_init(&o);
    o.flags = flags;
    const int rc = fpo_store_open(path.c_str(), &o, &s);
    out.note(rc, fpo_open_errmsg());
    if (rc != FPO_OK) {
      if (s != nullptr) out.messages_ok = false;  // a failed open must not hand out a handle
      continue;
    }
    fpo_catalog* cat = nullptr;
    int crc = fpo_store_catalog(s, &cat);
    out.note(crc, fpo_store_errmsg(s));
    // (n, k, seeds): what the base store has, and what the catalogue says.
    std::vector<std::array<uint32_t, 3>> wanted = {{64, 1, 3}, {64, 2, 3}, {256, 1, 2}, {256, 4, 2}, {1024, 1, 1}};
    for (size_t i = 0; i < fpo_catalog_size(cat) && i < 16; ++i) {
      const fpo_catalog_entry* e = fpo_catalog_entry_at(cat, i);
      wanted.push_back({e->n, e->subset_count, std::min(e->seed_count, 8u)});
    }
    fpo_catalog_destroy(cat);
    for (const auto& [n, k, seeds] : wanted)
      for (uint32_t index = 0; index < seeds; ++index) {
        fpo_query q;
        fpo_query_init(&q, n);
        q.subset_count = k;
        q.seed_index = index;
        fpo_set* set = nullptr;
        const int lrc = fpo_store_lookup(s, &q, &set);
        out.note(lrc, fpo_store_errmsg(s));
        if ((lrc == FPO_OK) != (set != nullptr)) out.messages_ok = false;
        if (set != nullptr) check_set(set, out);
        fpo_set_release(set);
      }
    exercise_screen_sampler(s, out);
    uint32_t count = 0, below = 0, above = 0;
    out.note(fpo_store_count(s, nullptr, 64, &count), fpo_store_errmsg(s));
    out.note(fpo_store_nearest(s, nullptr, 100, &below, &above), fpo_store_errmsg(s));
    fpo_store_close(s);
  }
  return out;
}

// The first page whose bytes contain `needle`, 1-based.
size_t page_holding(const std::string& file, const std::string& needle) {
  const size_t at = file.find(needle);
  return at == std::string::npos ? 0 : at / kPage + 1;
}

std::string zero_page(std::string file, size_t page) {
  const size_t from = (page - 1) * kPage;
  for (size_t i = from; i < from + kPage && i < file.size(); ++i) file[i] = '\0';
  return file;
}

class DamagedStore : public testing::Test {
 protected:
  void SetUp() override {
    {
      StoreBuilder b(base());
      build_base(b);
    }
    pristine_ = slurp(base());
    const Outcome ok = exercise(base());
    ASSERT_FALSE(ok.failed()) << ok.first_message;  // the base store is sound
  }

  std::string base() const { return dir_.file("base.fpo"); }
  std::string file(const std::string& name) const { return dir_.file(name); }

  // Builds a store with the base content, then runs `damage` on it (SQL).
  std::string built(const std::string& name, const std::function<void(StoreBuilder&)>& damage) {
    const std::string p = file(name);
    StoreBuilder b(p);
    build_base(b);
    damage(b);
    return p;
  }

  // Exercises `path`, expecting `code` among the results and a message for
  // every failure.
  void expect_damage(const std::string& path, int code, const std::string& what) {
    const Outcome out = exercise(path);
    EXPECT_TRUE(out.failed()) << what << ": no error reported";
    EXPECT_TRUE(out.messages_ok) << what << ": a failure without a message";
    EXPECT_TRUE(out.points_ok) << what << ": served a coordinate outside [0,1)";
    EXPECT_EQ(out.codes.count(code), 1u) << what << ": expected " << fpo_errstr(code)
                                         << ", first message: " << out.first_message;
  }

  fpo_test::TempDir dir_;
  std::string pristine_;
};

}  // namespace

TEST_F(DamagedStore, TruncatedFiles) {
  ASSERT_GT(pristine_.size(), 6 * kPage);
  spit(file("empty.fpo"), "");
  expect_damage(file("empty.fpo"), FPO_NOT_A_STORE, "empty file");
  spit(file("header.fpo"), pristine_.substr(0, 50));
  expect_damage(file("header.fpo"), FPO_CORRUPT, "half a header");
  spit(file("page1.fpo"), pristine_.substr(0, kPage));
  expect_damage(file("page1.fpo"), FPO_CORRUPT, "first page only");
  for (size_t keep : {pristine_.size() / 2, pristine_.size() - kPage, pristine_.size() - 100}) {
    const std::string p = file("cut" + std::to_string(keep) + ".fpo");
    spit(p, pristine_.substr(0, keep));
    expect_damage(p, FPO_CORRUPT, "truncated to " + std::to_string(keep) + " bytes");
  }
}

TEST_F(DamagedStore, ZeroedPages) {
  spit(file("z1.fpo"), zero_page(pristine_, 1));
  expect_damage(file("z1.fpo"), FPO_NOT_A_STORE, "zeroed header page");

  // The point_set table's root page.
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(base().c_str(), &db), SQLITE_OK);
  sqlite3_stmt* st = nullptr;
  ASSERT_EQ(sqlite3_prepare_v2(db, "SELECT rootpage FROM sqlite_master WHERE name = 'point_set'", -1, &st, nullptr),
            SQLITE_OK);
  ASSERT_EQ(sqlite3_step(st), SQLITE_ROW);
  const auto root = static_cast<size_t>(sqlite3_column_int64(st, 0));
  sqlite3_finalize(st);
  sqlite3_close(db);
  spit(file("zroot.fpo"), zero_page(pristine_, root));
  expect_damage(file("zroot.fpo"), FPO_CORRUPT, "zeroed point_set root page");

  // A page in the middle of the n = 1024 set's overflow chain.
  const std::string blob = fpo_rt::encode(points_for(1024, 0));
  const size_t mid = page_holding(pristine_, blob.substr(8000, 64));
  ASSERT_GT(mid, 1u);
  spit(file("zmid.fpo"), zero_page(pristine_, mid));
  expect_damage(file("zmid.fpo"), FPO_CORRUPT, "zeroed overflow page");
}

// Zeroing any one page: never a crash, every failure has a message, and no
// coordinate outside [0,1) is ever served. (Zeroing the last page of a BLOB
// can go unnoticed by SQLite: its points read as 0.0, still in range.)
TEST_F(DamagedStore, EveryPageZeroedInTurn) {
  const size_t pages = pristine_.size() / kPage;
  size_t detected = 0;
  for (size_t page = 1; page <= pages; ++page) {
    const std::string p = file("sweep.fpo");
    spit(p, zero_page(pristine_, page));
    const Outcome out = exercise(p);
    EXPECT_TRUE(out.messages_ok) << "page " << page;
    EXPECT_TRUE(out.points_ok) << "page " << page;
    detected += out.failed();
  }
  EXPECT_GE(detected, pages / 2) << "of " << pages << " pages";
}

// Single bytes overwritten all over the file: no crash, messages on failure.
TEST_F(DamagedStore, FlippedBytes) {
  uint64_t s = 77;
  for (int round = 0; round < 150; ++round) {
    std::string bytes = pristine_;
    for (int j = 0; j < 4; ++j) {
      s = s * 6364136223846793005ULL + 1442695040888963407ULL;
      bytes[(s >> 20) % bytes.size()] = static_cast<char>(s >> 56);
    }
    spit(file("flip.fpo"), bytes);
    const Outcome out = exercise(file("flip.fpo"));
    ASSERT_TRUE(out.messages_ok) << "round " << round;
    ASSERT_TRUE(out.points_ok) << "round " << round;
  }
}

TEST_F(DamagedStore, BadBlobsAndRows) {
  struct Case {
    const char *name, *sql;
  } cases[] = {
      {"short BLOB", "UPDATE point_set SET points = substr(points, 1, 1000) WHERE n = 64"},
      {"long BLOB", "UPDATE point_set SET points = points || x'00' WHERE n = 256 AND seed = 0"},
      {"empty BLOB", "UPDATE point_set SET points = x'' WHERE n = 1024"},
      {"points as text", "UPDATE point_set SET points = 'abc' WHERE n = 256 AND seed = 1"},
      {"negative seed", "UPDATE point_set SET seed = -3 WHERE n = 1024"},
      {"short permutation", "UPDATE point_partition SET permutation = substr(permutation, 5) WHERE k = 4"},
      {"zeroed permutation", "UPDATE point_partition SET permutation = zeroblob(256) WHERE k = 2"},
  };
  int i = 0;
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const std::string p = built("bad" + std::to_string(i++) + ".fpo", [&](StoreBuilder& b) { b.exec(c.sql); });
    expect_damage(p, FPO_CORRUPT, c.name);
  }
  // Coordinates that are not in [0,1): NaN, -inf, 1.0.
  const double bad[] = {std::numeric_limits<double>::quiet_NaN(), -std::numeric_limits<double>::infinity(), 1.0};
  for (double value : bad) {
    std::vector<double> pts = points_for(64, 5);
    pts[7] = value;
    const std::string p = built("coord" + std::to_string(i++) + ".fpo", [&](StoreBuilder& b) { b.add_points(pts, 5); });
    expect_damage(p, FPO_CORRUPT, "coordinate " + std::to_string(value));
  }
}

TEST_F(DamagedStore, WrongVersionsForeignFilesMissingTables) {
  const std::string no_views =
      "DROP VIEW method_comparison; DROP VIEW set_quality; DROP VIEW quality_summary;"
      " DROP VIEW partition_summary; DROP VIEW partition_quality; DROP VIEW stratification_summary;";
  const std::string no_partitions = no_views + " DROP TABLE partition_subset; DROP TABLE point_partition;";
  struct Case {
    const char* name;
    int code;
    std::string sql;
  } cases[] = {
      {"schema version 99", FPO_UNSUPPORTED_VERSION, "PRAGMA user_version = 99"},
      {"the next schema version", FPO_UNSUPPORTED_VERSION,
       "PRAGMA user_version = " + std::to_string(FPO_STORE_SCHEMA_VERSION + 1)},
      {"schema version 0", FPO_UNSUPPORTED_VERSION, "PRAGMA user_version = 0"},
      {"schema version -1", FPO_UNSUPPORTED_VERSION, "PRAGMA user_version = -1"},
      {"another application id", FPO_NOT_A_STORE, "PRAGMA application_id = 1"},
      {"no point_set", FPO_NOT_A_STORE, no_partitions + " DROP TABLE point_set"},
      {"no point_partition", FPO_CORRUPT, no_partitions},
      {"no partition_subset", FPO_CORRUPT, "DROP TABLE partition_subset"},
      {"no store_info", FPO_CORRUPT, "DROP TABLE store_info"},
      {"point_set without delta_avg", FPO_CORRUPT,
       no_views + " DROP INDEX point_set_by_n; ALTER TABLE point_set DROP COLUMN delta_avg"},
      {"version 1 without store_info", FPO_CORRUPT, "PRAGMA user_version = 1; DROP TABLE store_info"},
  };
  int i = 0;
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const std::string p = built("v" + std::to_string(i++) + ".fpo", [&](StoreBuilder& b) { b.exec(c.sql); });
    expect_damage(p, c.code, c.name);
  }

  // A foreign SQLite file, and bytes that only start like SQLite.
  {
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(file("foreign.db").c_str(), &db), SQLITE_OK);
    sqlite3_exec(db, "CREATE TABLE t (x); INSERT INTO t VALUES (1)", nullptr, nullptr, nullptr);
    sqlite3_close(db);
  }
  expect_damage(file("foreign.db"), FPO_NOT_A_STORE, "foreign SQLite file");
  std::string garbage = pristine_.substr(0, 100);
  for (size_t j = 100; j < 3 * kPage; ++j) garbage += static_cast<char>((j * 2654435761u) >> 13);
  spit(file("garbage.fpo"), garbage);
  const Outcome out = exercise(file("garbage.fpo"));
  EXPECT_TRUE(out.failed());
  EXPECT_TRUE(out.messages_ok);
  spit(file("text.fpo"), std::string(5000, 'x'));
  expect_damage(file("text.fpo"), FPO_NOT_A_STORE, "a text file");
}

namespace {

// A size the API's uint32_t cannot hold is damage, never truncated into
// another size (4294967301 would read as 5).
TEST_F(DamagedStore, SizesBeyond32BitsAreCorruptNotTruncated) {
  const std::string big_n =
      built("big-n.fpo", [](StoreBuilder& b) { b.exec("UPDATE point_set SET n = 4294967301 WHERE n = 1024"); });
  expect_damage(big_n, FPO_CORRUPT, "n = 2^32 + 5");
  fpo_store* s = nullptr;
  ASSERT_EQ(fpo_store_open(big_n.c_str(), FPO_OPEN_DEFAULT, &s), FPO_OK) << fpo_open_errmsg();
  uint32_t below = 7, above = 7;
  EXPECT_EQ(fpo_store_nearest(s, nullptr, 300, &below, &above), FPO_CORRUPT);
  EXPECT_NE(std::string(fpo_store_errmsg(s)).find("4294967301"), std::string::npos) << fpo_store_errmsg(s);
  fpo_catalog* cat = nullptr;
  EXPECT_EQ(fpo_store_catalog(s, &cat), FPO_CORRUPT);
  EXPECT_EQ(cat, nullptr);
  // The missing-n path reads the nearest n too: no set of 5 points is served.
  fpo_query q;
  fpo_query_init(&q, 300);
  q.missing_n = FPO_MISSING_N_NEAREST_ABOVE;
  fpo_set* set = nullptr;
  EXPECT_EQ(fpo_store_lookup(s, &q, &set), FPO_CORRUPT) << fpo_store_errmsg(s);
  EXPECT_EQ(set, nullptr);
  fpo_store_close(s);

  const std::string big_k =
      built("big-k.fpo", [](StoreBuilder& b) { b.exec("UPDATE point_partition SET k = 4294967298 WHERE k = 2"); });
  expect_damage(big_k, FPO_CORRUPT, "k = 2^32 + 2");
  const std::string negative_n =
      built("negative-n.fpo", [](StoreBuilder& b) { b.exec("UPDATE point_set SET n = -64 WHERE n = 64"); });
  expect_damage(negative_n, FPO_CORRUPT, "n = -64");
}

// Every byte of the database header set to values SQLite rejects or
// misreads: a file of ours that SQLite cannot read is corrupt (or not a store),
// never an internal error.
TEST_F(DamagedStore, HeaderBytesGiveCorruptOrNotAStoreNeverInternal) {
  {
    std::string bytes = pristine_;
    bytes[47] = 5;  // the schema format number: SQLite knows 1 to 4
    spit(file("format5.fpo"), bytes);
    expect_damage(file("format5.fpo"), FPO_CORRUPT, "schema format number 5");
  }
  for (size_t at = 16; at < 100; ++at)
    for (const unsigned char value : {static_cast<unsigned char>(0x05), static_cast<unsigned char>(0xff)}) {
      std::string bytes = pristine_;
      if (static_cast<unsigned char>(bytes[at]) == value) continue;
      bytes[at] = static_cast<char>(value);
      const std::string p = file("header.fpo");
      spit(p, bytes);
      const Outcome out = exercise(p);
      const std::string what = "header byte " + std::to_string(at) + " = " + std::to_string(value);
      EXPECT_TRUE(out.messages_ok) << what;
      EXPECT_TRUE(out.points_ok) << what;
      EXPECT_EQ(out.codes.count(FPO_INTERNAL), 0u) << what << ": " << out.first_message;
    }
}

}  // namespace

namespace {

// Replaces the first `from` in the file's bytes that is followed, within a
// few bytes, by `then` (a later column of the same record) with `to` (same
// length): a table row's text changed behind its indexes' backs.
std::string edit_record(std::string file, const std::string& from, const std::string& then, const std::string& to) {
  for (size_t at = file.find(from); at != std::string::npos; at = file.find(from, at + 1)) {
    const size_t next = file.find(then, at + from.size());
    if (next != std::string::npos && next - at - from.size() <= 4) {
      file.replace(at, to.size(), to);
      return file;
    }
  }
  ADD_FAILURE() << "no record with '" << from << "' before '" << then << "'";
  return file;
}

struct Looked {
  int rc = FPO_OK;
  std::string method, partition_method, message;
};

Looked look(fpo_store* s, const char* method, uint32_t n, uint32_t index, uint32_t k = 1,
            const char* partition_method = nullptr) {
  fpo_query q;
  fpo_query_init(&q, n);
  q.method = method;
  q.seed_index = index;
  q.subset_count = k;
  q.partition_method = partition_method;
  fpo_set* set = nullptr;
  Looked out;
  out.rc = fpo_store_lookup(s, &q, &set);
  if (set != nullptr) {
    out.method = fpo_set_method(set);
    out.partition_method = fpo_set_partition_method(set);
  }
  out.message = out.rc == FPO_OK ? "" : fpo_store_errmsg(s);
  fpo_set_release(set);
  return out;
}

}  // namespace

// A set row whose method no longer matches its index entry: the set's
// columns come from the table, the lookup finds it through the index. No
// lookup may hand out the table's name for another one asked for, and the
// catalogue may not list a name a lookup would not serve.
TEST_F(DamagedStore, IndexAndTableDisagreeingOnAMethodIsCorrupt) {
  const std::string path = file("method.fpo");
  // n = 64 is stored as the one byte '@'; seed 0 takes no byte; then params.
  spit(path, edit_record(pristine_, "fpo-global@", "{}test", "fp'-global"));
  fpo_store* s = nullptr;
  ASSERT_EQ(fpo_store_open(path.c_str(), nullptr, &s), FPO_OK);
  fpo_catalog* cat = nullptr;
  const int crc = fpo_store_catalog(s, &cat);
  EXPECT_EQ(crc, FPO_CORRUPT) << "the catalogue listed " << fpo_catalog_size(cat) << " entries";
  EXPECT_NE(std::string(fpo_store_errmsg(s)).find("disagree"), std::string::npos) << fpo_store_errmsg(s);
  fpo_catalog_destroy(cat);
  bool damaged_seen = false;
  for (const char* method : {static_cast<const char*>(nullptr), "fpo-global"})
    for (uint32_t index = 0; index < 3; ++index) {
      const Looked got = look(s, method, 64, index);
      if (got.rc == FPO_OK) {
        EXPECT_EQ(got.method, method ? method : got.method);
        EXPECT_EQ(got.method.rfind("fpo-", 0), 0u) << got.method;
      } else {
        EXPECT_EQ(got.rc, FPO_CORRUPT) << got.message;
        EXPECT_NE(got.message.find("fp'-global"), std::string::npos) << got.message;
        EXPECT_EQ(got.message.find('\n'), std::string::npos);
        damaged_seen = true;
      }
    }
  EXPECT_TRUE(damaged_seen) << "no lookup met the damaged row";
  // The other sets still serve.
  EXPECT_EQ(look(s, "fpo-global", 256, 0).rc, FPO_OK);
  fpo_store_close(s);
}

// A partition row whose method was changed: the catalogue lists the name the
// lookups hand out (both read the table), and a lookup by name serves only
// that name.
TEST_F(DamagedStore, CatalogueListsThePartitionMethodsLookupsServe) {
  const std::string path = file("partition.fpo");
  spit(path, edit_record(pristine_, "refined", "{}test", "refine!"));
  fpo_store* s = nullptr;
  ASSERT_EQ(fpo_store_open(path.c_str(), nullptr, &s), FPO_OK);
  fpo_catalog* cat = nullptr;
  ASSERT_EQ(fpo_store_catalog(s, &cat), FPO_OK) << fpo_store_errmsg(s);
  bool checked = false;
  for (size_t i = 0; i < fpo_catalog_size(cat); ++i) {
    const fpo_catalog_entry* e = fpo_catalog_entry_at(cat, i);
    if (e->subset_count == 1) continue;
    const std::string listed = "," + std::string(e->partition_methods) + ",";
    for (uint32_t index = 0; index < e->seed_count; ++index) {
      const Looked any = look(s, e->method, e->n, index, e->subset_count);
      ASSERT_EQ(any.rc, FPO_OK) << any.message;
      EXPECT_NE(listed.find("," + any.partition_method + ","), std::string::npos)
          << "served '" << any.partition_method << "', listed '" << e->partition_methods << "'";
      for (const char* name : {"greedy", "refined", "refine!"}) {
        const Looked by = look(s, e->method, e->n, index, e->subset_count, name);
        if (by.rc == FPO_OK) {
          EXPECT_EQ(by.partition_method, name);
        }
      }
      checked = true;
    }
  }
  EXPECT_TRUE(checked);
  fpo_catalog_destroy(cat);
  fpo_store_close(s);
}

// The check above matches the SQL's filter exactly: with method NULL any
// method LIKE 'fpo-%' is an FPO method, ASCII case ignored; a sound store with
// such a name is served, not called corrupt.
TEST(IndexAndTable, AnyFpoMethodMatchesAsTheSqlFilterDoes) {
  fpo_test::TempDir dir;
  const std::string path = dir.file("upper.fpo");
  {
    StoreBuilder b(path);
    b.add_set(SetRow{"FPO-Upper", 16, 0});
  }
  fpo_store* s = nullptr;
  ASSERT_EQ(fpo_store_open(path.c_str(), nullptr, &s), FPO_OK);
  const Looked got = look(s, nullptr, 16, 0);
  EXPECT_EQ(got.rc, FPO_OK) << got.message;
  EXPECT_EQ(got.method, "FPO-Upper");
  fpo_store_close(s);
}
