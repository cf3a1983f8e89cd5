// SPDX-License-Identifier: GPL-3.0-or-later
#include "order/progressive_relax.h"

#include <fpo/fpo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <vector>

#include "optimizer/move_rule.h"
#include "order/nested_order.h"
#include "torus/point_grid.h"

namespace fpo::gen {

const char* progressive_start_name(ProgressiveStart start) {
  return start == ProgressiveStart::Lattice ? "lattice" : "fpo";
}

ProgressiveStart parse_progressive_start(const std::string& name) {
  if (name == "fpo") return ProgressiveStart::Fpo;
  if (name == "lattice") return ProgressiveStart::Lattice;
  throw std::invalid_argument("unknown progressive start '" + name + "' (known: fpo, lattice)");
}

std::string RelaxOptions::params_json() const {
  char text[300];
  std::snprintf(text, sizeof text, "{\"prefix-target\":%.17g,\"full-target\":%.17g,\"passes\":%u,\"spread-passes\":%u",
                prefix_target, full_target, passes, spread_passes);
  std::string json = text;
  if (start == ProgressiveStart::Lattice) {
    std::snprintf(text, sizeof text, ",\"start\":\"lattice\",\"jitter\":%.17g", jitter);
    json += text;
  }
  return json + "}";
}

namespace {

struct Neighbour {
  Point2 offset;  // q - x0, the nearest toroidal image
  double inv_w2;  // 1 / w^2
};

double wrapped_delta(double d) {
  if (d > 0.5) return d - 1.0;
  if (d < -0.5) return d + 1.0;
  return d;
}

// Smallest weighted squared distance from x0 + (dx, dy) to the neighbours.
double score2(const std::vector<Neighbour>& list, double dx, double dy) {
  double best = std::numeric_limits<double>::infinity();
  for (const Neighbour& q : list) {
    // Wrapped again: coarse points move far enough for another image to be nearer.
    const double ex = wrapped_delta(q.offset.x - dx), ey = wrapped_delta(q.offset.y - dy);
    best = std::min(best, (ex * ex + ey * ey) * q.inv_w2);
  }
  return best;
}

bool circumcentre(const Point2& a, const Point2& b, const Point2& c, Point2& out) {
  const double bx = b.x - a.x, by = b.y - a.y, cx = c.x - a.x, cy = c.y - a.y;
  const double d = 2 * (bx * cy - by * cx);
  if (std::fabs(d) < 1e-300) return false;
  const double b2 = bx * bx + by * by, c2 = cx * cx + cy * cy;
  out = {a.x + (cy * b2 - by * c2) / d, a.y + (bx * c2 - cx * b2) / d};
  return true;
}

// Compass search: from offset `at` of value `best`, step to the best of the
// eight compass neighbours at distance `step` when it improves, else halve the
// step; at most `iterations` rounds, until the step falls to `min_step`.
template <class Eval>
void compass_search(Point2& at, double& best, double step, int iterations, double min_step, Eval eval) {
  static const double kDirs[8][2] = {{1, 0},
                                     {-1, 0},
                                     {0, 1},
                                     {0, -1},
                                     {0.7071067811865476, 0.7071067811865476},
                                     {-0.7071067811865476, 0.7071067811865476},
                                     {0.7071067811865476, -0.7071067811865476},
                                     {-0.7071067811865476, -0.7071067811865476}};
  for (int iteration = 0; iteration < iterations && step > min_step; ++iteration) {
    double local = best;
    Point2 next = at;
    for (const auto& dir : kDirs) {
      const double dx = at.x + step * dir[0], dy = at.y + step * dir[1];
      const double v = eval(dx, dy);
      if (v > local) {
        local = v;
        next = {dx, dy};
      }
    }
    if (local > best) {
      best = local;
      at = next;
    } else {
      step *= 0.5;
    }
  }
}

class Relaxer {
 public:
  static constexpr double kMinReach = 0.5;

  Relaxer(const PointList& nested, const RelaxOptions& options)
      : points_(nested), grid_(points_, nested.size()), first_free_(options.first_free) {
    const std::uint32_t n = static_cast<std::uint32_t>(nested.size());
    const std::vector<std::uint32_t> sizes = prefix_sizes(n);
    level_.resize(n);
    for (std::size_t l = 0, i = 0; i < n; ++i) {
      while (i >= sizes[l]) ++l;
      level_[i] = static_cast<std::uint32_t>(l);
    }
    std::vector<double> r(sizes.size(), 0.0);
    for (std::size_t l = 0; l < sizes.size(); ++l) {
      const double target = sizes[l] == n ? options.full_target : options.prefix_target;
      r[l] = options.flat ? 1.0 : target * fpo_d_max(std::max<std::uint32_t>(sizes[l], 2));
    }
    weight_.assign(sizes.size(), 0.0);
    double running = 0;
    for (std::size_t l = sizes.size(); l-- > 0;) weight_[l] = running = std::max(running, r[l]);
    for (std::uint32_t i = 0; i < n; ++i) grid_.insert(i);
    level_min_.assign(sizes.size(), 0.0);
    for (std::size_t l = 0; l < sizes.size(); ++l) {
      const std::uint32_t m = std::max<std::uint32_t>(sizes[l], 2);
      spread_dmax_.push_back(fpo_d_max(m));
      spread_scale_.push_back(1.0 / (fpo_d_max(m) * m));
    }
  }

  // One pass over all points in order; returns how many moved.
  std::size_t pass() {
    std::size_t moved = 0;
    for (std::uint32_t i = first_free_; i < points_.size(); ++i) moved += move(i) ? 1 : 0;
    return moved;
  }

  // One spreading pass (see relax_nested); returns how many moved.
  std::size_t spread_pass(double floor) {
    std::size_t moved = 0;
    for (std::uint32_t i = first_free_; i < points_.size(); ++i) moved += spread(i, floor) ? 1 : 0;
    return moved;
  }

  double worst_ratio() const {
    double worst = std::numeric_limits<double>::infinity();
    for (std::uint32_t i = 0; i < points_.size(); ++i) worst = std::min(worst, current_score(i));
    return worst;
  }

  const PointList& points() const { return points_; }

 private:
  double pair_weight(std::uint32_t i, std::uint32_t j) const { return weight_[std::max(level_[i], level_[j])]; }

  // Point i's smallest weighted distance to the others (not squared).
  double current_score(std::uint32_t i) const {
    // Every weight is at most weight_[level i]; the weighted nearest lies
    // within s * weight_[level i] of the point, s <= the unweighted nearest / w_min.
    const Point2 p = points_[i];
    const NearestMember nearest = grid_.nearest(p, i);
    const double bound = std::sqrt(nearest.distance2) / weight_.back() * weight_[level_[i]] * (1 + 1e-9);
    double best2 = std::numeric_limits<double>::infinity();
    grid_.for_each_near(p, std::min(bound, 0.75), [&](std::uint32_t j, double d2) {
      if (j == i) return;
      const double w = pair_weight(i, j);
      best2 = std::min(best2, d2 / (w * w));
    });
    return std::sqrt(best2);
  }

  bool move(std::uint32_t i) {
    const Point2 x0 = points_[i];
    // A point pressed against a neighbour (s far below the targets) still
    // looks as far as half its level's target spacing, or it could never
    // leave (measured: jittered lattice starts kept pairs at 0.1 d_max).
    const double s = std::max(current_score(i), kMinReach);
    const double wi = weight_[level_[i]];
    // Moves reach at most s * w(level); scores are exact up to the cap 1.5 s
    // (beyond it any candidate is an improvement, and the cap keeps the
    // gathering local).
    const double cap = 1.5 * s;
    const double reach = s * wi;
    const double gather = std::min(reach + cap * wi, 0.75);
    neighbours_.clear();
    grid_.for_each_near(x0, gather, [&](std::uint32_t j, double d2) {
      if (j == i) return;
      const double w = pair_weight(i, j);
      // Only neighbours that can be the nearest (weighted) within reach.
      if (std::sqrt(d2) - reach > cap * w) return;
      const Point2 q = points_[j];
      neighbours_.push_back({{wrapped_delta(q.x - x0.x), wrapped_delta(q.y - x0.y)}, 1.0 / (w * w)});
    });
    if (neighbours_.size() < 3) return false;
    const double cap2 = cap * cap, reach2 = reach * reach;
    auto eval = [&](double dx, double dy) {
      if (dx * dx + dy * dy > reach2) return -1.0;
      return std::min(score2(neighbours_, dx, dy), cap2);
    };
    // Starts: the circumcentres of triples of the most constraining neighbours.
    std::vector<std::pair<double, std::uint32_t>> closest;
    for (std::uint32_t k = 0; k < neighbours_.size(); ++k) {
      const Neighbour& q = neighbours_[k];
      closest.push_back({(q.offset.x * q.offset.x + q.offset.y * q.offset.y) * q.inv_w2, k});
    }
    const std::size_t K = std::min<std::size_t>(closest.size(), 7);
    std::partial_sort(closest.begin(), closest.begin() + static_cast<std::ptrdiff_t>(K), closest.end());
    double best = eval(0, 0);
    const double start = best;
    Point2 at{0, 0};
    for (std::size_t a = 0; a < K; ++a)
      for (std::size_t b = a + 1; b < K; ++b)
        for (std::size_t c = b + 1; c < K; ++c) {
          Point2 centre;
          if (!circumcentre(neighbours_[closest[a].second].offset, neighbours_[closest[b].second].offset,
                            neighbours_[closest[c].second].offset, centre))
            continue;
          const double v = eval(centre.x, centre.y);
          if (v > best) {
            best = v;
            at = centre;
          }
        }
    // Compass search around the best start.
    const double step = 0.25 * std::sqrt(closest[0].first) * std::sqrt(1.0 / neighbours_[closest[0].second].inv_w2);
    compass_search(at, best, step, 40, 1e-4 * reach, eval);
    return move_if_gained(i, x0, at, best, start);
  }

  // Moves point i from x0 by `at` if `best` gains on `start`.
  bool move_if_gained(std::uint32_t i, Point2 x0, Point2 at, double best, double start) {
    if (!gains_by(best, start, 1e-12)) return false;
    grid_.erase(i);
    points_[i] = {wrap01(x0.x + at.x), wrap01(x0.y + at.y)};
    grid_.insert(i);
    return true;
  }

  struct LevelNeighbour {
    Point2 offset;
    double inv_w2;
    std::uint32_t level;
  };

  // Point i's share of the prefixes' delta-bar at offset (dx, dy), or -1 if
  // a pair would fall below `floor2` (weighted, squared).
  double spread_value(std::uint32_t li, double dx, double dy, double floor2, double cap) const {
    std::fill(level_min_.begin(), level_min_.end(), cap * cap);
    for (const LevelNeighbour& q : spread_list_) {
      const double ex = wrapped_delta(q.offset.x - dx), ey = wrapped_delta(q.offset.y - dy);
      const double d2 = ex * ex + ey * ey;
      if (d2 * q.inv_w2 < floor2) return -1;
      const std::uint32_t l = std::max(q.level, li);
      level_min_[l] = std::min(level_min_[l], d2);
    }
    double value = 0, running = cap * cap;
    for (std::size_t l = li; l < level_min_.size(); ++l) {
      running = std::min(running, level_min_[l]);
      value += std::sqrt(running) * spread_scale_[l];
    }
    return value;
  }

  bool spread(std::uint32_t i, double floor) {
    const Point2 x0 = points_[i];
    const std::uint32_t li = level_[i];
    if (li == 0) return false;
    // Nearest neighbours of every prefix i is in lie within about 1.2 d_max
    // of the coarsest; beyond `cap` a distance counts as cap.
    const double cap = std::min(1.6 * spread_dmax_[li], 0.3);
    const double reach = 0.25 * cap;
    spread_list_.clear();
    grid_.for_each_near(x0, std::min(cap + reach, 0.75), [&](std::uint32_t j, double) {
      if (j == i) return;
      const double w = pair_weight(i, j);
      const Point2 q = points_[j];
      spread_list_.push_back({{wrapped_delta(q.x - x0.x), wrapped_delta(q.y - x0.y)}, 1.0 / (w * w), level_[j]});
    });
    if (spread_list_.size() < 3) return false;
    const double floor2 = floor * floor;
    const double start = spread_value(li, 0, 0, floor2, cap);
    if (start < 0) return false;
    double best = start;
    Point2 at{0, 0};
    const NearestMember nearest = grid_.nearest(x0, i);
    // Offsets beyond reach score -1, below any start (start >= 0).
    compass_search(at, best, 0.2 * std::sqrt(nearest.distance2), 24, 1e-3 * std::sqrt(nearest.distance2),
                   [&](double dx, double dy) {
                     if (dx * dx + dy * dy > reach * reach) return -1.0;
                     return spread_value(li, dx, dy, floor2, cap);
                   });
    return move_if_gained(i, x0, at, best, start);
  }

  PointList points_;
  TorusGrid grid_;
  std::vector<LevelNeighbour> spread_list_;
  mutable std::vector<double> level_min_;
  std::vector<double> spread_scale_;  // per level: 1 / (d_max * size)
  std::vector<double> spread_dmax_;   // per level: d_max
  std::uint32_t first_free_ = 0;
  std::vector<std::uint32_t> level_;
  std::vector<double> weight_;  // per level: the weight of pairs whose coarser member is there
  std::vector<Neighbour> neighbours_;
};

}  // namespace

RelaxResult relax_nested(const PointList& nested, const RelaxOptions& options) {
  RelaxResult result;
  if (nested.size() < 4) {
    result.points = nested;
    return result;
  }
  Relaxer relaxer(nested, options);
  for (std::uint32_t pass = 0; pass < options.passes; ++pass) {
    ++result.passes;
    if (relaxer.pass() == 0) break;
  }
  if (options.spread_passes > 0) {
    const double floor = relaxer.worst_ratio();
    for (std::uint32_t pass = 0; pass < options.spread_passes; ++pass)
      if (relaxer.spread_pass(floor) == 0) break;
  }
  result.points = relaxer.points();
  result.worst_ratio = relaxer.worst_ratio();
  return result;
}

}  // namespace fpo::gen
