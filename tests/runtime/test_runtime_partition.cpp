// SPDX-License-Identifier: MIT
// Partitions through the runtime: subset order, the best partition, the
// distinct not-found code, permutation checks, and version 1 stores.
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "fpo/fpo.h"
#include "fpo/fpo.hpp"
#include "support/runtime_store_builder.h"
#include "support/test_helpers.h"

namespace {

using fpo_rt::permutation_for;
using fpo_rt::points_for;
using fpo_rt::SetRow;
using fpo_rt::StoreBuilder;

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

fpo_set* lookup(fpo_store* store, uint32_t n, uint32_t k, uint32_t seed_index = 0,
                const char* partition_method = nullptr, int* rc = nullptr) {
  fpo_query q;
  fpo_query_init(&q, n);
  q.subset_count = k;
  q.seed_index = seed_index;
  q.partition_method = partition_method;
  fpo_set* set = nullptr;
  const int code = fpo_store_lookup(store, &q, &set);
  if (rc != nullptr) *rc = code;
  return set;
}

class PartitionTest : public testing::Test {
 protected:
  // Seeds 0..2 of n = 64; seed 0 split into k = 4 (greedy 0.5, refined 0.7)
  // and k = 2 (greedy); seed 1 into k = 2; seed 2 has none.
  void SetUp() override {
    StoreBuilder b(path());
    for (int64_t seed = 0; seed < 3; ++seed) ids_.push_back(b.add_set(SetRow{"fpo-global", 64, seed}));
    b.add_partition(ids_[0], 4, "greedy", 0.5, permutation_for(64, 1));
    b.add_partition(ids_[0], 4, "refined", 0.7, permutation_for(64, 2));
    b.add_partition(ids_[0], 2, "greedy", 0.6, permutation_for(64, 3));
    b.add_partition(ids_[1], 2, "greedy", 0.6, permutation_for(64, 4));
  }
  void TearDown() override { fpo_store_close(store_); }

  std::string path() const { return dir_.file("p.fpo"); }
  fpo_store* store() {
    if (store_ == nullptr) {
      EXPECT_EQ(fpo_store_open(path().c_str(), nullptr, &store_), FPO_OK) << fpo_open_errmsg();
    }
    return store_;
  }

  fpo_test::TempDir dir_;
  std::vector<int64_t> ids_;
  fpo_store* store_ = nullptr;
};

}  // namespace

TEST_F(PartitionTest, PointsComeInSubsetOrder) {
  int rc = 0;
  fpo_set* set = lookup(store(), 64, 4, 0, "greedy", &rc);
  ASSERT_EQ(rc, FPO_OK) << fpo_store_errmsg(store());
  const std::vector<double> stored = points_for(64, 0);
  const std::vector<uint32_t> perm = permutation_for(64, 1);
  ASSERT_EQ(fpo_set_size(set), 64u);
  const double* p = fpo_set_points(set);
  const float* f = fpo_set_points_f32(set);
  for (size_t i = 0; i < 64; ++i) {
    ASSERT_EQ(p[2 * i], stored[2 * perm[i]]) << i;
    ASSERT_EQ(p[2 * i + 1], stored[2 * perm[i] + 1]) << i;
    ASSERT_EQ(f[2 * i], static_cast<float>(stored[2 * perm[i]])) << i;
  }
  EXPECT_EQ(std::memcmp(fpo_set_permutation(set), perm.data(), 64 * sizeof(uint32_t)), 0);
  EXPECT_EQ(fpo_set_subset_count(set), 4u);
  EXPECT_EQ(fpo_set_subset_size(set), 16u);
  EXPECT_STREQ(fpo_set_partition_method(set), "greedy");
  EXPECT_EQ(fpo_set_id(set), ids_[0]);
  for (uint32_t j = 0; j < 4; ++j) {
    size_t first = 99, count = 99;
    ASSERT_EQ(fpo_set_subset(set, j, &first, &count), FPO_OK);
    EXPECT_EQ(first, 16u * j);
    EXPECT_EQ(count, 16u);
  }
  size_t first = 99, count = 99;
  EXPECT_EQ(fpo_set_subset(set, 4, &first, &count), FPO_INVALID_ARGUMENT);
  EXPECT_EQ(count, 0u);
  fpo_set_release(set);

  // The plain set: stored order, one subset, no permutation.
  set = lookup(store(), 64, 1);
  EXPECT_EQ(std::memcmp(fpo_set_points(set), stored.data(), stored.size() * sizeof(double)), 0);
  EXPECT_EQ(fpo_set_subset_count(set), 1u);
  EXPECT_EQ(fpo_set_subset_size(set), 64u);
  EXPECT_EQ(fpo_set_permutation(set), nullptr);
  EXPECT_STREQ(fpo_set_partition_method(set), "");
  fpo_set_release(set);
  // k = 0 means the plain set too.
  set = lookup(store(), 64, 0);
  EXPECT_EQ(fpo_set_subset_count(set), 1u);
  fpo_set_release(set);
}

TEST_F(PartitionTest, DefaultIsTheBestWorstSubset) {
  fpo_set* set = lookup(store(), 64, 4);
  ASSERT_NE(set, nullptr);
  EXPECT_STREQ(fpo_set_partition_method(set), "refined");  // 0.7 beats 0.5
  EXPECT_EQ(fpo_set_permutation(set)[0], permutation_for(64, 2)[0]);
  fpo_set_release(set);

  // A greedy partition with the better worst subset wins by the same rule.
  {
    StoreBuilder b(dir_.file("q.fpo"));
    const int64_t id = b.add_set(SetRow{"fpo-global", 64, 0});
    b.add_partition(id, 4, "refined", 0.7, permutation_for(64, 2));
    b.add_partition(id, 4, "greedy", 0.8, permutation_for(64, 1));
  }
  fpo::Store other = fpo::Store::open(dir_.file("q.fpo"));
  EXPECT_EQ(other.lookup(fpo::Query(64).subset_count(4)).partition_method(), "greedy");
  EXPECT_EQ(other.lookup(fpo::Query(64).subset_count(4).partition_method("refined")).partition_method(), "refined");
}

TEST_F(PartitionTest, SameSeedIndexIsTheSameSetForEveryK) {
  for (uint32_t index : {0u, 1u}) {
    fpo_set* plain = lookup(store(), 64, 1, index);
    fpo_set* split = lookup(store(), 64, 2, index);
    ASSERT_NE(split, nullptr) << fpo_store_errmsg(store());
    EXPECT_EQ(fpo_set_id(plain), fpo_set_id(split));
    EXPECT_EQ(fpo_set_stored_seed(plain), fpo_set_stored_seed(split));
    // Same points, permuted.
    const uint32_t* perm = fpo_set_permutation(split);
    for (size_t i = 0; i < 64; ++i) ASSERT_EQ(fpo_set_points(split)[2 * i], fpo_set_points(plain)[2 * perm[i]]);
    fpo_set_release(plain);
    fpo_set_release(split);
  }
}

TEST_F(PartitionTest, MissingKHasItsOwnCode) {
  int rc = 0;
  EXPECT_EQ(lookup(store(), 64, 8, 0, nullptr, &rc), nullptr);
  EXPECT_EQ(rc, FPO_PARTITION_NOT_FOUND);
  const std::string msg = fpo_store_errmsg(store());
  EXPECT_TRUE(contains(msg, "no partition into k = 8 subsets")) << msg;
  EXPECT_TRUE(contains(msg, "k = 2 (greedy), k = 4 (greedy, refined)")) << msg;

  lookup(store(), 64, 2, 2, nullptr, &rc);  // seed 2 has no partitions
  EXPECT_EQ(rc, FPO_PARTITION_NOT_FOUND);
  EXPECT_TRUE(contains(fpo_store_errmsg(store()), "it has no partitions")) << fpo_store_errmsg(store());

  lookup(store(), 64, 2, 0, "refined", &rc);  // k = 2 exists, not refined
  EXPECT_EQ(rc, FPO_PARTITION_NOT_FOUND);
  EXPECT_TRUE(contains(fpo_store_errmsg(store()), "by 'refined'"));

  lookup(store(), 64, 3, 0, nullptr, &rc);
  EXPECT_EQ(rc, FPO_PARTITION_NOT_FOUND);
  EXPECT_TRUE(contains(fpo_store_errmsg(store()), "3 does not divide n = 64"));

  // A missing n stays FPO_NOT_FOUND whatever k, as does a missing seed index.
  lookup(store(), 100, 4, 0, nullptr, &rc);
  EXPECT_EQ(rc, FPO_NOT_FOUND);
  lookup(store(), 64, 4, 3, nullptr, &rc);
  EXPECT_EQ(rc, FPO_NOT_FOUND);
  EXPECT_NE(FPO_PARTITION_NOT_FOUND, FPO_NOT_FOUND);
  EXPECT_STREQ(fpo_errstr(FPO_PARTITION_NOT_FOUND), "partition not found");
}

TEST_F(PartitionTest, CatalogueListsEveryK) {
  fpo::Store s = fpo::Store::open(path());
  const std::vector<fpo::CatalogEntry> cat = s.catalog();
  ASSERT_EQ(cat.size(), 3u);
  EXPECT_EQ(cat[0].subset_count, 1u);
  EXPECT_EQ(cat[0].seed_count, 3u);
  EXPECT_EQ(cat[0].partition_methods, "");
  EXPECT_EQ(cat[1].subset_count, 2u);
  EXPECT_EQ(cat[1].seed_count, 2u);
  EXPECT_EQ(cat[1].partition_methods, "greedy");
  EXPECT_EQ(cat[2].subset_count, 4u);
  EXPECT_EQ(cat[2].seed_count, 1u);
  EXPECT_EQ(cat[2].partition_methods, "greedy,refined");
  for (const auto& e : cat) {
    EXPECT_EQ(e.method, "fpo-global");
    EXPECT_EQ(e.n, 64u);
  }
}

TEST_F(PartitionTest, BrokenPermutationsAreCorrupt) {
  std::vector<uint32_t> dup = permutation_for(64, 5);
  dup[10] = dup[11];
  std::vector<uint32_t> big = permutation_for(64, 6);
  big[3] = 64;
  {
    StoreBuilder b(dir_.file("bad.fpo"));
    for (int64_t seed = 0; seed < 5; ++seed) {
      const int64_t id = b.add_set(SetRow{"fpo-global", 64, seed});
      const std::vector<uint32_t> good = permutation_for(64, 7);
      switch (seed) {
        case 0:
          b.add_partition(id, 2, "greedy", 0.6, good, fpo_rt::encode(good).substr(4));
          break;
        case 1:
          b.add_partition(id, 2, "greedy", 0.6, dup);
          break;
        case 2:
          b.add_partition(id, 2, "greedy", 0.6, big);
          break;
        case 3:
          b.exec(
              "INSERT INTO point_partition (set_id, k, method, params, generator_version,"
              " seconds, created_at, subset_delta_min_min, subset_delta_min_mean,"
              " subset_delta_avg_min, subset_delta_avg_mean, permutation) VALUES (" +
              std::to_string(id) + ", 2, 'greedy', '{}', 't', 0, 'x', 1, 1, 1, 1, 'text')");
          break;
        default:
          b.add_partition(id, 2, "greedy", 0.6, good);
          break;
      }
    }
  }
  fpo_store* s = nullptr;
  ASSERT_EQ(fpo_store_open(dir_.file("bad.fpo").c_str(), nullptr, &s), FPO_OK);
  const char* expect[] = {"permutation BLOB has 252 bytes, expected 256", "twice (entry 11)",
                          "permutation entry 3 is 64, not below n = 64", "permutation is not a BLOB"};
  for (uint32_t index = 0; index < 4; ++index) {
    int rc = 0;
    EXPECT_EQ(lookup(s, 64, 2, index, nullptr, &rc), nullptr);
    EXPECT_EQ(rc, FPO_CORRUPT) << index;
    EXPECT_TRUE(contains(fpo_store_errmsg(s), expect[index])) << fpo_store_errmsg(s);
    // The plain set of a seed with a bad partition is still fine.
    fpo_set* plain = lookup(s, 64, 1, index, nullptr, &rc);
    EXPECT_EQ(rc, FPO_OK);
    fpo_set_release(plain);
  }
  int rc = 0;
  fpo_set_release(lookup(s, 64, 2, 4, nullptr, &rc));
  EXPECT_EQ(rc, FPO_OK);
  fpo_store_close(s);
}

TEST_F(PartitionTest, Version1StoresReadPlainSetsOnly) {
  {
    StoreBuilder b(dir_.file("v1.fpo"));
    b.add_set(SetRow{"fpo-global", 64, 0});
    b.make_version_1();
  }
  fpo_store* s = nullptr;
  ASSERT_EQ(fpo_store_open(dir_.file("v1.fpo").c_str(), nullptr, &s), FPO_OK) << fpo_open_errmsg();
  int version = 0;
  EXPECT_EQ(fpo_store_schema_version(s, &version), FPO_OK);
  EXPECT_EQ(version, 1);
  int rc = 0;
  fpo_set* set = lookup(s, 64, 1, 0, nullptr, &rc);
  EXPECT_EQ(rc, FPO_OK);
  EXPECT_EQ(fpo_set_size(set), 64u);
  fpo_set_release(set);
  EXPECT_EQ(lookup(s, 64, 2, 0, nullptr, &rc), nullptr);
  EXPECT_EQ(rc, FPO_PARTITION_NOT_FOUND);
  EXPECT_TRUE(contains(fpo_store_errmsg(s), "schema version 1 store has no partitions")) << fpo_store_errmsg(s);
  fpo_catalog* cat = nullptr;
  ASSERT_EQ(fpo_store_catalog(s, &cat), FPO_OK);
  ASSERT_EQ(fpo_catalog_size(cat), 1u);
  EXPECT_EQ(fpo_catalog_entry_at(cat, 0)->subset_count, 1u);
  EXPECT_EQ(fpo_catalog_entry_at(cat, 1), nullptr);
  fpo_catalog_destroy(cat);
  fpo_store_close(s);
}
