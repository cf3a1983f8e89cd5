// SPDX-License-Identifier: GPL-3.0-or-later
// The zone-plate test: render f(x, y) = 1/2 (1 + cos(alpha r^2)) with a
// sample pattern, reconstruct each pixel with a box and with a Gaussian
// filter, and compare with the filters' exact pixel integrals.
//
// Image coordinates are in pixels: the image is [0, W)^2, x to the right,
// y down (row py is the image's py-th scan line from the top), pixel (px, py)
// covers [px, px+1) x [py, py+1), and r is the distance from the image centre
// (W/2, W/2). The local frequency of cos(alpha r^2) is alpha r / pi cycles per
// pixel.
//
// Sampling policy: per pixel. Pixel (px, py) gets all n points of one set,
// Cranley–Patterson shifted by fpo_pixel_offset(px, py, 0, seed) (the
// runtime's hash) with fpo_shift, at (px + x, py + y): n samples per pixel,
// an unbiased box estimate, and patterns decorrelated between pixels. With
// several sets, pixel (px, py) uses set fpo_hash(px, py, 1, seed) mod count.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "measures/exr_image.h"
#include "torus/point.h"

namespace fpo::gen::analysis {

struct ZonePlate {
  int width = 512;                         // W: the image is W x W pixels
  double alpha = 3.141592653589793 / 512;  // radians per pixel^2: with_edge_frequency(512)

  // alpha = 2 pi c / W: the local frequency reaches c cycles per pixel at
  // r = W/2 (the middle of each edge) and c sqrt(2) in the corners. c = 0.5
  // (the default, alpha = pi / W) puts the pixel grid's Nyquist limit there.
  static ZonePlate with_edge_frequency(int width, double cycles_per_pixel = 0.5);

  double value(double x, double y) const;
};

// A truncated Gaussian, exp(-d^2 / (2 sigma^2)) for |d| <= radius, in pixels,
// applied separably (weight g(dx) g(dy), square support) around the pixel
// centre (px + 1/2, py + 1/2). The defaults are pbrt-v4's (without its edge offset).
struct GaussianFilter {
  double sigma = 0.5;
  double radius = 1.5;
};

enum class Reconstruction { Box, Gaussian };
const char* reconstruction_name(Reconstruction filter);  // "box", "gaussian"

// The exact references, W * W row-major (py * W + px), by the separability
// of cos(alpha (u^2 + v^2)) = Re(e^{i alpha u^2} e^{i alpha v^2}): each is
// 1/2 + 1/2 Re(I(px) I(py)) / (N(px) N(py)) with one-dimensional integrals
//   I(p) = int w_p(x) e^{i alpha (x - W/2)^2} dx,  N(p) = int w_p(x) dx
// by composite 16-point Gauss–Legendre quadrature, panels short enough that
// the phase turns by at most 1/4 radian and at most 1/4 pixel long (accurate
// to rounding).
//   Box: w_p = 1 on [p, p+1), N = 1: the pixel average.
//   Gaussian: w_p = g(x - p - 1/2) on the support clipped to [0, W), the same
//   domain the samples cover: the normalized Gaussian-weighted integral.
std::vector<double> box_reference(const ZonePlate& plate);
std::vector<double> gaussian_reference(const ZonePlate& plate, const GaussianFilter& filter);

struct ZonePlateOptions {
  std::uint64_t seed = 0;  // of the per-pixel shifts and set choice
  GaussianFilter gaussian;
};

struct ZonePlateRender {
  int width = 0;
  std::size_t spp = 0;  // samples per pixel: the sets' n
  // W * W row-major: the estimates and their references.
  std::vector<double> box, box_reference;
  // Gaussian: sum of g f over the samples within the support / sum of g.
  std::vector<double> gaussian, gaussian_reference;
  double box_mse = 0;       // mean over pixels of (box - box_reference)^2
  double gaussian_mse = 0;  // likewise

  double mse(Reconstruction filter) const;
};

// Renders with the per-pixel policy above. Sets: at least one, all of the
// same n >= 1, points in [0,1)^2; W in [1, 16384]; sigma > 0 and a radius in
// [1/2, 64] (below 1/2 a pixel's own samples could miss its support). Throws
// std::invalid_argument otherwise. Cost: W^2 n samples, each weighted into
// the (about 2 radius)^2 pixels whose support holds it (W = 512, n = 64:
// about a second).
ZonePlateRender render_zoneplate(const ZonePlate& plate, const std::vector<PointList>& sets,
                                 const ZonePlateOptions& options = {});

// Channels box.Y, gaussian.Y (estimates), reference_box.Y, reference_gaussian.Y.
ExrImage zoneplate_image(const ZonePlateRender& render);
// Channels box.Y, gaussian.Y: estimate minus reference.
ExrImage zoneplate_error_image(const ZonePlateRender& render);

}  // namespace fpo::gen::analysis
