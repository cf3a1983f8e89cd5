// SPDX-License-Identifier: GPL-3.0-or-later
// RAII for SQLite statements, with errors as exceptions (generator side only:
// the runtime library never throws).
#pragma once

#include <sqlite3.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

namespace fpo::gen {

class SqliteError : public std::runtime_error {
 public:
  SqliteError(const std::string& what, int code) : std::runtime_error(what), code_(code) {}
  int code() const { return code_; }

 private:
  int code_;
};

[[noreturn]] void throw_sqlite(sqlite3* db, int rc, std::string_view context);

// Runs SQL text without results.
void exec_sql(sqlite3* db, const char* sql, std::string_view context);

// BEGIN IMMEDIATE now, ROLLBACK unless commit() ran: a failure never leaves
// half a write behind.
class Transaction {
 public:
  explicit Transaction(sqlite3* db) : db_(db) { exec_sql(db, "BEGIN IMMEDIATE", "starting a transaction"); }
  ~Transaction() {
    if (db_) sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
  }
  void commit() {
    exec_sql(db_, "COMMIT", "committing");
    db_ = nullptr;
  }
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;

 private:
  sqlite3* db_;
};

class Statement {
 public:
  Statement(sqlite3* db, std::string_view sql);
  ~Statement() { sqlite3_finalize(stmt_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  Statement& bind(int index, std::int64_t value);
  Statement& bind(int index, double value);
  Statement& bind(int index, std::string_view text);
  Statement& bind_blob(int index, const void* data, std::size_t size);

  // Advances; true while a row is available.
  bool step();
  void reset() { sqlite3_reset(stmt_); }

  std::int64_t int64(int column) const { return sqlite3_column_int64(stmt_, column); }
  double real(int column) const { return sqlite3_column_double(stmt_, column); }
  std::string text(int column) const;
  std::string_view blob(int column) const;

 private:
  sqlite3* db_;
  sqlite3_stmt* stmt_ = nullptr;
};

}  // namespace fpo::gen
