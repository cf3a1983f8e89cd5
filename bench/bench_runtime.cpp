// SPDX-License-Identifier: MIT
// Runtime library benchmarks: lookups (cached and from SQLite), shifts, pixel
// offsets, tile queries and the sampler (target: a 2D sample <= 10 ns on one
// thread, no contention on two). Targets: cached lookup <= 200 ns,
// cold n = 4096 lookup <= 200 us, float32 shift >= 300 M points/s per core.
// The store is written to a temporary file at start (random points: speed
// does not depend on their quality).
#include <benchmark/benchmark.h>
#include <sqlite3.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "bench_store.h"
#include "fpo/fpo.h"
#include "fpo/fpo.hpp"
#include "fpo/sample.h"

namespace {

// Removed at exit (a function-local static made before any store opens it).
const std::string& store_path() {
  static const fpo_bench::TempStore store;
  return store.path();
}

fpo_store* open_store(size_t cache_bytes) {
  fpo_open_options o;
  fpo_open_options_init(&o);
  o.cache_bytes = cache_bytes;
  fpo_store* s = nullptr;
  if (fpo_store_open(store_path().c_str(), &o, &s) != FPO_OK) std::abort();
  return s;
}

fpo_set* must_find(fpo_store* s, const fpo_query& q) {
  fpo_set* set = nullptr;
  if (fpo_store_lookup(s, &q, &set) != FPO_OK) std::abort();
  return set;
}

// A repeated lookup: served from the cache, no SQLite.
void BM_CachedLookup(benchmark::State& state) {
  static fpo_store* store = open_store(FPO_DEFAULT_CACHE_BYTES);
  fpo_query q;
  fpo_query_init(&q, static_cast<uint32_t>(state.range(0)));
  q.subset_count = static_cast<uint32_t>(state.range(1));
  fpo_set_release(must_find(store, q));  // warm
  for (auto _ : state) {
    fpo_set* set = must_find(store, q);
    benchmark::DoNotOptimize(set);
    fpo_set_release(set);
  }
}
BENCHMARK(BM_CachedLookup)->Args({1024, 1})->Args({4096, 4})->ThreadRange(1, 2);

// A lookup with the cache off: SQLite query, BLOB read, decode and checks.
void BM_ColdLookup(benchmark::State& state) {
  fpo_store* store = open_store(0);
  fpo_query q;
  fpo_query_init(&q, static_cast<uint32_t>(state.range(0)));
  q.subset_count = static_cast<uint32_t>(state.range(1));
  uint32_t i = 0;
  for (auto _ : state) {
    q.seed_index = i++ % 8;
    fpo_set* set = must_find(store, q);
    benchmark::DoNotOptimize(set);
    fpo_set_release(set);
  }
  fpo_store_close(store);
}
BENCHMARK(BM_ColdLookup)->Args({4096, 1})->Args({4096, 4})->Args({256, 1})->Unit(benchmark::kMicrosecond);

// Opening a store: checks, and preparing the statements.
void BM_Open(benchmark::State& state) {
  for (auto _ : state) {
    fpo_store* s = open_store(FPO_DEFAULT_CACHE_BYTES);
    fpo_store_close(s);
  }
}
BENCHMARK(BM_Open)->Unit(benchmark::kMicrosecond);

fpo_set* set_of(uint32_t n) {
  static fpo_store* store = open_store(64 << 20);
  fpo_query q;
  fpo_query_init(&q, n);
  return must_find(store, q);
}

void BM_ShiftF32(benchmark::State& state) {
  fpo_set* set = set_of(static_cast<uint32_t>(state.range(0)));
  const size_t n = fpo_set_size(set);
  std::vector<float> out(2 * n);
  double u = 0.1;
  for (auto _ : state) {
    fpo_shift_f32(fpo_set_points(set), n, u, 0.7, out.data());
    benchmark::DoNotOptimize(out.data());
    u += 0.01;
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * n));
  fpo_set_release(set);
}
BENCHMARK(BM_ShiftF32)->Arg(1024)->Arg(4096);

void BM_ShiftF64(benchmark::State& state) {
  fpo_set* set = set_of(static_cast<uint32_t>(state.range(0)));
  const size_t n = fpo_set_size(set);
  std::vector<double> out(2 * n);
  double u = 0.1;
  for (auto _ : state) {
    fpo_shift(fpo_set_points(set), n, u, 0.7, out.data());
    benchmark::DoNotOptimize(out.data());
    u += 0.01;
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * n));
  fpo_set_release(set);
}
BENCHMARK(BM_ShiftF64)->Arg(4096);

void BM_PixelOffset(benchmark::State& state) {
  uint32_t x = 0;
  double u, v;
  for (auto _ : state) {
    fpo_pixel_offset(x & 1023, x >> 10, 1, 42, &u, &v);
    ++x;
    benchmark::DoNotOptimize(u);
    benchmark::DoNotOptimize(v);
  }
}
BENCHMARK(BM_PixelOffset);

void BM_TileCreate(benchmark::State& state) {
  fpo_set* set = set_of(4096);
  for (auto _ : state) {
    fpo_tile* tile = nullptr;
    fpo_tile_create(set, static_cast<uint32_t>(state.range(0)), &tile);
    fpo_tile_destroy(tile);
  }
  fpo_set_release(set);
}
BENCHMARK(BM_TileCreate)->Arg(16)->Unit(benchmark::kMicrosecond);

// Pixel queries over an image, n = 4096 over 16 x 16 pixels (16 spp).
void BM_TilePixel(benchmark::State& state) {
  fpo_set* set = set_of(4096);
  fpo_tile* tile = nullptr;
  fpo_tile_create(set, 16, &tile);
  uint32_t px = 0, samples = 0;
  for (auto _ : state) {
    const double* pts;
    size_t count;
    fpo_tile_pixel(tile, px % 1920, px / 1920 % 1080, &pts, nullptr, &count);
    benchmark::DoNotOptimize(pts);
    samples += static_cast<uint32_t>(count);
    ++px;
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["spp"] = static_cast<double>(samples) / static_cast<double>(state.iterations());
  fpo_tile_destroy(tile);
  fpo_set_release(set);
}
BENCHMARK(BM_TilePixel);

// The same with a per-tile hashed shift, into a float32 buffer.
void BM_TilePixelShifted(benchmark::State& state) {
  fpo_set* set = set_of(4096);
  fpo_tile* tile = nullptr;
  fpo_tile_create(set, 16, &tile);
  std::vector<float> out(2 * fpo_tile_max_samples(tile));
  uint32_t px = 0;
  for (auto _ : state) {
    const uint32_t x = px % 1920, y = px / 1920 % 1080;
    double u, v;
    fpo_pixel_offset(x / 16, y / 16, 0, 7, &u, &v);
    size_t count;
    fpo_tile_pixel_shifted_f32(tile, x, y, u, v, out.data(), nullptr, fpo_tile_max_samples(tile), &count);
    benchmark::DoNotOptimize(out.data());
    ++px;
  }
  state.SetItemsProcessed(state.iterations());
  fpo_tile_destroy(tile);
  fpo_set_release(set);
}
BENCHMARK(BM_TilePixelShifted);

// The sampler: one 2D sample per iteration, a renderer's access pattern
// (pixel by pixel, every index, 4 dimensions per index). Items are samples.

// That walk: dimension, then index, then pixel (a 1024-wide image); each
// thread starts 4096 pixels apart.
struct SampleWalk {
  SampleWalk(uint32_t samples_per_pixel, uint32_t dimensions, const benchmark::State& state)
      : spp(samples_per_pixel), dims(dimensions), px(static_cast<uint32_t>(state.thread_index()) * 4096) {}
  uint32_t x() const { return px & 1023; }
  uint32_t y() const { return px >> 10; }
  // To the next sample; true when it starts an index (dim is 0 again).
  bool next() {
    if (++dim < dims) return false;
    dim = 0;
    if (++i == spp) {
      i = 0;
      ++px;
    }
    return true;
  }
  uint32_t spp, dims, px, i = 0, dim = 0;
};
// A sampler of the bench store with its strata mode named, so that a figure
// measures the same path whatever the options' defaults are.
fpo_sampler* sampler_of(uint32_t spp, int strata) {
  static fpo_store* store = open_store(64 << 20);
  fpo_sampler_options o;
  fpo_sampler_options_init(&o, spp);
  o.seed = 7;
  o.strata = strata;
  o.method = strata == FPO_STRATA_NONE ? "fpo-global" : "fpo-nrooks";
  fpo_sampler* s = nullptr;
  if (fpo_sampler_create(store, &o, &s) != FPO_OK) std::abort();
  return s;
}

// The C call: each sample hashes pixel, dimension and index from scratch.
// Args: spp, strata mode (FPO_STRATA_NONE or _ALL).
void BM_Sampler2D(benchmark::State& state) {
  static fpo_sampler* const samplers[2][2] = {{sampler_of(16, FPO_STRATA_NONE), sampler_of(16, FPO_STRATA_ALL)},
                                              {sampler_of(64, FPO_STRATA_NONE), sampler_of(64, FPO_STRATA_ALL)}};
  const uint32_t spp = static_cast<uint32_t>(state.range(0));
  const fpo_sampler* sampler = samplers[spp == 16 ? 0 : 1][state.range(1) == FPO_STRATA_ALL ? 1 : 0];
  SampleWalk walk(spp, 4, state);
  float xy[2];
  for (auto _ : state) {
    fpo_sampler_sample_2d(sampler, walk.x(), walk.y(), walk.i, walk.dim, xy);
    benchmark::DoNotOptimize(xy);
    walk.next();
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Sampler2D)->ArgsProduct({{16, 64}, {FPO_STRATA_NONE, FPO_STRATA_ALL}})->ThreadRange(1, 2);

// pbrt's flow through fpo::PixelSampler: start_pixel_sample once per index,
// then get_2d per dimension (inline; the pixel key computed once per index).
void BM_PixelSamplerGet2D(benchmark::State& state) {
  static const fpo::Store store = fpo::Store::open(store_path());
  static const fpo::Sampler sampler(store,
                                    fpo::SamplerOptions(16).seed(7).method("fpo-global").strata(FPO_STRATA_NONE));
  static const fpo::Sampler sampler64(store,
                                      fpo::SamplerOptions(64).seed(7).method("fpo-global").strata(FPO_STRATA_NONE));
  const uint32_t spp = static_cast<uint32_t>(state.range(0));
  fpo::PixelSampler ps(spp == 16 ? sampler : sampler64);
  SampleWalk walk(spp, 4, state);
  ps.start_pixel_sample(walk.x(), walk.y(), walk.i);
  for (auto _ : state) {
    auto xy = ps.get_2d();
    benchmark::DoNotOptimize(xy);
    if (walk.next()) ps.start_pixel_sample(walk.x(), walk.y(), walk.i);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_PixelSamplerGet2D)->Arg(16)->Arg(64)->ThreadRange(1, 2);

// The same flow in C over the sampler's table with sample.h (what a C or GPU
// renderer writes): the 4 dimension states derived once per pixel, then one
// fpo_sample_2d_state per sample.
void BM_SampleHeaderState2D(benchmark::State& state) {
  static fpo_sampler *const s16 = sampler_of(16, FPO_STRATA_NONE), *const s64 = sampler_of(64, FPO_STRATA_NONE);
  const uint32_t spp = static_cast<uint32_t>(state.range(0));
  const float* table = nullptr;
  size_t words = 0;
  if (fpo_sampler_table(spp == 16 ? s16 : s64, &table, &words) != FPO_OK) std::abort();
  const int32_t e = fpo_sample_find(table, spp);
  if (e < 0) std::abort();
  const fpo_sample_entry ent = fpo_sample_entry_at(table, static_cast<uint32_t>(e));
  const uint32_t seed_key = fpo_sample_seed_key(7);
  fpo_sample_dim_state dims[4];
  SampleWalk walk(spp, 4, state);
  const auto start_pixel = [&] {
    const uint32_t pixel_key = fpo_sample_pixel_key_seeded(seed_key, walk.x(), walk.y());
    for (uint32_t d = 0; d < 4; ++d) dims[d] = fpo_sample_dim_state_of(ent, fpo_sample_dim_key(pixel_key, d));
  };
  start_pixel();
  float xy[2];
  for (auto _ : state) {
    fpo_sample_2d_state(table, ent, &dims[walk.dim], walk.i, xy);
    benchmark::DoNotOptimize(xy);
    if (walk.next() && walk.i == 0) start_pixel();
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SampleHeaderState2D)->Arg(16)->Arg(64)->ThreadRange(1, 2);

// The same flow with strata (FPO_STRATA_ALL): every get_2d and
// get_pixel_2d takes the stratum-keeping shift; one get_pixel_2d and three
// get_2d per index.
void BM_PixelSamplerStrata(benchmark::State& state) {
  static const fpo::Store store = fpo::Store::open(store_path());
  static const fpo::Sampler sampler(store, fpo::SamplerOptions(16).seed(7).strata(FPO_STRATA_ALL));
  static const fpo::Sampler sampler64(store, fpo::SamplerOptions(64).seed(7).strata(FPO_STRATA_ALL));
  const uint32_t spp = static_cast<uint32_t>(state.range(0));
  fpo::PixelSampler ps(spp == 16 ? sampler : sampler64);
  SampleWalk walk(spp, 4, state);
  ps.start_pixel_sample(walk.x(), walk.y(), walk.i);
  for (auto _ : state) {
    auto xy = walk.dim == 0 ? ps.get_pixel_2d() : ps.get_2d();
    benchmark::DoNotOptimize(xy);
    if (walk.next()) ps.start_pixel_sample(walk.x(), walk.y(), walk.i);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_PixelSamplerStrata)->Arg(16)->Arg(64);

// Screen-space keys (FPO_SCREEN_KEYS): a T = 64 key tile of hashed keys over
// the fpo-global sets of n = 16 and 64, added to the store once (speed does
// not depend on the keys' quality). Returns the store's path.
const std::string& store_with_key_tiles() {
  static const bool added = [] {
    sqlite3* db = nullptr;
    if (sqlite3_open(store_path().c_str(), &db) != SQLITE_OK) std::abort();
    for (int n : {16, 64}) {
      std::string hex;
      uint64_t h = 0x9e3779b97f4a7c15ull * static_cast<uint64_t>(n);
      for (int r = 0; r < 64 * 64; ++r) {
        h = h * 6364136223846793005ull + 1442695040888963407ull;
        char rec[21];
        std::snprintf(rec, sizeof rec, "%02x00%08x%08x", static_cast<unsigned>((h >> 60) % 8),
                      static_cast<unsigned>(h >> 8), static_cast<unsigned>(h >> 24));
        hex += rec;
      }
      const std::string sql =
          "BEGIN; INSERT INTO screen_keys (keys_id, method, n, tile, shift, set_count, params, objective, "
          "objective_shuffled, generator_version, seconds, created_at, keys) VALUES (" +
          std::to_string(n) + ", 'fpo-global', " + std::to_string(n) +
          ", 64, 'xor', 8, '{}', 0, 0, 'bench', 0, '', X'" + hex +
          "'); INSERT INTO screen_keys_set (keys_id, position, set_id) SELECT " + std::to_string(n) +
          ", seed, set_id FROM point_set WHERE method = 'fpo-global' AND n = " + std::to_string(n) + "; COMMIT";
      if (sqlite3_exec(db, sql.c_str(), nullptr, nullptr, nullptr) != SQLITE_OK) std::abort();
    }
    sqlite3_close(db);
    return true;
  }();
  (void)added;
  return store_path();
}

const fpo::Sampler& screen_sampler(uint32_t spp) {
  static const fpo::Store store = fpo::Store::open(store_with_key_tiles());
  static const fpo::Sampler s16(store, fpo::SamplerOptions(16).seed(7).method("fpo-global").screen(FPO_SCREEN_KEYS));
  static const fpo::Sampler s64(store, fpo::SamplerOptions(64).seed(7).method("fpo-global").screen(FPO_SCREEN_KEYS));
  return spp == 16 ? s16 : s64;
}

// The C call with screen keys: each sample derives the key record and the
// tile's move from scratch (beside BM_Sampler2D).
void BM_SamplerScreen2D(benchmark::State& state) {
  const uint32_t spp = static_cast<uint32_t>(state.range(0));
  const fpo_sampler* sampler = screen_sampler(spp).handle();
  SampleWalk walk(spp, 4, state);
  float xy[2];
  for (auto _ : state) {
    fpo_sampler_sample_2d_frame(sampler, walk.x(), walk.y(), walk.i, walk.dim, 3, xy);
    benchmark::DoNotOptimize(xy);
    walk.next();
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SamplerScreen2D)->Arg(16)->Arg(64)->ThreadRange(1, 2);

// pbrt's flow with screen keys (beside BM_PixelSamplerGet2D): the key record
// and move derived once per (pixel, dimension), then one read and two moves
// per sample.
void BM_PixelSamplerScreen(benchmark::State& state) {
  const uint32_t spp = static_cast<uint32_t>(state.range(0));
  fpo::PixelSampler ps(screen_sampler(spp));
  ps.set_frame(3);
  SampleWalk walk(spp, 4, state);
  ps.start_pixel_sample(walk.x(), walk.y(), walk.i);
  for (auto _ : state) {
    auto xy = ps.get_2d();
    benchmark::DoNotOptimize(xy);
    if (walk.next()) ps.start_pixel_sample(walk.x(), walk.y(), walk.i);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_PixelSamplerScreen)->Arg(16)->Arg(64)->ThreadRange(1, 2);

void BM_Sampler1D(benchmark::State& state) {
  static fpo_sampler* sampler = sampler_of(16, FPO_STRATA_NONE);
  SampleWalk walk(16, 1, state);
  float x;
  for (auto _ : state) {
    fpo_sampler_sample_1d(sampler, walk.x(), walk.y(), walk.i, 3, &x);
    benchmark::DoNotOptimize(x);
    walk.next();
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Sampler1D)->ThreadRange(1, 2);

}  // namespace

BENCHMARK_MAIN();
