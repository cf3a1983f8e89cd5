// SPDX-License-Identifier: GPL-3.0-or-later
// Making nested orders and progressive sets for the commands that store them.
#pragma once

#include <vector>

#include "order/nested_order.h"
#include "order/progressive_relax.h"
#include "store/store.h"

namespace fpo::gen {

// The canonical JSON of an order method's parameters ("{}" for greedy and
// halving, which have none).
std::string order_params_json(OrderMethod method, const RelaxOptions& relax = {});

// The order of `points` by `method` (greedy or halving: the points do not
// move), with the exact statistics of its prefixes and this build's version;
// set_id is left 0. Throws std::invalid_argument for Progressive.
OrderRecord make_order_record(const PointList& points, OrderMethod method);

struct ProgressiveSet {
  PointList points;   // in nested order: the stored order is the identity
  OrderRecord order;  // method "progressive", its prefixes and time
  fpo_quality quality{};
};

// The progressive set made from a finished set (usually FPO): farthest-point
// order, the relaxation of progressive_relax.h, then each level in
// farthest-point order. Deterministic.
ProgressiveSet make_progressive(const PointList& points, const RelaxOptions& relax);

// The progressive set of n points from the lattice start (lattice_start.h,
// relax.jitter, seed), relaxed and ordered the same way; no FPO stage.
// Throws std::invalid_argument unless has_lattice_start(n).
ProgressiveSet make_progressive_lattice(std::uint32_t n, std::uint64_t seed, const RelaxOptions& relax);

}  // namespace fpo::gen
