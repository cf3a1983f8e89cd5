// SPDX-License-Identifier: GPL-3.0-or-later
#include "cmd/cli.h"

#include <fpo/fpo.h>
#include <sqlite3.h>

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "measures/exr_image.h"
#include "store/store.h"
#include "util/int_list.h"
#include "util/output_file.h"
#include "util/printable.h"

namespace fpo::gen {

Options::Options(const std::vector<std::string>& args, const std::vector<OptionSpec>& spec) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    std::string arg = args[i];
    if (arg == "-h") arg = "--help";
    if (arg.rfind("--", 0) != 0) throw UsageError("unexpected argument '" + arg + "'");
    std::string name = arg.substr(2);
    std::optional<std::string> inline_value;
    if (const auto eq = name.find('='); eq != std::string::npos) {
      inline_value = name.substr(eq + 1);
      name.resize(eq);
    }
    const OptionSpec* option = nullptr;
    for (const OptionSpec& candidate : spec)
      if (candidate.name == name) option = &candidate;
    if (name == "help") {
      values_["help"] = "";
      continue;
    }
    if (!option) throw UsageError("unknown option '--" + name + "'");
    if (values_.count(name)) throw UsageError("option '--" + name + "' given twice");
    if (!option->takes_value) {
      if (inline_value) throw UsageError("option '--" + name + "' takes no value");
      values_[name] = "";
    } else if (inline_value) {
      values_[name] = *inline_value;
    } else {
      if (i + 1 >= args.size()) throw UsageError("option '--" + name + "' needs a value");
      values_[name] = args[++i];
    }
  }
}

std::optional<std::string> Options::get(const std::string& name) const {
  const auto it = values_.find(name);
  if (it == values_.end()) return std::nullopt;
  return it->second;
}

std::string Options::required(const std::string& name) const {
  const auto value = get(name);
  if (!value) throw UsageError("missing required option '--" + name + "'");
  return *value;
}

std::uint64_t Options::get_uint(const std::string& name, std::uint64_t fallback) const {
  const auto value = get(name);
  if (!value) return fallback;
  try {
    return parse_uint(*value);
  } catch (const std::invalid_argument& e) {
    throw UsageError("--" + name + " " + e.what());
  }
}

std::vector<std::uint64_t> Options::get_list(const std::string& name) const {
  const auto value = get(name);
  if (!value) return {};
  try {
    return parse_int_list(*value);
  } catch (const std::invalid_argument& e) {
    throw UsageError("--" + name + ": bad list " + e.what());
  }
}

std::string replace_extension(const std::string& path, const std::string& suffix) {
  const auto dot = path.rfind('.');
  const auto slash = path.rfind('/');
  const bool has_extension = dot != std::string::npos && (slash == std::string::npos || dot > slash);
  return (has_extension ? path.substr(0, dot) : path) + suffix;
}

namespace {

std::string spelled(const std::string& name, NameStyle style) {
  return style == NameStyle::Option ? "--" + name : "\"" + name + "\"";
}

}  // namespace

std::vector<std::string> with_new_names(std::vector<std::string> names, const std::vector<RenamedOption>& renamed,
                                        const std::string& where, NameStyle style) {
  const auto given = [&](const char* name) { return std::count(names.begin(), names.end(), name); };
  std::vector<const RenamedOption*> used;
  for (const RenamedOption& r : renamed) {
    if (given(r.old_name) == 0) continue;
    // Refused here, in the old name's words: after the renaming, Options
    // would name the new one.
    if (given(r.old_name) > 1) throw UsageError(spelled(r.old_name, style) + " given twice");
    const std::string new_name = spelled(r.new_name, style);
    if (given(r.new_name) > 0)
      throw UsageError(spelled(r.old_name, style) + " is the deprecated old name of " + new_name + "; give only " +
                       new_name);
    used.push_back(&r);
  }
  for (const RenamedOption* r : used) {
    std::fprintf(stderr, "%s: %s is deprecated, use %s\n", where.c_str(), spelled(r->old_name, style).c_str(),
                 spelled(r->new_name, style).c_str());
    std::replace(names.begin(), names.end(), std::string(r->old_name), std::string(r->new_name));
  }
  return names;
}

std::vector<std::string> with_new_option_names(const std::vector<std::string>& args,
                                               const std::vector<RenamedOption>& renamed, const char* command) {
  // The name of each "--name" or "--name=V" argument, "" for any other.
  std::vector<std::string> names;
  for (const std::string& arg : args) {
    const bool option = arg.rfind("--", 0) == 0;
    names.push_back(option ? arg.substr(2, std::min(arg.find('='), arg.size()) - 2) : std::string());
  }
  const std::vector<std::string> now = with_new_names(names, renamed, std::string("fpo ") + command, NameStyle::Option);
  std::vector<std::string> result = args;
  for (std::size_t i = 0; i < args.size(); ++i)
    if (now[i] != names[i]) result[i] = "--" + now[i] + args[i].substr(2 + names[i].size());
  return result;
}

std::optional<double> Options::get_double(const std::string& name) const {
  const auto value = get(name);
  if (!value) return std::nullopt;
  try {
    return parse_double(*value);
  } catch (const std::invalid_argument& e) {
    throw UsageError("--" + name + " " + e.what());
  }
}

void write_exr_file(OutputFile& file, const analysis::ExrImage& image) {
  try {
    analysis::write_exr(file.temp_path(), image);
  } catch (const std::exception& e) {
    file.discard();
    throw std::runtime_error(file.named(e.what()));
  }
}

int library_exit_code(int rc) {
  switch (rc) {
    case FPO_NOT_FOUND:
    case FPO_INVALID_ARGUMENT:
    case FPO_CANNOT_OPEN:
    case FPO_NOT_A_STORE:
    case FPO_UNSUPPORTED_VERSION:
    case FPO_CORRUPT:
    case FPO_PARTITION_NOT_FOUND:
    case FPO_ORDER_NOT_FOUND:
      return kExitUsage;
    default:
      return kExitFailure;
  }
}

int sqlite_exit_code(int code) {
  switch (code & 0xff) {
    case SQLITE_ERROR:  // a missing table or column: not this schema
    case SQLITE_CORRUPT:
    case SQLITE_NOTADB:
    case SQLITE_FORMAT:
    case SQLITE_SCHEMA:
    case SQLITE_MISMATCH:
    case SQLITE_RANGE:
    case SQLITE_CONSTRAINT:
      return kExitUsage;
    default:
      return kExitFailure;
  }
}

int finish_writing(Store& store, const char* command, int code) {
  const std::string problem = store.finish();
  if (problem.empty()) return code;
  std::fprintf(stderr, "fpo %s: %s\n", command, problem.c_str());
  return code == kExitOk ? kExitFailure : code;
}

StoredSetSelection parse_stored_set_selection(const Options& options) {
  StoredSetSelection selection;
  try {
    selection.ns = parse_int_list(options.required("n"));
    if (options.has("seeds")) selection.seeds = parse_int_list(*options.get("seeds"));
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("bad list ") + e.what());
  }
  for (const std::uint64_t n : selection.ns)
    if (n < 2 || n > UINT32_MAX) throw UsageError("n must be at least 2 (got " + std::to_string(n) + ")");
  return selection;
}

std::vector<SetRecord> find_stored_sets(const std::string& path, const StoredSetSelection& selection,
                                        const char* command) {
  std::vector<SetRecord> sets;
  {
    const Store inspect = Store::open(path, Store::Mode::Inspect);
    sets = inspect.sets_of_size(selection.ns);
  }
  const std::vector<std::uint64_t>& seeds = selection.seeds;
  const std::optional<std::string>& method = selection.method;
  sets.erase(std::remove_if(sets.begin(), sets.end(),
                            [&](const SetRecord& s) {
                              return (!seeds.empty() && std::find(seeds.begin(), seeds.end(), s.seed) == seeds.end()) ||
                                     (method && s.method != *method);
                            }),
             sets.end());
  for (const std::uint64_t n : selection.ns)
    if (std::none_of(sets.begin(), sets.end(), [&](const SetRecord& s) { return s.n == n; })) {
      const std::string of =
          (method ? " of method '" + *method + "'" : std::string()) + (seeds.empty() ? "" : " and those seeds");
      std::fprintf(stderr, "fpo %s: no set with n = %llu%s in '%s'\n", command, static_cast<unsigned long long>(n),
                   printable(of).c_str(), printable(path).c_str());
      return {};
    }
  return sets;
}

}  // namespace fpo::gen
