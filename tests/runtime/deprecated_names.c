/* SPDX-License-Identifier: MIT */
/* One use of one renamed C name, chosen by FPO_OLD_NAME, compiled as C99:
 * each must still compile and must warn, naming its new name
 * (tests/CMakeLists.txt expects "use NEW"). */
#include "fpo/fpo.h"

int use_old_name(const fpo_set* set, fpo_query* query, const fpo_catalog_entry* entry) {
  (void)set, (void)query, (void)entry;
#if FPO_OLD_NAME == 1
  return (int)fpo_set_seed(set);
#elif FPO_OLD_NAME == 2
  query->k = 2;
  return 0;
#elif FPO_OLD_NAME == 3
  return (int)entry->k;
#elif FPO_OLD_NAME == 4
  return (int)entry->seeds;
#else
  query->subset_count = 2; /* the new names: no warning */
  return (int)(fpo_set_stored_seed(set) + entry->subset_count + entry->seed_count);
#endif
}
