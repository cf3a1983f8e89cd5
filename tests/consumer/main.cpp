// SPDX-License-Identifier: MIT
// The C++ wrapper as an installed header: RAII handles, exceptions, tiles.
#include <cstdio>
#include <fpo/fpo.hpp>
#include <vector>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: consumer_cpp STORE\n");
    return 2;
  }
  try {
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
    // pbrt-v4's flow over the sampler.
    const fpo::Sampler sampler(store, fpo::SamplerOptions(4).seed(1));
    fpo::PixelSampler ps(sampler);
    ps.start_pixel_sample(10, 20, 3);
    const auto film = ps.get_pixel_2d();
    const float light = ps.get_1d();
    if (!(film.first >= 0.0f && film.first < 1.0f && light >= 0.0f && light < 1.0f)) return 1;
    std::printf("consumer_cpp: n = %zu, delta_min %.3f OK\n", set.size(), fpo::measure(set).delta_min);
    return 0;
  } catch (const fpo::Error& e) {
    std::fprintf(stderr, "consumer_cpp: %s\n", e.what());
    return 1;
  }
}
