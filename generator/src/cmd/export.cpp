// SPDX-License-Identifier: GPL-3.0-or-later
// fpo export: print one stored set, or one subset of a stored partition.
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "cmd/cli.h"
#include "order/nested_order.h"
#include "partition/options.h"
#include "store/store.h"
#include "util/json_writer.h"
#include "util/npy_writer.h"
#include "util/output_file.h"
#include "util/printable.h"

namespace fpo::gen {

namespace {

constexpr const char* kHelp =
    R"(usage: fpo export --store PATH --n N --stored-seed S [--method M] [--format F] [--out FILE]
       fpo export --store PATH --set-id ID [--format F] [--out FILE]
         [--subsets K [--subset J] [--partition-method M] | --progressive [--order-method M]]

Prints one stored point set to standard output.

options:
  --store PATH          the store (read only)
  --n N --stored-seed S the set of N points optimized from seed S (the stored
                        seed value, not a seed index)
  --method M            e.g. fpo-global (default: the best FPO set of that n and seed)
  --set-id ID           the set with this set_id instead
  --format F            txt (default): one "x y" line per point, 17 significant digits
                        csv: a header "x,y", then one "x,y" line per point
                        json: {"set_id":..,"method":..,"n":..,"seed":..,"points":[[x,y],..]}
                        npy: a NumPy .npy file (format 1.0) of shape (points, 2),
                        float64 little-endian, exact; needs --out (numpy.load reads it)
                        table, c-header: the sampler's table for a list of spp
                        instead (fpo export --format table --help)
  --out FILE            write to FILE instead of standard output
  --subsets K           the set's stored split into K subsets of N / K points:
                        all points in subset order (subset j is points j*N/K to
                        (j+1)*N/K - 1; csv adds a column "subset"; json adds "k"
                        and "partition_method")
  --subset J            with --subsets: only subset J (0-based; json adds
                        "subset")
  --partition-method M  with --subsets: greedy or refined (default: the
                        stored split of K with the best worst subset)
  --progressive         the set in its stored nested order (fpo order, fpo
                        generate --progressive): the first m points are a
                        well-spaced m-set for every power of two m; without
                        --method and --set-id the set of that n and stored seed whose
                        order has the best worst prefix (json adds
                        "order_method")
  --order-method M      greedy, halving or progressive (default: the set's
                        order with the best worst prefix)
  --help                this text
(--seed and --partitions are the deprecated old names of --stored-seed and
--subsets.)
)";

struct Selection {
  PointList points;
  std::vector<std::uint32_t> subset_of;  // per point; empty unless a whole partitioned set
  std::string json_extra;                // fields after "seed"
};

void print_points(FILE* out, const SetRecord& set, const Selection& selection, const std::string& format) {
  const PointList& points = selection.points;
  if (format == "npy") {
    std::vector<double> values;
    values.reserve(2 * points.size());
    for (const Point2& p : points) values.insert(values.end(), {p.x, p.y});
    const std::string bytes = npy_float64_matrix(values, points.size(), 2);
    std::fwrite(bytes.data(), 1, bytes.size(), out);
  } else if (format == "txt") {
    for (const Point2& p : points) std::fprintf(out, "%.17g %.17g\n", p.x, p.y);
  } else if (format == "csv") {
    const bool labelled = !selection.subset_of.empty();
    std::fputs(labelled ? "x,y,subset\n" : "x,y\n", out);
    for (std::size_t i = 0; i < points.size(); ++i) {
      if (labelled)
        std::fprintf(out, "%.17g,%.17g,%u\n", points[i].x, points[i].y, selection.subset_of[i]);
      else
        std::fprintf(out, "%.17g,%.17g\n", points[i].x, points[i].y);
    }
  } else {
    std::string head;
    append_json_string(head, set.method);
    std::fprintf(out, "{\"set_id\":%lld,\"method\":%s,\"n\":%u,\"seed\":%llu%s,\"points\":[",
                 static_cast<long long>(set.set_id), head.c_str(), set.n, static_cast<unsigned long long>(set.seed),
                 selection.json_extra.c_str());
    for (std::size_t i = 0; i < points.size(); ++i)
      std::fprintf(out, "%s[%.17g,%.17g]", i ? "," : "", points[i].x, points[i].y);
    std::fputs("]}\n", out);
  }
}

// Writes the selection to --out (whole or not at all) or to standard output;
// any failed write is an error (exit 1).
void write_selection(const std::optional<std::string>& out, const SetRecord& set, const Selection& selection,
                     const std::string& format) {
  if (out) {
    OutputFile file(*out);
    print_points(file.stream(), set, selection, format);
    file.commit();
    return;
  }
  print_points(stdout, set, selection, format);
  if (std::fflush(stdout) != 0 || std::ferror(stdout))
    throw std::runtime_error("cannot write the output: " + std::string(std::strerror(errno)));
}

constexpr const char* kExportOptions[] = {"store",       "n",           "stored-seed", "method",           "set-id",
                                          "format",      "subsets",     "subset",      "partition-method", "out",
                                          "progressive", "order-method"};

// Renamed options: one word per meaning (a stored seed value, a subset
// count, a seed count). The old names stay one release.
const std::vector<RenamedOption> kRenamedSetOptions = {{"seed", "stored-seed"}, {"partitions", "subsets"}};
const std::vector<RenamedOption> kRenamedTableOptions = {{"seeds", "seed-count"}, {"partitions", "subsets"}};

// What to export, checked before the store is opened.
struct ExportRequest {
  std::string path, format;
  std::optional<std::string> out;
  std::optional<std::uint64_t> set_id;
  std::uint64_t n = 0, seed = 0;
  std::string method;
  bool progressive = false, partitioned = false;
  std::string order_method;      // "" = the best stored order
  std::uint64_t k = 1;           // --subsets
  std::string partition_method;  // "" = the best stored split
};

std::string canonical_order_method(const Options& options) {
  if (!options.has("order-method")) return "";
  try {
    return order_method_name(parse_order_method(*options.get("order-method")));
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
}

// The set to export: --set-id, or --n and --stored-seed (and --method).
void parse_set_choice(const Options& options, ExportRequest& request) {
  if (options.has("set-id")) {
    if (options.has("n") || options.has("stored-seed") || options.has("method"))
      throw UsageError("give either --set-id or --n and --stored-seed (and --method)");
    request.set_id = options.get_uint("set-id", 0);
    return;
  }
  request.n = options.get_uint("n", 0);
  if (!options.has("n")) throw UsageError("missing required option '--n' (or --set-id)");
  request.seed = options.get_uint("stored-seed", 0);
  if (!options.has("stored-seed")) throw UsageError("missing required option '--stored-seed'");
  if (request.n < 2 || request.n > UINT32_MAX)
    throw UsageError("n must be at least 2 (got " + std::to_string(request.n) + ")");
  if (const std::string problem = partition_problem(request.n, request.k); request.partitioned && !problem.empty())
    throw UsageError("--subsets: " + problem);
  request.method = options.get("method").value_or("");
}

ExportRequest parse_export(const Options& options) {
  ExportRequest request;
  request.path = options.required("store");
  request.format = options.get("format").value_or("txt");
  const std::string& format = request.format;
  if (format != "txt" && format != "csv" && format != "json" && format != "npy")
    throw UsageError("unknown format '" + format + "' (txt, csv, json, npy, table or c-header)");
  if (format == "npy" && !options.has("out")) throw UsageError("--format npy needs --out FILE");
  if (!options.has("subsets") && (options.has("subset") || options.has("partition-method")))
    throw UsageError("--subset and --partition-method need --subsets");
  if (options.has("progressive") && options.has("subsets")) throw UsageError("give either --progressive or --subsets");
  if (options.has("order-method") && !options.has("progressive"))
    throw UsageError("--order-method needs --progressive");
  request.out = options.get("out");
  request.progressive = options.has("progressive");
  request.partitioned = options.has("subsets");
  request.order_method = canonical_order_method(options);
  request.k = options.get_uint("subsets", 1);
  if (options.has("partition-method"))
    request.partition_method = partition_method_name(parse_partition_method_option(options.get("partition-method")));
  parse_set_choice(options, request);
  return request;
}

// The chosen set (none if the store lacks it) and how messages name it.
std::optional<SetRecord> find_set(const Store& store, const ExportRequest& request, std::string& wanted) {
  if (request.set_id) {
    wanted = "set_id " + std::to_string(*request.set_id);
    return store.find(static_cast<std::int64_t>(*request.set_id));
  }
  wanted = "n = " + std::to_string(request.n) + ", seed = " + std::to_string(request.seed) +
           (request.method.empty() ? std::string() : ", method " + request.method);
  const auto n = static_cast<std::uint32_t>(request.n);
  if (!request.progressive) return store.find(request.method, n, request.seed);
  const std::int64_t id = store.find_ordered_set(n, request.seed, request.method, request.order_method);
  return id != 0 ? store.find(id) : std::nullopt;
}

// The set in its stored nested order; none (said on stderr) if it has none.
std::optional<Selection> select_in_order(const Store& store, const ExportRequest& request, const SetRecord& set,
                                         const std::string& wanted) {
  const auto order = store.find_order(set.set_id, request.order_method);
  if (!order) {
    std::fprintf(stderr, "fpo export: set %lld (%s) has no %s%snested order in '%s'; make one with fpo order\n",
                 static_cast<long long>(set.set_id), printable(wanted).c_str(), request.order_method.c_str(),
                 request.order_method.empty() ? "" : " ", printable(request.path).c_str());
    return std::nullopt;
  }
  Selection selection;
  selection.points = in_order(set.points, order->permutation);
  selection.json_extra = ",\"order_method\":";
  append_json_string(selection.json_extra, order->method);
  return selection;
}

// The set's points in the order of its stored split into k (all subsets, or
// --subset J alone); none (said on stderr) if it has no such split.
std::optional<Selection> select_partition(const Store& store, const ExportRequest& request, const Options& options,
                                          const SetRecord& set, const std::string& wanted) {
  const std::uint64_t k = request.k;
  if (const std::string problem = partition_problem(set.n, k); !problem.empty())
    throw UsageError("--subsets: " + problem);
  const bool one_subset = options.has("subset");
  const std::uint64_t subset = options.get_uint("subset", 0);
  if (one_subset && subset >= k)
    throw UsageError("--subset must be below k = " + std::to_string(k) + " (got " + std::to_string(subset) + ")");
  Permutation permutation(set.n);
  for (std::uint32_t i = 0; i < set.n; ++i) permutation[i] = i;
  std::string used_method;
  if (k > 1) {
    const auto partition = store.find_partition(set.set_id, static_cast<std::uint32_t>(k), request.partition_method);
    if (!partition) {
      std::fprintf(stderr,
                   "fpo export: set %lld (%s) has no %s%spartition into %llu subsets in '%s'; make one with fpo "
                   "partition\n",
                   static_cast<long long>(set.set_id), printable(wanted).c_str(), request.partition_method.c_str(),
                   request.partition_method.empty() ? "" : " ", static_cast<unsigned long long>(k),
                   printable(request.path).c_str());
      return std::nullopt;
    }
    permutation = partition->permutation;
    used_method = partition->method;
  }
  Selection selection;
  const std::size_t m = set.n / k;
  for (std::size_t position = 0; position < permutation.size(); ++position) {
    const auto j = static_cast<std::uint32_t>(position / m);
    if (one_subset && j != subset) continue;
    selection.points.push_back(set.points[permutation[position]]);
    if (!one_subset) selection.subset_of.push_back(j);
  }
  selection.json_extra = ",\"k\":" + std::to_string(k);
  if (!used_method.empty()) {
    selection.json_extra += ",\"partition_method\":";
    append_json_string(selection.json_extra, used_method);
  }
  if (one_subset) selection.json_extra += ",\"subset\":" + std::to_string(subset);
  return selection;
}

}  // namespace

int run_export(const std::vector<std::string>& given) {
  if (export_wants_sample_table(given))
    return run_export_table(with_new_option_names(given, kRenamedTableOptions, "export"));
  const std::vector<std::string> args = with_new_option_names(given, kRenamedSetOptions, "export");
  std::vector<OptionSpec> specs;
  for (const char* name : kExportOptions) specs.push_back({name, std::string(name) != "progressive"});
  const Options options(args, specs);
  if (options.help()) {
    std::fputs(kHelp, stdout);
    return kExitOk;
  }
  const ExportRequest request = parse_export(options);
  const Store store = Store::open(request.path, Store::Mode::ReadOnly);
  std::string wanted;
  const std::optional<SetRecord> set = find_set(store, request, wanted);
  if (!set) {
    std::fprintf(stderr, "fpo export: no set with %s in '%s'\n", printable(wanted).c_str(),
                 printable(request.path).c_str());
    return kExitUsage;
  }
  std::optional<Selection> selection;
  if (request.progressive)
    selection = select_in_order(store, request, *set, wanted);
  else if (request.partitioned)
    selection = select_partition(store, request, options, *set, wanted);
  else
    selection = Selection{set->points, {}, ""};
  if (!selection) return kExitUsage;
  // Only now, with the set found: a refused export creates no file.
  write_selection(request.out, *set, *selection, request.format);
  return kExitOk;
}

}  // namespace fpo::gen
