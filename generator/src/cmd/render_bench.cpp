// SPDX-License-Identifier: GPL-3.0-or-later
// fpo render-bench: estimates the render benchmark's integrands with each
// sampler at several spp, prints MSE, standard errors and ratios to random,
// and stores the table (render_bench_result, views render_bench_ranking and
// render_bench_fpo).
#include "analysis/render_bench.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "analysis/render_library_sampler.h"
#include "analysis/render_sampler.h"
#include "analysis/render_screen.h"
#include "cmd/cli.h"
#include "order/nested_order.h"
#include "store/analysis_records.h"
#include "store/render_bench_records.h"
#include "util/output_file.h"

namespace fpo::gen {

namespace {

// The stored sets behind the store-backed rows: whole sets of n = spp (fpo,
// set:METHOD) and prefixes of sets in a stored nested order (prefix:METHOD[/ORDER]).
struct StoredSets {
  std::shared_ptr<analysis::SetsBySpp> sets = std::make_shared<analysis::SetsBySpp>();
  std::string description;  // the rows' `sets` column, e.g. "fpo-global seeds 0,1,2,3"
};

std::string seed_text(const std::vector<std::uint64_t>& seeds) {
  std::string text;
  for (const std::uint64_t s : seeds) text += (text.empty() ? "" : ",") + std::to_string(s);
  return text;
}

StoredSets load_stored_sets(const Store& store, const std::string& method, const std::vector<std::uint64_t>& set_seeds,
                            const std::vector<std::uint32_t>& spps) {
  StoredSets result;
  std::string seeds_used;
  for (const std::uint32_t spp : spps) {
    std::vector<std::uint64_t> used;
    try {
      (*result.sets)[spp] = load_sets(store, method, spp, set_seeds, &used);
    } catch (const StoreError& e) {
      throw StoreError(std::string(e.what()) + " for the samplers at spp " + std::to_string(spp) +
                       " (fpo generate --store " + store.path() + " --n " + std::to_string(spp) +
                       (method == "fpo-global" ? "" : " --method " + method) + ")");
    }
    const std::string text = seed_text(used);
    seeds_used = seeds_used.empty() || seeds_used == text ? text : "per spp";
  }
  result.description = method + " seeds " + seeds_used;
  return result;
}

// The smallest stored n >= spp of `method`'s sets (--prefix-n next).
std::uint32_t next_stored_n(const Store& store, const std::string& method, std::uint32_t spp) {
  std::uint32_t best = 0;
  for (const SetRecord& row : store.list())
    if (row.method == method && row.n >= spp && (best == 0 || row.n < best)) best = row.n;
  if (best == 0)
    throw StoreError("no " + method + " set with n >= " + std::to_string(spp) + " in '" + store.path() +
                     "' for a prefix: sampler (--prefix-n next)");
  return best;
}

// The sets of n in the order their prefixes are taken: a stored nested order
// (order_method, "" = the best stored), or "stored": the points as stored.
std::vector<PointList> ordered_sets(const Store& store, const std::string& method, const std::string& order_method,
                                    std::uint32_t n, std::vector<std::uint64_t> seeds,
                                    std::vector<std::string>& order_methods, std::vector<std::uint64_t>& used) {
  if (order_method == "stored") {
    std::vector<PointList> sets = load_sets(store, method, n, seeds, &used);
    if (std::find(order_methods.begin(), order_methods.end(), "stored") == order_methods.end())
      order_methods.push_back("stored");
    return sets;
  }
  if (seeds.empty()) {
    for (const SetRecord& row : store.list())
      if (row.method == method && row.n == n) seeds.push_back(row.seed);
    std::sort(seeds.begin(), seeds.end());
    seeds.erase(std::unique(seeds.begin(), seeds.end()), seeds.end());
  }
  const std::string what = method + " set with n = " + std::to_string(n);
  if (seeds.empty()) throw StoreError("no " + what + " in '" + store.path() + "'");
  std::vector<PointList> ordered;
  for (const std::uint64_t seed : seeds) {
    const std::int64_t id = store.find_ordered_set(n, seed, method, order_method);
    const std::optional<SetRecord> set = id != 0 ? store.find(id) : std::nullopt;
    const std::optional<OrderRecord> order = set ? store.find_order(id, order_method) : std::nullopt;
    if (!order)
      throw StoreError("no " + what + ", seed = " + std::to_string(seed) + " with a " +
                       (order_method.empty() ? std::string() : order_method + " ") + "nested order in '" +
                       store.path() + "' (fpo order --store " + store.path() + " --n " + std::to_string(n) +
                       (order_method.empty() ? std::string() : " --order-method " + order_method) + ")");
    ordered.push_back(in_order(set->points, order->permutation));
    used.push_back(seed);
    if (std::find(order_methods.begin(), order_methods.end(), order->method) == order_methods.end())
      order_methods.push_back(order->method);
  }
  return ordered;
}

// Prefixes of n = prefix_n (0: per spp the next stored n, --prefix-n next).
StoredSets load_prefix_sets(const Store& store, const std::string& method, const std::string& order_method,
                            std::uint32_t prefix_n, const std::vector<std::uint64_t>& set_seeds,
                            const std::vector<std::uint32_t>& spps) {
  for (const std::uint32_t spp : spps)
    if (prefix_n != 0 && spp > prefix_n)
      throw std::invalid_argument("prefix:" + method + ": spp " + std::to_string(spp) +
                                  " is above the sets' n = " + std::to_string(prefix_n) + " (--prefix-n)");
  StoredSets result;
  std::map<std::uint32_t, std::vector<PointList>> by_n;
  std::vector<std::string> order_methods;
  std::vector<std::uint64_t> used;
  std::string sizes;
  for (const std::uint32_t spp : spps) {
    const std::uint32_t n = prefix_n != 0 ? prefix_n : next_stored_n(store, method, spp);
    if (!by_n.count(n)) {
      used.clear();
      by_n[n] = ordered_sets(store, method, order_method, n, set_seeds, order_methods, used);
      sizes += (sizes.empty() ? "" : ",") + std::to_string(n);
    }
    std::vector<PointList>& prefixes = (*result.sets)[spp];
    for (const PointList& points : by_n[n]) prefixes.emplace_back(points.begin(), points.begin() + spp);
  }
  std::string orders;
  for (const std::string& m : order_methods) orders += (orders.empty() ? "" : ",") + m;
  result.description = "prefixes of " + method + " n " + sizes + " in " + orders + " order seeds " + seed_text(used);
  return result;
}

constexpr const char* kHelp = R"(usage: fpo render-bench --store PATH [--spp LIST] [--seeds K] [--size W]
                        [--integrands LIST] [--samplers LIST] [--method M]
                        [--set-seeds LIST] [--prefix-n N] [--missing-spp P]
                        [--scene-seed S] [--quiet]
       fpo render-bench --store PATH --screen DIR [--spp LIST] [--seeds K]
                        [--size W] [--samplers LIST] [--method M]
                        [--key-tile T] [--key-integrands K] [--key-sweeps S]

Estimates integrals of the kinds a renderer meets, per pixel of a W x W
image, with each sampler at each spp, and compares every estimate with the
pixel's exact (or quadrature) reference. For K independent images (sampler
seeds 0 .. K-1) it prints, per (integrand, spp, sampler), the MSE over pixels
(mean over images +- standard error), the ratio to random's MSE, and the mean
error in standard errors (near 0 for an unbiased estimator), and stores the
table in the store (table render_bench_result; view render_bench_ranking
ranks the samplers, view render_bench_fpo gives FPO's ratios to Owen-Sobol
and jittered).

integrands (per pixel; docs/render-benchmark.md has the formulas):
  zoneplate-pixel  the pixel's box footprint over a zone plate
  disc-edge        the visible part of a light behind a disc's edge
  smooth           a rotated anisotropic Gaussian, not periodic
  pixel-x-light    4D: zone-plate footprint (dimension 0) x disc-edge light (dimension 1)
  half-plane       an axis-aligned edge
  square-light     an axis-aligned square light, partly inside
  cornell-light    4D: a pixel footprint that may see a ceiling light's edge
                   (dimension 0) x that light's sample square, axis-aligned
                   edges and occluders, cosines over distance squared (dimension 1)

samplers (per pixel and dimension, decorrelated by fpo_hash):
  random       independent uniform samples
  jittered     one sample per cell of a sqrt(spp) x sqrt(spp) grid (spp a square)
  owen-sobol   Owen-scrambled 2D Sobol (Burley 2020), seeded per pixel and
               dimension, padded like pbrt's PaddedSobol
  pmj02        progressive multi-jittered (0,2) (Christensen et al. 2018),
               a sequence per pixel and dimension
  latin        random n-rooks (Latin hypercube), one sample per 1/spp column and row
  cmj          correlated multi-jittered (Kensler 2013): n-rooks and one
               sample per cell of an m x spp/m grid, permuted per pixel and
               dimension as Mitsuba's multijitter
  mj-spaced    multi-jittered sets (square spp) spaced apart by moves that
               keep both properties, served with +mj's randomisation
  fpo          the runtime library's sampler over the stored sets of --method
               (as fpo-sampler)
  set:METHOD   the stored sets of n = spp of METHOD (fpo-global, fpo-nrooks,
               lattice, ...) with the benchmark's own randomisation: a set per
               pixel and dimension, a toroidal shift, an index permutation
  prefix:METHOD[/ORDER]
               progressive: the first spp points of each stored set of
               METHOD with n = --prefix-n in its stored nested order (ORDER
               greedy, halving or progressive; default the best stored
               order; stored: the points in stored order, no nested order),
               then as set:, e.g. prefix:fpo-progressive
  fpo-sampler  every sample from the runtime library's fpo_sampler
               (fpo_sampler_sample_2d, one sampler per image seed, the sets
               of --method); dimension 0 is the pixel sample (get_pixel_2d),
               dimension 1 get_2d's dimension 0
  fpo-sampler:METHOD  the same over the stored sets of METHOD
  NAME+strata  for set: and prefix: samplers over n-rooks sets (e.g.
               set:fpo-nrooks+strata): whole-stratum shifts and a fresh
               jitter inside each point's 1/n cell instead of the toroidal shift;
               for fpo and fpo-sampler[:METHOD]: the library's strata option
               FPO_STRATA_ALL (fpo-sampler+strata: the library's n-rooks default)
  NAME+strata-pixel  fpo-sampler[:METHOD] with FPO_STRATA_PIXEL (the pixel
               dimension alone)
  NAME+mj      set: and prefix: samplers over multi-jittered sets: coarse and
               fine stratum indices shifted separately per axis, fresh jitter
  NAME+owen    set: and prefix: samplers over base-2 (0,m,2)-nets (e.g.
               set:fpo-net+owen): the 1/n column and row indices Owen-scrambled,
               fresh jitter
  NAME+xor     n-rooks sets with n a power of two (nets among them): a
               random digital shift (XOR) of the 1/n column and row indices
  NAME+xor-wrap  the same XOR, each point keeping its offset inside its cell
               shifted by one uniform per pixel and axis, wrapped inside the
               cell (as the library's strata option treats offsets)
  NAME+d4      NAME with a random symmetry of the square per pixel and dimension
  NAME+baker   NAME with the baker's (tent) transform of each coordinate

screen-space mode (--screen DIR; nothing is written to the store): the
error image of each (integrand, spp, sampler) over screen-coherent integrands
(screen-light: a light behind an occluder edge that moves slowly over the
screen; screen-disc: pixel footprints over a disc; screen-smooth: pixel
footprints over a smooth product of sines): its MSE, the MSE after a periodic
Gaussian blur of sigma = 1 and 2 px, each +- standard error and as a ratio to
the fpo row, and the radially averaged power spectrum; writes DIR/screen.txt
(the table), DIR/screen-spectrum.csv and DIR/screen-errors-INTEGRAND-SPP.pgm
(seed 0's error images of every sampler side by side, one grey scale).
Samplers (default fpo,owen-sobol,zsobol,screen-keys): those above, and
  zsobol       Ahmed and Wonka 2020: Morton-ordered pixels with seeded base-4
               digit permutations take consecutive blocks of one Owen-scrambled
               Sobol sequence (spp a power of two)
  screen-keys[:METHOD][+xor]
               a T x T tile of per-pixel keys (a stored set of n = spp of
               METHOD, an offset) optimised so that neighbouring pixels'
               errors on random edges cancel, plus one uniform shift per tile
               and dimension (every sample uniform); the keys are optimised at
               the start, per spp. Offsets and shift toroidal, METHOD by
               default fpo-global; with +xor digital (XOR of the binary
               digits, nets stay nets), METHOD by default fpo-net
  fpo-screen[:METHOD]
               the runtime library's screen-key sampler (screen =
               FPO_SCREEN_KEYS) over the store's key tiles of METHOD (default
               fpo-net; made by fpo screen-keys); with it DIR/screen-frames.txt
               compares 8 accumulated frames: keyless, keys with a seed per
               frame, keys with the frame index

options:
  --store PATH        an existing store (upgraded if older); FPO sets are read
                      from it and the table written to it
  --spp LIST          samples per pixel (default 4,16,64)
  --seeds K           independent images per cell, at least 2 (default 8)
  --size W            image width and height in pixels, 1 to 4096 (default 64)
  --integrands LIST   comma-separated names (default: all seven)
  --samplers LIST     comma-separated names (default: random,jittered,
                      owen-sobol,pmj02,fpo,fpo+d4,fpo+baker)
  --method M          the stored method of the fpo and fpo-sampler rows' sets
                      (default fpo-global)
  --set-seeds LIST    the stored seeds of the set: and prefix: samplers' sets
                      (default: every stored seed; fpo and fpo-sampler always
                      use every stored seed, as the library does)
  --prefix-n N        the n of the prefix: samplers' sets (default: the
                      largest --spp); next: per spp the smallest stored n >= spp
  --missing-spp P     fpo and fpo-sampler rows at an spp without stored sets of n = spp:
                      fail (default; exit 2) or prefix (the library's default
                      FPO_MISSING_SPP_PREFIX: the first spp points, in stored
                      order, of the next larger stored sets)
  --scene-seed S      seed of the integrands' per-pixel parameters (default 0)
  --quiet             no progress lines on stderr
  --screen DIR        the screen-space mode (above); defaults there: --spp
                      1,2,4,8,16, --size 128
  --key-tile T        screen-keys' tile, a power of two 4 to 256 (default 64)
  --key-integrands K  screen-keys' test edges, 16 to 65536 (default 512)
  --key-sweeps S      screen-keys' proposals per pixel, 1 to 10000 (default 100)
  --help              this text

Exit codes: 0 success; 2 bad arguments, a missing store, no stored set of
n = spp for a set:, fpo or fpo-sampler sampler (generate it first: fpo
generate --n 4,16,64), or no nested order of a prefix: sampler's sets (fpo
order, fpo generate --progressive).
)";

const char* const kDefaultSamplers = "random,jittered,owen-sobol,pmj02,fpo,fpo+d4,fpo+baker";

std::vector<std::string> split_names(const std::string& text, const char* option) {
  std::vector<std::string> names;
  std::stringstream in(text);
  std::string name;
  while (std::getline(in, name, ','))
    if (!name.empty()) names.push_back(name);
  if (names.empty()) throw UsageError(std::string("--") + option + " needs at least one name");
  return names;
}

bool has_suffix(const std::string& name, const std::string& suffix) {
  return name.size() > suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string base_sampler(std::string name) {
  for (bool trimmed = true; trimmed;) {
    trimmed = false;
    for (const char* suffix : {"+d4", "+baker", "+strata", "+strata-pixel", "+mj", "+owen", "+xor", "+xor-wrap"})
      if (has_suffix(name, suffix)) {
        name.resize(name.size() - std::string(suffix).size());
        trimmed = true;
      }
  }
  return name;
}

using SetsByMethod = std::map<std::string, StoredSets>;  // by stored method, or by prefix: name

// Where a sampler's base name (its name without +d4, +baker, +strata) takes
// its points from.
struct Source {
  enum class Kind { Builtin, Sets, Prefix, Library } kind = Kind::Builtin;
  std::string method;  // the stored set method (Sets, Prefix, Library)
  std::string order;   // Prefix: the order method, "" = the best stored order
  // The key of the loaded sets in SetsByMethod.
  std::string key() const { return kind == Kind::Prefix ? "prefix:" + method + "/" + order : method; }
};

// set:M reads whole stored sets, prefix:M[/ORDER] prefixes of ordered ones
// (ORDER stored: the points as stored), fpo and fpo-sampler[:M] are the
// runtime library's sampler; the others are built in.
Source source_of(const std::string& base, const std::string& fpo_method) {
  Source s;
  const auto tail = [&](std::size_t from) { return stored_method_name(base.substr(from)); };
  if (base == "fpo") {  // the library's sampler: no look-alike is called fpo
    s.kind = Source::Kind::Library;
    s.method = fpo_method;
  } else if (base.rfind("set:", 0) == 0 && base.size() > 4) {
    s.kind = Source::Kind::Sets;
    s.method = tail(4);
  } else if (base == "fpo-sampler") {
    s.kind = Source::Kind::Library;
    s.method = fpo_method;
  } else if (base.rfind("fpo-sampler:", 0) == 0 && base.size() > 12) {
    s.kind = Source::Kind::Library;
    s.method = tail(12);
  } else if (base.rfind("prefix:", 0) == 0 && base.size() > 7) {
    s.kind = Source::Kind::Prefix;
    const std::string rest = base.substr(7);
    const std::size_t slash = rest.find('/');
    s.method = stored_method_name(rest.substr(0, slash));
    if (slash != std::string::npos) {
      s.order = rest.substr(slash + 1);
      if (s.order != "stored") try {
          parse_order_method(s.order);
        } catch (const std::invalid_argument& e) {
          throw UsageError(std::string(e.what()) + " in sampler '" + base + "'");
        }
    }
    if (s.method.empty()) throw UsageError("sampler '" + base + "' names no stored method");
  }
  return s;
}

struct SamplerContext {
  std::string fpo_method;
  bool missing_prefix = false;         // --missing-spp prefix: the library rows serve a missing spp as a prefix
  const SetsByMethod* sets = nullptr;  // null while names are checked, before any set is loaded
  std::string store_path;              // the store the library samplers open
};

// +strata: the set samplers' whole-stratum randomisation, the library
// sampler's FPO_STRATA_ALL; +strata-pixel: the library's FPO_STRATA_PIXEL;
// +mj and +owen: the set samplers' multi-jittered and net randomisations.
enum class Strata { None, All, Pixel, MultiJitter, Owen, DigitalShift, DigitalShiftWrap };

// The stored method a library row asks for: fpo-sampler with a strata option
// leaves it to the library (its n-rooks default), as a renderer setting only
// the option does.
std::string library_method(const std::string& base, const Source& source, Strata strata) {
  return strata != Strata::None && base == "fpo-sampler" ? "" : source.method;
}

Strata strata_of(const std::string& name) {
  if (name.find("+strata-pixel") != std::string::npos) return Strata::Pixel;
  return name.find("+strata") != std::string::npos ? Strata::All : Strata::None;
}

analysis::SamplerSpec make_sampler(const std::string& name, const SamplerContext& context,
                                   Strata strata = Strata::None) {
  if (has_suffix(name, "+d4"))
    return analysis::with_symmetries(make_sampler(name.substr(0, name.size() - 3), context, strata));
  if (has_suffix(name, "+baker"))
    return analysis::with_baker(make_sampler(name.substr(0, name.size() - 6), context, strata));
  for (const auto& [suffix, mode] : {std::pair<std::string, Strata>{"+strata", Strata::All},
                                     {"+strata-pixel", Strata::Pixel},
                                     {"+mj", Strata::MultiJitter},
                                     {"+owen", Strata::Owen},
                                     {"+xor", Strata::DigitalShift},
                                     {"+xor-wrap", Strata::DigitalShiftWrap}})
    if (has_suffix(name, suffix)) {
      if (strata != Strata::None) throw UsageError("'" + name + "' asks for strata twice");
      analysis::SamplerSpec spec = make_sampler(name.substr(0, name.size() - suffix.size()), context, mode);
      spec.name = name;
      return spec;
    }
  const Source source = source_of(name, context.fpo_method);
  if (strata != Strata::None && source.kind == Source::Kind::Builtin)
    throw UsageError("+strata applies to fpo, set:METHOD, prefix:METHOD and fpo-sampler samplers, not to '" + name +
                     "'");
  if (strata == Strata::Pixel && source.kind != Source::Kind::Library)
    throw UsageError("+strata-pixel applies to fpo-sampler samplers (the library's FPO_STRATA_PIXEL), not to '" + name +
                     "'");
  if ((strata == Strata::MultiJitter || strata == Strata::Owen || strata == Strata::DigitalShift ||
       strata == Strata::DigitalShiftWrap) &&
      source.kind == Source::Kind::Library)
    throw UsageError("+mj, +owen and +xor apply to set:METHOD and prefix:METHOD samplers, not to '" + name + "'");
  if (strata != Strata::None && source.kind == Source::Kind::Library && !analysis::library_has_strata())
    throw UsageError("'" + name + "': this fpo_runtime's sampler has no strata option");
  if (name == "random") return analysis::random_sampler();
  if (name == "jittered") return analysis::jittered_sampler();
  if (name == "owen-sobol") return analysis::owen_sobol_sampler();
  if (name == "pmj02") return analysis::pmj02_sampler();
  if (name == "latin") return analysis::latin_sampler();
  if (name == "cmj") return analysis::cmj_sampler();
  if (name == "mj-spaced") return analysis::mj_spaced_sampler();
  if (source.kind == Source::Kind::Builtin)
    throw UsageError(
        "unknown sampler '" + name +
        "' (random, jittered, owen-sobol, pmj02, latin, cmj, mj-spaced, fpo, set:METHOD, "
        "prefix:METHOD[/ORDER], fpo-sampler, fpo-sampler:METHOD, NAME+strata, NAME+mj, NAME+owen, NAME+xor, "
        "NAME+d4, NAME+baker)");
  if (!context.sets)  // names are being checked: a stand-in that serves nothing
    return analysis::stored_sets_sampler(name, std::make_shared<analysis::SetsBySpp>());
  if (source.kind == Source::Kind::Library) {
    try {
      return analysis::library_sampler(name, context.store_path, library_method(name, source, strata),
                                       strata == Strata::None  ? analysis::LibraryStrata::None
                                       : strata == Strata::All ? analysis::LibraryStrata::All
                                                               : analysis::LibraryStrata::Pixel,
                                       context.missing_prefix);
    } catch (const std::invalid_argument& e) {
      throw StoreError(e.what());
    }
  }
  const auto it = context.sets->find(source.key());
  return analysis::stored_sets_sampler(
      name, it == context.sets->end() ? std::make_shared<analysis::SetsBySpp>() : it->second.sets,
      strata == Strata::MultiJitter        ? analysis::SetRandomisation::MultiJitter
      : strata == Strata::Owen             ? analysis::SetRandomisation::Owen
      : strata == Strata::DigitalShift     ? analysis::SetRandomisation::DigitalShift
      : strata == Strata::DigitalShiftWrap ? analysis::SetRandomisation::DigitalShiftWrap
      : strata != Strata::None             ? analysis::SetRandomisation::Strata
                                           : analysis::SetRandomisation::Shift);
}

// --prefix-n: the n of the prefix: rows' sets; 0 for next (per spp the
// smallest stored n >= spp); by default the largest spp.
std::uint32_t parse_prefix_n(const Options& options, const std::vector<std::uint32_t>& spps) {
  if (!options.has("prefix-n")) return spps.empty() ? 0 : *std::max_element(spps.begin(), spps.end());
  if (options.get("prefix-n").value_or("") == "next") return 0;
  const std::uint64_t n = options.get_uint("prefix-n", 0);
  if (n < 2 || n > 65536) throw UsageError("--prefix-n must be next or between 2 and 65536");
  return static_cast<std::uint32_t>(n);
}

// What to run, every name checked before the store is opened (and upgraded).
struct RenderBenchRequest {
  std::string path;
  analysis::RenderBenchOptions bench;
  std::uint64_t width = 64, scene_seed = 0;
  std::vector<std::string> integrand_names, sampler_names;
  std::string fpo_method;
  std::uint32_t prefix_n = 0;
  std::vector<std::uint64_t> set_seeds;
  SamplerContext context;
  bool quiet = false;
};

RenderBenchRequest parse_render_bench(const Options& options) {
  RenderBenchRequest request;
  const std::string path = options.required("store");
  check_store_path(path);

  analysis::RenderBenchOptions bench;
  if (options.has("spp")) {
    bench.spp.clear();
    for (const std::uint64_t spp : options.get_list("spp")) {
      if (spp < 1 || spp > 65536) throw UsageError("--spp values must be between 1 and 65536");
      bench.spp.push_back(static_cast<std::uint32_t>(spp));
    }
  }
  const std::uint64_t seeds = options.get_uint("seeds", 8);
  if (seeds < 2 || seeds > 100000) throw UsageError("--seeds must be between 2 and 100000 (standard errors need 2)");
  bench.seeds = static_cast<std::uint32_t>(seeds);
  const std::uint64_t width = options.get_uint("size", 64);
  if (width < 1 || width > 4096) throw UsageError("--size must be between 1 and 4096");
  const std::uint64_t scene_seed = options.get_uint("scene-seed", 0);

  std::vector<std::string> integrand_names = analysis::render_integrand_names();
  if (options.has("integrands")) integrand_names = split_names(*options.get("integrands"), "integrands");
  for (const std::string& name : integrand_names) {
    bool known = false;
    for (const std::string& known_name : analysis::render_integrand_names()) known |= name == known_name;
    if (!known) throw UsageError("unknown integrand '" + name + "'");
  }
  const std::vector<std::string> sampler_names =
      split_names(options.get("samplers").value_or(kDefaultSamplers), "samplers");
  const std::string fpo_method = stored_method_name(options.get("method").value_or("fpo-global"));
  for (const std::string& name : sampler_names)
    if (base_sampler(name) == "jittered")
      for (const std::uint32_t spp : bench.spp) {
        std::uint32_t side = 0;
        while (side * side < spp) ++side;
        if (side * side != spp) throw UsageError("jittered needs square spp, not " + std::to_string(spp));
      }

  const std::uint32_t prefix_n = parse_prefix_n(options, bench.spp);

  // Every name is checked before the store is opened (and upgraded).
  SamplerContext context;
  context.fpo_method = fpo_method;
  const std::string missing_spp = options.get("missing-spp").value_or("fail");
  if (missing_spp != "fail" && missing_spp != "prefix") throw UsageError("--missing-spp must be fail or prefix");
  context.missing_prefix = missing_spp == "prefix";
  context.store_path = path;
  for (const std::string& name : sampler_names) {
    make_sampler(name, context);
    if (source_of(base_sampler(name), fpo_method).kind == Source::Kind::Prefix)
      for (const std::uint32_t spp : bench.spp)
        if (prefix_n != 0 && spp > prefix_n)
          throw UsageError(name + ": spp " + std::to_string(spp) + " is above --prefix-n " + std::to_string(prefix_n));
  }

  if (!std::ifstream(path)) throw StoreError("no store at '" + path + "'");
  request.path = path;
  request.bench = bench;
  request.width = width;
  request.scene_seed = scene_seed;
  request.integrand_names = integrand_names;
  request.sampler_names = sampler_names;
  request.fpo_method = fpo_method;
  request.prefix_n = prefix_n;
  request.set_seeds = options.get_list("set-seeds");
  request.context = context;
  request.quiet = options.has("quiet");
  return request;
}

// Loads the stored sets the set and prefix samplers draw from into `stored`;
// per sampler, what it serves (stored with the results).
std::map<std::string, std::string> load_sampler_sets(const Store& store, const RenderBenchRequest& request,
                                                     SetsByMethod& stored) {
  std::map<std::string, std::string> sets_of_sampler;
  for (const std::string& name : request.sampler_names) {
    const std::string base = base_sampler(name);
    const Source source = source_of(base, request.fpo_method);
    if (source.kind == Source::Kind::Library) {
      const Strata strata = strata_of(name);
      const std::string method = library_method(base, source, strata);
      sets_of_sampler[name] = "fpo_sampler " + (method.empty() ? std::string("default method") : method) +
                              " every stored seed" +
                              (strata == Strata::All     ? " strata all"
                               : strata == Strata::Pixel ? " strata pixel"
                                                         : "") +
                              (request.context.missing_prefix ? " missing spp prefix" : "");
    }
    if (source.kind != Source::Kind::Sets && source.kind != Source::Kind::Prefix) continue;
    const std::string key = source.key();
    if (!stored.count(key))
      stored[key] = source.kind == Source::Kind::Sets
                        ? load_stored_sets(store, source.method, request.set_seeds, request.bench.spp)
                        : load_prefix_sets(store, source.method, source.order, request.prefix_n, request.set_seeds,
                                           request.bench.spp);
    sets_of_sampler[name] = stored[key].description;
  }
  return sets_of_sampler;
}

// The samplers over the loaded sets; one that cannot serve an spp (e.g.
// +strata over sets that are not n-rooks) is bad input, refused before any work.
std::vector<analysis::SamplerSpec> checked_samplers(const RenderBenchRequest& request, const SetsByMethod& stored) {
  SamplerContext context = request.context;
  context.sets = &stored;
  std::vector<analysis::SamplerSpec> samplers;
  for (const std::string& name : request.sampler_names) samplers.push_back(make_sampler(name, context));
  for (const analysis::SamplerSpec& spec : samplers)
    for (const std::uint32_t spp : request.bench.spp) {
      try {
        spec.make(spp, 0);
      } catch (const std::invalid_argument& e) {
        throw UsageError(e.what());
      }
    }
  return samplers;
}

// ---------------------------------------------------------------- screen-space mode

// screen-keys[:METHOD][+xor]: the stored method and the shift.
std::pair<std::string, analysis::ScreenKeyShift> screen_keys_source(const std::string& name) {
  std::string rest = name.substr(std::string("screen-keys").size());
  const bool xor_shift = has_suffix(name, "+xor");
  if (xor_shift) rest.resize(rest.size() - 4);
  std::string method = xor_shift ? "fpo-net" : "fpo-global";
  if (!rest.empty()) {
    if (rest[0] != ':' || rest.size() < 2) throw UsageError("unknown sampler '" + name + "'");
    method = stored_method_name(rest.substr(1));
  }
  return {method, xor_shift ? analysis::ScreenKeyShift::Xor : analysis::ScreenKeyShift::Toroidal};
}

struct ScreenRequest {
  std::string path, dir, method;
  std::vector<std::uint32_t> spps = {1, 2, 4, 8, 16};
  std::uint32_t seeds = 8;
  int width = 128;
  std::vector<std::string> samplers;
  analysis::ScreenKeysOptions keys;
  SamplerContext context;
  bool quiet = false;
};

std::uint64_t bounded_uint(const Options& options, const char* name, std::uint64_t fallback, std::uint64_t low,
                           std::uint64_t high) {
  const std::uint64_t value = options.get_uint(name, fallback);
  if (value < low || value > high)
    throw UsageError(std::string("--") + name + " must be between " + std::to_string(low) + " and " +
                     std::to_string(high));
  return value;
}

ScreenRequest parse_screen(const Options& options) {
  ScreenRequest r;
  r.path = options.required("store");
  check_store_path(r.path);
  r.dir = options.required("screen");
  if (r.dir.empty()) throw UsageError("--screen needs a directory");
  if (options.has("spp")) {
    r.spps.clear();
    for (const std::uint64_t spp : options.get_list("spp")) {
      if (spp < 1 || spp > 4096) throw UsageError("--spp values must be between 1 and 4096 with --screen");
      r.spps.push_back(static_cast<std::uint32_t>(spp));
    }
  }
  r.seeds = static_cast<std::uint32_t>(bounded_uint(options, "seeds", 8, 2, 100000));
  r.width = static_cast<int>(bounded_uint(options, "size", 128, 8, 1024));
  r.method = stored_method_name(options.get("method").value_or("fpo-global"));
  const std::uint64_t tile = bounded_uint(options, "key-tile", 64, 4, 256);
  if ((tile & (tile - 1)) != 0) throw UsageError("--key-tile must be a power of two");
  r.keys.tile = static_cast<std::uint32_t>(tile);
  r.keys.integrands = static_cast<std::uint32_t>(bounded_uint(options, "key-integrands", 512, 16, 65536));
  r.keys.sweeps = static_cast<double>(bounded_uint(options, "key-sweeps", 100, 1, 10000));
  r.samplers = split_names(options.get("samplers").value_or("fpo,owen-sobol,zsobol,screen-keys"), "samplers");
  r.context.fpo_method = r.method;
  r.context.store_path = r.path;
  for (const std::string& name : r.samplers) {
    if (name == "zsobol") {
      for (const std::uint32_t spp : r.spps)
        if ((spp & (spp - 1)) != 0) throw UsageError("zsobol needs spp a power of two, not " + std::to_string(spp));
    } else if (name.rfind("fpo-screen", 0) == 0) {
      if (analysis::library_screen_method(name).empty()) throw UsageError("unknown sampler '" + name + "'");
    } else if (name.rfind("screen-keys", 0) != 0) {
      make_sampler(name, r.context);
    } else {
      screen_keys_source(name);
    }
  }
  r.quiet = options.has("quiet");
  if (!std::ifstream(r.path)) throw StoreError("no store at '" + r.path + "'");
  return r;
}

std::vector<analysis::SamplerSpec> screen_samplers(const ScreenRequest& r, const Store& store, SetsByMethod& stored) {
  RenderBenchRequest others;
  others.path = r.path;
  others.bench.spp = r.spps;
  others.fpo_method = r.method;
  others.prefix_n = *std::max_element(r.spps.begin(), r.spps.end());
  others.context = r.context;
  for (const std::string& name : r.samplers)
    if (name != "zsobol" && name.rfind("screen-keys", 0) != 0 && name.rfind("fpo-screen", 0) != 0)
      others.sampler_names.push_back(name);
  load_sampler_sets(store, others, stored);
  std::vector<analysis::SamplerSpec> built = checked_samplers(others, stored);
  std::vector<analysis::SamplerSpec> samplers;
  std::size_t next_other = 0;
  for (const std::string& name : r.samplers) {
    if (name == "zsobol") {
      samplers.push_back(analysis::zsobol_sampler(r.width));
    } else if (name.rfind("fpo-screen", 0) == 0) {
      samplers.push_back(analysis::library_screen_sampler(name, r.path, analysis::library_screen_method(name)));
      for (const std::uint32_t spp : r.spps) {
        try {
          samplers.back().make(spp, 0);  // a missing key tile: refused before any work
        } catch (const std::invalid_argument& e) {
          throw UsageError(e.what());
        }
      }
    } else if (name.rfind("screen-keys", 0) == 0) {
      const auto [method, shift] = screen_keys_source(name);
      std::vector<std::uint32_t> set_spps;
      for (const std::uint32_t spp : r.spps)
        if (spp >= 2) set_spps.push_back(spp);
      auto sets = std::make_shared<analysis::SetsBySpp>();
      if (!set_spps.empty()) sets = load_stored_sets(store, method, {}, set_spps).sets;
      analysis::ScreenKeysOptions keys = r.keys;
      keys.shift = shift;
      analysis::SamplerSpec spec = analysis::screen_keys_sampler(sets, keys);
      spec.name = name;
      samplers.push_back(spec);
    } else {
      samplers.push_back(built[next_other++]);
    }
  }
  return samplers;
}

// Seed 0's error images of one (integrand, spp), every sampler side by side
// on one grey scale (mid grey 0, black and white +-3 times the largest RMS),
// cropped to at most 64 x 64 around where the integrand has its detail.
std::string error_crops_pgm(const std::vector<const analysis::ScreenCell*>& row, int width) {
  const int crop = std::min(width, 64), gap = 2;
  int x0 = 0, y0 = 0;
  if (row.front()->integrand == "screen-disc") {  // the disc's left edge
    x0 = std::clamp(static_cast<int>(0.19 * width) - crop / 2, 0, width - crop);
    y0 = std::clamp(static_cast<int>(0.47 * width) - crop / 2, 0, width - crop);
  }
  double rms = 0;
  for (const analysis::ScreenCell* c : row) rms = std::max(rms, std::sqrt(c->mse));
  const double scale = rms > 0 ? 127.0 / (3 * rms) : 0.0;
  const int total = static_cast<int>(row.size()) * (crop + gap) - gap;
  std::string out = "P5\n" + std::to_string(total) + " " + std::to_string(crop) + "\n255\n";
  for (int y = 0; y < crop; ++y)
    for (int x = 0; x < total; ++x) {
      const std::size_t which = static_cast<std::size_t>(x / (crop + gap));
      const int cx = x % (crop + gap);
      if (cx >= crop) {
        out += static_cast<char>(255);
        continue;
      }
      const double e = row[which]->first_error[static_cast<std::size_t>(y0 + y) * width + (x0 + cx)];
      out += static_cast<char>(static_cast<unsigned char>(std::clamp(128.0 + scale * e, 0.0, 255.0)));
    }
  return out;
}

void write_whole(const std::string& path, const std::string& bytes) {
  OutputFile file(path);
  file.write(bytes);
  file.commit();
}

void write_screen_outputs(const ScreenRequest& r, const std::vector<analysis::ScreenCell>& cells,
                          const std::string& table) {
  std::error_code error;
  std::filesystem::create_directories(r.dir, error);
  if (error) throw std::runtime_error("cannot create '" + r.dir + "': " + error.message());
  write_whole(r.dir + "/screen.txt", table);
  write_whole(r.dir + "/screen-spectrum.csv", analysis::screen_spectrum_csv(cells, r.width));
  std::map<std::pair<std::string, std::uint32_t>, std::vector<const analysis::ScreenCell*>> rows;
  for (const analysis::ScreenCell& c : cells) rows[{c.integrand, c.spp}].push_back(&c);
  for (const auto& [key, row] : rows)
    write_whole(r.dir + "/screen-errors-" + key.first + "-" + std::to_string(key.second) + ".pgm",
                error_crops_pgm(row, r.width));
}

int run_screen_mode(const Options& options) {
  const ScreenRequest r = parse_screen(options);
  std::vector<analysis::SamplerSpec> samplers;
  {
    const Store store = Store::open(r.path, Store::Mode::Inspect);
    SetsByMethod stored;
    samplers = screen_samplers(r, store, stored);
  }
  std::vector<std::unique_ptr<analysis::RenderIntegrand>> integrands;
  for (const std::string& name : analysis::screen_integrand_names())
    integrands.push_back(analysis::make_screen_integrand(name, r.width));
  const std::vector<analysis::ScreenCell> cells =
      analysis::run_screen_bench(integrands, samplers, r.spps, r.seeds, [&](const analysis::ScreenCell& c) {
        if (!r.quiet)
          std::fprintf(stderr, "%s spp=%u %s: MSE %.4e, blurred %.4e\n", c.integrand.c_str(), c.spp, c.sampler.c_str(),
                       c.mse, c.blur1);
      });
  const std::string table = "screen-space error, " + std::to_string(r.width) + "x" + std::to_string(r.width) +
                            " pixels, " + std::to_string(r.seeds) + " images per cell; ratios to fpo\n" +
                            analysis::format_screen_bench(cells, "fpo");
  std::fputs(table.c_str(), stdout);
  write_screen_outputs(r, cells, table);
  for (const std::string& name : r.samplers)  // the library's keys over 8 accumulated frames
    if (name.rfind("fpo-screen", 0) == 0) {
      const std::string frames = "8 accumulated frames, ratios to keyless x8\n" +
                                 analysis::format_screen_bench(
                                     analysis::run_screen_frames(
                                         integrands, r.path, analysis::library_screen_method(name), r.spps, r.seeds, 8),
                                     "keyless x8");
      std::fputs(frames.c_str(), stdout);
      write_whole(r.dir + "/screen-frames.txt", frames);
      break;
    }
  std::printf("wrote %s/screen.txt, screen-spectrum.csv and screen-errors-*.pgm\n", r.dir.c_str());
  return kExitOk;
}

}  // namespace

int run_render_bench(const std::vector<std::string>& args) {
  const Options options(args, {{"store", true},
                               {"spp", true},
                               {"seeds", true},
                               {"size", true},
                               {"integrands", true},
                               {"samplers", true},
                               {"method", true},
                               {"set-seeds", true},
                               {"scene-seed", true},
                               {"prefix-n", true},
                               {"missing-spp", true},
                               {"quiet", false},
                               {"screen", true},
                               {"key-tile", true},
                               {"key-integrands", true},
                               {"key-sweeps", true}});
  if (options.help()) {
    std::fputs(kHelp, stdout);
    return kExitOk;
  }
  if (options.has("screen")) return run_screen_mode(options);
  for (const char* name : {"key-tile", "key-integrands", "key-sweeps"})
    if (options.has(name)) throw UsageError(std::string("--") + name + " needs --screen");
  const RenderBenchRequest request = parse_render_bench(options);
  const analysis::RenderBenchOptions& bench = request.bench;
  Store store = Store::open(request.path, Store::Mode::CreateOrOpen);
  SetsByMethod stored;
  const std::map<std::string, std::string> sets_of_sampler = load_sampler_sets(store, request, stored);
  std::vector<analysis::SamplerSpec> samplers = checked_samplers(request, stored);

  std::vector<std::unique_ptr<analysis::RenderIntegrand>> integrands;
  for (const std::string& name : request.integrand_names)
    integrands.push_back(analysis::make_render_integrand(name, static_cast<int>(request.width), request.scene_seed));
  const std::vector<analysis::RenderBenchCell> cells =
      analysis::run_render_bench(integrands, samplers, bench, [&](const analysis::RenderBenchCell& c) {
        if (!request.quiet)
          std::fprintf(stderr, "%s spp=%u %s: MSE %.4e\n", c.integrand.c_str(), c.spp, c.sampler.c_str(), c.mse);
      });
  std::fputs(analysis::format_render_bench(cells).c_str(), stdout);
  samplers.clear();  // closes the library samplers' read-only store handles before the write
  save_render_bench(store, cells, request.scene_seed, sets_of_sampler);
  std::printf("stored %zu rows (%llux%llu pixels, %u images each) in %s: table render_bench_result\n", cells.size(),
              static_cast<unsigned long long>(request.width), static_cast<unsigned long long>(request.width),
              bench.seeds, request.path.c_str());
  return kExitOk;
}

}  // namespace fpo::gen
