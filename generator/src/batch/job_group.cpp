// SPDX-License-Identifier: GPL-3.0-or-later
#include "batch/job_group.h"

#include <cstdint>
#include <cstdio>
#include <limits>
#include <optional>
#include <string>

#include "order/lattice_start.h"
#include "partition/options.h"
#include "util/int_list.h"

namespace fpo::gen {

namespace {

constexpr std::uint64_t kMaxN = 1u << 22;

// The options of the FPO stage: refused for a method without one, and for a
// progressive set built from the lattice (no FPO stage either).
constexpr const char* kFpoStageOptions[] = {"variant",       "order",        "triangulation",  "threads",
                                            "hybrid-switch", "stop-mindist", "stop-converged", "max-passes",
                                            "restarts",      "stall-passes", "restart-shake"};
// The options of --progressive: refused without it.
constexpr const char* kProgressiveOptions[] = {"prefix-target", "full-target",       "relax-passes",
                                               "spread-passes", "progressive-start", "lattice-jitter"};
// A baseline's own option: refused with any other method, which would ignore it.
struct OwnOption {
  const char* option;
  const char* method;
};
constexpr OwnOption kBaselineOptions[] = {
    {"candidates", "best-candidate"}, {"dart-radius", "dart"}, {"lloyd-iterations", "lloyd"}};

// An integer option and the values it takes.
struct UintRange {
  const char* option;
  std::uint64_t lo, hi;
};
constexpr UintRange kThreads{"threads", 1, 32};
constexpr UintRange kCandidates{"candidates", 1, 1000};
constexpr UintRange kLloydIterations{"lloyd-iterations", 0, 1'000'000};
constexpr UintRange kMaxPasses{"max-passes", 0, 100'000'000};
constexpr UintRange kRestarts{"restarts", 0, 100000};
constexpr UintRange kStallPasses{"stall-passes", 1, 100000};
constexpr UintRange kRelaxPasses{"relax-passes", 0, 100'000};
constexpr UintRange kSpreadPasses{"spread-passes", 0, 100'000};

// A real option and the interval it lies in (hi infinite: "positive").
struct DoubleRange {
  const char* option;
  double lo, hi;
  bool lo_closed, hi_closed;
};
constexpr double kNoLimit = std::numeric_limits<double>::infinity();
constexpr DoubleRange kHybridSwitch{"hybrid-switch", 0, 1.5, false, false};
constexpr DoubleRange kDartRadius{"dart-radius", 0, 1, false, true};
constexpr DoubleRange kStopMindist{"stop-mindist", 0, kNoLimit, false, false};
constexpr DoubleRange kStopConverged{"stop-converged", 0, kNoLimit, false, false};
constexpr DoubleRange kPrefixTarget{"prefix-target", 0, 1.5, false, true};
constexpr DoubleRange kFullTarget{"full-target", 0, 1.5, false, true};
constexpr DoubleRange kLatticeJitter{"lattice-jitter", 0, 1, true, true};

std::uint32_t bounded_uint(const Options& options, const UintRange& range, std::uint64_t fallback) {
  const std::uint64_t value = options.get_uint(range.option, fallback);
  if (value < range.lo || value > range.hi)
    throw UsageError(std::string("--") + range.option +
                     (range.lo == 0
                          ? " must be at most " + std::to_string(range.hi)
                          : " must be between " + std::to_string(range.lo) + " and " + std::to_string(range.hi)));
  return static_cast<std::uint32_t>(value);
}

std::string number_text(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

// The option's value if given, checked against its interval.
std::optional<double> bounded_double(const Options& options, const DoubleRange& range) {
  const std::optional<double> value = options.get_double(range.option);
  if (!value) return value;
  const bool above = range.lo_closed ? *value >= range.lo : *value > range.lo;
  const bool below = range.hi_closed ? *value <= range.hi : *value < range.hi;
  if (above && below) return value;
  if (range.hi == kNoLimit) throw UsageError(std::string("--") + range.option + " must be positive");
  throw UsageError(std::string("--") + range.option + " must lie in " + (range.lo_closed ? "[" : "(") +
                   number_text(range.lo) + ", " + number_text(range.hi) + (range.hi_closed ? "]" : ")"));
}

// The first of `names` that is given, or null.
template <std::size_t N>
const char* first_given(const Options& options, const char* const (&names)[N]) {
  for (const char* name : names)
    if (options.has(name)) return name;
  return nullptr;
}

void parse_sizes_and_seeds(const Options& options, JobGroup& group) {
  try {
    group.ns = parse_int_list(options.required("n"));
    group.seeds = parse_int_list(options.get("seeds").value_or("0"));
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("bad list ") + e.what());
  }
  for (const std::uint64_t n : group.ns) {
    if (n < 2) throw UsageError("n must be at least 2 (got " + std::to_string(n) + ")");
    if (n > kMaxN) throw UsageError("n must be at most " + std::to_string(kMaxN) + " (got " + std::to_string(n) + ")");
  }
  for (const std::uint64_t seed : group.seeds)
    if (seed > static_cast<std::uint64_t>(INT64_MAX)) throw UsageError("seed too large: " + std::to_string(seed));
}

// --method, with "fpo-NAME" naming a variant that --variant must agree with;
// the variant, visit order and triangulation.
void parse_method(const Options& options, MethodOptions& method_options) {
  try {
    const std::string method = options.get("method").value_or("fpo");
    method_options.method = parse_set_method(method);
    std::string variant = options.get("variant").value_or("");
    if (method_options.method == SetMethod::Fpo && method.rfind("fpo-", 0) == 0) {
      const std::string named = method.substr(4);
      if (named != "global" && named != "local" && named != "hybrid")
        throw UsageError("unknown method '" + method + "' (FPO methods: fpo, fpo-global, fpo-local, fpo-hybrid)");
      if (!variant.empty() && variant != named)
        throw UsageError("--method " + method + " and --variant " + variant + " disagree");
      variant = named;
    }
    method_options.fpo.variant = parse_variant(variant.empty() ? "global" : variant);
    method_options.fpo.order = parse_visit_order(options.get("order").value_or("index"));
    method_options.fpo.triangulation = parse_triangulation(options.get("triangulation").value_or("flat"));
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
}

// Threads, the strips' triangulation and the hybrid switch.
void parse_fpo_stage(const Options& options, OptimizeOptions& fpo) {
  const std::uint32_t threads = bounded_uint(options, kThreads, 1);
  if (threads > 1 && fpo.order != VisitOrder::Strips) throw UsageError("--threads applies to --order strips only");
  fpo.threads = threads;
  if (fpo.order == VisitOrder::Strips && fpo.triangulation == TriangulationKind::Cgal)
    throw UsageError("--order strips needs --triangulation flat (its zones are the flat triangulation's)");
  if (options.has(kHybridSwitch.option) && fpo.variant != Variant::Hybrid)
    throw UsageError("--hybrid-switch applies to --variant hybrid only");
  if (const auto hybrid_switch = bounded_double(options, kHybridSwitch)) fpo.hybrid_switch = *hybrid_switch;
}

void parse_baselines(const Options& options, MethodOptions& method_options) {
  for (const OwnOption& own : kBaselineOptions)
    if (options.has(own.option) && method_options.name() != own.method)
      throw UsageError(std::string("--") + own.option + " applies to --method " + own.method + " only");
  method_options.candidates = bounded_uint(options, kCandidates, method_options.candidates);
  if (const auto radius = bounded_double(options, kDartRadius)) method_options.dart_radius = *radius;
  method_options.lloyd_iterations = bounded_uint(options, kLloydIterations, method_options.lloyd_iterations);
}

void parse_stop_and_restarts(const Options& options, MethodOptions& method_options) {
  StopRule& rule = method_options.rule;
  rule.converged_eps = options.get_double(kStopConverged.option);
  rule.min_delta = bounded_double(options, kStopMindist);
  if (!rule.min_delta && !rule.converged_eps) rule.min_delta = 0.925;
  bounded_double(options, kStopConverged);
  rule.max_passes = bounded_uint(options, kMaxPasses, rule.max_passes);

  RestartPolicy& restarts = method_options.restarts;
  restarts.max_restarts = bounded_uint(options, kRestarts, restarts.max_restarts);
  restarts.stall_passes = bounded_uint(options, kStallPasses, restarts.stall_passes);
  if (const auto shake = options.get_double("restart-shake")) restarts.shake = *shake;
  try {
    restarts.check();
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  if ((options.has("stall-passes") || options.has("restart-shake")) && !rule.min_delta)
    throw UsageError("--stall-passes and --restart-shake need a delta_X target (--stop-mindist)");
}

// --progressive-start lattice: no FPO stage, n a power of two, the jitter.
void parse_lattice_start(const Options& options, JobGroup& group) {
  if (const char* fpo_only = first_given(options, kFpoStageOptions))
    throw UsageError(std::string("--") + fpo_only + " does not apply to --progressive-start lattice (no FPO stage)");
  for (const std::uint64_t n : group.ns)
    if (n > UINT32_MAX || !has_lattice_start(static_cast<std::uint32_t>(n)))
      throw UsageError("--progressive-start lattice needs n a power of two >= 4 (got " + std::to_string(n) + ")");
  if (const auto jitter = bounded_double(options, kLatticeJitter)) group.relax.jitter = *jitter;
}

void parse_progressive(const Options& options, JobGroup& group, bool is_fpo) {
  group.progressive = options.has("progressive");
  if (!group.progressive) {
    if (const char* progressive_only = first_given(options, kProgressiveOptions))
      throw UsageError(std::string("--") + progressive_only + " applies to --progressive only");
    return;
  }
  if (!is_fpo) throw UsageError("--progressive applies to --method fpo only");
  RelaxOptions& relax = group.relax;
  if (const auto t = bounded_double(options, kPrefixTarget)) relax.prefix_target = *t;
  if (const auto t = bounded_double(options, kFullTarget)) relax.full_target = *t;
  relax.passes = bounded_uint(options, kRelaxPasses, relax.passes);
  relax.spread_passes = bounded_uint(options, kSpreadPasses, relax.spread_passes);
  try {
    relax.start = parse_progressive_start(options.get("progressive-start").value_or("fpo"));
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  if (relax.start == ProgressiveStart::Lattice)
    parse_lattice_start(options, group);
  else if (options.has("lattice-jitter"))
    throw UsageError("--lattice-jitter applies to --progressive-start lattice only");
  group.method = "fpo-progressive";
}

void parse_subsets(const Options& options, JobGroup& group) {
  group.subset_counts = options.has("subsets") ? parse_subset_counts("subsets", *options.get("subsets"), group.ns)
                                               : std::vector<std::uint32_t>{};
  if (options.has("partition-method") && !options.has("subsets"))
    throw UsageError("--partition-method applies to --subsets only");
  group.partition_method = parse_partition_method_option(options.get("partition-method"));
}

}  // namespace

const std::vector<OptionSpec>& job_group_option_specs() {
  static const std::vector<OptionSpec> specs = {{"n", true},
                                                {"seeds", true},
                                                {"method", true},
                                                {"variant", true},
                                                {"hybrid-switch", true},
                                                {"order", true},
                                                {"candidates", true},
                                                {"dart-radius", true},
                                                {"lloyd-iterations", true},
                                                {"stop-mindist", true},
                                                {"stop-converged", true},
                                                {"max-passes", true},
                                                {"restarts", true},
                                                {"stall-passes", true},
                                                {"restart-shake", true},
                                                {"subsets", true},
                                                {"partition-method", true},
                                                {"triangulation", true},
                                                {"threads", true},
                                                {"progressive", false},
                                                {"prefix-target", true},
                                                {"full-target", true},
                                                {"relax-passes", true},
                                                {"spread-passes", true},
                                                {"progressive-start", true},
                                                {"lattice-jitter", true}};
  return specs;
}

const std::vector<RenamedOption>& job_group_renamed_options() {
  static const std::vector<RenamedOption> renamed = {{"partitions", "subsets"}};
  return renamed;
}

JobGroup parse_job_group(const Options& options) {
  JobGroup group;
  parse_sizes_and_seeds(options, group);
  MethodOptions& method_options = group.method_options;
  parse_method(options, method_options);
  const bool is_fpo = method_options.has_fpo_stage();
  if (const char* fpo_only = first_given(options, kFpoStageOptions); fpo_only && !is_fpo)
    throw UsageError(std::string("--") + fpo_only +
                     " applies to --method fpo only (and its stratified forms fpo-nrooks, fpo-clamped)");
  parse_fpo_stage(options, method_options.fpo);
  parse_baselines(options, method_options);
  for (const std::uint64_t n : group.ns) {
    try {
      method_options.check_n(static_cast<std::uint32_t>(n));
    } catch (const std::invalid_argument& e) {
      throw UsageError(e.what());
    }
  }
  parse_stop_and_restarts(options, method_options);
  group.method = method_options.name();
  parse_progressive(options, group, is_fpo);
  parse_subsets(options, group);
  return group;
}

}  // namespace fpo::gen
