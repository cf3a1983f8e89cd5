// SPDX-License-Identifier: GPL-3.0-or-later
// Min-conflicts tabu search: visit the conflicted points in index order
// (round robin), give each the swap that removes the most conflicts, even
// when that is none or negative, and forbid a point to return to the subset
// it just left for a while, unless that reaches fewer conflicts than ever.
//
// The search needs only the labels and counts of close pairs, so it runs on
// its own copy of the labels with the points' neighbour lists (a conflict
// count is a prefix scan of a list), and hands its swaps to the labelling,
// in order, only when it succeeds: most of a refinement's searches are the
// last, failing one, which then costs no nearest-neighbour bookkeeping.
#include "partition/conflict_repair.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>
#include <vector>

namespace fpo::gen {

namespace {

// The set of conflicted points as a bitset: the next one at or after an
// index is a word scan.
class PointSet {
 public:
  explicit PointSet(std::size_t n) : words_((n + 63) / 64, 0) {}
  void insert(std::uint32_t x) { words_[x / 64] |= std::uint64_t{1} << (x % 64); }
  void erase(std::uint32_t x) { words_[x / 64] &= ~(std::uint64_t{1} << (x % 64)); }
  // The smallest member >= from, else the smallest member (kNoPoint: none).
  std::uint32_t next_cyclic(std::uint32_t from) const {
    const std::uint32_t found = next_from(from);
    return found != kNoPoint ? found : next_from(0);
  }

 private:
  std::uint32_t next_from(std::uint32_t from) const {
    std::size_t w = from / 64;
    if (w >= words_.size()) return kNoPoint;
    std::uint64_t bits = words_[w] & (~std::uint64_t{0} << (from % 64));
    while (bits == 0) {
      if (++w == words_.size()) return kNoPoint;
      bits = words_[w];
    }
    return static_cast<std::uint32_t>(w * 64 + static_cast<std::size_t>(__builtin_ctzll(bits)));
  }
  std::vector<std::uint64_t> words_;
};

class ConflictRepair {
 public:
  ConflictRepair(const SubsetLabelling& state, const NeighbourLists& near, double threshold2)
      : near_(near),
        threshold2_(threshold2),
        label_(state.labels()),
        subsets_(state.subsets()),
        conflicts_of_(label_.size()),
        conflicted_(label_.size()),
        left_(label_.size(), kNoPoint),
        tabu_until_(label_.size(), 0),
        closer_(label_.size() * subsets_, 0) {
    // The labelling's own radius query keeps d2 <= sqrt(threshold2)^2 as
    // well as d2 < threshold2 when it lists conflicts (adjust_near): the
    // same bound here, so that the counts move exactly as they did.
    const double radius = std::sqrt(threshold2);
    listed2_ = radius * radius;
    for (std::uint32_t x = 0; x < label_.size(); ++x)
      for (const auto& neighbour : near_.of(x)) {
        if (!(neighbour.distance2 < threshold2_)) break;
        ++closer_[x * subsets_ + label_[neighbour.index]];
      }
    for (std::uint32_t x = 0; x < label_.size(); ++x) {
      conflicts_of_[x] = closer_[x * subsets_ + label_[x]];
      total_ += conflicts_of_[x];
      if (conflicts_of_[x] > 0) conflicted_.insert(x);
    }
    total_ /= 2;
  }

  bool run(double swap_radius, std::uint64_t budget) {
    const double swap2 = swap_radius * swap_radius;
    std::int64_t fewest = total_;
    std::uint32_t cursor = 0;
    for (std::uint64_t step = 1; step <= budget && total_ > 0; ++step) {
      const std::uint32_t p = conflicted_.next_cyclic(cursor);
      if (p == kNoPoint) break;  // only if the counts disagreed with total_
      cursor = p + 1;
      const std::uint32_t a = label_[p];
      const std::uint32_t* p_in = &closer_[p * subsets_];  // p's conflicts in each subset
      std::int64_t best_change = std::numeric_limits<std::int64_t>::max();
      std::uint32_t best_r = kNoPoint;
      // The winner is the least (change, r), whatever the visiting order.
      for (const auto& neighbour : near_.of(p)) {
        const double d2 = neighbour.distance2;
        if (!(d2 <= swap2)) break;
        const std::uint32_t r = neighbour.index;
        const std::uint32_t b = label_[r];
        if (b == a) continue;
        // r is leaving b.
        const bool close = d2 < threshold2_;
        const std::int64_t p_after = std::int64_t{p_in[b]} - (close ? 1 : 0);
        const std::int64_t bound = p_after - std::int64_t{conflicts_of_[p]} - std::int64_t{conflicts_of_[r]};
        if (bound > best_change || (bound == best_change && r > best_r)) continue;  // cannot win
        const bool tabu = (left_[p] == b && tabu_until_[p] > step) || (left_[r] == a && tabu_until_[r] > step);
        // r's conflicts in a once p has left it.
        const std::int64_t change = bound + std::int64_t{closer_[r * subsets_ + a]} - (close ? 1 : 0);
        if (tabu && total_ + change >= fewest) continue;
        if (change < best_change || (change == best_change && r < best_r)) {
          best_change = change;
          best_r = r;
        }
      }
      if (best_r == kNoPoint) continue;
      exchange(p, best_r);
      // Tenures vary a little with the step, so that cycles do not lock in.
      left_[p] = a;
      tabu_until_[p] = step + 10 + step % 7;
      left_[best_r] = label_[p];
      tabu_until_[best_r] = step + 10 + step % 5;
      fewest = std::min(fewest, total_);
    }
    return total_ == 0;
  }

  const std::vector<std::pair<std::uint32_t, std::uint32_t>>& swaps() const { return swaps_; }

 private:
  // Swaps p and r, updating the conflict counts of both and of the points
  // they leave and join.
  void exchange(std::uint32_t p, std::uint32_t r) {
    const std::uint32_t a = label_[p], b = label_[r];
    label_[p] = b;
    label_[r] = a;
    swaps_.emplace_back(p, r);
    leave_and_join(p, r, a, b);
    leave_and_join(r, p, b, a);
    set_conflicts(p, closer_[p * subsets_ + b]);
    set_conflicts(r, closer_[r * subsets_ + a]);
  }

  // Point e moves from subset `from` to `to` (and `other`, its partner in
  // the swap, the other way): e's neighbours count it in `to` now, and those
  // of `from` lose a conflict, those of `to` gain one. (The labelling's own
  // radius query, which the conflict updates reproduce, also drops points
  // beyond sqrt(threshold2)^2; the lists are sorted, so those come last.)
  void leave_and_join(std::uint32_t e, std::uint32_t other, std::uint32_t from, std::uint32_t to) {
    for (const auto& neighbour : near_.of(e)) {
      if (!(neighbour.distance2 < threshold2_)) break;
      const std::uint32_t x = neighbour.index;
      std::uint32_t* counts = &closer_[x * subsets_];
      --counts[from];
      ++counts[to];
      if (x == other || !(neighbour.distance2 <= listed2_)) continue;
      const std::uint32_t l = label_[x];  // not a swapped point: as before the swap
      const int change = l == from ? -1 : l == to ? +1 : 0;
      if (change == 0) continue;
      set_conflicts(x, static_cast<std::uint32_t>(static_cast<int>(conflicts_of_[x]) + change));
      total_ += change;
    }
  }

  void set_conflicts(std::uint32_t x, std::uint32_t count) {
    conflicts_of_[x] = count;
    if (count > 0)
      conflicted_.insert(x);
    else
      conflicted_.erase(x);
  }

  const NeighbourLists& near_;
  double threshold2_;
  double listed2_;
  std::vector<std::uint32_t> label_;
  std::uint32_t subsets_;
  std::vector<std::uint32_t> conflicts_of_;  // same-subset points closer than the threshold
  PointSet conflicted_;                      // the points with conflicts
  std::int64_t total_ = 0;                   // conflicting pairs
  std::vector<std::uint32_t> left_;          // the subset each point left last
  std::vector<std::uint64_t> tabu_until_;    // ... and until when it may not return
  // [x * subsets_ + j]: the points of subset j other than x closer than the
  // threshold to x.
  std::vector<std::uint32_t> closer_;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> swaps_;  // made, in order
};

}  // namespace

bool repair_conflicts(SubsetLabelling& state, const NeighbourLists& near, double threshold2, double swap_radius,
                      std::uint64_t budget) {
  if (threshold2 > near.radius2() || swap_radius * swap_radius > near.radius2())
    throw std::invalid_argument("repair_conflicts: the neighbour lists are shorter than the radii");
  ConflictRepair repair(state, near, threshold2);
  if (!repair.run(swap_radius, budget)) return false;
  for (const auto& [p, r] : repair.swaps()) state.swap(p, r);
  return true;
}

}  // namespace fpo::gen
