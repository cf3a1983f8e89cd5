// SPDX-License-Identifier: GPL-3.0-or-later
// Farthest-point optimization on the flat torus triangulation
// (torus_triangulation.h): the same moves as FarthestPointOptimizer (CGAL),
// the same move rule and circle queue, without CGAL's per-element overhead.
// Valid while the triangulation stays in the 1-sheeted covering; a move that
// would leave it throws LeavesOneSheet before changing any point, so a caller
// can replay it on the CGAL triangulation (fpo_engine.h does).
#pragma once

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "optimizer/farthest_point_optimizer.h"
#include "optimizer/torus_triangulation.h"
#include "torus/point.h"

namespace fpo::gen {

class FlatOptimizer {
 public:
  struct LeavesOneSheet : std::runtime_error {
    LeavesOneSheet() : std::runtime_error("the move would leave the 1-sheeted covering") {}
  };

  // `faces` triangulate `points` (FarthestPointOptimizer::export_faces).
  FlatOptimizer(const PointList& points, const std::vector<TorusFace>& faces, SearchScope scope);

  SearchScope scope() const { return scope_; }
  void set_scope(SearchScope scope);

  // Moves one point. After LeavesOneSheet the points are as before the move
  // and this optimizer must not be used again (its triangulation lost the
  // point's star).
  MoveReport move_point(std::uint32_t index);

  std::size_t size() const { return triangulation_.number_of_vertices(); }
  const PointList& points() const { return triangulation_.points(); }
  const OptimizerCounters& counters() const { return counters_; }
  EdgeMindists edge_mindists() const;
  const TorusTriangulation& triangulation() const { return triangulation_; }

  // The triangulation's check(), the points in [0,1), and (Global) the queue
  // top against the largest circle by brute force. "" when all hold.
  std::string check_invariants() const;

 private:
  struct Candidate {
    double radius2;
    std::uint64_t stamp;
    std::uint32_t face;
  };
  bool is_live(const Candidate& c) const { return triangulation_.face_alive(c.face) && stamps_[c.face] == c.stamp; }
  void stamp_and_push(std::uint32_t f);
  void rebuild_queue();
  const Candidate& largest_queued_circle();

  TorusTriangulation triangulation_;
  SearchScope scope_;
  std::vector<Candidate> heap_;
  std::vector<std::uint64_t> stamps_;  // per face
  std::uint64_t next_stamp_ = 1;
  OptimizerCounters counters_;
  bool broken_ = false;
  std::vector<std::uint32_t> hole_, star_;
};

}  // namespace fpo::gen
