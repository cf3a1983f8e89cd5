// SPDX-License-Identifier: MIT
// The decoded-set cache: hits share one set and touch no SQLite, the bound
// holds, eviction is least recently used, and evicted sets stay valid.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "fpo/fpo.h"
#include "fpo/fpo.hpp"
#include "support/runtime_store_builder.h"
#include "support/test_helpers.h"

namespace {

using fpo_rt::SetRow;

class CacheTest : public testing::Test {
 protected:
  void SetUp() override {
    fpo_rt::StoreBuilder b(path());
    for (int64_t seed = 0; seed < 4; ++seed) b.add_set(SetRow{"fpo-global", 256, seed});
    b.add_set(SetRow{"fpo-global", 4096, 0});
  }
  std::string path() const { return dir_.file("c.fpo"); }

  fpo_store* open(size_t cache_bytes) {
    fpo_open_options o;
    fpo_open_options_init(&o);
    EXPECT_EQ(o.cache_bytes, FPO_DEFAULT_CACHE_BYTES);
    o.cache_bytes = cache_bytes;
    fpo_store* s = nullptr;
    EXPECT_EQ(fpo_store_open(path().c_str(), &o, &s), FPO_OK) << fpo_open_errmsg();
    return s;
  }
  static fpo_set* find(fpo_store* s, uint32_t n, uint32_t index) {
    fpo_set* set = nullptr;
    EXPECT_EQ(fpo_store_find(s, nullptr, n, index, &set), FPO_OK) << fpo_store_errmsg(s);
    return set;
  }
  static fpo_cache_stats stats(fpo_store* s) {
    fpo_cache_stats st{};
    EXPECT_EQ(fpo_store_cache_stats(s, &st), FPO_OK);
    return st;
  }

  fpo_test::TempDir dir_;
};

}  // namespace

TEST_F(CacheTest, RepeatedLookupSharesOneSet) {
  fpo_store* s = open(FPO_DEFAULT_CACHE_BYTES);
  fpo_set* a = find(s, 256, 1);
  fpo_set* b = find(s, 256, 1);
  EXPECT_EQ(a, b);  // the same decoded set, not a copy
  fpo_cache_stats st = stats(s);
  EXPECT_EQ(st.misses, 1u);
  EXPECT_EQ(st.hits, 1u);
  EXPECT_EQ(st.sets, 1u);
  EXPECT_GE(st.bytes, 256u * 24);
  EXPECT_EQ(st.limit, FPO_DEFAULT_CACHE_BYTES);
  // Another method argument is another key, even if it picks the same set.
  fpo_set* c = nullptr;
  ASSERT_EQ(fpo_store_find(s, "fpo-global", 256, 1, &c), FPO_OK);
  EXPECT_NE(c, a);
  EXPECT_EQ(std::memcmp(fpo_set_points(a), fpo_set_points(c), 512 * sizeof(double)), 0);
  EXPECT_EQ(stats(s).misses, 2u);
  // Failures are not cached and count as neither.
  fpo_set* none = nullptr;
  EXPECT_EQ(fpo_store_find(s, nullptr, 300, 0, &none), FPO_NOT_FOUND);
  EXPECT_EQ(fpo_store_find(s, nullptr, 300, 0, &none), FPO_NOT_FOUND);
  st = stats(s);
  EXPECT_EQ(st.misses, 2u);
  EXPECT_EQ(st.hits, 1u);
  fpo_set_release(a);
  fpo_set_release(b);
  fpo_set_release(c);
  fpo_store_close(s);  // drops the cache's references: ASan checks no leak
}

// A hit never reaches SQLite: with the file emptied under the open store,
// cached lookups still succeed, bit-identical, and uncached ones fail.
TEST_F(CacheTest, HitsDoNotTouchTheFile) {
  fpo_store* s = open(FPO_DEFAULT_CACHE_BYTES);
  fpo_set* first = find(s, 256, 2);
  const std::vector<double> copy(fpo_set_points(first), fpo_set_points(first) + 512);
  fpo_set_release(first);
  std::filesystem::resize_file(path(), 0);
  fpo_set* again = nullptr;
  ASSERT_EQ(fpo_store_find(s, nullptr, 256, 2, &again), FPO_OK);
  EXPECT_EQ(std::memcmp(fpo_set_points(again), copy.data(), copy.size() * sizeof(double)), 0);
  fpo_set_release(again);
  fpo_set* other = nullptr;
  EXPECT_NE(fpo_store_find(s, nullptr, 256, 3, &other), FPO_OK);
  EXPECT_EQ(other, nullptr);
  EXPECT_STRNE(fpo_store_errmsg(s), "");
  fpo_store_close(s);
}

TEST_F(CacheTest, EvictsLeastRecentlyUsedWithinTheBound) {
  fpo_store* s = open(FPO_DEFAULT_CACHE_BYTES);
  fpo_set_release(find(s, 256, 0));
  const size_t one = stats(s).bytes;  // every n = 256 set costs the same
  ASSERT_EQ(fpo_store_set_cache_limit(s, 2 * one + one / 2), FPO_OK);
  fpo_set_release(find(s, 256, 1));  // cache: 1 0
  fpo_set_release(find(s, 256, 0));  // hit:   0 1
  fpo_set_release(find(s, 256, 2));  // evicts 1: 2 0
  fpo_cache_stats st = stats(s);
  EXPECT_EQ(st.sets, 2u);
  EXPECT_LE(st.bytes, st.limit);
  EXPECT_EQ(st.evictions, 1u);
  const uint64_t misses = st.misses;
  fpo_set_release(find(s, 256, 0));  // still cached
  fpo_set_release(find(s, 256, 2));
  EXPECT_EQ(stats(s).misses, misses);
  fpo_set_release(find(s, 256, 1));  // was evicted
  EXPECT_EQ(stats(s).misses, misses + 1);
  fpo_store_close(s);
}

TEST_F(CacheTest, EvictedSetsStayValid) {
  fpo_store* s = open(FPO_DEFAULT_CACHE_BYTES);
  fpo_set* held = find(s, 256, 3);
  ASSERT_EQ(fpo_store_set_cache_limit(s, 0), FPO_OK);  // empties and disables
  fpo_cache_stats st = stats(s);
  EXPECT_EQ(st.sets, 0u);
  EXPECT_EQ(st.bytes, 0u);
  EXPECT_EQ(fpo_set_points(held)[511], fpo_rt::points_for(256, 3)[511]);
  fpo_set* again = find(s, 256, 3);
  EXPECT_NE(again, held);  // not cached any more: a fresh decode
  EXPECT_EQ(stats(s).sets, 0u);
  fpo_set_release(again);
  fpo_store_close(s);
  EXPECT_EQ(fpo_set_size(held), 256u);  // outlives the store, too
  fpo_set_release(held);
}

TEST_F(CacheTest, SetLargerThanTheBoundIsNotKept) {
  fpo_store* s = open(64 * 1024);  // an n = 4096 set needs about 112 KiB
  fpo_set* big = find(s, 4096, 0);
  EXPECT_EQ(fpo_set_size(big), 4096u);
  EXPECT_EQ(stats(s).sets, 0u);
  fpo_set* small = find(s, 256, 0);
  EXPECT_EQ(stats(s).sets, 1u);
  fpo_set_release(big);
  fpo_set_release(small);
  fpo_store_close(s);
}

TEST_F(CacheTest, RetainAndCppCopiesShare) {
  fpo::Store store = fpo::Store::open(path());
  fpo::PointSet a = store.find(256, 0);
  fpo::PointSet b = a;  // a reference, not a copy
  EXPECT_EQ(a.data(), b.data());
  fpo::PointSet c = store.find(256, 0);  // a cache hit: the same set
  EXPECT_EQ(c.data(), a.data());
  EXPECT_EQ(store.cache_stats().hits, 1u);
  store.set_cache_limit(0);
  a = fpo::PointSet();
  EXPECT_EQ(b.size(), 256u);
  EXPECT_EQ(fpo_set_retain(nullptr), nullptr);
  fpo_set* raw = fpo_set_retain(b.handle());
  fpo_set_release(raw);
  EXPECT_EQ(b.x(0), fpo_rt::points_for(256, 0)[0]);
}

TEST_F(CacheTest, NullArguments) {
  fpo_cache_stats st;
  EXPECT_EQ(fpo_store_cache_stats(nullptr, &st), FPO_INVALID_HANDLE);
  EXPECT_EQ(fpo_store_set_cache_limit(nullptr, 1), FPO_INVALID_HANDLE);
  fpo_store* s = open(1024);
  EXPECT_EQ(fpo_store_cache_stats(s, nullptr), FPO_INVALID_ARGUMENT);
  fpo_store_close(s);
  fpo_open_options_init(nullptr);  // a no-op
}
