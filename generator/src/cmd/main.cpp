// SPDX-License-Identifier: GPL-3.0-or-later
// fpo: generates farthest-point optimized point sets into an SQLite store.
#include <csignal>
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

#include "cmd/cli.h"
#include "store/store.h"
#include "store/version.h"

namespace {

constexpr const char* kUsage = R"(usage: fpo <command> [options]

Farthest-point optimized blue-noise point sets on the unit torus, stored in SQLite.

commands:
  generate   optimize point sets and write them to a store
  partition  split stored sets into k equal, well-distributed subsets
  order      add nested (progressive) orders to stored sets
  hierarchy  hierarchical partitions of stored sets for screen-space sampling
  prefixes   measure every prefix of the stored nested orders
  merge      merge shard stores (fpo generate --shard) into one store
  export     print one stored set or subset (txt, csv or json)
  stats      print the quality table of a store, or measure a point file
  spectrum   the periodogram of stored sets as an OpenEXR image, RAPS as CSV
  stratification  n-rooks / net flags and irregularity (psi6, spectrum peak) of stored sets
  zoneplate  render a zone-plate test with stored sets; EXR image and MSE
  render-bench  compare samplers on renderer-like integrals; MSE table to the store
  upgrade    upgrade a store to the current schema version

Run 'fpo <command> --help' for a command's options. Exit codes: 0 success,
1 failure while working, 2 bad arguments or an unusable store.
)";

}  // namespace

int main(int argc, char** argv) {
  // Past a file-size limit (ulimit -f) a write fails with EFBIG and is
  // reported like a full disk, instead of SIGXFSZ killing fpo without a word.
  std::signal(SIGXFSZ, SIG_IGN);
  const std::vector<std::string> all(argv + 1, argv + argc);
  if (all.empty() || all[0] == "--help" || all[0] == "-h" || all[0] == "help") {
    std::fputs(kUsage, all.empty() ? stderr : stdout);
    return all.empty() ? fpo::gen::kExitUsage : fpo::gen::kExitOk;
  }
  if (all[0] == "--version") {
    std::puts("fpo " FPO_GENERATOR_VERSION);
    return fpo::gen::kExitOk;
  }
  const std::string command = all[0];
  const std::vector<std::string> args(all.begin() + 1, all.end());
  try {
    if (command == "generate") return fpo::gen::run_generate(args);
    if (command == "partition") return fpo::gen::run_partition(args);
    if (command == "order") return fpo::gen::run_order(args);
    if (command == "hierarchy") return fpo::gen::run_hierarchy(args);
    if (command == "prefixes") return fpo::gen::run_prefixes(args);
    if (command == "merge") return fpo::gen::run_merge(args);
    if (command == "export") return fpo::gen::run_export(args);
    if (command == "stats") return fpo::gen::run_stats(args);
    if (command == "spectrum") return fpo::gen::run_spectrum(args);
    if (command == "stratification") return fpo::gen::run_stratification(args);
    if (command == "upgrade") return fpo::gen::run_upgrade(args);
    if (command == "zoneplate") return fpo::gen::run_zoneplate(args);
    if (command == "render-bench") return fpo::gen::run_render_bench(args);
    std::fprintf(stderr, "fpo: unknown command '%s' (see 'fpo --help')\n", command.c_str());
    return fpo::gen::kExitUsage;
  } catch (const fpo::gen::UsageError& e) {
    std::fprintf(stderr, "fpo %s: %s (see 'fpo %s --help')\n", command.c_str(), e.what(), command.c_str());
    return fpo::gen::kExitUsage;
  } catch (const fpo::gen::StoreError& e) {
    std::fprintf(stderr, "fpo %s: %s\n", command.c_str(), e.what());
    return fpo::gen::kExitUsage;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fpo %s: error: %s\n", command.c_str(), e.what());
    return fpo::gen::kExitFailure;
  }
}
