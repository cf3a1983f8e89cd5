// SPDX-License-Identifier: GPL-3.0-or-later
// Strip passes: a local FPO pass on several threads whose result does not
// depend on the number of threads (VisitOrder::Strips, docs/internals/optimizer.md).
//
// The torus is cut into S vertical strips (strip_count(n)). A face belongs to
// a strip's zone when its three vertices lie in the strip; a point's move in
// a zone reads and writes only that zone's faces
// (FlatOptimizer::move_point_in_zone), so the strips' moves are independent:
// running them on any number of threads, in any order, gives the same bits.
//   Phase 1: strips [s/S, (s+1)/S); each strip's points in index order; a
//            point whose move would reach outside its zone waits.
//   Phase 2: the waiting points, in strips shifted by half a width.
//   Phase 3: the points still waiting, one by one in index order, by the
//            caller (FpoEngine::run_strip_pass, which may hand over to CGAL).
#pragma once

#include <cstdint>
#include <vector>

#include "optimizer/flat_optimizer.h"

namespace fpo::gen {

// S for n points: about sqrt(n) / 16 (a strip some 15 mean spacings wide),
// between 2 and 32. A function of n only, so the sets do not depend on threads.
std::uint32_t strip_count(std::size_t n);

class StripPass {
 public:
  // `threads` >= 1 run the strips; scratch comes from `flat`, which every
  // run() must be given.
  StripPass(FlatOptimizer& flat, unsigned threads);

  // Phases 1 and 2 on `flat` (Local scope). Adds the moves made to `moved`
  // and returns the points left for phase 3, ascending.
  std::vector<std::uint32_t> run(FlatOptimizer& flat, std::size_t& moved);

  // Points deferred by phase 1 and by phase 2 in the last run (for tests and
  // benchmarks).
  std::size_t deferred_after_first() const { return deferred_first_; }
  std::size_t deferred_after_second() const { return deferred_second_; }

 private:
  // Moves `candidates` (ascending) strip by strip with the strips shifted by
  // `shift` widths; returns the deferred ones, ascending.
  std::vector<std::uint32_t> phase(FlatOptimizer& flat, const std::vector<std::uint32_t>& candidates, double shift,
                                   std::size_t& moved);

  unsigned threads_;
  // One per thread, each on cache lines of its own (its counters and vector
  // ends change on every move).
  struct alignas(128) ThreadScratch {
    FlatOptimizer::ZoneScratch scratch;
  };
  std::vector<ThreadScratch> scratch_;
  std::vector<std::uint32_t> zone_of_;   // per face
  std::vector<std::uint32_t> strip_of_;  // per point
  std::vector<std::vector<std::uint32_t>> members_, deferred_;
  std::size_t deferred_first_ = 0, deferred_second_ = 0;
};

}  // namespace fpo::gen
