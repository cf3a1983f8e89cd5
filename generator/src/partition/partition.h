// SPDX-License-Identifier: GPL-3.0-or-later
// Splitting one point set into k equal, individually well-distributed subsets
// (for trajectory splitting), and the exact statistics of such a split.
#pragma once

#include <fpo/fpo.h>

#include <cstdint>
#include <string>
#include <vector>

#include "torus/point.h"

namespace fpo::gen {

enum class PartitionMethod {
  Greedy,   // the paper's discrete FPO, one subset after another
  Refined,  // greedy, then exchanges that raise the worst subset
};

// "greedy", "refined": the stored method names.
const char* partition_method_name(PartitionMethod method);
// The inverse; throws std::invalid_argument naming the known methods.
PartitionMethod parse_partition_method(const std::string& name);

// Empty if n points can be split into k subsets (k divides n, and every subset
// keeps at least 2 points so its mindist exists); otherwise the reason, one line.
std::string partition_problem(std::uint64_t n, std::uint64_t k);

// A permutation of the point indices: subset j is positions [j*m, (j+1)*m)
// with m = n / k. Deterministic for given points and k. Requires an empty
// partition_problem(points.size(), k); k = 1 gives the identity.
using Permutation = std::vector<std::uint32_t>;
Permutation partition_greedy(const PointList& points, std::uint32_t k);
// The same permutation, faster: nearest and radius queries scan the points'
// lists first (any radius; refined passes the ones it builds anyway).
class NeighbourLists;
Permutation partition_greedy(const PointList& points, std::uint32_t k, const NeighbourLists* near);
Permutation partition_refined(const PointList& points, std::uint32_t k);
Permutation partition_points(const PointList& points, std::uint32_t k, PartitionMethod method);

// Subset j's points, in permutation order.
PointList subset_points(const PointList& points, const Permutation& permutation, std::uint32_t k, std::uint32_t j);

struct PartitionQuality {
  // Per subset, by fpo_measure, normalized by d_max of m = n / k points.
  std::vector<fpo_quality> subsets;
  double delta_min_min = 0;  // the worst subset's delta_X
  double delta_min_mean = 0;
  double delta_avg_min = 0;
  double delta_avg_mean = 0;
};
PartitionQuality measure_partition(const PointList& points, const Permutation& permutation, std::uint32_t k);

struct PartitionResult {
  Permutation permutation;
  PartitionQuality quality;
  double seconds = 0;  // wall time of the partitioning, measuring excluded
};
PartitionResult make_partition(const PointList& points, std::uint32_t k, PartitionMethod method);

// The canonical JSON of the parameters besides k and method that change the
// output (none yet: "{}"), stored with each partition.
std::string partition_params_json(PartitionMethod method);

}  // namespace fpo::gen
