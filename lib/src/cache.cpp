// SPDX-License-Identifier: MIT
// The decoded-set cache (see cache.h and fpo.h).
#include "cache.h"

#include <functional>
#include <string_view>

#include "set.h"

namespace fpo::internal {

CacheKey::CacheKey(const fpo_query& q)
    : n(q.n),
      k(q.subset_count == 0 ? 1 : q.subset_count),
      seed_index(q.seed_index),
      missing_n(q.missing_n),
      any_method(q.method == nullptr),
      // The partition method means nothing for the plain set.
      best_partition(q.partition_method == nullptr || k == 1) {
  if (!any_method) method = q.method;
  if (!best_partition) partition_method = q.partition_method;
  nested = q.nested != 0;
  best_order = !nested || q.order_method == nullptr;
  if (!best_order) order_method = q.order_method;
}

bool CacheKey::operator==(const CacheKey& o) const noexcept {
  return n == o.n && k == o.k && seed_index == o.seed_index && missing_n == o.missing_n && any_method == o.any_method &&
         best_partition == o.best_partition && method == o.method && partition_method == o.partition_method &&
         nested == o.nested && best_order == o.best_order && order_method == o.order_method;
}

size_t CacheKeyHash::operator()(const CacheKey& key) const noexcept {
  uint64_t h = (uint64_t{key.n} << 32 | key.seed_index) * 0x9e3779b97f4a7c15ULL;
  h ^= (uint64_t{key.k} << 8 | static_cast<uint64_t>(key.missing_n & 0xf) << 2 | uint64_t{key.any_method} << 1 |
        uint64_t{key.best_partition}) +
       (h >> 29);
  if (!key.any_method) h ^= std::hash<std::string_view>{}(key.method) + (h << 6);
  if (!key.best_partition) h ^= std::hash<std::string_view>{}(key.partition_method) + (h << 6);
  if (key.nested) h ^= std::hash<std::string_view>{}(key.order_method) + 0x51ed27 + (h << 6) + uint64_t{key.best_order};
  return static_cast<size_t>(h);
}

SetCache::~SetCache() {
  for (Entry& e : lru_) fpo_set_release(e.set);
}

fpo_set* SetCache::find(const CacheKey& key) noexcept {
  try {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = index_.find(key);
    if (it == index_.end()) return nullptr;
    lru_.splice(lru_.begin(), lru_, it->second);  // now the most recent
    ++hits_;
    return fpo_set_retain(it->second->set);
  } catch (...) {  // only the lock can throw
    return nullptr;
  }
}

void SetCache::insert(const CacheKey& key, fpo_set* set) noexcept {
  try {
    std::lock_guard<std::mutex> lock(mutex_);
    ++misses_;
    const size_t bytes = set->bytes();
    // Another thread may have cached the same key meanwhile: keep that one.
    if (bytes > limit_ || index_.count(key) != 0) return;
    evict_to(limit_ - bytes);
    lru_.push_front(Entry{key, set, bytes});
    try {
      index_.emplace(key, lru_.begin());
    } catch (...) {
      lru_.pop_front();
      throw;
    }
    bytes_ += bytes;
    fpo_set_retain(set);
  } catch (...) {
    // Out of memory while caching: the set is simply not kept.
  }
}

void SetCache::evict_to(size_t limit) {
  while (bytes_ > limit && !lru_.empty()) {
    Entry& last = lru_.back();
    bytes_ -= last.bytes;
    index_.erase(last.key);
    fpo_set_release(last.set);
    lru_.pop_back();
    ++evictions_;
  }
}

void SetCache::set_limit(size_t limit) noexcept {
  try {
    std::lock_guard<std::mutex> lock(mutex_);
    limit_ = limit;
    evict_to(limit);
  } catch (...) {
  }
}

fpo_cache_stats SetCache::stats() const noexcept {
  fpo_cache_stats s{};
  try {
    std::lock_guard<std::mutex> lock(mutex_);
    s.hits = hits_;
    s.misses = misses_;
    s.evictions = evictions_;
    s.sets = lru_.size();
    s.bytes = bytes_;
    s.limit = limit_;
  } catch (...) {
  }
  return s;
}

}  // namespace fpo::internal
