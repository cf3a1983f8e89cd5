// SPDX-License-Identifier: GPL-3.0-or-later
// fpo: generates farthest-point optimized point sets into an SQLite store.
#include <csignal>
#include <cstdio>
#include <cstring>
#include <exception>
#include <new>
#include <string>
#include <vector>

#include "cmd/cli.h"
#include "store/sqlite_statement.h"
#include "store/store.h"
#include "store/version.h"
#include "util/printable.h"

namespace {

using fpo::gen::printable;

constexpr const char* kUsage = R"(usage: fpo <command> [options]

Farthest-point optimized blue-noise point sets on the unit torus, stored in SQLite.

commands:
  generate   optimize point sets and write them to a store
  partition  split stored sets into k equal, well-distributed subsets
  order      add nested (progressive) orders to stored sets
  prefixes   measure every prefix of the stored nested orders
  merge      merge shard stores (fpo generate --shard) into one store
  export     write one stored set or subset (txt, csv, json or npy), or the
             sampler's table for a list of spp (table or c-header)
  stats      print the quality table of a store, or measure a point file
  spectrum   the periodogram of stored sets as an OpenEXR image, RAPS as CSV
  stratification  n-rooks / net flags and irregularity (psi6, spectrum peak) of stored sets
  zoneplate  render a zone-plate test with stored sets; EXR image and MSE
  render-bench  compare samplers on renderer-like integrals; MSE table to the store
  screen-keys  optimise the screen-space sampler's key tiles into a store
  upgrade    upgrade a store to the current schema version

Run 'fpo <command> --help' for a command's options (all of them, with the
jobs-file keys: docs/reference/cli.md). A store argument is a file path,
never an SQLite URI, empty or :memory:. A file fpo writes appears whole or
not at all.

exit codes (every command):
  0  done
  1  the work failed: a write or read error of the machine (full disk,
     file-size limit, I/O), a set that failed to generate, a merge conflict
     or a damaged shard (nothing of that shard is merged); no partial file
     is left behind
  2  the request cannot be served as given: a bad argument or jobs file, a
     store path that is not a usable store (missing, not fpo-tiles', newer,
     malformed), or a store without the set, partition, order or spp asked
     for; nothing is written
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
    if (command == "prefixes") return fpo::gen::run_prefixes(args);
    if (command == "merge") return fpo::gen::run_merge(args);
    if (command == "export") return fpo::gen::run_export(args);
    if (command == "stats") return fpo::gen::run_stats(args);
    if (command == "spectrum") return fpo::gen::run_spectrum(args);
    if (command == "stratification") return fpo::gen::run_stratification(args);
    if (command == "upgrade") return fpo::gen::run_upgrade(args);
    if (command == "zoneplate") return fpo::gen::run_zoneplate(args);
    if (command == "render-bench") return fpo::gen::run_render_bench(args);
    if (command == "screen-keys") return fpo::gen::run_screen_keys(args);
    std::fprintf(stderr, "fpo: unknown command '%s' (see 'fpo --help')\n", printable(command).c_str());
    return fpo::gen::kExitUsage;
  } catch (const fpo::gen::UsageError& e) {
    std::fprintf(stderr, "fpo %s: %s (see 'fpo %s --help')\n", command.c_str(), printable(e.what()).c_str(),
                 command.c_str());
    return fpo::gen::kExitUsage;
  } catch (const fpo::gen::StoreError& e) {
    std::fprintf(stderr, "fpo %s: %s\n", command.c_str(), printable(e.what()).c_str());
    return fpo::gen::kExitUsage;
  } catch (const fpo::gen::SqliteError& e) {
    const int code = fpo::gen::sqlite_exit_code(e.code());
    std::fprintf(stderr, "fpo %s: %s%s\n", command.c_str(),
                 code == fpo::gen::kExitUsage ? "unusable store: " : "error: ", printable(e.what()).c_str());
    return code;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "fpo %s: error: out of memory\n", command.c_str());
    return fpo::gen::kExitFailure;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fpo %s: error: %s\n", command.c_str(), printable(e.what()).c_str());
    return fpo::gen::kExitFailure;
  }
}
