// SPDX-License-Identifier: GPL-3.0-or-later
// The runtime library's sampler as a render-benchmark row: every sample comes
// from fpo_sampler_sample_2d() (lib/include/fpo/fpo.h), so the row shows what a
// renderer linking fpo_runtime gets, not the analysis' own reconstruction of
// it (render_sampler.h's set: rows).
//
// One fpo_sampler per (spp, benchmark seed): options.spp = spp, options.seed =
// the benchmark seed, options.method = the stored method, every stored seed's
// set, and by default FPO_MISSING_SPP_FAIL (an spp without stored sets of
// n = spp is refused, as the fpo rows refuse it); with missing_prefix the
// library's default FPO_MISSING_SPP_PREFIX (the first spp points, in stored
// order, of the next larger stored sets), what a renderer gets at an spp the
// store lacks.
// Dimensions as a renderer following pbrt-v4's flow uses them: benchmark
// dimension 0 (the pixel footprint) is the image-plane sample,
// PixelSampler::get_pixel_2d()'s dimension 0xffffffff; benchmark dimension
// d >= 1 (a light) is get_2d()'s dimension d - 1. The float32 samples are
// widened to double exactly.
#pragma once

#include <cstdint>
#include <string>

#include "analysis/render_sampler.h"

namespace fpo::gen::analysis {

// The library's dimension of benchmark dimension `dim` (above).
std::uint32_t library_dimension(std::uint32_t dim);

// The library sampler's stratum option (fpo_sampler_options.strata): None is
// the toroidal shift; Pixel and All serve n-rooks sets with the library's
// stratum-keeping shift on the pixel dimension (benchmark dimension 0) or on
// every 2D dimension (FPO_STRATA_PIXEL / FPO_STRATA_ALL).
enum class LibraryStrata { None, Pixel, All };

// True when the fpo_runtime this is built against has the strata option
// (FPO_STRATA_ALL is defined); without it Pixel and All are refused.
bool library_has_strata();

// A sampler named `name` over the store at `path` (opened once, read only,
// when the spec is made) serving the sets of stored method `method` (""
// lets the library choose: any FPO method, or with strata its n-rooks
// default). Throws std::invalid_argument if the store cannot be opened or
// strata is asked of a library without it; make() throws it for an spp the
// library cannot serve, with the library's message.
SamplerSpec library_sampler(const std::string& name, const std::string& path, const std::string& method,
                            LibraryStrata strata = LibraryStrata::None, bool missing_prefix = false);

}  // namespace fpo::gen::analysis
