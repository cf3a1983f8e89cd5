// SPDX-License-Identifier: GPL-3.0-or-later
#include "optimizer/strip_pass.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <stdexcept>
#include <thread>

namespace fpo::gen {
namespace {

constexpr std::uint32_t kNoZone = 0xffffffffu;

}  // namespace

std::uint32_t strip_count(std::size_t n) {
  const auto s = static_cast<std::uint32_t>(std::sqrt(static_cast<double>(n)) / 16);
  return std::clamp<std::uint32_t>(s, 2, 32);
}

StripPass::StripPass(FlatOptimizer& flat, unsigned threads) : threads_(std::max(1u, threads)) {
  for (unsigned t = 0; t < threads_; ++t) scratch_.push_back({flat.make_zone_scratch()});
}

std::vector<std::uint32_t> StripPass::run(FlatOptimizer& flat, std::size_t& moved) {
  std::vector<std::uint32_t> all(flat.size());
  for (std::uint32_t i = 0; i < all.size(); ++i) all[i] = i;
  const std::vector<std::uint32_t> waiting = phase(flat, all, 0.0, moved);
  deferred_first_ = waiting.size();
  std::vector<std::uint32_t> left = phase(flat, waiting, 0.5, moved);
  deferred_second_ = left.size();
  for (ThreadScratch& z : scratch_) flat.add_zone_counts(z.scratch);
  return left;
}

std::vector<std::uint32_t> StripPass::phase(FlatOptimizer& flat, const std::vector<std::uint32_t>& candidates,
                                            double shift, std::size_t& moved) {
  const TorusTriangulation& tri = flat.triangulation();
  const std::uint32_t strips = strip_count(flat.size());
  // Labels for this phase: each point's strip, then each face's zone.
  const PointList& points = flat.points();
  strip_of_.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto s = static_cast<std::uint32_t>(std::floor(points[i].x * strips + shift));
    strip_of_[i] = s >= strips ? s - strips : s;  // x < 1, so s <= strips
  }
  zone_of_.assign(tri.face_capacity(), kNoZone);
  for (std::uint32_t f = 0; f < tri.face_capacity(); ++f) {
    if (!tri.face_alive(f)) continue;
    const std::uint32_t s = strip_of_[tri.vertex(f, 0)];
    if (strip_of_[tri.vertex(f, 1)] == s && strip_of_[tri.vertex(f, 2)] == s) zone_of_[f] = s;
  }
  members_.resize(strips);
  deferred_.resize(strips);
  for (std::uint32_t s = 0; s < strips; ++s) {
    members_[s].clear();
    deferred_[s].clear();
  }
  for (const std::uint32_t i : candidates) members_[strip_of_[i]].push_back(i);

  // The strips, taken in turn by the threads: which thread moves a strip
  // does not change its moves.
  std::atomic<std::uint32_t> next_strip{0};
  std::vector<std::size_t> moved_by(threads_, 0);
  std::vector<std::exception_ptr> failure(threads_);
  auto work = [&](unsigned t) {
    try {
      // Counts on the stack: threads writing neighbouring words would
      // share a cache line on every move.
      std::size_t moved_here = 0;
      for (std::uint32_t s = next_strip++; s < strips; s = next_strip++) {
        const TorusTriangulation::Zone zone{zone_of_.data(), s};
        const std::vector<std::uint32_t>& list = members_[s];
        for (std::size_t k = 0; k < list.size(); ++k) {
          if (k + 2 < list.size()) flat.prefetch(list[k + 2]);
          const FlatOptimizer::ZoneMove result = flat.move_point_in_zone(list[k], zone, scratch_[t].scratch);
          if (result == FlatOptimizer::ZoneMove::Moved) ++moved_here;
          if (result == FlatOptimizer::ZoneMove::Deferred) deferred_[s].push_back(list[k]);
        }
      }
      moved_by[t] = moved_here;
    } catch (...) {
      failure[t] = std::current_exception();
      next_strip = strips;  // the others stop after their strip
    }
  };
  std::vector<std::thread> helpers;
  for (unsigned t = 1; t < threads_; ++t) helpers.emplace_back(work, t);
  work(0);
  for (std::thread& h : helpers) h.join();
  for (const std::exception_ptr& e : failure)
    if (e) std::rethrow_exception(e);
  for (const std::size_t m : moved_by) moved += m;

  std::vector<std::uint32_t> left;
  for (const auto& d : deferred_) left.insert(left.end(), d.begin(), d.end());
  std::sort(left.begin(), left.end());
  return left;
}

}  // namespace fpo::gen
