// SPDX-License-Identifier: GPL-3.0-or-later
#include "analysis/render_screen_keys.h"

#include <cmath>
#include <random>
#include <stdexcept>
#include <utility>

namespace fpo::gen::analysis {
namespace {

// One test integrand: a half-plane of the square seen through a toroidal shift.
double xor_digits(double x, double o) {
  const double scaled = x * 0x1p32, offset = o * 0x1p32;
  const auto bits = static_cast<std::uint32_t>(scaled);
  const double below = scaled - static_cast<double>(bits);
  return wrap01((static_cast<double>(bits ^ static_cast<std::uint32_t>(offset)) + below) * 0x1p-32);
}

struct TestEdge {
  Point2 q, n, shift;
  double integral = 0;
  double value(ScreenKeyShift how, Point2 p) const {
    const Point2 s = apply_screen_shift(how, p, shift);
    return (s.x - q.x) * n.x + (s.y - q.y) * n.y < 0 ? 1.0 : 0.0;
  }
};

std::vector<TestEdge> make_bank(std::uint32_t count, std::uint64_t seed) {
  std::mt19937_64 rng(seed ^ 0x5eed0fba4cULL);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<TestEdge> bank(count);
  for (TestEdge& e : bank) {
    const double angle = 2 * M_PI * unit(rng);
    e.q = {unit(rng), unit(rng)};
    e.n = {std::cos(angle), std::sin(angle)};
    e.shift = {unit(rng), unit(rng)};
    e.integral = half_plane_square_area(e.q, e.n);
  }
  return bank;
}

// The periodic autocorrelation of a discrete Gaussian (normalised to sum 1)
// on the T x T torus, as taps: the blurred energy sum_p (G*E)(p)^2 equals
// sum_p E(p) (A*E)(p).
struct Taps {
  std::vector<int> dx, dy;
  std::vector<double> weight;
  std::vector<double> full;  // T * T, A at every offset
};

Taps blur_autocorrelation(std::uint32_t tile, double sigma) {
  const int T = static_cast<int>(tile);
  const int radius = static_cast<int>(std::ceil(3 * sigma));
  std::vector<double> g;
  double total = 0;
  for (int y = -radius; y <= radius; ++y)
    for (int x = -radius; x <= radius; ++x) total += g.emplace_back(std::exp(-(x * x + y * y) / (2 * sigma * sigma)));
  for (double& w : g) w /= total;
  Taps taps;
  taps.full.assign(static_cast<std::size_t>(T) * T, 0.0);
  const int side = 2 * radius + 1;
  for (int a = 0; a < side * side; ++a)
    for (int b = 0; b < side * side; ++b) {
      const int x = ((b % side - a % side) % T + T) % T, y = ((b / side - a / side) % T + T) % T;
      taps.full[static_cast<std::size_t>(y) * T + x] += g[a] * g[b];
    }
  for (int y = 0; y < T; ++y)
    for (int x = 0; x < T; ++x) {
      const double w = taps.full[static_cast<std::size_t>(y) * T + x];
      if (w < 1e-12 * taps.full[0]) continue;
      taps.dx.push_back(x);
      taps.dy.push_back(y);
      taps.weight.push_back(w);
    }
  return taps;
}

// The error images of the bank (pixel-major: E[p * K + k]) and their blur by
// the autocorrelation (B), with the exact change of J for the moves.
class KeyState {
 public:
  KeyState(const std::vector<PointList>& sets, std::vector<ScreenKey> keys, const ScreenKeysOptions& options)
      : sets_(sets),
        shift_(options.shift),
        bank_(make_bank(options.integrands, options.seed)),
        taps_(blur_autocorrelation(options.tile, options.sigma)),
        tile_(options.tile),
        keys_(std::move(keys)),
        error_(keys_.size() * bank_.size()),
        blurred_(keys_.size() * bank_.size(), 0.0) {
    for (std::size_t p = 0; p < keys_.size(); ++p) errors_of(keys_[p], &error_[p * bank_.size()]);
    for (std::size_t p = 0; p < keys_.size(); ++p) add_blurred(p, &error_[p * bank_.size()], 1.0);
  }

  std::size_t integrands() const { return bank_.size(); }
  const std::vector<ScreenKey>& keys() const { return keys_; }

  double objective() const {
    double j = 0;
    for (std::size_t i = 0; i < error_.size(); ++i) j += error_[i] * blurred_[i];
    return j / static_cast<double>(error_.size());
  }

  void errors_of(const ScreenKey& key, double* out) const {
    const PointList& points = sets_[key.set];
    const double inv = 1.0 / static_cast<double>(points.size());
    for (std::size_t k = 0; k < bank_.size(); ++k) {
      double sum = 0;
      for (const Point2& p : points) sum += bank_[k].value(shift_, apply_screen_shift(shift_, p, key.offset));
      out[k] = sum * inv - bank_[k].integral;
    }
  }

  // Change of J when pixel p's errors become `next`; delta receives next - E(p).
  double change_one(std::size_t p, const double* next, double* delta) const {
    const std::size_t K = bank_.size();
    double dj = 0;
    for (std::size_t k = 0; k < K; ++k) {
      delta[k] = next[k] - error_[p * K + k];
      dj += delta[k] * (2 * blurred_[p * K + k] + taps_.full[0] * delta[k]);
    }
    return dj;
  }

  double change_swap(std::size_t p, std::size_t q) const {
    const std::size_t K = bank_.size();
    const double a = taps_.full[offset_index(p, q)];
    double dj = 0;
    for (std::size_t k = 0; k < K; ++k) {
      const double d = error_[q * K + k] - error_[p * K + k];
      dj += 2 * d * (blurred_[p * K + k] - blurred_[q * K + k]) + 2 * taps_.full[0] * d * d - 2 * a * d * d;
    }
    return dj;
  }

  void apply_one(std::size_t p, const ScreenKey& key, const double* delta) {
    const std::size_t K = bank_.size();
    keys_[p] = key;
    for (std::size_t k = 0; k < K; ++k) error_[p * K + k] += delta[k];
    add_blurred(p, delta, 1.0);
  }

  void apply_swap(std::size_t p, std::size_t q, double* scratch) {
    const std::size_t K = bank_.size();
    for (std::size_t k = 0; k < K; ++k) scratch[k] = error_[q * K + k] - error_[p * K + k];
    std::swap(keys_[p], keys_[q]);
    for (std::size_t k = 0; k < K; ++k) std::swap(error_[p * K + k], error_[q * K + k]);
    add_blurred(p, scratch, 1.0);
    add_blurred(q, scratch, -1.0);
  }

 private:
  std::size_t offset_index(std::size_t p, std::size_t q) const {
    const std::size_t T = tile_;
    const std::size_t x = (q % T + T - p % T) % T, y = (q / T + T - p / T) % T;
    return y * T + x;
  }

  void add_blurred(std::size_t p, const double* delta, double sign) {
    const std::size_t K = bank_.size(), T = tile_;
    const std::size_t px = p % T, py = p / T;
    for (std::size_t t = 0; t < taps_.weight.size(); ++t) {
      const std::size_t q = ((py + taps_.dy[t]) % T) * T + (px + taps_.dx[t]) % T;
      const double w = sign * taps_.weight[t];
      double* b = &blurred_[q * K];
      for (std::size_t k = 0; k < K; ++k) b[k] += w * delta[k];
    }
  }

  const std::vector<PointList>& sets_;
  ScreenKeyShift shift_;
  std::vector<TestEdge> bank_;
  Taps taps_;
  std::uint32_t tile_;
  std::vector<ScreenKey> keys_;
  std::vector<double> error_, blurred_;
};

void check_inputs(const std::vector<PointList>& sets, const ScreenKeysOptions& options) {
  if (sets.empty() || sets[0].empty()) throw std::invalid_argument("screen keys: no candidate sets");
  for (const PointList& s : sets)
    if (s.size() != sets[0].size()) throw std::invalid_argument("screen keys: candidate sets of different sizes");
  const std::uint32_t T = options.tile;
  if (T < 4 || T > 256 || (T & (T - 1)) != 0)
    throw std::invalid_argument("screen keys: the tile must be a power of two in [4, 256]");
  if (options.integrands == 0 || !(options.sigma > 0))
    throw std::invalid_argument("screen keys: need integrands > 0 and sigma > 0");
}

ScreenKey random_key(std::mt19937_64& rng, std::size_t sets) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  ScreenKey key;
  key.set = static_cast<std::uint32_t>(rng() % sets);
  key.offset = {unit(rng), unit(rng)};
  return key;
}

}  // namespace

Point2 apply_screen_shift(ScreenKeyShift shift, Point2 point, Point2 offset) {
  if (shift == ScreenKeyShift::Xor) return {xor_digits(point.x, offset.x), xor_digits(point.y, offset.y)};
  return {wrap01(point.x + offset.x), wrap01(point.y + offset.y)};
}

double half_plane_square_area(Point2 q, Point2 n) {
  // Clip the square's polygon by (y - q) . n < 0, then the shoelace formula.
  const Point2 square[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  std::vector<Point2> kept;
  for (int i = 0; i < 4; ++i) {
    const Point2 a = square[i], b = square[(i + 1) % 4];
    const double da = (a.x - q.x) * n.x + (a.y - q.y) * n.y, db = (b.x - q.x) * n.x + (b.y - q.y) * n.y;
    if (da < 0) kept.push_back(a);
    if ((da < 0) != (db < 0)) {
      const double t = da / (da - db);
      kept.push_back({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)});
    }
  }
  double twice = 0;
  for (std::size_t i = 0; i < kept.size(); ++i) {
    const Point2 a = kept[i], b = kept[(i + 1) % kept.size()];
    twice += a.x * b.y - a.y * b.x;
  }
  return std::abs(twice) / 2;
}

double screen_keys_objective(const std::vector<PointList>& sets, const std::vector<ScreenKey>& keys,
                             const ScreenKeysOptions& options) {
  check_inputs(sets, options);
  if (keys.size() != static_cast<std::size_t>(options.tile) * options.tile)
    throw std::invalid_argument("screen keys: need tile * tile keys");
  return KeyState(sets, keys, options).objective();
}

ScreenKeysResult optimise_screen_keys(const std::vector<PointList>& sets, const ScreenKeysOptions& options) {
  check_inputs(sets, options);
  std::mt19937_64 rng(options.seed * 0x9e3779b97f4a7c15ULL + 1);
  const std::size_t pixels = static_cast<std::size_t>(options.tile) * options.tile;
  std::vector<ScreenKey> start(pixels);
  for (ScreenKey& key : start) key = random_key(rng, sets.size());
  KeyState state(sets, std::move(start), options);
  ScreenKeysResult result;
  result.objective_start = state.objective();
  const std::size_t K = state.integrands();
  std::vector<double> next(K), delta(K);
  const auto proposals = static_cast<std::size_t>(options.sweeps * static_cast<double>(pixels));
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  // Temperature: a fraction of J's size per pixel, cooled geometrically to ~0.
  const double start_temperature = 0.02 * result.objective_start * static_cast<double>(K);
  for (std::size_t step = 0; step < proposals; ++step) {
    const double temperature =
        start_temperature * std::pow(1e-4, static_cast<double>(step) / static_cast<double>(proposals));
    const std::size_t p = rng() % pixels;
    if (rng() & 1) {
      const ScreenKey key = random_key(rng, sets.size());
      state.errors_of(key, next.data());
      const double dj = state.change_one(p, next.data(), delta.data());
      if (dj < 0 || unit(rng) < std::exp(-dj / temperature)) state.apply_one(p, key, delta.data());
    } else {
      const std::size_t q = rng() % pixels;
      if (q == p) continue;
      const double dj = state.change_swap(p, q);
      if (dj < 0 || unit(rng) < std::exp(-dj / temperature)) state.apply_swap(p, q, delta.data());
    }
  }
  result.objective_end = state.objective();
  result.keys = state.keys();
  return result;
}

}  // namespace fpo::gen::analysis
