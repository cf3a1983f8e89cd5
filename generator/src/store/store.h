// SPDX-License-Identifier: GPL-3.0-or-later
// The generator's side of the SQLite store: create, upgrade, write, read.
// Format and versioning rule: data-schema/README.md.
#pragma once

#include <fpo/fpo.h>

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "measures/prefix_stats.h"
#include "partition/partition.h"
#include "torus/point.h"

struct sqlite3;

namespace fpo::gen {

// A path that cannot be used as a store: missing, not SQLite, foreign, or a
// newer schema. The message is one line and names the path.
class StoreError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A store argument is a file path, and SQLite never sees it as anything
// else: throws StoreError for "" (SQLite's temporary database) and
// ":memory:" (its in-memory one), which would write nothing.
void check_store_path(const std::string& path);

// The reason `path` cannot be a store path, or "" if it can.
std::string store_path_problem(const std::string& path);

struct SetRecord {
  std::int64_t set_id = 0;  // assigned by the store
  std::string method;
  std::uint32_t n = 0;
  std::uint64_t seed = 0;
  std::string params;  // canonical JSON
  std::string generator_version;
  std::uint32_t passes = 0;
  std::string stop_reason;
  std::uint32_t restarts = 0;      // attempts after the first (optimizer/restarts.h)
  std::uint32_t best_attempt = 0;  // the attempt whose points were kept
  double seconds = 0;
  fpo_quality quality{};
  PointList points;  // empty in listings
};

// A split of a stored set into k subsets (k >= 2), with its statistics.
struct PartitionRecord {
  std::int64_t partition_id = 0;  // assigned by the store
  std::int64_t set_id = 0;        // the set; the writers take it from their argument
  std::uint32_t k = 0;
  std::string method;  // "greedy" or "refined"
  std::string params;  // canonical JSON
  std::string generator_version;
  double seconds = 0;
  PartitionQuality quality;  // per subset and summary (find_partition() reads the summary)
  Permutation permutation;
};

// A nested order of a stored set, with the exact statistics of its prefixes.
struct OrderRecord {
  std::int64_t order_id = 0;  // assigned by the store
  std::int64_t set_id = 0;    // the set; the writers take it from their argument
  std::string method;         // "greedy", "halving" or "progressive"
  std::string params;         // canonical JSON
  std::string generator_version;
  double seconds = 0;
  std::vector<PrefixQuality> prefixes;  // at prefix_sizes(n), m >= 2
  Permutation permutation;
};

// Measures point_order.worst_prefix_balance (lib/src/shared/prefix_balance.h,
// on the stored points in the stored order) of every order that has none:
// those a migration to version 5 found, a merged shard's NULLs, or any
// written by hand; inside the caller's transaction (upgrade_in_transaction
// and fpo merge call it). An order whose set or permutation is damaged
// keeps its NULL: the lookups report the damage, and the store stays
// writable.
void fill_prefix_balances(sqlite3* db);

// The BLOBs through the runtime's codec (lib/src/shared/blob_codec.h).
// Points as the store keeps them: n x (x, y) little-endian float64.
std::string encode_points(const PointList& points);
// Throws StoreError, with the runtime's reason, if the size is not 16 * n or
// a value lies outside [0,1) (NaN included).
PointList decode_points(std::string_view blob, std::uint32_t n);

// Permutations as the store keeps them: n x uint32 little-endian.
std::string encode_permutation(const Permutation& permutation);
// Throws StoreError, with the runtime's reason, unless the size is 4 * n and
// every index below n occurs once.
Permutation decode_permutation(std::string_view blob, std::uint32_t n);

class Store {
 public:
  enum class Mode {
    ReadOnly,      // an existing store of the current version, never written
    Inspect,       // an existing store of any version this fpo reads, never written
    CreateOrOpen,  // created if missing, upgraded if older
    // Created if missing (at the current version), but an older store is
    // left at its version: the caller upgrades it inside its own
    // transaction (upgrade_in_transaction), so a refused write leaves it as
    // it was (fpo merge).
    CreateOrOpenDeferUpgrade,
  };
  static Store open(const std::string& path, Mode mode);
  ~Store();
  Store(Store&& other) noexcept;
  Store& operator=(Store&&) = delete;
  Store(const Store&) = delete;

  int schema_version() const;
  // The connection, for modules that keep tables of their own (analysis_store.h).
  sqlite3* db() const { return db_; }
  const std::string& path() const { return path_; }

  // Runs the migrations an older store needs inside the caller's open
  // transaction (Mode::CreateOrOpenDeferUpgrade); nothing for a current one.
  void upgrade_in_transaction();

  // Stores are written with a rollback journal, so each commit leaves one
  // self-contained file. The writers below call this: a store found in WAL
  // mode is switched back first when possible.
  void prepare_to_write();
  // "" once the store is one self-contained file; else one line saying why
  // not and what the user must do (a store in WAL mode that another process
  // holds open). Writing commands call it before they exit.
  std::string finish();

  bool contains(const std::string& method, std::uint32_t n, std::uint64_t seed, const std::string& params) const;
  // Writes one set with its statistics and its partitions in one
  // transaction; returns its id, or 0 if the set was already stored (then
  // nothing is written).
  std::int64_t insert(const SetRecord& record, const std::vector<PartitionRecord>& partitions = {},
                      const std::vector<OrderRecord>& orders = {});

  bool contains_partition(std::int64_t set_id, std::uint32_t k, const std::string& method,
                          const std::string& params) const;
  // Writes partitions of a stored set in one transaction, skipping those
  // already stored; returns how many were written.
  std::size_t insert_partitions(std::int64_t set_id, const std::vector<PartitionRecord>& partitions);
  // A set's partition into k subsets with its permutation: of that method,
  // or for an empty method the one with the best worst subset.
  std::optional<PartitionRecord> find_partition(std::int64_t set_id, std::uint32_t k, const std::string& method) const;

  bool contains_order(std::int64_t set_id, const std::string& method, const std::string& params) const;
  // Writes nested orders of a stored set in one transaction, skipping those
  // already stored; returns how many were written.
  std::size_t insert_orders(std::int64_t set_id, const std::vector<OrderRecord>& orders);
  // A set's nested order with its permutation and prefixes: of that method,
  // or for an empty method the one with the best worst prefix.
  std::optional<OrderRecord> find_order(std::int64_t set_id, const std::string& method) const;

  // The set_id of the set of (n, seed) and set method (empty: any) whose
  // order of that method (empty: any) has the best worst prefix; 0 if none.
  std::int64_t find_ordered_set(std::uint32_t n, std::uint64_t seed, const std::string& method,
                                const std::string& order_method) const;

  // Every set, without points, ordered by method, n, seed.
  std::vector<SetRecord> list() const;
  // The sets of these sizes, with points: in the order of `ns`, then by
  // method, seed and id.
  std::vector<SetRecord> sets_of_size(const std::vector<std::uint64_t>& ns) const;
  // One set with points: by id, or by (method, n, seed) — an empty method
  // means any "fpo-" method; among several matches the best average mindist.
  std::optional<SetRecord> find(std::int64_t set_id) const;
  std::optional<SetRecord> find(const std::string& method, std::uint32_t n, std::uint64_t seed) const;

 private:
  Store(sqlite3* db, std::string path) : db_(db), path_(std::move(path)) {}
  static void create_file(const std::string& path);
  void initialize_or_upgrade(bool upgrade);
  // Throws StoreError unless the store is fpo-tiles' at a version this fpo
  // can write.
  void check_writable(std::int64_t app_id, std::int64_t version) const;
  const char* set_columns() const;
  // Switches a WAL-mode store to a rollback journal, retrying up to wait_ms
  // (finish() waits FPO_DEFAULT_BUSY_TIMEOUT_MS, the one lock wait); true
  // when it is (or already was) out of WAL mode.
  bool leave_wal(int wait_ms);
  void check_readable(bool any_version) const;
  // The n of a stored set; throws StoreError naming the store if there is none.
  std::uint32_t stored_set_size(std::int64_t set_id) const;
  // Writes `records` of a stored set in one transaction with `write`;
  // returns how many rows they added (count_sql counts the table's rows).
  template <class Record>
  std::size_t add_to_set(std::int64_t set_id, const std::vector<Record>& records, const char* count_sql,
                         void (Store::*write)(std::int64_t, std::uint32_t, const std::vector<Record>&));
  void write_partitions(std::int64_t set_id, std::uint32_t n, const std::vector<PartitionRecord>& partitions);
  void write_orders(std::int64_t set_id, std::uint32_t n, const std::vector<OrderRecord>& orders);

  sqlite3* db_ = nullptr;
  std::string path_;
  bool wal_ = false;  // the store is in WAL mode (see leave_wal)
};

}  // namespace fpo::gen
