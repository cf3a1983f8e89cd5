// SPDX-License-Identifier: MIT
// Sampler tables from a store: which stored sets serve each spp (the missing
// spp rule of fpo.h, with nested orders when stored), laid out as
// fpo/sample.h specifies. Uses the public
// lookups, so the sets are exactly those fpo_store_lookup() returns.
#include "sample_table.h"

#include <sqlite3.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <map>
#include <memory>
#include <string>
#include <tuple>
#include <utility>

#include "fpo/sample.h"
#include "sample_strata.h"
#include "sample_table_screen.h"
#include "set.h"
#include "shared/prefix_balance.h"
#include "store.h"

namespace {

using fpo::internal::ServedSets;
using fpo::internal::store_fail;

std::string sets_text(uint32_t spp, uint32_t k, const char* method) {
  std::string s = k < 2 ? "sets of " + std::to_string(spp) + " points"
                        : "sets of " + std::to_string(spp * k) + " points split into " + std::to_string(k);
  return s + " by method '" + method + "'";
}

// The `fpo generate` command that makes what a sampler asks for, for the
// error messages: what to generate is more use than what is missing.
std::string generate_hint(const char* method, uint64_t n, uint32_t k) {
  std::string cmd = "fpo generate --store STORE";
  const std::string m = method;
  if (m == "fpo-local" || m == "fpo-hybrid")
    cmd += " --variant " + m.substr(4);
  else if (m != "fpo-global")  // plain FPO is generate's default
    cmd += " --method " + m;
  cmd += " --n " + std::to_string(n) + " --seeds 0-7";
  if (k >= 2) cmd += " --subsets " + std::to_string(k);
  return "generate them: " + cmd;
}

// What the catalogue holds of one method for spp (split k ways).
struct Sizes {
  bool exact = false;          // sets of n = spp * k with a partition into k (k >= 2)
  bool exact_unsplit = false;  // k >= 2: sets of n = spp * k, none split into k
  uint32_t above = 0;          // the smallest larger n = m * k, m > spp, so split; 0: none
};

using Catalog = std::unique_ptr<fpo_catalog, void (*)(fpo_catalog*)>;

void stored_sizes(const fpo_catalog* cat, const char* method, uint32_t k, uint32_t spp, Sizes& out) {
  const uint64_t exact = uint64_t{spp} * k;
  out = Sizes{};
  for (size_t i = 0; i < fpo_catalog_size(cat); ++i) {
    const fpo_catalog_entry* e = fpo_catalog_entry_at(cat, i);
    if (std::strcmp(method, e->method) != 0 || e->seed_count == 0) continue;
    if (k >= 2 && e->subset_count == 1 && e->n == exact) out.exact_unsplit = true;
    if (e->subset_count != k || e->n % k != 0) continue;
    if (e->n == exact)
      out.exact = true;
    else if (e->n > exact && (out.above == 0 || e->n < out.above))
      out.above = e->n;
  }
}

// The stored size that serves spp (o.method set): n = spp * k if stored
// (with a partition into k when k >= 2); else by o.missing_spp the smallest
// n = m * k, m > spp, that is, whole (round-up: the entry serves m samples)
// or its first spp points (prefix, never with strata). out.spp is the
// samples the entry serves.
int choose_n(fpo_store* store, const fpo_catalog* cat, const fpo_sampler_options& o, uint32_t k, uint32_t spp,
             ServedSets& out) {
  Sizes sz;
  stored_sizes(cat, o.method, k, spp, sz);
  const bool strata = o.strata != FPO_STRATA_NONE;
  out.spp = spp;
  out.flags = 0;
  if (sz.exact) {
    out.n = spp * k;
    return FPO_OK;
  }
  if (o.missing_spp == FPO_MISSING_SPP_ROUND_UP && sz.above != 0) {
    out.n = sz.above;
    out.spp = sz.above / k;
    return FPO_OK;
  }
  if (o.missing_spp == FPO_MISSING_SPP_PREFIX && sz.above != 0 && !strata) {
    out.n = sz.above;
    out.flags = FPO_SAMPLE_FLAG_PREFIX;
    return FPO_OK;
  }
  std::string msg = (strata ? "strata: the store has no " : "the store has no ") + sets_text(spp, k, o.method);
  if (sz.exact_unsplit) msg += " (the sets exist, but none has a partition into " + std::to_string(k) + ")";
  if (sz.above == 0) {
    msg += o.missing_spp == FPO_MISSING_SPP_FAIL ? "" : " and none larger";
  } else {
    if (strata && o.missing_spp == FPO_MISSING_SPP_PREFIX) msg += " (a prefix of a larger n-rooks set is not n-rooks)";
    msg += "; the next larger is n = " + std::to_string(sz.above) + " (FPO_MISSING_SPP_ROUND_UP serves its sets whole)";
  }
  msg += "; " + generate_hint(o.method, uint64_t{spp} * k, k);
  return store_fail(store, sz.exact_unsplit ? FPO_PARTITION_NOT_FOUND : FPO_NOT_FOUND, msg);
}

// Appends every set (k = 1) or subset (k >= 2) of n points split k ways,
// one stored seed after another, up to o.seed_count seeds.
int append_sets(fpo_store* store, const fpo_sampler_options& o, uint32_t k, uint32_t n, std::vector<float>& table,
                uint32_t& out_sets) {
  uint32_t count = 0;
  if (const int rc = fpo_store_count(store, o.method, n, &count)) return rc;
  out_sets = 0;
  uint32_t used = 0;
  for (uint32_t si = 0; si < count && (o.seed_count == 0 || used < o.seed_count); ++si) {
    fpo_query q;
    fpo_query_init(&q, n);
    q.subset_count = k;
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

// The nested order fpo_store_lookup() chose for `set` (looked up nested:
// set.order_id) and its stored balance. `known` is false for a store before
// version 5 (no worst_prefix_balance) or a NULL there.
struct ChosenOrder {
  int64_t order_id = 0;
  bool known = false;
  double balance = 0;  // its worst_prefix_balance (prefix_balance.h)
};

int read_chosen_order(fpo_store* store, const fpo_set& set, ChosenOrder& out) {
  out = ChosenOrder{};
  out.order_id = set.order_id;
  if (store->schema_version < 5) return FPO_OK;
  return fpo::internal::with_db_locked(store, [&]() -> int {
    sqlite3_stmt* raw = nullptr;
    int rc = sqlite3_prepare_v2(store->db, "SELECT worst_prefix_balance FROM point_order WHERE order_id = ?1", -1, &raw,
                                nullptr);
    const std::unique_ptr<sqlite3_stmt, int (*)(sqlite3_stmt*)> stmt(raw, sqlite3_finalize);
    if (rc == SQLITE_OK) {
      sqlite3_bind_int64(raw, 1, set.order_id);
      rc = sqlite3_step(raw);
    }
    if (rc != SQLITE_ROW)
      return store_fail(store, fpo::internal::from_sqlite(rc == SQLITE_DONE ? SQLITE_INTERNAL : rc),
                        "nested order of set " + std::to_string(set.set_id) + ": SQLite: " + sqlite3_errmsg(store->db));
    const int type = sqlite3_column_type(raw, 0);
    if (type == SQLITE_NULL) return FPO_OK;
    out.balance = sqlite3_column_double(raw, 0);
    if ((type != SQLITE_FLOAT && type != SQLITE_INTEGER) || !(out.balance >= 0))
      return store_fail(store, FPO_CORRUPT,
                        "nested order " + std::to_string(out.order_id) + ": worst_prefix_balance is not a number >= 0");
    out.known = true;
    return FPO_OK;
  });
}

// "set 12 (n = 1024), its 'greedy' nested order 3"
std::string order_text(const fpo_set& set, uint32_t n, const ChosenOrder& order) {
  return "set " + std::to_string(set.set_id) + " (n = " + std::to_string(n) + "), its '" + set.order_method +
         "' nested order " + std::to_string(order.order_id);
}

std::string bound_text() {
  std::string bound = std::to_string(fpo::detail::kPrefixBalanceBound);
  bound.erase(bound.find_last_not_of('0') + 1);
  if (!bound.empty() && bound.back() == '.') bound.pop_back();
  return bound;
}

std::string balance_text(double balance) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f", balance);
  return text;
}

// Why a chosen order has no balance, and what fills it.
std::string unknown_balance(const fpo_store& store) {
  const std::string why = store.schema_version < 5
                              ? "a schema version " + std::to_string(store.schema_version) + " store"
                              : std::string("worst_prefix_balance is NULL");
  return " has no stored prefix balance (" + why + "); measure it with: fpo upgrade --store " + store.path +
         " (or use FPO_MISSING_SPP_ROUND_UP)";
}

// Under the prefix rule with k = 1: the sets of n that have a stored nested
// order, each in its best one (as fpo_store_lookup() with nested = 1 returns
// them, seed index 0, 1, ...), so that their first spp points are a
// well-spaced spp-set and not a random-like subset. out_sets = 0: none, or
// an order whose prefixes are less balanced than random points'
// (worst_prefix_balance above kPrefixBalanceBound), which `refused` then
// names; an order whose balance is unknown fails with what to run.
int append_nested_sets(fpo_store* store, const fpo_sampler_options& o, uint32_t n, std::vector<float>& table,
                       uint32_t& out_sets, std::string& refused) {
  out_sets = 0;
  refused.clear();
  const size_t start = table.size();
  for (uint32_t si = 0; o.seed_count == 0 || si < o.seed_count; ++si) {
    fpo_query q;
    fpo_query_init(&q, n);
    q.nested = 1;
    q.seed_index = si;
    q.method = o.method;
    fpo_set* set = nullptr;
    int rc = fpo_store_lookup(store, &q, &set);
    if (rc == FPO_ORDER_NOT_FOUND) break;  // past the last seed with an order (or none at all)
    if (rc != FPO_OK) return rc;
    ChosenOrder order;
    rc = read_chosen_order(store, *set, order);
    if (rc == FPO_OK && !order.known)
      rc = store_fail(store, FPO_NOT_FOUND, "prefix: " + order_text(*set, n, order) + unknown_balance(*store));
    if (rc == FPO_OK && order.balance > fpo::detail::kPrefixBalanceBound) {
      refused = order_text(*set, n, order) + " misses a half or quarter by " + balance_text(order.balance) +
                " standard deviations at some prefix (random points stay within " + bound_text() + ")";
    }
    if (rc == FPO_OK && refused.empty()) {
      const float* p = fpo_set_points_f32(set);
      table.insert(table.end(), p, p + 2 * size_t{n});
    }
    fpo_set_release(set);
    if (rc != FPO_OK) return rc;
    if (!refused.empty()) {
      table.resize(start);
      out_sets = 0;
      return FPO_OK;
    }
    ++out_sets;
  }
  return FPO_OK;
}

// Where an entry's points lie in the table.
struct Placed {
  uint32_t offset = 0, sets = 0;
  bool nested = false;        // in nested order (append_nested_sets)
  std::string refused_order;  // a prefix entry: the nested order refused for its balance, if any
};

// spp 1 with whole sets: one point, which every method makes alike (a store
// cannot hold n = 1: its schema asks n >= 2). Shifted per pixel and
// dimension (toroidally or keeping its one stratum, the whole square), the
// point is uniform; that is the best one sample per pixel and dimension can
// be without correlating pixels.
void append_one_point_set(bool strata, std::vector<float>& table) {
  table.push_back(0.5f);
  table.push_back(0.5f);
  if (strata) fpo::internal::append_stratum_bounds(1, table);
}

// Appends the sets that serve `sv` (n, flags chosen) at the table's end and
// says where; strata sets are checked to be n-rooks in float32 and followed
// by their stratum bounds.
int place_sets(fpo_store* store, const fpo_sampler_options& o, uint32_t k, const ServedSets& sv,
               std::vector<float>& table, Placed& at) {
  at = Placed{};
  at.offset = static_cast<uint32_t>(table.size());
  const bool strata = o.strata != FPO_STRATA_NONE;
  if (sv.n == 1) {
    append_one_point_set(strata, table);
    at.sets = 1;
    return FPO_OK;
  }
  if (k == 1 && (sv.flags & FPO_SAMPLE_FLAG_PREFIX) != 0) {
    if (const int rc = append_nested_sets(store, o, sv.n, table, at.sets, at.refused_order)) return rc;
    at.nested = at.sets > 0;
    if (at.nested) return FPO_OK;
  }
  if (const int rc = append_sets(store, o, k, sv.n, table, at.sets)) return rc;
  if (strata) {  // whole sets (n == spp): check them, then their stratum bounds follow them
    std::string why;
    if (!fpo::internal::sets_are_nrooks(&table[at.offset], sv.n, at.sets, why))
      return store_fail(store, FPO_NOT_FOUND,
                        "strata: the " + sets_text(sv.n, 1, o.method) + " are not n-rooks in float32: " + why);
    if ((sv.flags & FPO_SAMPLE_FLAG_STRATA_XOR) != 0 &&
        !fpo::internal::sets_are_nets(&table[at.offset], sv.n, at.sets, why))
      return store_fail(store, FPO_NOT_FOUND,
                        "strata: the " + sets_text(sv.n, 1, o.method) + " are not base-2 nets in float32: " + why);
    fpo::internal::append_stratum_bounds(sv.n, table);
  }
  return FPO_OK;
}

// A prefix entry in stored order: the first spp points of each of its sets
// (subsets of m points when k >= 2) must be balanced as random points are
// (prefix_balance.h, kPrefixBalanceBound), as a nested order must be to be
// served; FPO_NOT_FOUND naming the set and what to do otherwise.
int check_stored_order_prefixes(fpo_store* store, const std::vector<float>& table, const Placed& at, const char* method,
                                uint32_t k, uint32_t m, uint32_t spp) {
  for (uint32_t s = 0; s < at.sets; ++s) {
    const float* points = &table[at.offset + 2 * size_t{m} * s];
    const uint32_t* as_stored = nullptr;
    const fpo::detail::PrefixBalance balance = fpo::detail::prefix_balance(points, as_stored, spp);
    if (balance.worst() <= fpo::detail::kPrefixBalanceBound) continue;
    std::string msg = "prefix: the first " + std::to_string(balance.worst_m()) + " points of served " +
                      (k >= 2 ? "subset " : "set ") + std::to_string(s) + " of the " + sets_text(m, k, method) +
                      " (stored order) miss a half or quarter by " + balance_text(balance.worst()) +
                      " standard deviations (random points stay within " + bound_text() + ")";
    if (!at.refused_order.empty()) msg += "; " + at.refused_order;
    msg += "; serve spp " + std::to_string(spp) + " with FPO_MISSING_SPP_ROUND_UP, or " +
           generate_hint(method, uint64_t{spp} * k, k);
    return store_fail(store, FPO_NOT_FOUND, msg);
  }
  return FPO_OK;
}

// The defaults, in this one place (C, C++, Python and Mitsuba all leave the
// method unset): the method named, else without strata plain FPO (the best
// sets under the toroidal shift), with strata the n-rooks sets with the
// stratum-keeping shift at every spp. The base-2 net sets (fpo-net, served
// with the XOR shift when named) are lower on the render benchmark's
// light integrand but not in Mitsuba's Cornell box, where they tie overall
// and lose off the light's edges (docs/benchmarks.md), so they are an option.
// Screen keys default to the base-2 nets: the keys' XOR move keeps every
// pixel's points a net, which the measured keys were best with
// (docs/internals/screen-space.md).
const char* served_method(const fpo_sampler_options& o) {
  if (o.method != nullptr) return o.method;
  if (o.screen == FPO_SCREEN_KEYS) return "fpo-net";
  return o.strata == FPO_STRATA_NONE ? "fpo-global" : "fpo-nrooks";
}

// Whether strata entries of `method` take the XOR shift: the shift is the
// one that keeps the sets' structure, the digital shift for base-2 nets
// (fpo-net, n = 2^w), the stratum-keeping one for every other n-rooks set.
bool takes_xor_shift(const char* method) { return std::strcmp(method, "fpo-net") == 0; }

void write_entry(float* b, const ServedSets& sv, uint32_t offset) {
  b[0] = static_cast<float>(sv.spp);
  b[1] = static_cast<float>(sv.n);
  b[2] = static_cast<float>(sv.sets);
  b[3] = static_cast<float>(offset);
  b[4] = 1.0f / static_cast<float>(sv.spp);
  b[5] = static_cast<float>(sv.flags);
}

// What serves each requested spp (its method, n and flags) into `served`,
// and the requests whose records become the table's entries, one per served
// spp, ascending. Rounded up, several requests may share one entry; when one
// of them asks for that spp exactly, its sets serve the entry.
int choose_entries(fpo_store* store, const fpo_catalog* cat, const fpo_sampler_options& requested, uint32_t k,
                   const std::vector<uint32_t>& spp_list, std::vector<ServedSets>& served,
                   std::vector<size_t>& entries) {
  const bool strata = requested.strata != FPO_STRATA_NONE;
  served.assign(spp_list.size(), ServedSets{});
  std::map<uint32_t, size_t> entry_of;  // served spp -> index into served
  for (size_t e = 0; e < spp_list.size(); ++e) {
    ServedSets& sv = served[e];
    fpo_sampler_options o = requested;
    o.method = sv.method = served_method(requested);
    if (k == 1 && spp_list[e] == 1) {
      sv.spp = sv.n = 1;
    } else if (const int rc = choose_n(store, cat, o, k, spp_list[e], sv)) {
      return rc;
    }
    if (requested.screen == FPO_SCREEN_KEYS && (sv.flags & FPO_SAMPLE_FLAG_PREFIX) != 0)
      return store_fail(store, FPO_NOT_FOUND,
                        "screen keys serve whole sets: the store has no " + sets_text(spp_list[e], 1, sv.method) +
                            " (FPO_MISSING_SPP_ROUND_UP serves the next larger size's keys); " +
                            generate_hint(sv.method, spp_list[e], 1));
    if (strata && sv.n >= 2 && takes_xor_shift(sv.method)) sv.flags |= FPO_SAMPLE_FLAG_STRATA_XOR;
    const auto it = entry_of.emplace(sv.spp, e).first;
    if (spp_list[e] == sv.spp) it->second = e;
  }
  entries.clear();
  for (const auto& kv : entry_of) entries.push_back(kv.second);
  return FPO_OK;
}

// A screen entry: its key tile's candidate sets and the tile (never shared:
// the sets are the tile's own list).
int place_screen_entry(fpo_store* store, ServedSets& sv, std::vector<float>& table, size_t slot) {
  fpo::internal::ScreenPlaced at;
  if (const int rc = fpo::internal::place_screen_sets(store, sv.method, sv.n, table, at)) return rc;
  sv.k = 1;
  sv.sets = at.sets;
  sv.flags = at.flags;
  sv.tile = at.tile;
  write_entry(&table[FPO_SAMPLE_HEADER_WORDS + FPO_SAMPLE_ENTRY_WORDS * slot], sv, at.offset);
  return FPO_OK;
}

// Places the sets of every entry (shared where two entries serve the same
// stored sets in the same order) and writes the entries' words.
int place_entries(fpo_store* store, const fpo_sampler_options& requested, uint32_t k,
                  const std::vector<size_t>& entries, std::vector<ServedSets>& served, std::vector<float>& table) {
  const uint32_t strata_flag = requested.strata == FPO_STRATA_ALL     ? FPO_SAMPLE_FLAG_STRATA_ALL
                               : requested.strata == FPO_STRATA_PIXEL ? FPO_SAMPLE_FLAG_STRATA_PIXEL
                                                                      : 0u;
  // (method, stored n, prefix) -> where its sets lie: a prefix entry wants
  // the nested order, a whole one the stored order.
  using Key = std::tuple<std::string, uint32_t, bool>;
  std::map<Key, Placed> placed;
  for (size_t slot = 0; slot < entries.size(); ++slot) {
    ServedSets& sv = served[entries[slot]];
    if (requested.screen == FPO_SCREEN_KEYS) {
      if (const int rc = place_screen_entry(store, sv, table, slot)) return rc;
      continue;
    }
    fpo_sampler_options o = requested;
    o.method = sv.method;
    const bool prefix = (sv.flags & FPO_SAMPLE_FLAG_PREFIX) != 0;
    auto it = placed.find({sv.method, sv.n, prefix});
    if (it == placed.end()) {
      Placed at;
      if (const int rc = place_sets(store, o, k, sv, table, at)) return rc;
      if (!at.nested) {  // the stored order: shared by every entry that serves these sets
        const auto plain = placed.find({sv.method, sv.n, false});
        if (plain != placed.end()) {
          table.resize(at.offset);
          std::string refused = std::move(at.refused_order);
          at = plain->second;
          at.refused_order = std::move(refused);
        } else {
          placed.emplace(Key{sv.method, sv.n, false}, at);
        }
      }
      if (table.size() >= FPO_SAMPLE_MAX_WORDS)
        return store_fail(store, FPO_INVALID_ARGUMENT,
                          "the table would exceed 2^24 words; use fewer seeds or spp values");
      if (at.sets > FPO_SAMPLE_MAX_SETS)
        return store_fail(store, FPO_INVALID_ARGUMENT,
                          std::to_string(at.sets) + " sets exceed the table's 65536; use fewer seeds");
      it = placed.emplace(Key{sv.method, sv.n, prefix}, at).first;
    }
    if (prefix && !it->second.nested)
      if (const int rc = check_stored_order_prefixes(store, table, it->second, sv.method, k, sv.n / k, sv.spp))
        return rc;
    sv.n /= k;
    sv.k = k;
    sv.sets = it->second.sets;
    if (it->second.nested) sv.flags |= FPO_SAMPLE_FLAG_NESTED;
    if (k >= 2) sv.flags |= FPO_SAMPLE_FLAG_SUBSETS;
    sv.flags |= strata_flag;
    write_entry(&table[FPO_SAMPLE_HEADER_WORDS + FPO_SAMPLE_ENTRY_WORDS * slot], sv, it->second.offset);
  }
  return FPO_OK;
}
}  // namespace

namespace fpo::internal {

int check_sampler_options(fpo_store* store, const fpo_sampler_options* options) {
  if (options == nullptr) return invalid_argument(store, "sampler options are NULL");
  if (options->missing_spp != FPO_MISSING_SPP_PREFIX && options->missing_spp != FPO_MISSING_SPP_FAIL &&
      options->missing_spp != FPO_MISSING_SPP_ROUND_UP)
    return invalid_argument(store, "unknown missing_spp policy (FPO_MISSING_SPP_ROUND_UP, _PREFIX or _FAIL)");
  if (options->strata != FPO_STRATA_NONE && options->strata != FPO_STRATA_PIXEL && options->strata != FPO_STRATA_ALL)
    return invalid_argument(store, "unknown strata mode (FPO_STRATA_NONE, _PIXEL or _ALL)");
  if (options->screen != FPO_SCREEN_NONE && options->screen != FPO_SCREEN_KEYS)
    return invalid_argument(store, "unknown screen mode (FPO_SCREEN_NONE or _KEYS)");
  if (options->screen == FPO_SCREEN_KEYS && options->subset_count >= 2)
    return invalid_argument(store, "screen keys serve whole sets: k >= 2 subsets have no key tiles");
  if (options->screen == FPO_SCREEN_NONE && options->strata != FPO_STRATA_NONE && options->subset_count >= 2)
    return invalid_argument(store, "strata need whole n-rooks sets: k >= 2 subsets are not n-rooks");
  return FPO_OK;
}

int check_spp(fpo_store* store, uint32_t spp) {
  if (spp == 0 || spp > FPO_SAMPLER_MAX_SPP)
    return store_fail(store, FPO_INVALID_ARGUMENT,
                      "spp " + std::to_string(spp) + " is outside 1 .. " + std::to_string(FPO_SAMPLER_MAX_SPP));
  return FPO_OK;
}

int build_sample_table(fpo_store* store, const fpo_sampler_options& options, const std::vector<uint32_t>& spp_list,
                       std::vector<float>& table, std::vector<ServedSets>& served) {
  fpo_sampler_options requested = options;
  if (requested.screen == FPO_SCREEN_KEYS) requested.strata = FPO_STRATA_NONE;  // the keys' move replaces it
  const uint32_t k = requested.subset_count < 2 ? 1 : requested.subset_count;
  if (uint64_t{FPO_SAMPLER_MAX_SPP} * k >= FPO_SAMPLE_MAX_WORDS)
    return store_fail(store, FPO_INVALID_ARGUMENT, "k " + std::to_string(k) + " is too large");
  fpo_catalog* raw = nullptr;
  if (const int rc = fpo_store_catalog(store, &raw)) return rc;
  const Catalog cat(raw, fpo_catalog_destroy);
  std::vector<size_t> entries;
  if (const int rc = choose_entries(store, cat.get(), requested, k, spp_list, served, entries)) return rc;
  table.assign(FPO_SAMPLE_HEADER_WORDS + FPO_SAMPLE_ENTRY_WORDS * entries.size(), 0.0f);
  if (const int rc = place_entries(store, requested, k, entries, served, table)) return rc;
  for (size_t e = 0; e < served.size(); ++e) {  // the requests that share an entry get its record
    for (size_t slot : entries)
      if (served[slot].spp == served[e].spp) served[e] = served[slot];
  }
  bool xor_shift = false;
  for (size_t slot : entries) xor_shift |= (served[slot].flags & FPO_SAMPLE_FLAG_STRATA_XOR) != 0;
  // The oldest version that reads the table the same: a reader of an older
  // one would serve other samples (no strata, no XOR shift, no key tiles).
  table[0] = requested.screen == FPO_SCREEN_KEYS   ? 4.0f
             : xor_shift                           ? 3.0f
             : requested.strata != FPO_STRATA_NONE ? 2.0f
                                                   : 1.0f;
  table[1] = static_cast<float>(table.size());
  table[2] = static_cast<float>(entries.size());
  table[3] = FPO_SAMPLE_ENTRY_WORDS;
  if (fpo_sample_table_check(table.data(), table.size()) != 0)
    return store_fail(store, FPO_INTERNAL, "the sampler table fails its own check");
  return FPO_OK;
}

}  // namespace fpo::internal
