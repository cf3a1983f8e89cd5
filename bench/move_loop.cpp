// SPDX-License-Identifier: MIT
// FPO passes for counting instructions per point move (timings on a shared
// machine are noisy; instruction counts are not), the setting of
// bench_fpo's BM_Pass*: a random start, 30 warm-up passes, then the
// measured passes:
//   bench_move_loop SCOPE N PASSES [TRIANGULATION]
// SCOPE: global or local; TRIANGULATION: flat (default) or cgal. Under
//   valgrind --tool=callgrind --toggle-collect='*measured_passes*' bench_move_loop local 4096 4
// the total is the measured passes' instructions: divide by N * PASSES.
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "optimizer/fpo_engine.h"
#include "torus/random_points.h"

namespace {

using namespace fpo::gen;

constexpr int kWarmupPasses = 30;  // as bench_fpo.cpp

[[gnu::noinline]] std::size_t measured_passes(FpoEngine& engine, int passes) {
  std::size_t moved = 0;
  for (int i = 0; i < passes; ++i) moved += engine.run_pass();
  return moved;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4 || argc > 5 || (std::strcmp(argv[1], "global") != 0 && std::strcmp(argv[1], "local") != 0)) {
    std::fprintf(stderr, "usage: bench_move_loop global|local N PASSES [flat|cgal]\n");
    return 2;
  }
  const SearchScope scope = std::strcmp(argv[1], "global") == 0 ? SearchScope::Global : SearchScope::Local;
  const long n = std::strtol(argv[2], nullptr, 10);
  const int passes = std::atoi(argv[3]);
  const bool cgal = argc == 5 && std::strcmp(argv[4], "cgal") == 0;
  if (n < 128 || n > (1 << 24) || passes < 1) {
    std::fprintf(stderr, "bench_move_loop: N must be 128..2^24 and PASSES at least 1\n");
    return 2;
  }
  FpoEngine engine(uniform_random_points(static_cast<std::uint32_t>(n), 0), scope,
                   cgal ? TriangulationKind::Cgal : TriangulationKind::Flat);
  for (int i = 0; i < kWarmupPasses; ++i) engine.run_pass();
  const std::size_t moved = measured_passes(engine, passes);
  std::printf("%s n=%ld: %d passes, %zu moves made, triangulation %s\n", argv[1], n, passes, moved,
              engine.backend_name());
  return 0;
}
