// SPDX-License-Identifier: MIT
// The damaged-store corpus (support/damaged_corpus.h) through the C API: open,
// schema version, catalogue, count, nearest, a lookup of every listed entry
// (plain, partitions, nested orders, the next larger n), tiles, a sampler per
// listed entry and its table. The rule for every call: a clear error code of
// the library's own with a message, or correct data (points in [0,1), sizes
// and names as listed); never a crash, a hang, an exception or wrong data with
// FPO_OK. FPO_CORPUS_CASES sets the number of cases (default 3000; the
// sanitizer build runs fewer), FPO_CORPUS_SEED the seed (default 1).
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include "fpo/fpo.h"
#include "fpo/sample.h"
#include "support/damaged_corpus.h"
#include "support/test_helpers.h"

namespace {

// What went wrong on one case; empty when the case kept the rule.
struct Verdict {
  std::vector<std::string> broken;
  void fail(const std::string& why) {
    if (broken.size() < 4) broken.push_back(why);
  }
};

bool own_code(int rc) { return rc >= FPO_NOT_FOUND && rc <= FPO_BUSY; }

// A failed call must give one of the library's codes and a message.
void check_failure(Verdict& v, const char* call, int rc, const char* message) {
  if (!own_code(rc)) v.fail(std::string(call) + " returned " + std::to_string(rc));
  if (message == nullptr || *message == '\0') v.fail(std::string(call) + " failed without a message");
  if (message != nullptr && std::strchr(message, '\n') != nullptr) v.fail(std::string(call) + ": a multi-line message");
}

bool in_unit(double x) { return x >= 0.0 && x < 1.0; }

// A set returned with FPO_OK: its points, sizes, names and subsets as asked.
void check_set(Verdict& v, const fpo_set* set, const fpo_catalog_entry& e, bool nested, const std::string& what) {
  const size_t n = fpo_set_size(set);
  if (n != e.n) v.fail(what + ": size " + std::to_string(n) + ", listed " + std::to_string(e.n));
  const double* p = fpo_set_points(set);
  const float* f = fpo_set_points_f32(set);
  for (size_t i = 0; i < 2 * n; ++i)
    if (!in_unit(p[i]) || !in_unit(f[i])) {
      v.fail(what + ": coordinate " + std::to_string(p[i]) + " outside [0,1)");
      break;
    }
  if (std::strcmp(fpo_set_method(set), e.method) != 0)
    v.fail(what + ": method '" + fpo_set_method(set) + "', listed '" + e.method + "'");
  const uint32_t k = fpo_set_subset_count(set);
  if (k != e.subset_count) v.fail(what + ": k " + std::to_string(k));
  if (k > 1) {
    const std::string pm = fpo_set_partition_method(set);
    if (pm.empty() ||
        std::string("," + std::string(e.partition_methods) + ",").find("," + pm + ",") == std::string::npos)
      v.fail(what + ": partition method '" + pm + "' not among '" + e.partition_methods + "'");
    const uint32_t* perm = fpo_set_permutation(set);
    std::vector<char> seen(n, 0);
    for (size_t i = 0; perm != nullptr && i < n; ++i)
      if (perm[i] >= n || seen[perm[i]]++) {
        v.fail(what + ": the permutation is not one");
        break;
      }
  }
  if (nested && *fpo_set_order_method(set) == '\0') v.fail(what + ": nested without an order method");
  fpo_tile* tile = nullptr;
  if (fpo_tile_create(set, 4, &tile) == FPO_OK) {
    size_t total = 0;
    for (uint32_t y = 0; y < 4; ++y)
      for (uint32_t x = 0; x < 4; ++x) {
        const double* pts = nullptr;
        size_t count = 0;
        fpo_tile_pixel(tile, x, y, &pts, nullptr, &count);
        total += count;
      }
    if (total != n) v.fail(what + ": a tile of " + std::to_string(total) + " points");
  }
  fpo_tile_destroy(tile);
}

// Looks up seed indices of a listed entry (and, for k = 1, its nested
// orders and the next larger n).
void check_lookups(Verdict& v, fpo_store* s, const fpo_catalog_entry& e) {
  for (uint32_t index = 0; index < e.seed_count && index < 3; ++index)
    for (int nested = 0; nested <= (e.subset_count == 1 ? 1 : 0); ++nested) {
      fpo_query q;
      fpo_query_init(&q, e.n);
      q.subset_count = e.subset_count;
      q.method = e.method;
      q.seed_index = index;
      q.nested = nested;
      fpo_set* set = nullptr;
      const int rc = fpo_store_lookup(s, &q, &set);
      const std::string what = std::string("lookup ") + e.method + " n=" + std::to_string(e.n) +
                               " k=" + std::to_string(e.subset_count) + " index " + std::to_string(index) +
                               (nested ? " nested" : "");
      if ((rc == FPO_OK) != (set != nullptr)) v.fail(what + ": the set pointer does not match the code");
      if (rc == FPO_OK && set != nullptr)
        check_set(v, set, e, nested != 0, what);
      else if (!nested && (rc == FPO_NOT_FOUND || (rc == FPO_PARTITION_NOT_FOUND && e.subset_count == 1)))
        v.fail(what + ": " + fpo_errstr(rc) + " for a listed seed (" + fpo_store_errmsg(s) + ")");
      else if (rc != FPO_OK)
        check_failure(v, what.c_str(), rc, fpo_store_errmsg(s));
      fpo_set_release(set);
    }
  if (e.subset_count != 1) return;
  fpo_query q;
  fpo_query_init(&q, e.n - 1);
  q.method = e.method;
  q.missing_n = FPO_MISSING_N_NEAREST_ABOVE;
  fpo_set* set = nullptr;
  const int rc = fpo_store_lookup(s, &q, &set);
  if (rc == FPO_OK && fpo_set_size(set) < e.n) v.fail("nearest-above lookup served fewer than n - 1 points");
  if (rc != FPO_OK) check_failure(v, "nearest-above lookup", rc, fpo_store_errmsg(s));
  fpo_set_release(set);
}

// A sampler of a listed entry: every sample in [0,1), its table valid.
void check_sampler(Verdict& v, fpo_store* s, const fpo_catalog_entry& e) {
  fpo_sampler_options o;
  fpo_sampler_options_init(&o, e.n / e.subset_count);
  o.subset_count = e.subset_count;
  o.method = e.method;
  o.strata = FPO_STRATA_NONE;
  o.missing_spp = FPO_MISSING_SPP_PREFIX;
  fpo_sampler* sampler = nullptr;
  const int rc = fpo_sampler_create(s, &o, &sampler);
  const std::string what =
      std::string("sampler ") + e.method + " spp=" + std::to_string(o.spp) + " k=" + std::to_string(e.subset_count);
  if (rc != FPO_OK) {
    check_failure(v, what.c_str(), rc, fpo_store_errmsg(s));
    if (sampler != nullptr) v.fail(what + ": a handle with an error");
    return;
  }
  fpo_sampler_info info{};
  fpo_sampler_get_info(sampler, &info);
  const float* table = nullptr;
  size_t words = 0;
  fpo_sampler_table(sampler, &table, &words);
  if (fpo_sample_table_check(table, words) != 0) v.fail(what + ": its table fails fpo_sample_table_check");
  if (info.spp != o.spp) v.fail(what + ": serves spp " + std::to_string(info.spp));
  for (uint32_t px = 0; px < 3; ++px)
    for (uint32_t i = 0; i < info.spp && i < 64; ++i) {
      float xy[2] = {-1.0f, -1.0f}, x = -1.0f;
      if (fpo_sampler_sample_2d(sampler, px, 1, i, px, xy) != FPO_OK ||
          fpo_sampler_sample_1d(sampler, px, 1, i, px, &x) != FPO_OK || !in_unit(xy[0]) || !in_unit(xy[1]) ||
          !in_unit(x)) {
        v.fail(what + ": a bad sample");
        px = 3;
        break;
      }
    }
  fpo_sampler_destroy(sampler);
}

void check_counts(Verdict& v, fpo_store* s, const fpo_catalog* cat) {
  for (size_t i = 0; i < fpo_catalog_size(cat); ++i) {
    const fpo_catalog_entry* e = fpo_catalog_entry_at(cat, i);
    if (e->subset_count != 1) continue;
    uint32_t count = 0;
    const int rc = fpo_store_count(s, e->method, e->n, &count);
    if (rc == FPO_OK && count != e->seed_count)
      v.fail(std::string("count of ") + e->method + " n=" + std::to_string(e->n) + " is " + std::to_string(count) +
             ", listed " + std::to_string(e->seed_count));
    if (rc != FPO_OK) check_failure(v, "count", rc, fpo_store_errmsg(s));
  }
  for (uint32_t n : {2u, 64u, 100u, 5000u}) {
    uint32_t below = 9, above = 9;
    const int rc = fpo_store_nearest(s, nullptr, n, &below, &above);
    if (rc == FPO_OK && ((below != 0 && below >= n) || (above != 0 && above <= n)))
      v.fail("nearest of " + std::to_string(n) + ": " + std::to_string(below) + ", " + std::to_string(above));
    if (rc != FPO_OK) check_failure(v, "nearest", rc, fpo_store_errmsg(s));
  }
}

// Every call on an open store.
void check_open_store(Verdict& v, fpo_store* s) {
  int version = 0;
  if (fpo_store_schema_version(s, &version) != FPO_OK || version < 1 || version > FPO_STORE_SCHEMA_VERSION)
    v.fail("schema version " + std::to_string(version));
  fpo_catalog* cat = nullptr;
  const int rc = fpo_store_catalog(s, &cat);
  if (rc != FPO_OK) {
    check_failure(v, "catalogue", rc, fpo_store_errmsg(s));
    if (cat != nullptr) v.fail("a catalogue with an error");
  }
  for (size_t i = 0; i < fpo_catalog_size(cat) && i < 24; ++i) {
    const fpo_catalog_entry* e = fpo_catalog_entry_at(cat, i);
    if (e->subset_count == 0 || e->n < 2 || e->n % e->subset_count != 0)
      v.fail("catalogue entry n=" + std::to_string(e->n) + " k=" + std::to_string(e->subset_count));
    if (e->subset_count == 0 || e->n % e->subset_count != 0 || e->seed_count == 0) continue;
    check_lookups(v, s, *e);
    if (e->n / e->subset_count <= 1024) check_sampler(v, s, *e);
  }
  check_counts(v, s, cat);
  fpo_catalog_destroy(cat);
}

// Opens the store and runs every check; `immutable`: a second time with
// FPO_OPEN_IMMUTABLE and no cache.
Verdict check_case(const std::string& path, bool immutable) {
  Verdict v;
  for (int flags : {FPO_OPEN_DEFAULT, FPO_OPEN_IMMUTABLE}) {
    if (flags == FPO_OPEN_IMMUTABLE && !immutable) break;
    fpo_open_options o;
    fpo_open_options_init(&o);
    o.flags = flags;
    o.cache_bytes = flags == FPO_OPEN_DEFAULT ? FPO_DEFAULT_CACHE_BYTES : 0;
    fpo_store* s = nullptr;
    const int rc = fpo_store_open(path.c_str(), &o, &s);
    if (rc != FPO_OK) {
      check_failure(v, "open", rc, fpo_open_errmsg());
      if (s != nullptr) v.fail("open failed but gave a handle");
      continue;
    }
    check_open_store(v, s);
    fpo_store_close(s);
  }
  return v;
}

uint32_t env_number(const char* name, uint32_t fallback) {
  const char* text = std::getenv(name);
  return text != nullptr && *text != '\0' ? static_cast<uint32_t>(std::strtoul(text, nullptr, 10)) : fallback;
}

TEST(DamagedCorpus, EveryCaseGivesAnErrorOrCorrectData) {
  const uint32_t cases = env_number("FPO_CORPUS_CASES", 3000);
  const uint32_t seed = env_number("FPO_CORPUS_SEED", 1);
  fpo_test::TempDir dir;
  const std::string base = dir.file("base.fpo");
  fpo_corpus::write_base_store(base);
  const Verdict sound = check_case(base, true);
  ASSERT_TRUE(sound.broken.empty()) << "the base store: " << sound.broken[0];

  std::map<std::string, int> outcomes;  // the first open's code, for the summary
  int failed = 0;
  const auto start = std::chrono::steady_clock::now();
  for (uint32_t i = 0; i < cases; ++i) {
    const std::string path = dir.file("case.fpo");
    const std::string what = fpo_corpus::write_case(base, seed, i, path);
    const auto case_start = std::chrono::steady_clock::now();
    const Verdict v = check_case(path, i % 4 == 0);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - case_start).count();
    if (seconds > 10.0) ADD_FAILURE() << what << ": took " << seconds << " s";
    if (!v.broken.empty() && ++failed <= 40) ADD_FAILURE() << what << "\n  " << v.broken[0];
    fpo_store* s = nullptr;
    const int rc = fpo_store_open(path.c_str(), nullptr, &s);
    fpo_store_close(s);
    ++outcomes[fpo_errstr(rc)];
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::string summary;
  for (const auto& [code, count] : outcomes) summary += " " + code + ": " + std::to_string(count) + ";";
  std::printf("%u cases (seed %u) in %.1f s; opens:%s\n", cases, seed, seconds, summary.c_str());
  EXPECT_EQ(failed, 0) << "of " << cases << " cases";
}

}  // namespace
