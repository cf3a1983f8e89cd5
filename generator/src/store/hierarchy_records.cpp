// SPDX-License-Identifier: GPL-3.0-or-later
#include "store/hierarchy_records.h"

#include <algorithm>

#include "store/sqlite_statement.h"
#include "store/utc_time.h"
#include "store/version.h"

namespace fpo::gen {

namespace {

void require_version_5(const Store& store) {
  if (store.schema_version() < 5)
    throw StoreError("'" + store.path() + "' has schema version " + std::to_string(store.schema_version()) +
                     ", without hierarchies: run fpo upgrade --store " + store.path());
}

// The worst delta_X over the levels, the summary a lookup ranks by.
double worst_level(const std::vector<HierarchyLevel>& levels) {
  double worst = 1e300;
  for (const HierarchyLevel& l : levels) worst = std::min(worst, l.delta_min_worst);
  return levels.empty() ? 0 : worst;
}

void write_levels(sqlite3* db, std::int64_t hierarchy_id, const std::vector<HierarchyLevel>& levels) {
  Statement insert(db,
                   "INSERT INTO hierarchy_level (hierarchy_id, level, block_points, blocks, delta_min_worst, "
                   "delta_min_mean, delta_avg_worst, delta_avg_mean) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8)");
  for (const HierarchyLevel& l : levels) {
    insert.reset();
    insert.bind(1, hierarchy_id)
        .bind(2, std::int64_t{l.level})
        .bind(3, std::int64_t{l.block_points})
        .bind(4, std::int64_t{l.blocks})
        .bind(5, l.delta_min_worst)
        .bind(6, l.delta_min_mean)
        .bind(7, l.delta_avg_worst)
        .bind(8, l.delta_avg_mean);
    insert.step();
  }
}

std::vector<HierarchyLevel> read_levels(sqlite3* db, std::int64_t hierarchy_id) {
  Statement query(db,
                  "SELECT level, block_points, blocks, delta_min_worst, delta_min_mean, delta_avg_worst, "
                  "delta_avg_mean FROM hierarchy_level WHERE hierarchy_id = ?1 ORDER BY level");
  query.bind(1, hierarchy_id);
  std::vector<HierarchyLevel> levels;
  while (query.step()) {
    HierarchyLevel l;
    l.level = static_cast<std::uint32_t>(query.int64(0));
    l.block_points = static_cast<std::uint32_t>(query.int64(1));
    l.blocks = static_cast<std::uint32_t>(query.int64(2));
    l.delta_min_worst = query.real(3);
    l.delta_min_mean = query.real(4);
    l.delta_avg_worst = query.real(5);
    l.delta_avg_mean = query.real(6);
    levels.push_back(l);
  }
  return levels;
}

}  // namespace

HierarchyRecord hierarchy_record(std::int64_t set_id, Hierarchy hierarchy, PartitionMethod method) {
  HierarchyRecord record;
  record.set_id = set_id;
  record.method = partition_method_name(method);
  record.params = partition_params_json(method);
  record.generator_version = FPO_GENERATOR_VERSION;
  record.hierarchy = std::move(hierarchy);
  return record;
}

bool contains_hierarchy(const Store& store, std::int64_t set_id, std::uint32_t tile, std::uint32_t spp,
                        const std::string& method, const std::string& params) {
  if (store.schema_version() < 5) return false;
  Statement query(store.db(),
                  "SELECT 1 FROM point_hierarchy WHERE set_id = ?1 AND tile = ?2 AND spp = ?3 AND method = ?4 "
                  "AND params = ?5");
  query.bind(1, set_id).bind(2, std::int64_t{tile}).bind(3, std::int64_t{spp}).bind(4, method).bind(5, params);
  return query.step();
}

bool insert_hierarchy(Store& store, const HierarchyRecord& record) {
  require_version_5(store);
  const Hierarchy& h = record.hierarchy;
  store.prepare_to_write();
  Transaction transaction(store.db());
  Statement size(store.db(), "SELECT n FROM point_set WHERE set_id = ?1");
  size.bind(1, record.set_id);
  if (!size.step())
    throw StoreError("no set with set_id " + std::to_string(record.set_id) + " in '" + store.path() + "'");
  const std::uint64_t n = static_cast<std::uint64_t>(size.int64(0));
  if (n != std::uint64_t{h.tile} * h.tile * h.spp || h.permutation.size() != n)
    throw StoreError("internal error: a hierarchy that does not fit set " + std::to_string(record.set_id));
  Statement insert(store.db(),
                   "INSERT INTO point_hierarchy (set_id, tile, spp, method, params, generator_version, seconds, "
                   "created_at, permutation) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9) "
                   "ON CONFLICT (set_id, tile, spp, method, params) DO NOTHING");
  const std::string blob = encode_permutation(h.permutation);
  insert.bind(1, record.set_id)
      .bind(2, std::int64_t{h.tile})
      .bind(3, std::int64_t{h.spp})
      .bind(4, record.method)
      .bind(5, record.params)
      .bind(6, record.generator_version)
      .bind(7, h.seconds)
      .bind(8, std::string_view(utc_now_iso8601()))
      .bind_blob(9, blob.data(), blob.size());
  insert.step();
  if (sqlite3_changes(store.db()) != 1) return false;
  write_levels(store.db(), sqlite3_last_insert_rowid(store.db()), h.levels);
  transaction.commit();
  return true;
}

std::optional<HierarchyRecord> find_hierarchy(const Store& store, std::int64_t set_id, std::uint32_t tile,
                                              std::uint32_t spp, const std::string& method) {
  if (store.schema_version() < 5) return std::nullopt;
  Statement query(store.db(),
                  "SELECT hierarchy_id, method, params, generator_version, seconds, permutation FROM point_hierarchy "
                  "WHERE set_id = ?1 AND tile = ?2 AND spp = ?3 AND (?4 = '' OR method = ?4) ORDER BY hierarchy_id");
  query.bind(1, set_id).bind(2, std::int64_t{tile}).bind(3, std::int64_t{spp}).bind(4, method);
  std::optional<HierarchyRecord> best;
  while (query.step()) {
    HierarchyRecord r;
    r.hierarchy_id = query.int64(0);
    r.set_id = set_id;
    r.method = query.text(1);
    r.params = query.text(2);
    r.generator_version = query.text(3);
    r.hierarchy.tile = tile;
    r.hierarchy.spp = spp;
    r.hierarchy.seconds = query.real(4);
    r.hierarchy.permutation = decode_permutation(query.blob(5), tile * tile * spp);
    r.hierarchy.levels = read_levels(store.db(), r.hierarchy_id);
    if (!best || worst_level(r.hierarchy.levels) > worst_level(best->hierarchy.levels)) best = std::move(r);
  }
  return best;
}

}  // namespace fpo::gen
