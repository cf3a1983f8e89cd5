// SPDX-License-Identifier: MIT
/* The C API from C99: open a store, list it, look every kind of set up,
 * shift, hash and tile; without a store argument, open the default store and
 * sample it with the default options. Exits 0 only if everything works. */
#include <fpo/fpo.h>
#include <fpo/sample.h>
#include <stdio.h>
#include <stdlib.h>

#define CHECK(cond, what)                                                   \
  do {                                                                      \
    if (!(cond)) {                                                          \
      fprintf(stderr, "consumer_c: %s failed (line %d)\n", what, __LINE__); \
      return 1;                                                             \
    }                                                                       \
  } while (0)

static int use_set(fpo_set* set) {
  size_t n = fpo_set_size(set), i, count = 0;
  float* shifted = malloc(2 * n * sizeof(float));
  double u, v;
  fpo_tile* tile = NULL;
  const double* local = NULL;
  CHECK(shifted != NULL, "malloc");
  CHECK(fpo_pixel_offset(3, 4, 0, 42, &u, &v) == FPO_OK, "fpo_pixel_offset");
  CHECK(fpo_shift_f32(fpo_set_points(set), n, u, v, shifted) == FPO_OK, "fpo_shift_f32");
  for (i = 0; i < 2 * n; ++i) CHECK(shifted[i] >= 0.0f && shifted[i] < 1.0f, "shifted point in [0,1)");
  free(shifted);
  CHECK(fpo_tile_create(set, 4, &tile) == FPO_OK, "fpo_tile_create");
  CHECK(fpo_tile_pixel(tile, 5, 6, &local, NULL, &count) == FPO_OK, "fpo_tile_pixel");
  fpo_tile_destroy(tile);
  return 0;
}

/* The sampler, and the header-only specification over its table: spp 7
 * with the given options; `served` is the spp it must take. */
static int use_sampler(fpo_store* store, const fpo_sampler_options* o, uint32_t served) {
  fpo_sampler* sampler = NULL;
  fpo_sampler_info info;
  const float* table = NULL;
  size_t words = 0;
  uint32_t i;
  CHECK(fpo_sampler_create(store, o, &sampler) == FPO_OK, "fpo_sampler_create");
  CHECK(fpo_sampler_get_info(sampler, &info) == FPO_OK && info.spp == served, "the sampler's spp");
  CHECK(fpo_sampler_table(sampler, &table, &words) == FPO_OK, "fpo_sampler_table");
  CHECK(fpo_sample_table_check(table, words) == 0, "fpo_sample_table_check");
  for (i = 0; i < info.spp; ++i) {
    float a[2], b[2];
    CHECK(fpo_sampler_sample_2d(sampler, 3, 4, i, 2, a) == FPO_OK, "fpo_sampler_sample_2d");
    fpo_sample_2d(table, 0, 3, 4, i, 2, o->seed, b);
    CHECK(a[0] == b[0] && a[1] == b[1], "library and header agree");
    CHECK(a[0] >= 0.0f && a[0] < 1.0f && a[1] >= 0.0f && a[1] < 1.0f, "sample in [0,1)");
  }
  fpo_sampler_destroy(sampler);
  return 0;
}

/* The default store with the default options: every spp it is asked for is
 * served, an spp it lacks rounded up to the next stored size. */
static int use_default_store(void) {
  static const uint32_t spp[] = {1, 2, 7, 16, 100, 256, 300, 4096};
  static const uint32_t served[] = {1, 2, 7, 16, 100, 256, 512, 4096};
  fpo_store* store = NULL;
  fpo_sampler_options o;
  size_t i;
  const char* path = fpo_default_store_path();
  const int rc = fpo_store_open_default(NULL, &store);
  if (rc != FPO_OK) {
    CHECK(path == NULL && store == NULL, "no default store, no path");
    fprintf(stderr, "consumer_c: %s: %s\n", fpo_errstr(rc), fpo_open_errmsg());
    return 1;
  }
  CHECK(path != NULL, "fpo_default_store_path");
  for (i = 0; i < sizeof spp / sizeof spp[0]; ++i) {
    fpo_sampler_options_init(&o, spp[i]);
    o.seed = 5;
    if (use_sampler(store, &o, served[i]) != 0) return 1;
  }
  fpo_store_close(store);
  printf("consumer_c: fpo %s, the default store %s serves spp 1 .. 4096 OK\n", fpo_version(), path);
  return 0;
}

int main(int argc, char** argv) {
  fpo_store* store = NULL;
  fpo_catalog* cat = NULL;
  fpo_sampler_options o;
  size_t i, plain = 0, split = 0;
  if (argc > 2) {
    fprintf(stderr, "usage: consumer_c [STORE]\n");
    return 2;
  }
  CHECK(fpo_version_number() == FPO_VERSION_NUMBER, "header and library versions agree");
  if (argc == 1) return use_default_store();
  if (fpo_store_open(argv[1], NULL, &store) != FPO_OK) {
    fprintf(stderr, "consumer_c: %s\n", fpo_open_errmsg());
    return 1;
  }
  CHECK(fpo_store_catalog(store, &cat) == FPO_OK, "fpo_store_catalog");
  for (i = 0; i < fpo_catalog_size(cat); ++i) {
    const fpo_catalog_entry* e = fpo_catalog_entry_at(cat, i);
    fpo_query q;
    fpo_set* set = NULL;
    fpo_query_init(&q, e->n);
    q.subset_count = e->subset_count;
    q.method = e->method;
    if (fpo_store_lookup(store, &q, &set) != FPO_OK) {
      fprintf(stderr, "consumer_c: %s\n", fpo_store_errmsg(store));
      return 1;
    }
    CHECK(fpo_set_size(set) == e->n && fpo_set_subset_count(set) == e->subset_count, "lookup result");
    if (use_set(set) != 0) return 1;
    fpo_set_release(set);
    if (e->subset_count == 1)
      ++plain;
    else
      ++split;
  }
  fpo_catalog_destroy(cat);
  CHECK(plain > 0, "the store lists plain sets");
  /* Plain FPO sets, spp 7 not stored: a prefix of the next larger sets. */
  fpo_sampler_options_init(&o, 7);
  o.seed = 5;
  o.strata = FPO_STRATA_NONE;
  o.missing_spp = FPO_MISSING_SPP_PREFIX;
  if (use_sampler(store, &o, 7) != 0) return 1;
  fpo_store_close(store);
  printf("consumer_c: fpo %s, %zu plain and %zu partitioned entries OK\n", fpo_version(), plain, split);
  return 0;
}
