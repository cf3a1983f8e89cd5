// SPDX-License-Identifier: MIT
#include "sample_strata.h"

#include <algorithm>
#include <cmath>

#include "fpo/sample.h"

namespace fpo::internal {

namespace {

// The column of z as sample.h computes it, col(uint32(z 2^24)), or n when
// that differs from floor(z n) in exact arithmetic (z n is exact in double:
// a 24-bit mantissa times an integer below 2^17).
uint32_t exact_column(float z, uint32_t n) {
  const uint32_t c = fpo_sample_stratum_of(static_cast<uint32_t>(z * 16777216.0f), n);
  const double exact = std::floor(static_cast<double>(z) * n);
  return exact == static_cast<double>(c) ? c : n;
}

// The smallest float32 z with z n >= k (exactly).
float lower_bound(uint32_t k, uint32_t n) {
  float z = static_cast<float>(static_cast<double>(k) / n);
  while (static_cast<double>(z) * n < k) z = std::nextafter(z, 2.0f);
  while (z > 0.0f && static_cast<double>(std::nextafter(z, 0.0f)) * n >= k) z = std::nextafter(z, 0.0f);
  return z;
}

// floor(z n) in exact arithmetic, for z in [0,1): fma(z, n, -c) has the
// sign of z n - c.
uint32_t stratum_of(double z, uint32_t n) {
  double c = std::floor(z * n);
  if (std::fma(z, n, -c) < 0) c -= 1;
  if (std::fma(z, n, -(c + 1)) >= 0) c += 1;
  return static_cast<uint32_t>(std::min(std::max(c, 0.0), static_cast<double>(n - 1)));
}

}  // namespace

void append_points_in_strata(const double* points, uint32_t n, std::vector<float>& table) {
  for (size_t i = 0; i < 2 * size_t{n}; ++i) {
    const double z = points[i];
    const uint32_t c = stratum_of(z, n);
    // The smallest multiple of 2^-24 at or above c/n, and the largest float32 below (c+1)/n.
    const float lo = static_cast<float>((uint64_t{c} * 16777216u + n - 1) / n) * (1.0f / 16777216.0f);
    const float hi = std::nextafter(c + 1 < n ? lower_bound(c + 1, n) : 1.0f, 0.0f);
    const float f = static_cast<float>(z);
    table.push_back(f < lo ? lo : f > hi ? hi : f);
  }
}

bool sets_are_nrooks(const float* points, uint32_t n, uint32_t sets, std::string& why) {
  std::vector<uint32_t> seen(n);
  for (uint32_t s = 0; s < sets; ++s) {
    for (int axis = 0; axis < 2; ++axis) {
      std::fill(seen.begin(), seen.end(), 0u);
      for (uint32_t i = 0; i < n; ++i) {
        const float z = points[2 * (size_t{s} * n + i) + axis];
        const uint32_t c = exact_column(z, n);
        const char* what = axis == 0 ? "column" : "row";
        if (c == n) {
          why = "set " + std::to_string(s) + ": point " + std::to_string(i) + " lies on a " + what +
                " boundary in float32 (its stratum differs from the exact one)";
          return false;
        }
        if (seen[c]++ != 0) {
          why = "set " + std::to_string(s) + ": " + what + " " + std::to_string(c) + " of " + std::to_string(n) +
                " holds two points";
          return false;
        }
      }
    }
  }
  return true;
}

bool sets_are_nets(const float* points, uint32_t n, uint32_t sets, std::string& why) {
  uint32_t w = 0;
  while ((uint32_t{1} << w) < n) ++w;
  if ((uint32_t{1} << w) != n) {
    why = std::to_string(n) + " points: a base-2 net has a power of two";
    return false;
  }
  std::vector<uint8_t> seen(n);
  std::vector<uint32_t> col(n), row(n);
  for (uint32_t s = 0; s < sets; ++s) {
    for (uint32_t i = 0; i < n; ++i) {
      const float* p = points + 2 * (size_t{s} * n + i);
      col[i] = fpo_sample_stratum_of(static_cast<uint32_t>(p[0] * 16777216.0f), n);
      row[i] = fpo_sample_stratum_of(static_cast<uint32_t>(p[1] * 16777216.0f), n);
    }
    // Level a: boxes 2^-a wide and 2^-(w-a) high, numbered column-major.
    for (uint32_t a = 0; a <= w; ++a) {
      std::fill(seen.begin(), seen.end(), uint8_t{0});
      for (uint32_t i = 0; i < n; ++i) {
        const uint32_t box = ((col[i] >> (w - a)) << (w - a)) | (row[i] >> a);
        if (seen[box]++ != 0) {
          why = "set " + std::to_string(s) + ": not a (0," + std::to_string(w) + ",2)-net: a box 2^-" +
                std::to_string(a) + " wide and 2^-" + std::to_string(w - a) + " high holds two points";
          return false;
        }
      }
    }
  }
  return true;
}

void append_stratum_bounds(uint32_t n, std::vector<float>& table) {
  float lo = 0.0f;
  for (uint32_t k = 0; k < n; ++k) {
    const float next = k + 1 < n ? lower_bound(k + 1, n) : 1.0f;
    table.push_back(lo);
    table.push_back(std::nextafter(next, 0.0f));
    lo = next;
  }
}

}  // namespace fpo::internal
