// SPDX-License-Identifier: MIT
// FPO speed: cost of one pass per variant and n (with the engines' counters), and time to delta_X >= 0.925.
// Run through scripts/bench; never part of ctest.
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include "optimizer/farthest_point_optimizer.h"
#include "optimizer/flat_optimizer.h"
#include "optimizer/fpo_engine.h"
#include "optimizer/optimize.h"
#include "optimizer/small_n_engine.h"
#include "optimizer/strip_pass.h"
#include "optimizer/tiled_optimizer.h"
#include "torus/random_points.h"
#include "torus/spatial_order.h"

namespace {

using namespace fpo::gen;

// Passes run before timing, so the measured passes see a near-converged set
// as most passes of a real run do.
constexpr int kWarmupPasses = 30;

double peak_rss_mib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // Linux reports KiB
}

// Second argument: the triangulation, 0 = cgal, 1 = flat (both in one run,
// side by side: the same moves, so the same work per pass).
TriangulationKind kind_arg(const benchmark::State& state) {
  return state.range(1) == 0 ? TriangulationKind::Cgal : TriangulationKind::Flat;
}

void pass(benchmark::State& state, SearchScope scope, VisitOrder order) {
  const auto n = static_cast<std::uint32_t>(state.range(0));
  FpoEngine optimizer(uniform_random_points(n, 0), scope, kind_arg(state));
  for (int i = 0; i < kWarmupPasses; ++i) optimizer.run_pass();
  std::size_t moved = 0;
  for (auto _ : state) {
    moved += order == VisitOrder::Index ? optimizer.run_pass() : optimizer.run_pass(hilbert_order(optimizer.points()));
  }
  state.SetLabel(triangulation_name(optimizer.active()));
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * n);  // point moves tried
  state.counters["moved_per_pass"] = static_cast<double>(moved) / static_cast<double>(state.iterations());
  state.counters["ns_per_point"] = benchmark::Counter(static_cast<double>(state.iterations()) * n,
                                                      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  // The optimizer's lifetime counters (warm-up included), per pass: where the bookkeeping spends its time.
  const OptimizerCounters counters = optimizer.counters();
  const double passes = static_cast<double>(kWarmupPasses) + static_cast<double>(state.iterations());
  const double tried = static_cast<double>(counters.moves_tried);
  state.counters["made_per_tried"] = tried == 0 ? 0.0 : static_cast<double>(counters.moves_made) / tried;
  state.counters["rebuilds_per_pass"] = static_cast<double>(counters.full_rebuilds) / passes;
  state.counters["stale_pops_per_pass"] = static_cast<double>(counters.stale_pops) / passes;
  state.counters["refills_per_pass"] = static_cast<double>(counters.queue_refills) / passes;
  // Global: the share of moves whose circle was in the point's own hole (a
  // local move would have chosen it too), and the bound mode's scans.
  state.counters["hole_share"] = tried == 0 ? 0.0 : static_cast<double>(counters.hole_choices) / tried;
  state.counters["bound_share"] = tried == 0 ? 0.0 : static_cast<double>(counters.bound_moves) / tried;
  state.counters["scans_per_pass"] = static_cast<double>(counters.bound_scans) / passes;
  // Moves that kept the point's neighbours (no removal; warm-up included).
  state.counters["kept_share"] = tried == 0 ? 0.0 : static_cast<double>(counters.stars_kept) / tried;
}

void BM_PassGlobal(benchmark::State& s) { pass(s, SearchScope::Global, VisitOrder::Index); }
void BM_PassGlobalHilbert(benchmark::State& s) { pass(s, SearchScope::Global, VisitOrder::Hilbert); }
void BM_PassLocal(benchmark::State& s) { pass(s, SearchScope::Local, VisitOrder::Index); }
void BM_PassLocalHilbert(benchmark::State& s) { pass(s, SearchScope::Local, VisitOrder::Hilbert); }

void pass_sizes(benchmark::internal::Benchmark* b) {
  b->ArgsProduct({{1024, 4096, 16384, 65536}, {0, 1}})->ArgNames({"n", "flat"})->Unit(benchmark::kMillisecond);
}
BENCHMARK(BM_PassGlobal)->Apply(pass_sizes);
BENCHMARK(BM_PassGlobalHilbert)->Apply(pass_sizes);
BENCHMARK(BM_PassLocal)->Apply(pass_sizes);
BENCHMARK(BM_PassLocalHilbert)->Apply(pass_sizes);

// Local strip passes (optimizer/strip_pass.h; --order strips) on 1 or 2
// threads (second argument), wall time: the same moves on both. Counters:
// the shares of points phase 1 and phase 2 left for later.
void BM_PassStrips(benchmark::State& state) {
  const auto n = static_cast<std::uint32_t>(state.range(0));
  const auto threads = static_cast<unsigned>(state.range(1));
  FpoEngine optimizer(uniform_random_points(n, 0), SearchScope::Local);
  for (int i = 0; i < kWarmupPasses; ++i) optimizer.run_pass();
  FlatOptimizer* flat = const_cast<FlatOptimizer*>(optimizer.flat());
  if (!flat) {
    state.SkipWithError("the flat triangulation handed over");
    return;
  }
  StripPass strips(*flat, threads);
  std::size_t moved = 0;
  double first = 0, second = 0;
  for (auto _ : state) {
    for (const std::uint32_t i : strips.run(*flat, moved)) moved += flat->move_point(i).moved ? 1 : 0;
    first += static_cast<double>(strips.deferred_after_first());
    second += static_cast<double>(strips.deferred_after_second());
  }
  const double passes = static_cast<double>(state.iterations());
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * n);
  state.counters["moved_per_pass"] = static_cast<double>(moved) / passes;
  state.counters["after_phase1"] = first / passes / n;
  state.counters["after_phase2"] = second / passes / n;
  state.counters["strips"] = strip_count(n);
}
BENCHMARK(BM_PassStrips)
    ->ArgsProduct({{4096, 16384, 65536}, {1, 2}})
    ->ArgNames({"n", "threads"})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

// The tiled engine that optimize() uses below kSmallNEngineBelowN points.
void BM_PassTiled(benchmark::State& state) {
  const auto n = static_cast<std::uint32_t>(state.range(0));
  TiledFarthestPointOptimizer optimizer(uniform_random_points(n, 0));
  for (int i = 0; i < kWarmupPasses; ++i) optimizer.run_pass();
  std::size_t moved = 0;
  for (auto _ : state) moved += optimizer.run_pass();
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * n);
  state.counters["moved_per_pass"] = static_cast<double>(moved) / static_cast<double>(state.iterations());
  const TiledCounters& counters = optimizer.counters();
  const double passes = static_cast<double>(kWarmupPasses) + static_cast<double>(state.iterations());
  const double tried = static_cast<double>(counters.moves_tried);
  state.counters["made_per_tried"] = tried == 0 ? 0.0 : static_cast<double>(counters.moves_made) / tried;
  state.counters["rebuilds_per_pass"] = static_cast<double>(counters.rebuilds) / passes;
}
BENCHMARK(BM_PassTiled)->Arg(16)->Arg(64)->Arg(127)->Unit(benchmark::kMicrosecond);

// The small-n engine that optimize() uses below kSmallNEngineBelowN points: the
// flat triangulation where every circle is below radius 1/4, else the tiled engine.
void BM_PassSmallN(benchmark::State& state) {
  const auto n = static_cast<std::uint32_t>(state.range(0));
  SmallNEngine optimizer(uniform_random_points(n, 0));
  for (int i = 0; i < kWarmupPasses; ++i) optimizer.run_pass();
  std::size_t moved = 0;
  for (auto _ : state) moved += optimizer.run_pass();
  state.SetLabel(optimizer.on_flat() ? "flat" : "tiled");
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * n);
  state.counters["moved_per_pass"] = static_cast<double>(moved) / static_cast<double>(state.iterations());
  const SmallNCounters& counters = optimizer.counters();
  const double moves = static_cast<double>(counters.flat_moves + counters.tiled_moves);
  state.counters["flat_share"] = moves == 0 ? 0.0 : static_cast<double>(counters.flat_moves) / moves;
  state.counters["to_tiled"] = counters.to_tiled;
}
BENCHMARK(BM_PassSmallN)->Arg(16)->Arg(64)->Arg(127)->Unit(benchmark::kMicrosecond);

void to_target(benchmark::State& state, Variant variant, unsigned strip_threads = 0) {
  const auto n = static_cast<std::uint32_t>(state.range(0));
  OptimizeOptions options;
  options.variant = variant;
  if (strip_threads > 0) {
    options.order = VisitOrder::Strips;
    options.threads = strip_threads;
  } else {
    options.triangulation = kind_arg(state);
  }
  double passes = 0, reached = 0;
  std::uint64_t seed = 0;
  for (auto _ : state) {
    const OptimizeResult result = optimize(uniform_random_points(n, seed++), StopRule{}, options);
    passes += result.passes;
    reached += result.reason == StopReason::MindistReached ? 1 : 0;
  }
  const auto runs = static_cast<double>(state.iterations());
  state.counters["passes"] = passes / runs;
  state.counters["reached"] = reached / runs;  // fraction of seeds reaching 0.925
  state.counters["peak_MiB"] = peak_rss_mib();
}

void BM_ToTargetGlobal(benchmark::State& s) { to_target(s, Variant::Global); }
void BM_ToTargetLocal(benchmark::State& s) { to_target(s, Variant::Local); }
void BM_ToTargetHybrid(benchmark::State& s) { to_target(s, Variant::Hybrid); }
// --order strips, second argument the threads (wall time).
void BM_ToTargetHybridStrips(benchmark::State& s) { to_target(s, Variant::Hybrid, static_cast<unsigned>(s.range(1))); }

void target_sizes(benchmark::internal::Benchmark* b) {
  b->ArgsProduct({{1024, 4096}, {0, 1}})->ArgNames({"n", "flat"})->Iterations(4)->Unit(benchmark::kMillisecond);
}
BENCHMARK(BM_ToTargetGlobal)->Apply(target_sizes);
BENCHMARK(BM_ToTargetLocal)->Apply(target_sizes);
BENCHMARK(BM_ToTargetHybrid)->Apply(target_sizes);
// n = 65536 on the flat triangulation only (CGAL: ~25 s a set).
BENCHMARK(BM_ToTargetGlobal)->Args({65536, 1})->ArgNames({"n", "flat"})->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ToTargetHybrid)->Args({65536, 1})->ArgNames({"n", "flat"})->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ToTargetHybridStrips)
    ->ArgsProduct({{4096}, {1, 2}})
    ->ArgNames({"n", "threads"})
    ->Iterations(4)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ToTargetHybridStrips)
    ->ArgsProduct({{65536}, {1, 2}})
    ->ArgNames({"n", "threads"})
    ->Iterations(1)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
