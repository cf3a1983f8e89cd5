// SPDX-License-Identifier: GPL-3.0-or-later
// Copies the sets of one store (a shard) into another, with what describes
// them: partitions, nested orders and stratification measures.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "store/store.h"

namespace fpo::gen {

struct MergeResult {
  std::size_t sets_added = 0;
  std::size_t sets_identical = 0;  // already in the target, same points
  std::size_t partitions_added = 0;
  std::size_t orders_added = 0;
  std::size_t stratification_added = 0;  // set_stratification rows
  // Sets or partitions the target holds with the same key but other points
  // (or another permutation), one line each; then nothing of the shard is merged.
  std::vector<std::string> conflicts;
};

// What the runtime would refuse in the store of connection `db` under
// `schema` ("main", or an attached name): a set whose n, seed, method or
// points break the format, a partition whose k does not divide n (or
// exceeds it), whose permutation is not one or whose subset rows are not
// k, an order whose permutation is not one. One line per problem.
std::vector<std::string> damaged_store_contents(sqlite3* db, const std::string& schema);
// The same for the store at `shard`, opened read-only (throws StoreError if
// it is not a store of the current version).
std::vector<std::string> damaged_shard_contents(const std::string& shard);

// Merges `shard` (a store of the current schema version, opened read-only
// first to check it) into `target` in one transaction, which also upgrades
// an older target (opened with Mode::CreateOrOpenDeferUpgrade): all of the
// shard or, on a conflict, damage or error, none of it and the target as it was. Sets, partitions (with subset
// statistics), nested orders (with prefix statistics) and stratification
// measures are merged; the analysis tables (spectra, zone plates, render
// benchmark results) are not: rerun those commands on the merged store.
MergeResult merge_store(Store& target, const std::string& shard);

}  // namespace fpo::gen
