// SPDX-License-Identifier: MIT
// Accessors and reference counting of a point set. All are NULL-safe, per fpo.h.
#include "set.h"

extern "C" fpo_set* fpo_set_retain(fpo_set* set) {
  if (set != nullptr) set->refs.fetch_add(1, std::memory_order_relaxed);  // the caller already holds one
  return set;
}

extern "C" void fpo_set_release(fpo_set* set) {
  // acq_rel: the last releaser must see every other thread's reads finished.
  if (set != nullptr && set->refs.fetch_sub(1, std::memory_order_acq_rel) == 1) delete set;
}

extern "C" size_t fpo_set_size(const fpo_set* set) { return set != nullptr ? set->points.size() / 2 : 0; }

extern "C" const double* fpo_set_points(const fpo_set* set) { return set != nullptr ? set->points.data() : nullptr; }

extern "C" const float* fpo_set_points_f32(const fpo_set* set) {
  return set != nullptr ? set->points_f32.data() : nullptr;
}

extern "C" uint64_t fpo_set_stored_seed(const fpo_set* set) { return set != nullptr ? set->seed : 0; }

// The deprecated old name.
extern "C" uint64_t fpo_set_seed(const fpo_set* set) { return set != nullptr ? set->seed : 0; }

extern "C" const char* fpo_set_method(const fpo_set* set) { return set != nullptr ? set->method.c_str() : ""; }

extern "C" int64_t fpo_set_id(const fpo_set* set) { return set != nullptr ? set->set_id : 0; }

extern "C" uint32_t fpo_set_subset_count(const fpo_set* set) { return set != nullptr ? set->k : 0; }

extern "C" size_t fpo_set_subset_size(const fpo_set* set) { return set != nullptr ? fpo_set_size(set) / set->k : 0; }

extern "C" const char* fpo_set_order_method(const fpo_set* set) {
  return set != nullptr ? set->order_method.c_str() : "";
}

extern "C" const char* fpo_set_partition_method(const fpo_set* set) {
  return set != nullptr ? set->partition_method.c_str() : "";
}

extern "C" int fpo_set_subset(const fpo_set* set, uint32_t j, size_t* out_first, size_t* out_count) {
  if (out_first != nullptr) *out_first = 0;
  if (out_count != nullptr) *out_count = 0;
  if (set == nullptr) return FPO_INVALID_HANDLE;
  if (out_first == nullptr || out_count == nullptr || j >= set->k) return FPO_INVALID_ARGUMENT;
  const size_t m = fpo_set_subset_size(set);
  *out_first = j * m;
  *out_count = m;
  return FPO_OK;
}

extern "C" const uint32_t* fpo_set_permutation(const fpo_set* set) {
  return set != nullptr && !set->permutation.empty() ? set->permutation.data() : nullptr;
}
