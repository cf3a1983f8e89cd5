// SPDX-License-Identifier: GPL-3.0-or-later
#include "analysis/render_integrands.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "analysis/disc_square_area.h"
#include "analysis/measures/zoneplate.h"
#include "analysis/quadrature.h"
#include "torus/random_points.h"

namespace fpo::gen::analysis {
namespace {

const double kPi = std::acos(-1.0);

// Parameter streams of hashed_unit(scene_seed, pixel, stream).
enum : std::uint32_t {
  kDiscStream = 10,       // 4 numbers: q.x, q.y, r, t
  kLightDiscStream = 20,  // the 4D integrand's own disc
  kSmoothStream = 30,     // 5 numbers: c.x, c.y, a, b, angle
  kHalfPlaneStream = 40,  // 2: axis, t
  kSquareStream = 50,     // 3: w, a, b
  kCornellStream = 60,    // 17 numbers, see CornellLight
};

double scene_unit(std::uint64_t scene_seed, std::size_t pixel, std::uint32_t stream) {
  return hashed_unit(scene_seed, pixel, stream);
}

struct Disc {
  double cx = 0, cy = 0, r = 0;
  bool contains(const Point2& s) const {
    const double dx = s.x - cx, dy = s.y - cy;
    return dx * dx + dy * dy <= r * r;
  }
};

Disc edge_disc(std::uint64_t scene_seed, std::size_t pixel, std::uint32_t stream) {
  const double qx = scene_unit(scene_seed, pixel, stream), qy = scene_unit(scene_seed, pixel, stream + 1);
  const double r = 0.2 + 0.8 * scene_unit(scene_seed, pixel, stream + 2);
  const double t = 2 * kPi * scene_unit(scene_seed, pixel, stream + 3);
  return {qx + r * std::cos(t), qy + r * std::sin(t), r};
}

class ZonePlatePixel final : public RenderIntegrand {
 public:
  explicit ZonePlatePixel(int width) : plate_(ZonePlate::with_edge_frequency(width)) {
    width_ = width;
    reference_ = box_reference(plate_);
  }
  const char* name() const override { return "zoneplate-pixel"; }
  std::uint32_t dimensions() const override { return 1; }
  double value(std::size_t pixel, const Point2* s) const override { return footprint(pixel, s[0]); }
  double footprint(std::size_t pixel, const Point2& s) const {
    const auto w = static_cast<std::size_t>(width_);
    return plate_.value(static_cast<double>(pixel % w) + s.x, static_cast<double>(pixel / w) + s.y);
  }

 private:
  ZonePlate plate_;
};

class DiscEdge final : public RenderIntegrand {
 public:
  DiscEdge(int width, std::uint64_t scene_seed) {
    width_ = width;
    const auto pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(width);
    discs_.resize(pixels);
    reference_.resize(pixels);
    for (std::size_t i = 0; i < pixels; ++i) {
      discs_[i] = edge_disc(scene_seed, i, kDiscStream);
      reference_[i] = disc_square_area(discs_[i].cx, discs_[i].cy, discs_[i].r);
    }
  }
  const char* name() const override { return "disc-edge"; }
  std::uint32_t dimensions() const override { return 1; }
  double value(std::size_t pixel, const Point2* s) const override { return discs_[pixel].contains(s[0]) ? 1 : 0; }

 private:
  std::vector<Disc> discs_;
};

class SmoothGaussian final : public RenderIntegrand {
 public:
  SmoothGaussian(int width, std::uint64_t scene_seed) {
    width_ = width;
    const auto pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(width);
    params_.resize(pixels);
    reference_.resize(pixels);
    const GaussLegendreRule rule = gauss_legendre(16);
    for (std::size_t i = 0; i < pixels; ++i) {
      Params& p = params_[i];
      p.cx = -0.25 + 1.5 * scene_unit(scene_seed, i, kSmoothStream);
      p.cy = -0.25 + 1.5 * scene_unit(scene_seed, i, kSmoothStream + 1);
      const double a = 0.25 + 0.35 * scene_unit(scene_seed, i, kSmoothStream + 2);
      const double b = 0.25 + 0.35 * scene_unit(scene_seed, i, kSmoothStream + 3);
      const double angle = kPi * scene_unit(scene_seed, i, kSmoothStream + 4);
      p.cos = std::cos(angle);
      p.sin = std::sin(angle);
      p.inv_a2 = 1 / (a * a);
      p.inv_b2 = 1 / (b * b);
      reference_[i] = integrate(rule, 0.0, 1.0, 4, [&](double x) {
        return integrate(rule, 0.0, 1.0, 4, [&](double y) { return eval(p, {x, y}); });
      });
    }
  }
  const char* name() const override { return "smooth"; }
  std::uint32_t dimensions() const override { return 1; }
  double value(std::size_t pixel, const Point2* s) const override { return eval(params_[pixel], s[0]); }

 private:
  struct Params {
    double cx, cy, cos, sin, inv_a2, inv_b2;
  };
  static double eval(const Params& p, const Point2& s) {
    const double dx = s.x - p.cx, dy = s.y - p.cy;
    const double u = p.cos * dx + p.sin * dy, v = -p.sin * dx + p.cos * dy;
    return std::exp(-0.5 * (u * u * p.inv_a2 + v * v * p.inv_b2));
  }
  std::vector<Params> params_;
};

class PixelTimesLight final : public RenderIntegrand {
 public:
  PixelTimesLight(int width, std::uint64_t scene_seed) : plate_(width) {
    width_ = width;
    const std::size_t pixels = plate_.pixels();
    discs_.resize(pixels);
    reference_.resize(pixels);
    for (std::size_t i = 0; i < pixels; ++i) {
      discs_[i] = edge_disc(scene_seed, i, kLightDiscStream);
      reference_[i] = plate_.reference(i) * disc_square_area(discs_[i].cx, discs_[i].cy, discs_[i].r);
    }
  }
  const char* name() const override { return "pixel-x-light"; }
  std::uint32_t dimensions() const override { return 2; }
  double value(std::size_t pixel, const Point2* s) const override {
    return discs_[pixel].contains(s[1]) ? plate_.footprint(pixel, s[0]) : 0.0;
  }

 private:
  ZonePlatePixel plate_;
  std::vector<Disc> discs_;
};

class HalfPlane final : public RenderIntegrand {
 public:
  HalfPlane(int width, std::uint64_t scene_seed) {
    width_ = width;
    const auto pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(width);
    vertical_.resize(pixels);
    reference_.resize(pixels);
    for (std::size_t i = 0; i < pixels; ++i) {
      vertical_[i] = scene_unit(scene_seed, i, kHalfPlaneStream) < 0.5;
      reference_[i] = scene_unit(scene_seed, i, kHalfPlaneStream + 1);
    }
  }
  const char* name() const override { return "half-plane"; }
  std::uint32_t dimensions() const override { return 1; }
  double value(std::size_t pixel, const Point2* s) const override {
    return (vertical_[pixel] ? s[0].x : s[0].y) < reference_[pixel] ? 1 : 0;
  }

 private:
  std::vector<bool> vertical_;  // the edge is the line x = t (else y = t)
};

class SquareLight final : public RenderIntegrand {
 public:
  SquareLight(int width, std::uint64_t scene_seed) {
    width_ = width;
    const auto pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(width);
    squares_.resize(pixels);
    reference_.resize(pixels);
    for (std::size_t i = 0; i < pixels; ++i) {
      Square& q = squares_[i];
      q.w = 0.2 + 0.6 * scene_unit(scene_seed, i, kSquareStream);
      q.a = -q.w + (1 + q.w) * scene_unit(scene_seed, i, kSquareStream + 1);
      q.b = -q.w + (1 + q.w) * scene_unit(scene_seed, i, kSquareStream + 2);
      const auto overlap = [&](double lo) { return std::max(0.0, std::min(1.0, lo + q.w) - std::max(0.0, lo)); };
      reference_[i] = overlap(q.a) * overlap(q.b);
    }
  }
  const char* name() const override { return "square-light"; }
  std::uint32_t dimensions() const override { return 1; }
  double value(std::size_t pixel, const Point2* s) const override {
    const Square& q = squares_[pixel];
    return s[0].x >= q.a && s[0].x < q.a + q.w && s[0].y >= q.b && s[0].y < q.b + q.w ? 1 : 0;
  }

 private:
  struct Square {
    double w, a, b;
  };
  std::vector<Square> squares_;
};

// An axis-aligned rectangle [x0, x1) x [y0, y1); empty when x0 >= x1.
struct Rect {
  double x0 = 0, x1 = 0, y0 = 0, y1 = 0;
  bool contains(const Point2& s) const { return s.x >= x0 && s.x < x1 && s.y >= y0 && s.y < y1; }
  double area() const { return std::max(0.0, x1 - x0) * std::max(0.0, y1 - y0); }
};

// The part [0, e) or [e, 1) of [0, 1), by the side bit.
std::pair<double, double> part(double e, bool lower) {
  return lower ? std::pair<double, double>{0.0, e} : std::pair<double, double>{e, 1.0};
}

class CornellLight final : public RenderIntegrand {
 public:
  CornellLight(int width, std::uint64_t scene_seed) {
    width_ = width;
    const auto pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(width);
    params_.resize(pixels);
    reference_.resize(pixels);
    for (std::size_t i = 0; i < pixels; ++i) {
      params_[i] = make_params(scene_seed, i);
      reference_[i] = exact(params_[i]);
    }
  }
  const char* name() const override { return "cornell-light"; }
  std::uint32_t dimensions() const override { return 2; }
  double value(std::size_t pixel, const Point2* s) const override {
    const Params& p = params_[pixel];
    if (p.seen.contains(s[0])) return kRadiance;
    if (!p.visible[0].contains(s[1]) && !p.visible[1].contains(s[1])) return 0;
    const double dx = s[1].x - p.cx, dy = s[1].y - p.cy;
    const double g = 1 / (1 + (dx * dx + dy * dy) * p.inv_d2);
    return (p.rho0 + p.rhox * (s[0].x - 0.5) + p.rhoy * (s[0].y - 0.5)) * g * g;
  }

 private:
  static constexpr double kRadiance = 3;
  struct Params {
    Rect seen;        // the light's image in the pixel's footprint
    Rect visible[2];  // the unoccluded part of the light's sample square
    double rho0 = 0, rhox = 0, rhoy = 0, cx = 0, cy = 0, d = 1, inv_d2 = 1;
  };
  static Params make_params(std::uint64_t scene_seed, std::size_t i) {
    const auto u = [&](std::uint32_t k) { return scene_unit(scene_seed, i, kCornellStream + k); };
    Params p;
    if (u(0) < 0.25) {  // the pixel straddles the light's image: an edge or a corner
      const double kind = u(1);
      const auto [x0, x1] = kind < 2.0 / 3 ? part(u(2), u(3) < 0.5) : std::pair<double, double>{0.0, 1.0};
      const auto [y0, y1] = kind >= 1.0 / 3 ? part(u(4), u(5) < 0.5) : std::pair<double, double>{0.0, 1.0};
      p.seen = {x0, x1, y0, y1};
    }
    p.rho0 = 0.3 + 0.5 * u(6);
    p.rhox = 0.4 * (u(7) - 0.5);
    p.rhoy = 0.4 * (u(8) - 0.5);
    p.cx = -0.5 + 2 * u(9);
    p.cy = -0.5 + 2 * u(10);
    p.d = 0.4 + 1.6 * u(11);
    p.inv_d2 = 1 / (p.d * p.d);
    p.visible[0] = {0, 1, 0, 1};
    const double occluder = u(12);
    if (occluder >= 0.5 && occluder < 0.75) {  // a straight occluder edge
      const auto [a0, a1] = part(u(13), u(14) < 0.5);
      p.visible[0] = u(15) < 0.5 ? Rect{a0, a1, 0, 1} : Rect{0, 1, a0, a1};
    } else if (occluder >= 0.75) {  // an occluder's corner hides a corner of the light
      // Hidden: [hx0, hx1) x (the y part below); visible: the rest.
      const auto [hx0, hx1] = part(u(13), u(14) < 0.5);
      const auto [vx0, vx1] = part(u(13), !(u(14) < 0.5));  // the rest of the x range
      const auto [vy0, vy1] = part(u(15), !(u(16) < 0.5));  // the y range left visible above the hidden part
      p.visible[0] = {vx0, vx1, 0, 1};
      p.visible[1] = {hx0, hx1, vy0, vy1};
    }
    return p;
  }
  static double exact(const Params& p) {
    const Rect& r = p.seen;
    const double shading = r.area() > 0 ? p.rho0 * (1 - r.area()) - r.area() * (p.rhox * (0.5 * (r.x0 + r.x1) - 0.5) +
                                                                                p.rhoy * (0.5 * (r.y0 + r.y1) - 0.5))
                                        : p.rho0;
    double light = 0;
    for (const Rect& v : p.visible)
      if (v.area() > 0) light += parallel_light_integral(p.cx, p.cy, p.d, v.x0, v.x1, v.y0, v.y1);
    return kRadiance * r.area() + shading * light;
  }
  std::vector<Params> params_;
};

}  // namespace

double parallel_light_integral(double cx, double cy, double d, double x0, double x1, double y0, double y1) {
  // The integral of (1 + u^2 + v^2)^-2 over [0, X] x [0, Y], odd in X and Y.
  const auto corner = [](double x, double y) {
    const double sx = std::sqrt(1 + x * x), sy = std::sqrt(1 + y * y);
    return 0.5 * (x / sx * std::atan(y / sx) + y / sy * std::atan(x / sy));
  };
  const auto at = [&](double x, double y) { return corner((x - cx) / d, (y - cy) / d); };
  return d * d * (at(x1, y1) - at(x0, y1) - at(x1, y0) + at(x0, y0));
}

const std::vector<std::string>& render_integrand_names() {
  static const std::vector<std::string> names = {"zoneplate-pixel", "disc-edge",    "smooth",       "pixel-x-light",
                                                 "half-plane",      "square-light", "cornell-light"};
  return names;
}

std::unique_ptr<RenderIntegrand> make_render_integrand(const std::string& name, int width, std::uint64_t scene_seed) {
  if (width < 1 || width > 4096)
    throw std::invalid_argument("render benchmark: the width must be in [1, 4096], not " + std::to_string(width));
  if (name == "zoneplate-pixel") return std::make_unique<ZonePlatePixel>(width);
  if (name == "disc-edge") return std::make_unique<DiscEdge>(width, scene_seed);
  if (name == "smooth") return std::make_unique<SmoothGaussian>(width, scene_seed);
  if (name == "pixel-x-light") return std::make_unique<PixelTimesLight>(width, scene_seed);
  if (name == "half-plane") return std::make_unique<HalfPlane>(width, scene_seed);
  if (name == "square-light") return std::make_unique<SquareLight>(width, scene_seed);
  if (name == "cornell-light") return std::make_unique<CornellLight>(width, scene_seed);
  throw std::invalid_argument("render benchmark: unknown integrand '" + name + "'");
}

}  // namespace fpo::gen::analysis
