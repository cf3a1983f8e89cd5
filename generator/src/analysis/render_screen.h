// SPDX-License-Identifier: GPL-3.0-or-later
// The render benchmark's screen-space measurement: how the error of an image
// is distributed across the screen, not only how large it is. Blue-noise error
// (neighbouring pixels' errors cancel) survives a blur, a denoiser or the eye
// much less than white noise of the same MSE.
//
// Per (integrand, sampler, spp) and image seed s the error image
// E(p) = estimate(p) - reference(p) gives
//   mse      mean_p E(p)^2
//   blur1/2  mean_p (G_sigma * E)(p)^2 for sigma = 1 and 2 px, G the periodic
//            Gaussian blur (frequency response exp(-2 pi^2 sigma^2 |f|^2),
//            f in cycles per pixel)
//   spectrum the radially averaged power |DFT(E)|^2 / pixels at integer
//            radii 0 .. W/2 - 1 (frequency r / W cycles per pixel)
// each a mean over the seeds with its standard error (the spectrum's mean only).
//
// The integrands here are coherent across the screen, unlike render_integrands.h's
// per-pixel random scenes (whose errors are independent from pixel to pixel
// whatever the sampler): neighbouring pixels integrate nearly the same function.
//   screen-light   a square light sampled by s behind an occluder edge
//                  s.x + 0.35 s.y < t(px, py), t = 0.55 + 0.4 sin(2 pi px / (0.9 W))
//                  cos(2 pi py / (0.7 W)) varying slowly over the screen;
//                  reference in closed form
//   screen-disc    the pixel footprint over a disc (centre (0.52 W, 0.47 W),
//                  radius 0.33 W); reference disc_square_area()
//   screen-smooth  sin(0.9 (px + s.x)) sin(0.9 (py + s.y)) + 1 over the pixel
//                  footprint; reference in closed form
//
// Samplers added for it (render_sampler.h has the others):
//   zsobol       Ahmed and Wonka 2020 (screen-space blue noise by a Morton
//                order of the pixels): pixel (px, py) has Morton index m
//                (x bit i -> bit 2i, y bit i -> bit 2i+1) over log2 W' levels
//                (W' the width rounded up to a power of two), whose base-4
//                digits are permuted level by level (one of the 24 permutations
//                of 4, chosen by a hash of (seed, dim, level, the higher
//                digits)); its samples are points m' spp + i of one
//                Owen-scrambled Sobol sequence per (seed, dimension)
//                (owen_sobol_point), i permuted per pixel. An aligned
//                2^j x 2^j pixel block takes an aligned block of 4^j spp
//                consecutive points: a (0, m, 2)-net for spp a power of two.
//   screen-keys  render_screen_keys.h's optimised tile of keys over stored
//                sets of n = spp (spp = 1: one point): pixel (px, py) reads
//                the key of tile pixel ((px + a_d) mod T, (py + b_d) mod T),
//                (a_d, b_d) a hash of the dimension; its samples are the
//                key's set, point permute_index(i, spp, key(h, 2)), shifted
//                by the key's offset plus one uniform shift per
//                (tile, dimension, seed) on the torus. Every sample uniform.
//   screen-keys+xor  the same with the digital shift (ScreenKeyShift::Xor)
//                for offsets and the uniform shift: over (0,m,2)-nets (e.g.
//                fpo-net sets) every pixel's points stay a net.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "analysis/render_integrands.h"
#include "analysis/render_sampler.h"
#include "analysis/render_screen_keys.h"

namespace fpo::gen::analysis {

// The periodic Gaussian blur of a width x width image (row-major).
std::vector<double> periodic_blur(const std::vector<double>& image, int width, double sigma);

// Radially averaged power spectrum (above), width / 2 values.
std::vector<double> radial_power_spectrum(const std::vector<double>& image, int width);

const std::vector<std::string>& screen_integrand_names();
// Throws std::invalid_argument for an unknown name or a width outside [8, 1024].
std::unique_ptr<RenderIntegrand> make_screen_integrand(const std::string& name, int width);

// Morton index with the seeded base-4 digit permutations (the zsobol order).
std::uint32_t zsobol_pixel_index(std::uint32_t px, std::uint32_t py, int levels, std::uint64_t key);
SamplerSpec zsobol_sampler(int width);

// Keys optimised on first use per spp (options.seed fixed: the keys are the
// sampler's precomputed data, the same for every image seed). `sets` holds
// sets of n = spp for every spp >= 2 served.
// Named screen-keys, or screen-keys+xor for options.shift = Xor.
SamplerSpec screen_keys_sampler(std::shared_ptr<const SetsBySpp> sets, const ScreenKeysOptions& options);

// The runtime library's screen-key sampler (fpo_sampler_options.screen =
// FPO_SCREEN_KEYS, the store's key tiles of `method`): every sample from
// fpo_sampler_sample_2d_frame() at frame 0, so the row measures what a
// renderer linking fpo_runtime gets. Named `name` ("fpo-screen[:METHOD]").
// The store at `path` is opened once, read only; make() throws
// std::invalid_argument with the library's message for an spp without a key
// tile.
SamplerSpec library_screen_sampler(const std::string& name, const std::string& path, const std::string& method);
// "fpo-screen" or "fpo-screen:METHOD": the method (default fpo-net); "" for
// another name. Throws std::invalid_argument for "fpo-screen:" alone.
std::string library_screen_method(const std::string& name);

struct ScreenCell {
  std::string integrand, sampler;
  std::uint32_t spp = 0;
  std::uint32_t seeds = 0;
  double mse = 0, mse_se = 0, blur1 = 0, blur1_se = 0, blur2 = 0, blur2_se = 0;
  std::vector<double> spectrum;     // mean over seeds
  std::vector<double> first_error;  // seed 0's error image, for crops
};

// Every (integrand, spp, sampler) cell over seeds 0 .. seeds-1 (>= 2).
std::vector<ScreenCell> run_screen_bench(const std::vector<std::unique_ptr<RenderIntegrand>>& integrands,
                                         const std::vector<SamplerSpec>& samplers,
                                         const std::vector<std::uint32_t>& spps, std::uint32_t seeds,
                                         const std::function<void(const ScreenCell&)>& progress = {});

// Accumulated frames: per (integrand, spp) the error of the mean of `frames`
// frames' estimates, over image seeds 0 .. seeds-1, for three library rows
// over the store at `path`: "keyless xF" (the default sampler of `method`, a
// new seed per frame), "fpo-screen xF seeds" (screen keys, a new seed per
// frame) and "fpo-screen xF frames" (screen keys, one seed, the frame index
// fpo_sampler_sample_2d_frame's). No spectra or crops.
std::vector<ScreenCell> run_screen_frames(const std::vector<std::unique_ptr<RenderIntegrand>>& integrands,
                                          const std::string& path, const std::string& method,
                                          const std::vector<std::uint32_t>& spps, std::uint32_t seeds,
                                          std::uint32_t frames);

// The table: values and ratios to the sampler named `base` (if present) with
// the ratio's standard error.
std::string format_screen_bench(const std::vector<ScreenCell>& cells, const std::string& base);
// CSV: integrand,spp,sampler,frequency,power.
std::string screen_spectrum_csv(const std::vector<ScreenCell>& cells, int width);

}  // namespace fpo::gen::analysis
