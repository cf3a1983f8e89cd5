// SPDX-License-Identifier: GPL-3.0-or-later
#include "cmd/render_bench_sets.h"

#include <algorithm>
#include <optional>
#include <stdexcept>
#include <string>

#include "order/nested_order.h"
#include "store/analysis_records.h"

namespace fpo::gen {
namespace {

std::string seed_text(const std::vector<std::uint64_t>& seeds) {
  std::string text;
  for (const std::uint64_t s : seeds) text += (text.empty() ? "" : ",") + std::to_string(s);
  return text;
}

}  // namespace

StoredSets load_stored_sets(const Store& store, const std::string& method, const std::vector<std::uint64_t>& set_seeds,
                            const std::vector<std::uint32_t>& spps) {
  StoredSets result;
  std::string seeds_used;
  for (const std::uint32_t spp : spps) {
    std::vector<std::uint64_t> used;
    try {
      (*result.sets)[spp] = load_sets(store, method, spp, set_seeds, &used);
    } catch (const StoreError& e) {
      throw StoreError(std::string(e.what()) + " for the samplers at spp " + std::to_string(spp) +
                       " (fpo generate --store " + store.path() + " --n " + std::to_string(spp) +
                       (method == "fpo-global" ? "" : " --method " + method) + ")");
    }
    const std::string text = seed_text(used);
    seeds_used = seeds_used.empty() || seeds_used == text ? text : "per spp";
  }
  result.description = method + " seeds " + seeds_used;
  return result;
}

StoredSets load_prefix_sets(const Store& store, const std::string& method, const std::string& order_method,
                            std::uint32_t n, const std::vector<std::uint64_t>& set_seeds,
                            const std::vector<std::uint32_t>& spps) {
  for (const std::uint32_t spp : spps)
    if (spp > n)
      throw std::invalid_argument("prefix:" + method + ": spp " + std::to_string(spp) +
                                  " is above the sets' n = " + std::to_string(n) + " (--prefix-n)");
  std::vector<std::uint64_t> seeds = set_seeds;
  if (seeds.empty()) {
    for (const SetRecord& row : store.list())
      if (row.method == method && row.n == n) seeds.push_back(row.seed);
    std::sort(seeds.begin(), seeds.end());
    seeds.erase(std::unique(seeds.begin(), seeds.end()), seeds.end());
  }
  const std::string what = method + " set with n = " + std::to_string(n);
  if (seeds.empty()) throw StoreError("no " + what + " in '" + store.path() + "'");
  std::vector<PointList> ordered;
  std::vector<std::string> order_methods;
  for (const std::uint64_t seed : seeds) {
    const std::int64_t id = store.find_ordered_set(n, seed, method, order_method);
    const std::optional<SetRecord> set = id != 0 ? store.find(id) : std::nullopt;
    const std::optional<OrderRecord> order = set ? store.find_order(id, order_method) : std::nullopt;
    if (!order)
      throw StoreError("no " + what + ", seed = " + std::to_string(seed) + " with a " +
                       (order_method.empty() ? std::string() : order_method + " ") + "nested order in '" +
                       store.path() + "' (fpo order --store " + store.path() + " --n " + std::to_string(n) +
                       (order_method.empty() ? std::string() : " --order-method " + order_method) + ")");
    ordered.push_back(in_order(set->points, order->permutation));
    if (std::find(order_methods.begin(), order_methods.end(), order->method) == order_methods.end())
      order_methods.push_back(order->method);
  }
  StoredSets result;
  for (const std::uint32_t spp : spps) {
    std::vector<PointList>& prefixes = (*result.sets)[spp];
    for (const PointList& points : ordered) prefixes.emplace_back(points.begin(), points.begin() + spp);
  }
  std::string orders;
  for (const std::string& m : order_methods) orders += (orders.empty() ? "" : ",") + m;
  result.description =
      "prefixes of " + method + " n " + std::to_string(n) + " in " + orders + " order seeds " + seed_text(seeds);
  return result;
}

}  // namespace fpo::gen
