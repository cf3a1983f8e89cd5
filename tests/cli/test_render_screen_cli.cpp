// SPDX-License-Identifier: MIT
// fpo render-bench --screen end to end: the table, the spectrum CSV and the
// error crops written, the store left as it was, bad input refused before
// any work.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>

#include "support/cli_runner.h"

using fpo_test::run_fpo;
using fpo_test::TempDir;

namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

class RenderScreenCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir;
    store_ = dir_->file("s.sqlite");
    const auto run = run_fpo("generate --store " + store_ + " --n 2,4 --seeds 0-1 --max-passes 20 --quiet", *dir_);
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const auto nets = run_fpo("generate --store " + store_ + " --method fpo-net --n 2,4 --seeds 0-1 --quiet", *dir_);
    ASSERT_EQ(nets.exit_code, 0) << nets.err;
  }
  static void TearDownTestSuite() { delete dir_; }
  static TempDir* dir_;
  static std::string store_;
};
TempDir* RenderScreenCli::dir_ = nullptr;
std::string RenderScreenCli::store_;

}  // namespace

TEST_F(RenderScreenCli, WritesTheTableSpectrumAndCropsAndLeavesTheStore) {
  const std::string before = slurp(store_);
  const std::string out = dir_->file("screen");
  const auto run = run_fpo("render-bench --store " + store_ + " --screen " + out +
                               " --spp 1,4 --seeds 2 --size 16 --key-tile 8 --key-integrands 16 --key-sweeps 2"
                               " --samplers fpo,zsobol,screen-keys,screen-keys+xor --quiet",
                           *dir_);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(run.err, "");
  for (const char* name : {"screen-light", "screen-disc", "screen-smooth", "screen-keys+xor", "zsobol"})
    EXPECT_NE(run.out.find(name), std::string::npos) << name;
  EXPECT_EQ(slurp(out + "/screen.txt"), run.out.substr(0, run.out.rfind("wrote ")));
  // 3 integrands x 2 spp x 4 samplers x 8 radii, and the header.
  const std::string csv = slurp(out + "/screen-spectrum.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 3 * 2 * 4 * 8);
  const std::string pgm = slurp(out + "/screen-errors-screen-light-4.pgm");
  // 4 crops of 16 x 16 with 3 gaps of 2 columns.
  ASSERT_EQ(pgm.rfind("P5\n70 16\n255\n", 0), 0u) << pgm.substr(0, 16);
  EXPECT_EQ(pgm.size(), std::string("P5\n70 16\n255\n").size() + 70 * 16);
  EXPECT_EQ(slurp(store_), before);  // the screen mode never writes the store
}

TEST_F(RenderScreenCli, RefusesBadInputBeforeAnyWork) {
  const std::string out = dir_->file("bad");
  const std::string base = "render-bench --store " + store_ + " --screen " + out + " --seeds 2 ";
  for (const std::string& args :
       {base + "--samplers zsobol --spp 3", base + "--samplers nope", base + "--key-tile 12",
        base + "--key-integrands 4", base + "--size 4", base + "--samplers screen-keys --spp 8",
        base + "--samplers screen-keys:", base + "--samplers fpo --spp 8",
        "render-bench --store " + store_ + " --key-tile 8"}) {
    const auto run = run_fpo(args + " --quiet", *dir_);
    EXPECT_EQ(run.exit_code, 2) << args << ": " << run.err;
    EXPECT_NE(run.err, "") << args;
    EXPECT_EQ(run.err.find('\n'), run.err.size() - 1) << args << ": one line, " << run.err;
  }
  EXPECT_FALSE(std::ifstream(out + "/screen.txt").good());
}
