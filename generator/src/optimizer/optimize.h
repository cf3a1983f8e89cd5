// SPDX-License-Identifier: GPL-3.0-or-later
// Runs FPO passes until a stopping rule fires. Between passes the rules read
// the mindists off the triangulation (cheap, exact up to rounding); a
// delta_X stop is confirmed, and the result measured, by the runtime's exact
// measure.
#pragma once

#include <fpo/fpo.h>

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "optimizer/fpo_engine.h"
#include "torus/point.h"

namespace fpo::gen {

struct StopRule {
  // Stop once the global mindist delta_X reaches this.
  std::optional<double> min_delta = 0.925;
  // Stop once the relative change of the average mindist stays below this for
  // kConvergedPasses passes in a row (it is not strictly monotone in floating
  // point, so a single small step proves nothing).
  std::optional<double> converged_eps;
  // Safety cap.
  std::uint32_t max_passes = 5000;
  // Stop ("stalled") once delta_X has not risen by kStallGain within this
  // many passes, or (with min_delta, after kStallProjectionWindows windows
  // of this many passes) once its shrinking gains project a limit below
  // min_delta: the restarts' rule for runs that creep towards a fixed point
  // (optimizer/restarts.h, docs/internals/small-n.md). Off when empty.
  std::optional<std::uint32_t> stall_passes;

  static constexpr int kConvergedPasses = 3;
  static constexpr double kStallGain = 1e-4;
  static constexpr std::size_t kStallProjectionWindows = 3;
};

enum class StopReason { MindistReached, Converged, FixedPoint, MaxPasses, Stalled };

// Which circles a removed point may move to (optimizer/farthest_point_optimizer.h).
enum class Variant {
  Global,  // the largest circumcircle of the whole triangulation
  Local,   // the largest circumcircle of the faces filling the point's hole
  Hybrid,  // global passes until delta_avg reaches a threshold, then local
};

// The order in which a pass visits the points.
enum class VisitOrder {
  Index,    // 0, 1, ..., n-1
  Hilbert,  // along a Hilbert curve through the current positions, recomputed
            // each pass: neighbouring moves touch neighbouring memory
  Strips,   // local passes strip by strip, on OptimizeOptions::threads threads
            // with the same bits for any count (optimizer/strip_pass.h); the
            // global passes of Variant::Hybrid in index order
};

struct RestartPolicy;  // optimizer/restarts.h

struct OptimizeOptions {
  Variant variant = Variant::Global;
  double hybrid_switch = 0.930;  // delta_avg at which Hybrid turns local
  VisitOrder order = VisitOrder::Index;
  // Which triangulation runs the moves. Not part of params_json: both make
  // the same moves, so it changes speed only.
  TriangulationKind triangulation = TriangulationKind::Flat;
  // Threads of a Strips pass. Not part of params_json: any count gives the
  // same sets.
  unsigned threads = 1;

  // "fpo-global", "fpo-local", "fpo-hybrid": the stored method.
  std::string method() const;
  // The canonical JSON of everything besides n and seed that changes the
  // output: these options and the stop rule (and the restart policy, when
  // the rule has a delta_X target and restarts are on; optimizer/restarts.h).
  std::string params_json(const StopRule& rule) const;
  std::string params_json(const StopRule& rule, const RestartPolicy& restarts) const;
};

// "global" -> Variant::Global, ...; throws std::invalid_argument naming the
// known variants otherwise.
Variant parse_variant(const std::string& name);
// "index", "hilbert" or "strips"; throws std::invalid_argument otherwise.
VisitOrder parse_visit_order(const std::string& name);
const char* visit_order_name(VisitOrder order);

// "mindist", "converged", "fixed-point", "max-passes", "stalled": the stored names.
const char* stop_reason_name(StopReason reason);

struct PassProgress {
  std::uint32_t pass = 0;
  std::size_t moved = 0;
  fpo_quality quality{};
};

struct OptimizeResult {
  PointList points;
  std::uint32_t passes = 0;
  StopReason reason = StopReason::MaxPasses;
  fpo_quality quality{};  // of the final points, by the exact measure
  double seconds = 0;     // wall time, triangulation build included
};

// Measures points with the runtime library's exact measure; throws on failure.
fpo_quality measure_quality(const PointList& points);

// The two engines a set can run on (docs/internals/optimizer.md).
enum class Engine {
  // optimizer/small_n_engine.h: the flat triangulation under its small-circle
  // condition, the tiled engine where that fails; global search only.
  SmallN,
  // optimizer/fpo_engine.h: the flat triangulation in CGAL's 1-sheeted
  // covering, CGAL's periodic triangulation where it leaves it (or
  // throughout, TriangulationKind::Cgal); every scope and visit order.
  Fpo,
};
// Below this n only the small-n engine runs (CGAL's periodic triangulation
// stays in its slow 9-sheeted covering there).
inline constexpr std::size_t kSmallNEngineBelowN = 128;
// Global-variant sets up to this n run on the small-n engine too: from
// n = 128 it makes FpoEngine's moves bit for bit, at less cost.
inline constexpr std::size_t kSmallNEngineGlobalMaxN = 256;
// Which engine optimizes a set of n points (the one place that decides):
//   n < 128                                          -> SmallN
//   n <= 256, Variant::Global, TriangulationKind::Flat -> SmallN
//   otherwise                                        -> Fpo
Engine choose_engine(std::size_t n, const OptimizeOptions& options);

// Throws std::invalid_argument with a one-line reason if a set of n points
// cannot be made as `options` ask, rather than ignore an option:
//   - n < 128: the small-n engine searches globally on its own
//     triangulations, so Variant::Local and Hybrid and TriangulationKind::Cgal
//     are refused;
//   - VisitOrder::Strips orders local passes: with Variant::Global (no local
//     pass) it is refused.
// optimize() checks this; MethodOptions::check_n reports it before a run.
void check_engine_options(std::size_t n, const OptimizeOptions& options);

OptimizeResult optimize(const PointList& start, const StopRule& rule, const OptimizeOptions& options = {},
                        const std::function<void(const PassProgress&)>& on_pass = {});

}  // namespace fpo::gen
