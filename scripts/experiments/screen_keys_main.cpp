// SPDX-License-Identifier: GPL-3.0-or-later
// The prototype's driver for the screen-space key optimiser of
// generator/src/analysis/render_screen_keys.cpp (screen_space.py builds it
// with the system compiler): reads candidate sets, writes the tile's keys.
//
//   screen_keys SETS.bin OUT.bin TILE SIGMA INTEGRANDS SWEEPS SEED
// SETS.bin: uint32 count, uint32 n, then count * n * 2 doubles.
// OUT.bin: TILE * TILE records of (uint32 set, double x, double y), row-major.
// Prints the bank's objective before and after, and on a held-out bank.
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "analysis/render_screen_keys.h"

using namespace fpo::gen;
using namespace fpo::gen::analysis;

int main(int argc, char** argv) {
  if (argc != 8) {
    std::fprintf(stderr, "usage: screen_keys SETS.bin OUT.bin TILE SIGMA INTEGRANDS SWEEPS SEED\n");
    return 2;
  }
  try {
    std::FILE* in = std::fopen(argv[1], "rb");
    std::uint32_t head[2] = {0, 0};
    if (!in || std::fread(head, 4, 2, in) != 2) throw std::runtime_error("cannot read the sets");
    std::vector<PointList> sets(head[0], PointList(head[1]));
    for (PointList& s : sets)
      if (std::fread(s.data(), sizeof(Point2), s.size(), in) != s.size()) throw std::runtime_error("short sets file");
    std::fclose(in);
    ScreenKeysOptions options;
    options.tile = static_cast<std::uint32_t>(std::atoi(argv[3]));
    options.sigma = std::atof(argv[4]);
    options.integrands = static_cast<std::uint32_t>(std::atoi(argv[5]));
    options.sweeps = std::atof(argv[6]);
    options.seed = std::strtoull(argv[7], nullptr, 10);
    const ScreenKeysResult result = optimise_screen_keys(sets, options);
    ScreenKeysOptions held_out = options;
    held_out.seed += 1000003;
    std::vector<ScreenKey> random_keys = result.keys;
    for (std::size_t i = 0; i < random_keys.size(); ++i)
      random_keys[i] = result.keys[(i * 2654435761u) % random_keys.size()];
    std::printf("objective %.6e -> %.6e; held-out %.6e (same keys shuffled: %.6e)\n", result.objective_start,
                result.objective_end, screen_keys_objective(sets, result.keys, held_out),
                screen_keys_objective(sets, random_keys, held_out));
    std::FILE* out = std::fopen(argv[2], "wb");
    if (!out) throw std::runtime_error("cannot write the keys");
    for (const ScreenKey& k : result.keys) {
      std::fwrite(&k.set, 4, 1, out);
      std::fwrite(&k.offset, sizeof(Point2), 1, out);
    }
    std::fclose(out);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "screen_keys: %s\n", e.what());
    return 1;
  }
  return 0;
}
