// SPDX-License-Identifier: MIT
// The store the runtime benchmarks read, written to a new temporary
// directory: fpo-global sets of n = 16 ... 4096 (8 seeds, a k = 4 partition
// each) and n-rooks sets of n = 16 and 64 for the strata sampler. Random
// points: speed does not depend on their quality.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "support/runtime_store_builder.h"

namespace fpo_bench {

// Returns the store's path, DIR/bench.fpo with DIR = /tmp/fpo-bench-XXXXXX.
inline std::string make_store() {
  char dir[] = "/tmp/fpo-bench-XXXXXX";
  if (::mkdtemp(dir) == nullptr) std::abort();
  const std::string p = std::string(dir) + "/bench.fpo";
  fpo_rt::StoreBuilder b(p);
  b.exec("BEGIN");
  for (uint32_t n : {16u, 64u, 256u, 1024u, 4096u})
    for (int64_t seed = 0; seed < 8; ++seed) {
      const int64_t id = b.add_set(fpo_rt::SetRow{"fpo-global", n, seed});
      b.add_partition(id, 4, "refined", 0.6, fpo_rt::permutation_for(n, 3));
    }
  for (uint32_t n : {16u, 64u})  // n-rooks sets for the strata sampler: (i + a) / n, (p(i) + b) / n
    for (int64_t seed = 0; seed < 8; ++seed) {
      const std::vector<uint32_t> perm = fpo_rt::permutation_for(n, 40 + seed);
      std::vector<double> pts = fpo_rt::points_for(n, 50 + seed);
      for (uint32_t i = 0; i < n; ++i) {
        pts[2 * i] = (i + 0.01 + 0.98 * pts[2 * i]) / n;
        pts[2 * i + 1] = (perm[i] + 0.01 + 0.98 * pts[2 * i + 1]) / n;
      }
      b.add_points(pts, seed, "fpo-nrooks");
    }
  b.exec("COMMIT");
  return p;
}

// make_store()'s store for the life of the object: the destructor removes
// the file and its directory (an open handle keeps reading it until closed).
class TempStore {
 public:
  TempStore() : path_(make_store()) {}
  ~TempStore() {
    std::remove(path_.c_str());
    ::rmdir(path_.substr(0, path_.rfind('/')).c_str());
  }
  TempStore(const TempStore&) = delete;
  TempStore& operator=(const TempStore&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

}  // namespace fpo_bench
