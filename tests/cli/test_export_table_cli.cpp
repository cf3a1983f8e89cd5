// SPDX-License-Identifier: MIT
// fpo export --format table | c-header: the header-only sampler over the
// exported table gives the library sampler's samples bit for bit (every pixel
// of a 64 x 64 block, 4 dimensions, every index, spp 1 to 64); the C array
// holds the same words; bad arguments give one line and a non-zero exit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "fpo/fpo.h"
#include "fpo/sample.h"
#include "support/cli_runner.h"
#include "support/test_helpers.h"

namespace {

using fpo_test::run_fpo;
using fpo_test::TempDir;

std::vector<float> read_table(const std::string& path) {
  const std::string bytes = fpo_test::read_file(path);
  std::vector<float> t(bytes.size() / 4);
  for (size_t i = 0; i < t.size(); ++i) {
    uint32_t bits = 0;
    for (int b = 0; b < 4; ++b) bits |= uint32_t{static_cast<unsigned char>(bytes[4 * i + b])} << (8 * b);
    std::memcpy(&t[i], &bits, sizeof bits);
  }
  return t;
}

class ExportTableCli : public testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir;
    const auto run = run_fpo("generate --store " + dir_->file("s.fpo") + " --n 16,32,64 --seeds 0-1 --quiet", *dir_);
    ASSERT_EQ(run.exit_code, 0) << run.err;
  }
  static void TearDownTestSuite() { delete dir_; }
  static std::string store() { return dir_->file("s.fpo"); }
  static TempDir* dir_;
};
TempDir* ExportTableCli::dir_ = nullptr;

TEST_F(ExportTableCli, HeaderOverTheExportedTableEqualsTheLibrarySampler) {
  const std::string out = dir_->file("t.bin");
  const auto run = run_fpo("export --store " + store() + " --format table --spp 1-64 --out " + out, *dir_);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.err.find("spp 5 is not stored: served by the first 5 points of sets of 16"), std::string::npos)
      << run.err;
  const std::vector<float> table = read_table(out);
  ASSERT_EQ(fpo_sample_table_check(table.data(), table.size()), 0);
  ASSERT_EQ(static_cast<uint32_t>(table[2]), 64u);

  fpo_store* s = nullptr;
  ASSERT_EQ(fpo_store_open(store().c_str(), nullptr, &s), FPO_OK) << fpo_open_errmsg();
  const uint32_t seed = 11;
  for (uint32_t spp = 1; spp <= 64; ++spp) {
    fpo_sampler_options o;
    fpo_sampler_options_init(&o, spp);
    o.seed = seed;
    o.strata = FPO_STRATA_NONE;  // what fpo export --format table serves without --strata
    o.missing_spp = FPO_MISSING_SPP_PREFIX;
    fpo_sampler* sampler = nullptr;
    ASSERT_EQ(fpo_sampler_create(s, &o, &sampler), FPO_OK) << fpo_store_errmsg(s);
    const int32_t e = fpo_sample_find(table.data(), spp);
    ASSERT_GE(e, 0);
    for (uint32_t py = 0; py < 64; ++py)
      for (uint32_t px = 0; px < 64; ++px)
        for (uint32_t dim = 0; dim < 4; ++dim)
          for (uint32_t i = 0; i < spp; ++i) {
            float lib[2], hdr[2];
            ASSERT_EQ(fpo_sampler_sample_2d(sampler, px, py, i, dim, lib), FPO_OK);
            fpo_sample_2d(table.data(), static_cast<uint32_t>(e), px, py, i, dim, seed, hdr);
            ASSERT_EQ(std::memcmp(lib, hdr, sizeof lib), 0) << "spp " << spp << " pixel " << px << "," << py;
          }
    fpo_sampler_destroy(sampler);
  }
  fpo_store_close(s);
}

TEST_F(ExportTableCli, CHeaderHoldsTheSameWords) {
  const std::string bin = dir_->file("u.bin"), hdr = dir_->file("u.h");
  ASSERT_EQ(run_fpo("export --store " + store() + " --format table --spp 4,16,32 --seed-count 1 --out " + bin, *dir_)
                .exit_code,
            0);
  const auto run = run_fpo(
      "export --store " + store() + " --format c-header --spp 4,16,32 --seed-count 1 --name my_table --out " + hdr,
      *dir_);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::vector<float> table = read_table(bin);
  const std::string text = fpo_test::read_file(hdr);
  EXPECT_NE(text.find("#define my_table_WORDS " + std::to_string(table.size()) + "u"), std::string::npos);
  const size_t open = text.find("static const float my_table[" + std::to_string(table.size()) + "] = {");
  ASSERT_NE(open, std::string::npos);
  const char* p = text.c_str() + text.find('{', open) + 1;
  std::vector<float> parsed;
  for (char* end = nullptr;; p = end + 1) {  // "%af," items
    const float v = std::strtof(p, &end);
    if (end == p) break;
    parsed.push_back(v);
    if (*end == 'f') ++end;
    if (*end != ',') break;
  }
  ASSERT_EQ(parsed.size(), table.size());
  EXPECT_EQ(std::memcmp(parsed.data(), table.data(), table.size() * sizeof(float)), 0);
}

TEST_F(ExportTableCli, BadArgumentsFailWithOneLine) {
  const std::string base = "export --store " + store() + " ";
  struct Case {
    std::string args;
    int exit_code;
    std::string says;
  } cases[] = {
      {"--format table --spp 0 --out x.bin", 2, "--spp: 0 is outside"},
      {"--format table --spp 4", 2, "needs --out"},
      {"--format c-header --spp 4 --name 1abc", 2, "not a C identifier"},
      // Sets the store lacks: the request cannot be served as given (exit 2).
      {"--format table --spp 5 --fail-missing --out " + dir_->file("v.bin"), 2, "no sets of 5 points"},
      {"--format table --spp 65 --out " + dir_->file("v.bin"), 2, "none larger"},
      {"--format table --spp 16 --subsets 3 --out " + dir_->file("v.bin"), 2, "split into 3"},
  };
  for (const Case& c : cases) {
    const auto run = run_fpo(base + c.args, *dir_);
    EXPECT_EQ(run.exit_code, c.exit_code) << c.args << ": " << run.err;
    EXPECT_NE(run.err.find(c.says), std::string::npos) << c.args << ": " << run.err;
    EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << c.args << ": " << run.err;
  }
  const auto missing = run_fpo("export --store " + dir_->file("none.fpo") + " --format table --spp 4 --out x", *dir_);
  EXPECT_EQ(missing.exit_code, 2);  // no store there: unusable, as for every command
}

// --strata: n-rooks sets (fpo-nrooks, the default) with the stratum-keeping
// shift, and with --method fpo-net net sets with its XOR form.
class ExportStrataCli : public testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir;
    auto run = run_fpo("generate --store " + store() + " --n 16,24 --seeds 0-1 --method fpo-nrooks --quiet", *dir_);
    ASSERT_EQ(run.exit_code, 0) << run.err;
    run = run_fpo("generate --store " + store() + " --n 16 --seeds 0 --quiet", *dir_);
    ASSERT_EQ(run.exit_code, 0) << run.err;
    run = run_fpo("generate --store " + store() + " --n 16 --seeds 0-1 --method fpo-net --quiet", *dir_);
    ASSERT_EQ(run.exit_code, 0) << run.err;
  }
  static void TearDownTestSuite() { delete dir_; }
  static std::string store() { return dir_->file("s.fpo"); }
  // The exported table (default method, spp 16 and 24; or fpo-net, spp 16)
  // equals the library's sampler bit for bit, with the flags of its shift.
  static void check_export(const char* mode, bool nets) {
    const std::string out = dir_->file(std::string(mode) + (nets ? "-nets" : "") + ".bin");
    const std::string method = nets ? " --method fpo-net --spp 16" : " --spp 16,24";
    const auto run = run_fpo(
        "export --store " + store() + " --format table" + method + " --strata " + mode + " --out " + out, *dir_);
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const std::vector<float> table = read_table(out);
    ASSERT_EQ(fpo_sample_table_check(table.data(), table.size()), 0);
    EXPECT_EQ(table[0], nets ? 3.0f : 2.0f);  // 3: XOR entries
    fpo_store* s = nullptr;
    ASSERT_EQ(fpo_store_open(store().c_str(), nullptr, &s), FPO_OK) << fpo_open_errmsg();
    for (uint32_t spp : nets ? std::vector<uint32_t>{16} : std::vector<uint32_t>{16, 24}) {
      fpo_sampler_options o;
      fpo_sampler_options_init(&o, spp);
      o.seed = 4;
      o.method = nets ? "fpo-net" : nullptr;
      o.strata = std::strcmp(mode, "all") == 0 ? FPO_STRATA_ALL : FPO_STRATA_PIXEL;
      o.missing_spp = FPO_MISSING_SPP_PREFIX;  // fpo export's rule without --fail-missing
      fpo_sampler* sampler = nullptr;
      ASSERT_EQ(fpo_sampler_create(s, &o, &sampler), FPO_OK) << fpo_store_errmsg(s);
      const int32_t e = fpo_sample_find(table.data(), spp);
      ASSERT_GE(e, 0);
      EXPECT_EQ(fpo_sample_entry_at(table.data(), static_cast<uint32_t>(e)).flags,
                (o.strata == FPO_STRATA_ALL ? FPO_SAMPLE_FLAG_STRATA_ALL : FPO_SAMPLE_FLAG_STRATA_PIXEL) |
                    (nets ? FPO_SAMPLE_FLAG_STRATA_XOR : 0u));
      for (uint32_t py = 0; py < 32; ++py)
        for (uint32_t px = 0; px < 32; ++px)
          for (uint32_t dim : {FPO_SAMPLE_PIXEL_DIM, 0u, 1u, 2u})
            for (uint32_t i = 0; i < spp; ++i) {
              float lib[2], hdr[2];
              ASSERT_EQ(fpo_sampler_sample_2d(sampler, px, py, i, dim, lib), FPO_OK);
              fpo_sample_2d(table.data(), static_cast<uint32_t>(e), px, py, i, dim, 4, hdr);
              ASSERT_EQ(std::memcmp(lib, hdr, sizeof lib), 0) << mode << " spp " << spp << " dim " << dim;
            }
      fpo_sampler_destroy(sampler);
    }
    fpo_store_close(s);
  }
  static TempDir* dir_;
};
TempDir* ExportStrataCli::dir_ = nullptr;

TEST_F(ExportStrataCli, HeaderOverTheExportedTableEqualsTheLibrarySampler) {
  for (const bool nets : {false, true})
    for (const char* mode : {"pixel", "all"}) check_export(mode, nets);
}

TEST_F(ExportStrataCli, BadArgumentsFailWithOneLine) {
  const std::string base = "export --store " + store() + " --format table --out " + dir_->file("v.bin") + " ";
  struct Case {
    std::string args;
    int exit_code;
    std::string says;
  } cases[] = {
      {"--spp 16 --strata rows", 2, "--strata: 'rows' is not none, pixel or all"},
      // The store cannot serve these: exit 2, as a missing set.
      {"--spp 20 --strata pixel", 2, "a prefix of a larger n-rooks set is not n-rooks"},
      {"--spp 16 --strata all --method fpo-global", 2, "not n-rooks"},
      {"--spp 16 --strata all --subsets 2", 2, "k >= 2"},
  };
  for (const Case& c : cases) {
    const auto run = run_fpo(base + c.args, *dir_);
    EXPECT_EQ(run.exit_code, c.exit_code) << c.args << ": " << run.err;
    EXPECT_NE(run.err.find(c.says), std::string::npos) << c.args << ": " << run.err;
    EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << c.args << ": " << run.err;
  }
}

}  // namespace
