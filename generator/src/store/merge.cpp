// SPDX-License-Identifier: GPL-3.0-or-later
#include "store/merge.h"

#include <sqlite3.h>

#include <cstdint>
#include <string>
#include <vector>

#include "fpo_file_uri.h"
#include "store/sqlite_statement.h"

namespace fpo::gen {

namespace {

// The shard is attached for the merge and detached however it ends.
class Attached {
 public:
  Attached(sqlite3* db, const std::string& path) : db_(db) {
    // As a literal path (never a URI), read-only.
    const std::string uri = fpo::detail::file_uri(path) + "?mode=ro";
    Statement attach(db, "ATTACH DATABASE ?1 AS shard");
    attach.bind(1, std::string_view(uri));
    attach.step();
  }
  ~Attached() { sqlite3_exec(db_, "DETACH DATABASE shard", nullptr, nullptr, nullptr); }
  Attached(const Attached&) = delete;
  Attached& operator=(const Attached&) = delete;

 private:
  sqlite3* db_;
};

std::size_t count(sqlite3* db, const char* sql) {
  Statement statement(db, sql);
  return statement.step() ? static_cast<std::size_t>(statement.int64(0)) : 0;
}

// A shard set and the target's set of the same key.
constexpr const char* kSameSet =
    "shard.point_set AS s JOIN main.point_set AS t "
    "ON t.method = s.method AND t.n = s.n AND t.seed = s.seed AND t.params = s.params";

// What the runtime's lookup would refuse in the shard: a set whose points
// are not n pairs of coordinates in [0,1), an n outside 2..UINT32_MAX, a
// permutation that is not one. Merging it would hand renderers a corrupt store.
void check_shard_contents(sqlite3* db, std::vector<std::string>& problems) {
  Statement sets(db, "SELECT method, n, seed, points FROM shard.point_set ORDER BY set_id");
  while (sets.step()) {
    const std::string what =
        "set " + sets.text(0) + " n=" + std::to_string(sets.int64(1)) + " seed=" + std::to_string(sets.int64(2));
    if (sets.int64(1) < 2 || sets.int64(1) > static_cast<std::int64_t>(UINT32_MAX)) {
      problems.push_back(what + ": n outside 2..4294967295");
      continue;
    }
    try {
      decode_points(sets.blob(3), static_cast<std::uint32_t>(sets.int64(1)));
    } catch (const StoreError& e) {
      problems.push_back(what + ": " + e.what());
    }
  }
  Statement partitions(db,
                       "SELECT s.method, s.n, s.seed, p.k, p.method, p.permutation FROM shard.point_partition AS p "
                       "JOIN shard.point_set AS s USING (set_id) ORDER BY p.partition_id");
  while (partitions.step()) {
    const std::int64_t n = partitions.int64(1);
    if (n < 2 || n > static_cast<std::int64_t>(UINT32_MAX)) continue;  // reported with its set
    try {
      decode_permutation(partitions.blob(5), static_cast<std::uint32_t>(n));
    } catch (const StoreError& e) {
      problems.push_back("partition of set " + partitions.text(0) + " n=" + std::to_string(n) +
                         " seed=" + std::to_string(partitions.int64(2)) + " k=" + std::to_string(partitions.int64(3)) +
                         " " + partitions.text(4) + ": " + e.what());
    }
  }
  Statement orders(db,
                   "SELECT s.method, s.n, s.seed, o.method, o.permutation FROM shard.point_order AS o "
                   "JOIN shard.point_set AS s USING (set_id) ORDER BY o.order_id");
  while (orders.step()) {
    const std::int64_t n = orders.int64(1);
    if (n < 2 || n > static_cast<std::int64_t>(UINT32_MAX)) continue;  // reported with its set
    try {
      decode_permutation(orders.blob(4), static_cast<std::uint32_t>(n));
    } catch (const StoreError& e) {
      problems.push_back("order of set " + orders.text(0) + " n=" + std::to_string(n) +
                         " seed=" + std::to_string(orders.int64(2)) + " " + orders.text(3) + ": " + e.what());
    }
  }
}

}  // namespace

MergeResult merge_store(Store& target, const std::string& shard) {
  // Checks the application id and that the schema version is the current one.
  { const Store checked = Store::open(shard, Store::Mode::ReadOnly); }

  target.prepare_to_write();
  sqlite3* db = target.db();
  const Attached attached(db, shard);
  Transaction transaction(db);
  MergeResult result;
  check_shard_contents(db, result.conflicts);
  if (!result.conflicts.empty()) return result;  // nothing of a damaged shard

  Statement set_conflicts(db, std::string("SELECT s.method, s.n, s.seed, s.params FROM ") + kSameSet +
                                  " WHERE s.points IS NOT t.points ORDER BY s.method, s.n, s.seed");
  while (set_conflicts.step())
    result.conflicts.push_back("set " + set_conflicts.text(0) + " n=" + std::to_string(set_conflicts.int64(1)) +
                               " seed=" + std::to_string(set_conflicts.int64(2)) + " params " + set_conflicts.text(3) +
                               ": other points than in the target");
  Statement partition_conflicts(
      db, std::string("SELECT s.method, s.n, s.seed, sp.k, sp.method FROM ") + kSameSet +
              " JOIN shard.point_partition AS sp ON sp.set_id = s.set_id "
              "JOIN main.point_partition AS tp ON tp.set_id = t.set_id AND tp.k = sp.k AND tp.method = sp.method "
              "AND tp.params = sp.params WHERE sp.permutation IS NOT tp.permutation");
  while (partition_conflicts.step())
    result.conflicts.push_back(
        "partition of set " + partition_conflicts.text(0) + " n=" + std::to_string(partition_conflicts.int64(1)) +
        " seed=" + std::to_string(partition_conflicts.int64(2)) + " k=" + std::to_string(partition_conflicts.int64(3)) +
        " " + partition_conflicts.text(4) + ": another permutation than in the target");
  Statement order_conflicts(db, std::string("SELECT s.method, s.n, s.seed, so.method FROM ") + kSameSet +
                                    " JOIN shard.point_order AS so ON so.set_id = s.set_id "
                                    "JOIN main.point_order AS tor ON tor.set_id = t.set_id AND tor.method = so.method "
                                    "AND tor.params = so.params WHERE so.permutation IS NOT tor.permutation");
  while (order_conflicts.step())
    result.conflicts.push_back("order of set " + order_conflicts.text(0) +
                               " n=" + std::to_string(order_conflicts.int64(1)) +
                               " seed=" + std::to_string(order_conflicts.int64(2)) + " " + order_conflicts.text(3) +
                               ": another permutation than in the target");
  if (!result.conflicts.empty()) return result;  // rolled back: nothing of this shard

  result.sets_identical = count(db, (std::string("SELECT count(*) FROM ") + kSameSet).c_str());
  exec_sql(db,
           "INSERT INTO main.point_set (method, n, seed, params, generator_version, passes, stop_reason, seconds, "
           "created_at, d_min, delta_min, d_avg, delta_avg, points, restarts, best_attempt) "
           "SELECT method, n, seed, params, generator_version, passes, stop_reason, seconds, created_at, d_min, "
           "delta_min, d_avg, delta_avg, points, restarts, best_attempt FROM shard.point_set WHERE true "
           "ORDER BY set_id "
           "ON CONFLICT (method, n, seed, params) DO NOTHING",
           "copying sets");
  result.sets_added = static_cast<std::size_t>(sqlite3_changes(db));
  exec_sql(db,
           (std::string("INSERT INTO main.point_partition (set_id, k, method, params, generator_version, seconds, "
                        "created_at, subset_delta_min_min, subset_delta_min_mean, subset_delta_avg_min, "
                        "subset_delta_avg_mean, permutation) "
                        "SELECT t.set_id, sp.k, sp.method, sp.params, sp.generator_version, sp.seconds, "
                        "sp.created_at, sp.subset_delta_min_min, sp.subset_delta_min_mean, sp.subset_delta_avg_min, "
                        "sp.subset_delta_avg_mean, sp.permutation FROM ") +
            kSameSet +
            " JOIN shard.point_partition AS sp ON sp.set_id = s.set_id WHERE true ORDER BY sp.partition_id "
            "ON CONFLICT (set_id, k, method, params) DO NOTHING")
               .c_str(),
           "copying partitions");
  result.partitions_added = static_cast<std::size_t>(sqlite3_changes(db));
  exec_sql(db,
           (std::string("INSERT INTO main.partition_subset (partition_id, subset, d_min, delta_min, d_avg, delta_avg) "
                        "SELECT tp.partition_id, ss.subset, ss.d_min, ss.delta_min, ss.d_avg, ss.delta_avg FROM ") +
            kSameSet +
            " JOIN shard.point_partition AS sp ON sp.set_id = s.set_id "
            "JOIN main.point_partition AS tp ON tp.set_id = t.set_id AND tp.k = sp.k AND tp.method = sp.method "
            "AND tp.params = sp.params "
            "JOIN shard.partition_subset AS ss ON ss.partition_id = sp.partition_id WHERE true "
            "ON CONFLICT (partition_id, subset) DO NOTHING")
               .c_str(),
           "copying partition subsets");
  // Nested orders with their prefix statistics, and the stratification
  // measures: they describe a set, so they travel with it.
  exec_sql(db,
           (std::string("INSERT INTO main.point_order (set_id, method, params, generator_version, seconds, created_at, "
                        "worst_prefix_delta_min, worst_prefix_delta_avg, permutation) "
                        "SELECT t.set_id, so.method, so.params, so.generator_version, so.seconds, so.created_at, "
                        "so.worst_prefix_delta_min, so.worst_prefix_delta_avg, so.permutation FROM ") +
            kSameSet +
            " JOIN shard.point_order AS so ON so.set_id = s.set_id WHERE true ORDER BY so.order_id "
            "ON CONFLICT (set_id, method, params) DO NOTHING")
               .c_str(),
           "copying orders");
  result.orders_added = static_cast<std::size_t>(sqlite3_changes(db));
  exec_sql(db,
           (std::string("INSERT INTO main.order_prefix (order_id, m, d_min, delta_min, d_avg, delta_avg) "
                        "SELECT tor.order_id, op.m, op.d_min, op.delta_min, op.d_avg, op.delta_avg FROM ") +
            kSameSet +
            " JOIN shard.point_order AS so ON so.set_id = s.set_id "
            "JOIN main.point_order AS tor ON tor.set_id = t.set_id AND tor.method = so.method "
            "AND tor.params = so.params "
            "JOIN shard.order_prefix AS op ON op.order_id = so.order_id WHERE true "
            "ON CONFLICT (order_id, m) DO NOTHING")
               .c_str(),
           "copying order prefixes");
  exec_sql(db,
           (std::string("INSERT INTO main.set_stratification (set_id, stratified_x, stratified_y, net, psi6, "
                        "psi6_local, spectrum_size, spectrum_peak, generator_version, created_at) "
                        "SELECT t.set_id, ss.stratified_x, ss.stratified_y, ss.net, ss.psi6, ss.psi6_local, "
                        "ss.spectrum_size, ss.spectrum_peak, ss.generator_version, ss.created_at FROM ") +
            kSameSet +
            " JOIN shard.set_stratification AS ss ON ss.set_id = s.set_id WHERE true ORDER BY ss.set_id "
            "ON CONFLICT (set_id) DO NOTHING")
               .c_str(),
           "copying stratification measures");
  result.stratification_added = static_cast<std::size_t>(sqlite3_changes(db));
  transaction.commit();
  return result;
}

}  // namespace fpo::gen
