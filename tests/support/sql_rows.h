// SPDX-License-Identifier: MIT
// Plain SQL on a store, for tests that check what a command wrote without
// going through the code under test: rows as text, one value, statements.
#pragma once

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <cstdio>
#include <string>
#include <vector>

namespace fpo_test {

using Rows = std::vector<std::vector<std::string>>;

// Every row of `sql` on the store at `path`, opened read-only, each column as
// text: BLOBs as their raw bytes, REALs with 17 significant digits (lossless),
// NULL as "". No rows when the store cannot be opened or the query fails.
inline Rows query(const std::string& path, const std::string& sql) {
  sqlite3* db = nullptr;
  Rows rows;
  if (sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
    sqlite3_close(db);
    return rows;
  }
  sqlite3_stmt* stmt = nullptr;
  if (sqlite3_prepare_v2(db, sql.c_str(), -1, &stmt, nullptr) == SQLITE_OK) {
    while (sqlite3_step(stmt) == SQLITE_ROW) {
      std::vector<std::string> row;
      for (int c = 0; c < sqlite3_column_count(stmt); ++c) {
        if (sqlite3_column_type(stmt, c) == SQLITE_FLOAT) {
          char text[32];
          std::snprintf(text, sizeof text, "%.17g", sqlite3_column_double(stmt, c));
          row.emplace_back(text);
          continue;
        }
        const auto* data = static_cast<const char*>(sqlite3_column_blob(stmt, c));
        row.emplace_back(data ? std::string(data, static_cast<std::size_t>(sqlite3_column_bytes(stmt, c))) : "");
      }
      rows.push_back(std::move(row));
    }
  }
  sqlite3_finalize(stmt);
  sqlite3_close(db);
  return rows;
}

// The first column of the first row of `sql` as a number; -1 without a row.
inline double query_double(const std::string& path, const std::string& sql) {
  sqlite3* db = nullptr;
  sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr);
  sqlite3_stmt* stmt = nullptr;
  sqlite3_prepare_v2(db, sql.c_str(), -1, &stmt, nullptr);
  const double value = stmt && sqlite3_step(stmt) == SQLITE_ROW ? sqlite3_column_double(stmt, 0) : -1;
  sqlite3_finalize(stmt);
  sqlite3_close(db);
  return value;
}

// Runs `sql` (one or more statements) on the store read-write, e.g. to damage
// or age it; a failure fails the test.
inline void execute(const std::string& path, const std::string& sql) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  char* error = nullptr;
  EXPECT_EQ(sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &error), SQLITE_OK) << (error ? error : "");
  sqlite3_free(error);
  sqlite3_close(db);
}

}  // namespace fpo_test
