// SPDX-License-Identifier: GPL-3.0-or-later
// fpo prefixes: every prefix of the stored nested orders, measured exactly.
#include <algorithm>
#include <cstdio>

#include "cmd/cli.h"
#include "order/nested_order.h"
#include "order/prefix_quality.h"
#include "store/sqlite_statement.h"
#include "store/store.h"
#include "util/int_list.h"
#include "util/printable.h"

namespace fpo::gen {

namespace {

constexpr const char* kHelp = R"(usage: fpo prefixes --store PATH [--n LIST] [--from M]

Measures the stored nested orders (fpo order, fpo generate --progressive) at
every prefix, not only the stored powers of two, with the runtime's exact
measure, and prints one row per order: the worst power-of-two prefix with
M <= m < n (delta_X and delta-bar), the whole set, and the worst over every
m from M to n (delta_X and delta-bar, and where delta-bar is lowest). Reads
only; O(n^2) per order.

options:
  --store PATH   the store (read only)
  --n LIST       only sets of these sizes (default: all with an order)
  --from M       the smallest prefix counted (default 16)
  --help         this text
)";

}  // namespace

int run_prefixes(const std::vector<std::string>& args) {
  const Options options(args, {{"store", true}, {"n", true}, {"from", true}});
  if (options.help()) {
    std::fputs(kHelp, stdout);
    return kExitOk;
  }
  const std::string path = options.required("store");
  std::vector<std::uint64_t> ns;
  try {
    if (options.has("n")) ns = parse_int_list(*options.get("n"));
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("bad list ") + e.what());
  }
  const std::uint64_t from = options.get_uint("from", 16);
  if (from < 2 || from > UINT32_MAX) throw UsageError("--from must be at least 2");
  const Store store = Store::open(path, Store::Mode::ReadOnly);
  Statement query(store.db(),
                  "SELECT s.set_id, s.method, s.n, s.seed, o.method, s.points, o.permutation "
                  "FROM point_order AS o JOIN point_set AS s USING (set_id) ORDER BY s.n, s.method, o.method, s.seed");
  std::printf("%7s  %-16s %5s %5s  %-11s  %-13s  %-13s  %-13s %6s\n", "set_id", "method", "n", "seed", "order",
              "pow2 dX/dbar", "whole dX/dbar", "all-m dX/dbar", "at m");
  std::size_t rows = 0;
  while (query.step()) {
    const auto n = static_cast<std::uint32_t>(query.int64(2));
    if (!ns.empty() && std::find(ns.begin(), ns.end(), n) == ns.end()) continue;
    const PointList points = decode_points(query.blob(5), n);
    const Permutation order = decode_permutation(query.blob(6), n);
    const auto low = static_cast<std::uint32_t>(std::min<std::uint64_t>(from, n));
    double pow2_min = 2, pow2_avg = 2, all_min = 2, all_avg = 2;
    std::uint32_t worst_at = 0;
    fpo_quality whole{};
    for (const PrefixQuality& p : measure_all_prefixes(points, order, low)) {
      if (p.m == n) whole = p.quality;
      if ((p.m & (p.m - 1)) == 0 && p.m < n) {
        pow2_min = std::min(pow2_min, p.quality.delta_min);
        pow2_avg = std::min(pow2_avg, p.quality.delta_avg);
      }
      all_min = std::min(all_min, p.quality.delta_min);
      if (p.quality.delta_avg < all_avg) {
        all_avg = p.quality.delta_avg;
        worst_at = p.m;
      }
    }
    std::printf("%7lld  %-16s %5u %5lld  %-11s  %.3f / %.3f  %.3f / %.3f  %.3f / %.3f %6u\n",
                static_cast<long long>(query.int64(0)), query.text(1).c_str(), n,
                static_cast<long long>(query.int64(3)), query.text(4).c_str(), pow2_min > 1 ? 0.0 : pow2_min,
                pow2_avg > 1.5 ? 0.0 : pow2_avg, whole.delta_min, whole.delta_avg, all_min, all_avg, worst_at);
    ++rows;
  }
  if (rows == 0) {
    std::fprintf(stderr, "fpo prefixes: no nested order%s in '%s'; make one with fpo order\n",
                 ns.empty() ? "" : " of those n", printable(path).c_str());
    return kExitUsage;
  }
  return kExitOk;
}

}  // namespace fpo::gen
