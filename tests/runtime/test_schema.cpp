// SPDX-License-Identifier: MIT
// data-schema/schema.sql agrees with fpo.h and builds the documented objects.
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <cctype>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <string>

#include "fpo/fpo.h"

namespace {

std::string schema_text() {
  std::ifstream in(FPO_SCHEMA_SQL_PATH, std::ios::binary);
  EXPECT_TRUE(in.good()) << "cannot read " << FPO_SCHEMA_SQL_PATH;
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// The integer set by a line "PRAGMA <name> = <value>;" (-1 if absent). Parsed
// by hand: GCC's -Wmaybe-uninitialized misfires on <regex> in sanitizer builds.
long long pragma_value(const std::string& sql, const std::string& name) {
  std::istringstream lines(sql);
  std::string line;
  while (std::getline(lines, line)) {
    std::istringstream words(line);
    std::string pragma, key, eq, value;
    if (!(words >> pragma >> key >> eq >> value)) continue;
    for (char& c : pragma) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    if (pragma != "PRAGMA" || key != name || eq != "=" || value.empty() || value.back() != ';') continue;
    value.pop_back();
    if (!value.empty() && value.find_first_not_of("0123456789") == std::string::npos) return std::stoll(value);
  }
  return -1;
}

struct Db {
  sqlite3* db = nullptr;
  Db() { EXPECT_EQ(sqlite3_open(":memory:", &db), SQLITE_OK); }
  ~Db() { sqlite3_close(db); }
  int exec(const std::string& sql, std::string* err = nullptr) {
    char* msg = nullptr;
    const int rc = sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &msg);
    if (err) *err = msg ? msg : "";
    sqlite3_free(msg);
    return rc;
  }
  long long single(const std::string& sql) {
    sqlite3_stmt* st = nullptr;
    EXPECT_EQ(sqlite3_prepare_v2(db, sql.c_str(), -1, &st, nullptr), SQLITE_OK) << sql;
    long long v = -1;
    if (sqlite3_step(st) == SQLITE_ROW) v = sqlite3_column_int64(st, 0);
    sqlite3_finalize(st);
    return v;
  }
  std::set<std::string> columns(const std::string& table) {
    std::set<std::string> names;
    sqlite3_stmt* st = nullptr;
    const std::string sql = "SELECT name FROM pragma_table_info('" + table + "')";
    EXPECT_EQ(sqlite3_prepare_v2(db, sql.c_str(), -1, &st, nullptr), SQLITE_OK);
    while (sqlite3_step(st) == SQLITE_ROW) names.insert(reinterpret_cast<const char*>(sqlite3_column_text(st, 0)));
    sqlite3_finalize(st);
    return names;
  }
};

}  // namespace

TEST(Schema, PragmaLinesMatchTheHeader) {
  const std::string sql = schema_text();
  EXPECT_EQ(pragma_value(sql, "application_id"), FPO_STORE_APPLICATION_ID);
  EXPECT_EQ(pragma_value(sql, "user_version"), FPO_STORE_SCHEMA_VERSION);
}

TEST(Schema, AppliesToAnEmptyDatabase) {
  Db db;
  std::string err;
  ASSERT_EQ(db.exec(schema_text(), &err), SQLITE_OK) << err;
  EXPECT_EQ(db.single("PRAGMA application_id"), FPO_STORE_APPLICATION_ID);
  EXPECT_EQ(db.single("PRAGMA user_version"), FPO_STORE_SCHEMA_VERSION);
  for (const char* table : {"store_info", "point_set", "point_partition", "partition_subset"})
    EXPECT_EQ(db.single(std::string("SELECT count(*) FROM sqlite_master WHERE type = 'table'"
                                    " AND name = '") +
                        table + "'"),
              1)
        << table;
}

TEST(Schema, ViewsExistWithTheirColumns) {
  Db db;
  ASSERT_EQ(db.exec(schema_text()), SQLITE_OK);
  for (const char* view : {"set_quality", "quality_summary", "partition_quality", "partition_summary"})
    EXPECT_EQ(db.single(std::string("SELECT count(*) FROM sqlite_master WHERE type = 'view'"
                                    " AND name = '") +
                        view + "'"),
              1)
        << view;
  const std::set<std::string> cols = db.columns("set_quality");
  for (const char* c : {"set_id", "method", "n", "seed", "passes", "delta_min", "delta_avg", "seconds"})
    EXPECT_EQ(cols.count(c), 1u) << "set_quality lacks " << c;
  const std::set<std::string> summary = db.columns("quality_summary");
  for (const char* c : {"method", "n"}) EXPECT_EQ(summary.count(c), 1u) << "quality_summary lacks " << c;
  // Both views run on an empty store.
  EXPECT_EQ(db.single("SELECT count(*) FROM set_quality"), 0);
  EXPECT_EQ(db.single("SELECT count(*) FROM quality_summary"), 0);
}

// The BLOB length rule the runtime relies on is enforced at insert time too.
TEST(Schema, PointsBlobLengthIsChecked) {
  Db db;
  ASSERT_EQ(db.exec(schema_text()), SQLITE_OK);
  const std::string insert =
      "INSERT INTO point_set (method, n, seed, params, generator_version, passes, stop_reason,"
      " seconds, created_at, points, d_min, delta_min, d_avg, delta_avg) VALUES"
      " ('fpo-global', 2, ";
  const std::string rest = ", 0, 0, 0, 0)";
  const auto row = [&](int seed, int bytes) {
    return insert + std::to_string(seed) + ", '{}', 'test', 0, 'converged', 0, '2024-01-01T00:00:00Z', zeroblob(" +
           std::to_string(bytes) + ")" + rest;
  };
  EXPECT_EQ(db.exec(row(0, 32)), SQLITE_OK);
  EXPECT_EQ(db.exec(row(1, 31)), SQLITE_CONSTRAINT);  // a distinct seed: not the UNIQUE rule
  EXPECT_EQ(db.exec(row(2, 48)), SQLITE_CONSTRAINT);
}
