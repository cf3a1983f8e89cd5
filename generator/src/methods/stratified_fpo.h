// SPDX-License-Identifier: GPL-3.0-or-later
// Stratified farthest-point optimization (docs/stratified.md): blue-noise spacing under
// an exact stratification constraint.
//
// A stratified set is held as integer strata plus offsets: point i lies at
// ((a_i + u_i) / n, (b_i + v_i) / n) with a, b in [0, n) and u, v in [0, 1).
// n-rooks: a and b are permutations (one point per column and per row). A
// (0,m,2)-net in base 2 (n = 2^m): the map i -> (a_i >> (m-k), b_i >> k) is a
// bijection for every k = 0..m; it depends on a and b only, so the offsets
// are free inside each 1/n x 1/n cell.
//
// Both optimizers make moves that keep their constraint exactly and accept a
// move by local maximin, as an FPO move is accepted: with M the points a move
// displaces, it is taken when the smallest nearest-neighbour distance over M
// grows (or stays and their mean grows). Every pair that involves a moved
// point is then at least that far apart, so the global mindist never falls.
//   - n-rooks moves: swap the rows of two points (= swap their columns), with
//     partners among the points whose row or column is within a window of
//     the point's own; then the point's offset, among a 4 x 4 grid in its cell.
//   - net moves: swap the y strata of the two points that share an
//     elementary interval of area 2/n (exactly the swaps that keep a net);
//     flip one binary digit of x (or y) for all points under one node of the
//     digit tree (a node of a nested scramble, which keeps a net); offsets.
// The result is deterministic: the visit order is the index order and ties
// go to the first candidate.
#pragma once

#include <cstdint>
#include <string>

#include "torus/point.h"

namespace fpo::gen {

struct StratifiedOptions {
  std::uint32_t max_passes = 60;
  // Stop when a pass raises the mean mindist by less than this (relative) and
  // moves no global minimum.
  double converged_eps = 1e-3;
  // n-rooks: partners within window * sqrt(n) rows or columns.
  double window = 0.1;
  // Move points inside their cells too (a 4 x 4 grid of offsets).
  bool offsets = true;
};

// What the store records of a run (point_set.passes and stop_reason).
struct StratifiedReport {
  std::uint32_t passes = 0;
  std::string stop_reason;  // "converged", "fixed-point", "max-passes"
};

// The coordinate (a + o) / n of offset o in [0,1) in stratum a of n, inside
// [a/n, (a+1)/n) exactly both as a double and rounded to float32 (so a set
// stays stratified in a renderer's float32 too). Needs n <= 2^23.
double stratum_coordinate(std::uint32_t a, double o, std::uint32_t n);

// The rank clamp: each point is clamped into the 1/n column of its x rank and
// the 1/n row of its y rank (ties by index): the crudest n-rooks set near
// `points` (a baseline of the stratified comparison).
PointList rank_clamped(const PointList& points);

// Optimizes an n-rooks set near `start` (any points: they are rank-clamped
// first). The result is n-rooks exactly.
PointList optimize_nrooks(const PointList& start, const StratifiedOptions& options, StratifiedReport& report);

// Optimizes a (0,m,2)-net; `start` must be one (n = 2^m >= 2), else
// std::invalid_argument. The result is a net exactly.
PointList optimize_net(const PointList& start, const StratifiedOptions& options, StratifiedReport& report);

}  // namespace fpo::gen
