// SPDX-License-Identifier: GPL-3.0-or-later
#include "analysis/render_library_sampler.h"

#include <fpo/fpo.h>

#include <memory>
#include <stdexcept>
#include <string>
#include <utility>

namespace fpo::gen::analysis {
namespace {

constexpr std::uint32_t kPixelDimension = 0xffffffffu;  // fpo::PixelSampler::kPixelDimension

using StoreHandle = std::shared_ptr<fpo_store>;
using SamplerHandle = std::unique_ptr<fpo_sampler, void (*)(fpo_sampler*)>;

class LibrarySampler final : public RenderSampler {
 public:
  explicit LibrarySampler(SamplerHandle sampler) : sampler_(std::move(sampler)) {}
  Point2 sample(std::uint32_t px, std::uint32_t py, std::uint32_t dim, std::uint32_t index) const override {
    float xy[2] = {0, 0};
    if (fpo_sampler_sample_2d(sampler_.get(), px, py, index, library_dimension(dim), xy) != FPO_OK)
      throw std::invalid_argument("fpo_sampler_sample_2d refused sample " + std::to_string(index));
    return {static_cast<double>(xy[0]), static_cast<double>(xy[1])};
  }

 private:
  SamplerHandle sampler_;
};

StoreHandle open_store(const std::string& path) {
  fpo_store* raw = nullptr;
  if (fpo_store_open(path.c_str(), nullptr, &raw) != FPO_OK)
    throw std::invalid_argument("fpo_store_open: " + std::string(fpo_open_errmsg()));
  return StoreHandle(raw, fpo_store_close);
}

}  // namespace

std::uint32_t library_dimension(std::uint32_t dim) { return dim == 0 ? kPixelDimension : dim - 1; }

#ifdef FPO_STRATA_ALL
bool library_has_strata() { return true; }
#else
bool library_has_strata() { return false; }
#endif

SamplerSpec library_sampler(const std::string& name, const std::string& path, const std::string& method,
                            LibraryStrata strata, bool missing_prefix) {
  if (strata != LibraryStrata::None && !library_has_strata())
    throw std::invalid_argument(name + ": this fpo_runtime's sampler has no strata option");
  const StoreHandle store = open_store(path);
  return {name,
          [name, store, method, strata, missing_prefix](std::uint32_t spp,
                                                        std::uint64_t seed) -> std::unique_ptr<RenderSampler> {
            if (seed > UINT32_MAX) throw std::invalid_argument(name + ": the library's seed is 32 bits");
            fpo_sampler_options options;
            fpo_sampler_options_init(&options, spp);
            options.seed = static_cast<std::uint32_t>(seed);
            options.method = method.empty() ? nullptr : method.c_str();
            options.missing_spp = missing_prefix ? FPO_MISSING_SPP_PREFIX : FPO_MISSING_SPP_FAIL;
#ifdef FPO_STRATA_ALL
            options.strata = strata == LibraryStrata::All     ? FPO_STRATA_ALL
                             : strata == LibraryStrata::Pixel ? FPO_STRATA_PIXEL
                                                              : FPO_STRATA_NONE;  // not the library's default
#endif
            fpo_sampler* raw = nullptr;
            if (fpo_sampler_create(store.get(), &options, &raw) != FPO_OK)
              throw std::invalid_argument(name + ": " + fpo_store_errmsg(store.get()));
            return std::make_unique<LibrarySampler>(SamplerHandle(raw, fpo_sampler_destroy));
          }};
}

}  // namespace fpo::gen::analysis
