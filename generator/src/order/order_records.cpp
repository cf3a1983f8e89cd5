// SPDX-License-Identifier: GPL-3.0-or-later
#include "order/order_records.h"

#include <chrono>
#include <numeric>
#include <stdexcept>

#include "optimizer/optimize.h"
#include "order/lattice_start.h"
#include "order/prefix_quality.h"
#include "store/version.h"

namespace fpo::gen {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

std::string order_params_json(OrderMethod method, const RelaxOptions& relax) {
  return method == OrderMethod::Progressive ? relax.params_json() : "{}";
}

OrderRecord make_order_record(const PointList& points, OrderMethod method) {
  OrderRecord record;
  const auto t0 = std::chrono::steady_clock::now();
  switch (method) {
    case OrderMethod::Greedy:
      record.permutation = order_greedy(points);
      break;
    case OrderMethod::Halving:
      record.permutation = order_halving(points);
      break;
    case OrderMethod::Progressive:
      throw std::invalid_argument("the progressive order moves the points: make it with fpo generate --progressive");
  }
  record.seconds = seconds_since(t0);
  record.method = order_method_name(method);
  record.params = order_params_json(method);
  record.generator_version = FPO_GENERATOR_VERSION;
  record.prefixes = measure_prefixes(points, record.permutation);
  return record;
}

namespace {

// Relaxes `nested` (a set in nested order), orders each level farthest-first
// and measures the prefixes; the time counts from t0.
ProgressiveSet finish_progressive(const PointList& nested, const RelaxOptions& relax,
                                  std::chrono::steady_clock::time_point t0) {
  const RelaxResult relaxed = relax_nested(nested, relax);
  Permutation within(relaxed.points.size());
  std::iota(within.begin(), within.end(), 0u);
  order_within_levels(relaxed.points, within);
  ProgressiveSet out;
  out.points = in_order(relaxed.points, within);
  out.order.seconds = seconds_since(t0);
  out.order.permutation.resize(out.points.size());
  std::iota(out.order.permutation.begin(), out.order.permutation.end(), 0u);
  out.order.method = order_method_name(OrderMethod::Progressive);
  out.order.params = order_params_json(OrderMethod::Progressive, relax);
  out.order.generator_version = FPO_GENERATOR_VERSION;
  out.order.prefixes = measure_prefixes(out.points, out.order.permutation);
  out.quality = out.order.prefixes.back().quality;
  return out;
}

}  // namespace

ProgressiveSet make_progressive(const PointList& points, const RelaxOptions& relax) {
  const auto t0 = std::chrono::steady_clock::now();
  return finish_progressive(in_order(points, order_greedy(points)), relax, t0);
}

ProgressiveSet make_progressive_lattice(std::uint32_t n, std::uint64_t seed, const RelaxOptions& relax) {
  const auto t0 = std::chrono::steady_clock::now();
  return finish_progressive(lattice_start(n, seed, relax.jitter), relax, t0);
}

}  // namespace fpo::gen
