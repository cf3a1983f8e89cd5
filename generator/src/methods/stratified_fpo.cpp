// SPDX-License-Identifier: GPL-3.0-or-later
#include "methods/stratified_fpo.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <vector>

#include "analysis/measures/stratification.h"
#include "optimizer/move_rule.h"
#include "torus/random_points.h"

namespace fpo::gen {
namespace {

constexpr double kEps = 1e-12;  // relative gain below which a move is noise

// Point positions in a bucket grid with moves, for exact nearest-neighbour
// distances of single points.
class MovableGrid {
 public:
  explicit MovableGrid(const PointList& points) : points_(points) {
    cells_ = std::max(1, static_cast<int>(std::sqrt(static_cast<double>(points.size()) / 2)));
    buckets_.assign(static_cast<std::size_t>(cells_) * cells_, {});
    for (std::uint32_t i = 0; i < points_.size(); ++i) bucket(points_[i]).push_back(i);
  }
  const Point2& operator[](std::uint32_t i) const { return points_[i]; }
  const PointList& points() const { return points_; }
  std::uint32_t size() const { return static_cast<std::uint32_t>(points_.size()); }

  void move(std::uint32_t i, const Point2& p) {
    std::vector<std::uint32_t>& from = bucket(points_[i]);
    *std::find(from.begin(), from.end(), i) = from.back();
    from.pop_back();
    points_[i] = p;
    bucket(p).push_back(i);
  }

  // The squared distance from point i to its nearest other point, exactly
  // when that is at least cutoff2; otherwise some value below cutoff2 (the
  // search stops after the first ring of cells that finds one).
  double nearest2(std::uint32_t i, double cutoff2 = 0) const {
    const Point2& q = points_[i];
    const int cx = cell(q.x), cy = cell(q.y);
    const double side = 1.0 / cells_;
    double best = std::numeric_limits<double>::infinity();
    auto scan = [&](int x, int y) {
      for (const std::uint32_t j : buckets_[static_cast<std::size_t>(wrap(y)) * cells_ + wrap(x)])
        if (j != i) best = std::min(best, torus_distance2(q, points_[j]));
    };
    for (int r = 0;; ++r) {
      if (2 * r + 1 >= cells_) {  // the ring would wrap onto itself: scan all
        best = std::numeric_limits<double>::infinity();
        for (int y = 0; y < cells_; ++y)
          for (int x = 0; x < cells_; ++x) scan(x, y);
        return best;
      }
      for (int dx = -r; dx <= r; ++dx) {
        scan(cx + dx, cy - r);
        if (r > 0) scan(cx + dx, cy + r);
      }
      for (int dy = -r + 1; dy <= r - 1; ++dy) {
        scan(cx - r, cy + dy);
        scan(cx + r, cy + dy);
      }
      if (best < cutoff2) return best;
      const double reach = r * side;  // unscanned points are at least this far
      if (best <= reach * reach) return best;
    }
  }

 private:
  int cell(double c) const { return std::min(cells_ - 1, static_cast<int>(c * cells_)); }
  int wrap(int c) const { return ((c % cells_) + cells_) % cells_; }
  std::vector<std::uint32_t>& bucket(const Point2& p) {
    return buckets_[static_cast<std::size_t>(cell(p.y)) * cells_ + cell(p.x)];
  }
  PointList points_;
  int cells_ = 1;
  std::vector<std::vector<std::uint32_t>> buckets_;
};

// Min and sum of the mindists of a group of points.
struct GroupSpacing {
  double min2 = std::numeric_limits<double>::infinity();
  double sum = 0;
};

// Local maximin: the moved group's smallest mindist grows, or stays and the
// mean grows.
bool better(const GroupSpacing& after, const GroupSpacing& before) {
  if (gains_by(after.min2, before.min2, 2 * kEps)) return true;
  return after.min2 >= before.min2 && after.sum > before.sum * (1 + kEps);
}

// The stratified state: strata a, b, offsets u, v, positions in the grid.
class StratifiedSet {
 public:
  StratifiedSet(std::vector<std::uint32_t> a, std::vector<std::uint32_t> b, std::vector<double> u,
                std::vector<double> v)
      : n_(static_cast<std::uint32_t>(a.size())),
        a_(std::move(a)),
        b_(std::move(b)),
        u_(std::move(u)),
        v_(std::move(v)),
        grid_(positions()) {
    col_owner_.resize(n_);
    row_owner_.resize(n_);
    for (std::uint32_t i = 0; i < n_; ++i) col_owner_[a_[i]] = row_owner_[b_[i]] = i;
  }

  std::uint32_t size() const { return n_; }
  std::uint32_t a(std::uint32_t i) const { return a_[i]; }
  std::uint32_t b(std::uint32_t i) const { return b_[i]; }
  std::uint32_t col_owner(std::uint32_t c) const { return col_owner_[c]; }
  std::uint32_t row_owner(std::uint32_t r) const { return row_owner_[r]; }
  const PointList& points() const { return grid_.points(); }
  double nearest2(std::uint32_t i, double cutoff2 = 0) const { return grid_.nearest2(i, cutoff2); }

  GroupSpacing spacing(const std::vector<std::uint32_t>& group) const {
    GroupSpacing s;
    for (const std::uint32_t i : group) {
      const double d2 = grid_.nearest2(i);
      s.min2 = std::min(s.min2, d2);
      s.sum += std::sqrt(d2);
    }
    return s;
  }

  // Gives i the y stratum and offset of j and j those of i.
  void swap_y(std::uint32_t i, std::uint32_t j) {
    std::swap(b_[i], b_[j]);
    std::swap(v_[i], v_[j]);
    row_owner_[b_[i]] = i;
    row_owner_[b_[j]] = j;
    place(i);
    place(j);
  }
  void set_x_stratum(std::uint32_t i, std::uint32_t c) {
    a_[i] = c;
    col_owner_[c] = i;
    place(i);
  }
  void set_y_stratum(std::uint32_t i, std::uint32_t r) {
    b_[i] = r;
    row_owner_[r] = i;
    place(i);
  }
  void set_offset(std::uint32_t i, double u, double v) {
    u_[i] = u;
    v_[i] = v;
    place(i);
  }
  double u(std::uint32_t i) const { return u_[i]; }
  double v(std::uint32_t i) const { return v_[i]; }

 private:
  Point2 position(std::uint32_t i) const {
    return {stratum_coordinate(a_[i], u_[i], n_), stratum_coordinate(b_[i], v_[i], n_)};
  }
  PointList positions() const {
    PointList p(n_);
    for (std::uint32_t i = 0; i < n_; ++i) p[i] = position(i);
    return p;
  }
  void place(std::uint32_t i) { grid_.move(i, position(i)); }

  std::uint32_t n_;
  std::vector<std::uint32_t> a_, b_;
  std::vector<double> u_, v_;
  MovableGrid grid_;
  std::vector<std::uint32_t> col_owner_, row_owner_;
};

// Tries swapping the y of i with each candidate; applies the best accepted.
bool best_swap(StratifiedSet& set, std::uint32_t i, const std::vector<std::uint32_t>& candidates) {
  const double di2 = set.nearest2(i);
  std::uint32_t best_j = i;
  double best_gain_min = 0, best_gain_sum = 0;
  for (const std::uint32_t j : candidates) {
    if (j == i) continue;
    GroupSpacing before;
    const double dj2 = set.nearest2(j);
    before.min2 = std::min(di2, dj2);
    before.sum = std::sqrt(di2) + std::sqrt(dj2);
    set.swap_y(i, j);
    GroupSpacing after;
    // Below before.min2 the move is refused whatever the exact value.
    const double ai2 = set.nearest2(i, before.min2);
    if (ai2 >= before.min2) {
      const double aj2 = set.nearest2(j, before.min2);
      after.min2 = std::min(ai2, aj2);
      after.sum = std::sqrt(ai2) + std::sqrt(aj2);
      if (better(after, before)) {
        const double gain_min = after.min2 / before.min2, gain_sum = after.sum - before.sum;
        if (gain_min > best_gain_min || (gain_min == best_gain_min && gain_sum > best_gain_sum)) {
          best_gain_min = gain_min;
          best_gain_sum = gain_sum;
          best_j = j;
        }
      }
    }
    set.swap_y(i, j);  // undo
  }
  if (best_j == i) return false;
  set.swap_y(i, best_j);
  return true;
}

// Moves i to the best of 16 offsets in its cell, if better: one in each
// cell of a 4 x 4 grid, at a hashed position, so positions do not snap to a
// grid shared by all points.
bool best_offset(StratifiedSet& set, std::uint32_t i, std::uint64_t round) {
  const double u0 = set.u(i), v0 = set.v(i);
  const double d0 = set.nearest2(i);
  double best = d0 * (1 + 2 * kEps), bu = u0, bv = v0;
  for (int k = 0; k < 16; ++k) {
    const std::uint64_t draw = round * 16 + static_cast<std::uint64_t>(k);
    const double u = ((k % 4) + hashed_unit(i, draw, 0)) / 4.0;
    const double v = ((k / 4) + hashed_unit(i, draw, 1)) / 4.0;
    set.set_offset(i, u, v);
    const double d2 = set.nearest2(i, best);
    if (d2 > best) {
      best = d2;
      bu = u;
      bv = v;
    }
  }
  set.set_offset(i, bu, bv);
  return bu != u0 || bv != v0;
}

struct PassStats {
  double min2 = 0, mean = 0;
};
PassStats measure(const StratifiedSet& set) {
  PassStats s;
  s.min2 = std::numeric_limits<double>::infinity();
  for (std::uint32_t i = 0; i < set.size(); ++i) {
    const double d2 = set.nearest2(i);
    s.min2 = std::min(s.min2, d2);
    s.mean += std::sqrt(d2);
  }
  s.mean /= set.size();
  return s;
}

// Runs passes until the stop rule fires; `pass` returns the moves it made.
template <class Pass>
void run_passes(StratifiedSet& set, const StratifiedOptions& options, StratifiedReport& report, Pass pass) {
  PassStats last = measure(set);
  report.stop_reason = "max-passes";
  while (report.passes < options.max_passes) {
    const std::uint64_t moves = pass();
    ++report.passes;
    const PassStats now = measure(set);
    if (moves == 0) {
      report.stop_reason = "fixed-point";
      break;
    }
    if (now.min2 <= last.min2 && now.mean - last.mean < options.converged_eps * last.mean) {
      report.stop_reason = "converged";
      break;
    }
    last = now;
  }
}

std::uint32_t checked_size(const PointList& points) {
  if (points.size() < 2) throw std::invalid_argument("stratified FPO needs at least 2 points");
  if (points.size() > (1u << 30)) throw std::invalid_argument("stratified FPO: too many points");
  return static_cast<std::uint32_t>(points.size());
}

std::vector<std::uint32_t> ranks(const PointList& points, bool y) {
  const std::uint32_t n = static_cast<std::uint32_t>(points.size());
  std::vector<std::uint32_t> order(n), rank(n);
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(), [&](std::uint32_t p, std::uint32_t q) {
    return y ? points[p].y < points[q].y : points[p].x < points[q].x;
  });
  for (std::uint32_t r = 0; r < n; ++r) rank[order[r]] = r;
  return rank;
}

// The offset of coordinate c in stratum s of n, clamped into [0, 1).
double clamped_offset(double c, std::uint32_t s, std::uint32_t n) {
  return std::clamp(c * n - s, 0.0, 0x1.fffffffffffffp-1);
}

StratifiedSet clamped_state(const PointList& points) {
  const std::uint32_t n = checked_size(points);
  std::vector<std::uint32_t> a = ranks(points, false), b = ranks(points, true);
  std::vector<double> u(n), v(n);
  for (std::uint32_t i = 0; i < n; ++i) {
    u[i] = clamped_offset(points[i].x, a[i], n);
    v[i] = clamped_offset(points[i].y, b[i], n);
  }
  return StratifiedSet(std::move(a), std::move(b), std::move(u), std::move(v));
}

unsigned log2_of(std::uint32_t n) {
  unsigned m = 0;
  while ((1u << m) < n) ++m;
  return m;
}

unsigned common_prefix(std::uint32_t p, std::uint32_t q, unsigned m) {
  unsigned len = 0;
  while (len < m && ((p ^ q) >> (m - 1 - len)) == 0) ++len;
  return len;
}

}  // namespace

double stratum_coordinate(std::uint32_t a, double o, std::uint32_t n) {
  double x = (a + o) / static_cast<double>(n);
  while (x >= 1 || analysis::exact_stratum(x, n) > a) x = std::nextafter(x, 0.0);
  while (analysis::exact_stratum(x, n) < a) x = std::nextafter(x, 1.0);
  // Renderers and the runtime's tables hold float32: a coordinate that
  // rounds to nearest into a neighbouring stratum (within half a float ulp
  // of an edge) moves to the nearest float inside its own. Others keep
  // their double bits.
  const auto float_stratum = [n](float f) { return analysis::exact_stratum(static_cast<double>(f), n); };
  float f = static_cast<float>(x);
  if (f < 1.0f && float_stratum(f) == a) return x;
  while (f >= 1.0f || float_stratum(f) > a) f = std::nextafter(f, 0.0f);
  while (float_stratum(f) < a) f = std::nextafter(f, 1.0f);
  return static_cast<double>(f);
}

PointList rank_clamped(const PointList& points) { return clamped_state(points).points(); }

PointList optimize_nrooks(const PointList& start, const StratifiedOptions& options, StratifiedReport& report) {
  report = {};
  StratifiedSet set = clamped_state(start);
  const std::uint32_t n = set.size();
  const auto window = static_cast<std::uint32_t>(std::ceil(options.window * std::sqrt(static_cast<double>(n))));
  std::vector<std::uint32_t> candidates;
  run_passes(set, options, report, [&] {
    std::uint64_t moves = 0;
    for (std::uint32_t i = 0; i < n; ++i) {
      candidates.clear();
      for (std::uint32_t d = 1; d <= window && 2 * d < n; ++d) {
        candidates.push_back(set.row_owner((set.b(i) + d) % n));
        candidates.push_back(set.row_owner((set.b(i) + n - d) % n));
        candidates.push_back(set.col_owner((set.a(i) + d) % n));
        candidates.push_back(set.col_owner((set.a(i) + n - d) % n));
      }
      if (best_swap(set, i, candidates)) ++moves;
      if (options.offsets && best_offset(set, i, report.passes)) ++moves;
    }
    return moves;
  });
  return set.points();
}

PointList optimize_net(const PointList& start, const StratifiedOptions& options, StratifiedReport& report) {
  report = {};
  const std::uint32_t n = checked_size(start);
  if (!analysis::is_dyadic_net(start)) throw std::invalid_argument("optimize_net: the start set is not a (0,m,2)-net");
  const unsigned m = log2_of(n);
  // In a net, x strata and y strata are permutations: the clamp keeps them.
  StratifiedSet set = clamped_state(start);
  std::vector<std::uint32_t> group, candidates;
  // Flips digit t (1 = the top) of x (or y) for every point under one node.
  auto flip_nodes = [&](bool y) {
    std::uint64_t moves = 0;
    for (unsigned t = 2; t <= m; ++t) {
      const std::uint32_t span = 1u << (m - t + 1), half = span / 2;
      for (std::uint32_t base = 0; base < n; base += span) {
        group.clear();
        for (std::uint32_t s = base; s < base + span; ++s) group.push_back(y ? set.row_owner(s) : set.col_owner(s));
        const GroupSpacing before = set.spacing(group);
        auto apply = [&] {
          for (const std::uint32_t i : group) {
            const std::uint32_t s = (y ? set.b(i) : set.a(i)) ^ half;
            if (y)
              set.set_y_stratum(i, s);
            else
              set.set_x_stratum(i, s);
          }
        };
        apply();
        if (better(set.spacing(group), before))
          ++moves;
        else
          apply();  // a flip is its own inverse
      }
    }
    return moves;
  };
  run_passes(set, options, report, [&] {
    std::uint64_t moves = flip_nodes(false) + flip_nodes(true);
    for (std::uint32_t i = 0; i < n; ++i) {
      // The partners: the other point of each elementary interval of area
      // 2/n around i (k x digits, m-1-k y digits). Swapping y with it keeps
      // the net: the two share k x digits and m-1-k y digits.
      candidates.clear();
      for (unsigned k = 0; k < m; ++k) {
        // Scan the smaller of the two blocks: the columns sharing i's top k x
        // digits, or the rows sharing its top m-1-k y digits.
        const std::uint32_t columns = 1u << (m - k), rows = 1u << (k + 1);
        const bool by_column = columns <= rows;
        const std::uint32_t block = by_column ? columns : rows;
        const std::uint32_t first = (by_column ? set.a(i) : set.b(i)) & ~(block - 1);
        for (std::uint32_t s = first; s < first + block; ++s) {
          const std::uint32_t j = by_column ? set.col_owner(s) : set.row_owner(s);
          const bool same =
              by_column ? common_prefix(set.b(i), set.b(j), m) >= m - 1 - k : common_prefix(set.a(i), set.a(j), m) >= k;
          if (j != i && same) {
            candidates.push_back(j);
            break;
          }
        }
      }
      if (best_swap(set, i, candidates)) ++moves;
      if (options.offsets && best_offset(set, i, report.passes)) ++moves;
    }
    return moves;
  });
  return set.points();
}

}  // namespace fpo::gen
