// SPDX-License-Identifier: MIT
// The damaged-store corpus (damaged_corpus.h). Every choice comes from one
// SplitMix64 seeded by (seed, index), so a case is reproducible from its
// name alone.
#include "support/damaged_corpus.h"

#include <sqlite3.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "support/runtime_store_builder.h"
#include "support/split_mix64.h"

namespace fpo_corpus {

namespace {

using Rng = fpo_test::SplitMix64;

constexpr size_t kPage = 4096;  // the base store's page size (SQLite's default)

uint64_t below(Rng& rng, uint64_t n) { return n == 0 ? 0 : rng.next() % n; }

template <class T, size_t N>
const T& pick(Rng& rng, const T (&items)[N]) {
  return items[below(rng, N)];
}

// The base store's rows, in insertion order: set_id, partition_id and
// order_id are these positions plus one.
struct BaseSet {
  const char* method;
  uint32_t n;
  int64_t seed;
};
constexpr BaseSet kSets[] = {
    {"fpo-global", 16, 0},   {"fpo-global", 16, 1}, {"fpo-global", 16, 2},  {"fpo-global", 64, 0},
    {"fpo-global", 64, 1},   {"fpo-global", 64, 2}, {"fpo-global", 256, 0}, {"fpo-global", 256, 1},
    {"fpo-global", 1024, 0}, {"random", 64, 0},     {"fpo-local", 64, 0},
};
struct BasePartition {
  int set;  // index into kSets
  uint32_t k;
  const char* method;
};
constexpr BasePartition kPartitions[] = {
    {3, 2, "greedy"}, {3, 4, "greedy"}, {3, 4, "refined"}, {4, 2, "greedy"},  {4, 4, "greedy"},
    {5, 2, "greedy"}, {5, 4, "greedy"}, {6, 4, "refined"}, {7, 4, "refined"},
};
struct BaseOrder {
  int set;
  const char* method;
};
constexpr BaseOrder kOrders[] = {{3, "greedy"}, {4, "greedy"},      {4, "progressive"},
                                 {5, "greedy"}, {6, "progressive"}, {8, "halving"}};

template <class T, size_t N>
constexpr size_t count_of(const T (&)[N]) {
  return N;
}

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << bytes;
  if (!out) throw std::runtime_error("cannot write " + path);
}

std::string hex(uint64_t v) {
  char buf[24];
  std::snprintf(buf, sizeof buf, "0x%llx", static_cast<unsigned long long>(v));
  return buf;
}

// ---- Damage to the file's bytes ------------------------------------------

std::string flip_bytes(Rng& rng, std::string& bytes) {
  const int count = 1 + static_cast<int>(below(rng, 8));
  std::string what = "bytes: " + std::to_string(count) + " overwritten at";
  for (int j = 0; j < count; ++j) {
    const size_t at = below(rng, bytes.size());
    bytes[at] = static_cast<char>(rng.next());
    what += " " + std::to_string(at) + "=" + hex(static_cast<unsigned char>(bytes[at]));
  }
  return what;
}

std::string truncate_bytes(Rng& rng, std::string& bytes) {
  const size_t pages = bytes.size() / kPage;
  size_t keep = below(rng, bytes.size());
  if (rng.next() & 1) keep = below(rng, pages + 1) * kPage;  // at a page boundary
  bytes.resize(keep);
  return "bytes: truncated to " + std::to_string(keep) + " of " + std::to_string(pages * kPage);
}

std::string zero_page(Rng& rng, std::string& bytes) {
  const size_t page = below(rng, bytes.size() / kPage);
  for (size_t i = page * kPage; i < (page + 1) * kPage && i < bytes.size(); ++i) bytes[i] = '\0';
  return "bytes: page " + std::to_string(page + 1) + " zeroed";
}

std::string swap_pages(Rng& rng, std::string& bytes) {
  const size_t pages = bytes.size() / kPage;
  const size_t a = below(rng, pages), b = below(rng, pages);
  for (size_t i = 0; i < kPage; ++i) std::swap(bytes[a * kPage + i], bytes[b * kPage + i]);
  return "bytes: pages " + std::to_string(a + 1) + " and " + std::to_string(b + 1) + " swapped";
}

// A field of the 100-byte database header set to an edge value.
std::string header_field(Rng& rng, std::string& bytes) {
  struct Field {
    size_t at, size;
    const char* name;
  } const fields[] = {
      {16, 2, "page size"},      {18, 1, "write version"},     {19, 1, "read version"},   {20, 1, "reserved bytes"},
      {21, 1, "max payload"},    {24, 4, "change counter"},    {28, 4, "page count"},     {32, 4, "first freelist"},
      {36, 4, "freelist count"}, {40, 4, "schema cookie"},     {44, 4, "schema format"},  {48, 4, "cache size"},
      {52, 4, "largest root"},   {56, 4, "text encoding"},     {60, 4, "user_version"},   {64, 4, "incremental vac"},
      {68, 4, "application_id"}, {92, 4, "version-valid-for"}, {96, 4, "SQLite version"}, {0, 16, "magic string"},
  };
  const Field& f = pick(rng, fields);
  const uint32_t values[] = {0u, 1u, 2u, 3u, 5u, 0xffu, 0x7fffffffu, 0xffffffffu, static_cast<uint32_t>(rng.next())};
  const uint32_t v = pick(rng, values);
  for (size_t i = 0; i < f.size; ++i)
    bytes[f.at + i] = static_cast<char>(f.size <= 4 ? (v >> (8 * (f.size - 1 - i))) & 0xff : v >> (8 * (i % 4)));
  return std::string("bytes: header ") + f.name + " (offset " + std::to_string(f.at) + ") = " + hex(v);
}

// A run of random bytes inside one page (a cell, a pointer array, a BLOB).
std::string garbage_run(Rng& rng, std::string& bytes) {
  const size_t at = below(rng, bytes.size());
  const size_t length = std::min<size_t>(1 + below(rng, 200), bytes.size() - at);
  for (size_t i = at; i < at + length; ++i) bytes[i] = static_cast<char>(rng.next());
  return "bytes: " + std::to_string(length) + " random at " + std::to_string(at);
}

std::string damage_bytes(Rng& rng, std::string& bytes) {
  switch (below(rng, 6)) {
    case 0:
      return flip_bytes(rng, bytes);
    case 1:
      return truncate_bytes(rng, bytes);
    case 2:
      return zero_page(rng, bytes);
    case 3:
      return swap_pages(rng, bytes);
    case 4:
      return header_field(rng, bytes);
    default:
      return garbage_run(rng, bytes);
  }
}

// ---- Damage through SQL ----------------------------------------------------

// Each step runs on its own connection (a schema rewrite takes effect at the
// next one).
struct Damage {
  std::vector<std::string> steps;
  std::string what;
};

std::string set_where(int s) { return " WHERE set_id = " + std::to_string(s + 1); }

int any_set(Rng& rng) { return static_cast<int>(below(rng, count_of(kSets))); }

std::string set_name(int s) {
  return std::string(kSets[s].method) + " n=" + std::to_string(kSets[s].n) + " seed " + std::to_string(kSets[s].seed);
}

// A column's declaration rewritten through writable_schema.
Damage column_type(Rng& rng) {
  struct Column {
    const char *table, *declared, *name;
  } const columns[] = {
      {"point_set", "set_id            INTEGER PRIMARY KEY", "set_id"},
      {"point_set", "method            TEXT    NOT NULL", "method"},
      {"point_set", "n                 INTEGER NOT NULL", "n"},
      {"point_set", "seed              INTEGER NOT NULL", "seed"},
      {"point_set", "delta_avg         REAL    NOT NULL", "delta_avg"},
      {"point_set", "points            BLOB    NOT NULL", "points"},
      {"point_set", "params            TEXT    NOT NULL", "params"},
      {"point_partition", "set_id                INTEGER NOT NULL", "set_id"},
      {"point_partition", "k                     INTEGER NOT NULL", "k"},
      {"point_partition", "method                TEXT    NOT NULL", "method"},
      {"point_partition", "permutation           BLOB    NOT NULL", "permutation"},
      {"point_partition", "subset_delta_min_min  REAL    NOT NULL", "subset_delta_min_min"},
      {"point_order", "set_id                 INTEGER NOT NULL", "set_id"},
      {"point_order", "method                 TEXT    NOT NULL", "method"},
      {"point_order", "permutation            BLOB    NOT NULL", "permutation"},
  };
  const char* types[] = {"TEXT", "INTEGER", "REAL", "BLOB", "NUMERIC", "", "VARCHAR(8)", "int"};
  const Column& c = pick(rng, columns);
  const std::string type = pick(rng, types);
  Damage d;
  d.steps.push_back("PRAGMA writable_schema = ON; UPDATE sqlite_master SET sql = replace(sql, '" +
                    std::string(c.declared) + "', '" + c.name + " " + type + "') WHERE name = '" + c.table +
                    "'; PRAGMA writable_schema = OFF");
  d.what = std::string("sql: ") + c.table + "." + c.name + " declared '" + type + "' (NOT NULL dropped)";
  if (rng.next() & 1) {  // values stored under the new rules, or NULLs now allowed
    const std::string value = (rng.next() & 1) ? c.name : "NULL";
    d.steps.push_back(std::string("UPDATE ") + c.table + " SET " + c.name + " = " + value + " WHERE rowid % 2 = 1");
    d.what += std::string(", then ") + c.name + " = " + value + " in odd rows";
  }
  return d;
}

Damage blob_length(Rng& rng) {
  const bool partition = rng.next() & 1;
  const std::string table = partition ? "point_partition" : (rng.next() & 1) ? "point_set" : "point_order";
  const std::string column = table == "point_set" ? "points" : "permutation";
  const std::string row = table == "point_set" ? "set_id" : table == "point_order" ? "order_id" : "partition_id";
  const size_t rows = table == "point_set"     ? count_of(kSets)
                      : table == "point_order" ? count_of(kOrders)
                                               : count_of(kPartitions);
  const std::string id = std::to_string(1 + below(rng, rows));
  const std::string k = std::to_string(1 + below(rng, 40));
  const std::string values[] = {
      "substr(" + column + ", 1, length(" + column + ") - " + k + ")",
      column + " || randomblob(" + k + ")",
      "zeroblob(" + k + ")",
      "x''",
      "CAST(" + column + " AS TEXT)",
      "length(" + column + ")",
      "substr(" + column + ", " + k + ")",
  };
  const std::string& v = pick(rng, values);
  return {{"UPDATE " + table + " SET " + column + " = " + v + " WHERE " + row + " = " + id},
          "sql: " + table + " " + row + " " + id + ": " + column + " = " + v};
}

// One coordinate of a set replaced by an edge value (8 little-endian bytes).
Damage coordinate(Rng& rng) {
  const struct {
    const char *hex, *name;
  } values[] = {
      {"000000000000F87F", "NaN"},       {"000000000000F07F", "+inf"}, {"000000000000F0FF", "-inf"},
      {"000000000000F03F", "1.0"},       {"0000000000000080", "-0.0"}, {"0100000000000000", "denormal"},
      {"FFFFFFFFFFFFEF3F", "1 - 2^-53"}, {"000000000000F0BF", "-1.0"}, {"0000000000000040", "2.0"},
      {"FFFFFFFFFFFFFF7F", "a NaN"},     {"9A9999999999B9BF", "-0.1"}, {"0000000000000000", "0.0"},
  };
  const int s = any_set(rng);
  const auto& v = pick(rng, values);
  const uint64_t c = below(rng, 2 * uint64_t{kSets[s].n});
  const std::string at = std::to_string(8 * c);
  return {{"UPDATE point_set SET points = substr(points, 1, " + at + ") || x'" + v.hex + "' || substr(points, " +
           std::to_string(8 * c + 9) + ")" + set_where(s)},
          "sql: " + set_name(s) + ": coordinate " + std::to_string(c) + " = " + v.name};
}

// A row copied under other params (the UNIQUE key), ranked above, equal to or
// below the original.
Damage duplicate_row(Rng& rng) {
  const char* ranks[] = {"delta_avg + 0.01", "delta_avg", "delta_avg - 0.01", "'high'", "NULL"};
  const std::string rank = pick(rng, ranks);
  switch (below(rng, 3)) {
    case 0: {
      const int s = any_set(rng);
      return {{"INSERT INTO point_set (method, n, seed, params, generator_version, passes, stop_reason, seconds,"
               " created_at, d_min, delta_min, d_avg, delta_avg, points) SELECT method, n, seed, params || 'dup',"
               " generator_version, passes, stop_reason, seconds, created_at, d_min, delta_min, d_avg, " +
               rank + ", " + ((rng.next() & 1) ? "points" : "randomblob(length(points))") + " FROM point_set" +
               set_where(s)},
              "sql: " + set_name(s) + " duplicated, delta_avg " + rank};
    }
    case 1: {
      const uint64_t p = 1 + below(rng, count_of(kPartitions));
      return {{"INSERT INTO point_partition (set_id, k, method, params, generator_version, seconds, created_at,"
               " subset_delta_min_min, subset_delta_min_mean, subset_delta_avg_min, subset_delta_avg_mean,"
               " permutation) SELECT set_id, k, method, params || 'dup', generator_version, seconds, created_at,"
               " subset_delta_min_min + 1, subset_delta_min_mean, subset_delta_avg_min, subset_delta_avg_mean,"
               " substr(permutation, 5) || substr(permutation, 1, 4) FROM point_partition WHERE partition_id = " +
               std::to_string(p)},
              "sql: partition " + std::to_string(p) + " duplicated, rotated, ranked first"};
    }
    default: {
      const uint64_t o = 1 + below(rng, count_of(kOrders));
      return {{"INSERT INTO point_order (set_id, method, params, generator_version, seconds, created_at,"
               " worst_prefix_delta_min, worst_prefix_delta_avg, permutation) SELECT set_id, method, params || 'dup',"
               " generator_version, seconds, created_at, worst_prefix_delta_min + 1, worst_prefix_delta_avg,"
               " zeroblob(length(permutation)) FROM point_order WHERE order_id = " +
               std::to_string(o)},
              "sql: order " + std::to_string(o) + " duplicated with a zeroed permutation, ranked first"};
    }
  }
}

Damage size_or_seed(Rng& rng) {
  const int s = any_set(rng);
  const std::string n = std::to_string(kSets[s].n);
  const std::string sizes[] = {n + " * 2",    n + " / 2",          "0",          "1",
                               "-" + n,       "4294967296 + " + n, "2147483648", "9223372036854775807",
                               "'" + n + "'", n + " + 0.5",        "3",          "'abc'"};
  const std::string seeds[] = {"-1", "9223372036854775807", "'abc'", "1.5", "0", "x'00'"};
  const bool size = rng.next() & 1;
  const std::string v = size ? pick(rng, sizes) : pick(rng, seeds);
  const std::string column = size ? "n" : "seed";
  return {{"UPDATE point_set SET " + column + " = " + v + set_where(s)},
          "sql: " + set_name(s) + ": " + column + " = " + v};
}

Damage method_name(Rng& rng) {
  const char* values[] = {"''",
                          "'fpo-'",
                          "'fpo-global' || char(0) || 'x'",
                          "CAST(x'66706f2dff' AS TEXT)",
                          "CAST(x'c0af' AS TEXT)",
                          "'fpo-' || hex(zeroblob(600))",
                          "'FPO-GLOBAL'",
                          "42",
                          "x'66706f2d676c6f62616c'",
                          "'fpo-glob%'",
                          "'greedy,refined'"};
  const char* tables[] = {"point_set", "point_partition", "point_order"};
  const std::string table = pick(rng, tables);
  const std::string v = pick(rng, values);
  const std::string where = (rng.next() & 1) ? " WHERE rowid % 2 = 0" : "";
  return {{"UPDATE " + table + " SET method = " + v + where}, "sql: " + table + " method = " + v + where};
}

Damage partition(Rng& rng) {
  const uint64_t p = 1 + below(rng, count_of(kPartitions));
  const std::string values[] = {"k = 0",
                                "k = 1",
                                "k = 3",
                                "k = 5",
                                "k = 2048",
                                "k = -4",
                                "k = 4294967300",
                                "k = 'four'",
                                "k = 4.5",
                                "set_id = 999",
                                "set_id = NULL",
                                "permutation = x'ffffffff'",
                                "permutation = substr(permutation, 5, 4) || substr(permutation, 5)",
                                "permutation = zeroblob(length(permutation))",
                                "subset_delta_min_min = 'best'"};
  const std::string& v = pick(rng, values);
  return {{"UPDATE point_partition SET " + v + " WHERE partition_id = " + std::to_string(p)},
          "sql: partition " + std::to_string(p) + ": " + v};
}

Damage order(Rng& rng) {
  const uint64_t o = 1 + below(rng, count_of(kOrders));
  const std::string values[] = {"set_id = 999",
                                "set_id = (SELECT set_id FROM point_set WHERE n = 16 LIMIT 1)",
                                "permutation = x'00000000'",
                                "permutation = substr(permutation, 5, 4) || substr(permutation, 5)",
                                "permutation = zeroblob(length(permutation))",
                                "permutation = randomblob(length(permutation))",
                                "worst_prefix_delta_min = 'worst'",
                                "method = NULL"};
  const std::string& v = pick(rng, values);
  return {{"UPDATE point_order SET " + v + " WHERE order_id = " + std::to_string(o)},
          "sql: order " + std::to_string(o) + ": " + v};
}

Damage schema(Rng& rng) {
  const char* values[] = {
      "PRAGMA user_version = 0",
      "PRAGMA user_version = 1",
      "PRAGMA user_version = 2",
      "PRAGMA user_version = 3",
      "PRAGMA user_version = 5",
      "PRAGMA user_version = -1",
      "PRAGMA application_id = 0",
      "PRAGMA application_id = 1179668309",
      "DROP TABLE point_order",
      "DROP TABLE store_info",
      "DROP INDEX point_set_by_n",
      "DROP INDEX point_partition_by_set",
      "DELETE FROM point_set WHERE n = 64",
      "DELETE FROM point_set",
      "DELETE FROM point_partition",
      "DROP VIEW set_quality; CREATE VIEW set_quality AS SELECT CAST(x'ff' AS TEXT) AS method",
      "CREATE TABLE point_set_extra (x); INSERT INTO point_set_extra VALUES (x'ff')",
      "UPDATE point_set SET delta_avg = 'best' WHERE rowid % 3 = 0",
  };
  const std::string v = pick(rng, values);
  return {{v}, "sql: " + v};
}

Damage sql_damage(Rng& rng) {
  switch (below(rng, 10)) {
    case 0:
      return column_type(rng);
    case 1:
      return blob_length(rng);
    case 2:
      return coordinate(rng);
    case 3:
      return duplicate_row(rng);
    case 4:
      return size_or_seed(rng);
    case 5:
      return method_name(rng);
    case 6:
      return partition(rng);
    case 7:
      return order(rng);
    case 8:
      return schema(rng);
    default:
      return coordinate(rng);
  }
}

// Runs each step on its own connection, checks off (damage must get in);
// a step SQLite refuses is noted in the description, the case still written.
std::string run_steps(const std::string& path, const std::vector<std::string>& steps) {
  std::string refused;
  for (const std::string& step : steps) {
    sqlite3* db = nullptr;
    if (sqlite3_open(path.c_str(), &db) != SQLITE_OK) {
      sqlite3_close(db);
      throw std::runtime_error("cannot open " + path);
    }
    char* err = nullptr;
    // No fsync: a test file (the journal mode MEMORY is not kept in the file).
    const std::string sql =
        "PRAGMA synchronous = OFF; PRAGMA journal_mode = MEMORY; PRAGMA ignore_check_constraints = ON;"
        " PRAGMA foreign_keys = OFF; " +
        step;
    if (sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &err) != SQLITE_OK)
      refused += std::string(" (SQLite refused a step: ") + (err ? err : "?") + ")";
    sqlite3_free(err);
    sqlite3_close(db);
  }
  return refused;
}

std::string one_line(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  return s;
}

}  // namespace

std::string case_name(uint32_t index) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "case-%04u", index);
  return buf;
}

void write_base_store(const std::string& path) {
  std::filesystem::remove(path);
  fpo_rt::StoreBuilder b(path);
  b.exec("BEGIN");
  b.exec("INSERT INTO store_info (key, value) VALUES ('created_by', 'fpo damaged corpus')");
  std::vector<int64_t> ids;
  for (const BaseSet& s : kSets)
    ids.push_back(b.add_set(fpo_rt::SetRow{s.method, s.n, s.seed, 0.8 + 0.01 * static_cast<double>(s.seed)}));
  uint64_t salt = 1;
  for (const BasePartition& p : kPartitions) {
    const double worst = 0.5 + 0.01 * static_cast<double>(salt);
    b.add_partition(ids[p.set], p.k, p.method, worst, fpo_rt::permutation_for(kSets[p.set].n, salt));
    ++salt;
  }
  for (const BaseOrder& o : kOrders) {
    const double worst = 0.4 + 0.01 * static_cast<double>(salt);
    b.add_order(ids[o.set], o.method, worst, fpo_rt::permutation_for(kSets[o.set].n, salt));
    ++salt;
  }
  b.exec("COMMIT");
}

std::string write_case(const std::string& base_path, uint64_t seed, uint32_t index, const std::string& path) {
  Rng rng{seed * 0x9e3779b97f4a7c15ULL ^ (uint64_t{index} << 20) ^ 0x5bd1e995u};
  rng.next();
  std::filesystem::copy_file(base_path, path, std::filesystem::copy_options::overwrite_existing);
  std::string what;
  const uint64_t kind = below(rng, 20);
  if (kind >= 7) {  // SQL damage, one to three at once in the last kinds
    const int rounds = kind >= 18 ? 2 + static_cast<int>(below(rng, 2)) : 1;
    for (int r = 0; r < rounds; ++r) {
      const Damage d = sql_damage(rng);
      what += (what.empty() ? "" : "; ") + d.what + run_steps(path, d.steps);
    }
  }
  if (kind < 7 || kind == 19) {  // damage to the bytes, alone or after SQL
    std::string bytes = read_bytes(path);
    what += (what.empty() ? "" : "; ") + damage_bytes(rng, bytes);
    write_bytes(path, bytes);
  }
  return one_line(case_name(index) + " (seed " + std::to_string(seed) + "): " + what);
}

void write_corpus(const std::string& dir, uint32_t count, uint64_t seed) {
  std::filesystem::create_directories(dir);
  const std::string base = dir + "/base.fpo";
  write_base_store(base);
  for (uint32_t i = 0; i < count; ++i) {
    const std::string stem = dir + "/" + case_name(i);
    write_bytes(stem + ".txt", write_case(base, seed, i, stem + ".fpo") + "\n");
  }
}

}  // namespace fpo_corpus
