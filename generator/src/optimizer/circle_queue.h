// SPDX-License-Identifier: GPL-3.0-or-later
// The circle queue every back-end keeps for the global search: a max-heap of
// face circles {radius^2, stamp, face}, where a stamp names one incarnation
// of a face (the face is renewed in place by removals and insertions). An
// entry is live while its face is alive and carries the same stamp; dead
// entries are discarded when they surface, and dropped in bulk once the
// queue outgrows its live entries several times over.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace fpo::gen {

// Max-heap order of circle queue entries: by radius, equal radii by the
// older stamp first, so the order never depends on memory addresses
// (determinism) and every back-end picks the same circle. Stamps are unique,
// so the order is total: the top does not depend on the heap's layout (nor
// on when dead entries are dropped).
struct QueueOrder {
  template <class Entry>
  bool operator()(const Entry& a, const Entry& b) const {
    if (a.radius2 != b.radius2) return a.radius2 < b.radius2;
    return a.stamp > b.stamp;
  }
};

template <class Face>
struct CircleEntry {
  double radius2;
  std::uint64_t stamp;
  Face face;
};

template <class Face>
class CircleQueue {
 public:
  using Entry = CircleEntry<Face>;

  bool empty() const { return heap_.empty(); }
  std::size_t size() const { return heap_.size(); }
  const std::vector<Entry>& entries() const { return heap_; }

  void clear() { heap_.clear(); }
  void release() {
    heap_.clear();
    heap_.shrink_to_fit();
  }
  void push(double radius2, std::uint64_t stamp, Face face) {
    heap_.push_back({radius2, stamp, face});
    std::push_heap(heap_.begin(), heap_.end(), QueueOrder());
  }
  // A rebuild: add() every entry, then heapify().
  void add(double radius2, std::uint64_t stamp, Face face) { heap_.push_back({radius2, stamp, face}); }
  void heapify() {
    std::make_heap(heap_.begin(), heap_.end(), QueueOrder());
    heapified_size_ = heap_.size();
  }
  // The size after the last heapify() (a rebuild, refill or drop).
  std::size_t heapified_size() const { return heapified_size_; }

  // The largest live circle, or null if no entry is live. Dead entries on
  // top are popped (and counted in stale_pops). `live_bound`: how many
  // entries can be live at once (a back-end that queues every face: its
  // face count; the flat one, which queues the largest circles only:
  // heapified_size()); dead entries are dropped once the queue exceeds
  // kGrowth times that (amortized O(1) an entry), plus some slack.
  template <class IsLive>
  const Entry* top(IsLive is_live, std::uint64_t& stale_pops, std::size_t live_bound) {
    if (heap_.size() > kGrowth * live_bound + kSlack) {
      heap_.erase(std::remove_if(heap_.begin(), heap_.end(), [&](const Entry& e) { return !is_live(e); }), heap_.end());
      heapify();
    }
    while (!heap_.empty() && !is_live(heap_.front())) {
      std::pop_heap(heap_.begin(), heap_.end(), QueueOrder());
      heap_.pop_back();
      ++stale_pops;
    }
    return heap_.empty() ? nullptr : &heap_.front();
  }

 private:
  static constexpr std::size_t kGrowth = 4;
  static constexpr std::size_t kSlack = 1024;
  std::vector<Entry> heap_;
  std::size_t heapified_size_ = 0;
};

}  // namespace fpo::gen
