// SPDX-License-Identifier: MIT
// fpotiles._core: the sampler of lib/include/fpo/sample.h over numpy arrays.
//
// The header is the specification: the per-sample calls use its functions,
// the array calls its formulas stage by stage (sample_block.h, tested bit for
// bit against the header and the library's fpo_sampler). Inputs come
// flattened by the Python layer (fpotiles/sampler.py), each of length N or 1
// (broadcast by a zero stride), so one loop serves every shape.
#include "fpo/sample.h"

#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>
#include <nanobind/stl/pair.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>

#include "sample_bindings.h"
#include "sample_block.h"

namespace nb = nanobind;

namespace {

using Table = nb::ndarray<const float, nb::ndim<1>, nb::c_contig, nb::device::cpu>;
using Indices = nb::ndarray<const uint32_t, nb::ndim<1>, nb::c_contig, nb::device::cpu>;

fpotiles::Lanes lanes(const Indices& a) { return {a.data(), a.shape(0) == 1 ? size_t{0} : size_t{1}}; }

size_t common_length(const Indices& px, const Indices& py, const Indices& index, const Indices& dim) {
  size_t n = 1;
  for (size_t len : {px.shape(0), py.shape(0), index.shape(0), dim.shape(0)}) {
    if (len == 0) return 0;
    if (len != 1) {
      if (n != 1 && n != len) throw nb::value_error("sample inputs of different lengths");
      n = len;
    }
  }
  return n;
}

fpo_sample_entry checked_entry(const Table& table, uint32_t entry) {
  if (table.shape(0) < FPO_SAMPLE_HEADER_WORDS || entry >= static_cast<uint32_t>(table.data()[2]))
    throw nb::index_error("no such table entry");
  return fpo_sample_entry_at(table.data(), entry);
}

// Index >= spp is not a sample of the pattern: reported, not computed.
[[noreturn]] void bad_index(uint32_t index, uint32_t spp) {
  throw nb::value_error(
      ("sample index " + std::to_string(index) + " is not below spp = " + std::to_string(spp)).c_str());
}

void sample_2d(Table table, uint32_t entry, Indices px, Indices py, Indices index, Indices dim, uint32_t seed,
               nb::ndarray<float, nb::ndim<2>, nb::c_contig, nb::device::cpu> out) {
  const fpo_sample_entry ent = checked_entry(table, entry);
  const size_t n = common_length(px, py, index, dim);
  if (out.shape(0) != n || out.shape(1) != 2) throw nb::value_error("output has the wrong shape");
  size_t done;
  {
    nb::gil_scoped_release unlocked;
    done = fpotiles::sample_lanes<2>(table.data(), ent, seed, n, lanes(px), lanes(py), lanes(index), lanes(dim),
                                     out.data());
  }
  if (done != n) bad_index(lanes(index)[done], ent.spp);
}

void sample_1d(Table table, uint32_t entry, Indices px, Indices py, Indices index, Indices dim, uint32_t seed,
               nb::ndarray<float, nb::ndim<1>, nb::c_contig, nb::device::cpu> out) {
  const fpo_sample_entry ent = checked_entry(table, entry);
  const size_t n = common_length(px, py, index, dim);
  if (out.shape(0) != n) throw nb::value_error("output has the wrong shape");
  size_t done;
  {
    nb::gil_scoped_release unlocked;
    done = fpotiles::sample_lanes<1>(table.data(), ent, seed, n, lanes(px), lanes(py), lanes(index), lanes(dim),
                                     out.data());
  }
  if (done != n) bad_index(lanes(index)[done], ent.spp);
}

// One sample, for scalar renderers (Mitsuba's scalar variants): no arrays.
std::pair<float, float> sample_2d_one(Table table, uint32_t entry, uint32_t px, uint32_t py, uint32_t index,
                                      uint32_t dim, uint32_t seed) {
  const fpo_sample_entry ent = checked_entry(table, entry);
  if (index >= ent.spp) bad_index(index, ent.spp);
  float xy[2];
  fpo_sample_2d_dim_keyed(table.data(), ent, fpo_sample_dim_key(fpo_sample_pixel_key(px, py, seed), dim), dim, index,
                          xy);
  return {xy[0], xy[1]};
}

float sample_1d_one(Table table, uint32_t entry, uint32_t px, uint32_t py, uint32_t index, uint32_t dim,
                    uint32_t seed) {
  const fpo_sample_entry ent = checked_entry(table, entry);
  if (index >= ent.spp) bad_index(index, ent.spp);
  return fpo_sample_1d_keyed(ent, fpo_sample_dim_key(fpo_sample_pixel_key(px, py, seed), dim), index);
}

}  // namespace

void bind_sample(nb::module_& m) {
  m.def(
      "sample_table_check", [](Table table) { return fpo_sample_table_check(table.data(), table.shape(0)); },
      nb::arg("table"));
  m.def(
      "sample_find", [](Table table, uint32_t spp) { return fpo_sample_find(table.data(), spp); }, nb::arg("table"),
      nb::arg("spp"));
  m.def("sample_2d", &sample_2d, nb::arg("table"), nb::arg("entry"), nb::arg("px"), nb::arg("py"), nb::arg("index"),
        nb::arg("dim"), nb::arg("seed"), nb::arg("out"));
  m.def("sample_2d_one", &sample_2d_one);
  m.def("sample_1d_one", &sample_1d_one);
  m.def("sample_1d", &sample_1d, nb::arg("table"), nb::arg("entry"), nb::arg("px"), nb::arg("py"), nb::arg("index"),
        nb::arg("dim"), nb::arg("seed"), nb::arg("out"));
}
