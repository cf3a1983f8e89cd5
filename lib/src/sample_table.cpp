// SPDX-License-Identifier: MIT
// Sampler tables from a store: which stored sets serve each spp (the missing
// spp rule of fpo.h, with nested orders when stored), laid out as
// fpo/sample.h specifies. Uses the public
// lookups, so the sets are exactly those fpo_store_lookup() returns.
#include "sample_table.h"

#include <algorithm>
#include <cstring>
#include <map>
#include <memory>
#include <string>
#include <utility>

#include "sample_strata.h"
#include "store.h"

namespace {

using fpo::internal::ServedSets;
using fpo::internal::store_fail;

bool method_matches(const char* wanted, const char* method) {
  return wanted != nullptr ? std::strcmp(wanted, method) == 0 : std::strncmp(method, "fpo-", 4) == 0;
}

std::string sets_text(uint32_t spp, uint32_t k, const char* method) {
  std::string s = k < 2 ? "sets of " + std::to_string(spp) + " points"
                        : "sets of " + std::to_string(spp * k) + " points split into " + std::to_string(k);
  if (method != nullptr) s += std::string(" by method '") + method + "'";
  return s;
}

// The stored size that serves spp: n = spp * k if stored (with a partition
// into k when k >= 2), else under FPO_MISSING_SPP_PREFIX the smallest
// n = m * k, m > spp, that is.
int choose_n(fpo_store* store, const fpo_sampler_options& o, uint32_t k, uint32_t spp, uint32_t& out_n,
             uint32_t& out_flags) {
  fpo_catalog* raw = nullptr;
  if (const int rc = fpo_store_catalog(store, &raw)) return rc;
  std::unique_ptr<fpo_catalog, void (*)(fpo_catalog*)> cat(raw, fpo_catalog_destroy);
  const uint64_t exact = uint64_t{spp} * k;
  uint32_t above = 0;
  bool exact_found = false, exact_unsplit = false;
  for (size_t i = 0; i < fpo_catalog_size(raw); ++i) {
    const fpo_catalog_entry* e = fpo_catalog_entry_at(raw, i);
    if (!method_matches(o.method, e->method) || e->seeds == 0) continue;
    if (k >= 2 && e->k == 1 && e->n == exact) exact_unsplit = true;
    if (e->k != k || e->n % k != 0) continue;
    if (e->n == exact)
      exact_found = true;
    else if (e->n > exact && (above == 0 || e->n < above))
      above = e->n;
  }
  if (exact_found) {
    out_n = static_cast<uint32_t>(exact);
    out_flags = 0;
    return FPO_OK;
  }
  if (o.missing_spp == FPO_MISSING_SPP_PREFIX && above != 0) {
    out_n = above;
    out_flags = FPO_SAMPLE_FLAG_PREFIX;
    return FPO_OK;
  }
  std::string msg = "the store has no " + sets_text(spp, k, o.method);
  if (exact_unsplit) msg += " (the sets exist, but none has a partition into " + std::to_string(k) + ")";
  if (o.missing_spp == FPO_MISSING_SPP_PREFIX)
    msg += ", and none larger to serve a prefix of";
  else if (above != 0)
    msg += "; the next larger is n = " + std::to_string(above) + " (FPO_MISSING_SPP_PREFIX would serve a prefix of it)";
  return store_fail(store,
                    exact_unsplit && !(o.missing_spp == FPO_MISSING_SPP_PREFIX && above != 0) ? FPO_PARTITION_NOT_FOUND
                                                                                              : FPO_NOT_FOUND,
                    msg);
}

// Appends every set (k = 1) or subset (k >= 2) of n points split k ways,
// one stored seed after another, up to o.seeds seeds.
int append_sets(fpo_store* store, const fpo_sampler_options& o, uint32_t k, uint32_t n, std::vector<float>& table,
                uint32_t& out_sets) {
  uint32_t count = 0;
  if (const int rc = fpo_store_count(store, o.method, n, &count)) return rc;
  out_sets = 0;
  uint32_t used = 0;
  for (uint32_t si = 0; si < count && (o.seeds == 0 || used < o.seeds); ++si) {
    fpo_query q;
    fpo_query_init(&q, n);
    q.k = k;
    q.seed_index = si;
    q.method = o.method;
    fpo_set* set = nullptr;
    const int rc = fpo_store_lookup(store, &q, &set);
    if (rc == FPO_PARTITION_NOT_FOUND) continue;  // this seed has no such partition; others may
    if (rc != FPO_OK) return rc;
    if (o.strata != FPO_STRATA_NONE) {
      fpo::internal::append_points_in_strata(fpo_set_points(set), n, table);
    } else {
      const float* p = fpo_set_points_f32(set);
      table.insert(table.end(), p, p + 2 * size_t{n});
    }
    fpo_set_release(set);
    ++used;
    out_sets += k;
  }
  if (out_sets == 0)
    return store_fail(store, FPO_PARTITION_NOT_FOUND,
                      "no stored seed of n = " + std::to_string(n) + " has a partition into " + std::to_string(k));
  return FPO_OK;
}

// Under the prefix rule with k = 1: the sets of n that have a stored nested
// order, each in its best one (as fpo_store_lookup() with nested = 1 returns
// them, seed index 0, 1, ...), so that their first spp points are a
// well-spaced spp-set and not a random-like subset. out_sets = 0: none.
int append_nested_sets(fpo_store* store, const fpo_sampler_options& o, uint32_t n, std::vector<float>& table,
                       uint32_t& out_sets) {
  out_sets = 0;
  for (uint32_t si = 0; o.seeds == 0 || si < o.seeds; ++si) {
    fpo_query q;
    fpo_query_init(&q, n);
    q.nested = 1;
    q.seed_index = si;
    q.method = o.method;
    fpo_set* set = nullptr;
    const int rc = fpo_store_lookup(store, &q, &set);
    if (rc == FPO_ORDER_NOT_FOUND) break;  // past the last seed with an order (or none at all)
    if (rc != FPO_OK) return rc;
    const float* p = fpo_set_points_f32(set);
    table.insert(table.end(), p, p + 2 * size_t{n});
    fpo_set_release(set);
    ++out_sets;
  }
  return FPO_OK;
}

// Where an entry's points lie in the table.
struct Placed {
  uint32_t offset = 0, sets = 0;
  bool nested = false;  // in nested order (append_nested_sets)
};

}  // namespace

namespace fpo::internal {

int check_sampler_options(fpo_store* store, const fpo_sampler_options* options) {
  if (options == nullptr) return invalid_argument(store, "sampler options are NULL");
  if (options->missing_spp != FPO_MISSING_SPP_PREFIX && options->missing_spp != FPO_MISSING_SPP_FAIL)
    return invalid_argument(store, "unknown missing_spp policy");
  if (options->strata != FPO_STRATA_NONE && options->strata != FPO_STRATA_PIXEL && options->strata != FPO_STRATA_ALL)
    return invalid_argument(store, "unknown strata mode (FPO_STRATA_NONE, _PIXEL or _ALL)");
  if (options->strata != FPO_STRATA_NONE && options->k >= 2)
    return invalid_argument(store, "strata need whole n-rooks sets: k >= 2 subsets are not n-rooks");
  return FPO_OK;
}

int check_spp(fpo_store* store, uint32_t spp) {
  if (spp == 0 || spp > FPO_SAMPLER_MAX_SPP)
    return store_fail(store, FPO_INVALID_ARGUMENT,
                      "spp " + std::to_string(spp) + " is outside 1 .. " + std::to_string(FPO_SAMPLER_MAX_SPP));
  return FPO_OK;
}

int build_sample_table(fpo_store* store, const fpo_sampler_options& requested, const std::vector<uint32_t>& spp_list,
                       std::vector<float>& table, std::vector<ServedSets>& served) {
  // Strata serve n-rooks sets: method fpo-nrooks unless another is named.
  fpo_sampler_options options = requested;
  const bool strata = options.strata != FPO_STRATA_NONE;
  if (strata && options.method == nullptr) options.method = "fpo-nrooks";
  const uint32_t strata_flag = options.strata == FPO_STRATA_ALL     ? FPO_SAMPLE_FLAG_STRATA_ALL
                               : options.strata == FPO_STRATA_PIXEL ? FPO_SAMPLE_FLAG_STRATA_PIXEL
                                                                    : 0u;
  const uint32_t k = options.k < 2 ? 1 : options.k;
  if (uint64_t{FPO_SAMPLER_MAX_SPP} * k >= FPO_SAMPLE_MAX_WORDS)
    return store_fail(store, FPO_INVALID_ARGUMENT, "k " + std::to_string(k) + " is too large");
  const size_t dir = FPO_SAMPLE_HEADER_WORDS + FPO_SAMPLE_ENTRY_WORDS * spp_list.size();
  table.assign(dir, 0.0f);
  served.assign(spp_list.size(), ServedSets{});
  // (stored n, nested order wanted) -> where its sets lie; a prefix entry
  // wants the nested order, an exact one the stored order.
  std::map<std::pair<uint32_t, bool>, Placed> placed;
  for (size_t e = 0; e < spp_list.size(); ++e) {
    const uint32_t spp = spp_list[e];
    ServedSets& sv = served[e];
    uint32_t n = 0;
    if (const int rc = choose_n(store, options, k, spp, n, sv.flags)) return rc;
    if (strata && n != spp)
      return store_fail(store, FPO_NOT_FOUND,
                        "strata: the store has no " + sets_text(spp, 1, options.method) + " (the next larger is n = " +
                            std::to_string(n) + "; a prefix of a larger n-rooks set is not n-rooks)");
    const bool want_nested = k == 1 && (sv.flags & FPO_SAMPLE_FLAG_PREFIX) != 0;
    auto it = placed.find({n, want_nested});
    if (it == placed.end()) {
      Placed at;
      at.offset = static_cast<uint32_t>(table.size());
      if (want_nested) {
        if (const int rc = append_nested_sets(store, options, n, table, at.sets)) return rc;
        at.nested = at.sets > 0;
      }
      if (!at.nested) {  // no nested order: the stored order, shared with an exact entry of n
        const auto plain = placed.find({n, false});
        if (plain != placed.end()) {
          at = plain->second;
        } else {
          if (const int rc = append_sets(store, options, k, n, table, at.sets)) return rc;
          if (strata) {  // n == spp here: check the sets, then their stratum bounds follow them
            std::string why;
            if (!sets_are_nrooks(&table[at.offset], n, at.sets, why))
              return store_fail(
                  store, FPO_NOT_FOUND,
                  "strata: the " + sets_text(spp, 1, options.method) + " are not n-rooks in float32: " + why);
            append_stratum_bounds(n, table);
          }
        }
      }
      if (table.size() >= FPO_SAMPLE_MAX_WORDS)
        return store_fail(store, FPO_INVALID_ARGUMENT,
                          "the table would exceed 2^24 words; use fewer seeds or spp values");
      if (at.sets > FPO_SAMPLE_MAX_SETS)
        return store_fail(store, FPO_INVALID_ARGUMENT,
                          std::to_string(at.sets) + " sets exceed the table's 65536; use fewer seeds");
      it = placed.emplace(std::make_pair(n, want_nested), at).first;
    }
    sv.n = n / k;
    sv.k = k;
    sv.sets = it->second.sets;
    if (it->second.nested) sv.flags |= FPO_SAMPLE_FLAG_NESTED;
    if (k >= 2) sv.flags |= FPO_SAMPLE_FLAG_SUBSETS;
    sv.flags |= strata_flag;
    float* b = &table[FPO_SAMPLE_HEADER_WORDS + FPO_SAMPLE_ENTRY_WORDS * e];
    b[0] = static_cast<float>(spp);
    b[1] = static_cast<float>(sv.n);
    b[2] = static_cast<float>(sv.sets);
    b[3] = static_cast<float>(it->second.offset);
    b[4] = 1.0f / static_cast<float>(spp);
    b[5] = static_cast<float>(sv.flags);
  }
  table[0] = strata ? 2.0f : 1.0f;  // version 2 only where a version-1 reader would serve other samples
  table[1] = static_cast<float>(table.size());
  table[2] = static_cast<float>(spp_list.size());
  table[3] = FPO_SAMPLE_ENTRY_WORDS;
  if (fpo_sample_table_check(table.data(), table.size()) != 0)
    return store_fail(store, FPO_INTERNAL, "the sampler table fails its own check");
  return FPO_OK;
}

}  // namespace fpo::internal
