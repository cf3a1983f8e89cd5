// SPDX-License-Identifier: MIT
// The sampler benchmarks' loops for a fixed number of samples, for counting
// instructions (timings on a shared machine are noisy; instruction counts
// are not):
//   bench_sampler_loop MODE SPP COUNT
// MODE: c2d (BM_Sampler2D's loop), c1d (BM_Sampler1D), get2d
// (BM_PixelSamplerGet2D), strata (BM_PixelSamplerStrata). Instructions per
// sample: run it under `valgrind --tool=callgrind` with two counts and
// divide the difference of the totals by the difference of the counts.
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "bench_store.h"
#include "fpo/fpo.h"
#include "fpo/fpo.hpp"

namespace {

// Keeps a result alive without a call (what benchmark::DoNotOptimize does).
template <class T>
void keep(const T& value) {
  asm volatile("" : : "r"(&value) : "memory");
}

void c2d(const fpo_sampler* s, uint32_t spp, long count) {
  uint32_t px = 0, i = 0, dim = 0;
  float xy[2];
  for (long k = 0; k < count; ++k) {
    fpo_sampler_sample_2d(s, px & 1023, px >> 10, i, dim, xy);
    keep(xy);
    if (++dim == 4) {
      dim = 0;
      if (++i == spp) {
        i = 0;
        ++px;
      }
    }
  }
}

void c1d(const fpo_sampler* s, uint32_t spp, long count) {
  uint32_t px = 0, i = 0;
  float x;
  for (long k = 0; k < count; ++k) {
    fpo_sampler_sample_1d(s, px & 1023, px >> 10, i, 3, &x);
    keep(x);
    if (++i == spp) {
      i = 0;
      ++px;
    }
  }
}

void pixel_sampler(const fpo::Sampler& sampler, bool strata, long count) {
  fpo::PixelSampler ps(sampler);
  const uint32_t spp = ps.samples_per_pixel();
  uint32_t px = 0, i = 0, dim = 4;
  for (long k = 0; k < count; ++k) {
    if (dim == 4) {
      dim = 0;
      if (++i == spp) {
        i = 0;
        ++px;
      }
      ps.start_pixel_sample(px & 1023, px >> 10, i);
    }
    const auto xy = strata && dim == 0 ? ps.get_pixel_2d() : ps.get_2d();
    ++dim;
    keep(xy);
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: bench_sampler_loop c2d|c1d|get2d|strata SPP COUNT\n");
    return 2;
  }
  const std::string mode = argv[1];
  const uint32_t spp = static_cast<uint32_t>(std::strtoul(argv[2], nullptr, 10));
  const long count = std::strtol(argv[3], nullptr, 10);
  if ((mode != "c2d" && mode != "c1d" && mode != "get2d" && mode != "strata") || spp == 0 || count < 0) {
    std::fprintf(stderr, "bench_sampler_loop: bad arguments\n");
    return 2;
  }
  const fpo_bench::TempStore temp;
  const std::string& path = temp.path();
  int rc = 0;
  try {
    const fpo::Store store = fpo::Store::open(path);
    fpo::SamplerOptions options(spp);
    options.seed(7);
    // The configuration named, so the loop measures the same path whatever the defaults are.
    if (mode == "strata")
      options.strata(FPO_STRATA_ALL).method("fpo-nrooks");
    else
      options.strata(FPO_STRATA_NONE).method("fpo-global");
    const fpo::Sampler sampler(store, options);
    if (mode == "c2d") c2d(sampler.handle(), spp, count);
    if (mode == "c1d") c1d(sampler.handle(), spp, count);
    if (mode == "get2d" || mode == "strata") pixel_sampler(sampler, mode == "strata", count);
  } catch (const fpo::Error& e) {
    std::fprintf(stderr, "bench_sampler_loop: %s\n", e.what());
    rc = 1;
  }
  return rc;
}
