// SPDX-License-Identifier: GPL-3.0-or-later
// fpo stats: the quality table of a store, or the measure of a point file.
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "cmd/cli.h"
#include "optimizer/optimize.h"
#include "store/store.h"
#include "util/int_list.h"

namespace fpo::gen {

namespace {

constexpr const char* kHelp = R"(usage: fpo stats --store PATH [--sets]
       fpo stats --points FILE

With --store, prints per (method, n) the number of sets, delta_X (global
mindist / d_max: min, mean, max), the mean delta_avg (average mindist / d_max),
mean passes and mean seconds, as stored. --sets prints one row per set instead.

With --points, measures a text file of points in [0,1)^2: one "x y" or "x,y"
pair per line; blank lines, lines starting with '#' and a first line "x,y" are
skipped. The metric is toroidal; d_max = sqrt(2 / (sqrt(3) n)).
)";

void print_store_table(const Store& store, bool per_set) {
  const std::vector<SetRecord> sets = store.list();
  if (per_set) {
    std::printf("%8s  %-12s %8s %6s %7s  %-11s %9s %9s %9s\n", "set_id", "method", "n", "seed", "passes", "stop",
                "delta_min", "delta_avg", "seconds");
    for (const SetRecord& s : sets)
      std::printf("%8lld  %-12s %8u %6llu %7u  %-11s %9.5f %9.5f %9.3f\n", static_cast<long long>(s.set_id),
                  s.method.c_str(), s.n, static_cast<unsigned long long>(s.seed), s.passes, s.stop_reason.c_str(),
                  s.quality.delta_min, s.quality.delta_avg, s.seconds);
    return;
  }
  struct Row {
    std::size_t count = 0;
    double min_delta = 1e300, max_delta = -1e300, sum_delta = 0, sum_avg = 0, sum_passes = 0, sum_seconds = 0;
  };
  std::map<std::pair<std::string, std::uint32_t>, Row> rows;
  for (const SetRecord& s : sets) {
    Row& row = rows[{s.method, s.n}];
    ++row.count;
    row.min_delta = std::min(row.min_delta, s.quality.delta_min);
    row.max_delta = std::max(row.max_delta, s.quality.delta_min);
    row.sum_delta += s.quality.delta_min;
    row.sum_avg += s.quality.delta_avg;
    row.sum_passes += s.passes;
    row.sum_seconds += s.seconds;
  }
  std::printf("%-12s %8s %5s  %9s %9s %9s  %9s  %7s %8s\n", "method", "n", "sets", "dmin_min", "dmin_mean", "dmin_max",
              "davg_mean", "passes", "seconds");
  for (const auto& [key, row] : rows) {
    const double c = static_cast<double>(row.count);
    std::printf("%-12s %8u %5zu  %9.5f %9.5f %9.5f  %9.5f  %7.1f %8.3f\n", key.first.c_str(), key.second, row.count,
                row.min_delta, row.sum_delta / c, row.max_delta, row.sum_avg / c, row.sum_passes / c,
                row.sum_seconds / c);
  }
  if (rows.empty()) std::puts("(no sets stored)");
}

PointList read_points_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw UsageError("cannot read points file '" + path + "'");
  PointList points;
  std::string line;
  for (std::size_t number = 1; std::getline(in, line); ++number) {
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    if (number == 1 && line.rfind("x,y", 0) == 0) continue;
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream fields(line);
    std::string xs, ys, extra;
    fields >> xs >> ys;
    if (ys.empty() || (fields >> extra))
      throw UsageError(path + ":" + std::to_string(number) + ": expected two numbers");
    Point2 p;
    try {
      p = {parse_double(xs), parse_double(ys)};
    } catch (const std::invalid_argument& e) {
      throw UsageError(path + ":" + std::to_string(number) + ": " + e.what());
    }
    if (!(p.x >= 0 && p.x < 1 && p.y >= 0 && p.y < 1))
      throw UsageError(path + ":" + std::to_string(number) + ": point outside [0,1)^2");
    points.push_back(p);
  }
  if (points.size() < 2) throw UsageError("'" + path + "' holds fewer than 2 points");
  return points;
}

}  // namespace

int run_stats(const std::vector<std::string>& args) {
  const Options options(args, {{"store", true}, {"points", true}, {"sets", false}});
  if (options.help()) {
    std::fputs(kHelp, stdout);
    return kExitOk;
  }
  if (options.has("points") == options.has("store")) throw UsageError("give exactly one of --store and --points");
  if (const auto file = options.get("points")) {
    const PointList points = read_points_file(*file);
    const fpo_quality q = measure_quality(points);
    std::printf(
        "n          %zu\nd_min      %.17g\ndelta_min  %.6f\nd_avg      %.17g\ndelta_avg  %.6f\nd_max      %.17g\n",
        points.size(), q.d_min, q.delta_min, q.d_avg, q.delta_avg, q.d_max);
    return kExitOk;
  }
  const Store store = Store::open(*options.get("store"), Store::Mode::ReadOnly);
  print_store_table(store, options.has("sets"));
  return kExitOk;
}

}  // namespace fpo::gen
