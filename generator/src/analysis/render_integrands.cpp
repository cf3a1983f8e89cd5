// SPDX-License-Identifier: GPL-3.0-or-later
#include "analysis/render_integrands.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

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

}  // namespace

const std::vector<std::string>& render_integrand_names() {
  static const std::vector<std::string> names = {"zoneplate-pixel", "disc-edge",  "smooth",
                                                 "pixel-x-light",   "half-plane", "square-light"};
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
  throw std::invalid_argument("render benchmark: unknown integrand '" + name + "'");
}

}  // namespace fpo::gen::analysis
