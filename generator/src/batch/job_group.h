// SPDX-License-Identifier: GPL-3.0-or-later
// One group of generate jobs: point counts x seeds with one method, stopping
// rule and partition request. The command line is one group; a jobs file
// lists several, each validated by the same code.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "cmd/cli.h"
#include "methods/set_method.h"
#include "order/progressive_relax.h"
#include "partition/partition.h"

namespace fpo::gen {

struct JobGroup {
  std::vector<std::uint64_t> ns;
  std::vector<std::uint64_t> seeds;
  MethodOptions method_options;
  std::string method;  // method_options.name()
  // The stored params of the group's n-point sets (they depend on n only
  // through whether restarts apply, optimizer/restarts.h).
  std::string params_for(std::uint64_t n) const {
    if (progressive && relax.start == ProgressiveStart::Lattice)
      return "{\"progressive\":" + relax.params_json() + "}";  // no FPO stage
    const std::string fpo = method_options.params_json(static_cast<std::uint32_t>(n));
    return progressive ? "{\"fpo\":" + fpo + ",\"progressive\":" + relax.params_json() + "}" : fpo;
  }
  std::vector<std::uint32_t> subset_counts;
  PartitionMethod partition_method = PartitionMethod::Refined;
  // --progressive: each FPO set becomes a progressive set (method
  // "fpo-progressive", stored with its nested order; docs/progressive.md).
  bool progressive = false;
  RelaxOptions relax;
};

// The options that describe a group (without the leading "--").
const std::vector<OptionSpec>& job_group_option_specs();
// Their old names, on the command line and as jobs-file keys: "partitions"
// is now "subsets" (a subset count, as in fpo export and the library).
const std::vector<RenamedOption>& job_group_renamed_options();

// Validates and converts a group's options; throws UsageError with the reason.
JobGroup parse_job_group(const Options& options);

}  // namespace fpo::gen
