// SPDX-License-Identifier: MIT
// fpotiles._core: the sampler of lib/include/fpo/sample.h over numpy arrays.
//
// The header is the specification, and every formula used here is one of
// its functions: the one-sample calls are its fpo_sample_2d_dim_keyed /
// fpo_sample_1d_keyed, and the array calls run its per-stage functions
// (keys, permute's round and rotation, the dimension state, the wrap, the
// stratum-keeping shift) over blocks of lanes, one stage per loop, so that
// the compiler vectorizes every stage but the table gather. A lane whose
// index the first rounds do not place (a long cycle walk, or an index >=
// spp) takes the header's whole permute. Inputs come flattened by the
// Python layer (fpotiles/sampler.py), each of length N or 1 (broadcast by
// a zero stride), so one loop serves every shape.
#include "fpo/sample.h"

#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>
#include <nanobind/stl/pair.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>

#include "core_internal.h"
#include "sample_bindings.h"

namespace nb = nanobind;

namespace {

using fpotiles::invalid_argument;

#if defined(__GNUC__) && defined(__x86_64__) && !defined(__clang__)
#define FPOTILES_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define FPOTILES_CLONES
#endif

// Lane i of an input of length N or 1 (stride 0).
struct Lanes {
  const uint32_t* data;
  size_t stride;
  uint32_t operator[](size_t i) const { return data[i * stride]; }
};

constexpr size_t kBlock = 512;

// One block of lanes: the inputs made contiguous, then each stage's output.
struct Block {
  uint32_t px[kBlock], py[kBlock], index[kBlock], dim[kBlock];
  uint32_t key[kBlock];  // H = dim_key(pixel_key(px, py, seed), dim)
  uint32_t j[kBlock];    // permute(index, spp, H)
  size_t count;
};

void load(Block& b, size_t first, size_t count, Lanes px, Lanes py, Lanes index, Lanes dim) {
  b.count = count;
  for (size_t k = 0; k < count; ++k) {
    b.px[k] = px[first + k];
    b.py[k] = py[first + k];
    b.index[k] = index[first + k];
    b.dim[k] = dim[first + k];
  }
}

FPOTILES_CLONES void dim_keys(Block& b, uint32_t seed_key) {
  for (size_t k = 0; k < b.count; ++k)
    b.key[k] = fpo_sample_dim_key(fpo_sample_pixel_key_seeded(seed_key, b.px[k], b.py[k]), b.dim[k]);
}

// j for every lane: permute's first rounds and its rotation for all lanes at
// once; the header's whole permute for the lanes they leave unplaced.
FPOTILES_CLONES void permuted_indices(Block& b, fpo_sample_entry e) {
  const uint32_t l = e.spp, m = e.mask;
  uint32_t* j = b.j;
  for (size_t k = 0; k < b.count; ++k) j[k] = fpo_sample_permute_round(b.index[k], b.key[k], m);
  if (l != m + 1u)  // cycle walking: fewer than 2 rounds are expected
    for (int round = 0; round < 2; ++round)
      for (size_t k = 0; k < b.count; ++k) j[k] = j[k] >= l ? fpo_sample_permute_round(j[k], b.key[k], m) : j[k];
  uint8_t unplaced[kBlock];
  uint32_t any = 0;
  for (size_t k = 0; k < b.count; ++k) {
    unplaced[k] = static_cast<uint8_t>((j[k] >= l) | (b.index[k] >= l));
    any |= unplaced[k];
    const uint32_t i = j[k] + fpo_sample_permute_rotation(l, b.key[k]);
    j[k] = i >= l ? i - l : i;
  }
  if (any == 0) return;
  for (size_t k = 0; k < b.count; ++k)
    if (unplaced[k]) j[k] = fpo_sample_permute_masked(b.index[k], l, m, b.key[k]);
}

FPOTILES_CLONES void samples_1d(const Block& b, fpo_sample_entry e, float* out) {
  for (size_t k = 0; k < b.count; ++k) out[k] = fpo_sample_1d_of(e, b.j[k], fpo_sample_dim_state_of(e, b.key[k]).u);
}

FPOTILES_CLONES void samples_2d(const Block& b, const float* __restrict table, fpo_sample_entry e,
                                float* __restrict out) {
  uint32_t at[kBlock];
  float u[kBlock], v[kBlock];
  for (size_t k = 0; k < b.count; ++k) {
    const fpo_sample_dim_state d = fpo_sample_dim_state_of(e, b.key[k]);
    at[k] = d.points + 2u * b.j[k];
    u[k] = d.u;
    v[k] = d.v;
  }
  for (size_t k = 0; k < b.count; ++k) {
    out[2 * k] = fpo_sample_wrap(table[at[k]] + u[k]);
    out[2 * k + 1] = fpo_sample_wrap(table[at[k] + 1] + v[k]);
  }
  if ((e.flags & FPO_SAMPLE_FLAG_STRATA) == 0) return;
  for (size_t k = 0; k < b.count; ++k) {  // the stratum-keeping shift where the dimension asks for it
    if (!fpo_sample_uses_strata(e, b.dim[k])) continue;
    const fpo_sample_dim_state d = fpo_sample_dim_state_of(e, b.key[k]);
    out[2 * k] = fpo_sample_strata_shift_by(table + e.bounds, e, table[at[k]], d.ucol, d.ul);
    out[2 * k + 1] = fpo_sample_strata_shift_by(table + e.bounds, e, table[at[k] + 1], d.vcol, d.vl);
  }
}

// A screen entry (FPO_SAMPLE_FLAG_SCREEN): the header's one dispatch lane
// by lane (its key tile reads do not vectorize).
template <int dims>
void screen_lanes(const float* table, fpo_sample_entry e, uint32_t seed_key, uint32_t frame, size_t n, Lanes px,
                  Lanes py, Lanes index, Lanes dim, float* out) {
  for (size_t k = 0; k < n; ++k) {
    if constexpr (dims == 1)
      out[k] = fpo_sample_1d_seeded(table, e, seed_key, px[k], py[k], index[k], dim[k], frame);
    else
      fpo_sample_2d_seeded(table, e, seed_key, px[k], py[k], index[k], dim[k], frame, out + 2 * k);
  }
}

// dims == 2: out holds 2N floats (x, y per lane); dims == 1: N floats.
// Entries without FPO_SAMPLE_FLAG_SCREEN do not read the frame.
template <int dims>
void sample_lanes(const float* table, fpo_sample_entry e, uint32_t seed, uint32_t frame, size_t n, Lanes px, Lanes py,
                  Lanes index, Lanes dim, float* out) {
  Block block;
  const uint32_t seed_key = fpo_sample_seed_key(seed);
  if (e.flags & FPO_SAMPLE_FLAG_SCREEN)
    return screen_lanes<dims>(table, e, seed_key, frame, n, px, py, index, dim, out);
  for (size_t first = 0; first < n; first += kBlock) {
    load(block, first, n - first < kBlock ? n - first : kBlock, px, py, index, dim);
    dim_keys(block, seed_key);
    permuted_indices(block, e);
    if constexpr (dims == 1)
      samples_1d(block, e, out + first);
    else
      samples_2d(block, table, e, out + 2 * first);
  }
}

using Table = nb::ndarray<const float, nb::ndim<1>, nb::c_contig, nb::device::cpu>;
using Indices = nb::ndarray<const uint32_t, nb::ndim<1>, nb::c_contig, nb::device::cpu>;

Lanes lanes(const Indices& a) { return {a.data(), a.shape(0) == 1 ? size_t{0} : size_t{1}}; }

size_t common_length(const Indices& px, const Indices& py, const Indices& index, const Indices& dim) {
  size_t n = 1;
  for (size_t len : {px.shape(0), py.shape(0), index.shape(0), dim.shape(0)}) {
    if (len == 0) return 0;
    if (len != 1) {
      if (n != 1 && n != len) invalid_argument("sample inputs of different lengths");
      n = len;
    }
  }
  return n;
}

fpo_sample_entry checked_entry(const Table& table, uint32_t entry) {
  if (table.shape(0) < FPO_SAMPLE_HEADER_WORDS + FPO_SAMPLE_ENTRY_WORDS ||
      entry >= static_cast<uint32_t>(table.data()[2]))
    invalid_argument("no such table entry");
  return fpo_sample_entry_at(table.data(), entry);
}

template <int dims>
void sample_array(Table table, uint32_t entry, Indices px, Indices py, Indices index, Indices dim, uint32_t seed,
                  nb::ndarray<float, nb::c_contig, nb::device::cpu> out, uint32_t frame) {
  const fpo_sample_entry ent = checked_entry(table, entry);
  const size_t n = common_length(px, py, index, dim);
  if (out.size() != n * dims) invalid_argument("output has the wrong size");
  nb::gil_scoped_release unlocked;
  sample_lanes<dims>(table.data(), ent, seed, frame, n, lanes(px), lanes(py), lanes(index), lanes(dim), out.data());
}

// One sample, for scalar renderers (Mitsuba's scalar variants): no arrays.
std::pair<float, float> sample_2d_one(Table table, uint32_t entry, uint32_t px, uint32_t py, uint32_t index,
                                      uint32_t dim, uint32_t seed, uint32_t frame) {
  const fpo_sample_entry ent = checked_entry(table, entry);
  float xy[2];
  fpo_sample_2d_seeded(table.data(), ent, fpo_sample_seed_key(seed), px, py, index, dim, frame, xy);
  return {xy[0], xy[1]};
}

float sample_1d_one(Table table, uint32_t entry, uint32_t px, uint32_t py, uint32_t index, uint32_t dim, uint32_t seed,
                    uint32_t frame) {
  const fpo_sample_entry ent = checked_entry(table, entry);
  return fpo_sample_1d_seeded(table.data(), ent, fpo_sample_seed_key(seed), px, py, index, dim, frame);
}

}  // namespace

void bind_sample(nb::module_& m) {
  m.def(
      "sample_table_check", [](Table table) { return fpo_sample_table_check(table.data(), table.shape(0)); },
      nb::arg("table"));
  m.def(
      "sample_find", [](Table table, uint32_t spp) { return fpo_sample_find(table.data(), spp); }, nb::arg("table"),
      nb::arg("spp"));
  m.def("sample_2d", &sample_array<2>, nb::arg("table"), nb::arg("entry"), nb::arg("px"), nb::arg("py"),
        nb::arg("index"), nb::arg("dim"), nb::arg("seed"), nb::arg("out"), nb::arg("frame") = 0u);
  m.def("sample_1d", &sample_array<1>, nb::arg("table"), nb::arg("entry"), nb::arg("px"), nb::arg("py"),
        nb::arg("index"), nb::arg("dim"), nb::arg("seed"), nb::arg("out"), nb::arg("frame") = 0u);
  m.def("sample_2d_one", &sample_2d_one, nb::arg("table"), nb::arg("entry"), nb::arg("px"), nb::arg("py"),
        nb::arg("index"), nb::arg("dim"), nb::arg("seed"), nb::arg("frame") = 0u);
  m.def("sample_1d_one", &sample_1d_one, nb::arg("table"), nb::arg("entry"), nb::arg("px"), nb::arg("py"),
        nb::arg("index"), nb::arg("dim"), nb::arg("seed"), nb::arg("frame") = 0u);
}
