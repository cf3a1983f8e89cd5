// SPDX-License-Identifier: GPL-3.0-or-later
#include "methods/baselines/pmj02.h"

#include <stdexcept>
#include <string>
#include <vector>

#include "torus/random_points.h"

namespace fpo::gen::analysis {
namespace {

constexpr int kBits = 53;  // coordinates are integers over 2^53
constexpr unsigned kMaxLevel = 26;

// Hash dimensions of the choices (0 and 1 are the coordinates' low bits).
constexpr std::uint32_t kDimFirstX = 0, kDimFirstY = 1, kDimFlip = 2, kDimPick = 3, kDimLowX = 4, kDimLowY = 5;

// Which elementary intervals of the 2c-point net are occupied: for each shape
// k = 0..L (x split in 2^k, y in 2^(L-k)) one flag per interval.
class NetOccupancy {
 public:
  explicit NetOccupancy(unsigned level) : level_(level), size_(std::size_t{1} << level), flags_((level + 1) * size_) {}

  // a, b: the fine strata (top `level` bits of x and y).
  bool free(std::uint64_t a, std::uint64_t b) const {
    for (unsigned k = 0; k <= level_; ++k)
      if (flags_[k * size_ + index(k, a, b)]) return false;
    return true;
  }
  void occupy(std::uint64_t a, std::uint64_t b) {
    for (unsigned k = 0; k <= level_; ++k) flags_[k * size_ + index(k, a, b)] = 1;
  }

 private:
  std::size_t index(unsigned k, std::uint64_t a, std::uint64_t b) const {
    return static_cast<std::size_t>(((a >> (level_ - k)) << (level_ - k)) | (b >> k));
  }
  unsigned level_;
  std::size_t size_;
  std::vector<unsigned char> flags_;
};

struct Cell {
  std::uint64_t a, b;
};

class Pmj02Builder {
 public:
  Pmj02Builder(std::uint64_t seed, Pmj02Report& report) : seed_(seed), report_(report) {}

  void first_point() {
    xs_.push_back(hash_mix(seed_, 0, kDimFirstX) >> (64 - kBits));
    ys_.push_back(hash_mix(seed_, 0, kDimFirstY) >> (64 - kBits));
  }

  // Doubles the sequence from 2^l to 2^(l+1) points. A level whose greedy
  // choices leave a point no valid cell at all is redone with the next salt.
  void double_from(unsigned l) {
    for (std::uint64_t attempt = 0; attempt < 64; ++attempt) {
      if (try_double(l, attempt)) return;
      ++report_.level_retries;
    }
    throw std::runtime_error("pmj02: no valid placement at level " + std::to_string(l + 1) + " after 64 attempts");
  }

  PointList points(std::size_t n) const {
    PointList out(n);
    for (std::size_t i = 0; i < n; ++i)
      out[i] = {static_cast<double>(xs_[i]) * 0x1p-53, static_cast<double>(ys_[i]) * 0x1p-53};
    return out;
  }

 private:
  std::uint64_t hash(std::uint64_t index, std::uint64_t attempt, std::uint32_t dim) const {
    return hash_mix(seed_, index | (attempt << 40), dim);
  }

  bool try_double(unsigned l, std::uint64_t attempt) {
    const std::size_t c = std::size_t{1} << l;
    const unsigned level = l + 1;                                        // the new set's net level
    const unsigned sub_bits = l / 2 + 1;                                 // subquadrants: a 2^sub_bits grid
    const std::uint64_t width = std::uint64_t{1} << (level - sub_bits);  // fine cells per subquadrant side
    NetOccupancy occupancy(level);
    for (std::size_t i = 0; i < c; ++i) occupancy.occupy(xs_[i] >> (kBits - level), ys_[i] >> (kBits - level));
    std::vector<unsigned char> flips(c / 2);
    std::vector<Cell> candidates;
    std::vector<std::uint64_t> new_x(c), new_y(c);
    for (std::size_t i = 0; i < c; ++i) {
      const std::uint64_t qa = xs_[i] >> (kBits - sub_bits), qb = ys_[i] >> (kBits - sub_bits);
      const std::uint64_t index = c + i;
      bool found = false;
      if (l % 2 == 0) {
        found = collect(occupancy, (qa ^ 1) * width, (qb ^ 1) * width, width, candidates);
      } else if (i < c / 2) {
        // i's pair is i + c/2 (placed diagonally at the previous level): both
        // new points step along the same axis, so they fill the free two.
        unsigned flip = static_cast<unsigned>(hash(index, attempt, kDimFlip) & 1);
        for (int tries = 0; tries < 2 && !found; ++tries, flip ^= 1) {
          found = collect(occupancy, (qa ^ flip) * width, (qb ^ (flip ^ 1)) * width, width, candidates);
          flips[i] = static_cast<unsigned char>(flip);
        }
      } else {
        const unsigned flip = flips[i - c / 2];
        found = collect(occupancy, (qa ^ flip) * width, (qb ^ (flip ^ 1)) * width, width, candidates);
      }
      if (!found) {
        ++report_.subquadrant_fallbacks;
        if (!collect(occupancy, 0, 0, std::uint64_t{1} << level, candidates)) return false;
      }
      // A uniform pick: 32 hash bits scaled to the candidate count (< 2^32).
      const Cell cell =
          candidates[static_cast<std::size_t>(((hash(index, attempt, kDimPick) >> 32) * candidates.size()) >> 32)];
      occupancy.occupy(cell.a, cell.b);
      const unsigned low = kBits - level;
      new_x[i] = (cell.a << low) | (hash(index, attempt, kDimLowX) >> (64 - low));
      new_y[i] = (cell.b << low) | (hash(index, attempt, kDimLowY) >> (64 - low));
    }
    xs_.insert(xs_.end(), new_x.begin(), new_x.end());
    ys_.insert(ys_.end(), new_y.begin(), new_y.end());
    return true;
  }

  // The valid fine cells of the square [a0, a0 + w) x [b0, b0 + w).
  static bool collect(const NetOccupancy& occupancy, std::uint64_t a0, std::uint64_t b0, std::uint64_t w,
                      std::vector<Cell>& out) {
    out.clear();
    for (std::uint64_t a = a0; a < a0 + w; ++a)
      for (std::uint64_t b = b0; b < b0 + w; ++b)
        if (occupancy.free(a, b)) out.push_back({a, b});
    return !out.empty();
  }

  std::uint64_t seed_;
  Pmj02Report& report_;
  std::vector<std::uint64_t> xs_, ys_;
};

}  // namespace

PointList pmj02_points(std::size_t n, std::uint64_t seed, Pmj02Report* report) {
  if (n > (std::size_t{1} << kMaxLevel))
    throw std::invalid_argument("pmj02: n = " + std::to_string(n) + " is above the supported 2^26");
  Pmj02Report local;
  Pmj02Report& r = report ? *report : local;
  r = {};
  if (n == 0) return {};
  Pmj02Builder builder(seed, r);
  builder.first_point();
  for (unsigned l = 0; (std::size_t{1} << l) < n; ++l) builder.double_from(l);
  return builder.points(n);
}

}  // namespace fpo::gen::analysis
