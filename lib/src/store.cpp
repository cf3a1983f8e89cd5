// SPDX-License-Identifier: MIT
// Opening and checking a store, and closing it.
#include "store.h"

#include <sqlite3.h>

#include <cctype>
#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <system_error>

#include "shared/fpo_file_uri.h"
#include "shared/store_identity.h"
#include "sql.h"

namespace {

using fpo::internal::from_sqlite;
namespace sql = fpo::internal;

// A failure of fpo_store_open(): its code and message.
struct OpenError {
  int code;
  std::string message;
};

std::string quoted(const std::string& path) { return "'" + path + "'"; }

// The store's read-only URI (fpo_file_uri.h encodes the path).
std::string file_uri(const std::string& path, int flags) {
  std::string uri = fpo::detail::file_uri(path) + "?mode=ro";
  if (flags & FPO_OPEN_IMMUTABLE) uri += "&immutable=1";
  return uri;
}

// Why `path` cannot be read, or "" if it can. SQLite alone would only say
// "unable to open database file", and it happily opens a directory.
std::string unreadable_reason(const std::string& path) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (!std::filesystem::exists(status)) return "no such file";
  if (std::filesystem::is_directory(status)) return "is a directory";
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) return errno == EACCES ? "permission denied" : "the file cannot be read";
  std::fclose(f);
  return "";
}

// Whether `journal` is a hot rollback journal by SQLite's own test: it exists,
// is not empty and its first byte is not zero (a committed journal in PERSIST
// mode has its header zeroed). One we cannot read counts as hot.
bool hot_journal(const std::string& journal) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(journal, ec);
  if (ec || size == 0) return false;
  std::FILE* f = std::fopen(journal.c_str(), "rb");
  if (f == nullptr) return true;
  const int first = std::fgetc(f);
  std::fclose(f);
  return first != 0;
}

// FPO_OPEN_IMMUTABLE makes SQLite take the file for the whole store: it
// neither rolls back a hot journal nor reads a -wal file, and would serve a
// half-written file (read as corrupt, or wrong sets) or miss the sets only
// the -wal holds. Either file beside the store is refused as FPO_BUSY, as a
// read-only opener refuses a hot journal.
void check_file_is_whole_store(const std::string& path) {
  if (hot_journal(path + "-journal"))
    throw OpenError{FPO_BUSY, quoted(path) +
                                  " was left mid-write by a writer that stopped (a hot journal beside it, which "
                                  "FPO_OPEN_IMMUTABLE cannot roll back); any fpo command that writes, e.g. fpo "
                                  "upgrade, recovers it"};
  std::error_code ec;
  const auto wal_size = std::filesystem::file_size(path + "-wal", ec);
  if (!ec && wal_size > 0)
    throw OpenError{FPO_BUSY, quoted(path) +
                                  " has commits in its -wal file, which FPO_OPEN_IMMUTABLE does not read; open it "
                                  "without FPO_OPEN_IMMUTABLE, or make it one file with fpo upgrade"};
}

OpenError open_failure(sqlite3* db, int rc, const std::string& path);

// A single-value query at open time; its SQLite error becomes an OpenError.
long long query_int(sqlite3* db, const char* sql, const std::string& path) {
  sqlite3_stmt* stmt = nullptr;
  int rc = sqlite3_prepare_v2(db, sql, -1, &stmt, nullptr);
  std::unique_ptr<sqlite3_stmt, int (*)(sqlite3_stmt*)> guard(stmt, sqlite3_finalize);
  if (rc == SQLITE_OK) {
    rc = sqlite3_step(stmt);
    if (rc == SQLITE_ROW) return sqlite3_column_int64(stmt, 0);
    if (rc == SQLITE_DONE) return 0;  // "no row" reads as 0 for the callers' checks
  }
  throw open_failure(db, rc, path);
}

// What a failed read at open time means for the caller.
OpenError open_failure(sqlite3* db, int rc, const std::string& path) {
  const int code = from_sqlite(rc);
  if (code == FPO_NOT_A_STORE)
    return OpenError{code, quoted(path) + " is not an fpo-tiles store: not an SQLite database"};
  if (code == FPO_BUSY)
    return OpenError{
        code, quoted(path) + " is being written: " + sqlite3_errmsg(db) + " for longer than the busy timeout; retry"};
  if ((rc & 0xff) == SQLITE_READONLY)  // a hot journal a read-only opener cannot roll back
    return OpenError{FPO_BUSY, quoted(path) + " was left mid-write by a writer that stopped (" + sqlite3_errmsg(db) +
                                   "); any fpo command that writes, e.g. fpo upgrade, recovers it"};
  // Only reads of the header and sqlite_master run here: an SQLite error is a
  // file SQLite cannot read as a database of ours ("unsupported file format").
  if (code == FPO_INTERNAL && (rc & 0xff) == SQLITE_ERROR)
    return OpenError{FPO_CORRUPT, quoted(path) + " cannot be read as an fpo-tiles store: " + sqlite3_errmsg(db)};
  return OpenError{code, quoted(path) + ": " + sqlite3_errmsg(db)};
}

// A file shorter than its header says was cut: SQLite would read the missing
// bytes as zeros and might serve what was lost as data. Runs inside the open's
// read transaction, after its first read: the shared lock (or WAL snapshot)
// it holds keeps writers from changing the file's length or journal mode
// between the page count and the size, so a store being written is never
// mistaken for a cut one. (A WAL file may hold pages the main file lacks;
// then the check is left to SQLite.)
void check_length(sqlite3* db, const std::string& path) {
  const long long pages = query_int(db, "PRAGMA page_count", path);
  const long long page_size = query_int(db, "PRAGMA page_size", path);
  std::error_code ec;
  if (std::filesystem::exists(path + "-wal", ec)) return;
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) return;
  const auto expected = static_cast<unsigned long long>(pages) * static_cast<unsigned long long>(page_size);
  if (pages > 0 && expected > size)
    throw OpenError{FPO_CORRUPT, quoted(path) + " is truncated: " + std::to_string(size) + " bytes, its header says " +
                                     std::to_string(pages) + " pages of " + std::to_string(page_size)};
}

// Runs `sql` at open time; its SQLite error becomes an OpenError.
void exec_open(sqlite3* db, const char* sql, const std::string& path) {
  const int rc = sqlite3_exec(db, sql, nullptr, nullptr, nullptr);
  if (rc != SQLITE_OK) throw open_failure(db, rc, path);
}

// SQLite's type affinity of a declared column type (its five rules, in order).
char affinity_of(std::string declared) {
  for (char& c : declared) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  const auto has = [&](const char* word) { return declared.find(word) != std::string::npos; };
  if (has("INT")) return 'i';
  if (has("CHAR") || has("CLOB") || has("TEXT")) return 't';
  if (declared.empty() || has("BLOB")) return 'b';
  if (has("REAL") || has("FLOA") || has("DOUB")) return 'r';
  return 'n';
}

// A column a lookup or the catalogue reads, with the affinity the format
// declares for it (i INTEGER, t TEXT, r REAL, b BLOB), from a schema version on.
struct ReadColumn {
  const char* table;
  const char* column;
  char affinity;
  int since_version;
};

constexpr ReadColumn kReadColumns[] = {
    {"point_set", "set_id", 'i', 1},
    {"point_set", "method", 't', 1},
    {"point_set", "n", 'i', 1},
    {"point_set", "seed", 'i', 1},
    {"point_set", "delta_avg", 'r', 1},
    {"point_set", "points", 'b', 1},
    {"point_partition", "partition_id", 'i', 2},
    {"point_partition", "set_id", 'i', 2},
    {"point_partition", "k", 'i', 2},
    {"point_partition", "method", 't', 2},
    {"point_partition", "subset_delta_min_min", 'r', 2},
    {"point_partition", "permutation", 'b', 2},
    {"point_order", "order_id", 'i', 4},
    {"point_order", "set_id", 'i', 4},
    {"point_order", "method", 't', 4},
    {"point_order", "worst_prefix_delta_min", 'r', 4},
    {"point_order", "permutation", 'b', 4},
};

// A column whose declared type was changed (e.g. n declared TEXT through
// writable_schema) makes SQLite compare and convert its values by other
// rules: lookups would miss stored sets or find wrong ones. Such a schema
// breaks the format. (A column that is missing is left to prepare(), below.)
void check_column_types(sqlite3* db, const std::string& path, int version) {
  sqlite3_stmt* raw = nullptr;
  int rc = sqlite3_prepare_v2(db, "SELECT type FROM pragma_table_info(?1) WHERE name = ?2", -1, &raw, nullptr);
  std::unique_ptr<sqlite3_stmt, int (*)(sqlite3_stmt*)> stmt(raw, sqlite3_finalize);
  if (rc != SQLITE_OK) throw open_failure(db, rc, path);
  for (const ReadColumn& c : kReadColumns) {
    if (version < c.since_version) continue;
    sqlite3_reset(raw);
    sqlite3_bind_text(raw, 1, c.table, -1, SQLITE_STATIC);
    sqlite3_bind_text(raw, 2, c.column, -1, SQLITE_STATIC);
    rc = sqlite3_step(raw);
    if (rc == SQLITE_DONE) continue;
    if (rc != SQLITE_ROW) throw open_failure(db, rc, path);
    const unsigned char* type = sqlite3_column_text(raw, 0);
    const std::string declared = type ? reinterpret_cast<const char*>(type) : "";
    if (affinity_of(declared) != c.affinity)
      throw OpenError{FPO_CORRUPT, quoted(path) + ": column " + c.table + "." + c.column + " is declared '" + declared +
                                       "', which the format does not allow"};
  }
}

sqlite3_stmt* prepare(sqlite3* db, const char* sql, const std::string& path) {
  sqlite3_stmt* stmt = nullptr;
  const int rc = sqlite3_prepare_v3(db, sql, -1, SQLITE_PREPARE_PERSISTENT, &stmt, nullptr);
  if (rc != SQLITE_OK) {
    // A store of a supported version whose tables lack what we query.
    const int code = from_sqlite(rc);
    throw OpenError{code == FPO_INTERNAL ? FPO_CORRUPT : code,
                    quoted(path) + ": the store's tables do not match its schema version (" + sqlite3_errmsg(db) + ")"};
  }
  return stmt;
}

void close_store(fpo_store* store) noexcept {
  for (sqlite3_stmt* stmt : {store->find_stmt, store->count_stmt, store->nearest_stmt, store->partition_stmt,
                             store->partitions_stmt, store->nested_stmt, store->nested_above_stmt})
    sqlite3_finalize(stmt);
  sqlite3_close_v2(store->db);
  delete store;
}

struct StoreCloser {
  void operator()(fpo_store* store) const noexcept { close_store(store); }
};

// The store's application id and schema version (shared/store_identity.h
// words each refusal as the generator does). Returns the version.
int check_identity(sqlite3* db, const std::string& path) {
  using fpo::detail::StoreIdentity;
  const long long app_id = query_int(db, "PRAGMA application_id", path);
  // Read before the tables are: another version may have other tables.
  const long long version = query_int(db, "PRAGMA user_version", path);
  const StoreIdentity identity = fpo::detail::store_identity(app_id, version);
  if (identity != StoreIdentity::ours)
    throw OpenError{identity == StoreIdentity::foreign ? FPO_NOT_A_STORE : FPO_UNSUPPORTED_VERSION,
                    quoted(path) + " " + fpo::detail::store_identity_problem(app_id, version, "this library")};
  return static_cast<int>(version);
}

// Every table the version defines, even those lookups do not read: a store
// missing one was damaged or hand-edited, and its other contents are suspect.
void check_tables(sqlite3* db, const std::string& path, int version) {
  if (query_int(db, "SELECT count(*) FROM sqlite_master WHERE type = 'table' AND name = 'point_set'", path) != 1)
    throw OpenError{FPO_NOT_A_STORE, quoted(path) + " is not an fpo-tiles store (no point_set table)"};
  const char* const tables[] = {"store_info",       "point_partition",  "partition_subset",
                                "spectrum_summary", "zoneplate_result", "point_order",
                                "order_prefix",     "screen_keys",      "screen_keys_set"};
  const size_t version_tables = version >= 5 ? 9u : version >= 4 ? 7u : version >= 3 ? 5u : version >= 2 ? 3u : 1u;
  for (size_t i = 0; i < version_tables; ++i) {
    const std::string sql =
        std::string("SELECT count(*) FROM sqlite_master WHERE type = 'table' AND name = '") + tables[i] + "'";
    if (query_int(db, sql.c_str(), path) != 1)
      throw OpenError{FPO_CORRUPT, quoted(path) + ": schema version " + std::to_string(version) +
                                       " store without its " + tables[i] + " table"};
  }
}

// Preparing checks the tables and columns the lookups need.
void prepare_lookups(fpo_store* store) {
  const std::string& path = store->path;
  store->find_stmt = prepare(store->db, sql::kFindSql, path);
  store->count_stmt = prepare(store->db, sql::kCountSql, path);
  store->nearest_stmt = prepare(store->db, sql::kNearestSql, path);
  store->has_partitions = store->schema_version >= 2;
  if (store->has_partitions) {
    store->partition_stmt = prepare(store->db, sql::kPartitionSql, path);
    store->partitions_stmt = prepare(store->db, sql::kPartitionsOfSetSql, path);
  }
  store->has_orders = store->schema_version >= 4;
  if (store->has_orders) {
    store->nested_stmt = prepare(store->db, sql::kNestedSql, path);
    store->nested_above_stmt = prepare(store->db, sql::kNestedAboveSql, path);
  }
}

// Opens and checks; throws OpenError (or std::bad_alloc) on failure.
std::unique_ptr<fpo_store, StoreCloser> open_checked(const std::string& path, const fpo_open_options& options) {
  const std::string reason = unreadable_reason(path);
  if (!reason.empty()) throw OpenError{FPO_CANNOT_OPEN, "cannot open " + quoted(path) + ": " + reason};

  if (options.flags & FPO_OPEN_IMMUTABLE) check_file_is_whole_store(path);

  std::unique_ptr<fpo_store, StoreCloser> store(new fpo_store(options.cache_bytes));
  store->path = path;
  // The store's mutex serializes every use of the connection.
  const int rc = sqlite3_open_v2(file_uri(path, options.flags).c_str(), &store->db,
                                 SQLITE_OPEN_READONLY | SQLITE_OPEN_URI | SQLITE_OPEN_NOMUTEX, nullptr);
  if (rc != SQLITE_OK) {
    const int code = from_sqlite(rc);
    throw OpenError{
        code == FPO_INTERNAL ? FPO_CANNOT_OPEN : code,
        "cannot open " + quoted(path) + ": " + (store->db ? sqlite3_errmsg(store->db) : sqlite3_errstr(rc))};
  }
  // How long a read (this open's, and each lookup's) waits for a writer's
  // lock; 0 clears SQLite's busy handler: a locked store fails at once.
  sqlite3_busy_timeout(store->db, options.busy_timeout_ms);

  // Every check reads one snapshot; a failure closes the connection, which
  // ends the transaction.
  exec_open(store->db, "BEGIN", path);
  check_length(store->db, path);
  store->schema_version = check_identity(store->db, path);
  check_tables(store->db, path, store->schema_version);
  check_column_types(store->db, path, store->schema_version);
  prepare_lookups(store.get());
  exec_open(store->db, "COMMIT", path);
  return store;
}

// Why `path` names no store file, or "": the empty path and ":memory:" are
// SQLite's temporary and in-memory databases, which hold no store. (Every
// other path, "file::memory:" too, is a file name: file_uri() encodes it.)
std::string path_problem(const std::string& path) {
  if (path.empty()) return "fpo_store_open: an empty store path (a store is a file: give its path)";
  if (path == ":memory:")
    return "fpo_store_open: ':memory:' names SQLite's in-memory database, not a file (for a file of that name give "
           "./:memory:)";
  return "";
}

// Why `options` cannot be used, or "".
std::string options_problem(const fpo_open_options& options) {
  if ((options.flags & ~FPO_OPEN_IMMUTABLE) != 0)
    return "fpo_store_open: unknown flags " + std::to_string(options.flags);
  if (options.busy_timeout_ms < 0)
    return "fpo_store_open: busy_timeout_ms is " + std::to_string(options.busy_timeout_ms) +
           " (0 fails at once on a locked store, more waits that many milliseconds)";
  return "";
}

}  // namespace

extern "C" void fpo_open_options_init(fpo_open_options* out_options) {
  if (out_options == nullptr) return;
  out_options->flags = FPO_OPEN_DEFAULT;
  out_options->cache_bytes = FPO_DEFAULT_CACHE_BYTES;
  out_options->busy_timeout_ms = FPO_DEFAULT_BUSY_TIMEOUT_MS;
}

extern "C" int fpo_store_open(const char* path, const fpo_open_options* options, fpo_store** out_store) {
  using fpo::internal::set_open_error;
  fpo::internal::clear_open_error();
  if (out_store != nullptr) *out_store = nullptr;
  if (path == nullptr || out_store == nullptr) {
    set_open_error(path == nullptr ? "fpo_store_open: path is NULL" : "fpo_store_open: out_store is NULL");
    return FPO_INVALID_ARGUMENT;
  }
  fpo_open_options opts;
  fpo_open_options_init(&opts);
  if (options != nullptr) opts = *options;
  try {
    if (const std::string problem = path_problem(path); !problem.empty()) {
      set_open_error(problem);
      return FPO_INVALID_ARGUMENT;
    }
    if (const std::string problem = options_problem(opts); !problem.empty()) {
      set_open_error(problem);
      return FPO_INVALID_ARGUMENT;
    }
    *out_store = open_checked(path, opts).release();
    return FPO_OK;
  } catch (const OpenError& e) {
    set_open_error(e.message);
    return e.code;
  } catch (const std::bad_alloc&) {
    set_open_error("out of memory");
    return FPO_OUT_OF_MEMORY;
  } catch (const std::exception& e) {
    set_open_error(e.what());
    return FPO_INTERNAL;
  } catch (...) {
    set_open_error("unknown internal error");
    return FPO_INTERNAL;
  }
}

// The deprecated old name.
extern "C" int fpo_store_open_v2(const char* path, const fpo_open_options* options, fpo_store** out_store) {
  return fpo_store_open(path, options, out_store);
}

extern "C" void fpo_store_close(fpo_store* store) {
  if (store != nullptr) close_store(store);
}

extern "C" int fpo_store_schema_version(const fpo_store* store, int* out_version) {
  if (out_version != nullptr) *out_version = 0;
  if (store == nullptr) return FPO_INVALID_HANDLE;
  if (out_version == nullptr)
    return fpo::internal::invalid_argument(store, "fpo_store_schema_version: out_version is NULL");
  *out_version = store->schema_version;  // fixed at open: no lock needed
  return FPO_OK;
}

extern "C" int fpo_store_cache_stats(const fpo_store* store, fpo_cache_stats* out_stats) {
  if (out_stats != nullptr) *out_stats = fpo_cache_stats{};
  if (store == nullptr) return FPO_INVALID_HANDLE;
  if (out_stats == nullptr) return fpo::internal::invalid_argument(store, "fpo_store_cache_stats: out_stats is NULL");
  *out_stats = store->cache.stats();
  return FPO_OK;
}

extern "C" int fpo_store_set_cache_limit(fpo_store* store, size_t bytes) {
  if (store == nullptr) return FPO_INVALID_HANDLE;
  store->cache.set_limit(bytes);
  return FPO_OK;
}
