// SPDX-License-Identifier: GPL-3.0-or-later
#include "measures/zoneplate.h"

#include <fpo/fpo.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <stdexcept>
#include <string>

#include "measures/quadrature.h"

namespace fpo::gen::analysis {
namespace {

const double kPi = std::acos(-1.0);

// Dimensions of fpo_hash / fpo_pixel_offset used per pixel.
constexpr std::uint32_t kShiftDim = 0;
constexpr std::uint32_t kSetChoiceDim = 1;

double gaussian_weight(double d, const GaussianFilter& filter) {
  return std::fabs(d) <= filter.radius ? std::exp(-d * d / (2 * filter.sigma * filter.sigma)) : 0.0;
}

// int_a^b w(x) e^{i alpha (x - c)^2} dx and int_a^b w(x) dx.
struct Integral1D {
  std::complex<double> phase;
  double weight = 0;
};

template <class Weight>
Integral1D integrate_1d(const ZonePlate& plate, double a, double b, Weight w) {
  static const GaussLegendreRule rule = gauss_legendre(16);
  const double c = plate.width / 2.0;
  // The phase alpha (x - c)^2 turns at most 2 alpha max|x - c| per pixel.
  const double rate = 2 * plate.alpha * std::max(std::fabs(a - c), std::fabs(b - c));
  const int panels = std::max(1, static_cast<int>(std::ceil((b - a) * std::max(4.0, rate / 0.25))));
  Integral1D result;
  result.phase = integrate(rule, a, b, panels, [&](double x) {
    const double u = x - c;
    return w(x) * std::polar(1.0, plate.alpha * u * u);
  });
  result.weight = integrate(rule, a, b, panels, w);
  return result;
}

// 1/2 + 1/2 Re(Ix Iy) / (Nx Ny) for every pixel from the per-column integrals
// (the image is square, so rows use the same ones).
std::vector<double> separable_image(const std::vector<Integral1D>& axis) {
  const std::size_t w = axis.size();
  std::vector<double> image(w * w);
  for (std::size_t py = 0; py < w; ++py)
    for (std::size_t px = 0; px < w; ++px)
      image[py * w + px] = 0.5 + 0.5 * std::real(axis[px].phase * axis[py].phase) / (axis[px].weight * axis[py].weight);
  return image;
}

void check_plate(const ZonePlate& plate) {
  if (plate.width < 1 || plate.width > 16384)
    throw std::invalid_argument("zone plate: the width must be in [1, 16384], not " + std::to_string(plate.width));
  if (!std::isfinite(plate.alpha)) throw std::invalid_argument("zone plate: alpha must be finite");
}

void check_filter(const GaussianFilter& filter) {
  // Below 1/2 a pixel's own samples could all fall outside its support.
  if (!(filter.sigma > 0) || !(filter.radius >= 0.5) || filter.radius > 64)
    throw std::invalid_argument("zone plate: the Gaussian needs sigma > 0 and a radius in [1/2, 64] pixels");
}

double mean_squared_error(const std::vector<double>& a, const std::vector<double>& b) {
  double sum = 0;
  for (std::size_t i = 0; i < a.size(); ++i) sum += (a[i] - b[i]) * (a[i] - b[i]);
  return sum / static_cast<double>(a.size());
}

ExrChannel float_channel(const std::string& name, const std::vector<double>& values) {
  ExrChannel channel{name, std::vector<float>(values.size())};
  std::transform(values.begin(), values.end(), channel.values.begin(), [](double v) { return static_cast<float>(v); });
  return channel;
}

}  // namespace

ZonePlate ZonePlate::with_edge_frequency(int width, double cycles_per_pixel) {
  ZonePlate plate;
  plate.width = width;
  plate.alpha = 2 * kPi * cycles_per_pixel / width;
  check_plate(plate);
  return plate;
}

double ZonePlate::value(double x, double y) const {
  const double u = x - width / 2.0, v = y - width / 2.0;
  return 0.5 * (1 + std::cos(alpha * (u * u + v * v)));
}

const char* reconstruction_name(Reconstruction filter) { return filter == Reconstruction::Box ? "box" : "gaussian"; }

std::vector<double> box_reference(const ZonePlate& plate) {
  check_plate(plate);
  std::vector<Integral1D> axis(static_cast<std::size_t>(plate.width));
  for (int p = 0; p < plate.width; ++p)
    axis[static_cast<std::size_t>(p)] = integrate_1d(plate, p, p + 1, [](double) { return 1.0; });
  return separable_image(axis);
}

std::vector<double> gaussian_reference(const ZonePlate& plate, const GaussianFilter& filter) {
  check_plate(plate);
  check_filter(filter);
  std::vector<Integral1D> axis(static_cast<std::size_t>(plate.width));
  for (int p = 0; p < plate.width; ++p) {
    const double centre = p + 0.5;
    const double a = std::max(0.0, centre - filter.radius), b = std::min<double>(plate.width, centre + filter.radius);
    axis[static_cast<std::size_t>(p)] =
        integrate_1d(plate, a, b, [&](double x) { return gaussian_weight(x - centre, filter); });
  }
  return separable_image(axis);
}

double ZonePlateRender::mse(Reconstruction filter) const {
  return filter == Reconstruction::Box ? box_mse : gaussian_mse;
}

ZonePlateRender render_zoneplate(const ZonePlate& plate, const std::vector<PointList>& sets,
                                 const ZonePlateOptions& options) {
  check_plate(plate);
  check_filter(options.gaussian);
  if (sets.empty()) throw std::invalid_argument("zone plate: no point sets");
  const std::size_t n = sets.front().size();
  for (const PointList& set : sets)
    if (set.size() != n || n == 0) throw std::invalid_argument("zone plate: every set needs the same n >= 1");

  const int w = plate.width;
  const std::size_t pixels = static_cast<std::size_t>(w) * static_cast<std::size_t>(w);
  ZonePlateRender render;
  render.width = w;
  render.spp = n;
  render.box.assign(pixels, 0.0);
  std::vector<double> weighted(pixels, 0.0), weights(pixels, 0.0);

  const GaussianFilter& g = options.gaussian;
  std::vector<double> wx(static_cast<std::size_t>(2 * std::ceil(g.radius) + 1));
  PointList shifted(n);
  for (int py = 0; py < w; ++py)
    for (int px = 0; px < w; ++px) {
      const auto upx = static_cast<std::uint32_t>(px), upy = static_cast<std::uint32_t>(py);
      const PointList& set = sets[fpo_hash(upx, upy, kSetChoiceDim, options.seed) % sets.size()];
      double u = 0, v = 0;
      fpo_pixel_offset(upx, upy, kShiftDim, options.seed, &u, &v);
      fpo_shift(interleaved(set), n, u, v, &shifted.data()->x);

      double box_sum = 0;
      for (const Point2& q : shifted) {
        const double sx = px + q.x, sy = py + q.y;
        const double f = plate.value(sx, sy);
        box_sum += f;
        // Splat into every pixel whose Gaussian support holds the sample,
        // with the separable weight g(dx) g(dy).
        const int x0 = std::max(0, static_cast<int>(std::ceil(sx - 0.5 - g.radius)));
        const int x1 = std::min(w - 1, static_cast<int>(std::floor(sx - 0.5 + g.radius)));
        const int y0 = std::max(0, static_cast<int>(std::ceil(sy - 0.5 - g.radius)));
        const int y1 = std::min(w - 1, static_cast<int>(std::floor(sy - 0.5 + g.radius)));
        for (int tx = x0; tx <= x1; ++tx) wx[static_cast<std::size_t>(tx - x0)] = gaussian_weight(sx - tx - 0.5, g);
        for (int ty = y0; ty <= y1; ++ty) {
          const double gy = gaussian_weight(sy - ty - 0.5, g);
          for (int tx = x0; tx <= x1; ++tx) {
            const double weight = gy * wx[static_cast<std::size_t>(tx - x0)];
            const std::size_t i =
                static_cast<std::size_t>(ty) * static_cast<std::size_t>(w) + static_cast<std::size_t>(tx);
            weighted[i] += weight * f;
            weights[i] += weight;
          }
        }
      }
      render.box[static_cast<std::size_t>(py) * static_cast<std::size_t>(w) + static_cast<std::size_t>(px)] =
          box_sum / static_cast<double>(n);
    }

  // radius >= 1/2 gives every pixel's own samples weight, so no sum is 0.
  render.gaussian.resize(pixels);
  for (std::size_t i = 0; i < pixels; ++i) render.gaussian[i] = weighted[i] / weights[i];

  render.box_reference = box_reference(plate);
  render.gaussian_reference = gaussian_reference(plate, g);
  render.box_mse = mean_squared_error(render.box, render.box_reference);
  render.gaussian_mse = mean_squared_error(render.gaussian, render.gaussian_reference);
  return render;
}

ExrImage zoneplate_image(const ZonePlateRender& render) {
  ExrImage image;
  image.width = image.height = render.width;
  image.channels = {float_channel("box.Y", render.box), float_channel("gaussian.Y", render.gaussian),
                    float_channel("reference_box.Y", render.box_reference),
                    float_channel("reference_gaussian.Y", render.gaussian_reference)};
  return image;
}

ExrImage zoneplate_error_image(const ZonePlateRender& render) {
  std::vector<double> box(render.box.size()), gaussian(render.gaussian.size());
  for (std::size_t i = 0; i < box.size(); ++i) {
    box[i] = render.box[i] - render.box_reference[i];
    gaussian[i] = render.gaussian[i] - render.gaussian_reference[i];
  }
  ExrImage image;
  image.width = image.height = render.width;
  image.channels = {float_channel("box.Y", box), float_channel("gaussian.Y", gaussian)};
  return image;
}

}  // namespace fpo::gen::analysis
