// SPDX-License-Identifier: MIT
// The screen entries of sampler tables (fpo/sample.h, "Screen-space keys"):
// a store's key tile and its candidate sets.
#ifndef FPO_SRC_SAMPLE_TABLE_SCREEN_H
#define FPO_SRC_SAMPLE_TABLE_SCREEN_H

#include <cstdint>
#include <vector>

#include "fpo/fpo.h"

namespace fpo::internal {

// Where a screen entry's words went.
struct ScreenPlaced {
  uint32_t offset = 0;  // O: the first set's first word
  uint32_t sets = 0;    // S
  uint32_t tile = 0;    // T
  uint32_t flags = 0;   // FPO_SAMPLE_FLAG_SCREEN, with _SCREEN_XOR for an xor tile
};

// Appends the candidate sets and the key tile of the first stored tile of
// (method, n) to `table` (n = 1: the point (0, 0)). FPO_NOT_FOUND naming the
// fpo screen-keys command when there is none (or the store predates
// version 5), FPO_CORRUPT for a tile that breaks the format; the message is
// on the store.
int place_screen_sets(fpo_store* store, const char* method, uint32_t n, std::vector<float>& table, ScreenPlaced& out);

}  // namespace fpo::internal

#endif  // FPO_SRC_SAMPLE_TABLE_SCREEN_H
