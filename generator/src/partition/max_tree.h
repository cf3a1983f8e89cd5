// SPDX-License-Identifier: GPL-3.0-or-later
// The largest of n changing values in O(log n) per change: a tournament tree.
// Ties go to the lowest index, so the partitioners stay deterministic.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

namespace fpo::gen {

class MaxTree {
 public:
  static constexpr double kAbsent = -std::numeric_limits<double>::infinity();

  explicit MaxTree(std::size_t n) : leaves_(1) {
    while (leaves_ < n) leaves_ *= 2;
    nodes_.resize(2 * leaves_);
    for (std::size_t i = 0; i < leaves_; ++i) nodes_[leaves_ + i] = {kAbsent, static_cast<std::uint32_t>(i)};
    for (std::size_t node = leaves_ - 1; node >= 1; --node)
      nodes_[node] = better(nodes_[2 * node], nodes_[2 * node + 1]);
  }

  void set(std::uint32_t index, double value) {
    std::size_t node = leaves_ + index;
    nodes_[node].value = value;
    // Climb while the winner changes; above an unchanged node nothing can.
    for (node /= 2; node >= 1; node /= 2) {
      const Entry winner = better(nodes_[2 * node], nodes_[2 * node + 1]);
      if (winner.value == nodes_[node].value && winner.index == nodes_[node].index) break;
      nodes_[node] = winner;
    }
  }
  double value(std::uint32_t index) const { return nodes_[leaves_ + index].value; }

  // The index of the largest value (kAbsent values only if all are absent).
  std::uint32_t top() const { return nodes_[1].index; }
  double top_value() const { return nodes_[1].value; }

 private:
  struct Entry {
    double value;
    std::uint32_t index;
  };
  // a holds the lower indices, so ties keep it.
  static Entry better(const Entry& a, const Entry& b) { return b.value > a.value ? b : a; }

  std::size_t leaves_;
  std::vector<Entry> nodes_;  // 1 is the root; leaves from leaves_
};

}  // namespace fpo::gen
