// SPDX-License-Identifier: GPL-3.0-or-later
#include "optimizer/restarts.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "torus/random_points.h"

namespace fpo::gen {

namespace {

// delta_X first, delta-bar_X on ties.
bool better(const fpo_quality& a, const fpo_quality& b) {
  if (a.delta_min != b.delta_min) return a.delta_min > b.delta_min;
  return a.delta_avg > b.delta_avg;
}

}  // namespace

void RestartPolicy::check() const {
  if (max_restarts > 100000) throw std::invalid_argument("--restarts must be at most 100000");
  if (stall_passes < 1 || stall_passes > 100000)
    throw std::invalid_argument("--stall-passes must be between 1 and 100000");
  if (!(shake > 0 && shake <= 2)) throw std::invalid_argument("--restart-shake must be in (0, 2]");
}

bool restarts_apply(std::uint32_t n, const StopRule& rule, const RestartPolicy& policy) {
  return rule.min_delta.has_value() && n <= kRestartMaxN && policy.max_restarts > 0;
}

PointList shaken_start(const PointList& best, std::uint64_t seed, std::uint32_t attempt, double shake) {
  // A sub-seed per attempt; dimension 2 keeps it apart from the start
  // points' own draws (dimensions 0 and 1).
  const std::uint64_t sub_seed = hash_mix(seed, attempt, 2);
  const double radius = shake * fpo_d_max(best.size());
  PointList start(best.size());
  for (std::size_t i = 0; i < best.size(); ++i) {
    // Uniform in the disk: sqrt of a uniform radius fraction.
    const double r = radius * std::sqrt(to_unit_double(hash_mix(sub_seed, i, 0)));
    const double angle = 2 * M_PI * to_unit_double(hash_mix(sub_seed, i, 1));
    start[i] = {wrap01(best[i].x + r * std::cos(angle)), wrap01(best[i].y + r * std::sin(angle))};
  }
  return start;
}

RestartedResult optimize_with_restarts(const PointList& start, std::uint64_t seed, const StopRule& rule,
                                       const OptimizeOptions& options, const RestartPolicy& policy,
                                       const std::function<void(const PassProgress&)>& on_pass) {
  const auto t0 = std::chrono::steady_clock::now();
  RestartedResult out;
  const auto n = static_cast<std::uint32_t>(start.size());
  if (!restarts_apply(n, rule, policy)) {
    out.best = optimize(start, rule, options, on_pass);
    out.passes = out.best.passes;
    out.stop_reason = stop_reason_name(out.best.reason);
    out.seconds = out.best.seconds;
    return out;
  }
  StopRule attempt_rule = rule;
  attempt_rule.stall_passes = policy.stall_passes;
  // Progress reports count passes over all attempts.
  std::uint32_t passes_before = 0;
  auto report = [&](const PassProgress& p) {
    if (!on_pass) return;
    PassProgress total = p;
    total.pass += passes_before;
    on_pass(total);
  };
  const std::uint32_t max_restarts =
      n < kTargetPromisedFromN ? std::min(policy.max_restarts, kMaxRestartsBelowPromise) : policy.max_restarts;
  std::uint32_t last_gain = 0;
  for (std::uint32_t attempt = 0;; ++attempt) {
    attempt_rule.max_passes = rule.max_passes - out.passes;
    OptimizeResult result = optimize(attempt == 0 ? start : shaken_start(out.best.points, seed, attempt, policy.shake),
                                     attempt_rule, options, report);
    out.passes += result.passes;
    passes_before = out.passes;
    const bool reached = result.reason == StopReason::MindistReached;
    // Patience counts from the last attempt that raised the best delta_X
    // by StopRule::kStallGain.
    if (attempt == 0 || result.quality.delta_min >= out.best.quality.delta_min + StopRule::kStallGain)
      last_gain = attempt;
    if (attempt == 0 || better(result.quality, out.best.quality)) {
      out.best = std::move(result);
      out.best_attempt = attempt;
    }
    const bool patience_lost = attempt - last_gain >= kRestartPatience;
    out.restarts = attempt;
    if (reached) {
      out.stop_reason = stop_reason_name(StopReason::MindistReached);
      break;
    }
    if (out.passes >= rule.max_passes) {
      out.stop_reason = stop_reason_name(StopReason::MaxPasses);
      break;
    }
    if (attempt >= max_restarts || patience_lost) {
      out.stop_reason = attempt == 0 ? stop_reason_name(out.best.reason) : "restart-budget";
      break;
    }
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace fpo::gen
