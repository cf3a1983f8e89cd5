// SPDX-License-Identifier: GPL-3.0-or-later
// fpo stats: the quality table of a store, or the measure of a point file.
#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <string_view>

#include "cmd/cli.h"
#include "optimizer/optimize.h"
#include "store/store.h"
#include "util/int_list.h"
#include "util/printable.h"

namespace fpo::gen {

namespace {

constexpr const char* kHelp = R"(usage: fpo stats --store PATH [--sets]
       fpo stats --points FILE

With --store, prints per (method, n) the number of sets, delta_X (global
mindist / d_max: min, mean, max), the mean delta_avg (average mindist / d_max),
mean passes and mean seconds, as stored. --sets prints one row per set instead.

With --points, measures a text file of points in [0,1)^2: one "x y" or "x,y"
pair per line (spaces around the comma allowed, no empty field); blank lines,
lines starting with '#' and a first line "x,y" are skipped. A number too small
for a double reads as the nearest double (1e-400 is 0). A bad line is an
error naming its line number (exit 2).
The metric is toroidal; d_max = sqrt(2 / (sqrt(3) n)).

options:
  --store PATH   the store (read only)
  --sets         with --store: one row per set
  --points FILE  measure the points of a text file instead
  --help         this text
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

// One coordinate. A decimal too small for a double is the double nearest to
// it (0, or a subnormal), as any other decimal is rounded; from_chars reports
// both ends of the range alike, strtod tells which one was hit.
double parse_coordinate(std::string_view text) {
  double value = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  const std::string quoted = "'" + printable(text) + "'";
  if (text.empty() || ec == std::errc::invalid_argument || ptr != end) throw UsageError(quoted + ": not a number");
  if (ec == std::errc::result_out_of_range) {
    value = std::strtod(std::string(text).c_str(), nullptr);
    if (std::fabs(value) > 1) throw UsageError(quoted + ": too large for a double");
  }
  if (!std::isfinite(value)) throw UsageError(quoted + ": not a finite number");
  return value;
}

// The two fields of a point line: "x,y" (spaces around either allowed) or
// "x y". An empty field ("0.1,,0.2", "0.1,0.2,") is an error, not skipped.
std::vector<std::string_view> point_fields(std::string_view line) {
  std::vector<std::string_view> fields;
  const auto trim = [](std::string_view f) {
    const auto first = f.find_first_not_of(" \t");
    if (first == std::string_view::npos) return std::string_view();
    return f.substr(first, f.find_last_not_of(" \t") - first + 1);
  };
  if (line.find(',') != std::string_view::npos) {
    for (std::size_t start = 0;;) {
      const std::size_t comma = std::min(line.find(',', start), line.size());
      fields.push_back(trim(line.substr(start, comma - start)));
      if (fields.back().empty()) throw UsageError("empty field");
      if (comma == line.size()) break;
      start = comma + 1;
    }
  } else {
    for (std::size_t start = line.find_first_not_of(" \t"); start != std::string_view::npos;
         start = line.find_first_not_of(" \t", start)) {
      const std::size_t stop = std::min(line.find_first_of(" \t", start), line.size());
      fields.push_back(line.substr(start, stop - start));
      start = stop;
    }
  }
  if (fields.size() != 2) throw UsageError("expected two numbers, \"x y\" or \"x,y\"");
  return fields;
}

PointList read_points_file(const std::string& path) {
  const std::string name = printable(path);
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (!std::filesystem::exists(status)) throw UsageError("cannot read points file '" + name + "': no such file");
  if (std::filesystem::is_directory(status)) throw UsageError("cannot read points file '" + name + "': is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw UsageError("cannot read points file '" + name + "': " + std::strerror(errno));
  PointList points;
  std::string line;
  for (std::size_t number = 1; std::getline(in, line); ++number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const auto first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '#') continue;
    if (number == 1 && line.rfind("x,y", 0) == 0) continue;
    const std::string where = name + ":" + std::to_string(number) + ": ";
    Point2 p;
    try {
      const std::vector<std::string_view> fields = point_fields(line);
      p = {parse_coordinate(fields[0]), parse_coordinate(fields[1])};
    } catch (const UsageError& e) {
      throw UsageError(where + e.what());
    }
    if (!(p.x >= 0 && p.x < 1 && p.y >= 0 && p.y < 1)) throw UsageError(where + "point outside [0,1)^2");
    points.push_back(p);
  }
  if (in.bad()) throw UsageError("cannot read points file '" + name + "': a read error");
  if (points.size() < 2) throw UsageError("'" + name + "' holds fewer than 2 points");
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
  if (options.has("sets") && !options.has("store")) throw UsageError("--sets applies to --store only");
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
