// SPDX-License-Identifier: MIT
// Building sampler tables (the layout of fpo/sample.h) from a store.
#ifndef FPO_SRC_SAMPLE_TABLE_H
#define FPO_SRC_SAMPLE_TABLE_H

#include <cstdint>
#include <vector>

#include "fpo/fpo.h"

namespace fpo::internal {

// What the table's entry for one spp serves.
struct ServedSets {
  uint32_t spp = 0;              // samples the entry serves: the spp asked for, or more when rounded up
  uint32_t n = 0;                // points per set in the table (the stride)
  uint32_t k = 1;                // subsets per stored set
  uint32_t sets = 0;             // S
  uint32_t flags = 0;            // FPO_SAMPLE_FLAG_*
  uint32_t tile = 0;             // screen entries: the key tile's T
  const char* method = nullptr;  // the sets' method (the default's, or the one named)
};

// Builds the table for `spp_list` (ascending, distinct, each valid) into
// `table`; `served` gets one record per requested spp (requests rounded up
// to the same stored size share one table entry). Errors as documented for
// fpo_store_sample_table(), with the message on the store.
int build_sample_table(fpo_store* store, const fpo_sampler_options& options, const std::vector<uint32_t>& spp_list,
                       std::vector<float>& table, std::vector<ServedSets>& served);

// Checks the fields every table call reads (NULL options, missing_spp, the
// spp range); FPO_OK or FPO_INVALID_ARGUMENT with a message on the store.
int check_sampler_options(fpo_store* store, const fpo_sampler_options* options);
int check_spp(fpo_store* store, uint32_t spp);

}  // namespace fpo::internal

#endif  // FPO_SRC_SAMPLE_TABLE_H
