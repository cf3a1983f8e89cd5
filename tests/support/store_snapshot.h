// SPDX-License-Identifier: MIT
// Everything a store holds about its sets and partitions, keyed by what
// identifies them (not by row id), so two stores made by different runs
// compare equal exactly when they hold the same sets with identical BLOBs.
#pragma once

#include <sqlite3.h>

#include <map>
#include <string>
#include <tuple>

namespace fpo_test {

// (method, n, seed, params) -> points BLOB and statistics; partitions are
// keyed by the set's key plus k and partition method.
struct StoreSnapshot {
  std::map<std::string, std::string> sets;
  std::map<std::string, std::string> partitions;
  std::string integrity;  // PRAGMA integrity_check
  bool operator==(const StoreSnapshot& o) const { return sets == o.sets && partitions == o.partitions; }
};

// `recover`: open read-write, as a writer would, so SQLite can roll a killed
// writer's WAL back or forward (a read-only connection cannot).
inline StoreSnapshot snapshot_store(const std::string& path, bool recover = false) {
  StoreSnapshot snapshot;
  sqlite3* db = nullptr;
  if (sqlite3_open_v2(path.c_str(), &db, recover ? SQLITE_OPEN_READWRITE : SQLITE_OPEN_READONLY, nullptr) !=
      SQLITE_OK) {
    sqlite3_close(db);
    snapshot.integrity = "cannot open";
    return snapshot;
  }
  auto each_row = [&](const char* sql, auto&& on_row) {
    sqlite3_stmt* stmt = nullptr;
    if (sqlite3_prepare_v2(db, sql, -1, &stmt, nullptr) != SQLITE_OK) return;
    while (sqlite3_step(stmt) == SQLITE_ROW) on_row(stmt);
    sqlite3_finalize(stmt);
  };
  auto text = [](sqlite3_stmt* stmt, int column) {
    const void* bytes = sqlite3_column_blob(stmt, column);
    return bytes ? std::string(static_cast<const char*>(bytes),
                               static_cast<std::size_t>(sqlite3_column_bytes(stmt, column)))
                 : std::string();
  };
  each_row(
      "SELECT method || '|' || n || '|' || seed || '|' || params, points, "
      "d_min || '|' || delta_min || '|' || d_avg || '|' || delta_avg || '|' || passes || '|' || stop_reason "
      "FROM point_set",
      [&](sqlite3_stmt* s) { snapshot.sets[text(s, 0)] = text(s, 1) + "#" + text(s, 2); });
  each_row(
      "SELECT s.method || '|' || s.n || '|' || s.seed || '|' || s.params || '|' || p.k || '|' || p.method, "
      "p.permutation FROM point_partition p JOIN point_set s USING (set_id)",
      [&](sqlite3_stmt* s) { snapshot.partitions[text(s, 0)] = text(s, 1); });
  each_row("PRAGMA integrity_check", [&](sqlite3_stmt* s) { snapshot.integrity += text(s, 0); });
  sqlite3_close(db);
  return snapshot;
}

}  // namespace fpo_test
