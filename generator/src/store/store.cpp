// SPDX-License-Identifier: GPL-3.0-or-later
#include "store/store.h"

#include <fcntl.h>
#include <sqlite3.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <stdexcept>
#include <thread>

#include "blob_codec.h"
#include "fpo_file_uri.h"
#include "prefix_balance.h"
#include "store/schema_sql.h"
#include "store/sqlite_statement.h"
#include "store/utc_time.h"
#include "store/version.h"
#include "store_identity.h"
#include "util/printable.h"

namespace fpo::gen {

namespace {

std::string quoted(const std::string& path) { return "'" + path + "'"; }

std::int64_t query_int(sqlite3* db, const char* sql) {
  Statement statement(db, sql);
  return statement.step() ? statement.int64(0) : 0;
}

constexpr const char* kSetColumns =
    "set_id, method, n, seed, params, generator_version, passes, stop_reason, seconds, "
    "d_min, delta_min, d_avg, delta_avg, points, restarts, best_attempt";
// Stores before version 4 (opened to inspect) ran one attempt per set.
constexpr const char* kSetColumnsBeforeV4 =
    "set_id, method, n, seed, params, generator_version, passes, stop_reason, seconds, "
    "d_min, delta_min, d_avg, delta_avg, points, 0, 0";

SetRecord read_record(const Statement& row, bool with_points) {
  SetRecord record;
  record.set_id = row.int64(0);
  record.method = row.text(1);
  record.n = static_cast<std::uint32_t>(row.int64(2));
  record.seed = static_cast<std::uint64_t>(row.int64(3));
  record.params = row.text(4);
  record.generator_version = row.text(5);
  record.passes = static_cast<std::uint32_t>(row.int64(6));
  record.stop_reason = row.text(7);
  record.seconds = row.real(8);
  record.quality.d_min = row.real(9);
  record.quality.delta_min = row.real(10);
  record.quality.d_avg = row.real(11);
  record.quality.delta_avg = row.real(12);
  record.quality.d_max = fpo_d_max(record.n);
  if (with_points) record.points = decode_points(row.blob(13), record.n);
  record.restarts = static_cast<std::uint32_t>(row.int64(14));
  record.best_attempt = static_cast<std::uint32_t>(row.int64(15));
  return record;
}

}  // namespace

std::string encode_points(const PointList& points) {
  return fpo::detail::encode_points(interleaved(points), 2 * points.size());
}

PointList decode_points(std::string_view blob, std::uint32_t n) {
  PointList points(blob.size() == fpo::detail::points_blob_bytes(n) ? n : 0);
  const std::string problem = fpo::detail::decode_points(
      reinterpret_cast<const unsigned char*>(blob.data()), blob.size(), n,
      [&](std::size_t i, double c) { (i % 2 == 0 ? points[i / 2].x : points[i / 2].y) = c; });
  if (!problem.empty()) throw StoreError("damaged set: " + problem);
  return points;
}

std::string encode_permutation(const Permutation& permutation) {
  return fpo::detail::encode_permutation(permutation.data(), permutation.size());
}

Permutation decode_permutation(std::string_view blob, std::uint32_t n) {
  Permutation permutation;
  const std::string problem =
      fpo::detail::decode_permutation(reinterpret_cast<const unsigned char*>(blob.data()), blob.size(), n, permutation);
  if (!problem.empty()) throw StoreError("damaged partition or order: " + problem);
  return permutation;
}

namespace {

// The worst prefix balance (lib/src/shared/prefix_balance.h) of stored set
// `set_id`'s points in `order`, read back from the store: what
// point_order.worst_prefix_balance holds is measured on the stored points.
double stored_order_balance(sqlite3* db, std::int64_t set_id, const Permutation& order) {
  Statement query(db, "SELECT n, points FROM point_set WHERE set_id = ?1");
  query.bind(1, set_id);
  if (!query.step()) throw StoreError("internal error: an order of set " + std::to_string(set_id) + ", not stored");
  const PointList points = decode_points(query.blob(1), static_cast<std::uint32_t>(query.int64(0)));
  if (order.size() != points.size())
    throw StoreError("internal error: an order of set " + std::to_string(set_id) + " that does not fit it");
  fpo::detail::PrefixBalance balance;
  for (const std::uint32_t i : order) {
    if (i >= points.size())
      throw StoreError("internal error: an order of set " + std::to_string(set_id) + " past its points");
    balance.add(points[i].x, points[i].y);
  }
  return balance.worst();
}

}  // namespace

void fill_prefix_balances(sqlite3* db) {
  struct Unmeasured {
    std::int64_t order_id, set_id;
    std::uint32_t n;
    std::string permutation;
  };
  std::vector<Unmeasured> unmeasured;
  Statement missing(db,
                    "SELECT o.order_id, o.set_id, s.n, o.permutation FROM point_order AS o "
                    "JOIN point_set AS s USING (set_id) WHERE o.worst_prefix_balance IS NULL ORDER BY o.order_id");
  while (missing.step())
    unmeasured.push_back({missing.int64(0), missing.int64(1), static_cast<std::uint32_t>(missing.int64(2)),
                          std::string(missing.blob(3))});
  Statement update(db, "UPDATE point_order SET worst_prefix_balance = ?2 WHERE order_id = ?1");
  for (const Unmeasured& u : unmeasured) {
    double balance = 0;
    try {
      balance = stored_order_balance(db, u.set_id, decode_permutation(u.permutation, u.n));
    } catch (const StoreError&) {
      continue;
    }
    update.reset();
    update.bind(1, u.order_id).bind(2, balance);
    update.step();
  }
}

namespace {

// A failure of SQLite's file writes (a full disk, a file-size limit, an I/O
// error): the machine's trouble while working, not a bad argument.
bool is_write_failure(int code) {
  const int primary = code & 0xff;
  return primary == SQLITE_FULL || primary == SQLITE_IOERR;
}

// Whether fpo can create files beside the store (SQLite's journal): a store in
// a read-only directory fails at its first commit, after all the work.
std::string directory_write_problem(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "." : slash == 0 ? "/" : path.substr(0, slash);
  const std::string probe = dir + "/.fpo-write-probe-" + std::to_string(::getpid());
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0600);
  if (fd < 0) return std::strerror(errno);
  ::close(fd);
  ::unlink(probe.c_str());
  return "";
}

}  // namespace

std::string store_path_problem(const std::string& path) {
  if (path.empty()) return "an empty store path (a store is a file: give its path)";
  if (path == ":memory:")
    return "':memory:' names SQLite's in-memory database, not a file (for a file of that name write ./:memory:)";
  if (path.find('\0') != std::string::npos) return "a store path with a NUL byte";
  return "";
}

void check_store_path(const std::string& path) {
  if (const std::string problem = store_path_problem(path); !problem.empty()) throw StoreError(problem);
}

namespace {

// What the store's messages call it: a user's path may hold any byte.
std::string shown(const std::string& path) { return quoted(printable(path)); }

sqlite3* open_connection(const std::string& path, int flags, const std::string& failure) {
  sqlite3* db = nullptr;
  const int rc = sqlite3_open_v2(fpo::detail::file_uri(path).c_str(), &db, flags | SQLITE_OPEN_URI, nullptr);
  if (rc != SQLITE_OK) {
    const std::string reason = db ? sqlite3_errmsg(db) : sqlite3_errstr(rc);
    sqlite3_close(db);
    throw StoreError(failure + ": " + reason);
  }
  // A writer waits for another's lock as long as a reader of the library does.
  sqlite3_busy_timeout(db, FPO_DEFAULT_BUSY_TIMEOUT_MS);
  sqlite3_extended_result_codes(db, 1);
  return db;
}

// ".NAME.fpo-new-PID-COUNT" beside `path`: the same file system, so the
// link into place is atomic.
std::string creation_name(const std::string& path) {
  static std::atomic<unsigned> counter{0};
  const std::size_t slash = path.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "" : path.substr(0, slash + 1);
  const std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
  return dir + "." + base + ".fpo-new-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
}

void remove_with_journal(const std::string& path) {
  ::unlink(path.c_str());
  ::unlink((path + "-journal").c_str());
}

// Puts the finished file `made` at `path` unless a file is there already
// (another creator's store, which is then used): link() never replaces.
void place_new_store(const std::string& made, const std::string& path) {
  if (::link(made.c_str(), path.c_str()) == 0 || errno == EEXIST) {
    ::unlink(made.c_str());
    return;
  }
  // A file system without hard links: a rename that does not replace.
  if (::renameat2(AT_FDCWD, made.c_str(), AT_FDCWD, path.c_str(), RENAME_NOREPLACE) == 0 || errno == EEXIST) {
    ::unlink(made.c_str());
    return;
  }
  const int error = errno;
  ::unlink(made.c_str());
  throw std::runtime_error("cannot create store " + shown(path) + ": " + std::strerror(error) +
                           " (no store was left behind)");
}

}  // namespace

// A new store is built whole under a temporary name (schema, application id
// and version in one transaction) and only then put in place, so a reader
// never finds a file at `path` that is not yet a store.
void Store::create_file(const std::string& path) {
  const std::string made = creation_name(path);
  try {
    Store store(open_connection(made, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, "cannot create store " + shown(path)),
                path);
    store.initialize_or_upgrade(true);
  } catch (const SqliteError& e) {
    remove_with_journal(made);
    if (is_write_failure(e.code()))
      throw std::runtime_error("cannot create store " + shown(path) + ": " + e.what() + " (no store was left behind)");
    throw StoreError("cannot create store " + shown(path) + ": " + e.what());
  } catch (...) {
    remove_with_journal(made);
    throw;
  }
  place_new_store(made, path);
}

Store Store::open(const std::string& path, Mode mode) {
  check_store_path(path);
  const bool writing = mode == Mode::CreateOrOpen || mode == Mode::CreateOrOpenDeferUpgrade;
  struct stat info {};
  const bool exists = ::stat(path.c_str(), &info) == 0;
  if (exists && !S_ISREG(info.st_mode)) throw StoreError(shown(path) + " is not a regular file");
  if (!exists && !writing) throw StoreError("no store at " + shown(path));

  if (writing) {
    if (const std::string problem = directory_write_problem(path); !problem.empty())
      throw StoreError("cannot write beside store " + shown(path) + " (its directory: " + problem +
                       "); fpo needs to create its journal there");
    if (!exists) create_file(path);
  }
  const int flags = writing ? SQLITE_OPEN_READWRITE : SQLITE_OPEN_READONLY;
  std::optional<Store> store(Store(open_connection(path, flags, "cannot open store " + shown(path)), path));
  sqlite3* db = store->db();
  try {
    // Partitions belong to their set: the schema's cascades need this.
    exec_sql(db, "PRAGMA foreign_keys = ON", "enabling foreign keys");
    if (!writing) {
      store->check_readable(mode == Mode::Inspect);
    } else {
      // SQLite quietly opens a write-protected file read-only; say so now,
      // not at the first commit.
      if (sqlite3_db_readonly(db, "main") == 1)
        throw StoreError("store " + shown(path) +
                         " is read-only (write-protected file or file system); fpo needs to write to it");
      store->leave_wal(0);  // finish() waits for the other connections
      store->initialize_or_upgrade(mode == Mode::CreateOrOpen);
    }
  } catch (const SqliteError& e) {
    if ((e.code() & 0xff) == SQLITE_NOTADB)
      throw StoreError(shown(path) + " is not an fpo-tiles store (not an SQLite database)");
    if (e.code() == SQLITE_READONLY_ROLLBACK)
      throw StoreError("store " + shown(path) +
                       " was left mid-write by a writer that stopped; any fpo command that "
                       "writes (e.g. fpo upgrade --store " +
                       printable(path) + ") recovers it");
    if (is_write_failure(e.code()))
      throw std::runtime_error("cannot write to store " + shown(path) + ": " + e.what() + " (the store is as it was)");
    throw StoreError("cannot use store " + shown(path) + ": " + e.what());
  }
  return std::move(*store);
}

void Store::check_readable(bool any_version) const {
  const auto app_id = query_int(db_, "PRAGMA application_id");
  const auto version = query_int(db_, "PRAGMA user_version");
  if (const std::string problem = fpo::detail::store_identity_problem(app_id, version, "this fpo"); !problem.empty())
    throw StoreError(shown(path_) + " " + problem);
  if (version < FPO_STORE_SCHEMA_VERSION && !any_version)
    throw StoreError(shown(path_) + " has the older store schema version " + std::to_string(version) +
                     "; upgrade it with: fpo upgrade --store " + printable(path_));
}

void Store::check_writable(std::int64_t app_id, std::int64_t version) const {
  using fpo::detail::StoreIdentity;
  const StoreIdentity identity = fpo::detail::store_identity(app_id, version);
  if (identity == StoreIdentity::ours) return;
  const char* advice = identity == StoreIdentity::foreign         ? "; refusing to write to it"
                       : identity == StoreIdentity::newer_version ? "; use a newer fpo"
                                                                  : "";
  throw StoreError(shown(path_) + " " + fpo::detail::store_identity_problem(app_id, version, "this fpo") + advice);
}

void Store::initialize_or_upgrade(bool upgrade) {
  // Decide inside a write transaction, so two processes cannot both create.
  Transaction transaction(db_);
  const auto app_id = query_int(db_, "PRAGMA application_id");
  const auto version = query_int(db_, "PRAGMA user_version");
  const auto objects = query_int(db_, "SELECT count(*) FROM sqlite_schema");
  if (app_id == 0 && version == 0 && objects == 0) {
    exec_sql(db_, kSchemaSql, "creating the store schema");
    Statement info(db_, "INSERT INTO store_info (key, value) VALUES (?1, ?2)");
    info.bind(1, std::string_view("created_by")).bind(2, std::string_view("fpo " FPO_GENERATOR_VERSION)).step();
    info.reset();
    info.bind(1, std::string_view("created_at")).bind(2, std::string_view(utc_now_iso8601())).step();
    transaction.commit();
    return;
  }
  check_writable(app_id, version);
  if (!upgrade) return;  // read-only so far: the transaction ends without a write
  upgrade_in_transaction();
  transaction.commit();
}

void Store::upgrade_in_transaction() {
  const auto version = query_int(db_, "PRAGMA user_version");
  check_writable(query_int(db_, "PRAGMA application_id"), version);
  for (const Migration& migration : schema_migrations()) {
    if (migration.to_version <= version) continue;
    exec_sql(db_, migration.sql, "upgrading the store schema to version " + std::to_string(migration.to_version));
  }
  // The statistic version 5 adds, which SQL cannot compute: for the orders a
  // migration found, or any left NULL by hand.
  fill_prefix_balances(db_);
  if (query_int(db_, "PRAGMA user_version") != FPO_STORE_SCHEMA_VERSION)
    throw StoreError("internal error: migrations of " + shown(path_) + " did not reach the current version");
}

namespace {

// Whether the store is in WAL mode. Never throws: the destructor asks too.
bool in_wal_mode(sqlite3* db) {
  sqlite3_stmt* mode = nullptr;
  sqlite3_prepare_v2(db, "PRAGMA journal_mode", -1, &mode, nullptr);
  const unsigned char* name = sqlite3_step(mode) == SQLITE_ROW ? sqlite3_column_text(mode, 0) : nullptr;
  const bool wal = name != nullptr && std::strcmp(reinterpret_cast<const char*>(name), "wal") == 0;
  sqlite3_finalize(mode);
  return wal;
}

}  // namespace

bool Store::leave_wal(int wait_ms) {
  // Stores are written with a rollback journal: every commit leaves one
  // self-contained file, whoever else has it open. A store in WAL mode (from
  // fpo before 0.1's store hardening, or another tool) is switched back; that
  // needs every other connection closed (a WAL reader holds the file), so it
  // is retried for a while and otherwise left to finish().
  for (int waited = 0;; waited += 50) {
    wal_ = in_wal_mode(db_);
    if (!wal_) return true;
    sqlite3_exec(db_, "PRAGMA journal_mode = DELETE", nullptr, nullptr, nullptr);
    if (waited >= wait_ms) {
      wal_ = in_wal_mode(db_);
      return !wal_;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
}

void Store::prepare_to_write() {
  if (wal_) leave_wal(0);
}

std::string Store::finish() {
  if (!wal_ || leave_wal(FPO_DEFAULT_BUSY_TIMEOUT_MS)) return "";
  return "store " + quoted(path_) +
         " is still in WAL mode: another process has it open (a renderer, fpo export, ...), " +
         "so its newest writes are only in " + quoted(path_ + "-wal") +
         "; once nothing has it open, run: fpo upgrade --store " + path_;
}

Store::~Store() {
  if (db_ && wal_) leave_wal(0);
  sqlite3_close(db_);
}

Store::Store(Store&& other) noexcept : db_(other.db_), path_(std::move(other.path_)), wal_(other.wal_) {
  other.db_ = nullptr;
}

const char* Store::set_columns() const { return schema_version() >= 4 ? kSetColumns : kSetColumnsBeforeV4; }

int Store::schema_version() const { return static_cast<int>(query_int(db_, "PRAGMA user_version")); }

bool Store::contains(const std::string& method, std::uint32_t n, std::uint64_t seed, const std::string& params) const {
  Statement query(db_, "SELECT 1 FROM point_set WHERE method = ?1 AND n = ?2 AND seed = ?3 AND params = ?4");
  query.bind(1, method).bind(2, std::int64_t{n}).bind(3, static_cast<std::int64_t>(seed)).bind(4, params);
  return query.step();
}

std::int64_t Store::insert(const SetRecord& r, const std::vector<PartitionRecord>& partitions,
                           const std::vector<OrderRecord>& orders) {
  const std::string blob = encode_points(r.points);
  prepare_to_write();
  Transaction transaction(db_);
  Statement insert(db_,
                   "INSERT INTO point_set (method, n, seed, params, generator_version, passes, stop_reason, "
                   "seconds, created_at, points, d_min, delta_min, d_avg, delta_avg, restarts, best_attempt) "
                   "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13, ?14, ?15, ?16) "
                   "ON CONFLICT (method, n, seed, params) DO NOTHING");
  insert.bind(1, r.method)
      .bind(2, std::int64_t{r.n})
      .bind(3, static_cast<std::int64_t>(r.seed))
      .bind(4, r.params)
      .bind(5, r.generator_version)
      .bind(6, std::int64_t{r.passes})
      .bind(7, r.stop_reason)
      .bind(8, r.seconds)
      .bind(9, std::string_view(utc_now_iso8601()))
      .bind_blob(10, blob.data(), blob.size())
      .bind(11, r.quality.d_min)
      .bind(12, r.quality.delta_min)
      .bind(13, r.quality.d_avg)
      .bind(14, r.quality.delta_avg)
      .bind(15, std::int64_t{r.restarts})
      .bind(16, std::int64_t{r.best_attempt});
  insert.step();
  const std::int64_t id = sqlite3_changes(db_) == 1 ? sqlite3_last_insert_rowid(db_) : 0;
  if (id != 0) write_partitions(id, r.n, partitions);
  if (id != 0) write_orders(id, r.n, orders);
  transaction.commit();
  return id;
}

bool Store::contains_partition(std::int64_t set_id, std::uint32_t k, const std::string& method,
                               const std::string& params) const {
  Statement query(db_, "SELECT 1 FROM point_partition WHERE set_id = ?1 AND k = ?2 AND method = ?3 AND params = ?4");
  query.bind(1, set_id).bind(2, std::int64_t{k}).bind(3, method).bind(4, params);
  return query.step();
}

std::uint32_t Store::stored_set_size(std::int64_t set_id) const {
  Statement size(db_, "SELECT n FROM point_set WHERE set_id = ?1");
  size.bind(1, set_id);
  if (!size.step()) throw StoreError("no set with set_id " + std::to_string(set_id) + " in " + quoted(path_));
  return static_cast<std::uint32_t>(size.int64(0));
}

template <class Record>
std::size_t Store::add_to_set(std::int64_t set_id, const std::vector<Record>& records, const char* count_sql,
                              void (Store::*write)(std::int64_t, std::uint32_t, const std::vector<Record>&)) {
  if (records.empty()) return 0;  // and the file stays untouched
  prepare_to_write();
  Transaction transaction(db_);
  const std::uint32_t n = stored_set_size(set_id);
  const std::int64_t before = query_int(db_, count_sql);
  (this->*write)(set_id, n, records);
  const std::int64_t after = query_int(db_, count_sql);
  transaction.commit();
  return static_cast<std::size_t>(after - before);
}

std::size_t Store::insert_partitions(std::int64_t set_id, const std::vector<PartitionRecord>& partitions) {
  return add_to_set(set_id, partitions, "SELECT count(*) FROM point_partition", &Store::write_partitions);
}

// Inside the caller's transaction.
void Store::write_partitions(std::int64_t set_id, std::uint32_t n, const std::vector<PartitionRecord>& partitions) {
  Statement insert(db_,
                   "INSERT INTO point_partition (set_id, k, method, params, generator_version, seconds, created_at, "
                   "subset_delta_min_min, subset_delta_min_mean, subset_delta_avg_min, subset_delta_avg_mean, "
                   "permutation) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12) "
                   "ON CONFLICT (set_id, k, method, params) DO NOTHING");
  Statement subset(db_,
                   "INSERT INTO partition_subset (partition_id, subset, d_min, delta_min, d_avg, delta_avg) "
                   "VALUES (?1, ?2, ?3, ?4, ?5, ?6)");
  for (const PartitionRecord& p : partitions) {
    if (p.permutation.size() != n || p.k < 2 || p.quality.subsets.size() != p.k)
      throw std::invalid_argument("internal error: a partition that does not fit its set");
    const std::string blob = encode_permutation(p.permutation);
    insert.reset();
    insert.bind(1, set_id)
        .bind(2, std::int64_t{p.k})
        .bind(3, p.method)
        .bind(4, p.params)
        .bind(5, p.generator_version)
        .bind(6, p.seconds)
        .bind(7, std::string_view(utc_now_iso8601()))
        .bind(8, p.quality.delta_min_min)
        .bind(9, p.quality.delta_min_mean)
        .bind(10, p.quality.delta_avg_min)
        .bind(11, p.quality.delta_avg_mean)
        .bind_blob(12, blob.data(), blob.size());
    insert.step();
    if (sqlite3_changes(db_) != 1) continue;
    const std::int64_t partition_id = sqlite3_last_insert_rowid(db_);
    for (std::size_t j = 0; j < p.quality.subsets.size(); ++j) {
      const fpo_quality& q = p.quality.subsets[j];
      subset.reset();
      subset.bind(1, partition_id)
          .bind(2, static_cast<std::int64_t>(j))
          .bind(3, q.d_min)
          .bind(4, q.delta_min)
          .bind(5, q.d_avg)
          .bind(6, q.delta_avg);
      subset.step();
    }
  }
}

std::optional<PartitionRecord> Store::find_partition(std::int64_t set_id, std::uint32_t k,
                                                     const std::string& method) const {
  Statement query(db_,
                  "SELECT p.partition_id, p.method, p.params, p.generator_version, p.seconds, "
                  "p.subset_delta_min_min, p.subset_delta_min_mean, p.subset_delta_avg_min, "
                  "p.subset_delta_avg_mean, s.n, p.permutation "
                  "FROM point_partition AS p JOIN point_set AS s USING (set_id) "
                  "WHERE p.set_id = ?1 AND p.k = ?2 AND (p.method = ?3 OR ?3 = '') "
                  "ORDER BY p.subset_delta_min_min DESC, p.partition_id LIMIT 1");
  query.bind(1, set_id).bind(2, std::int64_t{k}).bind(3, method);
  if (!query.step()) return std::nullopt;
  PartitionRecord record;
  record.partition_id = query.int64(0);
  record.set_id = set_id;
  record.k = k;
  record.method = query.text(1);
  record.params = query.text(2);
  record.generator_version = query.text(3);
  record.seconds = query.real(4);
  record.quality.delta_min_min = query.real(5);
  record.quality.delta_min_mean = query.real(6);
  record.quality.delta_avg_min = query.real(7);
  record.quality.delta_avg_mean = query.real(8);
  record.permutation = decode_permutation(query.blob(10), static_cast<std::uint32_t>(query.int64(9)));
  return record;
}

bool Store::contains_order(std::int64_t set_id, const std::string& method, const std::string& params) const {
  Statement query(db_, "SELECT 1 FROM point_order WHERE set_id = ?1 AND method = ?2 AND params = ?3");
  query.bind(1, set_id).bind(2, method).bind(3, params);
  return query.step();
}

std::size_t Store::insert_orders(std::int64_t set_id, const std::vector<OrderRecord>& orders) {
  return add_to_set(set_id, orders, "SELECT count(*) FROM point_order", &Store::write_orders);
}

// Inside the caller's transaction.
void Store::write_orders(std::int64_t set_id, std::uint32_t n, const std::vector<OrderRecord>& orders) {
  Statement insert(db_,
                   "INSERT INTO point_order (set_id, method, params, generator_version, seconds, created_at, "
                   "worst_prefix_delta_min, worst_prefix_delta_avg, worst_prefix_balance, permutation) "
                   "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10) ON CONFLICT (set_id, method, params) DO NOTHING");
  Statement prefix(db_,
                   "INSERT INTO order_prefix (order_id, m, d_min, delta_min, d_avg, delta_avg) "
                   "VALUES (?1, ?2, ?3, ?4, ?5, ?6)");
  for (const OrderRecord& o : orders) {
    if (o.permutation.size() != n || o.prefixes.empty() || o.prefixes.back().m != n)
      throw std::invalid_argument("internal error: an order that does not fit its set");
    const WorstPrefix worst = worst_prefix(o.prefixes);
    const std::string blob = encode_permutation(o.permutation);
    insert.reset();
    insert.bind(1, set_id)
        .bind(2, o.method)
        .bind(3, o.params)
        .bind(4, o.generator_version)
        .bind(5, o.seconds)
        .bind(6, std::string_view(utc_now_iso8601()))
        .bind(7, worst.delta_min)
        .bind(8, worst.delta_avg)
        .bind(9, stored_order_balance(db_, set_id, o.permutation))
        .bind_blob(10, blob.data(), blob.size());
    insert.step();
    if (sqlite3_changes(db_) != 1) continue;
    const std::int64_t order_id = sqlite3_last_insert_rowid(db_);
    for (const PrefixQuality& p : o.prefixes) {
      prefix.reset();
      prefix.bind(1, order_id)
          .bind(2, std::int64_t{p.m})
          .bind(3, p.quality.d_min)
          .bind(4, p.quality.delta_min)
          .bind(5, p.quality.d_avg)
          .bind(6, p.quality.delta_avg);
      prefix.step();
    }
  }
}

std::optional<OrderRecord> Store::find_order(std::int64_t set_id, const std::string& method) const {
  Statement query(db_,
                  "SELECT o.order_id, o.method, o.params, o.generator_version, o.seconds, s.n, o.permutation "
                  "FROM point_order AS o JOIN point_set AS s USING (set_id) "
                  "WHERE o.set_id = ?1 AND (o.method = ?2 OR ?2 = '') "
                  "ORDER BY o.worst_prefix_delta_min DESC, o.order_id LIMIT 1");
  query.bind(1, set_id).bind(2, method);
  if (!query.step()) return std::nullopt;
  OrderRecord record;
  record.order_id = query.int64(0);
  record.set_id = set_id;
  record.method = query.text(1);
  record.params = query.text(2);
  record.generator_version = query.text(3);
  record.seconds = query.real(4);
  record.permutation = decode_permutation(query.blob(6), static_cast<std::uint32_t>(query.int64(5)));
  Statement prefixes(db_,
                     "SELECT m, d_min, delta_min, d_avg, delta_avg FROM order_prefix WHERE order_id = ?1 ORDER BY m");
  prefixes.bind(1, record.order_id);
  while (prefixes.step()) {
    PrefixQuality p;
    p.m = static_cast<std::uint32_t>(prefixes.int64(0));
    p.quality.d_min = prefixes.real(1);
    p.quality.delta_min = prefixes.real(2);
    p.quality.d_avg = prefixes.real(3);
    p.quality.delta_avg = prefixes.real(4);
    p.quality.d_max = fpo_d_max(p.m);
    record.prefixes.push_back(p);
  }
  return record;
}

std::int64_t Store::find_ordered_set(std::uint32_t n, std::uint64_t seed, const std::string& method,
                                     const std::string& order_method) const {
  Statement query(db_,
                  "SELECT s.set_id FROM point_order AS o JOIN point_set AS s USING (set_id) "
                  "WHERE s.n = ?1 AND s.seed = ?2 AND (s.method = ?3 OR ?3 = '') AND (o.method = ?4 OR ?4 = '') "
                  "ORDER BY o.worst_prefix_delta_min DESC, o.order_id LIMIT 1");
  query.bind(1, std::int64_t{n}).bind(2, static_cast<std::int64_t>(seed)).bind(3, method).bind(4, order_method);
  return query.step() ? query.int64(0) : 0;
}

std::vector<SetRecord> Store::list() const {
  Statement query(db_, std::string("SELECT ") + set_columns() + " FROM point_set ORDER BY method, n, seed, set_id");
  std::vector<SetRecord> records;
  while (query.step()) records.push_back(read_record(query, false));
  return records;
}

std::vector<SetRecord> Store::sets_of_size(const std::vector<std::uint64_t>& ns) const {
  Statement query(
      db_, std::string("SELECT ") + set_columns() + " FROM point_set WHERE n = ?1 ORDER BY method, seed, set_id");
  std::vector<SetRecord> records;
  for (const std::uint64_t n : ns) {
    query.reset();
    query.bind(1, static_cast<std::int64_t>(n));
    while (query.step()) records.push_back(read_record(query, true));
  }
  return records;
}

std::optional<SetRecord> Store::find(std::int64_t set_id) const {
  Statement query(db_, std::string("SELECT ") + set_columns() + " FROM point_set WHERE set_id = ?1");
  query.bind(1, set_id);
  if (!query.step()) return std::nullopt;
  return read_record(query, true);
}

std::optional<SetRecord> Store::find(const std::string& method, std::uint32_t n, std::uint64_t seed) const {
  Statement query(db_, std::string("SELECT ") + set_columns() +
                           " FROM point_set WHERE n = ?1 AND seed = ?2 AND "
                           "(method = ?3 OR (?3 = '' AND method LIKE 'fpo-%')) "
                           "ORDER BY delta_avg DESC, set_id LIMIT 1");
  query.bind(1, std::int64_t{n}).bind(2, static_cast<std::int64_t>(seed)).bind(3, method);
  if (!query.step()) return std::nullopt;
  return read_record(query, true);
}

}  // namespace fpo::gen
