// SPDX-License-Identifier: MIT
/* fpo_dump_set: prints a set looked up through the C API, one "x y" line per
 * point in C99 hex floats (%a, exact), so the Python tests compare fpotiles'
 * arrays with the library's points bit for bit.
 * Usage: fpo_dump_set STORE N SEED_INDEX K [METHOD] */
#include <stdio.h>
#include <stdlib.h>

#include "fpo/fpo.h"

int main(int argc, char** argv) {
  if (argc < 5 || argc > 6) {
    fprintf(stderr, "usage: fpo_dump_set STORE N SEED_INDEX K [METHOD]\n");
    return 2;
  }
  fpo_store* store = NULL;
  int rc = fpo_store_open(argv[1], NULL, &store);
  if (rc != FPO_OK) {
    fprintf(stderr, "fpo_dump_set: %s\n", fpo_open_errmsg());
    return 1;
  }
  fpo_query query;
  fpo_query_init(&query, (uint32_t)strtoul(argv[2], NULL, 10));
  query.seed_index = (uint32_t)strtoul(argv[3], NULL, 10);
  query.subset_count = (uint32_t)strtoul(argv[4], NULL, 10);
  query.method = argc == 6 ? argv[5] : NULL;
  fpo_set* set = NULL;
  rc = fpo_store_lookup(store, &query, &set);
  if (rc != FPO_OK) {
    fprintf(stderr, "fpo_dump_set: %s\n", fpo_store_errmsg(store));
    fpo_store_close(store);
    return 1;
  }
  const double* p = fpo_set_points(set);
  for (size_t i = 0; i < fpo_set_size(set); ++i) printf("%a %a\n", p[2 * i], p[2 * i + 1]);
  fpo_set_release(set);
  fpo_store_close(store);
  return 0;
}
