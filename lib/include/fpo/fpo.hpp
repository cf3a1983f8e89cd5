// SPDX-License-Identifier: MIT
/*
 * fpo-tiles runtime library — C++17 wrapper.
 *
 * A header-only layer over fpo.h: RAII handles and exceptions. Exceptions are
 * thrown here, in inline code compiled into the caller, never across the C
 * boundary. Threading rules and lifetimes are those of fpo.h: a Store may be
 * shared between threads for lookups; PointSet, Tile and Catalog are
 * immutable and may be read from any thread.
 */
#ifndef FPO_FPO_HPP
#define FPO_FPO_HPP

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "fpo/fpo.h"
#include "fpo/sample.h" /* PixelSampler evaluates the sampler's functions inline */

namespace fpo {

/* A failed call: what() is the detailed message, code() the FPO_* code. */
class Error : public std::runtime_error {
 public:
  Error(int code, const std::string& message) : std::runtime_error(message), code_(code) {}
  int code() const noexcept { return code_; }

 private:
  int code_;
};

namespace detail {

// Call the C function first, then fetch its message: as arguments of one call
// their order would be unspecified.
inline void check(int rc, const char* context, const char* message = nullptr) {
  if (rc == FPO_OK) return;
  std::string text = context;
  text += ": ";
  text += (message != nullptr && *message != '\0') ? message : fpo_errstr(rc);
  throw Error(rc, text);
}

}  // namespace detail

using Quality = fpo_quality;
using CacheStats = fpo_cache_stats;

/* A range of points inside a set: subset j, or a tile pixel. */
struct Range {
  size_t first = 0;
  size_t count = 0;
};

/* One point set: n points as 2n interleaved doubles (and floats) in [0,1),
 * in subset order when subset_count() > 1. Copying shares the immutable set (a
 * reference count, no copy of the points). A default-constructed or
 * moved-from set is empty (size() == 0). */
class PointSet {
 public:
  PointSet() noexcept = default;
  /* Takes ownership of one reference, e.g. from fpo_store_lookup(). */
  explicit PointSet(fpo_set* set) noexcept : set_(set) {}
  PointSet(const PointSet& other) noexcept : set_(fpo_set_retain(other.set_)) {}
  PointSet(PointSet&& other) noexcept : set_(std::exchange(other.set_, nullptr)) {}
  PointSet& operator=(PointSet other) noexcept {
    std::swap(set_, other.set_);
    return *this;
  }
  ~PointSet() { fpo_set_release(set_); }

  size_t size() const noexcept { return fpo_set_size(set_); }
  bool empty() const noexcept { return size() == 0; }
  const double* data() const noexcept { return fpo_set_points(set_); }
  const float* data_f32() const noexcept { return fpo_set_points_f32(set_); }
  /* Unchecked, like operator[]: i < size(). */
  double x(size_t i) const noexcept { return data()[2 * i]; }
  double y(size_t i) const noexcept { return data()[2 * i + 1]; }
  /* The stored seed (see fpo_set_stored_seed), not a seed index. */
  uint64_t stored_seed() const noexcept { return fpo_set_stored_seed(set_); }
  [[deprecated("use stored_seed")]] uint64_t seed() const noexcept { return stored_seed(); }
  std::string method() const { return fpo_set_method(set_); }
  int64_t id() const noexcept { return fpo_set_id(set_); }

  /* k, m = n / k, and the partition's method ("" for k = 1). */
  uint32_t subset_count() const noexcept { return fpo_set_subset_count(set_); }
  [[deprecated("use subset_count")]] uint32_t subsets() const noexcept { return subset_count(); }
  size_t subset_size() const noexcept { return fpo_set_subset_size(set_); }
  std::string partition_method() const { return fpo_set_partition_method(set_); }
  std::string order_method() const { return fpo_set_order_method(set_); }
  /* Subset j; throws Error(FPO_INVALID_ARGUMENT) for j >= subset_count(). */
  Range subset(uint32_t j) const {
    Range r;
    detail::check(fpo_set_subset(set_, j, &r.first, &r.count), "fpo::PointSet::subset");
    return r;
  }
  /* Stored index of each position (NULL for k = 1). */
  const uint32_t* permutation() const noexcept { return fpo_set_permutation(set_); }

  fpo_set* handle() const noexcept { return set_; }

 private:
  fpo_set* set_ = nullptr;
};

/* A lookup (see fpo_query): Query(1024).subset_count(4).seed_index(2). */
class Query {
 public:
  explicit Query(uint32_t n) noexcept { fpo_query_init(&q_, n); }
  Query& subset_count(uint32_t count) noexcept { return q_.subset_count = count, *this; }
  Query& seed_index(uint32_t index) noexcept { return q_.seed_index = index, *this; }
  [[deprecated("use subset_count")]] Query& subsets(uint32_t count) noexcept { return subset_count(count); }
  [[deprecated("use seed_index")]] Query& seed(uint32_t index) noexcept { return seed_index(index); }
  /* The pointer is kept: the string must outlive the lookup. */
  Query& method(const char* m) noexcept { return q_.method = m, *this; }
  Query& partition_method(const char* m) noexcept { return q_.partition_method = m, *this; }
  // The points in a stored nested order (order method m, NULL: the best).
  Query& nested(const char* m = nullptr) noexcept { return q_.nested = 1, q_.order_method = m, *this; }
  Query& nearest_above(bool on = true) noexcept {
    return q_.missing_n = on ? FPO_MISSING_N_NEAREST_ABOVE : FPO_MISSING_N_FAIL, *this;
  }
  const fpo_query& get() const noexcept { return q_; }

 private:
  fpo_query q_;
};

/* One catalogue entry, owning its strings. */
struct CatalogEntry {
  std::string method;
  uint32_t n = 0;
  union {
    uint32_t subset_count = 1;
    [[deprecated("use subset_count")]] uint32_t k;
  };
  union {
    uint32_t seed_count = 0;
    [[deprecated("use seed_count")]] uint32_t seeds;
  };
  std::string partition_methods;
};

/* An open store (read-only). Move-only; every method of a closed or
 * moved-from store throws Error(FPO_INVALID_HANDLE). */
class Store {
 public:
  Store() noexcept = default;
  Store(Store&& other) noexcept : store_(std::exchange(other.store_, nullptr)) {}
  Store& operator=(Store&& other) noexcept {
    if (this != &other) {
      fpo_store_close(store_);
      store_ = std::exchange(other.store_, nullptr);
    }
    return *this;
  }
  Store(const Store&) = delete;
  Store& operator=(const Store&) = delete;
  ~Store() { fpo_store_close(store_); }

  static Store open(const std::string& path, int flags = FPO_OPEN_DEFAULT, size_t cache_bytes = FPO_DEFAULT_CACHE_BYTES,
                    int busy_timeout_ms = FPO_DEFAULT_BUSY_TIMEOUT_MS) {
    fpo_open_options options;
    fpo_open_options_init(&options);
    options.flags = flags;
    options.cache_bytes = cache_bytes;
    options.busy_timeout_ms = busy_timeout_ms;
    fpo_store* s = nullptr;
    const int rc = fpo_store_open(path.c_str(), &options, &s);
    detail::check(rc, "fpo::Store::open", fpo_open_errmsg());
    Store store;
    store.store_ = s;
    return store;
  }

  /* The default store (see fpo_store_open_default): $FPO_STORE, else the
   * store installed with the library, else the source checkout's. */
  static Store open_default(int flags = FPO_OPEN_DEFAULT, size_t cache_bytes = FPO_DEFAULT_CACHE_BYTES) {
    fpo_open_options options;
    fpo_open_options_init(&options);
    options.flags = flags;
    options.cache_bytes = cache_bytes;
    fpo_store* s = nullptr;
    const int rc = fpo_store_open_default(&options, &s);
    detail::check(rc, "fpo::Store::open_default", fpo_open_errmsg());
    Store store;
    store.store_ = s;
    return store;
  }

  /* Any lookup (see fpo_store_lookup). */
  PointSet lookup(const Query& query) const {
    fpo_set* set = nullptr;
    const int rc = fpo_store_lookup(live("lookup"), &query.get(), &set);
    detail::check(rc, "fpo::Store::lookup", fpo_store_errmsg(store_));
    return PointSet(set);
  }

  /* The plain set of n points at seed_index (see fpo_store_find). */
  PointSet find(uint32_t n, uint32_t seed_index = 0, const char* method = nullptr) const {
    return lookup(Query(n).seed_index(seed_index).method(method));
  }

  /* The number of distinct seeds stored for n (and method). */
  uint32_t count(uint32_t n, const char* method = nullptr) const {
    uint32_t c = 0;
    const int rc = fpo_store_count(live("count"), method, n, &c);
    detail::check(rc, "fpo::Store::count", fpo_store_errmsg(store_));
    return c;
  }

  /* The nearest stored n below and above (0: none). */
  std::pair<uint32_t, uint32_t> nearest(uint32_t n, const char* method = nullptr) const {
    uint32_t below = 0, above = 0;
    const int rc = fpo_store_nearest(live("nearest"), method, n, &below, &above);
    detail::check(rc, "fpo::Store::nearest", fpo_store_errmsg(store_));
    return {below, above};
  }

  std::vector<CatalogEntry> catalog() const {
    fpo_catalog* cat = nullptr;
    const int rc = fpo_store_catalog(live("catalog"), &cat);
    detail::check(rc, "fpo::Store::catalog", fpo_store_errmsg(store_));
    std::vector<CatalogEntry> out;
    try {
      for (size_t i = 0; i < fpo_catalog_size(cat); ++i) {
        const fpo_catalog_entry* e = fpo_catalog_entry_at(cat, i);
        out.push_back({e->method, e->n, {e->subset_count}, {e->seed_count}, e->partition_methods});
      }
    } catch (...) {
      fpo_catalog_destroy(cat);
      throw;
    }
    fpo_catalog_destroy(cat);
    return out;
  }

  int schema_version() const {
    int v = 0;
    const int rc = fpo_store_schema_version(live("schema_version"), &v);
    detail::check(rc, "fpo::Store::schema_version", fpo_store_errmsg(store_));
    return v;
  }

  CacheStats cache_stats() const {
    CacheStats s{};
    detail::check(fpo_store_cache_stats(live("cache_stats"), &s), "fpo::Store::cache_stats");
    return s;
  }
  void set_cache_limit(size_t bytes) const {
    detail::check(fpo_store_set_cache_limit(live("set_cache_limit"), bytes), "fpo::Store::set_cache_limit");
  }

  /* Closes now instead of at destruction; sets already found stay valid. */
  void close() noexcept {
    fpo_store_close(store_);
    store_ = nullptr;
  }

  bool is_open() const noexcept { return store_ != nullptr; }
  fpo_store* handle() const noexcept { return store_; }

 private:
  fpo_store* live(const char* method) const {
    if (store_ == nullptr)
      throw Error(FPO_INVALID_HANDLE, std::string("fpo::Store::") + method + ": the store is closed");
    return store_;
  }

  fpo_store* store_ = nullptr;
};

/* The samples of one pixel, pixel-local in [0,1)^2 (see fpo_tile_pixel). */
template <class T>
struct PixelSamples {
  const T* points = nullptr;         /* 2 * count coordinates */
  const uint32_t* indices = nullptr; /* positions in the set */
  size_t count = 0;
};

/* An image-plane tile: one set over T x T pixels (see fpo_tile_create).
 * Move-only. */
class Tile {
 public:
  Tile() noexcept = default;
  Tile(const PointSet& set, uint32_t tile_size) {
    detail::check(fpo_tile_create(set.handle(), tile_size, &tile_), "fpo::Tile");
  }
  Tile(Tile&& other) noexcept : tile_(std::exchange(other.tile_, nullptr)) {}
  Tile& operator=(Tile other) noexcept {
    std::swap(tile_, other.tile_);
    return *this;
  }
  Tile(const Tile&) = delete;
  ~Tile() { fpo_tile_destroy(tile_); }

  uint32_t size() const noexcept { return fpo_tile_size(tile_); }
  size_t max_samples() const noexcept { return fpo_tile_max_samples(tile_); }

  PixelSamples<double> pixel(uint32_t px, uint32_t py) const {
    PixelSamples<double> s;
    detail::check(fpo_tile_pixel(tile_, px, py, &s.points, &s.indices, &s.count), "fpo::Tile::pixel");
    return s;
  }
  PixelSamples<float> pixel_f32(uint32_t px, uint32_t py) const {
    PixelSamples<float> s;
    detail::check(fpo_tile_pixel_f32(tile_, px, py, &s.points, &s.indices, &s.count), "fpo::Tile::pixel_f32");
    return s;
  }
  /* Pixel (px, py) with the tile's set shifted by (u, v); out is resized to
   * 2 * count, indices (if given) to count. */
  void pixel_shifted(uint32_t px, uint32_t py, double u, double v, std::vector<double>& out,
                     std::vector<uint32_t>* indices = nullptr) const {
    shifted(fpo_tile_pixel_shifted, px, py, u, v, out, indices);
  }
  void pixel_shifted(uint32_t px, uint32_t py, double u, double v, std::vector<float>& out,
                     std::vector<uint32_t>* indices = nullptr) const {
    shifted(fpo_tile_pixel_shifted_f32, px, py, u, v, out, indices);
  }

  fpo_tile* handle() const noexcept { return tile_; }

 private:
  template <class Fn, class T>
  void shifted(Fn fn, uint32_t px, uint32_t py, double u, double v, std::vector<T>& out,
               std::vector<uint32_t>* indices) const {
    const size_t cap = max_samples();
    out.resize(2 * cap);
    if (indices != nullptr) indices->resize(cap);
    size_t count = 0;
    detail::check(fn(tile_, px, py, u, v, out.data(), indices ? indices->data() : nullptr, cap, &count),
                  "fpo::Tile::pixel_shifted");
    out.resize(2 * count);
    if (indices != nullptr) indices->resize(count);
  }

  fpo_tile* tile_ = nullptr;
};

/* What a Sampler is built for (see fpo_sampler_options):
 * SamplerOptions(16).subset_count(4).seed(7). The defaults are those of
 * fpo_sampler_options_init(): n-rooks FPO sets with the stratum-keeping
 * shift in every dimension, an spp the store lacks rounded up. */
class SamplerOptions {
 public:
  explicit SamplerOptions(uint32_t spp) noexcept { fpo_sampler_options_init(&o_, spp); }
  SamplerOptions& subset_count(uint32_t count) noexcept { return o_.subset_count = count, *this; }
  SamplerOptions& seed_count(uint32_t count) noexcept { return o_.seed_count = count, *this; }
  [[deprecated("use subset_count")]] SamplerOptions& subsets(uint32_t count) noexcept { return subset_count(count); }
  [[deprecated("use seed_count")]] SamplerOptions& seeds(uint32_t count) noexcept { return seed_count(count); }
  SamplerOptions& seed(uint32_t seed) noexcept { return o_.seed = seed, *this; }
  /* The pointer is kept: the string must outlive the Sampler's creation. */
  SamplerOptions& method(const char* m) noexcept { return o_.method = m, *this; }
  /* FPO_STRATA_NONE, FPO_STRATA_PIXEL or FPO_STRATA_ALL (see fpo_sampler). */
  SamplerOptions& strata(int mode) noexcept { return o_.strata = mode, *this; }
  /* FPO_SCREEN_NONE (the default) or FPO_SCREEN_KEYS: the store's key tile,
   * blue-noise error across the screen (see fpo_sampler, "Screen-space keys"). */
  SamplerOptions& screen(int mode) noexcept { return o_.screen = mode, *this; }
  /* FPO_MISSING_SPP_ROUND_UP (the default), _PREFIX or _FAIL (see fpo_sampler). */
  SamplerOptions& missing_spp(int policy) noexcept { return o_.missing_spp = policy, *this; }
  /* FPO_MISSING_SPP_FAIL; false: back to the default, FPO_MISSING_SPP_ROUND_UP. */
  SamplerOptions& fail_on_missing_spp(bool on = true) noexcept {
    return o_.missing_spp = on ? FPO_MISSING_SPP_FAIL : FPO_MISSING_SPP_ROUND_UP, *this;
  }
  const fpo_sampler_options& get() const noexcept { return o_; }

 private:
  fpo_sampler_options o_;
};

/* 2D and 1D samples of any pixel and dimension (see fpo_sampler). Immutable:
 * one Sampler may serve every thread. Move-only. */
class Sampler {
 public:
  Sampler() noexcept = default;
  Sampler(const Store& store, const SamplerOptions& options) {
    fpo_store* s = store.handle();
    const int rc = fpo_sampler_create(s, &options.get(), &sampler_);
    detail::check(rc, "fpo::Sampler", s != nullptr ? fpo_store_errmsg(s) : "the store is closed");
  }
  Sampler(Sampler&& other) noexcept : sampler_(std::exchange(other.sampler_, nullptr)) {}
  Sampler& operator=(Sampler other) noexcept {
    std::swap(sampler_, other.sampler_);
    return *this;
  }
  Sampler(const Sampler&) = delete;
  ~Sampler() { fpo_sampler_destroy(sampler_); }

  /* Sample `index` (< spp()) of pixel (px, py) in dimension dim, of frame
   * `frame` (fpo_sampler_sample_2d_frame: it changes screen-key samples
   * only; frame 0 is fpo_sampler_sample_2d). */
  std::pair<float, float> sample_2d(uint32_t px, uint32_t py, uint32_t index, uint32_t dim, uint32_t frame = 0) const {
    float xy[2] = {0.0f, 0.0f};
    detail::check(fpo_sampler_sample_2d_frame(sampler_, px, py, index, dim, frame, xy), "fpo::Sampler::sample_2d");
    return {xy[0], xy[1]};
  }
  float sample_1d(uint32_t px, uint32_t py, uint32_t index, uint32_t dim, uint32_t frame = 0) const {
    float x = 0.0f;
    detail::check(fpo_sampler_sample_1d_frame(sampler_, px, py, index, dim, frame, &x), "fpo::Sampler::sample_1d");
    return x;
  }

  fpo_sampler_info info() const {
    fpo_sampler_info i{};
    detail::check(fpo_sampler_get_info(sampler_, &i), "fpo::Sampler::info");
    return i;
  }
  /* The samples per pixel it takes: the spp asked for, or the stored size
   * it was rounded up to (FPO_MISSING_SPP_ROUND_UP). */
  uint32_t spp() const { return info().spp; }
  /* True when the store lacked sets of the spp asked for and the sampler
   * takes more samples, spp() > the requested spp. */
  bool rounded_up() const { return info().spp != info().requested_spp; }
  /* True when the store lacked sets of spp points and a prefix of larger
   * sets is served (FPO_SAMPLE_FLAG_PREFIX). */
  bool serves_prefix() const { return (info().flags & FPO_SAMPLE_FLAG_PREFIX) != 0; }
  /* True when that prefix is of sets in a stored nested order, so a
   * well-spaced spp-set (FPO_SAMPLE_FLAG_NESTED). */
  bool serves_nested_prefix() const { return (info().flags & FPO_SAMPLE_FLAG_NESTED) != 0; }
  /* The key tile's side T with screen keys (FPO_SAMPLE_FLAG_SCREEN), else 0. */
  uint32_t screen_tile() const { return info().screen_tile; }

  /* The table (fpo/sample.h layout, entry 0), owned by the sampler. */
  std::pair<const float*, size_t> table() const {
    std::pair<const float*, size_t> t{nullptr, 0};
    detail::check(fpo_sampler_table(sampler_, &t.first, &t.second), "fpo::Sampler::table");
    return t;
  }

  fpo_sampler* handle() const noexcept { return sampler_; }

 private:
  fpo_sampler* sampler_ = nullptr;
};

/* pbrt-v4's sampler flow over a Sampler: start_pixel_sample(), then
 * get_1d() / get_2d() in the order the renderer consumes dimensions, each
 * call taking the next dimension. get_pixel_2d() is the image-plane sample:
 * a reserved dimension (kPixelDimension) that does not move the counter, so
 * the film position is the same whatever was drawn before it. The samples
 * are the Sampler's (fpo/sample.h computed inline: no C call per sample).
 * A renderer that draws the indices of one pixel in turn (pbrt's loop) pays
 * the per-dimension hashing once per pixel: the first kCachedDimensions
 * dimensions and the pixel dimension keep their fpo_sample_dim_state until
 * start_pixel_sample() names another pixel; later dimensions are derived
 * per call. The same bits either way. Cheap to copy (about 1.2 KiB); one
 * per thread; the Sampler must outlive it. */
// The sample path inline, the once-per-pixel derivation out of line.
#if defined(__GNUC__)
#define FPO_HPP_INLINE inline __attribute__((always_inline))
#define FPO_HPP_NOINLINE __attribute__((noinline))
#else
#define FPO_HPP_INLINE inline
#define FPO_HPP_NOINLINE
#endif

class PixelSampler {
 public:
  static constexpr uint32_t kPixelDimension = FPO_SAMPLE_PIXEL_DIM;
  static constexpr uint32_t kCachedDimensions = 16;

  explicit PixelSampler(const Sampler& sampler) {
    const auto t = sampler.table();
    table_ = t.first;
    entry_ = fpo_sample_entry_at(table_, 0);
    seed_key_ = fpo_sample_seed_key(sampler.info().seed);
    strata_all_ = (entry_.flags & FPO_SAMPLE_FLAG_STRATA_ALL) != 0;
    strata_pixel_ = (entry_.flags & FPO_SAMPLE_FLAG_STRATA) != 0;
    screen_ = (entry_.flags & FPO_SAMPLE_FLAG_SCREEN) != 0;
    look_key_ = fpo_sample_screen_look_key(seed_key_);
    set_frame(0);
  }

  /* The frame the next samples are of (0 until set): with screen keys each
   * frame has its own tile moves (fpo_sampler_sample_2d_frame), so
   * accumulated frames average independent blue-noise errors. Forgets the
   * cached pixel. */
  void set_frame(uint32_t frame) noexcept {
    frame_key_ = fpo_sample_screen_frame_key(seed_key_, frame);
    valid_ = kNoPixel;
  }

  /* index < samples_per_pixel(), unchecked (like operator[]): a larger
   * index still returns at once, with the sample of the index that
   * fpo/sample.h's permute folds it to, never reading outside the table. */
  FPO_HPP_INLINE void start_pixel_sample(uint32_t px, uint32_t py, uint32_t index, uint32_t dim = 0) noexcept {
    if (px != px_ || py != py_ || valid_ == kNoPixel) new_pixel(px, py);
    index_ = index;
    dim_ = dim;
  }
  FPO_HPP_INLINE float get_1d() noexcept {
    if (screen_) return sample(state(dim_++), false).first;  // the x of the 2D sample (sample.h)
    return fpo_sample_1d_state(entry_, &state(dim_++), index_);
  }
  FPO_HPP_INLINE std::pair<float, float> get_2d() noexcept { return sample(state(dim_++), strata_all_); }
  /* With strata (SamplerOptions::strata) the film positions of a pixel are
   * n-rooks. */
  FPO_HPP_INLINE std::pair<float, float> get_pixel_2d() noexcept {
    return sample(state(kPixelDimension), strata_pixel_);
  }

  uint32_t samples_per_pixel() const noexcept { return entry_.spp; }
  /* The dimension the next get_1d() / get_2d() uses. */
  uint32_t dimension() const noexcept { return dim_; }

 private:
  // valid_ bit d: slots_[d] holds dimension d of the current pixel; bit
  // kCachedDimensions: the pixel dimension's slot. kNoPixel: no pixel yet.
  static constexpr uint32_t kPixelSlot = kCachedDimensions;
  static constexpr uint32_t kNoPixel = 0xffffffffu;

  FPO_HPP_NOINLINE void new_pixel(uint32_t px, uint32_t py) noexcept {
    px_ = px;
    py_ = py;
    pixel_key_ = fpo_sample_pixel_key_seeded(seed_key_, px, py);
    valid_ = 0;
  }
  FPO_HPP_INLINE const fpo_sample_dim_state& state(uint32_t dim) noexcept {
    const uint32_t slot = dim < kCachedDimensions ? dim : dim == kPixelDimension ? kPixelSlot : kPixelSlot + 1;
    if (slot > kPixelSlot || !(valid_ >> slot & 1u)) fill(slot, dim);
    return slots_[slot];
  }
  FPO_HPP_NOINLINE void fill(uint32_t slot, uint32_t dim) noexcept {
    const uint32_t h = fpo_sample_dim_key(pixel_key_, dim);
    slots_[slot] = screen_ ? fpo_sample_screen_state_of(table_, entry_, h, look_key_, frame_key_, px_, py_, dim)
                           : fpo_sample_dim_state_of(entry_, h);
    if (slot <= kPixelSlot) valid_ |= 1u << slot;
  }
  FPO_HPP_INLINE std::pair<float, float> sample(const fpo_sample_dim_state& d, bool strata) const noexcept {
    float xy[2];
    if (screen_)
      fpo_sample_2d_screen_state(table_, entry_, &d, index_, xy);
    else if (strata)
      fpo_sample_2d_strata_state(table_, entry_, &d, index_, xy);
    else
      fpo_sample_2d_state(table_, entry_, &d, index_, xy);
    return {xy[0], xy[1]};
  }

  const float* table_ = nullptr;
  fpo_sample_entry entry_{};
  uint32_t seed_key_ = 0, pixel_key_ = 0, index_ = 0, dim_ = 0;
  uint32_t look_key_ = 0, frame_key_ = 0;  // screen keys: fpo_sample_screen_look_key / _frame_key
  uint32_t px_ = 0, py_ = 0, valid_ = kNoPixel;
  bool strata_all_ = false, strata_pixel_ = false, screen_ = false;
  // Dimensions 0 .. kCachedDimensions-1, the pixel dimension, one scratch slot.
  fpo_sample_dim_state slots_[kCachedDimensions + 2] = {};
};

#undef FPO_HPP_INLINE
#undef FPO_HPP_NOINLINE

/* Toroidal shift of n points (see fpo_shift); out may equal in. */
inline void shift(const double* in, size_t n, double u, double v, double* out) {
  detail::check(fpo_shift(in, n, u, v, out), "fpo::shift");
}
inline void shift(const double* in, size_t n, double u, double v, float* out) {
  detail::check(fpo_shift_f32(in, n, u, v, out), "fpo::shift");
}
/* The same for a whole set; out is resized to 2 * set.size(). */
inline void shift(const PointSet& set, double u, double v, std::vector<double>& out) {
  out.resize(2 * set.size());
  shift(set.data(), set.size(), u, v, out.data());
}
inline void shift(const PointSet& set, double u, double v, std::vector<float>& out) {
  out.resize(2 * set.size());
  shift(set.data(), set.size(), u, v, out.data());
}

/* The documented hash and per-pixel offset (see fpo_hash, fpo_pixel_offset). */
inline uint64_t hash(uint32_t px, uint32_t py, uint32_t dim, uint64_t seed) noexcept {
  return fpo_hash(px, py, dim, seed);
}
inline std::pair<double, double> pixel_offset(uint32_t px, uint32_t py, uint32_t dim, uint64_t seed) noexcept {
  std::pair<double, double> uv{0.0, 0.0};
  fpo_pixel_offset(px, py, dim, seed, &uv.first, &uv.second);
  return uv;
}

/* Exact mindist statistics of n >= 2 points (see fpo_measure). */
inline Quality measure(const double* points, size_t n) {
  Quality q{};
  detail::check(fpo_measure(points, n, &q, nullptr), "fpo::measure");
  return q;
}
/* The same, also filling local_mindist (resized to n). */
inline Quality measure(const double* points, size_t n, std::vector<double>& local_mindist) {
  local_mindist.resize(n);
  Quality q{};
  detail::check(fpo_measure(points, n, &q, local_mindist.data()), "fpo::measure");
  return q;
}
inline Quality measure(const PointSet& set) { return measure(set.data(), set.size()); }

inline double d_max(size_t n) noexcept { return fpo_d_max(n); }

inline const char* version() noexcept { return fpo_version(); }

}  // namespace fpo

#endif /* FPO_FPO_HPP */
