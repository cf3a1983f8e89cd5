// SPDX-License-Identifier: GPL-3.0-or-later
// fpo spectrum: the averaged periodogram of stored sets as an EXR image, the
// radial spectrum as CSV, and the summary numbers into the store.
#include "analysis/measures/spectrum.h"

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "analysis/measures/exr_image.h"
#include "cmd/cli.h"
#include "store/analysis_records.h"
#include "util/output_file.h"

namespace fpo::gen {

namespace {

constexpr const char* kHelp =
    R"(usage: fpo spectrum --store PATH --method M --n N [--seeds LIST] [--size S] --out FILE.exr

Averages the periodogram P(k) = |sum_j exp(-2 pi i k.x_j)|^2 / n of the stored
sets of (M, N) over integer frequencies k in [-S/2, S/2)^2 (exact double sums;
S^2 n work per set) and writes:
  FILE.exr   one FLOAT channel "Y", DC at pixel (S/2, S/2)
  FILE.csv   per ring r (round(|k|) = r): ring,frequency,count,raps,anisotropy_db
and stores per (M, N, S) the effective Nyquist frequency and the oscillation
strength (table spectrum_summary; definitions in data-schema/README.md).
Frequencies are reported in units of sqrt(n).

options:
  --store PATH   an existing store (upgraded if older)
  --method M     stored method, e.g. fpo-global, random, jittered (fpo = fpo-global)
  --n N          point count
  --seeds LIST   seeds to average (default: every stored seed)
  --size S       even, 8 to 4096 (default 256)
  --out FILE     the EXR file to write; the CSV goes beside it
  --help         this text
)";

std::string join(const std::vector<std::uint64_t>& values) {
  std::string text;
  for (const std::uint64_t v : values) text += (text.empty() ? "" : ",") + std::to_string(v);
  return text;
}

}  // namespace

int run_spectrum(const std::vector<std::string>& args) {
  const Options options(
      args, {{"store", true}, {"method", true}, {"n", true}, {"seeds", true}, {"size", true}, {"out", true}});
  if (options.help()) {
    std::fputs(kHelp, stdout);
    return kExitOk;
  }
  const std::string path = options.required("store");
  const std::string method = stored_method_name(options.required("method"));
  const std::uint64_t n = options.get_uint("n", 0);
  if (!options.has("n")) throw UsageError("missing required option '--n'");
  if (n < 2 || n > UINT32_MAX) throw UsageError("n must be at least 2");
  const std::uint64_t size = options.get_uint("size", 256);
  if (size < 8 || size > 4096 || size % 2 != 0) throw UsageError("--size must be even, from 8 to 4096");
  const std::string out = options.required("out");
  const std::vector<std::uint64_t> seeds = options.get_list("seeds");
  if (!std::ifstream(path)) throw StoreError("no store at '" + path + "'");

  // Read first, without writing: a refused request (no such set) leaves an
  // older store as it was; only a result to save upgrades it.
  std::vector<std::uint64_t> used;
  const std::vector<PointList> sets =
      load_sets(Store::open(path, Store::Mode::Inspect), method, static_cast<std::uint32_t>(n), seeds, &used);
  const analysis::Periodogram p = analysis::periodogram(sets, static_cast<int>(size));
  const std::vector<analysis::SpectrumRing> rings = analysis::radial_spectrum(p);
  const analysis::EffectiveNyquist nyquist = analysis::effective_nyquist(p);
  const analysis::Oscillation oscillation = analysis::oscillation_strength(rings);

  // Both files are written whole under temporary names first; only then are
  // they put in place, so a failed write leaves neither.
  const std::string csv = replace_extension(out, ".csv");
  OutputFile image(out, OutputFile::Use::ByName);
  write_exr_file(image, analysis::periodogram_image(p));
  OutputFile csv_file(csv);
  std::ostringstream csv_text;
  analysis::write_spectrum_csv(csv_text, rings);
  csv_file.write(csv_text.str());
  csv_file.commit();
  image.commit();

  SpectrumSummary summary;
  summary.method = method;
  summary.n = static_cast<std::uint32_t>(n);
  summary.size = static_cast<int>(size);
  summary.sets = sets.size();
  summary.seeds = join(used);
  if (nyquist.within_range) summary.effective_nyquist = nyquist.frequency;
  summary.oscillation = oscillation.peak;
  summary.oscillation_frequency = oscillation.frequency;
  Store store = Store::open(path, Store::Mode::CreateOrOpen);
  save_spectrum_summary(store, summary);

  std::printf("%s n=%llu, %zu sets, S=%llu: effective Nyquist %s%.4f, oscillation %.3f at %.3f (units of sqrt(n))\n",
              method.c_str(), static_cast<unsigned long long>(n), sets.size(), static_cast<unsigned long long>(size),
              nyquist.within_range ? "" : ">= ", nyquist.frequency, oscillation.peak, oscillation.frequency);
  std::printf("wrote %s and %s\n", out.c_str(), csv.c_str());
  return finish_writing(store, "spectrum", kExitOk);
}

}  // namespace fpo::gen
