// SPDX-License-Identifier: MIT
// The C++ wrapper as an installed header: RAII handles, exceptions, tiles;
// without a store argument, the default store with the default options.
#include <cstdio>
#include <fpo/fpo.hpp>
#include <vector>

namespace {

// pbrt-v4's flow over a sampler: the film position and a light sample.
bool pixel_samples_in_range(const fpo::Sampler& sampler) {
  fpo::PixelSampler ps(sampler);
  ps.start_pixel_sample(10, 20, 3);
  const auto film = ps.get_pixel_2d();
  const float light = ps.get_1d();
  return film.first >= 0.0f && film.first < 1.0f && film.second >= 0.0f && film.second < 1.0f && light >= 0.0f &&
         light < 1.0f;
}

int use_default_store() {
  const fpo::Store store = fpo::Store::open_default();
  const fpo::Sampler sampler(store, fpo::SamplerOptions(16).seed(1));
  const fpo::Sampler rounded(store, fpo::SamplerOptions(600).seed(1));
  if (sampler.spp() != 16 || sampler.rounded_up() || rounded.spp() != 1024 || !rounded.rounded_up()) return 1;
  if (!pixel_samples_in_range(sampler) || !pixel_samples_in_range(rounded)) return 1;
  std::printf("consumer_cpp: the default store %s, spp 16 and 600 -> %u OK\n", fpo_default_store_path(), rounded.spp());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 2) {
    std::fprintf(stderr, "usage: consumer_cpp [STORE]\n");
    return 2;
  }
  try {
    if (argc == 1) return use_default_store();
    const fpo::Store store = fpo::Store::open(argv[1], FPO_OPEN_IMMUTABLE);
    const std::vector<fpo::CatalogEntry> catalog = store.catalog();
    if (catalog.empty()) return 1;
    const fpo::PointSet set = store.find(catalog.front().n);
    std::vector<double> shifted;
    const auto [u, v] = fpo::pixel_offset(1, 2, 0, 7);
    fpo::shift(set, u, v, shifted);
    const fpo::Tile tile(set, 2);
    size_t total = 0;
    for (uint32_t p = 0; p < 4; ++p) total += tile.pixel(p % 2, p / 2).count;
    if (total != set.size()) return 1;
    try {
      store.find(3);  // no set of 3 points: a documented error
      return 1;
    } catch (const fpo::Error& e) {
      if (e.code() != FPO_NOT_FOUND) return 1;
    }
    // Plain FPO sets (these stores hold no n-rooks sets).
    const fpo::Sampler sampler(store, fpo::SamplerOptions(4).seed(1).strata(FPO_STRATA_NONE));
    if (!pixel_samples_in_range(sampler)) return 1;
    std::printf("consumer_cpp: n = %zu, delta_min %.3f OK\n", set.size(), fpo::measure(set).delta_min);
    return 0;
  } catch (const fpo::Error& e) {
    std::fprintf(stderr, "consumer_cpp: %s\n", e.what());
    return 1;
  }
}
