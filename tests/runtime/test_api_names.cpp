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

}  // namespace
