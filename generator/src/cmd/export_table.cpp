// SPDX-License-Identifier: GPL-3.0-or-later
// fpo export --format table | c-header: the sampler's float32 table
// (lib/include/fpo/sample.h) for a list of spp, as a little-endian binary
// file or as a C array to embed. Built by the runtime library itself
// (fpo_store_sample_table), so the header-only sampler over the exported table
// gives exactly the library sampler's samples.
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "cmd/cli.h"
#include "fpo/fpo.h"
#include "fpo/sample.h"
#include "store/store.h"
#include "util/output_file.h"
#include "util/printable.h"

namespace fpo::gen {

namespace {

constexpr const char* kHelp = R"(usage: fpo export --store PATH --format table --spp LIST --out FILE
         [--seed-count K] [--subsets K] [--method M] [--fail-missing] [--strata pixel|all]
       fpo export --store PATH --format c-header --spp LIST [--out FILE] [--name NAME] ...

Writes the sampler table of lib/include/fpo/sample.h serving every spp in LIST:
the header-only fpo_sample_2d() / fpo_sample_1d() over it give the library
sampler's samples bit for bit.

options:
  --store PATH      the store (read only)
  --format F        table: the table's float32 words, little-endian, to --out
                    c-header: the same words as a C99 array of hex floats
                    (`static const float NAME[NAME_WORDS]`), to --out or stdout
  --spp LIST        samples per pixel, e.g. 1-64 or 4,16,64 (each 1 .. 65536)
  --seed-count K    use at most K stored seeds per size (default: all)
  --subsets K       serve the K subsets of sets of spp * K points (default: 1,
                    whole sets)
  --method M        only sets of this method (default: any FPO method)
  --fail-missing    fail for an spp the store lacks instead of serving the
                    first spp points of the next larger sets (fpo.h, "Missing spp")
  --strata MODE     none (default), pixel or all: serve n-rooks sets (method
                    fpo-nrooks unless --method names another) with the
                    stratum-keeping shift on the pixel dimension or on every
                    2D dimension (fpo.h, "Strata"; every spp needs n-rooks sets
                    of exactly spp points)
  --name NAME       the C array's name (default fpo_sample_table)
  --out FILE        the output file
  --help            this text

A served prefix is reported on stderr, one line per spp. (--seeds and
--partitions are the deprecated old names of --seed-count and --subsets.)
)";

std::string little_endian(const std::vector<float>& table) {
  std::string bytes;
  bytes.reserve(4 * table.size());
  for (const float w : table) {
    std::uint32_t bits;
    std::memcpy(&bits, &w, sizeof bits);
    for (int b = 0; b < 4; ++b) bytes += static_cast<char>((bits >> (8 * b)) & 0xffu);
  }
  return bytes;
}

std::string c_header(const std::vector<float>& table, const std::string& name, const std::string& spp_text) {
  std::string s = "/* fpo-tiles sampler table (lib/include/fpo/sample.h layout) serving spp " + spp_text +
                  ".\n * Written by `fpo export --format c-header`. */\n";
  s += "#define " + name + "_WORDS " + std::to_string(table.size()) + "u\n";
  s += "static const float " + name + "[" + std::to_string(table.size()) + "] = {\n";
  char buffer[48];
  for (std::size_t i = 0; i < table.size(); ++i) {
    // %a is exact: the C compiler reads back the same float.
    std::snprintf(buffer, sizeof buffer, "%s%af,", i % 6 == 0 ? "  " : " ", static_cast<double>(table[i]));
    s += buffer;
    if (i % 6 == 5 || i + 1 == table.size()) s += "\n";
  }
  s += "};\n";
  return s;
}

bool valid_c_name(const std::string& name) {
  if (name.empty() || (name[0] >= '0' && name[0] <= '9')) return false;
  for (const char c : name)
    if (!(c == '_' || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9'))) return false;
  return true;
}

// What table to write, checked before the store is opened.
struct TableRequest {
  std::string path, format, spp_text, name, method, strata;
  std::optional<std::string> out;
  std::vector<std::uint32_t> spp;
  std::uint64_t seeds = 0, k = 1;
  bool fail_missing = false;
};

TableRequest parse_table_request(const Options& options) {
  TableRequest r;
  r.path = options.required("store");
  r.format = options.required("format");
  r.spp_text = options.required("spp");
  for (const std::uint64_t s : options.get_list("spp")) {
    if (s < 1 || s > FPO_SAMPLER_MAX_SPP)
      throw UsageError("--spp: " + std::to_string(s) + " is outside 1 .. " + std::to_string(FPO_SAMPLER_MAX_SPP));
    r.spp.push_back(static_cast<std::uint32_t>(s));
  }
  if (r.spp.empty()) throw UsageError("--spp: no values");
  if (r.format == "table" && !options.has("out")) throw UsageError("--format table needs --out FILE");
  if (r.format == "table" && options.has("name")) throw UsageError("--name applies to --format c-header only");
  r.name = options.get("name").value_or("fpo_sample_table");
  if (!valid_c_name(r.name)) throw UsageError("--name: '" + r.name + "' is not a C identifier");
  r.seeds = options.get_uint("seed-count", 0);
  r.k = options.get_uint("subsets", 1);
  if (r.seeds > UINT32_MAX) throw UsageError("--seed-count is too large");
  if (r.k < 1 || r.k > 4096) throw UsageError("--subsets must be 1 .. 4096");
  r.method = options.get("method").value_or("");
  r.strata = options.get("strata").value_or("none");
  if (r.strata != "none" && r.strata != "pixel" && r.strata != "all")
    throw UsageError("--strata: '" + r.strata + "' is not none, pixel or all");
  r.fail_missing = options.has("fail-missing");
  r.out = options.get("out");
  check_store_path(r.path);
  return r;
}

// The library's table for the request; on a refusal the library's message
// on stderr and the exit code in `code`.
std::vector<float> library_table(const TableRequest& r, int& code) {
  fpo_store* store = nullptr;
  if (const int rc = fpo_store_open(r.path.c_str(), nullptr, &store); rc != FPO_OK) {
    std::fprintf(stderr, "fpo export: %s\n", printable(fpo_open_errmsg()).c_str());
    code = library_exit_code(rc);
    return {};
  }
  fpo_sampler_options o;
  fpo_sampler_options_init(&o, 1);
  o.subset_count = static_cast<std::uint32_t>(r.k);
  o.seed_count = static_cast<std::uint32_t>(r.seeds);
  o.method = r.method.empty() ? nullptr : r.method.c_str();
  o.missing_spp = r.fail_missing ? FPO_MISSING_SPP_FAIL : FPO_MISSING_SPP_PREFIX;
  o.strata = r.strata == "pixel" ? FPO_STRATA_PIXEL : r.strata == "all" ? FPO_STRATA_ALL : FPO_STRATA_NONE;
  std::size_t words = 0;
  int rc = fpo_store_sample_table(store, &o, r.spp.data(), r.spp.size(), nullptr, 0, &words);
  std::vector<float> table(words);
  if (rc == FPO_BUFFER_TOO_SMALL)
    rc = fpo_store_sample_table(store, &o, r.spp.data(), r.spp.size(), table.data(), table.size(), &words);
  if (rc != FPO_OK) {
    std::fprintf(stderr, "fpo export: %s\n", printable(fpo_store_errmsg(store)).c_str());
    table.clear();
    code = library_exit_code(rc);
  }
  fpo_store_close(store);
  return table;
}

// One line per spp served by a prefix of larger sets.
void report_prefixes(const std::vector<float>& table) {
  const std::uint32_t entries = static_cast<std::uint32_t>(table[2]);
  for (std::uint32_t e = 0; e < entries; ++e) {
    const fpo_sample_entry en = fpo_sample_entry_at(table.data(), e);
    if ((en.flags & FPO_SAMPLE_FLAG_PREFIX) != 0)
      std::fprintf(stderr, "fpo export: spp %u is not stored: served by the first %u points of sets of %u%s\n", en.spp,
                   en.spp, en.n, (en.flags & FPO_SAMPLE_FLAG_NESTED) != 0 ? " in nested order" : "");
  }
}

}  // namespace

bool export_wants_sample_table(const std::vector<std::string>& args) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    const std::string value = a == "--format" && i + 1 < args.size() ? args[i + 1]
                              : a.rfind("--format=", 0) == 0         ? a.substr(9)
                                                                     : std::string();
    if (value == "table" || value == "c-header") return true;
  }
  return false;
}

int run_export_table(const std::vector<std::string>& args) {
  const Options options(args, {{"store", true},
                               {"format", true},
                               {"spp", true},
                               {"seed-count", true},
                               {"subsets", true},
                               {"method", true},
                               {"fail-missing", false},
                               {"strata", true},
                               {"name", true},
                               {"out", true}});
  if (options.help()) {
    std::fputs(kHelp, stdout);
    return kExitOk;
  }
  const TableRequest request = parse_table_request(options);
  int code = kExitOk;
  const std::vector<float> table = library_table(request, code);
  if (code != kExitOk) return code;
  report_prefixes(table);
  const std::string bytes =
      request.format == "table" ? little_endian(table) : c_header(table, request.name, request.spp_text);
  if (!request.out) {
    if (std::fwrite(bytes.data(), 1, bytes.size(), stdout) != bytes.size() || std::fflush(stdout) != 0)
      throw std::runtime_error("cannot write the output: " + std::string(std::strerror(errno)));
    return kExitOk;
  }
  OutputFile out(*request.out);
  out.write(bytes);
  out.commit();
  return kExitOk;
}

}  // namespace fpo::gen
