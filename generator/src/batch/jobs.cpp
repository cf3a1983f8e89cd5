// SPDX-License-Identifier: GPL-3.0-or-later
#include "batch/jobs.h"

#include <algorithm>
#include <map>
#include <string>
#include <tuple>

#include "cmd/cli.h"
#include "util/int_list.h"

namespace fpo::gen {

Shard parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  Shard shard;
  try {
    if (slash == std::string::npos) throw std::invalid_argument("no '/'");
    shard.index = parse_uint(text.substr(0, slash));
    shard.count = parse_uint(text.substr(slash + 1));
  } catch (const std::invalid_argument&) {
    throw UsageError("--shard must be I/N with 0 <= I < N (got '" + text + "')");
  }
  if (shard.count < 1 || shard.index >= shard.count || shard.count > 1'000'000)
    throw UsageError("--shard must be I/N with 0 <= I < N (got '" + text + "')");
  return shard;
}

namespace {

std::string subsets_text(const JobGroup& group) {
  std::string text = "[";
  for (const std::uint32_t k : group.subset_counts) text += (text.size() > 1 ? ", " : "") + std::to_string(k);
  return text + "] by " + partition_method_name(group.partition_method);
}

}  // namespace

std::vector<Job> batch_jobs(const std::vector<JobGroup>& groups) {
  std::vector<Job> jobs;
  // A set two groups name is made once, so they must ask for the same
  // subsets: else one group's split would be dropped without a word.
  std::map<std::tuple<std::string, std::string, std::uint64_t, std::uint64_t>, std::size_t> first_group;
  for (std::size_t g = 0; g < groups.size(); ++g)
    for (const std::uint64_t n : groups[g].ns)
      for (const std::uint64_t seed : groups[g].seeds) {
        const auto [at, added] =
            first_group.emplace(std::make_tuple(groups[g].method, groups[g].params_for(n), n, seed), g);
        if (added) {
          jobs.push_back({g, static_cast<std::uint32_t>(n), seed});
          continue;
        }
        const JobGroup& first = groups[at->second];
        if (first.subset_counts != groups[g].subset_counts ||
            (!first.subset_counts.empty() && first.partition_method != groups[g].partition_method))
          throw UsageError("groups " + std::to_string(at->second + 1) + " and " + std::to_string(g + 1) +
                           " both name the " + groups[g].method + " set n=" + std::to_string(n) +
                           " seed=" + std::to_string(seed) + " with other subsets (" + subsets_text(first) + " and " +
                           subsets_text(groups[g]) + "); ask for them in one group");
      }
  std::stable_sort(jobs.begin(), jobs.end(), [](const Job& a, const Job& b) { return a.n > b.n; });
  return jobs;
}

std::vector<Job> shard_jobs(const std::vector<Job>& jobs, const Shard& shard) {
  std::vector<Job> mine;
  for (std::size_t i = 0; i < jobs.size(); ++i)
    if (i % shard.count == shard.index) mine.push_back(jobs[i]);
  return mine;
}

}  // namespace fpo::gen
