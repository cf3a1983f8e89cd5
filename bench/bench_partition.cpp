// SPDX-License-Identifier: MIT
// Partition speed and quality: greedy and refined for n = 1024, 4096 and
// k = 2 ... 16 on a converged FPO set (seed 0, optimized once per n before
// timing). Counters carry the worst and mean subset delta_X and the mean
// subset delta-bar of the last split. Never part of ctest.
#include <benchmark/benchmark.h>

#include <map>

#include "optimizer/optimize.h"
#include "partition/partition.h"
#include "torus/random_points.h"

namespace {

using namespace fpo::gen;

const PointList& converged_set(std::uint32_t n) {
  static std::map<std::uint32_t, PointList> sets;
  auto& points = sets[n];
  if (points.empty()) {
    StopRule rule;
    rule.min_delta.reset();
    rule.converged_eps = 1e-9;
    points = optimize(uniform_random_points(n, 0), rule).points;
  }
  return points;
}

void split(benchmark::State& state, PartitionMethod method) {
  const auto n = static_cast<std::uint32_t>(state.range(0));
  const auto k = static_cast<std::uint32_t>(state.range(1));
  const PointList& points = converged_set(n);
  Permutation permutation;
  for (auto _ : state) {
    permutation = partition_points(points, k, method);
    benchmark::DoNotOptimize(permutation.data());
  }
  const PartitionQuality quality = measure_partition(points, permutation, k);
  state.counters["worst_delta"] = quality.delta_min_min;
  state.counters["mean_delta"] = quality.delta_min_mean;
  state.counters["mean_delta_avg"] = quality.delta_avg_mean;
}

void BM_Greedy(benchmark::State& s) { split(s, PartitionMethod::Greedy); }
void BM_Refined(benchmark::State& s) { split(s, PartitionMethod::Refined); }

void partition_cases(benchmark::internal::Benchmark* b) {
  b->ArgsProduct({{1024, 4096}, {2, 4, 8, 16}})->ArgNames({"n", "k"})->Unit(benchmark::kMillisecond);
}
BENCHMARK(BM_Greedy)->Apply(partition_cases);
BENCHMARK(BM_Refined)->Apply(partition_cases);

}  // namespace

BENCHMARK_MAIN();
