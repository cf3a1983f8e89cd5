// SPDX-License-Identifier: MIT
// Private helpers shared by the runtime library's translation units.
// Nothing here is part of the API; fpo.h is.
#ifndef FPO_SRC_INTERNAL_H
#define FPO_SRC_INTERNAL_H

#include <cmath>
#include <cstdint>
#include <cstring>
#include <exception>
#include <new>
#include <string>

#include "fpo/fpo.h"
#include "shared/torus_distance.h"

namespace fpo::internal {

// The thread-local message behind fpo_open_errmsg(). Never throws: when the
// message itself cannot be allocated it degrades to a fixed text.
void set_open_error(const std::string& message) noexcept;
void clear_open_error() noexcept;

// Maps an SQLite result code to the FPO_* code a caller can act on.
int from_sqlite(int sqlite_rc) noexcept;

// Runs `body` (returning an FPO_* code) so that no exception crosses the C
// boundary; `fail(code, message)` records what was caught.
template <class Body, class Fail>
int guarded(Body&& body, Fail&& fail) noexcept {
  try {
    return body();
  } catch (const std::bad_alloc&) {
    return fail(FPO_OUT_OF_MEMORY, "out of memory");
  } catch (const std::exception& e) {
    return fail(FPO_INTERNAL, e.what());
  } catch (...) {
    return fail(FPO_INTERNAL, "unknown internal error");
  }
}

// Bits of the largest float below 1. Non-negative floats order like their
// bit patterns, so an integer min clamps without a floating-point select
// (which GCC would not if-convert, blocking vectorization).
constexpr int32_t kBelowOneF32Bits = 0x3f7fffff;
constexpr double kBelowOne = 0x1.fffffffffffffp-1;  // 1 - 2^-53

// x in [0,1) to a float in [0,1): the conversion may round up to 1.0f.
inline float to_f32_below_one(double x) noexcept {
  float f = static_cast<float>(x);
  int32_t bits;
  std::memcpy(&bits, &f, sizeof bits);
  bits = bits < kBelowOneF32Bits ? bits : kBelowOneF32Bits;
  std::memcpy(&f, &bits, sizeof f);
  return f;
}

// u reduced into [0,1). u - floor(u) can round up to 1 (u = -1e-300);
// 0 is the same shift on the torus.
inline double reduce_unit(double u) noexcept {
  const double r = u - std::floor(u);
  return r < 1.0 ? r : 0.0;
}

// The toroidal squared distance of the measure (shared/torus_distance.h:
// the generator's too, so the statistics it stores are the library's bits).
using fpo::detail::torus_dist2;

}  // namespace fpo::internal

#endif  // FPO_SRC_INTERNAL_H
