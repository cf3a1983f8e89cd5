// SPDX-License-Identifier: MIT
// Eight threads share one store for 10^5 mixed calls: every result must equal
// the single-threaded one. Run under ThreadSanitizer with -DFPO_SANITIZE=thread.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <string>
#include <thread>
#include <vector>

#include "fpo/fpo.h"
#include "support/runtime_store_builder.h"
#include "support/test_helpers.h"

namespace {

constexpr uint32_t kSizes[] = {64, 128, 256, 512, 1024};

// Seeds 0..3 of each size under two methods; partitions k = 2, 4 (greedy and
// refined) for most fpo-global sets.
void build_store(const std::string& path) {
  fpo_rt::StoreBuilder b(path);
  b.exec("BEGIN");
  for (uint32_t n : kSizes)
    for (int64_t seed = 0; seed < 4; ++seed) {
      const int64_t id = b.add_set(fpo_rt::SetRow{"fpo-global", n, seed, 0.9});
      b.add_set(fpo_rt::SetRow{"fpo-local", n, seed + 10, 0.8});
      if (seed == 3) continue;
      for (uint32_t k : {2u, 4u}) {
        const uint64_t salt = uint64_t{n} * 100 + static_cast<uint64_t>(seed) * 10 + k;
        b.add_partition(id, k, "greedy", 0.5, fpo_rt::permutation_for(n, salt));
        b.add_partition(id, k, "refined", 0.6, fpo_rt::permutation_for(n, salt + 1));
      }
    }
  b.exec("COMMIT");
}

// A fingerprint of bytes: 8 at a time (the tail bytewise), order-sensitive.
uint64_t fnv(const void* data, size_t bytes, uint64_t h = 1469598103934665603ULL) {
  const auto* p = static_cast<const unsigned char*>(data);
  size_t i = 0;
  for (; i + 8 <= bytes; i += 8) {
    uint64_t w;
    std::memcpy(&w, p + i, 8);
    h = (h ^ w) * 0x100000001b3ULL;
    h ^= h >> 29;
  }
  for (; i < bytes; ++i) h = (h ^ p[i]) * 1099511628211ULL;
  return h;
}

uint64_t next(uint64_t& s) {
  s = s * 6364136223846793005ULL + 1442695040888963407ULL;
  return s >> 33;
}

struct Op {
  int kind;  // 0-5 lookup, 6 count, 7 nearest, 8 catalogue
  fpo_query query;
};

std::vector<Op> make_ops(size_t count) {
  static const char* const methods[] = {nullptr, "fpo-global", "fpo-local", "missing"};
  static const char* const pmethods[] = {nullptr, nullptr, "greedy", "refined"};
  static const uint32_t ks[] = {1, 1, 2, 4, 3, 8};
  static const uint32_t odd_n[] = {100, 2000, 20, 64};
  std::vector<Op> ops(count);
  uint64_t s = 12345;
  for (Op& op : ops) {
    const uint64_t r = next(s);
    op.kind = static_cast<int>(r % 1000 < 985 ? r % 6 : 6 + r % 3);
    // About one call in twenty fails (missing n, seed index, method or k).
    const bool odd = next(s) % 16 == 0;
    fpo_query_init(&op.query, odd && next(s) % 3 == 0 ? odd_n[next(s) % 4] : kSizes[next(s) % 5]);
    op.query.subset_count = odd && next(s) % 3 == 0 ? ks[next(s) % 6] : ks[next(s) % 4];
    op.query.seed_index = static_cast<uint32_t>(next(s) % (odd ? 5 : 3));
    op.query.method = methods[odd ? next(s) % 4 : next(s) % 3];
    op.query.partition_method = pmethods[next(s) % 4];
    op.query.missing_n = next(s) % 3 == 0 ? FPO_MISSING_N_NEAREST_ABOVE : FPO_MISSING_N_FAIL;
  }
  return ops;
}

// A result's fingerprint: the code and everything the call returned. Keeps
// the last few sets alive, so evictions race with readers.
uint64_t run(fpo_store* store, const Op& op, std::deque<fpo_set*>& held) {
  if (op.kind == 6) {
    uint32_t c = 0;
    const int rc = fpo_store_count(store, op.query.method, op.query.n, &c);
    return fnv(&c, sizeof c, static_cast<uint64_t>(rc));
  }
  if (op.kind == 7) {
    uint32_t nb[2] = {0, 0};
    const int rc = fpo_store_nearest(store, op.query.method, op.query.n, &nb[0], &nb[1]);
    return fnv(nb, sizeof nb, static_cast<uint64_t>(rc));
  }
  if (op.kind == 8) {
    fpo_catalog* cat = nullptr;
    const int rc = fpo_store_catalog(store, &cat);
    uint64_t h = static_cast<uint64_t>(rc);
    for (size_t i = 0; i < fpo_catalog_size(cat); ++i) {
      const fpo_catalog_entry* e = fpo_catalog_entry_at(cat, i);
      h = fnv(e->method, std::strlen(e->method), h);
      const uint32_t v[3] = {e->n, e->subset_count, e->seed_count};
      h = fnv(v, sizeof v, h);
    }
    fpo_catalog_destroy(cat);
    return h;
  }
  fpo_set* set = nullptr;
  const int rc = fpo_store_lookup(store, &op.query, &set);
  uint64_t h = static_cast<uint64_t>(rc) * 0x9e3779b97f4a7c15ULL;
  if (set != nullptr) {
    h = fnv(fpo_set_points(set), 2 * fpo_set_size(set) * sizeof(double), h);
    h = fnv(fpo_set_points_f32(set), 2 * fpo_set_size(set) * sizeof(float), h);
    const uint64_t meta[3] = {fpo_set_stored_seed(set), fpo_set_subset_count(set),
                              static_cast<uint64_t>(fpo_set_id(set))};
    h = fnv(meta, sizeof meta, h);
    held.push_back(set);
    if (held.size() > 4) {
      fpo_set_release(held.front());
      held.pop_front();
    }
  } else if (rc == FPO_OK) {
    h = 0;  // never: success without a set
  }
  return h;
}

fpo_store* open(const std::string& path, size_t cache_bytes) {
  fpo_open_options o;
  fpo_open_options_init(&o);
  o.cache_bytes = cache_bytes;
  fpo_store* s = nullptr;
  EXPECT_EQ(fpo_store_open(path.c_str(), &o, &s), FPO_OK) << fpo_open_errmsg();
  return s;
}

}  // namespace

TEST(Threads, EightThreadsMatchOneThread) {
  fpo_test::TempDir dir;
  const std::string path = dir.file("threads.fpo");
  build_store(path);
  // FPO_THREAD_OPS overrides the count, e.g. for a quicker sanitizer run.
  const char* env = std::getenv("FPO_THREAD_OPS");
  const size_t count = env ? std::strtoul(env, nullptr, 10) : 100000;
  const std::vector<Op> ops = make_ops(count);

  // The reference: one thread, a cache large enough to keep everything.
  std::vector<uint64_t> expected(ops.size());
  const auto t0 = std::chrono::steady_clock::now();
  {
    fpo_store* s = open(path, 64 << 20);
    std::deque<fpo_set*> held;
    for (size_t i = 0; i < ops.size(); ++i) expected[i] = run(s, ops[i], held);
    for (fpo_set* set : held) fpo_set_release(set);
    fpo_store_close(s);
  }

  const auto t1 = std::chrono::steady_clock::now();
  // Eight threads on one store whose cache holds part of the working set,
  // so hits, misses and evictions interleave.
  fpo_store* shared = open(path, 3 << 20);
  std::vector<uint64_t> got(ops.size());
  std::vector<std::thread> threads;
  for (size_t t = 0; t < 8; ++t)
    threads.emplace_back([&, t] {
      std::deque<fpo_set*> held;
      for (size_t i = t; i < ops.size(); i += 8) {
        got[i] = run(shared, ops[i], held);
        if (i % 97 == 0) (void)fpo_store_errmsg(shared);  // readable while others fail
      }
      for (fpo_set* set : held) fpo_set_release(set);
    });
  for (auto& th : threads) th.join();

  const auto t2 = std::chrono::steady_clock::now();
  std::printf("%zu calls: one thread %.0f ms, eight threads %.0f ms\n", ops.size(),
              std::chrono::duration<double, std::milli>(t1 - t0).count(),
              std::chrono::duration<double, std::milli>(t2 - t1).count());
  size_t mismatches = 0;
  for (size_t i = 0; i < ops.size(); ++i)
    if (got[i] != expected[i] && ++mismatches <= 5)
      ADD_FAILURE() << "op " << i << " (kind " << ops[i].kind << ", n " << ops[i].query.n << ", k "
                    << ops[i].query.subset_count << ") differs";
  EXPECT_EQ(mismatches, 0u);
  fpo_cache_stats st{};
  ASSERT_EQ(fpo_store_cache_stats(shared, &st), FPO_OK);
  EXPECT_LE(st.bytes, st.limit);
  EXPECT_GT(st.hits, 0u);
  EXPECT_GT(st.evictions, 0u);
  std::printf("shared cache: %llu hits, %llu misses, %llu evictions\n", static_cast<unsigned long long>(st.hits),
              static_cast<unsigned long long>(st.misses), static_cast<unsigned long long>(st.evictions));
  fpo_store_close(shared);
}
