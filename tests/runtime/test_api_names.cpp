// SPDX-License-Identifier: MIT
// The C API's naming conventions (fpo.h, "Conventions"): constants are
// macros, and the old names kept for source compatibility still work; fpo.hpp
// leaves no macro of its own behind.
#include <gtest/gtest.h>

#include "fpo/fpo.h"
#include "fpo/fpo.hpp"
#include "support/runtime_store_builder.h"
#include "support/test_helpers.h"

// Constants are macros: usable by the preprocessor.
#if !defined(FPO_OK) || FPO_OK != 0 || FPO_BUFFER_TOO_SMALL != 11 || !defined(FPO_OPEN_DEFAULT) || \
    !defined(FPO_MISSING_SPP_PREFIX)
#error "fpo.h constants must be macros"
#endif

// fpo.hpp's helper macros end with the class that uses them.
#if defined(FPO_HPP_INLINE) || defined(FPO_HPP_NOINLINE)
#error "fpo.hpp leaks FPO_HPP_INLINE / FPO_HPP_NOINLINE"
#endif
#if !defined(FPO_DEFAULT_BUSY_TIMEOUT_MS)
#error "fpo.h constants must be macros"
#endif

namespace {

TEST(ApiNames, DeprecatedAliasesStillWork) {
  fpo_test::TempDir dir;
  {
    fpo_rt::StoreBuilder b(dir.file("a.fpo"));
    b.add_set(fpo_rt::SetRow{"fpo-global", 16, 0});
  }
  fpo_store* store = nullptr;
#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wdeprecated-declarations"
#endif
  ASSERT_EQ(fpo_store_open_v2(dir.file("a.fpo").c_str(), nullptr, &store), FPO_OK);
  fpo_catalog* cat = nullptr;
  ASSERT_EQ(fpo_store_catalog(store, &cat), FPO_OK);
  EXPECT_EQ(fpo_catalog_size(cat), 1u);
  fpo_catalog_release(cat);
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif
  fpo_store_close(store);
  // The old flags form, FPO_OPEN_DEFAULT, still compiles and means the defaults.
  ASSERT_EQ(fpo_store_open(dir.file("a.fpo").c_str(), FPO_OPEN_DEFAULT, &store), FPO_OK);
  fpo_store_close(store);
}

// The renamed names (one meaning per word: seed index, stored seed, seed
// count, subset count): each old name still reads and writes what its new
// name does. That each warns: the DeprecatedNames.* compile tests.
TEST(ApiNames, RenamedNamesKeepTheirOldNamesForOneRelease) {
  fpo_test::TempDir dir;
  {
    fpo_rt::StoreBuilder b(dir.file("a.fpo"));
    for (int64_t seed = 3; seed < 5; ++seed) {
      const int64_t id = b.add_set(fpo_rt::SetRow{"fpo-global", 16, seed});
      b.add_partition(id, 2, "greedy", 0.5, fpo_rt::permutation_for(16, 1));
    }
  }
  fpo_store* store = nullptr;
  ASSERT_EQ(fpo_store_open(dir.file("a.fpo").c_str(), nullptr, &store), FPO_OK);
  fpo_query q;
  fpo_query_init(&q, 16);
#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wdeprecated-declarations"
#endif
  EXPECT_EQ(q.k, 1u);
  q.k = 2;
  EXPECT_EQ(q.subset_count, 2u);
  q.seed_index = 1;
  fpo_set* set = nullptr;
  ASSERT_EQ(fpo_store_lookup(store, &q, &set), FPO_OK) << fpo_store_errmsg(store);
  EXPECT_EQ(fpo_set_stored_seed(set), 4u);
  EXPECT_EQ(fpo_set_seed(set), fpo_set_stored_seed(set));
  EXPECT_EQ(fpo_set_subset_count(set), 2u);
  fpo_set_release(set);
  fpo_catalog* cat = nullptr;
  ASSERT_EQ(fpo_store_catalog(store, &cat), FPO_OK);
  ASSERT_EQ(fpo_catalog_size(cat), 2u);
  for (size_t i = 0; i < fpo_catalog_size(cat); ++i) {
    const fpo_catalog_entry* e = fpo_catalog_entry_at(cat, i);
    EXPECT_EQ(e->k, e->subset_count);
    EXPECT_EQ(e->seeds, e->seed_count);
    EXPECT_EQ(e->seed_count, 2u);
  }
  fpo_catalog_destroy(cat);
  fpo_store_close(store);

  fpo::Store cxx = fpo::Store::open(dir.file("a.fpo"));
  const fpo::PointSet a = cxx.lookup(fpo::Query(16).subsets(2).seed(1));
  const fpo::PointSet b = cxx.lookup(fpo::Query(16).subset_count(2).seed_index(1));
  EXPECT_EQ(a.id(), b.id());
  EXPECT_EQ(a.seed(), b.stored_seed());
  EXPECT_EQ(a.subsets(), b.subset_count());
  EXPECT_EQ(b.subset_count(), 2u);
  for (fpo::CatalogEntry e : cxx.catalog()) {
    EXPECT_EQ(e.k, e.subset_count);
    EXPECT_EQ(e.seeds, e.seed_count);
    e.k = 7;
    e.seeds = 9;
    EXPECT_EQ(e.subset_count, 7u);
    EXPECT_EQ(e.seed_count, 9u);
  }
  fpo::SamplerOptions old_options(16), new_options(16);
  old_options.subsets(2).seeds(1);
  new_options.subset_count(2).seed_count(1);
  EXPECT_EQ(old_options.get().k, new_options.get().k);
  EXPECT_EQ(old_options.get().seeds, new_options.get().seeds);
  EXPECT_EQ(new_options.get().k, 2u);
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif
}

}  // namespace
