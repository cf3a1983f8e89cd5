// SPDX-License-Identifier: GPL-3.0-or-later
// The stored sets behind fpo render-bench's store-backed rows: whole sets of
// n = spp (fpo, set:METHOD) and prefixes of sets in a stored nested order
// (prefix:METHOD[/ORDER]).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "analysis/render_sampler.h"
#include "store/store.h"

namespace fpo::gen {

struct StoredSets {
  std::shared_ptr<analysis::SetsBySpp> sets = std::make_shared<analysis::SetsBySpp>();
  std::string description;  // the rows' `sets` column, e.g. "fpo-global seeds 0,1,2,3"
};

// The sets of `method` with n = spp for every spp, of the given stored seeds
// (every stored seed if empty). Throws StoreError naming what is missing.
StoredSets load_stored_sets(const Store& store, const std::string& method, const std::vector<std::uint64_t>& set_seeds,
                            const std::vector<std::uint32_t>& spps);

// For every spp <= n: the first spp points of each stored set of (method, n)
// in its nested order of `order_method` ("" = the order with the best worst
// prefix, as fpo export --progressive picks it), one set per stored seed (of
// `set_seeds`, or all). Throws StoreError when a seed's set has no such order
// and std::invalid_argument for an spp above n.
StoredSets load_prefix_sets(const Store& store, const std::string& method, const std::string& order_method,
                            std::uint32_t n, const std::vector<std::uint64_t>& set_seeds,
                            const std::vector<std::uint32_t>& spps);

}  // namespace fpo::gen
