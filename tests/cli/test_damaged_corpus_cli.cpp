// SPDX-License-Identifier: MIT
// The damaged-store corpus (support/damaged_corpus.h) through the fpo
// command's read-only commands: stats, export in each format, the sampler
// table. The rule: exit 0 with correct output, or exit 1 or 2 with one line on
// stderr; never a signal, a hang or another exit code. FPO_CLI_CORPUS_CASES
// sets the number of cases (default 120).
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "support/cli_runner.h"
#include "support/damaged_corpus.h"
#include "support/test_helpers.h"

namespace {

using fpo_test::CliRun;
using fpo_test::TempDir;

// A command of the corpus run and what its output must be on exit 0.
struct Command {
  std::string args;
  size_t points;  // txt output: this many "x y" lines in [0,1); 0: not checked
};

std::vector<Command> commands(const std::string& store, const std::string& out) {
  return {
      {"stats --store " + store, 0},
      {"stats --store " + store + " --sets", 0},
      {"export --store " + store + " --n 64 --stored-seed 0", 64},
      {"export --store " + store + " --n 64 --stored-seed 1 --subsets 4 --subset 1", 16},
      {"export --store " + store + " --n 256 --stored-seed 0 --progressive", 256},
      {"export --store " + store + " --set-id 9 --format json", 0},
      {"export --store " + store + " --format table --spp 16,64 --out " + out, 0},
  };
}

// Why a run broke the rule, or "".
std::string broken(const CliRun& run, const Command& c) {
  if (run.exit_code == 124) return "hung (killed after 30 s)";
  if (run.exit_code < 0 || run.exit_code > 2) return "exit " + std::to_string(run.exit_code);
  if (run.exit_code != 0) {
    if (run.err.empty() || run.err.back() != '\n' || run.err.find('\n') != run.err.size() - 1)
      return "exit " + std::to_string(run.exit_code) + " without one line on stderr: '" + run.err + "'";
    return "";
  }
  if (c.points == 0) return "";
  const std::vector<double> xy = fpo_test::parse_txt(run.out);
  if (xy.size() != 2 * c.points) return "exit 0 with " + std::to_string(xy.size() / 2) + " points";
  for (double v : xy)
    if (!(v >= 0.0 && v < 1.0)) return "exit 0 with a coordinate " + std::to_string(v);
  return "";
}

TEST(DamagedCorpusCli, EveryReadOnlyCommandExitsCleanlyOnEveryCase) {
  const char* env = std::getenv("FPO_CLI_CORPUS_CASES");
  const uint32_t cases = env != nullptr && *env != '\0' ? static_cast<uint32_t>(std::strtoul(env, nullptr, 10)) : 120;
  TempDir dir;
  const std::string base = dir.file("base.fpo");
  fpo_corpus::write_base_store(base);
  for (const Command& c : commands(base, dir.file("table.bin"))) {
    const CliRun run = fpo_test::run_fpo(c.args, dir);
    ASSERT_EQ(run.exit_code, 0) << c.args << ": " << run.err;
    ASSERT_EQ(broken(run, c), "") << c.args;
  }
  int failed = 0;
  for (uint32_t i = 0; i < cases; ++i) {
    const std::string store = dir.file("case.fpo");
    const std::string what = fpo_corpus::write_case(base, 7, i, store);
    for (const Command& c : commands(store, dir.file("table.bin"))) {
      const CliRun run = fpo_test::run_fpo(c.args, dir, 30);  // a hang: exit 124
      const std::string why = broken(run, c);
      if (!why.empty() && ++failed <= 20) ADD_FAILURE() << what << "\n  fpo " << c.args << ": " << why;
    }
  }
  EXPECT_EQ(failed, 0) << "of " << cases << " cases";
}

}  // namespace
