// SPDX-License-Identifier: MIT
// The open store behind an fpo_store handle.
#ifndef FPO_SRC_STORE_H
#define FPO_SRC_STORE_H

#include <mutex>
#include <string>

#include "cache.h"
#include "internal.h"

struct sqlite3;
struct sqlite3_stmt;

// Locks: `db_mutex` guards the connection and its statements (SQLite runs
// with SQLITE_OPEN_NOMUTEX: we serialize), the cache has its own lock, and
// `error_mutex` guards `errmsg`. The error lock is innermost, the cache lock
// may be taken under the db lock, never the other way round.
struct fpo_store {
  explicit fpo_store(size_t cache_bytes) : cache(cache_bytes) {}

  sqlite3* db = nullptr;
  sqlite3_stmt* find_stmt = nullptr;          // the chosen set of (n, method, index)
  sqlite3_stmt* count_stmt = nullptr;         // distinct seeds of (n, method)
  sqlite3_stmt* nearest_stmt = nullptr;       // stored n just below/above
  sqlite3_stmt* partition_stmt = nullptr;     // the chosen partition of (set, k, method)
  sqlite3_stmt* partitions_stmt = nullptr;    // every (k, method) of a set, for messages
  sqlite3_stmt* nested_stmt = nullptr;        // the chosen nested order of (n, method, index)
  sqlite3_stmt* nested_above_stmt = nullptr;  // the smallest larger n with a nested order
  std::string path;
  int schema_version = 0;
  bool has_partitions = false;  // schema version >= 2
  bool has_orders = false;      // schema version >= 4

  mutable std::mutex db_mutex;
  fpo::internal::SetCache cache;
  mutable std::mutex error_mutex;
  mutable std::string errmsg;
};

namespace fpo::internal {

// Records a store failure (any lock but error_mutex may be held). Returns
// `code`. Never throws.
int store_fail(const fpo_store* store, int code, const std::string& message) noexcept;

// Runs `body` with the connection locked; exceptions become codes with a
// message on the store.
template <class Body>
int with_db_locked(const fpo_store* store, Body&& body) noexcept {
  return guarded(
      [&]() -> int {
        std::lock_guard<std::mutex> lock(store->db_mutex);
        return body();
      },
      [&](int code, const char* message) { return store_fail(store, code, message); });
}

// Records FPO_INVALID_ARGUMENT with `message` on the store.
inline int invalid_argument(const fpo_store* store, const char* message) noexcept {
  return guarded([&] { return store_fail(store, FPO_INVALID_ARGUMENT, message); },
                 [](int code, const char*) { return code; });
}

}  // namespace fpo::internal

#endif  // FPO_SRC_STORE_H
