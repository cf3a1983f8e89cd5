// SPDX-License-Identifier: GPL-3.0-or-later
// fpo merge: gathers the stores of shard runs into one store.
#include "store/merge.h"

#include <sys/stat.h>

#include <cstdio>
#include <optional>

#include "cmd/cli.h"
#include "store/store.h"
#include "util/printable.h"

namespace fpo::gen {

namespace {

constexpr const char* kHelp = R"(usage: fpo merge --into STORE SHARD...

Copies the point sets of each SHARD store, with their partitions, nested
orders and stratification measures (for example the
stores of `fpo generate --shard I/N` runs) into STORE, created if missing.
Every shard must be an fpo-tiles store of the current schema version (else
exit 2 before anything is written), and is checked as the runtime would read
it first: a set whose n, seed, method or points break the format, a
partition whose k does not divide n (or exceeds it), whose permutation is not
one or whose subset rows are not k, an order whose permutation is not one,
make it a damaged shard: reported, nothing of it merged, exit 1 (with no
mergeable shard STORE is not even created). A set already in STORE with the
same method, n, seed and parameters and identical points is skipped; one with
other points is a conflict: it is reported, nothing of that shard is merged,
and the exit code is 1. Each shard is merged in one transaction, which also
upgrades an older STORE, so STORE never holds part of a shard and a refused
shard leaves it as it was. The analysis tables (spectra, zone plates, render
benchmark results) are not merged: rerun those commands on STORE.

options:
  --into STORE   the target store
  --quiet        no line per shard
  --help         this text
)";

bool same_file(const std::string& a, const std::string& b) {
  struct stat sa {
  }, sb{};
  return ::stat(a.c_str(), &sa) == 0 && ::stat(b.c_str(), &sb) == 0 && sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
}

}  // namespace

int run_merge(const std::vector<std::string>& args) {
  // Options takes "--name value" pairs only; the shards are the positional rest.
  std::vector<std::string> option_args, shards;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i].rfind("--", 0) != 0 && args[i] != "-h") {
      shards.push_back(args[i]);
    } else {
      option_args.push_back(args[i]);
      if (args[i] == "--into" && i + 1 < args.size()) option_args.push_back(args[++i]);
    }
  }
  const Options options(option_args, {{"into", true}, {"quiet", false}});
  if (options.help()) {
    std::fputs(kHelp, stdout);
    return kExitOk;
  }
  const std::string target_path = options.required("into");
  check_store_path(target_path);
  if (shards.empty()) throw UsageError("no shard stores given");
  for (const std::string& shard : shards) {
    if (same_file(shard, target_path)) throw UsageError("shard '" + printable(shard) + "' is the target store itself");
    const Store checked = Store::open(shard, Store::Mode::ReadOnly);  // all checked before any write
  }

  // A damaged shard is refused before the target is opened: if no shard can
  // be merged, the target is not even created or upgraded.
  std::vector<std::string> mergeable;
  std::size_t added = 0, identical = 0, partitions = 0, conflicts = 0, refused = 0;
  const auto refuse = [&](const std::string& shard, const std::vector<std::string>& problems) {
    for (const std::string& problem : problems)
      std::fprintf(stderr, "fpo merge: conflict in '%s': %s\n", printable(shard).c_str(), printable(problem).c_str());
    ++refused;
    conflicts += problems.size();
    std::fprintf(stderr, "fpo merge: '%s' not merged (%zu conflicts)\n", printable(shard).c_str(), problems.size());
  };
  for (const std::string& shard : shards) {
    const std::vector<std::string> damage = damaged_shard_contents(shard);
    if (damage.empty())
      mergeable.push_back(shard);
    else
      refuse(shard, damage);
  }
  std::optional<Store> target;
  if (!mergeable.empty()) target.emplace(Store::open(target_path, Store::Mode::CreateOrOpenDeferUpgrade));
  for (const std::string& shard : mergeable) {
    const MergeResult result = merge_store(*target, shard);
    if (!result.conflicts.empty()) {
      refuse(shard, result.conflicts);
      continue;
    }
    added += result.sets_added;
    identical += result.sets_identical;
    partitions += result.partitions_added;
    if (!options.has("quiet"))
      std::fprintf(stderr,
                   "%s: %zu sets added, %zu identical skipped, %zu partitions, %zu orders and %zu stratification "
                   "measures added\n",
                   printable(shard).c_str(), result.sets_added, result.sets_identical, result.partitions_added,
                   result.orders_added, result.stratification_added);
  }
  std::printf("merged %zu sets and %zu partitions from %zu of %zu shards, skipped %zu identical, conflicts %zu\n",
              added, partitions, shards.size() - refused, shards.size(), identical, conflicts);
  const int code = conflicts == 0 ? kExitOk : kExitFailure;
  return target ? finish_writing(*target, "merge", code) : code;
}

}  // namespace fpo::gen
