// SPDX-License-Identifier: GPL-3.0-or-later
#include "analysis/render_screen.h"

#include <fpo/fpo.h>
#include <fpo/sample_format.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <map>
#include <mutex>
#include <stdexcept>
#include <utility>

#include "analysis/disc_square_area.h"
#include "methods/baselines/index_permutation.h"
#include "methods/baselines/owen_sobol.h"
#include "torus/random_points.h"

namespace fpo::gen::analysis {
namespace {

// ---------------------------------------------------------------- measures

// The 1D periodic kernel whose DFT is exp(-2 pi^2 sigma^2 f^2) (f the signed
// frequency k / W): the blur is separable because the response is.
std::vector<double> blur_kernel(int width, double sigma) {
  std::vector<double> kernel(static_cast<std::size_t>(width), 0.0);
  for (int d = 0; d < width; ++d) {
    double sum = 0;
    for (int k = 0; k < width; ++k) {
      const double f = static_cast<double>(k <= width / 2 ? k : k - width) / width;
      sum += std::exp(-2 * M_PI * M_PI * sigma * sigma * f * f) * std::cos(2 * M_PI * k * d / width);
    }
    kernel[static_cast<std::size_t>(d)] = sum / width;
  }
  return kernel;
}

std::vector<std::complex<double>> dft_rows(const std::vector<std::complex<double>>& in, int width) {
  std::vector<std::complex<double>> twiddle(static_cast<std::size_t>(width));
  for (int k = 0; k < width; ++k) twiddle[static_cast<std::size_t>(k)] = std::polar(1.0, -2 * M_PI * k / width);
  std::vector<std::complex<double>> out(in.size());
  for (int y = 0; y < width; ++y)
    for (int k = 0; k < width; ++k) {
      std::complex<double> sum = 0;
      for (int x = 0; x < width; ++x)
        sum += in[static_cast<std::size_t>(y) * width + x] * twiddle[static_cast<std::size_t>((k * x) % width)];
      out[static_cast<std::size_t>(y) * width + k] = sum;
    }
  return out;
}

std::vector<std::complex<double>> transpose(const std::vector<std::complex<double>>& in, int width) {
  std::vector<std::complex<double>> out(in.size());
  for (int y = 0; y < width; ++y)
    for (int x = 0; x < width; ++x)
      out[static_cast<std::size_t>(x) * width + y] = in[static_cast<std::size_t>(y) * width + x];
  return out;
}

// ---------------------------------------------------------------- integrands

class ScreenIntegrand : public RenderIntegrand {
 public:
  ScreenIntegrand(const char* name, int width) : name_(name) { width_ = width; }
  const char* name() const override { return name_; }
  std::uint32_t dimensions() const override { return 1; }

 protected:
  double px(std::size_t pixel) const { return static_cast<double>(pixel % static_cast<std::size_t>(width_)); }
  double py(std::size_t pixel) const { return static_cast<double>(pixel / static_cast<std::size_t>(width_)); }
  void fill_reference(const std::function<double(double, double)>& reference) {
    reference_.resize(static_cast<std::size_t>(width_) * width_);
    for (std::size_t p = 0; p < reference_.size(); ++p) reference_[p] = reference(px(p), py(p));
  }

 private:
  const char* name_;
};

class ScreenLight final : public ScreenIntegrand {
 public:
  explicit ScreenLight(int width) : ScreenIntegrand("screen-light", width) {
    fill_reference([this](double x, double y) {
      // integral over v of clamp(t - a v, 0, 1); t - a v <= t < 1 here.
      const double t = threshold(x, y);
      return t >= kSlope ? t - kSlope / 2 : t * t / (2 * kSlope);
    });
  }
  double value(std::size_t pixel, const Point2* s) const override {
    return s[0].x + kSlope * s[0].y < threshold(px(pixel), py(pixel)) ? 1.0 : 0.0;
  }

 private:
  static constexpr double kSlope = 0.35;
  double threshold(double x, double y) const {
    return 0.55 + 0.4 * std::sin(2 * M_PI * x / (0.9 * width_)) * std::cos(2 * M_PI * y / (0.7 * width_));
  }
};

class ScreenDisc final : public ScreenIntegrand {
 public:
  explicit ScreenDisc(int width)
      : ScreenIntegrand("screen-disc", width), cx_(0.52 * width), cy_(0.47 * width), r_(0.33 * width) {
    fill_reference([this](double x, double y) { return disc_square_area(cx_ - x, cy_ - y, r_); });
  }
  double value(std::size_t pixel, const Point2* s) const override {
    const double dx = px(pixel) + s[0].x - cx_, dy = py(pixel) + s[0].y - cy_;
    return dx * dx + dy * dy <= r_ * r_ ? 1.0 : 0.0;
  }

 private:
  double cx_, cy_, r_;
};

class ScreenSmooth final : public ScreenIntegrand {
 public:
  explicit ScreenSmooth(int width) : ScreenIntegrand("screen-smooth", width) {
    fill_reference([](double x, double y) {
      const double ix = (std::cos(kW * x) - std::cos(kW * (x + 1))) / kW;
      const double iy = (std::cos(kW * y) - std::cos(kW * (y + 1))) / kW;
      return ix * iy + 1.0;
    });
  }
  double value(std::size_t pixel, const Point2* s) const override {
    return std::sin(kW * (px(pixel) + s[0].x)) * std::sin(kW * (py(pixel) + s[0].y)) + 1.0;
  }

 private:
  static constexpr double kW = 0.9;
};

// ---------------------------------------------------------------- samplers

constexpr std::uint8_t kPermutations4[24][4] = {
    {0, 1, 2, 3}, {0, 1, 3, 2}, {0, 2, 1, 3}, {0, 2, 3, 1}, {0, 3, 1, 2}, {0, 3, 2, 1}, {1, 0, 2, 3}, {1, 0, 3, 2},
    {1, 2, 0, 3}, {1, 2, 3, 0}, {1, 3, 0, 2}, {1, 3, 2, 0}, {2, 0, 1, 3}, {2, 0, 3, 1}, {2, 1, 0, 3}, {2, 1, 3, 0},
    {2, 3, 0, 1}, {2, 3, 1, 0}, {3, 0, 1, 2}, {3, 0, 2, 1}, {3, 1, 0, 2}, {3, 1, 2, 0}, {3, 2, 0, 1}, {3, 2, 1, 0}};

class ZSobolSampler final : public RenderSampler {
 public:
  ZSobolSampler(std::uint32_t spp, std::uint64_t seed, int levels) : spp_(spp), seed_(seed), levels_(levels) {}
  Point2 sample(std::uint32_t px, std::uint32_t py, std::uint32_t dim, std::uint32_t index) const override {
    const std::uint64_t stream = splitmix_finalize(seed_ ^ (std::uint64_t{dim} * 0x9e3779b97f4a7c15ull));
    const std::uint32_t m = zsobol_pixel_index(px, py, levels_, stream);
    const std::uint32_t i = permute_index(index, spp_, sampler_key(fpo_hash(px, py, dim, seed_), 2));
    const ScrambledPoint2 p = owen_sobol_point(m * spp_ + i, stream);
    return {p.x, p.y};
  }

 private:
  std::uint32_t spp_;
  std::uint64_t seed_;
  int levels_;
};

class ScreenKeysSampler final : public RenderSampler {
 public:
  ScreenKeysSampler(std::shared_ptr<const std::vector<PointList>> sets,
                    std::shared_ptr<const std::vector<ScreenKey>> keys, std::uint32_t tile, std::uint64_t seed,
                    ScreenKeyShift shift)
      : sets_(std::move(sets)), keys_(std::move(keys)), tile_(tile), seed_(seed), shift_(shift) {}
  Point2 sample(std::uint32_t px, std::uint32_t py, std::uint32_t dim, std::uint32_t index) const override {
    const std::uint64_t look = splitmix_finalize(std::uint64_t{dim} * 0x9e3779b97f4a7c15ull ^ 0x10c);
    const std::uint32_t lx = (px + static_cast<std::uint32_t>(look)) % tile_;
    const std::uint32_t ly = (py + static_cast<std::uint32_t>(look >> 32)) % tile_;
    const ScreenKey& key = (*keys_)[static_cast<std::size_t>(ly) * tile_ + lx];
    const PointList& set = (*sets_)[key.set];
    const std::uint32_t n = static_cast<std::uint32_t>(set.size());
    const Point2& p = set[permute_index(index, n, sampler_key(fpo_hash(px, py, dim, seed_), 2))];
    const std::uint64_t tile_hash = fpo_hash(px / tile_, py / tile_, dim, seed_ ^ 0x5cee5cee5cee5ceeull);
    const Point2 g{hashed_unit(tile_hash, 0, 0), hashed_unit(tile_hash, 0, 1)};
    return apply_screen_shift(shift_, apply_screen_shift(shift_, p, key.offset), g);
  }

 private:
  std::shared_ptr<const std::vector<PointList>> sets_;
  std::shared_ptr<const std::vector<ScreenKey>> keys_;
  std::uint32_t tile_;
  std::uint64_t seed_;
  ScreenKeyShift shift_;
};

// The keys of each spp, optimised once and shared by every image seed.
struct ScreenKeysCache {
  std::shared_ptr<const SetsBySpp> sets;
  ScreenKeysOptions options;
  std::mutex mutex;
  std::map<std::uint32_t,
           std::pair<std::shared_ptr<const std::vector<PointList>>, std::shared_ptr<const std::vector<ScreenKey>>>>
      by_spp;
};

double mean_of(const std::vector<double>& v) {
  double s = 0;
  for (const double x : v) s += x;
  return s / static_cast<double>(v.size());
}

double stderr_of(const std::vector<double>& v) {
  const double m = mean_of(v);
  double s = 0;
  for (const double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size() - 1) / static_cast<double>(v.size()));
}

double mean_square(const std::vector<double>& v) {
  double s = 0;
  for (const double x : v) s += x * x;
  return s / static_cast<double>(v.size());
}

std::vector<double> error_image(const RenderIntegrand& integrand, const RenderSampler& sampler, std::uint32_t spp) {
  const auto W = static_cast<std::uint32_t>(integrand.width());
  std::vector<double> error(integrand.pixels());
  std::vector<Point2> samples(spp);
  for (std::uint32_t py = 0; py < W; ++py)
    for (std::uint32_t px = 0; px < W; ++px) {
      const std::size_t pixel = static_cast<std::size_t>(py) * W + px;
      sampler.pixel_samples(px, py, 0, spp, samples.data());
      double sum = 0;
      for (std::uint32_t i = 0; i < spp; ++i) sum += integrand.value(pixel, &samples[i]);
      error[pixel] = sum / spp - integrand.reference(pixel);
    }
  return error;
}

// ---------------------------------------------------------------- the library's screen keys

using LibraryStore = std::shared_ptr<fpo_store>;
using LibrarySamplerHandle = std::shared_ptr<fpo_sampler>;

LibraryStore open_library_store(const std::string& path) {
  fpo_store* raw = nullptr;
  if (fpo_store_open(path.c_str(), nullptr, &raw) != FPO_OK)
    throw std::invalid_argument("fpo_store_open: " + std::string(fpo_open_errmsg()));
  return LibraryStore(raw, fpo_store_close);
}

// A library sampler of (spp, seed); screen keys or the method's default.
LibrarySamplerHandle library_sampler_of(const LibraryStore& store, const std::string& name, const std::string& method,
                                        bool screen, std::uint32_t spp, std::uint64_t seed) {
  if (seed > UINT32_MAX) throw std::invalid_argument(name + ": the library's seed is 32 bits");
  fpo_sampler_options options;
  fpo_sampler_options_init(&options, spp);
  options.seed = static_cast<std::uint32_t>(seed);
  options.method = method.c_str();
  options.missing_spp = FPO_MISSING_SPP_FAIL;
  options.screen = screen ? FPO_SCREEN_KEYS : FPO_SCREEN_NONE;
  fpo_sampler* raw = nullptr;
  if (fpo_sampler_create(store.get(), &options, &raw) != FPO_OK)
    throw std::invalid_argument(name + ": " + fpo_store_errmsg(store.get()));
  return LibrarySamplerHandle(raw, fpo_sampler_destroy);
}

// Frame `frame` of a library sampler; benchmark dimension 0 is the pixel
// dimension (render_library_sampler.h's mapping).
class LibraryFrameSampler final : public RenderSampler {
 public:
  LibraryFrameSampler(LibrarySamplerHandle sampler, std::uint32_t frame)
      : sampler_(std::move(sampler)), frame_(frame) {}
  Point2 sample(std::uint32_t px, std::uint32_t py, std::uint32_t dim, std::uint32_t index) const override {
    float xy[2] = {0, 0};
    const std::uint32_t library_dim = dim == 0 ? FPO_SAMPLE_PIXEL_DIM : dim - 1;
    if (fpo_sampler_sample_2d_frame(sampler_.get(), px, py, index, library_dim, frame_, xy) != FPO_OK)
      throw std::invalid_argument("fpo_sampler_sample_2d_frame refused sample " + std::to_string(index));
    return {static_cast<double>(xy[0]), static_cast<double>(xy[1])};
  }

 private:
  LibrarySamplerHandle sampler_;
  std::uint32_t frame_;
};

// The error of the mean of `frames` frames' estimates; frame f from make(f).
std::vector<double> accumulated_error(const RenderIntegrand& integrand,
                                      const std::function<std::unique_ptr<RenderSampler>(std::uint32_t)>& make,
                                      std::uint32_t spp, std::uint32_t frames) {
  std::vector<double> mean(integrand.pixels(), 0.0);
  for (std::uint32_t f = 0; f < frames; ++f) {
    const std::vector<double> error = error_image(integrand, *make(f), spp);
    for (std::size_t p = 0; p < mean.size(); ++p) mean[p] += error[p] / frames;
  }
  return mean;
}

}  // namespace

std::string library_screen_method(const std::string& name) {
  const std::string stem = "fpo-screen";
  if (name == stem) return "fpo-net";
  if (name.rfind(stem + ":", 0) != 0) return "";
  if (name.size() == stem.size() + 1) throw std::invalid_argument("'" + name + "' names no method");
  return name.substr(stem.size() + 1);
}

SamplerSpec library_screen_sampler(const std::string& name, const std::string& path, const std::string& method) {
  const LibraryStore store = open_library_store(path);
  return {name, [name, store, method](std::uint32_t spp, std::uint64_t seed) -> std::unique_ptr<RenderSampler> {
            return std::make_unique<LibraryFrameSampler>(library_sampler_of(store, name, method, true, spp, seed), 0);
          }};
}

std::vector<ScreenCell> run_screen_frames(const std::vector<std::unique_ptr<RenderIntegrand>>& integrands,
                                          const std::string& path, const std::string& method,
                                          const std::vector<std::uint32_t>& spps, std::uint32_t seeds,
                                          std::uint32_t frames) {
  if (seeds < 2 || frames < 1) throw std::invalid_argument("accumulated frames need 2 seeds and 1 frame");
  const LibraryStore store = open_library_store(path);
  const std::string suffix = " x" + std::to_string(frames);
  struct Row {
    std::string name;
    bool screen, frame_index;
  };
  const Row rows[] = {{"keyless" + suffix, false, false},
                      {"fpo-screen" + suffix + " seeds", true, false},
                      {"fpo-screen" + suffix + " frames", true, true}};
  std::vector<ScreenCell> cells;
  for (const auto& integrand : integrands)
    for (const std::uint32_t spp : spps)
      for (const Row& row : rows) {
        std::vector<double> mse, blur1, blur2;
        for (std::uint32_t s = 0; s < seeds; ++s) {
          const auto make = [&](std::uint32_t f) -> std::unique_ptr<RenderSampler> {
            const std::uint64_t seed = row.frame_index ? s : std::uint64_t{s} * frames + f;
            return std::make_unique<LibraryFrameSampler>(
                library_sampler_of(store, row.name, method, row.screen, spp, seed), row.frame_index ? f : 0);
          };
          const std::vector<double> error = accumulated_error(*integrand, make, spp, frames);
          mse.push_back(mean_square(error));
          blur1.push_back(mean_square(periodic_blur(error, integrand->width(), 1.0)));
          blur2.push_back(mean_square(periodic_blur(error, integrand->width(), 2.0)));
        }
        ScreenCell cell;
        cell.integrand = integrand->name();
        cell.sampler = row.name;
        cell.spp = spp;
        cell.seeds = seeds;
        cell.mse = mean_of(mse), cell.mse_se = stderr_of(mse);
        cell.blur1 = mean_of(blur1), cell.blur1_se = stderr_of(blur1);
        cell.blur2 = mean_of(blur2), cell.blur2_se = stderr_of(blur2);
        cells.push_back(std::move(cell));
      }
  return cells;
}

std::vector<double> periodic_blur(const std::vector<double>& image, int width, double sigma) {
  if (width < 1 || image.size() != static_cast<std::size_t>(width) * width)
    throw std::invalid_argument("periodic_blur: the image must be width x width");
  const std::vector<double> kernel = blur_kernel(width, sigma);
  std::vector<double> rows(image.size(), 0.0), out(image.size(), 0.0);
  const auto at = [width](int x, int y) { return static_cast<std::size_t>(y) * width + x; };
  for (int y = 0; y < width; ++y)
    for (int x = 0; x < width; ++x)
      for (int d = 0; d < width; ++d)
        rows[at(x, y)] += kernel[static_cast<std::size_t>(d)] * image[at((x - d + width) % width, y)];
  for (int y = 0; y < width; ++y)
    for (int x = 0; x < width; ++x)
      for (int d = 0; d < width; ++d)
        out[at(x, y)] += kernel[static_cast<std::size_t>(d)] * rows[at(x, (y - d + width) % width)];
  return out;
}

std::vector<double> radial_power_spectrum(const std::vector<double>& image, int width) {
  if (width < 2 || image.size() != static_cast<std::size_t>(width) * width)
    throw std::invalid_argument("radial_power_spectrum: the image must be width x width, width >= 2");
  std::vector<std::complex<double>> c(image.begin(), image.end());
  c = transpose(dft_rows(transpose(dft_rows(c, width), width), width), width);
  std::vector<double> sums(static_cast<std::size_t>(width / 2), 0.0), counts(sums.size(), 0.0);
  for (int ky = 0; ky < width; ++ky)
    for (int kx = 0; kx < width; ++kx) {
      const int fx = kx <= width / 2 ? kx : kx - width, fy = ky <= width / 2 ? ky : ky - width;
      const auto r = static_cast<std::size_t>(std::lround(std::hypot(fx, fy)));
      if (r >= sums.size()) continue;
      sums[r] += std::norm(c[static_cast<std::size_t>(ky) * width + kx]) / static_cast<double>(image.size());
      counts[r] += 1;
    }
  for (std::size_t r = 0; r < sums.size(); ++r) sums[r] /= counts[r] > 0 ? counts[r] : 1;
  return sums;
}

const std::vector<std::string>& screen_integrand_names() {
  static const std::vector<std::string> names = {"screen-light", "screen-disc", "screen-smooth"};
  return names;
}

std::unique_ptr<RenderIntegrand> make_screen_integrand(const std::string& name, int width) {
  if (width < 8 || width > 1024) throw std::invalid_argument("screen integrands need a width in [8, 1024]");
  if (name == "screen-light") return std::make_unique<ScreenLight>(width);
  if (name == "screen-disc") return std::make_unique<ScreenDisc>(width);
  if (name == "screen-smooth") return std::make_unique<ScreenSmooth>(width);
  throw std::invalid_argument("unknown screen integrand '" + name + "'");
}

std::uint32_t zsobol_pixel_index(std::uint32_t px, std::uint32_t py, int levels, std::uint64_t key) {
  std::uint32_t morton = 0;
  for (int b = 0; b < levels; ++b) morton |= (((px >> b) & 1u) << (2 * b)) | (((py >> b) & 1u) << (2 * b + 1));
  std::uint32_t out = 0;
  for (int level = levels - 1; level >= 0; --level) {
    const std::uint32_t higher = level + 1 < 16 ? morton >> (2 * (level + 1)) : 0;
    const std::uint64_t h = splitmix_finalize(key ^ splitmix_finalize((std::uint64_t{higher} << 5) | level));
    out |= std::uint32_t{kPermutations4[h % 24][(morton >> (2 * level)) & 3u]} << (2 * level);
  }
  return out;
}

SamplerSpec zsobol_sampler(int width) {
  int levels = 0;
  while ((1 << levels) < width) ++levels;
  return {"zsobol", [levels](std::uint32_t spp, std::uint64_t seed) -> std::unique_ptr<RenderSampler> {
            if (spp == 0 || (spp & (spp - 1)) != 0 || (std::uint64_t{spp} << (2 * levels)) > (std::uint64_t{1} << 32))
              throw std::invalid_argument("zsobol needs spp a power of two and spp * pixels <= 2^32");
            return std::make_unique<ZSobolSampler>(spp, seed, levels);
          }};
}

SamplerSpec screen_keys_sampler(std::shared_ptr<const SetsBySpp> sets, const ScreenKeysOptions& options) {
  auto cache = std::make_shared<ScreenKeysCache>();
  cache->sets = std::move(sets);
  cache->options = options;
  const std::string name = options.shift == ScreenKeyShift::Xor ? "screen-keys+xor" : "screen-keys";
  return {name, [cache](std::uint32_t spp, std::uint64_t seed) -> std::unique_ptr<RenderSampler> {
            const std::lock_guard<std::mutex> lock(cache->mutex);
            auto it = cache->by_spp.find(spp);
            if (it == cache->by_spp.end()) {
              std::vector<PointList> candidates{PointList{Point2{}}};
              if (spp >= 2) {
                const auto found = cache->sets->find(spp);
                if (found == cache->sets->end() || found->second.empty())
                  throw std::invalid_argument("screen-keys: no stored sets of n = " + std::to_string(spp));
                candidates = found->second;
              }
              auto keys = optimise_screen_keys(candidates, cache->options).keys;
              it = cache->by_spp
                       .emplace(spp,
                                std::make_pair(std::make_shared<const std::vector<PointList>>(std::move(candidates)),
                                               std::make_shared<const std::vector<ScreenKey>>(std::move(keys))))
                       .first;
            }
            return std::make_unique<ScreenKeysSampler>(it->second.first, it->second.second, cache->options.tile, seed,
                                                       cache->options.shift);
          }};
}

std::vector<ScreenCell> run_screen_bench(const std::vector<std::unique_ptr<RenderIntegrand>>& integrands,
                                         const std::vector<SamplerSpec>& samplers,
                                         const std::vector<std::uint32_t>& spps, std::uint32_t seeds,
                                         const std::function<void(const ScreenCell&)>& progress) {
  if (seeds < 2) throw std::invalid_argument("the screen measurement needs at least 2 seeds");
  std::vector<ScreenCell> cells;
  for (const auto& integrand : integrands)
    for (const std::uint32_t spp : spps)
      for (const SamplerSpec& spec : samplers) {
        ScreenCell cell;
        cell.integrand = integrand->name();
        cell.sampler = spec.name;
        cell.spp = spp;
        cell.seeds = seeds;
        std::vector<double> mse, blur1, blur2;
        cell.spectrum.assign(static_cast<std::size_t>(integrand->width() / 2), 0.0);
        for (std::uint32_t s = 0; s < seeds; ++s) {
          const std::vector<double> error = error_image(*integrand, *spec.make(spp, s), spp);
          mse.push_back(mean_square(error));
          blur1.push_back(mean_square(periodic_blur(error, integrand->width(), 1.0)));
          blur2.push_back(mean_square(periodic_blur(error, integrand->width(), 2.0)));
          const std::vector<double> spectrum = radial_power_spectrum(error, integrand->width());
          for (std::size_t r = 0; r < spectrum.size(); ++r) cell.spectrum[r] += spectrum[r] / seeds;
          if (s == 0) cell.first_error = error;
        }
        cell.mse = mean_of(mse), cell.mse_se = stderr_of(mse);
        cell.blur1 = mean_of(blur1), cell.blur1_se = stderr_of(blur1);
        cell.blur2 = mean_of(blur2), cell.blur2_se = stderr_of(blur2);
        cells.push_back(std::move(cell));
        if (progress) progress(cells.back());
      }
  return cells;
}

std::string format_screen_bench(const std::vector<ScreenCell>& cells, const std::string& base) {
  std::string out =
      "integrand      spp  sampler          MSE                   blur s=1              blur s=2"
      "              ratio MSE      ratio s=1      ratio s=2\n";
  char line[512];
  for (const ScreenCell& c : cells) {
    const ScreenCell* ref = nullptr;
    for (const ScreenCell& r : cells)
      if (r.integrand == c.integrand && r.spp == c.spp && r.sampler == base) ref = &r;
    const auto ratio = [&](double v, double se, double rv, double rse) {
      char text[64];
      if (!ref) return std::string("-");
      const double q = v / rv;
      std::snprintf(text, sizeof text, "%.3f+-%.3f", q, q * std::sqrt(std::pow(se / v, 2) + std::pow(rse / rv, 2)));
      return std::string(text);
    };
    std::snprintf(line, sizeof line, "%-14s %4u %-16s %.3e+-%.1e  %.3e+-%.1e  %.3e+-%.1e  %-14s %-14s %-14s\n",
                  c.integrand.c_str(), c.spp, c.sampler.c_str(), c.mse, c.mse_se, c.blur1, c.blur1_se, c.blur2,
                  c.blur2_se, ratio(c.mse, c.mse_se, ref ? ref->mse : 1, ref ? ref->mse_se : 0).c_str(),
                  ratio(c.blur1, c.blur1_se, ref ? ref->blur1 : 1, ref ? ref->blur1_se : 0).c_str(),
                  ratio(c.blur2, c.blur2_se, ref ? ref->blur2 : 1, ref ? ref->blur2_se : 0).c_str());
    out += line;
  }
  return out;
}

std::string screen_spectrum_csv(const std::vector<ScreenCell>& cells, int width) {
  std::string out = "integrand,spp,sampler,frequency,power\n";
  char line[256];
  for (const ScreenCell& c : cells)
    for (std::size_t r = 0; r < c.spectrum.size(); ++r) {
      std::snprintf(line, sizeof line, "%s,%u,%s,%.6f,%.9e\n", c.integrand.c_str(), c.spp, c.sampler.c_str(),
                    static_cast<double>(r) / width, c.spectrum[r]);
      out += line;
    }
  return out;
}

}  // namespace fpo::gen::analysis
