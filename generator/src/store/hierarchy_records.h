// SPDX-License-Identifier: GPL-3.0-or-later
// The store's hierarchical partitions (tables point_hierarchy and
// hierarchy_level, schema version 5; data-schema/README.md).
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "partition/hierarchy.h"
#include "store/store.h"

namespace fpo::gen {

struct HierarchyRecord {
  std::int64_t hierarchy_id = 0;  // assigned by the store
  std::int64_t set_id = 0;
  std::string method;  // the partitioner of each split: "greedy" or "refined"
  std::string params;  // canonical JSON
  std::string generator_version;
  Hierarchy hierarchy;  // tile, spp, permutation, levels, seconds
};

// The record of a made hierarchy, with this build's version.
HierarchyRecord hierarchy_record(std::int64_t set_id, Hierarchy hierarchy, PartitionMethod method);

bool contains_hierarchy(const Store& store, std::int64_t set_id, std::uint32_t tile, std::uint32_t spp,
                        const std::string& method, const std::string& params);

// Writes one hierarchy with its levels in one transaction; false (nothing
// written) if the same (set, tile, spp, method, params) is stored. Throws
// StoreError unless the set exists and holds tile^2 * spp points.
bool insert_hierarchy(Store& store, const HierarchyRecord& record);

// The stored hierarchy of a set for (tile, spp) by `method` (empty: the one
// with the best worst level), with its permutation and levels.
std::optional<HierarchyRecord> find_hierarchy(const Store& store, std::int64_t set_id, std::uint32_t tile,
                                              std::uint32_t spp, const std::string& method);

}  // namespace fpo::gen
