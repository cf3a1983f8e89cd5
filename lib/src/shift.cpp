// SPDX-License-Identifier: MIT
// Toroidal (Cranley-Patterson) shifts.
//
// Inputs are trusted to lie in [0,1) (fpo.h); checking every coordinate
// would cost more than the shift. Under that precondition, with u' in [0,1),
// x + u' <= (1 - 2^-53) + (1 - 2^-53) rounds to at most 2 - 2^-52, so
// dropping its integer part (0 or 1) is exact and leaves a value < 1: the
// float64 result needs no clamp. Only the float32 conversion can round up
// to 1.0f, and that is clamped.
//
// The loops avoid floating-point selects: under GCC's default
// -ftrapping-math a conditional FP subtract or compare is not if-converted,
// which would block vectorization. Truncation through int32 and an integer
// min on the float's bits are unconditional and vectorize with plain SSE2.
#include <cmath>
#include <cstdint>

#include "internal.h"

namespace {

using fpo::internal::reduce_unit;
using fpo::internal::to_f32_below_one;

// x in [0,2) to [0,1).
inline double wrap(double x) { return x - static_cast<double>(static_cast<int32_t>(x)); }

bool valid_args(const double* in, size_t n, double u, double v, const void* out) {
  return std::isfinite(u) && std::isfinite(v) && (n == 0 || (in != nullptr && out != nullptr));
}

}  // namespace

extern "C" int fpo_shift(const double* in, size_t n, double u, double v, double* out) {
  if (!valid_args(in, n, u, v, out)) return FPO_INVALID_ARGUMENT;
  const double su = reduce_unit(u), sv = reduce_unit(v);
  for (size_t i = 0; i < n; ++i) {
    // Both reads precede both writes, so out == in is safe.
    const double x = wrap(in[2 * i] + su);
    const double y = wrap(in[2 * i + 1] + sv);
    out[2 * i] = x;
    out[2 * i + 1] = y;
  }
  return FPO_OK;
}

extern "C" int fpo_shift_f32(const double* in, size_t n, double u, double v, float* out) {
  if (!valid_args(in, n, u, v, out)) return FPO_INVALID_ARGUMENT;
  const double su = reduce_unit(u), sv = reduce_unit(v);
  for (size_t i = 0; i < n; ++i) {
    out[2 * i] = to_f32_below_one(wrap(in[2 * i] + su));
    out[2 * i + 1] = to_f32_below_one(wrap(in[2 * i + 1] + sv));
  }
  return FPO_OK;
}
