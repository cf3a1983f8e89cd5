// SPDX-License-Identifier: GPL-3.0-or-later
// fpo order: add nested (progressive) orders to stored sets.
#include <algorithm>
#include <chrono>
#include <cstdio>

#include "cmd/cli.h"
#include "order/order_records.h"
#include "store/store.h"
#include "util/int_list.h"

namespace fpo::gen {

namespace {

constexpr const char* kHelp = R"(usage: fpo order --store PATH --n LIST [--order-method M] [--seeds LIST]

Orders every stored set of each n so that its first m points, for every power
of two m, are a well-spaced set of m points (docs/progressive.md), and stores
the order as a permutation with the exact statistics of every power-of-two
prefix and of the whole set (view prefix_quality). The points do not move.
A set's order already stored (same method and parameters) is skipped.

options:
  --store PATH        an existing store (upgraded if older)
  --n LIST            set sizes, as in fpo generate (256 | 16..4096:pow2 | ...)
  --order-method M    greedy (default): farthest-point sampling, each point the
                      farthest from those before it; halving: each power-of-two
                      prefix the best half of the next (greedy and refined
                      partitioners). progressive moves the points and is made
                      by fpo generate --progressive
  --seeds LIST        only the sets of these seeds (default: all)
  --quiet             no line per set
  --help              this text
)";

}  // namespace

int run_order(const std::vector<std::string>& args) {
  const Options options(args,
                        {{"store", true}, {"n", true}, {"order-method", true}, {"seeds", true}, {"quiet", false}});
  if (options.help()) {
    std::fputs(kHelp, stdout);
    return kExitOk;
  }
  const std::string path = options.required("store");
  const StoredSetSelection selection = parse_stored_set_selection(options);
  OrderMethod method = OrderMethod::Greedy;
  try {
    method = parse_order_method(options.get("order-method").value_or("greedy"));
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  if (method == OrderMethod::Progressive)
    throw UsageError("--order-method progressive moves the points; make such sets with fpo generate --progressive");

  const std::vector<SetRecord> sets = find_stored_sets(path, selection, "order");
  if (sets.empty()) return kExitUsage;

  Store store = Store::open(path, Store::Mode::CreateOrOpen);
  const auto t0 = std::chrono::steady_clock::now();
  const std::string name = order_method_name(method);
  const std::string params = order_params_json(method);
  std::size_t written = 0;
  for (std::size_t i = 0; i < sets.size(); ++i) {
    const SetRecord& set = sets[i];
    if (store.contains_order(set.set_id, name, params)) continue;
    const OrderRecord record = make_order_record(set.points, method);
    written += store.insert_orders(set.set_id, {record});
    if (options.has("quiet")) continue;
    const WorstPrefix worst = worst_prefix(record.prefixes);
    std::fprintf(stderr, "[%zu/%zu] set %lld %s n=%u seed=%llu: worst prefix delta_min %.3f delta_avg %.3f (%.2f s)\n",
                 i + 1, sets.size(), static_cast<long long>(set.set_id), set.method.c_str(), set.n,
                 static_cast<unsigned long long>(set.seed), worst.delta_min, worst.delta_avg, record.seconds);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("ordered %zu sets (%s): %zu orders written, in %.2f s wall time\n", sets.size(), name.c_str(), written,
              wall);
  return kExitOk;
}

}  // namespace fpo::gen
