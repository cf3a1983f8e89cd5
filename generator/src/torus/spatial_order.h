// SPDX-License-Identifier: GPL-3.0-or-later
// Visit orders for FPO passes.
#pragma once

#include <cstdint>
#include <vector>

#include "torus/point.h"

namespace fpo::gen {

// Position of p along a Hilbert curve over a 2^16 x 2^16 grid of [0,1)^2.
std::uint32_t hilbert_key(const Point2& p);

// A Morton (Z-order) key of two 16-bit cell coordinates (higher bits are
// ignored): inserting points in this order keeps each locate walk of a
// triangulation short.
inline std::uint32_t morton_code(std::uint32_t qx, std::uint32_t qy) {
  auto spread = [](std::uint32_t v) {
    v &= 0xffff;
    v = (v | (v << 8)) & 0x00ff00ff;
    v = (v | (v << 4)) & 0x0f0f0f0f;
    v = (v | (v << 2)) & 0x33333333;
    v = (v | (v << 1)) & 0x55555555;
    return v;
  };
  return spread(qx) | (spread(qy) << 1);
}

// The point indices sorted along the Hilbert curve (ties by index), so that
// consecutive moves touch neighbouring memory.
std::vector<std::uint32_t> hilbert_order(const PointList& points);

}  // namespace fpo::gen
