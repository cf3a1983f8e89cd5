// SPDX-License-Identifier: MIT
// fpo spectrum and fpo zoneplate end to end: files written and readable,
// summaries stored, the paper's ordering (FPO beats random), bad input.
#include <gtest/gtest.h>

#include <fstream>

#include "measures/exr_image.h"
#include "support/cli_runner.h"
#include "support/shared_store_suite.h"
#include "support/sql_rows.h"

using fpo_test::query_double;
using fpo_test::run_fpo;
using fpo_test::TempDir;

namespace {

class AnalysisCli : public fpo_test::SharedStoreSuite<AnalysisCli> {
 protected:
  static void SetUpTestSuite() {
    make_suite_dir("a.sqlite");
    for (const char* method : {"fpo", "random"}) {
      const auto run =
          run_fpo("generate --store " + store_ + " --n 16,256 --seeds 0-3 --quiet --method " + method, *dir_);
      ASSERT_EQ(run.exit_code, 0) << run.err;
    }
  }
};

}  // namespace

TEST_F(AnalysisCli, SpectrumWritesImageAndCsvAndStoresTheSummary) {
  const std::string exr = dir_->file("fpo.exr");
  const auto run = run_fpo("spectrum --store " + store_ + " --method fpo-global --n 256 --size 32 --out " + exr, *dir_);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const fpo::gen::analysis::ExrImage image = fpo::gen::analysis::read_exr(exr);
  EXPECT_EQ(image.width, 32);
  EXPECT_EQ(image.height, 32);
  ASSERT_EQ(image.channels.size(), 1u);
  // DC sits at the centre and holds P(0) = n.
  EXPECT_FLOAT_EQ(image.channels[0].values[16 * 32 + 16], 256.0f);
  std::ifstream csv(dir_->file("fpo.csv"));
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header, "ring,frequency,count,raps,anisotropy_db");

  const double nyquist = query_double(
      store_, "SELECT effective_nyquist FROM spectrum_summary WHERE method = 'fpo-global' AND n = 256 AND size = 32");
  EXPECT_GT(nyquist, 0.7);
  ASSERT_EQ(
      run_fpo("spectrum --store " + store_ + " --method random --n 256 --size 32 --out " + dir_->file("r.exr"), *dir_)
          .exit_code,
      0);
  EXPECT_LT(query_double(store_, "SELECT effective_nyquist FROM spectrum_summary WHERE method = 'random' AND n = 256"),
            nyquist);
  EXPECT_EQ(query_double(store_, "SELECT sets FROM spectrum_summary WHERE method = 'random' AND n = 256"), 4);
}

TEST_F(AnalysisCli, ZonePlateStoresMseAndFpoBeatsRandom) {
  for (const char* method : {"fpo-global", "random"}) {
    const auto run = run_fpo("zoneplate --store " + store_ + " --method " + method + " --spp 16 --size 64 --out " +
                                 dir_->file(std::string(method) + ".exr"),
                             *dir_);
    ASSERT_EQ(run.exit_code, 0) << run.err;
  }
  const auto mse = [&](const char* method, const char* filter) {
    return query_double(store_, std::string("SELECT mse FROM zoneplate_result WHERE method = '") + method +
                                    "' AND spp = 16 AND filter = '" + filter + "'");
  };
  for (const char* filter : {"box", "gaussian"}) {
    EXPECT_GT(mse("fpo-global", filter), 0) << filter;
    EXPECT_LT(mse("fpo-global", filter), mse("random", filter)) << filter;
  }
  const fpo::gen::analysis::ExrImage errors = fpo::gen::analysis::read_exr(dir_->file("fpo-global-error.exr"));
  EXPECT_EQ(errors.channels.size(), 2u);
  // The comparison view answers from SQL alone.
  EXPECT_GT(
      query_double(store_, "SELECT zoneplate_mse_spp16 FROM method_comparison WHERE method = 'random' AND n = 256"), 0);
}

TEST_F(AnalysisCli, BadInputFailsCleanly) {
  const std::string s = " --store " + store_;
  for (const std::string& args : std::vector<std::string>{
           "spectrum" + s + " --method fpo --n 256 --size 31 --out x.exr",
           "spectrum" + s + " --method fpo --n 300 --out " + dir_->file("x.exr"),
           "spectrum --store " + dir_->file("missing.sqlite") + " --method fpo --n 256 --out x.exr",
           "zoneplate" + s + " --method fpo --n 256 --spp 16 --out x.exr",
           "zoneplate" + s + " --method nope --spp 16 --out x.exr", "spectrum" + s + " --method fpo --n 256"}) {
    const auto run = run_fpo(args, *dir_);
    EXPECT_EQ(run.exit_code, 2) << args << "\n" << run.err;
    EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
  }
  EXPECT_FALSE(std::ifstream(dir_->file("missing.sqlite")));
}
