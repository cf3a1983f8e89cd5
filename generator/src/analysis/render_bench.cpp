// SPDX-License-Identifier: GPL-3.0-or-later
#include "analysis/render_bench.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <vector>

namespace fpo::gen::analysis {
namespace {

constexpr std::uint32_t kMaxDimensions = 2;

struct Moments {
  double sum = 0, sum2 = 0;
  std::size_t count = 0;
  void add(double x) {
    sum += x;
    sum2 += x * x;
    ++count;
  }
  double mean() const { return sum / static_cast<double>(count); }
  // The standard error of the mean, from the sample variance.
  double stderr_of_mean() const {
    if (count < 2) return std::numeric_limits<double>::quiet_NaN();
    const double m = mean();
    const double var = std::max(0.0, (sum2 - static_cast<double>(count) * m * m) / static_cast<double>(count - 1));
    return std::sqrt(var / static_cast<double>(count));
  }
};

RenderBenchCell run_cell(const RenderIntegrand& f, const SamplerSpec& spec, std::uint32_t spp, std::uint32_t seeds) {
  const auto width = static_cast<std::uint32_t>(f.width());
  const std::uint32_t dims = f.dimensions();
  Moments per_seed_mse, errors;
  // Dimension d's samples of one pixel, then sample i across dimensions.
  std::vector<Point2> pattern(static_cast<std::size_t>(dims) * spp);
  Point2 samples[kMaxDimensions];
  for (std::uint32_t seed = 0; seed < seeds; ++seed) {
    const std::unique_ptr<RenderSampler> sampler = spec.make(spp, seed);
    double squared = 0;
    for (std::size_t pixel = 0; pixel < f.pixels(); ++pixel) {
      const auto px = static_cast<std::uint32_t>(pixel % width), py = static_cast<std::uint32_t>(pixel / width);
      for (std::uint32_t d = 0; d < dims; ++d) sampler->pixel_samples(px, py, d, spp, &pattern[std::size_t{d} * spp]);
      double sum = 0;
      for (std::uint32_t i = 0; i < spp; ++i) {
        for (std::uint32_t d = 0; d < dims; ++d) samples[d] = pattern[std::size_t{d} * spp + i];
        sum += f.value(pixel, samples);
      }
      const double error = sum / spp - f.reference(pixel);
      squared += error * error;
      errors.add(error);
    }
    per_seed_mse.add(squared / static_cast<double>(f.pixels()));
  }
  RenderBenchCell cell;
  cell.integrand = f.name();
  cell.sampler = spec.name;
  cell.spp = spp;
  cell.width = f.width();
  cell.seeds = seeds;
  cell.mse = per_seed_mse.mean();
  cell.mse_stderr = per_seed_mse.stderr_of_mean();
  cell.mean_error = errors.mean();
  cell.mean_error_stderr = errors.stderr_of_mean();
  cell.ratio_to_random = cell.ratio_stderr = std::numeric_limits<double>::quiet_NaN();
  return cell;
}

}  // namespace

std::vector<RenderBenchCell> run_render_bench(const std::vector<std::unique_ptr<RenderIntegrand>>& integrands,
                                              const std::vector<SamplerSpec>& samplers,
                                              const RenderBenchOptions& options,
                                              const std::function<void(const RenderBenchCell&)>& progress) {
  if (options.seeds < 2) throw std::invalid_argument("render benchmark: at least 2 seeds (for standard errors)");
  if (options.spp.empty()) throw std::invalid_argument("render benchmark: no spp");
  for (const auto& f : integrands)
    if (f->dimensions() < 1 || f->dimensions() > kMaxDimensions)
      throw std::invalid_argument(std::string("render benchmark: integrand ") + f->name() + " has too many dimensions");
  // Refuse an spp a sampler cannot serve before any work.
  for (const SamplerSpec& spec : samplers)
    for (const std::uint32_t spp : options.spp) {
      if (spp < 1) throw std::invalid_argument("render benchmark: spp must be at least 1");
      spec.make(spp, 0);
    }

  std::vector<RenderBenchCell> cells;
  for (const auto& f : integrands)
    for (const std::uint32_t spp : options.spp) {
      const std::size_t first = cells.size();
      for (const SamplerSpec& spec : samplers) {
        cells.push_back(run_cell(*f, spec, spp, options.seeds));
        if (progress) progress(cells.back());
      }
      const RenderBenchCell* random = nullptr;
      for (std::size_t i = first; i < cells.size(); ++i)
        if (cells[i].sampler == "random") random = &cells[i];
      if (!random || !(random->mse > 0)) continue;
      for (std::size_t i = first; i < cells.size(); ++i) {
        RenderBenchCell& c = cells[i];
        c.ratio_to_random = c.mse / random->mse;
        const double a = c.mse > 0 ? c.mse_stderr / c.mse : 0, b = random->mse_stderr / random->mse;
        c.ratio_stderr = &c == random ? 0 : c.ratio_to_random * std::sqrt(a * a + b * b);
      }
    }
  return cells;
}

std::string format_render_bench(const std::vector<RenderBenchCell>& cells) {
  std::string out;
  char line[256];
  std::snprintf(line, sizeof line, "%-16s %5s %-16s %22s %18s %9s\n", "integrand", "spp", "sampler", "MSE +- s.e.",
                "ratio to random", "bias/s.e.");
  out += line;
  for (const RenderBenchCell& c : cells) {
    const double z = c.mean_error_stderr > 0 ? c.mean_error / c.mean_error_stderr : 0;
    std::snprintf(line, sizeof line, "%-16s %5u %-16s %11.4e +- %7.1e %8.4f +- %6.4f %9.2f\n", c.integrand.c_str(),
                  c.spp, c.sampler.c_str(), c.mse, c.mse_stderr, c.ratio_to_random, c.ratio_stderr, z);
    out += line;
  }
  return out;
}

}  // namespace fpo::gen::analysis
