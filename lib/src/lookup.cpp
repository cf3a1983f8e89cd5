// SPDX-License-Identifier: MIT
// Looking sets up: the cache first, then SQLite; counting and nearest n.
#include <sqlite3.h>

#include <cctype>
#include <memory>
#include <string>

#include "decode.h"
#include "set.h"
#include "sql.h"
#include "store.h"

namespace {

using fpo::internal::from_sqlite;
using fpo::internal::StatementUse;
using fpo::internal::store_fail;

// "n = 300" or "n = 300 and method 'fpo-global'".
std::string what(uint32_t n, const char* method) {
  std::string s = "n = " + std::to_string(n);
  if (method != nullptr) s += std::string(" and method '") + method + "'";
  return s;
}

int sqlite_fail(const fpo_store* store, int rc) {
  return store_fail(store, from_sqlite(rc), std::string("SQLite: ") + sqlite3_errmsg(store->db));
}

// Steps a one-row statement; on success the row is available to the caller.
int step_row(const fpo_store* store, sqlite3_stmt* stmt) {
  const int rc = sqlite3_step(stmt);
  return rc == SQLITE_ROW ? FPO_OK : sqlite_fail(store, rc == SQLITE_DONE ? SQLITE_INTERNAL : rc);
}

int count_locked(const fpo_store* store, const char* method, uint32_t n, uint32_t* out) {
  StatementUse use(store->count_stmt);
  use.bind(1, n);
  use.bind(2, method);
  if (const int rc = step_row(store, use.get())) return rc;
  *out = static_cast<uint32_t>(sqlite3_column_int64(use.get(), 0));
  return FPO_OK;
}

// A stored n read by min() or max(): NULL (no such n) reads as 0. An n
// outside 2..UINT32_MAX, or not an integer, breaks the schema (a damaged
// store): report it, never hand out a truncated n.
int stored_n(const fpo_store* store, sqlite3_stmt* stmt, int col, uint32_t* out) {
  *out = 0;
  const int type = sqlite3_column_type(stmt, col);
  if (type == SQLITE_NULL) return FPO_OK;
  const long long stored = sqlite3_column_int64(stmt, col);
  if (type != SQLITE_INTEGER || stored < 2 || stored > static_cast<long long>(UINT32_MAX)) {
    const unsigned char* text = sqlite3_column_text(stmt, col);
    return store_fail(store, FPO_CORRUPT,
                      std::string("a set with n = ") + (text ? reinterpret_cast<const char*>(text) : "?") +
                          " (the format allows the integers 2 to 4294967295)");
  }
  *out = static_cast<uint32_t>(stored);
  return FPO_OK;
}

int nearest_locked(const fpo_store* store, const char* method, uint32_t n, uint32_t* below, uint32_t* above) {
  StatementUse use(store->nearest_stmt);
  use.bind(1, n);
  use.bind(2, method);
  if (const int rc = step_row(store, use.get())) return rc;
  if (const int rc = stored_n(store, use.get(), 0, below)) return rc;
  return stored_n(store, use.get(), 1, above);
}

int seed_index_missing(const fpo_store* store, const char* method, uint32_t n, uint32_t count, uint32_t seed_index) {
  return store_fail(store, FPO_NOT_FOUND,
                    "only " + std::to_string(count) + (count == 1 ? " set" : " sets") + " with " + what(n, method) +
                        "; seed index " + std::to_string(seed_index) + " requested");
}

// The count (read from the index point_set_by_n) says the seed index is
// stored but the lookup found no set: the index and the table disagree, which
// only damage does (SQLite checks neither against the other when reading).
int index_disagrees(const fpo_store* store, const char* method, uint32_t n, uint32_t count, uint32_t seed_index) {
  return store_fail(store, FPO_CORRUPT,
                    "the store counts " + std::to_string(count) + (count == 1 ? " seed" : " seeds") + " of " +
                        what(n, method) + " but holds no set at seed index " + std::to_string(seed_index) +
                        ": its index and its table disagree");
}

int n_missing(const fpo_store* store, const char* method, uint32_t n, uint32_t below, uint32_t above,
              bool wanted_above) {
  std::string nearest;
  if (below != 0) nearest = std::to_string(below) + " below";
  if (below != 0 && above != 0) nearest += ", ";
  if (above != 0) nearest += std::to_string(above) + " above";
  std::string detail = below != 0 || above != 0
                           ? "nearest stored: " + nearest
                           : (method ? "the store holds no sets of that method" : "the store holds no FPO sets");
  if (wanted_above) detail += "; none above to use";
  return store_fail(store, FPO_NOT_FOUND, "no set with " + what(n, method) + " (" + detail + ")");
}

// The statements find a row through an index but read its columns from the
// table; damage can make the two disagree on a name. A row whose name is not
// the one asked for (method NULL: any FPO method, "fpo-" as SQL's LIKE
// 'fpo-%' matches it: ASCII case ignored) is corrupt, never served.
bool name_matches(const std::string& stored, const char* wanted, bool fpo_prefix_when_null) {
  if (wanted != nullptr) return stored == wanted;
  if (!fpo_prefix_when_null) return true;
  static const char prefix[] = "fpo-";
  if (stored.size() < 4) return false;
  for (size_t i = 0; i < 4; ++i)
    if (std::tolower(static_cast<unsigned char>(stored[i])) != prefix[i]) return false;
  return true;
}

int name_disagrees(const fpo_store* store, const std::string& where, const char* what, const std::string& stored,
                   const char* wanted) {
  const std::string asked = wanted != nullptr ? "'" + std::string(wanted) + "'" : "an FPO method ('fpo-...')";
  return store_fail(store, FPO_CORRUPT,
                    where + ": its table row has " + what + " '" + stored + "' but the lookup asked for " + asked +
                        ": the store's index and its table disagree");
}

// Decodes the current row of the find statement into a new set of `method`
// (NULL: any FPO method).
int read_set(const fpo_store* store, sqlite3_stmt* stmt, uint32_t n, const char* method,
             std::unique_ptr<fpo_set>& out) {
  const long long set_id = sqlite3_column_int64(stmt, 0);
  const std::string where = "set " + std::to_string(set_id) + " (n = " + std::to_string(n) + ")";

  const long long seed = sqlite3_column_int64(stmt, 1);
  if (seed < 0) return store_fail(store, FPO_CORRUPT, where + ": negative seed " + std::to_string(seed));

  auto set = std::make_unique<fpo_set>();
  set->set_id = set_id;
  set->seed = static_cast<uint64_t>(seed);
  if (const std::string bad = fpo::internal::read_name(stmt, 2, set->method); !bad.empty())
    return sqlite3_errcode(store->db) == SQLITE_NOMEM ? store_fail(store, FPO_OUT_OF_MEMORY, "out of memory")
                                                      : store_fail(store, FPO_CORRUPT, where + ": method " + bad);
  if (!name_matches(set->method, method, true)) return name_disagrees(store, where, "method", set->method, method);

  if (sqlite3_column_type(stmt, 3) != SQLITE_BLOB)
    return store_fail(store, FPO_CORRUPT, where + ": points is not a BLOB");
  const auto* blob = static_cast<const unsigned char*>(sqlite3_column_blob(stmt, 3));
  const auto bytes = static_cast<size_t>(sqlite3_column_bytes(stmt, 3));
  if (blob == nullptr && bytes > 0)  // SQLite ran out of memory
    return store_fail(store, FPO_OUT_OF_MEMORY, "out of memory");
  const std::string error = fpo::internal::decode_points(blob, bytes, n, set->points, set->points_f32);
  if (!error.empty()) return store_fail(store, FPO_CORRUPT, where + ": " + error);
  out = std::move(set);
  return FPO_OK;
}

// "k = 2 (greedy), k = 4 (greedy, refined)", or "" when the set has none.
std::string partitions_of(const fpo_store* store, int64_t set_id) {
  StatementUse use(store->partitions_stmt);
  use.bind(1, set_id);
  std::string list;
  long long last_k = -1;
  while (sqlite3_step(use.get()) == SQLITE_ROW) {
    const long long k = sqlite3_column_int64(use.get(), 0);
    const unsigned char* m = sqlite3_column_text(use.get(), 1);
    const std::string method = m ? reinterpret_cast<const char*>(m) : "";
    if (k != last_k) {
      if (!list.empty()) list += "), ";
      list += "k = " + std::to_string(k) + " (" + method;
      last_k = k;
    } else {
      list += ", " + method;
    }
  }
  return list.empty() ? list : list + ")";
}

// Replaces the set's points by their order in the chosen partition into k.
int attach_partition(const fpo_store* store, fpo_set& set, uint32_t k, const char* partition_method) {
  const uint32_t n = static_cast<uint32_t>(set.points.size() / 2);
  const std::string into = "no partition into k = " + std::to_string(k) + " subsets" +
                           (partition_method ? std::string(" by '") + partition_method + "'" : std::string());
  if (!store->has_partitions)
    return store_fail(
        store, FPO_PARTITION_NOT_FOUND,
        into + ": a schema version " + std::to_string(store->schema_version) + " store has no partitions");
  if (n % k != 0)
    return store_fail(store, FPO_PARTITION_NOT_FOUND,
                      into + ": " + std::to_string(k) + " does not divide n = " + std::to_string(n));

  const std::string where =
      "set " + std::to_string(set.set_id) + " (n = " + std::to_string(n) + ", seed " + std::to_string(set.seed) + ")";
  StatementUse use(store->partition_stmt);
  use.bind(1, set.set_id);
  use.bind(2, k);
  use.bind(3, partition_method);
  const int rc = sqlite3_step(use.get());
  if (rc == SQLITE_DONE) {
    const std::string has = partitions_of(store, set.set_id);
    return store_fail(store, FPO_PARTITION_NOT_FOUND,
                      where + " has " + into + (has.empty() ? " (it has no partitions)" : " (it has " + has + ")"));
  }
  if (rc != SQLITE_ROW) return sqlite_fail(store, rc);

  const long long partition_id = sqlite3_column_int64(use.get(), 0);
  const std::string pwhere = where + ", partition " + std::to_string(partition_id) + ": ";
  if (const std::string bad = fpo::internal::read_name(use.get(), 1, set.partition_method); !bad.empty())
    return sqlite3_errcode(store->db) == SQLITE_NOMEM ? store_fail(store, FPO_OUT_OF_MEMORY, "out of memory")
                                                      : store_fail(store, FPO_CORRUPT, pwhere + "method " + bad);
  if (!name_matches(set.partition_method, partition_method, false))
    return name_disagrees(store, where + ", partition " + std::to_string(partition_id), "partition method",
                          set.partition_method, partition_method);
  if (sqlite3_column_type(use.get(), 2) != SQLITE_BLOB)
    return store_fail(store, FPO_CORRUPT, pwhere + "permutation is not a BLOB");
  const auto* blob = static_cast<const unsigned char*>(sqlite3_column_blob(use.get(), 2));
  const auto bytes = static_cast<size_t>(sqlite3_column_bytes(use.get(), 2));
  if (blob == nullptr && bytes > 0) return store_fail(store, FPO_OUT_OF_MEMORY, "out of memory");
  const std::string error = fpo::internal::decode_permutation(blob, bytes, n, set.permutation);
  if (!error.empty()) return store_fail(store, FPO_CORRUPT, pwhere + error);

  std::vector<double> points(set.points.size());
  std::vector<float> points_f32(set.points_f32.size());
  for (size_t i = 0; i < n; ++i) {
    const size_t from = set.permutation[i];
    points[2 * i] = set.points[2 * from];
    points[2 * i + 1] = set.points[2 * from + 1];
    points_f32[2 * i] = set.points_f32[2 * from];
    points_f32[2 * i + 1] = set.points_f32[2 * from + 1];
  }
  set.points.swap(points);
  set.points_f32.swap(points_f32);
  set.k = k;
  return FPO_OK;
}

// Runs the find statement for n; FPO_OK with `out` empty means no such row.
int find_row(const fpo_store* store, const fpo_query& q, uint32_t n, std::unique_ptr<fpo_set>& out) {
  StatementUse use(store->find_stmt);
  use.bind(1, n);
  use.bind(2, q.method);
  use.bind(3, q.seed_index);
  const int rc = sqlite3_step(use.get());
  if (rc == SQLITE_ROW) return read_set(store, use.get(), n, q.method, out);
  return rc == SQLITE_DONE ? FPO_OK : sqlite_fail(store, rc);
}

// The set of (n, method, seed index) in its best nested order of q.order_method.
int find_nested(const fpo_store* store, const fpo_query& q, uint32_t n, std::unique_ptr<fpo_set>& out) {
  StatementUse use(store->nested_stmt);
  use.bind(1, n);
  use.bind(2, q.method);
  use.bind(3, q.seed_index);
  use.bind(4, q.order_method);
  const int rc = sqlite3_step(use.get());
  if (rc == SQLITE_DONE) return FPO_OK;
  if (rc != SQLITE_ROW) return sqlite_fail(store, rc);
  if (const int read = read_set(store, use.get(), n, q.method, out)) return read;
  const std::string where = "set " + std::to_string(out->set_id) + " (n = " + std::to_string(n) + "), nested order: ";
  if (const std::string bad = fpo::internal::read_name(use.get(), 4, out->order_method); !bad.empty())
    return sqlite3_errcode(store->db) == SQLITE_NOMEM ? store_fail(store, FPO_OUT_OF_MEMORY, "out of memory")
                                                      : store_fail(store, FPO_CORRUPT, where + "method " + bad);
  if (!name_matches(out->order_method, q.order_method, false))
    return name_disagrees(store, "set " + std::to_string(out->set_id) + " (n = " + std::to_string(n) + ")",
                          "order method", out->order_method, q.order_method);
  if (sqlite3_column_type(use.get(), 5) != SQLITE_BLOB)
    return store_fail(store, FPO_CORRUPT, where + "permutation is not a BLOB");
  const auto* blob = static_cast<const unsigned char*>(sqlite3_column_blob(use.get(), 5));
  const auto bytes = static_cast<size_t>(sqlite3_column_bytes(use.get(), 5));
  if (blob == nullptr && bytes > 0) return store_fail(store, FPO_OUT_OF_MEMORY, "out of memory");
  std::vector<uint32_t> order;
  const std::string error = fpo::internal::decode_permutation(blob, bytes, n, order);
  if (!error.empty()) return store_fail(store, FPO_CORRUPT, where + error);
  out->order_id = sqlite3_column_int64(use.get(), 6);
  std::vector<double> points(out->points.size());
  std::vector<float> points_f32(out->points_f32.size());
  for (size_t i = 0; i < n; ++i) {
    const size_t from = order[i];
    points[2 * i] = out->points[2 * from];
    points[2 * i + 1] = out->points[2 * from + 1];
    points_f32[2 * i] = out->points_f32[2 * from];
    points_f32[2 * i + 1] = out->points_f32[2 * from + 1];
  }
  out->points.swap(points);
  out->points_f32.swap(points_f32);
  return FPO_OK;
}

int lookup_nested_locked(const fpo_store* store, const fpo_query& q, std::unique_ptr<fpo_set>& out) {
  const std::string by = q.order_method ? std::string(" by '") + q.order_method + "'" : "";
  if (!store->has_orders)
    return store_fail(store, FPO_ORDER_NOT_FOUND,
                      "no nested order" + by + ": a schema version " + std::to_string(store->schema_version) +
                          " store has no nested orders");
  if (const int rc = find_nested(store, q, q.n, out)) return rc;
  if (out) return FPO_OK;
  if (q.missing_n == FPO_MISSING_N_NEAREST_ABOVE) {
    StatementUse use(store->nested_above_stmt);
    use.bind(1, q.n);
    use.bind(2, q.method);
    use.bind(4, q.order_method);
    if (const int rc = step_row(store, use.get())) return rc;
    uint32_t above = 0;
    if (const int rc = stored_n(store, use.get(), 0, &above)) return rc;
    if (above != 0) {
      if (const int rc = find_nested(store, q, above, out)) return rc;
      if (out) return FPO_OK;
    }
  }
  return store_fail(store, FPO_ORDER_NOT_FOUND,
                    "no nested order" + by + " of a set with " + what(q.n, q.method) + " at seed index " +
                        std::to_string(q.seed_index) +
                        (q.missing_n == FPO_MISSING_N_NEAREST_ABOVE ? " (nor of a larger n)" : "") +
                        "; make one with fpo order or fpo generate --progressive");
}

int lookup_locked(const fpo_store* store, const fpo_query& q, std::unique_ptr<fpo_set>& out) {
  if (q.nested) return lookup_nested_locked(store, q, out);
  uint32_t n = q.n;
  if (const int rc = find_row(store, q, n, out)) return rc;
  if (!out) {
    uint32_t count = 0;
    if (const int rc = count_locked(store, q.method, n, &count)) return rc;
    if (count > q.seed_index) return index_disagrees(store, q.method, n, count, q.seed_index);
    if (count > 0) return seed_index_missing(store, q.method, n, count, q.seed_index);
    uint32_t below = 0, above = 0;
    if (const int rc = nearest_locked(store, q.method, n, &below, &above)) return rc;
    const bool use_above = q.missing_n == FPO_MISSING_N_NEAREST_ABOVE;
    if (!use_above || above == 0) return n_missing(store, q.method, n, below, above, use_above);
    n = above;
    if (const int rc = find_row(store, q, n, out)) return rc;
    if (!out) {
      if (const int rc = count_locked(store, q.method, n, &count)) return rc;
      if (count > q.seed_index) return index_disagrees(store, q.method, n, count, q.seed_index);
      return seed_index_missing(store, q.method, n, count, q.seed_index);
    }
  }
  const uint32_t k = q.subset_count == 0 ? 1 : q.subset_count;
  if (k > 1) return attach_partition(store, *out, k, q.partition_method);
  return FPO_OK;
}

}  // namespace

extern "C" void fpo_query_init(fpo_query* out_query, uint32_t n) {
  if (out_query == nullptr) return;
  *out_query = fpo_query{};
  out_query->n = n;
  out_query->subset_count = 1;
  out_query->missing_n = FPO_MISSING_N_FAIL;
}

extern "C" int fpo_store_lookup(fpo_store* store, const fpo_query* query, fpo_set** out_set) {
  if (out_set != nullptr) *out_set = nullptr;
  if (store == nullptr) return FPO_INVALID_HANDLE;
  if (query == nullptr || out_set == nullptr)
    return fpo::internal::invalid_argument(
        store, query == nullptr ? "fpo_store_lookup: query is NULL" : "fpo_store_lookup: out_set is NULL");
  if (query->missing_n != FPO_MISSING_N_FAIL && query->missing_n != FPO_MISSING_N_NEAREST_ABOVE)
    return fpo::internal::invalid_argument(store, "fpo_store_lookup: unknown missing_n policy");
  if (query->nested && query->subset_count > 1)
    return fpo::internal::invalid_argument(store, "fpo_store_lookup: a nested order needs k = 1");
  return fpo::internal::guarded(
      [&]() -> int {
        const fpo::internal::CacheKey key(*query);
        if (fpo_set* hit = store->cache.find(key)) {
          *out_set = hit;
          return FPO_OK;
        }
        return fpo::internal::with_db_locked(store, [&]() -> int {
          std::unique_ptr<fpo_set> set;
          if (const int rc = lookup_locked(store, *query, set)) return rc;
          store->cache.insert(key, set.get());
          *out_set = set.release();
          return FPO_OK;
        });
      },
      [&](int code, const char* message) { return store_fail(store, code, message); });
}

extern "C" int fpo_store_find(fpo_store* store, const char* method, uint32_t n, uint32_t seed_index,
                              fpo_set** out_set) {
  fpo_query query;
  fpo_query_init(&query, n);
  query.method = method;
  query.seed_index = seed_index;
  return fpo_store_lookup(store, &query, out_set);
}

extern "C" int fpo_store_count(fpo_store* store, const char* method, uint32_t n, uint32_t* out_count) {
  if (out_count != nullptr) *out_count = 0;
  if (store == nullptr) return FPO_INVALID_HANDLE;
  if (out_count == nullptr) return fpo::internal::invalid_argument(store, "fpo_store_count: out_count is NULL");
  return fpo::internal::with_db_locked(store, [&] { return count_locked(store, method, n, out_count); });
}

extern "C" int fpo_store_nearest(fpo_store* store, const char* method, uint32_t n, uint32_t* out_below,
                                 uint32_t* out_above) {
  if (out_below != nullptr) *out_below = 0;
  if (out_above != nullptr) *out_above = 0;
  if (store == nullptr) return FPO_INVALID_HANDLE;
  if (out_below == nullptr || out_above == nullptr)
    return fpo::internal::invalid_argument(store, "fpo_store_nearest: an output is NULL");
  return fpo::internal::with_db_locked(store, [&] { return nearest_locked(store, method, n, out_below, out_above); });
}
