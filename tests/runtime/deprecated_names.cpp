// SPDX-License-Identifier: MIT
// One use of one renamed C++ name, chosen by FPO_OLD_NAME: each must still
// compile and must warn, naming its new name (tests/CMakeLists.txt compiles
// every case with -Werror=deprecated-declarations and expects "use NEW").
// The C names: deprecated_names.c.
#include "fpo/fpo.hpp"

int use_old_name(fpo::Store& store) {
  fpo::PointSet set = store.find(16);
  fpo::CatalogEntry entry;
  fpo::Query query(16);
  fpo::SamplerOptions options(16);
  (void)set, (void)entry, (void)query, (void)options;
#if FPO_OLD_NAME == 1
  return static_cast<int>(set.seed());
#elif FPO_OLD_NAME == 2
  return static_cast<int>(set.subsets());
#elif FPO_OLD_NAME == 3
  return static_cast<int>(query.subsets(2).get().subset_count);
#elif FPO_OLD_NAME == 4
  return static_cast<int>(query.seed(1).get().seed_index);
#elif FPO_OLD_NAME == 5
  return static_cast<int>(entry.k);
#elif FPO_OLD_NAME == 6
  return static_cast<int>(entry.seeds);
#elif FPO_OLD_NAME == 7
  options.subsets(2);
  return 0;
#elif FPO_OLD_NAME == 8
  options.seeds(2);
  return 0;
#else
  return 0;  // no old name: must compile without a warning
#endif
}
