// SPDX-License-Identifier: MIT
// The sampler: one table entry of fpo/sample.h and a seed, immutable after
// creation. The sample calls are the header's functions, so the library and
// any port of the header agree bit for bit.
#include <algorithm>
#include <memory>
#include <vector>

#include "fpo/sample.h"
#include "sample_table.h"
#include "store.h"

struct fpo_sampler {
  std::vector<float> table;
  fpo_sample_entry entry{};
  uint32_t seed_key = 0;  // fpo_sample_seed_key(seed), computed once
  fpo_sampler_info info{};
};

namespace {

using fpo::internal::store_fail;

int sort_unique(fpo_store* store, const uint32_t* spp_list, size_t count, std::vector<uint32_t>& out) {
  if (spp_list == nullptr || count == 0) return store_fail(store, FPO_INVALID_ARGUMENT, "the spp list is empty");
  out.assign(spp_list, spp_list + count);
  for (uint32_t spp : out)
    if (const int rc = fpo::internal::check_spp(store, spp)) return rc;
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return FPO_OK;
}

}  // namespace

extern "C" void fpo_sampler_options_init(fpo_sampler_options* out_options, uint32_t spp) {
  if (out_options == nullptr) return;
  *out_options = fpo_sampler_options{};
  out_options->spp = spp;
  out_options->subset_count = 1;
  out_options->method = nullptr;  // the default method of the strata setting
  out_options->missing_spp = FPO_MISSING_SPP_ROUND_UP;
  out_options->strata = FPO_STRATA_ALL;
  out_options->screen = FPO_SCREEN_NONE;
}

extern "C" int fpo_sampler_create(fpo_store* store, const fpo_sampler_options* options, fpo_sampler** out_sampler) {
  if (out_sampler != nullptr) *out_sampler = nullptr;
  if (store == nullptr) return FPO_INVALID_HANDLE;
  if (out_sampler == nullptr) return fpo::internal::invalid_argument(store, "fpo_sampler_create: out_sampler is NULL");
  if (const int rc = fpo::internal::check_sampler_options(store, options)) return rc;
  if (const int rc = fpo::internal::check_spp(store, options->spp)) return rc;
  return fpo::internal::guarded(
      [&]() -> int {
        auto s = std::make_unique<fpo_sampler>();
        std::vector<fpo::internal::ServedSets> served;
        if (const int rc = fpo::internal::build_sample_table(store, *options, {options->spp}, s->table, served))
          return rc;
        s->entry = fpo_sample_entry_at(s->table.data(), 0);
        s->seed_key = fpo_sample_seed_key(options->seed);
        s->info.spp = served[0].spp;
        s->info.requested_spp = options->spp;
        s->info.n = served[0].n;
        s->info.subset_count = served[0].k;
        s->info.sets = served[0].sets;
        s->info.seed = options->seed;
        s->info.flags = served[0].flags;
        s->info.screen_tile = served[0].tile;
        *out_sampler = s.release();
        return FPO_OK;
      },
      [&](int code, const char* message) { return store_fail(store, code, message); });
}

extern "C" void fpo_sampler_destroy(fpo_sampler* sampler) { delete sampler; }

namespace {

// The checks and the one dispatch of both 2D entry points, inlined into each
// (a call between the two public functions cost about a fifth of a sample).
FPO_SAMPLE_INLINE inline int sample_2d(const fpo_sampler* sampler, uint32_t px, uint32_t py, uint32_t index,
                                       uint32_t dim, uint32_t frame, float* out_xy) {
  if (out_xy != nullptr) out_xy[0] = out_xy[1] = 0.0f;  // the failure value
  if (sampler == nullptr) return FPO_INVALID_HANDLE;
  if (out_xy == nullptr || index >= sampler->entry.spp) return FPO_INVALID_ARGUMENT;
  fpo_sample_2d_seeded(sampler->table.data(), sampler->entry, sampler->seed_key, px, py, index, dim, frame, out_xy);
  return FPO_OK;
}

FPO_SAMPLE_INLINE inline int sample_1d(const fpo_sampler* sampler, uint32_t px, uint32_t py, uint32_t index,
                                       uint32_t dim, uint32_t frame, float* out_x) {
  if (out_x != nullptr) *out_x = 0.0f;  // the failure value
  if (sampler == nullptr) return FPO_INVALID_HANDLE;
  if (out_x == nullptr || index >= sampler->entry.spp) return FPO_INVALID_ARGUMENT;
  *out_x = fpo_sample_1d_seeded(sampler->table.data(), sampler->entry, sampler->seed_key, px, py, index, dim, frame);
  return FPO_OK;
}

}  // namespace

extern "C" int fpo_sampler_sample_2d_frame(const fpo_sampler* sampler, uint32_t px, uint32_t py, uint32_t index,
                                           uint32_t dim, uint32_t frame, float* out_xy) {
  return sample_2d(sampler, px, py, index, dim, frame, out_xy);
}

extern "C" int fpo_sampler_sample_1d_frame(const fpo_sampler* sampler, uint32_t px, uint32_t py, uint32_t index,
                                           uint32_t dim, uint32_t frame, float* out_x) {
  return sample_1d(sampler, px, py, index, dim, frame, out_x);
}

extern "C" int fpo_sampler_sample_2d(const fpo_sampler* sampler, uint32_t px, uint32_t py, uint32_t index, uint32_t dim,
                                     float* out_xy) {
  return sample_2d(sampler, px, py, index, dim, 0u, out_xy);
}

extern "C" int fpo_sampler_sample_1d(const fpo_sampler* sampler, uint32_t px, uint32_t py, uint32_t index, uint32_t dim,
                                     float* out_x) {
  return sample_1d(sampler, px, py, index, dim, 0u, out_x);
}

extern "C" int fpo_sampler_get_info(const fpo_sampler* sampler, fpo_sampler_info* out_info) {
  if (out_info != nullptr) *out_info = fpo_sampler_info{};
  if (sampler == nullptr) return FPO_INVALID_HANDLE;
  if (out_info == nullptr) return FPO_INVALID_ARGUMENT;
  *out_info = sampler->info;
  return FPO_OK;
}

extern "C" int fpo_sampler_table(const fpo_sampler* sampler, const float** out_table, size_t* out_words) {
  if (out_table != nullptr) *out_table = nullptr;
  if (out_words != nullptr) *out_words = 0;
  if (sampler == nullptr) return FPO_INVALID_HANDLE;
  if (out_table == nullptr || out_words == nullptr) return FPO_INVALID_ARGUMENT;
  *out_table = sampler->table.data();
  *out_words = sampler->table.size();
  return FPO_OK;
}

extern "C" int fpo_store_sample_table(fpo_store* store, const fpo_sampler_options* options, const uint32_t* spp_list,
                                      size_t count, float* out_table, size_t capacity, size_t* out_words) {
  if (out_words != nullptr) *out_words = 0;
  if (store == nullptr) return FPO_INVALID_HANDLE;
  if (out_words == nullptr || (out_table == nullptr && capacity != 0))
    return fpo::internal::invalid_argument(store, "fpo_store_sample_table: NULL output");
  if (const int rc = fpo::internal::check_sampler_options(store, options)) return rc;
  return fpo::internal::guarded(
      [&]() -> int {
        std::vector<uint32_t> list;
        if (const int rc = sort_unique(store, spp_list, count, list)) return rc;
        std::vector<float> table;
        std::vector<fpo::internal::ServedSets> served;
        if (const int rc = fpo::internal::build_sample_table(store, *options, list, table, served)) return rc;
        *out_words = table.size();
        if (capacity < table.size()) return FPO_BUFFER_TOO_SMALL;
        std::copy(table.begin(), table.end(), out_table);
        return FPO_OK;
      },
      [&](int code, const char* message) { return store_fail(store, code, message); });
}
