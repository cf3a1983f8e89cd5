// SPDX-License-Identifier: GPL-3.0-or-later
// Min-conflicts tabu search: visit the conflicted points in index order
// (round robin), give each the swap that removes the most conflicts, even
// when that is none or negative, and forbid a point to return to the subset
// it just left for a while, unless that reaches fewer conflicts than ever.
#include "partition/conflict_repair.h"

#include <limits>
#include <set>

namespace fpo::gen {

namespace {

class ConflictRepair {
 public:
  ConflictRepair(SubsetLabelling& state, const TorusGrid& all, double threshold2)
      : state_(state),
        all_(all),
        threshold2_(threshold2),
        conflicts_of_(state.labels().size()),
        left_(state.labels().size(), kNoPoint),
        tabu_until_(state.labels().size(), 0),
        p_in_(state.subsets()),
        counted_at_(state.subsets(), 0) {
    for (std::uint32_t x = 0; x < conflicts_of_.size(); ++x) {
      conflicts_of_[x] = state_.count_closer(state_.label(x), x, threshold2_);
      total_ += conflicts_of_[x];
      if (conflicts_of_[x] > 0) conflicted_.insert(x);
    }
    total_ /= 2;
  }

  bool run(double swap_radius, std::uint64_t budget) {
    std::int64_t fewest = total_;
    std::uint32_t cursor = 0;
    for (std::uint64_t step = 1; step <= budget && total_ > 0; ++step) {
      auto next = conflicted_.lower_bound(cursor);
      if (next == conflicted_.end()) next = conflicted_.begin();
      const std::uint32_t p = *next;
      cursor = p + 1;
      const std::uint32_t a = state_.label(p);
      std::int64_t best_change = std::numeric_limits<std::int64_t>::max();
      std::uint32_t best_r = kNoPoint;
      ++visit_;
      all_.for_each_near(state_.point(p), swap_radius, [&](std::uint32_t r, double d2) {
        const std::uint32_t b = state_.label(r);
        if (b == a) return;
        // p's conflicts in b, counted once per subset; r is leaving b.
        if (counted_at_[b] != visit_) {
          counted_at_[b] = visit_;
          p_in_[b] = state_.count_closer(b, p, threshold2_);
        }
        const std::int64_t p_after = std::int64_t{p_in_[b]} - (d2 < threshold2_ ? 1 : 0);
        const std::int64_t bound = p_after - std::int64_t{conflicts_of_[p]} - std::int64_t{conflicts_of_[r]};
        if (bound > best_change || (bound == best_change && r > best_r)) return;  // cannot win
        const bool tabu = (left_[p] == b && tabu_until_[p] > step) || (left_[r] == a && tabu_until_[r] > step);
        const std::int64_t change = bound + std::int64_t{state_.count_closer(a, r, threshold2_, p)};
        if (tabu && total_ + change >= fewest) return;
        if (change < best_change || (change == best_change && r < best_r)) {
          best_change = change;
          best_r = r;
        }
      });
      if (best_r == kNoPoint) continue;
      exchange(p, best_r);
      // Tenures vary a little with the step, so that cycles do not lock in.
      left_[p] = a;
      tabu_until_[p] = step + 10 + step % 7;
      left_[best_r] = state_.label(p);
      tabu_until_[best_r] = step + 10 + step % 5;
      fewest = std::min(fewest, total_);
    }
    return total_ == 0;
  }

 private:
  // Swaps p and r, updating the conflict counts of both and of the points
  // they leave and join.
  void exchange(std::uint32_t p, std::uint32_t r) {
    const std::uint32_t a = state_.label(p), b = state_.label(r);
    adjust_near(a, p, -1);
    adjust_near(b, r, -1);
    state_.swap(p, r);
    adjust_near(b, p, +1);
    adjust_near(a, r, +1);
    set_conflicts(p, state_.count_closer(b, p, threshold2_));
    set_conflicts(r, state_.count_closer(a, r, threshold2_));
  }

  void adjust_near(std::uint32_t j, std::uint32_t e, int change) {
    state_.for_each_closer(j, e, threshold2_, [&](std::uint32_t x) {
      set_conflicts(x, static_cast<std::uint32_t>(static_cast<int>(conflicts_of_[x]) + change));
      total_ += change;
    });
  }

  void set_conflicts(std::uint32_t x, std::uint32_t count) {
    conflicts_of_[x] = count;
    if (count > 0)
      conflicted_.insert(x);
    else
      conflicted_.erase(x);
  }

  SubsetLabelling& state_;
  const TorusGrid& all_;
  double threshold2_;
  std::vector<std::uint32_t> conflicts_of_;  // same-subset points closer than the threshold
  std::set<std::uint32_t> conflicted_;       // the points with conflicts
  std::int64_t total_ = 0;                   // conflicting pairs
  std::vector<std::uint32_t> left_;          // the subset each point left last
  std::vector<std::uint64_t> tabu_until_;    // ... and until when it may not return
  std::vector<std::uint32_t> p_in_;          // per subset: the visited point's conflicts there
  std::vector<std::uint64_t> counted_at_;    // ... valid while equal to visit_
  std::uint64_t visit_ = 0;
};

}  // namespace

bool repair_conflicts(SubsetLabelling& state, const TorusGrid& all, double threshold2, double swap_radius,
                      std::uint64_t budget) {
  ConflictRepair repair(state, all, threshold2);
  return repair.run(swap_radius, budget);
}

}  // namespace fpo::gen
