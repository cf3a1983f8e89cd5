// SPDX-License-Identifier: GPL-3.0-or-later
// Hierarchical partitions for screen-space sampling: an order of a set of
// N = T^2 * spp points in which, for every level j = 0 .. log2(T), each
// aligned block of 4^j * spp consecutive points (the samples of one aligned
// 2^j x 2^j pixel block of a T x T tile, pixels in Morton order) is a
// well-spaced subset. Built top-down: the set is split into 4 well-spaced
// subsets by the partitioner, each of those into 4, down to spp points.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "partition/partition.h"

namespace fpo::gen {

// Empty if a set of n points can be ordered for T x T pixels of spp samples:
// T a power of two in [2, 65536], spp >= 1, n = T^2 * spp; else the reason, one line.
std::string hierarchy_problem(std::uint64_t n, std::uint64_t tile, std::uint64_t spp);

// Statistics of the blocks of one level: 4^level * spp points each, measured
// by fpo_measure and normalized by d_max of that many points. Levels whose
// blocks hold one point have no mindist and are not measured.
struct HierarchyLevel {
  std::uint32_t level = 0;         // 0: one pixel's samples; log2(T): the whole tile
  std::uint32_t block_points = 0;  // 4^level * spp
  std::uint32_t blocks = 0;        // (T / 2^level)^2
  double delta_min_worst = 0;
  double delta_min_mean = 0;
  double delta_avg_worst = 0;
  double delta_avg_mean = 0;
};

struct Hierarchy {
  std::uint32_t tile = 0;
  std::uint32_t spp = 0;
  Permutation permutation;             // position i holds point permutation[i]
  std::vector<HierarchyLevel> levels;  // ascending level, measured levels only
  double seconds = 0;                  // wall time of the ordering, measuring excluded
};

// The order, deterministic for given points, tile, spp and method. Throws
// std::invalid_argument with hierarchy_problem's message.
Permutation hierarchy_order(const PointList& points, std::uint32_t tile, std::uint32_t spp, PartitionMethod method);

// The statistics of every measurable level of an order of `points`.
std::vector<HierarchyLevel> measure_hierarchy(const PointList& points, const Permutation& permutation,
                                              std::uint32_t tile, std::uint32_t spp);

Hierarchy make_hierarchy(const PointList& points, std::uint32_t tile, std::uint32_t spp, PartitionMethod method);

}  // namespace fpo::gen
