// SPDX-License-Identifier: MIT
// A corpus of damaged stores, generated at test time from one seed: a small
// sound store (the base), then per case one kind of damage, on the file's
// bytes (flips, truncations, zeroed and swapped pages, header fields) or
// through SQL (declared column types, BLOB lengths, NaN/inf coordinates,
// duplicate rows, broken sizes, seeds, names, partitions and orders, schema
// versions, dropped tables), sometimes several at once. The same (seed, index)
// gives the same bytes on every machine. Used by the runtime's corpus test,
// the CLI's and (through the fpo_damaged_corpus executable) Python's.
#pragma once

#include <cstdint>
#include <string>

namespace fpo_corpus {

// The sound store every case starts from, written at `path` (replaced).
// It holds fpo-global sets of n = 16, 64, 256 and 1024 (stored seeds 0..2),
// partitions of n = 64 (k = 2, 4) and n = 256 (k = 4), nested orders of
// n = 64, 256 and 1024, and sets of two other methods.
void write_base_store(const std::string& path);

// Case `index` of the corpus of `seed`: the base store at `base_path`, damaged,
// written at `path` (replaced). Returns a one-line description of the damage.
std::string write_case(const std::string& base_path, uint64_t seed, uint32_t index, const std::string& path);

// Writes `count` cases to dir/case-NNNN.fpo, each with its description in
// dir/case-NNNN.txt (one line), and the base store as dir/base.fpo.
void write_corpus(const std::string& dir, uint32_t count, uint64_t seed);

// "case-0042" for index 42.
std::string case_name(uint32_t index);

}  // namespace fpo_corpus
