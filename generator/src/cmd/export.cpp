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

namespace fpo::gen {

namespace {

constexpr const char* kHelp = R"(usage: fpo export --store PATH --n N --seed S [--method M] [--format F] [--out FILE]
       fpo export --store PATH --set-id ID [--format F] [--out FILE]
         [--partitions K [--subset J] [--partition-method M] | --progressive [--order-method M]]

Prints one stored point set to standard output.

options:
  --store PATH          the store (read only)
  --n N --seed S        the set of N points optimized from seed S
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
  --partitions K        the set's stored split into K subsets of N / K points:
                        all points in subset order (subset j is points j*N/K to
                        (j+1)*N/K - 1; csv adds a column "subset"; json adds "k"
                        and "partition_method")
  --subset J            with --partitions: only subset J (0-based; json adds
                        "subset")
  --partition-method M  with --partitions: greedy or refined (default: the
                        stored split of K with the best worst subset)
  --progressive         the set in its stored nested order (fpo order, fpo
                        generate --progressive): the first m points are a
                        well-spaced m-set for every power of two m; without
                        --method and --set-id the set of that n and seed whose
                        order has the best worst prefix (json adds
                        "order_method")
  --order-method M      greedy, halving or progressive (default: the set's
                        order with the best worst prefix)
  --help                this text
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

}  // namespace

int run_export(const std::vector<std::string>& args) {
  if (export_wants_sample_table(args)) return run_export_table(args);
  const Options options(args, {{"store", true},
                               {"n", true},
                               {"seed", true},
                               {"method", true},
                               {"set-id", true},
                               {"format", true},
                               {"partitions", true},
                               {"subset", true},
                               {"partition-method", true},
                               {"out", true},
                               {"progressive", false},
                               {"order-method", true}});
  if (options.help()) {
    std::fputs(kHelp, stdout);
    return kExitOk;
  }
  const std::string path = options.required("store");
  const std::string format = options.get("format").value_or("txt");
  if (format != "txt" && format != "csv" && format != "json" && format != "npy")
    throw UsageError("unknown format '" + format + "' (txt, csv, json, npy, table or c-header)");
  if (format == "npy" && !options.has("out")) throw UsageError("--format npy needs --out FILE");
  if (!options.has("partitions") && (options.has("subset") || options.has("partition-method")))
    throw UsageError("--subset and --partition-method need --partitions");
  if (options.has("progressive") && options.has("partitions"))
    throw UsageError("give either --progressive or --partitions");
  if (options.has("order-method") && !options.has("progressive"))
    throw UsageError("--order-method needs --progressive");
  std::string order_method;
  if (options.has("order-method")) {
    try {
      order_method = order_method_name(parse_order_method(*options.get("order-method")));
    } catch (const std::invalid_argument& e) {
      throw UsageError(e.what());
    }
  }
  const std::uint64_t k = options.get_uint("partitions", 1);
  const std::string partition_method =
      options.has("partition-method")
          ? partition_method_name(parse_partition_method_option(options.get("partition-method")))
          : "";

  std::optional<SetRecord> set;
  std::string wanted;
  std::optional<Store> store;
  if (options.has("set-id")) {
    if (options.has("n") || options.has("seed")) throw UsageError("give either --set-id or --n and --seed");
    const auto id = options.get_uint("set-id", 0);
    store.emplace(Store::open(path, Store::Mode::ReadOnly));
    set = store->find(static_cast<std::int64_t>(id));
    wanted = "set_id " + std::to_string(id);
  } else {
    const auto n = options.get_uint("n", 0);
    if (!options.has("n")) throw UsageError("missing required option '--n' (or --set-id)");
    const auto seed = options.get_uint("seed", 0);
    if (!options.has("seed")) throw UsageError("missing required option '--seed'");
    if (n < 2 || n > UINT32_MAX) throw UsageError("n must be at least 2 (got " + std::to_string(n) + ")");
    if (const std::string problem = partition_problem(n, k); options.has("partitions") && !problem.empty())
      throw UsageError("--partitions: " + problem);
    const std::string method = options.get("method").value_or("");
    store.emplace(Store::open(path, Store::Mode::ReadOnly));
    if (options.has("progressive")) {
      const std::int64_t id = store->find_ordered_set(static_cast<std::uint32_t>(n), seed, method, order_method);
      if (id != 0) set = store->find(id);
    } else {
      set = store->find(method, static_cast<std::uint32_t>(n), seed);
    }
    wanted = "n = " + std::to_string(n) + ", seed = " + std::to_string(seed) +
             (method.empty() ? std::string() : ", method " + method);
  }
  if (!set) {
    std::fprintf(stderr, "fpo export: no set with %s in '%s'\n", wanted.c_str(), path.c_str());
    return kExitUsage;
  }

  Selection selection;
  if (options.has("progressive")) {
    const auto order = store->find_order(set->set_id, order_method);
    if (!order) {
      std::fprintf(stderr, "fpo export: set %lld (%s) has no %s%snested order in '%s'; make one with fpo order\n",
                   static_cast<long long>(set->set_id), wanted.c_str(), order_method.c_str(),
                   order_method.empty() ? "" : " ", path.c_str());
      return kExitUsage;
    }
    selection.points = in_order(set->points, order->permutation);
    selection.json_extra = ",\"order_method\":";
    append_json_string(selection.json_extra, order->method);
  } else if (!options.has("partitions")) {
    selection.points = set->points;
  } else {
    if (const std::string problem = partition_problem(set->n, k); !problem.empty())
      throw UsageError("--partitions: " + problem);
    const std::uint64_t subset = options.get_uint("subset", 0);
    if (options.has("subset") && subset >= k)
      throw UsageError("--subset must be below k = " + std::to_string(k) + " (got " + std::to_string(subset) + ")");
    Permutation permutation(set->n);
    for (std::uint32_t i = 0; i < set->n; ++i) permutation[i] = i;
    std::string used_method;
    if (k > 1) {
      const auto partition = store->find_partition(set->set_id, static_cast<std::uint32_t>(k), partition_method);
      if (!partition) {
        std::fprintf(
            stderr,
            "fpo export: set %lld (%s) has no %s%spartition into %llu subsets in '%s'; make one with fpo partition\n",
            static_cast<long long>(set->set_id), wanted.c_str(), partition_method.c_str(),
            partition_method.empty() ? "" : " ", static_cast<unsigned long long>(k), path.c_str());
        return kExitUsage;
      }
      permutation = partition->permutation;
      used_method = partition->method;
    }
    const std::size_t m = set->n / k;
    for (std::size_t position = 0; position < permutation.size(); ++position) {
      const auto j = static_cast<std::uint32_t>(position / m);
      if (options.has("subset") && j != subset) continue;
      selection.points.push_back(set->points[permutation[position]]);
      if (!options.has("subset")) selection.subset_of.push_back(j);
    }
    selection.json_extra = ",\"k\":" + std::to_string(k);
    if (!used_method.empty()) {
      selection.json_extra += ",\"partition_method\":";
      append_json_string(selection.json_extra, used_method);
    }
    if (options.has("subset")) selection.json_extra += ",\"subset\":" + std::to_string(subset);
  }
  // Only now, with the set found: a refused export creates no file.
  write_selection(options.get("out"), *set, selection, format);
  return kExitOk;
}

}  // namespace fpo::gen
