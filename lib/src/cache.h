// SPDX-License-Identifier: MIT
// A store's cache of decoded sets: bounded by bytes, least recently used out.
#ifndef FPO_SRC_CACHE_H
#define FPO_SRC_CACHE_H

#include <cstddef>
#include <cstdint>
#include <list>
#include <mutex>
#include <string>
#include <unordered_map>

#include "fpo/fpo.h"

namespace fpo::internal {

// A lookup's arguments. Method strings up to 15 bytes fit std::string's
// small buffer, so building a key for a hit allocates nothing.
struct CacheKey {
  uint32_t n = 0, k = 1, seed_index = 0;
  int missing_n = FPO_MISSING_N_FAIL;
  bool any_method = true, best_partition = true;
  bool nested = false, best_order = true;
  std::string method, partition_method, order_method;

  explicit CacheKey(const fpo_query& q);
  bool operator==(const CacheKey& o) const noexcept;
};

struct CacheKeyHash {
  size_t operator()(const CacheKey& key) const noexcept;
};

// Thread-safe: one mutex guards everything, held only for map and list
// operations (never during SQLite work). The cache holds one reference to
// each set it keeps.
class SetCache {
 public:
  explicit SetCache(size_t limit) : limit_(limit) {}
  ~SetCache();
  SetCache(const SetCache&) = delete;
  SetCache& operator=(const SetCache&) = delete;

  // A new reference to the cached set of `key`, or NULL (a miss).
  fpo_set* find(const CacheKey& key) noexcept;

  // Records a miss and keeps `set` (taking a reference) if it fits. Failing
  // to cache is not an error: the caller's reference stays valid either way.
  void insert(const CacheKey& key, fpo_set* set) noexcept;

  void set_limit(size_t limit) noexcept;
  fpo_cache_stats stats() const noexcept;

 private:
  struct Entry {
    CacheKey key;
    fpo_set* set;
    size_t bytes;
  };
  using List = std::list<Entry>;  // front: most recently used

  void evict_to(size_t limit);  // mutex_ held

  mutable std::mutex mutex_;
  List lru_;
  std::unordered_map<CacheKey, List::iterator, CacheKeyHash> index_;
  size_t limit_;
  size_t bytes_ = 0;
  uint64_t hits_ = 0, misses_ = 0, evictions_ = 0;
};

}  // namespace fpo::internal

#endif  // FPO_SRC_CACHE_H
