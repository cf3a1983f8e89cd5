// SPDX-License-Identifier: MIT
// CPU time per set of fpo generate's default rule (delta_X >= 0.925, restarts
// on) for small n, one set at a time, timed by the thread's CPU clock, so a
// shared machine's waiting does not count (the store's seconds are wall
// time). The same calls as fpo generate (methods/set_method.cpp), so the same
// sets. Prints per n: sets, CPU ms mean / max (and the seed of the max),
// restarts and passes of the slowest set; then the mean per n range and the
// summary.
// Usage: bench_small_n [N_FIRST N_LAST [SEEDS]]   (default 2 256 16)
#include <time.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include "optimizer/optimize.h"
#include "optimizer/restarts.h"
#include "torus/random_points.h"

namespace {

double thread_cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) * 1e-6;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace fpo::gen;
  const std::uint32_t first = argc > 2 ? static_cast<std::uint32_t>(std::atoi(argv[1])) : 2;
  const std::uint32_t last = argc > 2 ? static_cast<std::uint32_t>(std::atoi(argv[2])) : 256;
  const std::uint32_t seeds = argc > 3 ? static_cast<std::uint32_t>(std::atoi(argv[3])) : 16;
  if (first < 2 || last < first || seeds < 1) {
    std::fprintf(stderr, "usage: bench_small_n [N_FIRST N_LAST [SEEDS]] with 2 <= N_FIRST <= N_LAST\n");
    return 2;
  }
  // Exploration only: other restart parameters.
  RestartPolicy policy;
  if (const char* v = std::getenv("FPO_BENCH_STALL")) policy.stall_passes = static_cast<std::uint32_t>(std::atoi(v));
  if (const char* v = std::getenv("FPO_BENCH_SHAKE")) policy.shake = std::atof(v);
  const std::uint32_t step =
      std::getenv("FPO_BENCH_STEP") ? static_cast<std::uint32_t>(std::atoi(std::getenv("FPO_BENCH_STEP"))) : 1;
  // CPU time per set by n range (the default store's groups: n < 16, where
  // the target is reported, not promised; 16..127; 128..256).
  const char* range_names[3] = {"2..15", "16..127", "128..256"};
  double range_ms[3] = {0, 0, 0};
  std::uint32_t range_sets[3] = {0, 0, 0};
  double total = 0, worst = 0;
  double dmin = 1, dbar = 0;
  std::uint32_t worst_n = 0, worst_seed = 0, over = 0, sets = 0;
  std::printf("%5s %5s %9s %9s %5s %9s %7s\n", "n", "sets", "ms_mean", "ms_max", "seed", "restarts", "passes");
  for (std::uint32_t n = first; n <= last; n += step) {
    double sum = 0, max = 0;
    std::uint32_t max_seed = 0, max_restarts = 0, max_passes = 0;
    for (std::uint32_t seed = 0; seed < seeds; ++seed) {
      const double t0 = thread_cpu_ms();
      const RestartedResult r =
          optimize_with_restarts(uniform_random_points(n, seed), seed, StopRule{}, OptimizeOptions{}, policy);
      if (n >= 16) dmin = std::min(dmin, r.best.quality.delta_min);
      dbar += r.best.quality.delta_avg;
      const double ms = thread_cpu_ms() - t0;
      sum += ms;
      const int range = n < 16 ? 0 : n < 128 ? 1 : 2;
      range_ms[range] += ms;
      ++range_sets[range];
      over += ms > 50 ? 1 : 0;
      if (ms > max) {
        max = ms;
        max_seed = seed;
        max_restarts = r.restarts;
        max_passes = r.passes;
      }
    }
    std::printf("%5u %5u %9.3f %9.3f %5u %9u %7u\n", n, seeds, sum / seeds, max, max_seed, max_restarts, max_passes);
    total += sum;
    sets += seeds;
    if (max > worst) {
      worst = max;
      worst_n = n;
      worst_seed = max_seed;
    }
  }
  std::printf("CPU per set by n range:");
  for (int r = 0; r < 3; ++r)
    if (range_sets[r] > 0)
      std::printf(" %s %.2f ms (%u sets)", range_names[r], range_ms[r] / range_sets[r], range_sets[r]);
  std::printf("\n");
  std::printf("delta_X min (n >= 16) %.4f, mean delta-bar_X %.4f\n", dmin, dbar / sets);
  std::printf("CPU per set: mean %.2f ms, max %.2f ms (n = %u seed %u), sets over 50 ms: %u of %u\n", total / sets,
              worst, worst_n, worst_seed, over, sets);
  return 0;
}
