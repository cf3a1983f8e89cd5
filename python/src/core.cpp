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
#include <exception>
#include <memory>
#include <new>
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
  uint64_t stored_seed() const { return fpo_set_stored_seed(set_); }
  nb::str method() const { return fpotiles::store_text(fpo_set_method(set_)); }
  int64_t set_id() const { return fpo_set_id(set_); }
  uint32_t subset_count() const { return fpo_set_subset_count(set_); }
  nb::str partition_method() const { return fpotiles::store_text(fpo_set_partition_method(set_)); }
  nb::str order_method() const { return fpotiles::store_text(fpo_set_order_method(set_)); }

 private:
  fpo_set* set_;
};

// What find() and lookup() ask for (fpo_query's fields).
struct LookupArgs {
  uint32_t n, seed_index, k;
  std::optional<std::string> method, partition_method, order_method;
  bool nearest_above, nested;
};

class Store : public fpotiles::StoreHandle {
 public:
  using StoreHandle::StoreHandle;

  fpo_set* lookup_raw(const LookupArgs& a) {
    fpo_query query;
    fpo_query_init(&query, a.n);
    query.seed_index = a.seed_index;
    query.subset_count = a.k;
    query.method = a.method ? a.method->c_str() : nullptr;
    query.partition_method = a.partition_method ? a.partition_method->c_str() : nullptr;
    query.missing_n = a.nearest_above ? FPO_MISSING_N_NEAREST_ABOVE : FPO_MISSING_N_FAIL;
    query.nested = a.nested ? 1 : 0;
    query.order_method = a.order_method ? a.order_method->c_str() : nullptr;
    fpo_set* set = nullptr;
    const Use store(*this);
    int rc;
    {
      nb::gil_scoped_release unlocked;
      rc = fpo_store_lookup(store.get(), &query, &set);
    }
    store.check(rc);
    return set;
  }

  PointsView find(const LookupArgs& a) {
    fpo_set* set = lookup_raw(a);
    PointsView view = points_view(set);  // the capsule took its own reference
    fpo_set_release(set);
    return view;
  }

  PointSet* lookup(const LookupArgs& a) { return new PointSet(lookup_raw(a)); }

  uint32_t count(uint32_t n, const std::optional<std::string>& method) {
    uint32_t out = 0;
    const Use store(*this);
    store.check(fpo_store_count(store.get(), method ? method->c_str() : nullptr, n, &out));
    return out;
  }

  std::tuple<uint32_t, uint32_t> nearest(uint32_t n, const std::optional<std::string>& method) {
    uint32_t below = 0, above = 0;
    const Use store(*this);
    store.check(fpo_store_nearest(store.get(), method ? method->c_str() : nullptr, n, &below, &above));
    return {below, above};
  }

  // (method, n, k, seeds, partition methods) per entry.
  nb::list catalog() {
    fpo_catalog* raw = nullptr;
    {
      const Use store(*this);
      store.check(fpo_store_catalog(store.get(), &raw));
    }
    const std::unique_ptr<fpo_catalog, void (*)(fpo_catalog*)> catalog(raw, fpo_catalog_destroy);
    nb::list rows;
    for (size_t i = 0; i < fpo_catalog_size(catalog.get()); ++i) {
      const fpo_catalog_entry* e = fpo_catalog_entry_at(catalog.get(), i);
      rows.append(nb::make_tuple(fpotiles::store_text(e->method), e->n, e->subset_count, e->seed_count,
                                 fpotiles::store_text(e->partition_methods)));
    }
    return rows;
  }

  int schema_version() {
    int version = 0;
    const Use store(*this);
    store.check(fpo_store_schema_version(store.get(), &version));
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

// The exception for a failed call: fpotiles.Error's subclass for the code.
// The message may carry bytes from a damaged store that are not UTF-8.
void raise_call_error(const CallError& e) {
  PyObject* text =
      PyUnicode_DecodeUTF8(e.message.data(), static_cast<Py_ssize_t>(e.message.size()), "backslashreplace");
  if (text == nullptr) return;  // MemoryError is set
  nb::object error = nb::module_::import_("fpotiles._errors").attr("error_for")(e.code, nb::steal(text));
  PyErr_SetObject(reinterpret_cast<PyObject*>(Py_TYPE(error.ptr())), error.ptr());
}

void translate_exception(const std::exception_ptr& p, void*) {
  try {
    std::rethrow_exception(p);
  } catch (const CallError& e) {
    raise_call_error(e);
  } catch (const std::bad_alloc&) {
    raise_call_error(CallError{FPO_OUT_OF_MEMORY, "out of memory"});
  }
}

LookupArgs lookup_args(uint32_t n, uint32_t seed_index, uint32_t k, std::optional<std::string> method,
                       std::optional<std::string> partition_method, bool nearest_above, bool nested,
                       std::optional<std::string> order_method) {
  return LookupArgs{
      n, seed_index, k, std::move(method), std::move(partition_method), std::move(order_method), nearest_above, nested};
}

// The path the C runtime's default-store rule gives, None when there is none.
std::optional<std::string> c_default_store_path() {
  const char* path = fpo_default_store_path();
  if (path != nullptr) return std::string(path);
  return std::nullopt;
}

// A renamed attribute's old name: its value, with a DeprecationWarning
// naming the new one (an error if warnings are errors).
template <typename T>
T renamed(const char* message, T value) {
  if (PyErr_WarnEx(PyExc_DeprecationWarning, message, 1) != 0) throw nb::python_error();
  return value;
}

void bind_store(nb::module_& m) {
  nb::class_<PointSet>(m, "PointSet")
      .def_prop_ro("points", &PointSet::points, nb::rv_policy::automatic)
      .def_prop_ro("permutation", &PointSet::permutation, nb::rv_policy::automatic)
      .def_prop_ro("stored_seed", &PointSet::stored_seed)
      .def_prop_ro("method", &PointSet::method)
      .def_prop_ro("set_id", &PointSet::set_id)
      .def_prop_ro("subset_count", &PointSet::subset_count)
      .def_prop_ro("seed",
                   [](const PointSet& p) {
                     return renamed("PointSet.seed is deprecated, use PointSet.stored_seed", p.stored_seed());
                   })
      .def_prop_ro("subsets",
                   [](const PointSet& p) {
                     return renamed("PointSet.subsets is deprecated, use PointSet.subset_count", p.subset_count());
                   })
      .def_prop_ro("partition_method", &PointSet::partition_method)
      .def_prop_ro("order_method", &PointSet::order_method)
      .def("__len__", &PointSet::size);

  const auto find = [](Store& s, uint32_t n, uint32_t seed_index, uint32_t k, std::optional<std::string> method,
                       std::optional<std::string> partition_method, bool nearest_above, bool nested,
                       std::optional<std::string> order_method) {
    return s.find(lookup_args(n, seed_index, k, method, partition_method, nearest_above, nested, order_method));
  };
  const auto lookup = [](Store& s, uint32_t n, uint32_t seed_index, uint32_t k, std::optional<std::string> method,
                         std::optional<std::string> partition_method, bool nearest_above, bool nested,
                         std::optional<std::string> order_method) {
    return s.lookup(lookup_args(n, seed_index, k, method, partition_method, nearest_above, nested, order_method));
  };
  nb::class_<fpotiles::StoreHandle>(m, "StoreHandle");
  nb::class_<Store, fpotiles::StoreHandle>(m, "Store")
      .def(nb::init<const std::string&, bool, std::optional<size_t>>(), nb::arg("path"), nb::arg("immutable"),
           nb::arg("cache_bytes").none())
      .def("close", &Store::close)
      .def_prop_ro("closed", &Store::closed)
      .def("find", find, nb::arg("n"), nb::arg("seed_index"), nb::arg("k"), nb::arg("method").none(),
           nb::arg("partition_method").none(), nb::arg("nearest_above"), nb::arg("nested"),
           nb::arg("order_method").none())
      .def("lookup", lookup, nb::arg("n"), nb::arg("seed_index"), nb::arg("k"), nb::arg("method").none(),
           nb::arg("partition_method").none(), nb::arg("nearest_above"), nb::arg("nested"),
           nb::arg("order_method").none(), nb::rv_policy::take_ownership)
      .def("count", &Store::count, nb::arg("n"), nb::arg("method").none())
      .def("nearest", &Store::nearest, nb::arg("n"), nb::arg("method").none())
      .def("catalog", &Store::catalog)
      .def("schema_version", &Store::schema_version);
}

}  // namespace

NB_MODULE(_core, m) {
  m.doc() = "fpo-tiles runtime bindings (internal; use the fpotiles package)";
  nb::register_exception_translator(&translate_exception);
  m.attr("VERSION") = fpo_version();
  m.attr("STORE_SCHEMA_VERSION") = FPO_STORE_SCHEMA_VERSION;
  m.def("errstr", &fpo_errstr, nb::arg("code"));
  m.def(
      "d_max", [](size_t n) { return fpo_d_max(n); }, nb::arg("n"));
  m.def("measure", &measure, nb::arg("points"));
  m.def("c_default_store_path", &c_default_store_path);
  bind_sample(m);
  bind_sampler_api(m);
  bind_store(m);
}
