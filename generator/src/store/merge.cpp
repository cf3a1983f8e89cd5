// SPDX-License-Identifier: GPL-3.0-or-later
#include "store/merge.h"

#include <sqlite3.h>

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "fpo_file_uri.h"
#include "store/sqlite_statement.h"
#include "utf8.h"
#include "util/printable.h"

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

// Why a stored name (a method) of SQLite type `type` cannot be one, or "":
// the runtime's rule (utf8.h), so every reader (C, Python) takes it as text.
std::string name_problem(const std::string& type, const std::string& name, const char* what) {
  if (type != "text") return std::string(what) + " that is not text";
  const std::string error =
      fpo::detail::stored_name_error(reinterpret_cast<const unsigned char*>(name.data()), name.size());
  return error.empty() ? "" : std::string(what) + " that " + error;
}

// Why `decode` (a BLOB's decoding) throws, or "": the generator's decoding,
// with the runtime's reasons.
template <class Decode>
std::string decode_problem(Decode&& decode) {
  try {
    decode();
  } catch (const StoreError& e) {
    return e.what();
  }
  return "";
}

std::string points_problem(std::string_view blob, std::int64_t n) {
  return decode_problem([&] { decode_points(blob, static_cast<std::uint32_t>(n)); });
}

std::string permutation_problem(std::string_view blob, std::int64_t n) {
  return decode_problem([&] { decode_permutation(blob, static_cast<std::uint32_t>(n)); });
}

void check_sets(sqlite3* db, const std::string& schema, std::vector<std::string>& problems) {
  Statement sets(db, "SELECT method, n, seed, points, typeof(n), typeof(seed), typeof(params), typeof(method) FROM " +
                         schema + ".point_set ORDER BY set_id");
  while (sets.step()) {
    const std::string what =
        "set " + printable(sets.text(0)) + " n=" + printable(sets.text(1)) + " seed=" + printable(sets.text(2));
    std::string problem = name_problem(sets.text(7), sets.text(0), "a method");
    if (!problem.empty()) {
      problems.push_back(what + ": " + problem);
      continue;
    }
    if (sets.text(4) != "integer" || sets.int64(1) < 2 || sets.int64(1) > static_cast<std::int64_t>(UINT32_MAX)) {
      problems.push_back(what + ": n is not an integer in 2..4294967295");
      continue;
    }
    if (sets.text(5) != "integer" || sets.int64(2) < 0) problems.push_back(what + ": seed is not an integer >= 0");
    if (sets.text(6) != "text") problems.push_back(what + ": params are not text");
    if (problem = points_problem(sets.blob(3), sets.int64(1)); !problem.empty())
      problems.push_back(what + ": " + problem);
  }
}

// What the runtime checks before it serves a partition: k an integer with
// 2 <= k <= n dividing n, the permutation one of the n points, and one
// statistics row per subset 0..k-1.
void check_partitions(sqlite3* db, const std::string& schema, std::vector<std::string>& problems) {
  Statement partitions(db,
                       "SELECT s.method, s.n, s.seed, p.k, p.method, p.permutation, typeof(p.k), typeof(p.method), "
                       "(SELECT count(DISTINCT subset) FROM " +
                           schema +
                           ".partition_subset AS u WHERE u.partition_id = p.partition_id AND "
                           "typeof(u.subset) = 'integer' AND u.subset >= 0 AND u.subset < p.k), "
                           "(SELECT count(*) FROM " +
                           schema + ".partition_subset AS u WHERE u.partition_id = p.partition_id) FROM " + schema +
                           ".point_partition AS p JOIN " + schema +
                           ".point_set AS s USING (set_id) WHERE typeof(s.n) = 'integer' AND s.n BETWEEN 2 AND "
                           "4294967295 ORDER BY p.partition_id");
  while (partitions.step()) {
    const std::int64_t n = partitions.int64(1), k = partitions.int64(3);
    const std::string what = "partition of set " + printable(partitions.text(0)) + " n=" + std::to_string(n) +
                             " seed=" + printable(partitions.text(2)) + " k=" + printable(partitions.text(3)) + " " +
                             printable(partitions.text(4));
    std::string problem = name_problem(partitions.text(7), partitions.text(4), "a partition method");
    if (problem.empty() && (partitions.text(6) != "integer" || k < 2 || k > n || n % k != 0))
      problem = "k is not an integer with 2 <= k <= n that divides n";
    if (problem.empty() && (partitions.int64(8) != k || partitions.int64(9) != k))
      problem = "not one statistics row per subset 0..k-1";
    if (problem.empty()) problem = permutation_problem(partitions.blob(5), n);
    if (!problem.empty()) problems.push_back(what + ": " + problem);
  }
}

void check_orders(sqlite3* db, const std::string& schema, std::vector<std::string>& problems) {
  Statement orders(db, "SELECT s.method, s.n, s.seed, o.method, o.permutation, typeof(o.method) FROM " + schema +
                           ".point_order AS o JOIN " + schema +
                           ".point_set AS s USING (set_id) WHERE typeof(s.n) = 'integer' AND s.n BETWEEN 2 AND "
                           "4294967295 ORDER BY o.order_id");
  while (orders.step()) {
    const std::int64_t n = orders.int64(1);
    const std::string what = "order of set " + printable(orders.text(0)) + " n=" + std::to_string(n) +
                             " seed=" + printable(orders.text(2)) + " " + printable(orders.text(3));
    std::string problem = name_problem(orders.text(5), orders.text(3), "an order method");
    if (problem.empty()) problem = permutation_problem(orders.blob(4), n);
    if (!problem.empty()) problems.push_back(what + ": " + problem);
  }
}

// The shard's sets, partitions and orders whose key the target holds with
// other points or another permutation, one line each.
std::vector<std::string> find_conflicts(sqlite3* db) {
  std::vector<std::string> conflicts;
  Statement set_conflicts(db, std::string("SELECT s.method, s.n, s.seed, s.params FROM ") + kSameSet +
                                  " WHERE s.points IS NOT t.points ORDER BY s.method, s.n, s.seed");
  while (set_conflicts.step())
    conflicts.push_back("set " + set_conflicts.text(0) + " n=" + std::to_string(set_conflicts.int64(1)) +
                        " seed=" + std::to_string(set_conflicts.int64(2)) + " params " + set_conflicts.text(3) +
                        ": other points than in the target");
  Statement partition_conflicts(
      db, std::string("SELECT s.method, s.n, s.seed, sp.k, sp.method FROM ") + kSameSet +
              " JOIN shard.point_partition AS sp ON sp.set_id = s.set_id "
              "JOIN main.point_partition AS tp ON tp.set_id = t.set_id AND tp.k = sp.k AND tp.method = sp.method "
              "AND tp.params = sp.params WHERE sp.permutation IS NOT tp.permutation");
  while (partition_conflicts.step())
    conflicts.push_back(
        "partition of set " + partition_conflicts.text(0) + " n=" + std::to_string(partition_conflicts.int64(1)) +
        " seed=" + std::to_string(partition_conflicts.int64(2)) + " k=" + std::to_string(partition_conflicts.int64(3)) +
        " " + partition_conflicts.text(4) + ": another permutation than in the target");
  Statement order_conflicts(db, std::string("SELECT s.method, s.n, s.seed, so.method FROM ") + kSameSet +
                                    " JOIN shard.point_order AS so ON so.set_id = s.set_id "
                                    "JOIN main.point_order AS tor ON tor.set_id = t.set_id AND tor.method = so.method "
                                    "AND tor.params = so.params WHERE so.permutation IS NOT tor.permutation");
  while (order_conflicts.step())
    conflicts.push_back("order of set " + order_conflicts.text(0) + " n=" + std::to_string(order_conflicts.int64(1)) +
                        " seed=" + std::to_string(order_conflicts.int64(2)) + " " + order_conflicts.text(3) +
                        ": another permutation than in the target");
  return conflicts;
}

// Sets and partitions (with their subset statistics) the target lacks.
void copy_sets_and_partitions(sqlite3* db, MergeResult& result) {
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
}

// Nested orders (with their prefix statistics) and stratification measures.
void copy_orders_and_measures(sqlite3* db, MergeResult& result) {
  // They describe a set, so they travel with it.
  exec_sql(db,
           (std::string("INSERT INTO main.point_order (set_id, method, params, generator_version, seconds, created_at, "
                        "worst_prefix_delta_min, worst_prefix_delta_avg, worst_prefix_balance, permutation) "
                        "SELECT t.set_id, so.method, so.params, so.generator_version, so.seconds, so.created_at, "
                        "so.worst_prefix_delta_min, so.worst_prefix_delta_avg, so.worst_prefix_balance, "
                        "so.permutation FROM ") +
            kSameSet +
            " JOIN shard.point_order AS so ON so.set_id = s.set_id WHERE true ORDER BY so.order_id "
            "ON CONFLICT (set_id, method, params) DO NOTHING")
               .c_str(),
           "copying orders");
  result.orders_added = static_cast<std::size_t>(sqlite3_changes(db));
  fill_prefix_balances(db);  // a shard's NULLs (written by hand) measured as any writer does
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
}

}  // namespace

std::vector<std::string> damaged_store_contents(sqlite3* db, const std::string& schema) {
  std::vector<std::string> problems;
  check_sets(db, schema, problems);
  check_partitions(db, schema, problems);
  check_orders(db, schema, problems);
  return problems;
}

std::vector<std::string> damaged_shard_contents(const std::string& shard) {
  const Store store = Store::open(shard, Store::Mode::ReadOnly);
  return damaged_store_contents(store.db(), "main");
}

MergeResult merge_store(Store& target, const std::string& shard) {
  MergeResult result;
  // Checks the application id, that the schema version is the current one,
  // and the contents, before the target is touched.
  result.conflicts = damaged_shard_contents(shard);
  if (!result.conflicts.empty()) return result;  // nothing of a damaged shard

  target.prepare_to_write();
  sqlite3* db = target.db();
  const Attached attached(db, shard);
  Transaction transaction(db);
  // An older target is upgraded in the merge's own transaction: a refused
  // shard leaves it at its version, byte for byte.
  target.upgrade_in_transaction();
  result.conflicts = damaged_store_contents(db, "shard");  // as attached, in this transaction
  if (!result.conflicts.empty()) return result;

  result.conflicts = find_conflicts(db);
  if (!result.conflicts.empty()) return result;  // rolled back: nothing of this shard
  copy_sets_and_partitions(db, result);
  copy_orders_and_measures(db, result);
  transaction.commit();
  return result;
}

}  // namespace fpo::gen
