// SPDX-License-Identifier: MIT
// fpotiles._core: the nanobind layer over the runtime's C API (fpo.h).
//
// Kept thin on purpose: argument checks and documentation live in the Python
// package (fpotiles/__init__.py); this file turns C results into Python
// objects. Arrays handed out are read-only views of a set's decoded points,
// kept alive by a capsule that holds one fpo_set reference, so no point is
// copied. A failed call raises fpotiles.Error (or its subclass for the code)
// with the library's code and detailed message.
#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/tuple.h>
#include <nanobind/stl/vector.h>

#include <cstdint>
#include <optional>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "core_internal.h"
#include "fpo/fpo.h"
#include "sample_bindings.h"

namespace nb = nanobind;

namespace {

using fpotiles::CallError;
using fpotiles::check;

using PointsView = nb::ndarray<nb::numpy, const double, nb::shape<-1, 2>, nb::c_contig>;
using IndexView = nb::ndarray<nb::numpy, const uint32_t, nb::shape<-1>, nb::c_contig>;

// A capsule owning one reference to `set`: the lifetime of every view.
nb::capsule set_owner(fpo_set* set) {
  return nb::capsule(fpo_set_retain(set), [](void* p) noexcept { fpo_set_release(static_cast<fpo_set*>(p)); });
}

PointsView points_view(fpo_set* set) {
  const size_t n = fpo_set_size(set);
  return PointsView(fpo_set_points(set), {n, 2}, set_owner(set));
}

// One looked-up set with its metadata; holds a reference.
class PointSet {
 public:
  explicit PointSet(fpo_set* set) noexcept : set_(set) {}
  PointSet(const PointSet&) = delete;
  PointSet& operator=(const PointSet&) = delete;
  ~PointSet() { fpo_set_release(set_); }

  PointsView points() const { return points_view(set_); }
  std::optional<IndexView> permutation() const {
    const uint32_t* p = fpo_set_permutation(set_);
    if (p == nullptr) return std::nullopt;
    return IndexView(p, {fpo_set_size(set_)}, set_owner(set_));
  }
  size_t size() const { return fpo_set_size(set_); }
  uint64_t seed() const { return fpo_set_seed(set_); }
  std::string method() const { return fpo_set_method(set_); }
  int64_t set_id() const { return fpo_set_id(set_); }
  uint32_t subsets() const { return fpo_set_subset_count(set_); }
  std::string partition_method() const { return fpo_set_partition_method(set_); }

 private:
  fpo_set* set_;
};

class Store : public fpotiles::StoreHandle {
 public:
  using StoreHandle::StoreHandle;

  fpo_set* lookup_raw(uint32_t n, uint32_t seed_index, uint32_t k, const std::optional<std::string>& method,
                      const std::optional<std::string>& partition_method, bool nearest_above) {
    fpo_query query;
    fpo_query_init(&query, n);
    query.seed_index = seed_index;
    query.k = k;
    query.method = method ? method->c_str() : nullptr;
    query.partition_method = partition_method ? partition_method->c_str() : nullptr;
    query.missing_n = nearest_above ? FPO_MISSING_N_NEAREST_ABOVE : FPO_MISSING_N_FAIL;
    fpo_set* set = nullptr;
    int rc;
    {
      nb::gil_scoped_release unlocked;
      rc = fpo_store_lookup(live(), &query, &set);
    }
    check(rc, fpo_store_errmsg(live()));
    return set;
  }

  PointsView find(uint32_t n, uint32_t seed_index, uint32_t k, const std::optional<std::string>& method,
                  const std::optional<std::string>& partition_method, bool nearest_above) {
    fpo_set* set = lookup_raw(n, seed_index, k, method, partition_method, nearest_above);
    PointsView view = points_view(set);  // the capsule took its own reference
    fpo_set_release(set);
    return view;
  }

  PointSet* lookup(uint32_t n, uint32_t seed_index, uint32_t k, const std::optional<std::string>& method,
                   const std::optional<std::string>& partition_method, bool nearest_above) {
    return new PointSet(lookup_raw(n, seed_index, k, method, partition_method, nearest_above));
  }

  uint32_t count(uint32_t n, const std::optional<std::string>& method) {
    uint32_t out = 0;
    const int rc = fpo_store_count(live(), method ? method->c_str() : nullptr, n, &out);
    check(rc, fpo_store_errmsg(live()));  // read after the call: its message
    return out;
  }

  std::tuple<uint32_t, uint32_t> nearest(uint32_t n, const std::optional<std::string>& method) {
    uint32_t below = 0, above = 0;
    const int rc = fpo_store_nearest(live(), method ? method->c_str() : nullptr, n, &below, &above);
    check(rc, fpo_store_errmsg(live()));
    return {below, above};
  }

  std::vector<std::tuple<std::string, uint32_t, uint32_t, uint32_t, std::string>> catalog() {
    fpo_catalog* catalog = nullptr;
    const int rc = fpo_store_catalog(live(), &catalog);
    check(rc, fpo_store_errmsg(live()));
    std::vector<std::tuple<std::string, uint32_t, uint32_t, uint32_t, std::string>> rows;
    for (size_t i = 0; i < fpo_catalog_size(catalog); ++i) {
      const fpo_catalog_entry* e = fpo_catalog_entry_at(catalog, i);
      rows.emplace_back(e->method, e->n, e->k, e->seeds, e->partition_methods);
    }
    fpo_catalog_destroy(catalog);
    return rows;
  }

  int schema_version() {
    int version = 0;
    const int rc = fpo_store_schema_version(live(), &version);
    check(rc, fpo_store_errmsg(live()));
    return version;
  }
};

using PointsIn = nb::ndarray<const double, nb::shape<-1, 2>, nb::c_contig, nb::device::cpu>;

std::tuple<double, double, double, double, double> measure(PointsIn points) {
  fpo_quality q{};
  int rc;
  {
    nb::gil_scoped_release unlocked;
    rc = fpo_measure(points.data(), points.shape(0), &q, nullptr);
  }
  check(rc, "measure: needs n >= 2 points with every coordinate in [0, 1) (NaN is not)");
  return {q.d_min, q.d_avg, q.d_max, q.delta_min, q.delta_avg};
}

}  // namespace

NB_MODULE(_core, m) {
  m.doc() = "fpo-tiles runtime bindings (internal; use the fpotiles package)";

  nb::register_exception_translator([](const std::exception_ptr& p, void*) {
    try {
      std::rethrow_exception(p);
    } catch (const CallError& e) {
      nb::object error = nb::module_::import_("fpotiles._errors").attr("error_for")(e.code, e.message);
      PyErr_SetObject(reinterpret_cast<PyObject*>(Py_TYPE(error.ptr())), error.ptr());
    }
  });

  m.attr("VERSION") = fpo_version();
  m.attr("STORE_SCHEMA_VERSION") = FPO_STORE_SCHEMA_VERSION;
  m.def("errstr", &fpo_errstr, nb::arg("code"));
  m.def(
      "d_max", [](size_t n) { return fpo_d_max(n); }, nb::arg("n"));
  m.def("measure", &measure, nb::arg("points"));
  bind_sample(m);
  bind_sampler_api(m);

  nb::class_<PointSet>(m, "PointSet")
      .def_prop_ro("points", &PointSet::points, nb::rv_policy::automatic)
      .def_prop_ro("permutation", &PointSet::permutation, nb::rv_policy::automatic)
      .def_prop_ro("seed", &PointSet::seed)
      .def_prop_ro("method", &PointSet::method)
      .def_prop_ro("set_id", &PointSet::set_id)
      .def_prop_ro("subsets", &PointSet::subsets)
      .def_prop_ro("partition_method", &PointSet::partition_method)
      .def("__len__", &PointSet::size);

  nb::class_<fpotiles::StoreHandle>(m, "StoreHandle");
  nb::class_<Store, fpotiles::StoreHandle>(m, "Store")
      .def(nb::init<const std::string&, bool, std::optional<size_t>>(), nb::arg("path"), nb::arg("immutable"),
           nb::arg("cache_bytes").none())
      .def("close", &Store::close)
      .def_prop_ro("closed", &Store::closed)
      .def("find", &Store::find, nb::arg("n"), nb::arg("seed_index"), nb::arg("k"), nb::arg("method").none(),
           nb::arg("partition_method").none(), nb::arg("nearest_above"))
      .def("lookup", &Store::lookup, nb::arg("n"), nb::arg("seed_index"), nb::arg("k"), nb::arg("method").none(),
           nb::arg("partition_method").none(), nb::arg("nearest_above"), nb::rv_policy::take_ownership)
      .def("count", &Store::count, nb::arg("n"), nb::arg("method").none())
      .def("nearest", &Store::nearest, nb::arg("n"), nb::arg("method").none())
      .def("catalog", &Store::catalog)
      .def("schema_version", &Store::schema_version);
}
