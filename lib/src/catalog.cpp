// SPDX-License-Identifier: MIT
// The catalogue: what a store holds, per (method, n, k).
#include <sqlite3.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <deque>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include "sql.h"
#include "store.h"

// A snapshot owning its strings; a deque keeps their addresses stable.
struct fpo_catalog {
  std::vector<fpo_catalog_entry> entries;
  std::deque<std::string> strings;

  const char* keep(std::string s) { return strings.emplace_back(std::move(s)).c_str(); }
};

namespace {

using fpo::internal::store_fail;

std::string text(sqlite3_stmt* stmt, int col) {
  const unsigned char* t = sqlite3_column_text(stmt, col);
  return t ? reinterpret_cast<const char*>(t) : "";
}

uint32_t count_column(sqlite3_stmt* stmt, int col) {
  const long long v = sqlite3_column_int64(stmt, col);
  return v < 0 ? 0 : v > UINT32_MAX ? UINT32_MAX : static_cast<uint32_t>(v);
}

// group_concat's order is unspecified: sort "refined,greedy" to "greedy,refined".
std::string sorted_list(const std::string& list) {
  std::vector<std::string> parts;
  size_t start = 0;
  while (start <= list.size() && !list.empty()) {
    const size_t comma = std::min(list.find(',', start), list.size());
    parts.push_back(list.substr(start, comma - start));
    start = comma + 1;
  }
  std::sort(parts.begin(), parts.end());
  std::string out;
  for (const std::string& p : parts) out += (out.empty() ? "" : ",") + p;
  return out;
}

// A stored n or k, which the format bounds to 2..UINT32_MAX; false for a row
// of a damaged store (never truncated into another size).
bool size_column(sqlite3_stmt* stmt, int col, uint32_t& out) {
  const long long v = sqlite3_column_int64(stmt, col);
  if (sqlite3_column_type(stmt, col) != SQLITE_INTEGER || v < 2 || v > static_cast<long long>(UINT32_MAX)) return false;
  out = static_cast<uint32_t>(v);
  return true;
}

// A method name of column 0 that lookups would refuse as corrupt (NULL, a
// NUL inside, not UTF-8) makes the catalogue corrupt too: it never lists a
// name the API cannot hand out whole.
int method_column(const fpo_store* store, sqlite3_stmt* stmt, const char* what, std::string& out) {
  const std::string bad = fpo::internal::read_name(stmt, 0, out);
  if (bad.empty()) return FPO_OK;
  if (sqlite3_errcode(store->db) == SQLITE_NOMEM) return store_fail(store, FPO_OUT_OF_MEMORY, "out of memory");
  return store_fail(store, FPO_CORRUPT, std::string("catalogue: ") + what + " whose method " + bad);
}

// Every partition method: the catalogue's list of them is one concatenated
// string, so each name is checked on its own first.
int check_partition_methods(const fpo_store* store) {
  sqlite3_stmt* raw = nullptr;
  int rc = sqlite3_prepare_v2(store->db, fpo::internal::kPartitionMethodsSql, -1, &raw, nullptr);
  std::unique_ptr<sqlite3_stmt, int (*)(sqlite3_stmt*)> stmt(raw, sqlite3_finalize);
  std::string name;
  while (rc == SQLITE_OK || rc == SQLITE_ROW) {
    if ((rc = sqlite3_step(raw)) != SQLITE_ROW) break;
    if (const int bad = method_column(store, raw, "a partition", name)) return bad;
  }
  if (rc == SQLITE_DONE) return FPO_OK;
  return store_fail(store, fpo::internal::from_sqlite(rc),
                    std::string("catalogue: SQLite: ") + sqlite3_errmsg(store->db));
}

// Appends one entry per row of `sql`: method, n, [k], seeds, [methods]. A
// partition whose k does not divide n is left out: no lookup serves it
// (they answer FPO_PARTITION_NOT_FOUND for that k).
int read_rows(const fpo_store* store, const char* sql, bool partitions, fpo_catalog& cat) {
  sqlite3_stmt* raw = nullptr;
  int rc = sqlite3_prepare_v2(store->db, sql, -1, &raw, nullptr);
  std::unique_ptr<sqlite3_stmt, int (*)(sqlite3_stmt*)> stmt(raw, sqlite3_finalize);
  std::string method;
  while (rc == SQLITE_OK || rc == SQLITE_ROW) {
    if ((rc = sqlite3_step(raw)) != SQLITE_ROW) break;
    fpo_catalog_entry e{};
    if (const int bad = method_column(store, raw, partitions ? "a partitioned set" : "a set", method)) return bad;
    if (!size_column(raw, 1, e.n))
      return store_fail(store, FPO_CORRUPT,
                        "catalogue: a set with n = " + text(raw, 1) + " (the format allows 2 to 4294967295)");
    e.subset_count = 1;
    if (partitions && !size_column(raw, 2, e.subset_count))
      return store_fail(store, FPO_CORRUPT,
                        "catalogue: a partition with k = " + text(raw, 2) + " (the format allows 2 to 4294967295)");
    if (e.n % e.subset_count != 0) continue;
    e.method = cat.keep(method);
    e.seed_count = count_column(raw, partitions ? 3 : 2);
    e.partition_methods = cat.keep(partitions ? sorted_list(text(raw, 4)) : "");
    cat.entries.push_back(e);
  }
  if (rc == SQLITE_DONE) return FPO_OK;
  return store_fail(store, fpo::internal::from_sqlite(rc),
                    std::string("catalogue: SQLite: ") + sqlite3_errmsg(store->db));
}

// Each plain entry (read from the table) against the count lookups read from
// the index point_set_by_n: a difference means the index and the table
// disagree (only damage does that), and a listed name would not be served.
int check_against_index(const fpo_store* store, const fpo_catalog& cat) {
  for (const fpo_catalog_entry& e : cat.entries) {
    if (e.subset_count != 1) continue;
    fpo::internal::StatementUse use(store->count_stmt);
    use.bind(1, e.n);
    use.bind(2, e.method);
    const int rc = sqlite3_step(use.get());
    if (rc != SQLITE_ROW)
      return store_fail(store, fpo::internal::from_sqlite(rc == SQLITE_DONE ? SQLITE_INTERNAL : rc),
                        std::string("catalogue: SQLite: ") + sqlite3_errmsg(store->db));
    const uint32_t indexed = count_column(use.get(), 0);
    if (indexed != e.seed_count)
      return store_fail(store, FPO_CORRUPT,
                        "catalogue: the table holds " + std::to_string(e.seed_count) + " seeds of method '" + e.method +
                            "' at n = " + std::to_string(e.n) + ", its index " + std::to_string(indexed) +
                            ": the store's index and its table disagree");
  }
  return FPO_OK;
}

}  // namespace

extern "C" int fpo_store_catalog(fpo_store* store, fpo_catalog** out_catalog) {
  if (out_catalog != nullptr) *out_catalog = nullptr;
  if (store == nullptr) return FPO_INVALID_HANDLE;
  if (out_catalog == nullptr) return fpo::internal::invalid_argument(store, "fpo_store_catalog: out_catalog is NULL");
  return fpo::internal::with_db_locked(store, [&]() -> int {
    auto cat = std::make_unique<fpo_catalog>();
    if (const int rc = read_rows(store, fpo::internal::kCatalogSetsSql, false, *cat)) return rc;
    if (const int rc = check_against_index(store, *cat)) return rc;
    if (store->has_partitions) {
      if (const int rc = check_partition_methods(store)) return rc;
      if (const int rc = read_rows(store, fpo::internal::kCatalogPartitionsSql, true, *cat)) return rc;
    }
    std::sort(cat->entries.begin(), cat->entries.end(), [](const fpo_catalog_entry& a, const fpo_catalog_entry& b) {
      const int m = std::strcmp(a.method, b.method);
      return m != 0 ? m < 0 : std::tie(a.n, a.subset_count) < std::tie(b.n, b.subset_count);
    });
    *out_catalog = cat.release();
    return FPO_OK;
  });
}

extern "C" void fpo_catalog_destroy(fpo_catalog* catalog) { delete catalog; }

// The deprecated old name.
extern "C" void fpo_catalog_release(fpo_catalog* catalog) { delete catalog; }

extern "C" size_t fpo_catalog_size(const fpo_catalog* catalog) {
  return catalog != nullptr ? catalog->entries.size() : 0;
}

extern "C" const fpo_catalog_entry* fpo_catalog_entry_at(const fpo_catalog* catalog, size_t i) {
  return catalog != nullptr && i < catalog->entries.size() ? &catalog->entries[i] : nullptr;
}
