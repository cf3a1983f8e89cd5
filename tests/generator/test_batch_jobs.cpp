// SPDX-License-Identifier: MIT
// The jobs file reader and the batch order: groups are validated exactly
// like the command line, bad files fail with one line naming the file, and
// shards partition the batch.
#include <gtest/gtest.h>

#include <set>

#include "batch/jobs.h"
#include "batch/jobs_file.h"
#include "cmd/cli.h"
#include "util/json_reader.h"

namespace {

using fpo::gen::JsonValue;

std::string usage_error(const std::string& text) {
  try {
    fpo::gen::parse_jobs_text(text, "jobs.json");
  } catch (const fpo::gen::UsageError& e) {
    return e.what();
  }
  return "";
}

TEST(JsonReader, ReadsTheSubsetStrictly) {
  const JsonValue v = fpo::gen::parse_json(R"( {"a": [1, -2.5e3, "x\"\u00e9"], "b": true, "c": null} )");
  ASSERT_EQ(v.type, JsonValue::Type::Object);
  ASSERT_EQ(v.members.size(), 3u);
  EXPECT_EQ(v.members[0].second.items[1].text, "-2.5e3");
  EXPECT_EQ(v.members[0].second.items[2].text, "x\"\xc3\xa9");
  EXPECT_TRUE(v.members[1].second.boolean);
  for (const char* bad : {"{\"a\": 1,}", "[1 2]", "{\"a\": 01}", "{\"a\": 1, \"a\": 2}", "\"tab\there\"", "{} x", "[",
                          "{a: 1}", "1.", "nul"})
    EXPECT_THROW(fpo::gen::parse_json(bad), std::invalid_argument) << bad;
}

TEST(JsonReader, ErrorsNameTheLine) {
  try {
    fpo::gen::parse_json("{\n  \"a\": 1,\n  \"b\": ]\n}");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()).rfind("line 3:", 0), 0u) << e.what();
  }
}

TEST(JobsFile, GroupsBecomeWhatTheCommandLineWouldGive) {
  const auto groups = fpo::gen::parse_jobs_text(R"({"groups": [
      {"n": "16..64:pow2", "seeds": "0-1", "subsets": [2, 4]},
      {"n": [36, 49], "method": "jittered"},
      {"n": 200, "variant": "hybrid", "hybrid-switch": 0.9, "stop-converged": 1e-6, "max-passes": 50}]})",
                                                "jobs.json");
  ASSERT_EQ(groups.size(), 3u);
  EXPECT_EQ(groups[0].ns, (std::vector<std::uint64_t>{16, 32, 64}));
  EXPECT_EQ(groups[0].seeds, (std::vector<std::uint64_t>{0, 1}));
  EXPECT_EQ(groups[0].subset_counts, (std::vector<std::uint32_t>{2, 4}));
  EXPECT_EQ(groups[0].method, "fpo-global");
  EXPECT_EQ(groups[1].method, "jittered");
  EXPECT_EQ(groups[1].seeds, (std::vector<std::uint64_t>{0}));
  EXPECT_EQ(groups[2].method, "fpo-hybrid");
  EXPECT_EQ(groups[2].method_options.rule.max_passes, 50u);

  // The command line's own parse of the same options gives the same params.
  const fpo::gen::Options cli(
      {"--n=200", "--variant=hybrid", "--hybrid-switch=0.9", "--stop-converged=1e-6", "--max-passes=50"},
      fpo::gen::job_group_option_specs());
  EXPECT_EQ(fpo::gen::parse_job_group(cli).params_for(16), groups[2].params_for(16));
  EXPECT_EQ(fpo::gen::parse_job_group(cli).params_for(4096), groups[2].params_for(4096));
}

TEST(JobsFile, BadFilesFailWithOneLineNamingFileAndGroup) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"[]", "top level"},
      {R"({"groups": []})", "non-empty"},
      {R"({"group": [{"n": 16}]})", "unknown top-level key \"group\""},
      {R"({"groups": [{"n": 16}, {"n": 16, "bogus": 1}]})", "group 2: unknown key \"bogus\""},
      {R"({"groups": [{"seeds": 1}]})", "group 1: "},
      {R"({"groups": [{"n": 35, "method": "jittered"}]})", "square"},
      {R"({"groups": [{"n": 16, "subsets": 3}]})", "group 1: "},
      {R"({"groups": [{"n": 16, "method": "random", "variant": "local"}]})", "fpo only"},
      {R"({"groups": [{"n": true}]})", "\"n\" is a boolean"},
      {R"({"groups": [{"n": "16",}]})", "line 1:"},
  };
  for (const auto& [text, expected] : cases) {
    const std::string message = usage_error(text);
    EXPECT_EQ(message.rfind("jobs file 'jobs.json': ", 0), 0u) << text << " -> " << message;
    EXPECT_NE(message.find(expected), std::string::npos) << text << " -> " << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

TEST(JobsFile, ProgressiveIsABoolean) {
  const auto groups = fpo::gen::parse_jobs_text(R"({"groups": [
      {"n": 64, "progressive": true, "prefix-target": 0.75, "relax-passes": 5},
      {"n": 64, "progressive": false},
      {"n": 64}]})",
                                                "jobs.json");
  ASSERT_EQ(groups.size(), 3u);
  EXPECT_TRUE(groups[0].progressive);
  EXPECT_EQ(groups[0].method, "fpo-progressive");
  EXPECT_EQ(groups[0].relax.prefix_target, 0.75);
  EXPECT_EQ(groups[0].relax.passes, 5u);
  EXPECT_FALSE(groups[1].progressive);
  EXPECT_EQ(groups[1].method, "fpo-global");
  EXPECT_EQ(groups[1].params_for(64), groups[2].params_for(64));

  // The same as the command line's --progressive.
  const fpo::gen::Options cli({"--n=64", "--progressive", "--prefix-target=0.75", "--relax-passes=5"},
                              fpo::gen::job_group_option_specs());
  EXPECT_EQ(fpo::gen::parse_job_group(cli).params_for(64), groups[0].params_for(64));

  const std::vector<std::pair<std::string, std::string>> cases = {
      {R"({"groups": [{"n": 64}, {"n": 64, "progressive": "true"}]})",
       "group 2: \"progressive\" is a string; use true or false"},
      {R"({"groups": [{"n": 64, "progressive": 1}]})", "group 1: \"progressive\" is a number; use true or false"},
      {R"({"groups": [{"n": 64, "progressive": null}]})", "group 1: \"progressive\" is null; use true or false"},
      {R"({"groups": [{"n": 64, "progressive": [true]}]})", "group 1: \"progressive\" is an array"},
      {R"({"groups": [{"n": 64, "progressive": false, "relax-passes": 5}]})", "applies to --progressive only"},
      {R"({"groups": [{"n": 64, "method": "random", "progressive": true}]})", "applies to --method fpo only"},
  };
  for (const auto& [text, expected] : cases) {
    const std::string message = usage_error(text);
    EXPECT_EQ(message.rfind("jobs file 'jobs.json': ", 0), 0u) << text << " -> " << message;
    EXPECT_NE(message.find(expected), std::string::npos) << text << " -> " << message;
  }
}

TEST(BatchJobs, LargestFirstWithoutDuplicates) {
  const auto groups =
      fpo::gen::parse_jobs_text(R"({"groups": [{"n": "16,64", "seeds": "0-1"}, {"n": "64,32", "seeds": "1-2"}]})", "j");
  const auto jobs = fpo::gen::batch_jobs(groups);
  // 16,64 x 0,1 and 32,64 x 1,2, with (64, 1) only once.
  ASSERT_EQ(jobs.size(), 7u);
  for (std::size_t i = 1; i < jobs.size(); ++i) EXPECT_GE(jobs[i - 1].n, jobs[i].n);
  std::set<std::pair<std::uint32_t, std::uint64_t>> keys;
  for (const auto& job : jobs) EXPECT_TRUE(keys.emplace(job.n, job.seed).second);
}

// One set named by two groups that ask for other partitions: refused with a
// message naming both groups, never made with one group's partitions only.
TEST(BatchJobs, OneSetWithTwoPartitionRequestsIsRefused) {
  const auto conflicting =
      fpo::gen::parse_jobs_text(R"({"groups": [{"n": 64, "subsets": [2]}, {"n": "32,64", "subsets": [4]}]})", "j");
  try {
    fpo::gen::batch_jobs(conflicting);
    ADD_FAILURE() << "accepted";
  } catch (const fpo::gen::UsageError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("groups 1 and 2"), std::string::npos) << message;
    EXPECT_NE(message.find("n=64 seed=0"), std::string::npos) << message;
    EXPECT_NE(message.find("[2]"), std::string::npos) << message;
    EXPECT_NE(message.find("[4]"), std::string::npos) << message;
  }
  // The same request twice is one set, as before.
  const auto same = fpo::gen::parse_jobs_text(
      R"({"groups": [{"n": 64, "subsets": [2, 4]}, {"n": "32,64", "subsets": [2, 4]}]})", "j");
  EXPECT_EQ(fpo::gen::batch_jobs(same).size(), 2u);
}

TEST(BatchJobs, ShardsPartitionTheBatch) {
  const auto groups = fpo::gen::parse_jobs_text(R"({"groups": [{"n": "16..200:8", "seeds": "0-2"}]})", "j");
  const auto jobs = fpo::gen::batch_jobs(groups);
  for (const std::uint64_t count : {1u, 2u, 3u, 7u}) {
    std::multiset<std::pair<std::uint32_t, std::uint64_t>> all;
    for (std::uint64_t i = 0; i < count; ++i) {
      const auto mine =
          fpo::gen::shard_jobs(jobs, fpo::gen::parse_shard(std::to_string(i) + "/" + std::to_string(count)));
      EXPECT_LE(mine.size(), jobs.size() / count + 1);
      for (const auto& job : mine) all.emplace(job.n, job.seed);
    }
    EXPECT_EQ(all.size(), jobs.size());
    const std::set<std::pair<std::uint32_t, std::uint64_t>> distinct(all.begin(), all.end());
    EXPECT_EQ(distinct.size(), jobs.size());
  }
  for (const char* bad : {"2/2", "1", "a/b", "0/0", "-1/2", "1/2/3"})
    EXPECT_THROW(fpo::gen::parse_shard(bad), fpo::gen::UsageError) << bad;
}

}  // namespace
