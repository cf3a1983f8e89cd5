// SPDX-License-Identifier: MIT
// fpo render-bench end to end: the table printed and stored, readable through
// both views, reruns replacing rows, and bad input refused before any write.
#include <fpo/fpo.h>
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <algorithm>
#include <string>
#include <vector>

#include "support/cli_runner.h"

using fpo_test::run_fpo;
using fpo_test::TempDir;

namespace {

std::vector<std::vector<std::string>> query(const std::string& path, const std::string& sql) {
  sqlite3* db = nullptr;
  sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr);
  sqlite3_stmt* stmt = nullptr;
  std::vector<std::vector<std::string>> rows;
  if (sqlite3_prepare_v2(db, sql.c_str(), -1, &stmt, nullptr) == SQLITE_OK)
    while (sqlite3_step(stmt) == SQLITE_ROW) {
      std::vector<std::string> row;
      for (int i = 0; i < sqlite3_column_count(stmt); ++i) {
        const unsigned char* text = sqlite3_column_text(stmt, i);
        row.push_back(text ? reinterpret_cast<const char*>(text) : "NULL");
      }
      rows.push_back(row);
    }
  sqlite3_finalize(stmt);
  sqlite3_close(db);
  return rows;
}

class RenderBenchCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir;
    store_ = dir_->file("r.sqlite");
    const auto run = run_fpo("generate --store " + store_ + " --n 4,16 --seeds 0-1 --max-passes 40 --quiet", *dir_);
    ASSERT_EQ(run.exit_code, 0) << run.err;
  }
  static void TearDownTestSuite() { delete dir_; }
  static TempDir* dir_;
  static std::string store_;
};
TempDir* RenderBenchCli::dir_ = nullptr;
std::string RenderBenchCli::store_;

}  // namespace

TEST_F(RenderBenchCli, PrintsAndStoresTheTableAndTheViewsRankIt) {
  const auto run = run_fpo("render-bench --store " + store_ + " --spp 4,16 --seeds 3 --size 8 --quiet " +
                               "--samplers random,jittered,fpo,fpo+baker",
                           *dir_);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(run.err, "");  // --quiet
  EXPECT_NE(run.out.find("disc-edge"), std::string::npos);
  EXPECT_NE(run.out.find("fpo+baker"), std::string::npos);
  EXPECT_NE(run.out.find("stored 56 rows"), std::string::npos) << run.out;

  // 7 integrands x 2 spp x 4 samplers.
  EXPECT_EQ(query(store_, "SELECT count(*) FROM render_bench_result")[0][0], "56");
  EXPECT_EQ(
      query(store_, "SELECT count(*) FROM render_bench_result WHERE sampler = 'random' AND ratio_to_random = 1")[0][0],
      "14");
  // The fpo row is the runtime library's sampler.
  EXPECT_EQ(query(store_, "SELECT DISTINCT sets FROM render_bench_result WHERE sampler = 'fpo'")[0][0],
            "fpo_sampler fpo-global every stored seed");
  EXPECT_EQ(query(store_, "SELECT count(*) FROM render_bench_result WHERE sampler = 'jittered' AND sets IS NULL")[0][0],
            "14");
  // One winner per (integrand, spp), and it has the lowest MSE.
  const auto winners = query(store_, "SELECT integrand, spp, winner, mse FROM render_bench_ranking WHERE rank = 1");
  ASSERT_EQ(winners.size(), 14u);
  for (const auto& w : winners) {
    const auto lowest =
        query(store_, "SELECT min(mse) FROM render_bench_result WHERE integrand = '" + w[0] + "' AND spp = " + w[1]);
    EXPECT_EQ(lowest[0][0], w[3]);
  }
  EXPECT_EQ(query(store_, "SELECT count(*) FROM render_bench_ranking WHERE rank = 1 AND tied_with_winner = 1")[0][0],
            "14");
  // Random never wins at 16 spp: every other sampler stratifies.
  EXPECT_EQ(query(store_,
                  "SELECT count(*) FROM render_bench_ranking WHERE rank = 1 AND spp = 16 AND winner = 'random'")[0][0],
            "0");
  // FPO's ratios: owen-sobol was not run, jittered was.
  const auto fpo = query(store_, "SELECT fpo_over_owen_sobol, fpo_over_jittered > 0 FROM render_bench_fpo");
  ASSERT_EQ(fpo.size(), 14u);
  EXPECT_EQ(fpo[0][0], "NULL");
  EXPECT_EQ(fpo[0][1], "1");

  // A rerun of the same cells replaces them.
  ASSERT_EQ(run_fpo("render-bench --store " + store_ + " --spp 4 --seeds 2 --size 8 --quiet --samplers random " +
                        "--integrands smooth",
                    *dir_)
                .exit_code,
            0);
  EXPECT_EQ(query(store_, "SELECT count(*) FROM render_bench_result")[0][0], "56");
  EXPECT_EQ(
      query(
          store_,
          "SELECT seeds FROM render_bench_result WHERE integrand = 'smooth' AND spp = 4 AND sampler = 'random'")[0][0],
      "2");
}

TEST_F(RenderBenchCli, StoredSetsOfAnyMethodServeAsASampler) {
  const std::string store = dir_->file("methods.sqlite");
  ASSERT_EQ(run_fpo("generate --store " + store + " --n 16 --seeds 0-1 --max-passes 40 --quiet", *dir_).exit_code, 0);
  ASSERT_EQ(run_fpo("generate --store " + store + " --n 16 --seeds 0-1 --method jittered --quiet", *dir_).exit_code, 0);
  const auto run =
      run_fpo("render-bench --store " + store + " --spp 16 --seeds 2 --size 8 --quiet " +
                  "--integrands smooth --samplers fpo,fpo-sampler,set:fpo-global,set:jittered,set:jittered+d4",
              *dir_);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  // fpo is the library's sampler under another name: the same estimates;
  // set:fpo-global is the benchmark's own randomisation of the same sets.
  EXPECT_EQ(
      query(store, "SELECT count(DISTINCT mse) FROM render_bench_result WHERE sampler IN ('fpo', 'fpo-sampler')")[0][0],
      "1");
  EXPECT_EQ(
      query(store,
            "SELECT count(DISTINCT mse) FROM render_bench_result WHERE sampler IN ('fpo', 'set:fpo-global')")[0][0],
      "2");
  EXPECT_EQ(query(store, "SELECT sets FROM render_bench_result WHERE sampler = 'set:fpo-global'")[0][0],
            "fpo-global seeds 0,1");
  EXPECT_EQ(query(store, "SELECT sets FROM render_bench_result WHERE sampler = 'set:jittered+d4'")[0][0],
            "jittered seeds 0,1");
  // +strata needs n-rooks sets: jittered sets of n = 16 are (one per 1/4 cell, not per 1/16 column).
  const auto strata =
      run_fpo("render-bench --store " + store + " --spp 16 --seeds 2 --size 8 --samplers set:jittered+strata", *dir_);
  EXPECT_EQ(strata.exit_code, 2);
  EXPECT_NE(strata.err.find("not n-rooks"), std::string::npos) << strata.err;
  EXPECT_EQ(run_fpo("render-bench --store " + store + " --spp 16 --seeds 2 --size 8 --samplers random+strata", *dir_)
                .exit_code,
            2);
  const auto missing =
      run_fpo("render-bench --store " + store + " --spp 16 --seeds 2 --size 8 --samplers set:lloyd", *dir_);
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("lloyd"), std::string::npos) << missing.err;
}

TEST_F(RenderBenchCli, LibrarySamplerRowsReadTheStoreThroughTheRuntime) {
  const std::string store = dir_->file("library.sqlite");
  ASSERT_EQ(run_fpo("generate --store " + store + " --n 16 --seeds 0-1 --max-passes 40 --quiet", *dir_).exit_code, 0);
  ASSERT_EQ(run_fpo("generate --store " + store + " --n 16 --seeds 0-1 --method fpo-nrooks --quiet", *dir_).exit_code,
            0);
  // Net sets too, for the XOR shift of fpo-net rows.
  ASSERT_EQ(run_fpo("generate --store " + store + " --n 16 --seeds 0-1 --method fpo-net --quiet", *dir_).exit_code, 0);
  const auto run = run_fpo("render-bench --store " + store + " --spp 16 --seeds 2 --size 8 --quiet " +
                               "--integrands disc-edge,pixel-x-light --samplers fpo,fpo-sampler,fpo-sampler:fpo-nrooks",
                           *dir_);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(
      query(store, "SELECT count(*) FROM render_bench_result WHERE sampler LIKE 'fpo-sampler%' AND mse > 0")[0][0],
      "4");
  EXPECT_EQ(query(store, "SELECT sets FROM render_bench_result WHERE sampler = 'fpo-sampler:fpo-nrooks'")[0][0],
            "fpo_sampler fpo-nrooks every stored seed");
#ifdef FPO_STRATA_ALL
  // The library's strata option: its default (fpo-net sets at 16 spp), or the method named.
  const auto strata =
      run_fpo("render-bench --store " + store + " --spp 16 --seeds 2 --size 8 --quiet " +
                  "--integrands half-plane --samplers fpo-sampler+strata,fpo-sampler:fpo-nrooks+strata-pixel",
              *dir_);
  ASSERT_EQ(strata.exit_code, 0) << strata.err;
  EXPECT_EQ(query(store, "SELECT sets FROM render_bench_result WHERE sampler = 'fpo-sampler+strata'")[0][0],
            "fpo_sampler default method every stored seed strata all");
  EXPECT_EQ(
      query(store, "SELECT sets FROM render_bench_result WHERE sampler = 'fpo-sampler:fpo-nrooks+strata-pixel'")[0][0],
      "fpo_sampler fpo-nrooks every stored seed strata pixel");
  // fpo-global sets are not n-rooks: the library refuses them with strata.
  EXPECT_EQ(
      run_fpo("render-bench --store " + store + " --spp 16 --seeds 2 --size 8 --samplers fpo-sampler:fpo+strata", *dir_)
          .exit_code,
      2);
#endif
  // --missing-spp prefix: the library's default, a prefix of the 16-point sets at 4 spp.
  const auto prefix = run_fpo("render-bench --store " + store +
                                  " --spp 4 --seeds 2 --size 8 --quiet --integrands smooth --samplers fpo-sampler "
                                  "--missing-spp prefix",
                              *dir_);
  ASSERT_EQ(prefix.exit_code, 0) << prefix.err;
  EXPECT_EQ(query(store, "SELECT sets FROM render_bench_result WHERE sampler = 'fpo-sampler' AND spp = 4")[0][0],
            "fpo_sampler fpo-global every stored seed missing spp prefix");
  EXPECT_EQ(
      run_fpo("render-bench --store " + store + " --spp 16 --seeds 2 --size 8 --missing-spp teapot", *dir_).exit_code,
      2);
  // The fpo row is the library's sampler: the same estimates as fpo-sampler.
  EXPECT_EQ(query(store,
                  "SELECT count(DISTINCT mse) FROM render_bench_result WHERE integrand = 'disc-edge' AND sampler IN "
                  "('fpo', 'fpo-sampler')")[0][0],
            "1");
  for (const char* bad : {"--spp 4 --samplers fpo-sampler",  // no set of n = 4: the library refuses
                          "--spp 16 --samplers fpo-sampler:lloyd", "--spp 16 --samplers fpo-sampler:",
                          "--spp 16 --samplers random+strata-pixel", "--spp 16 --samplers set:fpo-nrooks+strata-pixel",
#ifndef FPO_STRATA_ALL
                          "--spp 16 --samplers fpo-sampler:fpo-nrooks+strata",  // this runtime has no strata option
#endif
                          "--spp 16 --samplers fpo-sampler+strata-pixel+strata"}) {
    const auto refused = run_fpo("render-bench --store " + store + " --seeds 2 --size 8 " + bad, *dir_);
    EXPECT_EQ(refused.exit_code, 2) << bad;
    EXPECT_EQ(std::count(refused.err.begin(), refused.err.end(), '\n'), 1) << bad << ": " << refused.err;
  }
}

TEST_F(RenderBenchCli, PrefixRowsTakeTheFirstSamplesOfANestedOrder) {
  const std::string store = dir_->file("prefix.sqlite");
  ASSERT_EQ(run_fpo("generate --store " + store + " --n 4,16 --seeds 0-1 --max-passes 40 --quiet", *dir_).exit_code, 0);
  // Without an order the prefix rows are refused, naming the command that makes one.
  const auto unordered =
      run_fpo("render-bench --store " + store + " --spp 4 --seeds 2 --size 8 --samplers prefix:fpo", *dir_);
  EXPECT_EQ(unordered.exit_code, 2);
  EXPECT_NE(unordered.err.find("fpo order"), std::string::npos) << unordered.err;
  ASSERT_EQ(run_fpo("order --store " + store + " --n 16 --quiet", *dir_).exit_code, 0);
  ASSERT_EQ(run_fpo("generate --store " + store + " --n 16 --seeds 0-1 --max-passes 40 --progressive --quiet", *dir_)
                .exit_code,
            0);
  const auto run =
      run_fpo("render-bench --store " + store + " --spp 4,16 --seeds 2 --size 8 --quiet " +
                  "--integrands smooth,disc-edge --samplers set:fpo,prefix:fpo/greedy,prefix:fpo-progressive",
              *dir_);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(query(store, "SELECT count(*) FROM render_bench_result WHERE sampler LIKE 'prefix:%'")[0][0], "8");
  EXPECT_EQ(query(store, "SELECT DISTINCT sets FROM render_bench_result WHERE sampler = 'prefix:fpo/greedy'")[0][0],
            "prefixes of fpo-global n 16 in greedy order seeds 0,1");
  EXPECT_EQ(
      query(store, "SELECT DISTINCT sets FROM render_bench_result WHERE sampler = 'prefix:fpo-progressive'")[0][0],
      "prefixes of fpo-progressive n 16 in progressive order seeds 0,1");
  // At spp = n the prefix is the whole set: the set:fpo row's estimates, summed in another order.
  EXPECT_EQ(query(store,
                  "SELECT count(*) FROM render_bench_result AS a JOIN render_bench_result AS b USING (integrand, spp) "
                  "WHERE a.sampler = 'set:fpo' AND b.sampler = 'prefix:fpo/greedy' AND spp = 16 AND "
                  "abs(a.mse - b.mse) <= 1e-12 * a.mse")[0][0],
            "2");
  // At spp 4 it is 4 of the 16 points, not the stored 4-point sets.
  EXPECT_EQ(
      query(store,
            "SELECT count(*) FROM render_bench_result AS a JOIN render_bench_result AS b USING (integrand, spp) "
            "WHERE a.sampler = 'set:fpo' AND b.sampler = 'prefix:fpo/greedy' AND spp = 4 AND a.mse <> b.mse")[0][0],
      "2");
  // --prefix-n next: per spp the next stored n; /stored: the points as stored, no nested order.
  const auto next = run_fpo("render-bench --store " + store + " --spp 12 --seeds 2 --size 8 --quiet --prefix-n next " +
                                "--integrands smooth --samplers prefix:fpo/stored,prefix:fpo/greedy,cmj,mj-spaced",
                            *dir_);
  ASSERT_EQ(next.exit_code, 2) << "mj-spaced needs a square spp";
  const auto next12 = run_fpo("render-bench --store " + store + " --spp 12 --seeds 2 --size 8 --quiet --prefix-n " +
                                  "next --integrands smooth --samplers prefix:fpo/stored,prefix:fpo/greedy,cmj",
                              *dir_);
  ASSERT_EQ(next12.exit_code, 0) << next12.err;
  EXPECT_EQ(query(store, "SELECT sets FROM render_bench_result WHERE sampler = 'prefix:fpo/stored' AND spp = 12")[0][0],
            "prefixes of fpo-global n 16 in stored order seeds 0,1");
  EXPECT_EQ(query(store, "SELECT sets FROM render_bench_result WHERE sampler = 'prefix:fpo/greedy' AND spp = 12")[0][0],
            "prefixes of fpo-global n 16 in greedy order seeds 0,1");
  for (const char* bad : {"--spp 16 --prefix-n 4 --samplers prefix:fpo",  // spp above n
                          "--spp 16 --samplers set:fpo+owen",             // not a net
                          "--spp 16 --samplers set:fpo+mj",               // not multi-jittered
                          "--spp 16 --samplers set:fpo+xor",              // not n-rooks
                          "--spp 16 --samplers cmj+mj",                   // not a set sampler
                          "--spp 16 --samplers prefix:fpo/teapot", "--spp 16 --samplers prefix:",
                          "--spp 16 --samplers prefix:fpo/halving",  // no halving order stored
                          "--spp 4 --prefix-n 1 --samplers prefix:fpo"}) {
    const auto refused = run_fpo("render-bench --store " + store + " --seeds 2 --size 8 " + bad, *dir_);
    EXPECT_EQ(refused.exit_code, 2) << bad;
    EXPECT_EQ(std::count(refused.err.begin(), refused.err.end(), '\n'), 1) << bad << ": " << refused.err;
  }
}

TEST_F(RenderBenchCli, HelpNamesEveryIntegrandAndSampler) {
  const auto run = run_fpo("render-bench --help", *dir_);
  ASSERT_EQ(run.exit_code, 0);
  for (const char* word : {"zoneplate-pixel", "disc-edge", "smooth", "pixel-x-light", "half-plane", "square-light",
                           "random", "jittered", "owen-sobol", "pmj02", "fpo", "set:METHOD", "prefix:METHOD",
                           "fpo-sampler", "--prefix-n", "+d4", "+baker", "render_bench_ranking"})
    EXPECT_NE(run.out.find(word), std::string::npos) << word;
}

TEST_F(RenderBenchCli, BadInputIsOneLineAndExitTwoAndLeavesTheStoreAlone) {
  const std::string store = dir_->file("untouched.sqlite");
  ASSERT_EQ(run_fpo("generate --store " + store + " --n 16 --seeds 0 --max-passes 5 --quiet", *dir_).exit_code, 0);
  const std::string before = query(store, "SELECT count(*) FROM sqlite_master")[0][0];
  const std::vector<std::string> bad = {
      "--spp 16",                                   // no store
      "--store " + store + " --samplers teapot",    // unknown sampler
      "--store " + store + " --integrands teapot",  // unknown integrand
      "--store " + store + " --seeds 1",            // no standard error
      "--store " + store + " --size 0",
      "--store " + store + " --spp 0",
      "--store " + store + " --spp 8 --samplers jittered",  // not a square
      "--store " + store + " --spp 64 --samplers fpo",      // no set of n = 64
      "--store " + dir_->file("missing.sqlite"),
      "--store " + store + " --frobnicate",
      "--store " + store + " --samplers set:",
  };
  for (const std::string& args : bad) {
    const auto run = run_fpo("render-bench " + args, *dir_);
    EXPECT_EQ(run.exit_code, 2) << args << ": " << run.err;
    EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << args << ": " << run.err;
    EXPECT_EQ(run.out, "") << args;
  }
  EXPECT_EQ(query(store, "SELECT count(*) FROM render_bench_result")[0][0], "0");
  EXPECT_EQ(query(store, "SELECT count(*) FROM sqlite_master")[0][0], before);
}
