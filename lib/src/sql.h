// SPDX-License-Identifier: MIT
// The SQL the runtime runs, and a guard for shared prepared statements.
#ifndef FPO_SRC_SQL_H
#define FPO_SRC_SQL_H

#include <sqlite3.h>

#include <cstdint>
#include <string>

#include "decode.h"

namespace fpo::internal {

// A stored name (a method) of column `col`: into `out`, returning "", or
// why it breaks the format (not text, NULL, empty, a NUL inside, not UTF-8). A name
// SQLite could not allocate reads as NULL: the caller checks for SQLITE_NOMEM.
inline std::string read_name(sqlite3_stmt* stmt, int col, std::string& out) {
  const int type = sqlite3_column_type(stmt, col);
  if (type != SQLITE_TEXT && type != SQLITE_NULL) return "is not text";
  const unsigned char* text = sqlite3_column_text(stmt, col);
  const auto bytes = static_cast<size_t>(sqlite3_column_bytes(stmt, col));
  std::string error = name_error(text, bytes);
  if (error.empty()) out.assign(reinterpret_cast<const char*>(text), bytes);
  return error;
}

// Parameter ?2 selects the set method: any FPO method when NULL.
#define FPO_METHOD_FILTER "(CASE WHEN ?2 IS NULL THEN method LIKE 'fpo-%' ELSE method = ?2 END)"

// The set at seed index ?3 of (n ?1, method ?2): one best set per seed. Only
// the chosen row's BLOB is read: the candidates are ranked on set_id, seed
// and delta_avg alone (the point_set_by_n index covers them).
inline constexpr char kFindSql[] =
    "SELECT set_id, seed, method, points FROM point_set WHERE set_id = ("
    " SELECT set_id FROM ("
    "  SELECT set_id, seed, row_number() OVER ("
    "   PARTITION BY seed ORDER BY delta_avg DESC, set_id ASC) AS rank_in_seed"
    "  FROM point_set WHERE n = ?1 AND " FPO_METHOD_FILTER
    ")"
    " WHERE rank_in_seed = 1 ORDER BY seed LIMIT 1 OFFSET ?3)";

inline constexpr char kCountSql[] = "SELECT count(DISTINCT seed) FROM point_set WHERE n = ?1 AND " FPO_METHOD_FILTER;

inline constexpr char kNearestSql[] = "SELECT (SELECT max(n) FROM point_set WHERE n < ?1 AND " FPO_METHOD_FILTER
                                      "),"
                                      "       (SELECT min(n) FROM point_set WHERE n > ?1 AND " FPO_METHOD_FILTER ")";

// The nested order at seed index ?3 of (n ?1, set method ?2, order method ?4
// NULL: any): one best order per seed, by its worst prefix; the set's columns
// as kFindSql, then the order's method, permutation and order_id.
inline constexpr char kNestedSql[] =
    "SELECT s.set_id, s.seed, s.method, s.points, o.method, o.permutation, o.order_id"
    " FROM point_order AS o JOIN point_set AS s USING (set_id) WHERE o.order_id = ("
    " SELECT order_id FROM ("
    "  SELECT o.order_id, s.seed, row_number() OVER ("
    "   PARTITION BY s.seed ORDER BY o.worst_prefix_delta_min DESC, o.order_id ASC) AS rank_in_seed"
    "  FROM point_order AS o JOIN point_set AS s USING (set_id)"
    "  WHERE s.n = ?1 AND (CASE WHEN ?2 IS NULL THEN s.method LIKE 'fpo-%' ELSE s.method = ?2 END)"
    "   AND (?4 IS NULL OR o.method = ?4))"
    " WHERE rank_in_seed = 1 ORDER BY seed LIMIT 1 OFFSET ?3)";

// The smallest n above ?1 with a nested order (same filters as kNestedSql).
inline constexpr char kNestedAboveSql[] =
    "SELECT min(s.n) FROM point_order AS o JOIN point_set AS s USING (set_id)"
    " WHERE s.n > ?1 AND (CASE WHEN ?2 IS NULL THEN s.method LIKE 'fpo-%' ELSE s.method = ?2 END)"
    " AND (?4 IS NULL OR o.method = ?4)";

#undef FPO_METHOD_FILTER

// The partition of set ?1 into ?2 subsets by method ?3 (NULL: any), the one
// with the best worst subset first.
inline constexpr char kPartitionSql[] =
    "SELECT partition_id, method, permutation FROM point_partition"
    " WHERE set_id = ?1 AND k = ?2 AND (?3 IS NULL OR method = ?3)"
    " ORDER BY subset_delta_min_min DESC, partition_id ASC LIMIT 1";

// Every (k, method) set ?1 has, for the message of a missing partition.
inline constexpr char kPartitionsOfSetSql[] =
    "SELECT k, method FROM point_partition WHERE set_id = ?1"
    " GROUP BY k, method ORDER BY k, method";

// The catalogue: plain sets, then (schema version 2) partitions. NOT INDEXED:
// the names come from the tables' rows, which lookups hand out (an index may
// hold other bytes in a damaged store; the catalogue checks its counts
// against the index lookups search, see catalog.cpp).
inline constexpr char kCatalogSetsSql[] =
    "SELECT method, n, count(DISTINCT seed) FROM point_set NOT INDEXED GROUP BY method, n";
inline constexpr char kCatalogPartitionsSql[] =
    "SELECT s.method, s.n, p.k, count(DISTINCT s.seed), group_concat(DISTINCT p.method)"
    " FROM point_partition AS p NOT INDEXED CROSS JOIN point_set AS s NOT INDEXED ON s.set_id = p.set_id"
    " GROUP BY s.method, s.n, p.k";
inline constexpr char kPartitionMethodsSql[] = "SELECT DISTINCT method FROM point_partition NOT INDEXED";

// Resets a shared statement on every exit path so the next use starts clean.
class StatementUse {
 public:
  explicit StatementUse(sqlite3_stmt* stmt) noexcept : stmt_(stmt) {}
  ~StatementUse() {
    sqlite3_reset(stmt_);
    sqlite3_clear_bindings(stmt_);
  }
  StatementUse(const StatementUse&) = delete;
  StatementUse& operator=(const StatementUse&) = delete;

  sqlite3_stmt* get() const noexcept { return stmt_; }
  void bind(int i, int64_t v) noexcept { sqlite3_bind_int64(stmt_, i, v); }
  // The text must outlive the use (it is not copied).
  void bind(int i, const char* text) noexcept {
    if (text != nullptr)
      sqlite3_bind_text(stmt_, i, text, -1, SQLITE_STATIC);
    else
      sqlite3_bind_null(stmt_, i);
  }

 private:
  sqlite3_stmt* stmt_;
};

}  // namespace fpo::internal

#endif  // FPO_SRC_SQL_H
