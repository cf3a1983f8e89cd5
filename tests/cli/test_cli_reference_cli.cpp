// SPDX-License-Identifier: MIT
// docs/reference/cli.md against the command itself: every subcommand of
// `fpo --help` has a section, each section's options are exactly those its
// --help lists, every option the page names is one the command accepts, and
// the jobs-file keys are the parser's key table, in the page and in
// `fpo generate --help`. So the reference cannot drift from the command.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "batch/job_group.h"
#include "support/cli_runner.h"
#include "support/sql_rows.h"
#include "support/store_snapshot.h"
#include "support/test_helpers.h"

using fpo_test::read_file;
using fpo_test::run_fpo;
using fpo_test::TempDir;

namespace {

std::string reference() { return read_file(std::string(FPO_TEST_DATA_DIR) + "/../../docs/reference/cli.md"); }

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// The subcommands `fpo --help` lists under "commands:".
std::vector<std::string> subcommands(const TempDir& dir) {
  std::vector<std::string> names;
  bool in_commands = false;
  for (const std::string& line : lines_of(run_fpo("--help", dir).out)) {
    if (line == "commands:") {
      in_commands = true;
    } else if (in_commands && line.empty()) {
      break;
    } else if (in_commands) {
      static const std::regex command("^  ([a-z][a-z-]*)  ");
      std::smatch m;
      if (std::regex_search(line, m, command)) names.push_back(m[1]);
    }
  }
  return names;
}

std::set<std::string> option_names(const std::string& text) {
  std::set<std::string> names;
  static const std::regex option("--([a-z][a-z0-9-]*)");
  for (std::sregex_iterator it(text.begin(), text.end(), option), end; it != end; ++it) names.insert((*it)[1]);
  return names;
}

// The options of a --help text: the "--name" words of each line that starts
// with an option, before the gap that starts its description.
std::set<std::string> help_options(const std::string& help) {
  std::set<std::string> names;
  for (const std::string& line : lines_of(help)) {
    if (line.rfind("  --", 0) != 0) continue;
    const std::size_t gap = line.find("  ", 2);
    const std::set<std::string> here = option_names(line.substr(0, gap));
    names.insert(here.begin(), here.end());
  }
  return names;
}

// The lines of the page's section "## `fpo NAME`" (to the next "## ").
std::vector<std::string> section(const std::string& page, const std::string& name) {
  std::vector<std::string> lines;
  bool inside = false;
  for (const std::string& line : lines_of(page)) {
    if (line.rfind("## ", 0) == 0) {
      if (inside) break;
      inside = line == "## `fpo " + name + "`";
      continue;
    }
    if (inside) lines.push_back(line);
  }
  return lines;
}

// The options of a section's table rows: "| `--name VALUE` ... |" (first cell).
std::set<std::string> documented_options(const std::vector<std::string>& lines) {
  std::set<std::string> names;
  for (const std::string& line : lines) {
    if (line.rfind("| `--", 0) != 0) continue;
    const std::set<std::string> here = option_names(line.substr(0, line.find('|', 1)));
    names.insert(here.begin(), here.end());
  }
  return names;
}

std::string joined(const std::set<std::string>& names) {
  std::string text;
  for (const std::string& n : names) text += " " + n;
  return text;
}

}  // namespace

TEST(CliReference, EverySubcommandHasASectionWithExactlyItsHelpsOptions) {
  TempDir dir;
  const std::string page = reference();
  ASSERT_FALSE(page.empty()) << "docs/reference/cli.md is missing";
  const std::vector<std::string> commands = subcommands(dir);
  ASSERT_GE(commands.size(), 12u);
  for (const std::string& command : commands) {
    const std::vector<std::string> lines = section(page, command);
    ASSERT_FALSE(lines.empty()) << "no section for fpo " << command;
    const fpo_test::CliRun help = run_fpo(command + " --help", dir);
    ASSERT_EQ(help.exit_code, 0) << command;
    std::set<std::string> in_help = help_options(help.out);
    if (command == "export") {  // the table formats have a help of their own
      const std::set<std::string> table = help_options(run_fpo("export --format table --help", dir).out);
      in_help.insert(table.begin(), table.end());
    }
    const std::set<std::string> in_page = documented_options(lines);
    EXPECT_FALSE(in_help.empty()) << command;
    EXPECT_EQ(in_page, in_help) << "fpo " << command << ": page" << joined(in_page) << "\nhelp" << joined(in_help);
  }
}

// Every option the page lists is one the command accepts: never "unknown option".
TEST(CliReference, EveryDocumentedOptionIsAccepted) {
  TempDir dir;
  const std::string page = reference();
  for (const std::string& command : subcommands(dir)) {
    for (const std::string& option : documented_options(section(page, command))) {
      // A flag given a value says "takes no value", an unknown name "unknown option".
      const fpo_test::CliRun run = run_fpo(command + " --" + option + "=1 --help", dir);
      bool accepted = run.err.find("unknown option") == std::string::npos;
      if (command == "export" && !accepted)  // an option of the table formats
        accepted = run_fpo("export --format=table --" + option + "=1 --help", dir).err.find("unknown option") ==
                   std::string::npos;
      EXPECT_TRUE(accepted) << "fpo " << command << " --" << option << ": " << run.err;
    }
  }
}

TEST(CliReference, JobsFileKeysAreTheParsersTableInThePageAndInGenerateHelp) {
  TempDir dir;
  std::set<std::string> parser;
  for (const fpo::gen::OptionSpec& spec : fpo::gen::job_group_option_specs()) parser.insert(spec.name);

  std::set<std::string> in_page;
  bool inside = false;
  for (const std::string& line : lines_of(reference())) {
    if (line.rfind("#", 0) == 0) inside = line == "### Jobs-file keys";
    static const std::regex key("^\\| `([a-z][a-z0-9-]*)` \\|");
    std::smatch m;
    if (inside && std::regex_search(line, m, key)) in_page.insert(m[1]);
  }
  EXPECT_EQ(in_page, parser) << "page" << joined(in_page) << "\nparser" << joined(parser);

  // generate --help lists the keys after "are:", up to the next option.
  const std::string help = run_fpo("generate --help", dir).out;
  const std::size_t from = help.find("are:");
  ASSERT_NE(from, std::string::npos) << help;
  const std::size_t to = help.find("\n  --", from);
  std::set<std::string> in_help;
  static const std::regex word("[a-z][a-z0-9-]*");
  const std::string list = help.substr(from + 4, to - from - 4);
  for (std::sregex_iterator it(list.begin(), list.end(), word), end; it != end; ++it) in_help.insert(it->str());
  EXPECT_EQ(in_help, parser) << "generate --help" << joined(in_help) << "\nparser" << joined(parser);
}

// Each renamed option's old name is named in its command's section (as the
// old name of the new one), never in an option table, which lists the new
// names only; the jobs-file key too, beside its table.
TEST(CliReference, PageNamesEachOldOptionNameOutsideTheTables) {
  const std::string page = reference();
  struct Old {
    std::string command, old_name, new_name;
  };
  std::vector<Old> olds = {{"partition", "k", "subsets"},
                           {"export", "seed", "stored-seed"},
                           {"export", "partitions", "subsets"},
                           {"export", "seeds", "seed-count"}};
  for (const fpo::gen::RenamedOption& r : fpo::gen::job_group_renamed_options())
    olds.push_back({"generate", r.old_name, r.new_name});
  for (const Old& o : olds) {
    const std::vector<std::string> lines = section(page, o.command);
    std::string text;
    for (const std::string& line : lines) text += line + " ";  // a phrase may wrap
    EXPECT_NE(text.find("`--" + o.old_name + "`"), std::string::npos) << "fpo " << o.command << " --" << o.old_name;
    EXPECT_NE(text.find("`--" + o.new_name + "`"), std::string::npos) << "fpo " << o.command << " --" << o.new_name;
    EXPECT_EQ(documented_options(lines).count(o.old_name), 0u) << "fpo " << o.command << " --" << o.old_name;
    if (o.command == "generate") {
      EXPECT_NE(text.find("key `" + o.old_name + "`"), std::string::npos) << "jobs-file key " << o.old_name;
    }
  }
}

// fpo --help names every format fpo export writes, and each is one export takes.
TEST(CliReference, TopLevelHelpNamesEveryExportFormat) {
  TempDir dir;
  const std::string help = run_fpo("--help", dir).out;
  std::string export_line;
  for (const std::string& line : lines_of(help))
    if (line.rfind("  export", 0) == 0 || (!export_line.empty() && line.rfind("             ", 0) == 0))
      export_line += line;
    else if (!export_line.empty())
      break;
  for (const char* format : {"txt", "csv", "json", "npy", "table", "c-header"}) {
    EXPECT_NE(export_line.find(format), std::string::npos) << format << " missing from: " << export_line;
    const bool table = format == std::string("table") || format == std::string("c-header");
    const fpo_test::CliRun run =
        run_fpo(std::string("export --store /nonexistent --format ") + format +
                    (table ? " --spp 16" : " --n 16 --stored-seed 0") + " --out " + dir.file("x"),
                dir);
    EXPECT_EQ(run.exit_code, 2) << format << ": " << run.err;
    EXPECT_EQ(run.err.find("unknown format"), std::string::npos) << format << ": " << run.err;
  }
  // The exit-code rule is part of the top-level help.
  for (const char* code : {"  0  done", "  1  the work failed", "  2  the request cannot be served"})
    EXPECT_NE(help.find(code), std::string::npos) << code;
}

// The renamed export options (one word per meaning: --stored-seed is a stored
// seed value, --subsets a subset count, --seed-count a number of seeds): each
// old name still works for one release, gives the same output and says so in
// one line on stderr; --help lists only the new names (the reference test
// above keeps the page to them).
TEST(CliReference, RenamedExportOptionsStillWorkWithOneLineNote) {
  TempDir dir;
  const std::string store = dir.file("s.fpo");
  ASSERT_EQ(run_fpo("generate --store " + store + " --n 16,32 --seeds 0-1 --max-passes 10 --subsets 2 --quiet", dir)
                .exit_code,
            0);
  struct Case {
    std::string old_args, new_args, old_name, new_name;
  };
  const std::string s = "export --store " + store;
  const std::string table = dir.file("t.bin");
  const std::vector<Case> cases = {
      {s + " --n 16 --seed 1", s + " --n 16 --stored-seed 1", "--seed", "--stored-seed"},
      {s + " --n 16 --stored-seed 1 --partitions 2 --subset 1", s + " --n 16 --stored-seed 1 --subsets 2 --subset 1",
       "--partitions", "--subsets"},
      {s + " --n 16 --seed=0", s + " --n 16 --stored-seed=0", "--seed", "--stored-seed"},
      {s + " --format c-header --spp 16 --seeds 1", s + " --format c-header --spp 16 --seed-count 1", "--seeds",
       "--seed-count"},
      {s + " --format c-header --spp 16 --partitions 2", s + " --format c-header --spp 16 --subsets 2", "--partitions",
       "--subsets"},
  };
  for (const Case& c : cases) {
    const fpo_test::CliRun now = run_fpo(c.new_args, dir);
    const fpo_test::CliRun old = run_fpo(c.old_args, dir);
    ASSERT_EQ(now.exit_code, 0) << c.new_args << ": " << now.err;
    EXPECT_EQ(now.err, "") << c.new_args;
    EXPECT_EQ(old.exit_code, 0) << c.old_args << ": " << old.err;
    EXPECT_EQ(old.out, now.out) << c.old_args;
    EXPECT_EQ(old.err, "fpo export: " + c.old_name + " is deprecated, use " + c.new_name + "\n") << c.old_args;
  }
  for (const char* help : {"export --help", "export --format table --help"}) {
    const std::set<std::string> listed = help_options(run_fpo(help, dir).out);
    for (const char* old_name : {"seed", "partitions", "seeds"}) EXPECT_EQ(listed.count(old_name), 0u) << help;
  }
  // Old and new name together: one option given twice, refused in one line.
  const fpo_test::CliRun both = run_fpo(s + " --n 16 --seed 0 --stored-seed 0", dir);
  EXPECT_EQ(both.exit_code, 2);
  EXPECT_NE(both.err.find("--seed is the deprecated old name of --stored-seed"), std::string::npos) << both.err;
  EXPECT_EQ(std::count(both.err.begin(), both.err.end(), '\n'), 1) << both.err;
  EXPECT_EQ(both.out, "");
}

namespace {

// One renamed subset-count name: the same request spelled with the new name,
// the old one, and both.
struct RenamedSubsets {
  std::string command;                        // generate | partition
  std::string setup;                          // fpo generate arguments run on each store first, or ""
  std::string new_args, old_args, both_args;  // after "COMMAND --store S"
  std::string note;                           // the old name's line on stderr
};

// The new name works; the old one makes the same store (set bits, params,
// partitions) and says so in exactly `note`; both together are one line,
// exit 2, naming both, and the store is left as it was (not even created).
void expect_old_name_is_an_alias(const TempDir& dir, const RenamedSubsets& c) {
  const std::string now_store = dir.file("new.fpo"), old_store = dir.file("old.fpo"), both_store = dir.file("both.fpo");
  if (!c.setup.empty()) {
    for (const std::string& store : {now_store, old_store, both_store})
      ASSERT_EQ(run_fpo("generate --store " + store + " " + c.setup + " --quiet", dir).exit_code, 0) << c.setup;
  }
  const fpo_test::CliRun now = run_fpo(c.command + " --store " + now_store + " " + c.new_args, dir);
  ASSERT_EQ(now.exit_code, 0) << c.new_args << ": " << now.err;
  EXPECT_EQ(now.err, "") << c.new_args;
  const fpo_test::CliRun old = run_fpo(c.command + " --store " + old_store + " " + c.old_args, dir);
  ASSERT_EQ(old.exit_code, 0) << c.old_args << ": " << old.err;
  EXPECT_EQ(old.err, c.note) << c.old_args;

  const fpo_test::StoreSnapshot made = fpo_test::snapshot_store(now_store);
  EXPECT_FALSE(made.partitions.empty()) << c.new_args << ": no partition stored";
  EXPECT_TRUE(made == fpo_test::snapshot_store(old_store)) << c.old_args << ": another store than " << c.new_args;
  const std::string params = "SELECT k, method, params FROM point_partition ORDER BY set_id, k, method";
  EXPECT_EQ(fpo_test::query(old_store, params), fpo_test::query(now_store, params)) << c.old_args;

  const bool existed = !c.setup.empty();
  const std::string before = existed ? read_file(both_store) : "";
  const fpo_test::CliRun both = run_fpo(c.command + " --store " + both_store + " " + c.both_args, dir);
  EXPECT_EQ(both.exit_code, 2) << c.both_args;
  EXPECT_EQ(std::count(both.err.begin(), both.err.end(), '\n'), 1) << c.both_args << ": " << both.err;
  EXPECT_NE(both.err.find("deprecated old name of"), std::string::npos) << both.err;
  EXPECT_EQ(both.out, "") << c.both_args;
  if (existed) {
    EXPECT_TRUE(read_file(both_store) == before) << c.both_args << ": the store changed";
  } else {
    EXPECT_FALSE(std::ifstream(both_store).good()) << c.both_args << ": a store was created";
  }
}

}  // namespace

// fpo generate --partitions LIST is now --subsets LIST (a subset count, as in
// fpo export and the library); --partition-method speaks of --subsets.
TEST(CliReference, GenerateSubsetsOldNamePartitionsIsAnAlias) {
  TempDir dir;
  const std::string sets = "--n 16,32 --seeds 2 --max-passes 10 --quiet";
  expect_old_name_is_an_alias(
      dir, {"generate", "", sets + " --subsets 2,4", sets + " --partitions 2,4", sets + " --partitions 2 --subsets=2,4",
            "fpo generate: --partitions is deprecated, use --subsets\n"});
  const fpo_test::CliRun lonely =
      run_fpo("generate --store " + dir.file("m.fpo") + " --n 16 --partition-method greedy", dir);
  EXPECT_EQ(lonely.exit_code, 2);
  EXPECT_NE(lonely.err.find("applies to --subsets only"), std::string::npos) << lonely.err;
  const std::set<std::string> listed = help_options(run_fpo("generate --help", dir).out);
  EXPECT_EQ(listed.count("subsets"), 1u);
  EXPECT_EQ(listed.count("partitions"), 0u);
}

// The jobs-file key "partitions" is now "subsets", with the same note.
TEST(CliReference, JobsFileSubsetsOldKeyPartitionsIsAnAlias) {
  TempDir dir;
  const auto jobs = [&](const std::string& name, const std::string& subsets) {
    const std::string path = dir.file(name + ".json");
    fpo_test::write_file(path, R"({"groups": [{"n": "16,32", "seeds": "2", "max-passes": 10, )" + subsets + "}]}");
    return "--jobs-file " + path + " --quiet";
  };
  expect_old_name_is_an_alias(
      dir, {"generate", "", jobs("new", R"("subsets": [2, 4])"), jobs("old", R"("partitions": [2, 4])"),
            jobs("both", R"("partitions": [2], "subsets": [2, 4])"),
            "fpo generate: jobs file '" + dir.file("old.json") +
                "': group 1: \"partitions\" is deprecated, use \"subsets\"\n"});
}

// fpo partition --k LIST is now --subsets LIST.
TEST(CliReference, PartitionSubsetsOldNameKIsAnAlias) {
  TempDir dir;
  const std::string sets = "--n 16,32 --seeds 2 --quiet";
  expect_old_name_is_an_alias(
      dir, {"partition", "--n 16,32 --seeds 2 --max-passes 10", sets + " --subsets 2,4", sets + " --k=2,4",
            sets + " --k 2 --subsets 2,4", "fpo partition: --k is deprecated, use --subsets\n"});
  const std::set<std::string> listed = help_options(run_fpo("partition --help", dir).out);
  EXPECT_EQ(listed.count("subsets"), 1u);
  EXPECT_EQ(listed.count("k"), 0u);
  // The old name twice is refused in its own words, in one line.
  const fpo_test::CliRun twice = run_fpo("partition --store " + dir.file("old.fpo") + " --n 16 --k 2 --k=4", dir);
  EXPECT_EQ(twice.exit_code, 2);
  EXPECT_EQ(twice.err.rfind("fpo partition: --k given twice", 0), 0u) << twice.err;
  EXPECT_EQ(std::count(twice.err.begin(), twice.err.end(), '\n'), 1) << twice.err;
}
