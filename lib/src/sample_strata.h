// SPDX-License-Identifier: MIT
// Strata entries of sampler tables (fpo/sample.h, "2D with strata"): the
// n-rooks and net checks of the sets and the stratum bounds that follow them.
#ifndef FPO_SRC_SAMPLE_STRATA_H
#define FPO_SRC_SAMPLE_STRATA_H

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace fpo::internal {

// Whether `sets` sets of n points (x, y float pairs at `points`) are n-rooks
// as the stratum-keeping shift of fpo/sample.h sees them: for every point,
// the column col(uint32(x0 2^24)) equals floor(x0 n) in exact arithmetic,
// and the columns of a set are a permutation of [0, n); the same for rows.
// On failure `why` says which set and what broke.
bool sets_are_nrooks(const float* points, uint32_t n, uint32_t sets, std::string& why);

// Whether `sets` sets of n = 2^w points, each already n-rooks
// (sets_are_nrooks), are base-2 (0,w,2)-nets as the XOR shift of
// fpo/sample.h sees them: for every a = 0 .. w the map point ->
// (col(x0) >> (w - a), col(y0) >> a) is a bijection onto [0, 2^a) x
// [0, 2^(w-a)), col as sample.h computes it. On failure `why` says which set
// and which level broke.
bool sets_are_nets(const float* points, uint32_t n, uint32_t sets, std::string& why);

// Appends n points (x, y doubles) as float32, each coordinate rounded to
// the nearest float32 inside its own stratum [c/n, (c+1)/n), c = floor(z n)
// exactly, as the stratum-keeping shift sees it (on the 2^-24 grid at the
// stratum's low end): stored n-rooks sets put points within a double's
// rounding of a stratum's upper edge, which plain rounding to float32 would
// move into the next stratum.
void append_points_in_strata(const double* points, uint32_t n, std::vector<float>& table);

// Appends the 2 n bound words lo[k], hi[k] of sample.h for n strata.
void append_stratum_bounds(uint32_t n, std::vector<float>& table);

}  // namespace fpo::internal

#endif  // FPO_SRC_SAMPLE_STRATA_H
