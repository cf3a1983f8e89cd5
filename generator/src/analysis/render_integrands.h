// SPDX-License-Identifier: GPL-3.0-or-later
// The integrands of the render benchmark: per pixel of a W x W image, an
// integral over one or two 2D sample dimensions of [0,1)^2 of the kinds a
// renderer meets, each with a reference value accurate to rounding or close.
//
// Per-pixel parameters come from hashed_unit(scene_seed, pixel, stream)
// (torus/random_points.h), pixel = py * W + px, so a scene is fixed by (W, scene
// seed) and independent of the samplers' seeds.
//
//   zoneplate-pixel  the box footprint of pixel (px, py) over the zone plate
//                    of zoneplate.h with 0.5 cycles per pixel at the middle of
//                    each edge: f(s) = plate(px + s.x, py + s.y); reference
//                    box_reference() (separable Gauss-Legendre, to rounding)
//   disc-edge        the visible part of an area light behind a disc's edge:
//                    f(s) = [|s - c| <= r], the circle passing through a
//                    uniform point q of the square (c = q + r (cos t, sin t),
//                    r in [0.2, 1), t in [0, 2 pi)); reference
//                    disc_square_area() (closed form)
//   smooth           a rotated anisotropic Gaussian, not periodic on the
//                    square: f(s) = exp(-((R d).x^2 / a^2 + (R d).y^2 / b^2) / 2),
//                    d = s - c, c in [-1/4, 5/4]^2, a, b in [0.25, 0.6], R a
//                    rotation by an angle in [0, pi); reference by a 16-point
//                    Gauss-Legendre rule on 4 x 4 panels (error below 1e-13)
//   pixel-x-light    4D: the zone-plate footprint (dimension 0) times a
//                    disc-edge light of its own parameters (dimension 1);
//                    reference: the product of the two references, exact
//                    because the dimensions are independent
//   half-plane       an axis-aligned edge: f(s) = [s.x < t] or [s.y < t]
//                    (axis by the pixel's hash), t in [0, 1); reference t
//   square-light     an axis-aligned square light [a, a+w) x [b, b+w), w in
//                    [0.2, 0.8], a, b in [-w, 1); reference: the product of
//                    the overlaps with [0,1)
//   cornell-light    4D, a Cornell box's ceiling light: dimension 0 is the
//                    pixel footprint, dimension 1 the light's sample square,
//                    whose edges and occluders are axis-aligned.
//                    f = E [s0 in R] + [s0 not in R] rho(s0) G(s1) V(s1):
//                    R the light's image in the footprint (empty for 3 of 4
//                    pixels, else an axis-aligned edge or corner), E = 3;
//                    rho(s0) = rho0 + rx (s0.x - 1/2) + ry (s0.y - 1/2), a
//                    diffuse surface's varying shading, rho0 in [0.3, 0.8],
//                    rx, ry in [-0.2, 0.2]; G(s) = (1 + |s - c|^2 / d^2)^-2, the
//                    cosines over distance squared of a light parallel to
//                    the surface at height d in [0.4, 2] above the foot point
//                    c in [-0.5, 1.5]^2 (sample-square units); V the light's
//                    unoccluded part: all of it (1/2 of the pixels), a
//                    half [t, 1) or [0, t) in x or y (1/4), or all but a
//                    corner rectangle (1/4). Reference: E |R| + (integral of
//                    rho outside R) x (integral of G over V), the last by
//                    parallel_light_integral() on each rectangle of V
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "torus/point.h"

namespace fpo::gen::analysis {

class RenderIntegrand {
 public:
  virtual ~RenderIntegrand() = default;
  virtual const char* name() const = 0;
  // 2D sample dimensions the integrand takes per sample: 1 or 2.
  virtual std::uint32_t dimensions() const = 0;
  // f at one sample of pixel `pixel`: samples[d] is the dimension-d point.
  virtual double value(std::size_t pixel, const Point2* samples) const = 0;

  int width() const { return width_; }
  std::size_t pixels() const { return reference_.size(); }
  double reference(std::size_t pixel) const { return reference_[pixel]; }

 protected:
  int width_ = 0;
  std::vector<double> reference_;
};

// The integral of (1 + ((x - cx)^2 + (y - cy)^2) / d^2)^-2 over the
// rectangle [x0, x1] x [y0, y1], in closed form: d^2 times the sum over the
// corners, with signs, of F(X, Y) = (X / sqrt(1 + X^2) atan(Y / sqrt(1 + X^2))
// + Y / sqrt(1 + Y^2) atan(X / sqrt(1 + Y^2))) / 2 at X = (x - cx) / d,
// Y = (y - cy) / d (the point-to-parallel-rectangle form factor, times pi).
double parallel_light_integral(double cx, double cy, double d, double x0, double x1, double y0, double y1);

// Every integrand's name, in the benchmark's order.
const std::vector<std::string>& render_integrand_names();

// The integrand `name` on a width x width image (1 <= width <= 4096);
// throws std::invalid_argument for an unknown name or width.
std::unique_ptr<RenderIntegrand> make_render_integrand(const std::string& name, int width, std::uint64_t scene_seed);

}  // namespace fpo::gen::analysis
