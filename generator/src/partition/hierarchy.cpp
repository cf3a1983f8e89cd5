// SPDX-License-Identifier: GPL-3.0-or-later
#include "partition/hierarchy.h"

#include <algorithm>
#include <chrono>
#include <stdexcept>

namespace fpo::gen {

namespace {

bool is_power_of_two(std::uint64_t v) { return v != 0 && (v & (v - 1)) == 0; }

std::uint32_t log2_exact(std::uint32_t v) {
  std::uint32_t bits = 0;
  while ((1u << bits) < v) ++bits;
  return bits;
}

// Orders positions [begin, begin + size) of `order` (indices into `points`)
// so that each quarter, recursively, is a well-spaced subset; stops at spp.
void split_block(const PointList& points, Permutation& order, std::size_t begin, std::size_t size, std::uint32_t spp,
                 PartitionMethod method) {
  if (size <= spp) return;
  const std::size_t quarter = size / 4;
  if (quarter >= 2) {
    PointList block(size);
    for (std::size_t i = 0; i < size; ++i) block[i] = points[order[begin + i]];
    const Permutation within = partition_points(block, 4, method);
    Permutation reordered(size);
    for (std::size_t i = 0; i < size; ++i) reordered[i] = order[begin + within[i]];
    std::copy(reordered.begin(), reordered.end(), order.begin() + static_cast<std::ptrdiff_t>(begin));
  }
  // quarter == 1 (spp = 1, four pixels of one point each): any order is a split.
  for (std::size_t c = 0; c < 4; ++c) split_block(points, order, begin + c * quarter, quarter, spp, method);
}

}  // namespace

std::string hierarchy_problem(std::uint64_t n, std::uint64_t tile, std::uint64_t spp) {
  const std::string all =
      " (n = " + std::to_string(n) + ", tile = " + std::to_string(tile) + ", spp = " + std::to_string(spp) + ")";
  if (tile < 2 || tile > 65536 || !is_power_of_two(tile))
    return "the tile size must be a power of two from 2 to 65536" + all;
  if (spp < 1 || spp > (std::uint64_t{1} << 32)) return "spp must be at least 1" + all;
  if (n != tile * tile * spp) return "n must equal tile^2 * spp = " + std::to_string(tile * tile * spp) + all;
  if (n > 0xFFFFFFFFull) return "n must fit in 32 bits" + all;
  return {};
}

Permutation hierarchy_order(const PointList& points, std::uint32_t tile, std::uint32_t spp, PartitionMethod method) {
  const std::string problem = hierarchy_problem(points.size(), tile, spp);
  if (!problem.empty()) throw std::invalid_argument(problem);
  Permutation order(points.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<std::uint32_t>(i);
  split_block(points, order, 0, order.size(), spp, method);
  return order;
}

std::vector<HierarchyLevel> measure_hierarchy(const PointList& points, const Permutation& permutation,
                                              std::uint32_t tile, std::uint32_t spp) {
  std::vector<HierarchyLevel> levels;
  const std::uint32_t top = log2_exact(tile);
  for (std::uint32_t level = 0; level <= top; ++level) {
    HierarchyLevel stats;
    stats.level = level;
    stats.block_points = spp << (2 * level);
    stats.blocks = static_cast<std::uint32_t>(permutation.size() / stats.block_points);
    if (stats.block_points < 2) continue;
    const PartitionQuality q = measure_partition(points, permutation, stats.blocks);
    stats.delta_min_worst = q.delta_min_min;
    stats.delta_min_mean = q.delta_min_mean;
    stats.delta_avg_worst = q.delta_avg_min;
    stats.delta_avg_mean = q.delta_avg_mean;
    levels.push_back(stats);
  }
  return levels;
}

Hierarchy make_hierarchy(const PointList& points, std::uint32_t tile, std::uint32_t spp, PartitionMethod method) {
  Hierarchy result;
  result.tile = tile;
  result.spp = spp;
  const auto t0 = std::chrono::steady_clock::now();
  result.permutation = hierarchy_order(points, tile, spp, method);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  result.levels = measure_hierarchy(points, result.permutation, tile, spp);
  return result;
}

}  // namespace fpo::gen
