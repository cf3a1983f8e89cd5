// SPDX-License-Identifier: GPL-3.0-or-later
// Nested (progressive) orders of a point set: permutations whose every
// power-of-two prefix is itself a well-spaced set, for renderers that take
// the first m samples. docs/progressive.md describes the methods and their
// measured quality.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "partition/partition.h"
#include "torus/point.h"

namespace fpo::gen {

enum class OrderMethod {
  Greedy,       // farthest-point sampling: each next point the farthest from those before it
  Halving,      // recursive halving: each power-of-two prefix the best half of the next
  Progressive,  // halving, then the points themselves move (a new set; fpo generate --progressive)
};

// "greedy", "halving", "progressive": the stored method names.
const char* order_method_name(OrderMethod method);
// The inverse; throws std::invalid_argument naming the known methods.
OrderMethod parse_order_method(const std::string& name);

// The prefix sizes a nested order is built for and measured at, ascending:
// every power of two up to n, and n itself. Level l of an order is the
// positions [sizes[l-1], sizes[l]) (level 0 is position 0).
std::vector<std::uint32_t> prefix_sizes(std::uint32_t n);

// Farthest-point sampling from point `first`: position i holds the point
// farthest from positions 0..i-1 (ties to the lower index). O(n log n).
Permutation order_greedy(const PointList& points, std::uint32_t first = 0);

// Recursive halving: the prefix of 2^j points is the best of the halves that
// the greedy and refined partitioners (k = 2) split the 2^(j+1)-prefix into
// (highest delta_X, then delta-bar); for n not a power of two the first step
// takes the 2^J points farthest-point sampling picks first. Within each level
// the points come in farthest-point order, so the prefixes between powers of
// two are spread too. Deterministic.
Permutation order_halving(const PointList& points);

// Reorders the points within each level of `order` (the sets of its prefixes
// at prefix_sizes() stay the same) so that each comes farthest from all
// before it: intermediate prefixes then degrade gracefully.
void order_within_levels(const PointList& points, Permutation& order);

// points[order[0]], points[order[1]], ...
PointList in_order(const PointList& points, const Permutation& order);

// True if `order` holds every index below n exactly once.
bool is_permutation_of(const Permutation& order, std::size_t n);

}  // namespace fpo::gen
