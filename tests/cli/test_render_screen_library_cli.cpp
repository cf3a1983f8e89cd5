// SPDX-License-Identifier: MIT
// fpo render-bench --screen's fpo-screen row: the runtime library's
// screen-key sampler over the key tiles fpo screen-keys stored, with the
// 8-frame comparison in DIR/screen-frames.txt; a store without the tiles is
// refused with the library's message naming fpo screen-keys.
#include <gtest/gtest.h>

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

}  // namespace

TEST(RenderScreenLibraryCli, TheLibraryRowAndItsFramesComeFromTheStoredKeys) {
  TempDir dir;
  const std::string store = dir.file("s.fpo"), out = dir.file("screen");
  ASSERT_EQ(run_fpo("generate --store " + store + " --method fpo-net --n 2,4 --seeds 0-1 --quiet", dir).exit_code, 0);
  const auto missing = run_fpo("render-bench --store " + store + " --screen " + out +
                                   " --spp 4 --seeds 2 --size 16 --method fpo-net --samplers fpo,fpo-screen --quiet",
                               dir);
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("fpo screen-keys --store STORE --method fpo-net --spp 4"), std::string::npos)
      << missing.err;
  const auto keys =
      run_fpo("screen-keys --store " + store + " --spp 1,4 --tile 8 --integrands 16 --sweeps 2 --quiet", dir);
  ASSERT_EQ(keys.exit_code, 0) << keys.err;
  const auto run = run_fpo("render-bench --store " + store + " --screen " + out +
                               " --spp 1,4 --seeds 2 --size 16 --method fpo-net --samplers fpo,fpo-screen --quiet",
                           dir);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(slurp(out + "/screen.txt").find("fpo-screen"), std::string::npos);
  const std::string frames = slurp(out + "/screen-frames.txt");
  for (const char* row : {"keyless x8", "fpo-screen x8 seeds", "fpo-screen x8 frames"})
    EXPECT_NE(frames.find(row), std::string::npos) << row << "\n" << frames;
  EXPECT_NE(run.out.find("8 accumulated frames"), std::string::npos);
}
