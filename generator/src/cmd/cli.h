// SPDX-License-Identifier: GPL-3.0-or-later
// Command-line plumbing shared by the subcommands.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace fpo::gen {

// Bad arguments: main prints "fpo <command>: <message>" and exits with 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct OptionSpec {
  std::string name;  // without the leading "--"
  bool takes_value;
};

// Parses "--name value", "--name=value" and "--flag"; rejects anything else.
class Options {
 public:
  Options(const std::vector<std::string>& args, const std::vector<OptionSpec>& spec);

  bool help() const { return has("help"); }
  bool has(const std::string& name) const { return values_.count(name) != 0; }
  std::optional<std::string> get(const std::string& name) const;
  // The value of an option the command cannot do without.
  std::string required(const std::string& name) const;

  std::uint64_t get_uint(const std::string& name, std::uint64_t fallback) const;
  // An integer LIST option (int_list.h); empty when the option is absent.
  std::vector<std::uint64_t> get_list(const std::string& name) const;
  std::optional<double> get_double(const std::string& name) const;

 private:
  std::map<std::string, std::string> values_;
};

// `path` with its extension (if any) replaced by `suffix`: ("a/b.exr", ".csv")
// gives "a/b.csv", ("a/b.exr", "-error.exr") "a/b-error.exr".
std::string replace_extension(const std::string& path, const std::string& suffix);

class OutputFile;
namespace analysis {
struct ExrImage;
}
// Writes `image` to the temporary name of `file` (OutputFile::Use::ByName);
// a failure names the final path and leaves nothing behind.
void write_exr_file(OutputFile& file, const analysis::ExrImage& image);

// Exit codes, one rule for every command (fpo --help, docs/reference/cli.md):
// 0 done; 1 the work failed (a write or read error of the machine: full disk,
// file-size limit, I/O; a set that failed to generate; a merge conflict or a
// damaged shard, of which nothing was merged); 2 the request cannot be
// served as given (a bad argument or jobs file, a store path that is not a
// usable store: missing, foreign, newer, malformed; or the store lacks the
// set, partition, order or spp asked for). Nothing is written on exit 2.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;
inline constexpr int kExitUsage = 2;

// The exit code of a runtime library result code (fpo.h) other than FPO_OK.
int library_exit_code(int rc);
// The exit code of an SQLite result code met on a store: 2 for a store whose
// contents or schema are unusable, 1 for the machine's trouble (I/O, a full
// disk, a busy file, memory).
int sqlite_exit_code(int code);

// The stored sets fpo partition and fpo order work on: every set of each
// --n, only those of --seeds when given.
struct StoredSetSelection {
  std::vector<std::uint64_t> ns;      // each in [2, 2^32)
  std::vector<std::uint64_t> seeds;   // empty: every seed
  std::optional<std::string> method;  // none: every method (fpo partition --method)
};
// Reads --n (required) and --seeds; a bad list or n is a UsageError.
StoredSetSelection parse_stored_set_selection(const Options& options);

struct SetRecord;
// The selected sets of the store at `path`, read without writing, so that a
// request for missing sets leaves even an older store exactly as it was. If
// some n has no such set, says so in one line ("fpo COMMAND: no set with
// n = ...") and returns none: the command then exits with kExitUsage.
std::vector<SetRecord> find_stored_sets(const std::string& path, const StoredSetSelection& selection,
                                        const char* command);

class Store;
// The exit code of a command that wrote to `store`: `code`, unless the store
// cannot be left as one self-contained file (Store::finish()); then that is
// said in one line on stderr and the command fails (exit 1).
int finish_writing(Store& store, const char* command, int code);

int run_generate(const std::vector<std::string>& args);
int run_export(const std::vector<std::string>& args);
// fpo export --format table | c-header (export_table.cpp).
bool export_wants_sample_table(const std::vector<std::string>& args);
int run_export_table(const std::vector<std::string>& args);
int run_merge(const std::vector<std::string>& args);
int run_order(const std::vector<std::string>& args);
int run_partition(const std::vector<std::string>& args);
int run_prefixes(const std::vector<std::string>& args);
int run_render_bench(const std::vector<std::string>& args);
int run_screen_keys(const std::vector<std::string>& args);  // screen_keys.cpp
int run_spectrum(const std::vector<std::string>& args);
int run_stratification(const std::vector<std::string>& args);
int run_stats(const std::vector<std::string>& args);
int run_upgrade(const std::vector<std::string>& args);
int run_zoneplate(const std::vector<std::string>& args);

}  // namespace fpo::gen
