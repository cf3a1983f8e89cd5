// SPDX-License-Identifier: GPL-3.0-or-later
// Restarts for runs that end below the stopping rule's delta_X target.
//
// At small n FPO often settles at a fixed point (or creeps towards one)
// below delta_X = 0.925, while other starts of the same n reach 0.93. A run
// that stops short continues from its best set so far, shaken: every point
// moved by a hash-derived offset, then optimized again, up to a budget of
// restarts; the best attempt is kept. Everything derives from (n, seed,
// parameters), so a set stays a pure function of them. docs/internals/small-n.md.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "optimizer/optimize.h"

namespace fpo::gen {

// Restarts apply to sets of at most this many points (the small-n
// range); larger sets run one attempt, as before.
inline constexpr std::uint32_t kRestartMaxN = 256;

// Restarts also end once this many in a row have not improved on the best
// set: where the target seems beyond what the torus admits (n = 3: every
// seed and attempt ends at the same arrangement, delta_X = 0.8344), more
// attempts only cost time.
inline constexpr std::uint32_t kRestartPatience = 16;

// Below kTargetPromisedFromN points the delta_X target is reported as
// reached, not promised: at n = 3, 5, 6, 7 and 10 no seed reaches 0.925, and
// slow gains kept n = 10 restarting up to 44 times (75 ms a set). There at
// most kMaxRestartsBelowPromise restarts are made.
inline constexpr std::uint32_t kTargetPromisedFromN = 16;
inline constexpr std::uint32_t kMaxRestartsBelowPromise = 16;

struct RestartPolicy {
  // Restarts after the first attempt; 0 turns restarts (and the stall rule)
  // off.
  std::uint32_t max_restarts = 64;
  // An attempt also ends once delta_X has not risen by StopRule::kStallGain
  // for this many passes.
  std::uint32_t stall_passes = 12;
  // Each point of the best set so far moves by up to this times d_max
  // (uniform in a disk) before a restart.
  double shake = 0.5;

  // Throws std::invalid_argument naming the bad parameter.
  void check() const;
};

struct RestartedResult {
  OptimizeResult best;             // the best attempt (points, quality, its own stop reason)
  std::uint32_t passes = 0;        // over every attempt
  std::uint32_t restarts = 0;      // attempts after the first
  std::uint32_t best_attempt = 0;  // 0: the first attempt
  std::string stop_reason;         // "mindist", the first attempt's reason, or "restart-budget"
  double seconds = 0;              // wall time of all attempts
};

// True if `policy` changes the run of an n-point set under `rule`: a
// delta_X target, n <= kRestartMaxN and a restart budget.
bool restarts_apply(std::uint32_t n, const StopRule& rule, const RestartPolicy& policy);

// Optimizes `start` (the points of seed `seed`) and restarts as described
// above while the target is missed, the restart budget (for n <
// kTargetPromisedFromN at most kMaxRestartsBelowPromise) lasts and the
// passes over all attempts stay within rule.max_passes. Without
// restarts_apply() this is optimize() alone.
RestartedResult optimize_with_restarts(const PointList& start, std::uint64_t seed, const StopRule& rule,
                                       const OptimizeOptions& options, const RestartPolicy& policy,
                                       const std::function<void(const PassProgress&)>& on_pass = {});

// The start of attempt `attempt` >= 1: `best` with point i moved by an
// offset of length <= shake * d_max drawn from hash_mix(sub-seed, i, .),
// wrapped to [0,1)^2. Coincident results are fine (the optimizer spreads them).
PointList shaken_start(const PointList& best, std::uint64_t seed, std::uint32_t attempt, double shake);

}  // namespace fpo::gen
