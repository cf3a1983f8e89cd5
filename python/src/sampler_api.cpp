// SPDX-License-Identifier: MIT
// fpotiles._core: the library's own sampler (fpo_sampler, fpo.h) and its
// tables. fpotiles.Sampler computes samples from such a table; CSampler is
// the library's per-sample call, kept for tests and for one-off samples.
#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/pair.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <cstdint>
#include <optional>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "core_internal.h"

namespace nb = nanobind;

namespace {

using TableView = nb::ndarray<nb::numpy, const float, nb::ndim<1>, nb::c_contig>;
using TableOut = nb::ndarray<nb::numpy, float, nb::ndim<1>, nb::c_contig>;

fpo_sampler_options make_options(uint32_t spp, uint32_t k, uint32_t seeds, uint32_t seed,
                                 const std::optional<std::string>& method, bool fail_on_missing, int strata) {
  fpo_sampler_options options;
  fpo_sampler_options_init(&options, spp);
  options.k = k;
  options.seeds = seeds;
  options.seed = seed;
  options.method = method ? method->c_str() : nullptr;
  options.missing_spp = fail_on_missing ? FPO_MISSING_SPP_FAIL : FPO_MISSING_SPP_PREFIX;
  options.strata = strata;
  return options;
}

class CSampler {
 public:
  CSampler(fpotiles::StoreHandle& store, uint32_t spp, uint32_t k, uint32_t seeds, uint32_t seed,
           const std::optional<std::string>& method, bool fail_on_missing, int strata) {
    const fpo_sampler_options options = make_options(spp, k, seeds, seed, method, fail_on_missing, strata);
    int rc;
    {
      nb::gil_scoped_release unlocked;
      rc = fpo_sampler_create(store.live(), &options, &sampler_);
    }
    fpotiles::check(rc, fpo_store_errmsg(store.live()));
  }
  CSampler(const CSampler&) = delete;
  CSampler& operator=(const CSampler&) = delete;
  ~CSampler() { fpo_sampler_destroy(sampler_); }

  std::pair<float, float> sample_2d(uint32_t px, uint32_t py, uint32_t index, uint32_t dim) const {
    float xy[2];
    fpotiles::check(fpo_sampler_sample_2d(sampler_, px, py, index, dim, xy), nullptr);
    return {xy[0], xy[1]};
  }
  float sample_1d(uint32_t px, uint32_t py, uint32_t index, uint32_t dim) const {
    float x;
    fpotiles::check(fpo_sampler_sample_1d(sampler_, px, py, index, dim, &x), nullptr);
    return x;
  }
  nb::dict info() const {
    fpo_sampler_info i{};
    fpotiles::check(fpo_sampler_get_info(sampler_, &i), nullptr);
    nb::dict d;
    d["spp"] = i.spp;
    d["n"] = i.n;
    d["k"] = i.k;
    d["sets"] = i.sets;
    d["seed"] = i.seed;
    d["flags"] = i.flags;
    return d;
  }
  // A copy: the table outlives the sampler in Python.
  TableOut table() const {
    const float* t = nullptr;
    size_t words = 0;
    fpotiles::check(fpo_sampler_table(sampler_, &t, &words), nullptr);
    auto* copy = new std::vector<float>(t, t + words);
    nb::capsule owner(copy, [](void* p) noexcept { delete static_cast<std::vector<float>*>(p); });
    return TableOut(copy->data(), {words}, owner);
  }

 private:
  fpo_sampler* sampler_ = nullptr;
};

TableOut store_sample_table(fpotiles::StoreHandle& store, const std::vector<uint32_t>& spp_list, uint32_t k,
                            uint32_t seeds, const std::optional<std::string>& method, bool fail_on_missing,
                            int strata) {
  const fpo_sampler_options options = make_options(1, k, seeds, 0, method, fail_on_missing, strata);
  size_t words = 0;
  int rc;
  {
    nb::gil_scoped_release unlocked;
    rc = fpo_store_sample_table(store.live(), &options, spp_list.data(), spp_list.size(), nullptr, 0, &words);
  }
  if (rc != FPO_BUFFER_TOO_SMALL) fpotiles::check(rc, fpo_store_errmsg(store.live()));
  auto* table = new std::vector<float>(words);
  nb::capsule owner(table, [](void* p) noexcept { delete static_cast<std::vector<float>*>(p); });
  {
    nb::gil_scoped_release unlocked;
    rc = fpo_store_sample_table(store.live(), &options, spp_list.data(), spp_list.size(), table->data(), words, &words);
  }
  fpotiles::check(rc, fpo_store_errmsg(store.live()));
  return TableOut(table->data(), {table->size()}, owner);
}

}  // namespace

void bind_sampler_api(nb::module_& m) {
  nb::class_<CSampler>(m, "CSampler")
      .def(nb::init<fpotiles::StoreHandle&, uint32_t, uint32_t, uint32_t, uint32_t, const std::optional<std::string>&,
                    bool, int>(),
           nb::arg("store"), nb::arg("spp"), nb::arg("k"), nb::arg("seeds"), nb::arg("seed"), nb::arg("method").none(),
           nb::arg("fail_on_missing"), nb::arg("strata") = 0)
      .def("sample_2d", &CSampler::sample_2d)
      .def("sample_1d", &CSampler::sample_1d)
      .def("info", &CSampler::info)
      .def("table", &CSampler::table);
  m.def("store_sample_table", &store_sample_table, nb::arg("store"), nb::arg("spp_list"), nb::arg("k"),
        nb::arg("seeds"), nb::arg("method").none(), nb::arg("fail_on_missing"), nb::arg("strata") = 0);
}
