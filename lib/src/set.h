// SPDX-License-Identifier: MIT
// The decoded point set behind an fpo_set handle.
#ifndef FPO_SRC_SET_H
#define FPO_SRC_SET_H

#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

#include "fpo/fpo.h"

// Immutable once built, so any number of threads may read it; reference
// counted so the cache and callers can share one copy. It owns everything it
// reports, so it outlives its store.
struct fpo_set {
  std::atomic<uint64_t> refs{1};
  int64_t set_id = 0;
  uint64_t seed = 0;
  uint32_t k = 1;
  std::vector<double> points;         // 2n, subset order when k >= 2
  std::vector<float> points_f32;      // the same, rounded, below 1
  std::vector<uint32_t> permutation;  // n stored indices; empty for k = 1
  std::string method;
  std::string partition_method;  // "" for k = 1
  std::string order_method;      // "" unless looked up nested
  int64_t order_id = 0;          // that nested order's point_order.order_id; 0 unless looked up nested

  // What the cache charges for the set: its arrays and strings.
  size_t bytes() const noexcept {
    return sizeof(*this) + points.capacity() * sizeof(double) + points_f32.capacity() * sizeof(float) +
           permutation.capacity() * sizeof(uint32_t) + method.capacity() + partition_method.capacity() +
           order_method.capacity();
  }
};

#endif  // FPO_SRC_SET_H
