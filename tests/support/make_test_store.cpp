// SPDX-License-Identifier: MIT
// Writes a small store with SQLite alone, for tests that run outside GoogleTest
// (the package consumer test): n = 64 and 256, two seeds, partitions k = 2, 4.
#include <cstdio>
#include <exception>

#include "support/runtime_store_builder.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: fpo_make_test_store PATH\n");
    return 2;
  }
  try {
    std::remove(argv[1]);
    fpo_rt::StoreBuilder b(argv[1]);
    for (uint32_t n : {64u, 256u})
      for (int64_t seed = 0; seed < 2; ++seed) {
        const int64_t id = b.add_set(fpo_rt::SetRow{"fpo-global", n, seed});
        b.add_partition(id, 2, "greedy", 0.5, fpo_rt::permutation_for(n, 2));
        b.add_partition(id, 4, "refined", 0.6, fpo_rt::permutation_for(n, 4));
      }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fpo_make_test_store: %s\n", e.what());
    return 1;
  }
}
