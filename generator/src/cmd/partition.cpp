// SPDX-License-Identifier: GPL-3.0-or-later
// fpo partition: split stored sets into k equal subsets and store the splits.
#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <mutex>
#include <optional>

#include "batch/worker_pool.h"
#include "cmd/cli.h"
#include "partition/options.h"
#include "partition/records.h"
#include "store/store.h"
#include "util/int_list.h"

namespace fpo::gen {

namespace {

constexpr const char* kHelp = R"(usage: fpo partition --store PATH --n LIST --subsets LIST [options]

Splits every stored set of each n, whatever method made it (fpo-*, lloyd,
dart, jittered, ...; --method picks one), into K subsets of n / K points for
every K of --subsets, each subset well distributed on its own (for
trajectory splitting; a baseline's split for comparison), and stores each
split as a permutation of the set's points with the exact statistics of
every subset. A set's new partitions are written in one transaction; those
already stored (same set, K, method and parameters) are skipped.

options:
  --store PATH          an existing store (upgraded if older)
  --n LIST              set sizes, as in fpo generate (256 | 16..4096:pow2 | ...)
  --subsets LIST        subset counts; each must divide every n and leave at
                        least 2 points per subset; 1 is the set itself and
                        stores nothing
  --partition-method M  refined (default): greedy, then exchanges between
                        subsets that raise the worst subset; greedy: the
                        paper's sequential discrete FPO
  --method M            only the sets of this method, e.g. fpo-global
                        (default: every method)
  --seeds LIST          only the sets of these seeds (default: all)
  --jobs N              sets partitioned in parallel (default 1)
  --quiet               no line per set
  --help                this text
(--k is the deprecated old name of --subsets.)
)";

// Per set, the subset counts not stored yet.
std::vector<std::vector<std::uint32_t>> missing_partitions(const Store& store, const std::vector<SetRecord>& sets,
                                                           const std::vector<std::uint32_t>& ks,
                                                           PartitionMethod method) {
  const std::string params = partition_params_json(method);
  std::vector<std::vector<std::uint32_t>> missing(sets.size());
  for (std::size_t i = 0; i < sets.size(); ++i)
    for (const std::uint32_t k : ks)
      if (k > 1 && !store.contains_partition(sets[i].set_id, k, partition_method_name(method), params))
        missing[i].push_back(k);
  return missing;
}

// One line per set: its new partitions' worst and mean subsets.
void report_set(std::size_t i, std::size_t total, const SetRecord& set, const std::vector<PartitionRecord>& made) {
  std::fprintf(stderr, "[%zu/%zu] set %lld %s n=%u seed=%llu:", i + 1, total, static_cast<long long>(set.set_id),
               set.method.c_str(), set.n, static_cast<unsigned long long>(set.seed));
  if (made.empty()) std::fputs(" nothing missing", stderr);
  for (const PartitionRecord& p : made)
    std::fprintf(stderr, " k=%u worst %.3f mean %.3f (%.2f s)", p.k, p.quality.delta_min_min, p.quality.delta_avg_mean,
                 p.seconds);
  std::fputc('\n', stderr);
}

// The old name of --subsets (a subset count, as in fpo generate and export).
const std::vector<RenamedOption> kRenamedOptions = {{"k", "subsets"}};

}  // namespace

int run_partition(const std::vector<std::string>& given) {
  const std::vector<std::string> args = with_new_option_names(given, kRenamedOptions, "partition");
  const Options options(args, {{"store", true},
                               {"n", true},
                               {"subsets", true},
                               {"partition-method", true},
                               {"method", true},
                               {"seeds", true},
                               {"jobs", true},
                               {"quiet", false}});
  if (options.help()) {
    std::fputs(kHelp, stdout);
    return kExitOk;
  }
  const std::string path = options.required("store");
  StoredSetSelection selection = parse_stored_set_selection(options);
  selection.method = options.get("method");
  const std::vector<std::uint32_t> ks = parse_subset_counts("subsets", options.required("subsets"), selection.ns);
  const PartitionMethod method = parse_partition_method_option(options.get("partition-method"));
  const std::uint64_t jobs = options.get_uint("jobs", 1);
  if (jobs < 1 || jobs > 256) throw UsageError("--jobs must be between 1 and 256");

  const std::vector<SetRecord> sets = find_stored_sets(path, selection, "partition");
  if (sets.empty()) return kExitUsage;

  Store store = Store::open(path, Store::Mode::CreateOrOpen);
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<std::vector<std::uint32_t>> missing = missing_partitions(store, sets, ks, method);

  // Workers partition; this thread alone writes, in set order.
  std::vector<std::vector<PartitionRecord>> results(sets.size());
  std::vector<std::string> errors(sets.size());
  std::vector<bool> finished(sets.size(), false);
  std::mutex mutex;
  std::condition_variable ready;
  WorkerPool pool(jobs, sets.size(), [&](std::size_t i) {
    std::vector<PartitionRecord> records;
    std::string error;
    try {
      records = partition_records(sets[i].points, missing[i], method);
    } catch (const std::exception& e) {
      error = e.what();
    }
    std::lock_guard<std::mutex> lock(mutex);
    results[i] = std::move(records);
    errors[i] = std::move(error);
    finished[i] = true;
    ready.notify_all();
  });

  const bool quiet = options.has("quiet");
  std::size_t written = 0, failed = 0;
  for (std::size_t i = 0; i < sets.size(); ++i) {
    {
      std::unique_lock<std::mutex> lock(mutex);
      ready.wait(lock, [&] { return finished[i]; });
    }
    const SetRecord& set = sets[i];
    if (!errors[i].empty()) {
      ++failed;
      std::fprintf(stderr, "[%zu/%zu] set %lld FAILED: %s\n", i + 1, sets.size(), static_cast<long long>(set.set_id),
                   errors[i].c_str());
      continue;
    }
    written += store.insert_partitions(set.set_id, results[i]);
    if (!quiet) report_set(i, sets.size(), set, results[i]);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("partitioned %zu sets (%s): %zu partitions written, in %.2f s wall time\n", sets.size(),
              partition_method_name(method), written, wall);
  return finish_writing(store, "partition", failed == 0 ? kExitOk : kExitFailure);
}

}  // namespace fpo::gen
