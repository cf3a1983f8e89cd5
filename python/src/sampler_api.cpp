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

using TableOut = nb::ndarray<nb::numpy, float, nb::ndim<1>, nb::c_contig>;

// The names Python and Mitsuba use for missing_spp, strata and screen, beside the C
// values. The defaults are never spelled here: fpo_sampler_options_init's.
struct Named {
  const char* name;
  int value;
};
constexpr Named kMissingSpp[] = {
    {"round-up", FPO_MISSING_SPP_ROUND_UP}, {"prefix", FPO_MISSING_SPP_PREFIX}, {"fail", FPO_MISSING_SPP_FAIL}};
constexpr Named kStrata[] = {{"none", FPO_STRATA_NONE}, {"pixel", FPO_STRATA_PIXEL}, {"all", FPO_STRATA_ALL}};
constexpr Named kScreen[] = {{"none", FPO_SCREEN_NONE}, {"keys", FPO_SCREEN_KEYS}};

template <size_t N>
int value_of(const Named (&names)[N], const char* what, const std::string& name) {
  std::string known;
  for (const Named& n : names) {
    if (name == n.name) return n.value;
    known += std::string(known.empty() ? "'" : ", '") + n.name + "'";
  }
  fpotiles::invalid_argument(std::string(what) + " must be one of " + known + ", not '" + name + "'");
}

template <size_t N>
std::string name_of(const Named (&names)[N], int value) {
  for (const Named& n : names)
    if (n.value == value) return n.name;
  return std::to_string(value);
}

// The sampler options Python gives; an absent one keeps the C default.
struct SamplerArgs {
  std::optional<uint32_t> k, seeds, seed;
  std::optional<std::string> method, missing_spp, strata, screen;
};

// options refers to args.method: keep args alive while options is used.
fpo_sampler_options make_options(uint32_t spp, const SamplerArgs& args) {
  fpo_sampler_options options;
  fpo_sampler_options_init(&options, spp);
  if (args.k) options.subset_count = *args.k;
  if (args.seeds) options.seed_count = *args.seeds;
  if (args.seed) options.seed = *args.seed;
  if (args.method) options.method = args.method->c_str();
  if (args.missing_spp) options.missing_spp = value_of(kMissingSpp, "missing", *args.missing_spp);
  if (args.strata) options.strata = value_of(kStrata, "strata", *args.strata);
  if (args.screen) options.screen = value_of(kScreen, "screen", *args.screen);
  return options;
}

// fpo_sampler_options_init's defaults, by the names above.
nb::dict sampler_defaults() {
  fpo_sampler_options options;
  fpo_sampler_options_init(&options, 1);
  nb::dict d;
  d["subset_count"] = options.subset_count;
  d["seed_count"] = options.seed_count;
  d["seed"] = options.seed;
  d["method"] = options.method ? nb::cast(std::string(options.method)) : nb::none();
  d["missing"] = name_of(kMissingSpp, options.missing_spp);
  d["strata"] = name_of(kStrata, options.strata);
  d["screen"] = name_of(kScreen, options.screen);
  nb::list missing, strata, screen;
  for (const Named& n : kMissingSpp) missing.append(n.name);
  for (const Named& n : kStrata) strata.append(n.name);
  for (const Named& n : kScreen) screen.append(n.name);
  d["missing_names"] = missing;
  d["strata_names"] = strata;
  d["screen_names"] = screen;
  return d;
}

class CSampler {
 public:
  CSampler(fpotiles::StoreHandle& handle, uint32_t spp, const SamplerArgs& args) {
    const fpo_sampler_options options = make_options(spp, args);
    const fpotiles::StoreHandle::Use store(handle);
    int rc;
    {
      nb::gil_scoped_release unlocked;
      rc = fpo_sampler_create(store.get(), &options, &sampler_);
    }
    store.check(rc);
  }
  CSampler(const CSampler&) = delete;
  CSampler& operator=(const CSampler&) = delete;
  ~CSampler() { fpo_sampler_destroy(sampler_); }

  std::pair<float, float> sample_2d(uint32_t px, uint32_t py, uint32_t index, uint32_t dim, uint32_t frame) const {
    float xy[2];
    fpotiles::check(fpo_sampler_sample_2d_frame(sampler_, px, py, index, dim, frame, xy), nullptr);
    return {xy[0], xy[1]};
  }
  float sample_1d(uint32_t px, uint32_t py, uint32_t index, uint32_t dim, uint32_t frame) const {
    float x;
    fpotiles::check(fpo_sampler_sample_1d_frame(sampler_, px, py, index, dim, frame, &x), nullptr);
    return x;
  }
  nb::dict info() const {
    fpo_sampler_info i{};
    fpotiles::check(fpo_sampler_get_info(sampler_, &i), nullptr);
    nb::dict d;
    d["spp"] = i.spp;
    d["n"] = i.n;
    d["subset_count"] = i.subset_count;
    d["sets"] = i.sets;
    d["seed"] = i.seed;
    d["flags"] = i.flags;
    d["requested_spp"] = i.requested_spp;
    d["screen_tile"] = i.screen_tile;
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

TableOut store_sample_table(fpotiles::StoreHandle& handle, const std::vector<uint32_t>& spp_list,
                            const SamplerArgs& args) {
  const fpo_sampler_options options = make_options(1, args);
  const fpotiles::StoreHandle::Use store(handle);
  size_t words = 0;
  int rc;
  {
    nb::gil_scoped_release unlocked;
    rc = fpo_store_sample_table(store.get(), &options, spp_list.data(), spp_list.size(), nullptr, 0, &words);
  }
  if (rc != FPO_BUFFER_TOO_SMALL) store.check(rc);
  auto* table = new std::vector<float>(words);
  nb::capsule owner(table, [](void* p) noexcept { delete static_cast<std::vector<float>*>(p); });
  {
    nb::gil_scoped_release unlocked;
    rc = fpo_store_sample_table(store.get(), &options, spp_list.data(), spp_list.size(), table->data(), words, &words);
  }
  store.check(rc);
  return TableOut(table->data(), {table->size()}, owner);
}

SamplerArgs sampler_args(std::optional<uint32_t> k, std::optional<uint32_t> seeds, std::optional<uint32_t> seed,
                         std::optional<std::string> method, std::optional<std::string> missing,
                         std::optional<std::string> strata, std::optional<std::string> screen) {
  return SamplerArgs{k, seeds, seed, std::move(method), std::move(missing), std::move(strata), std::move(screen)};
}

}  // namespace

void bind_sampler_api(nb::module_& m) {
  using U = std::optional<uint32_t>;
  using S = std::optional<std::string>;
  nb::class_<CSampler>(m, "CSampler")
      .def(
          "__init__",
          [](CSampler* self, fpotiles::StoreHandle& store, uint32_t spp, U k, U seeds, U seed, S method, S missing,
             S strata, S screen) {
            new (self) CSampler(store, spp, sampler_args(k, seeds, seed, method, missing, strata, screen));
          },
          nb::arg("store"), nb::arg("spp"), nb::arg("k").none() = nb::none(), nb::arg("seeds").none() = nb::none(),
          nb::arg("seed").none() = nb::none(), nb::arg("method").none() = nb::none(),
          nb::arg("missing").none() = nb::none(), nb::arg("strata").none() = nb::none(),
          nb::arg("screen").none() = nb::none())
      .def("sample_2d", &CSampler::sample_2d, nb::arg("px"), nb::arg("py"), nb::arg("index"), nb::arg("dim"),
           nb::arg("frame") = 0u)
      .def("sample_1d", &CSampler::sample_1d, nb::arg("px"), nb::arg("py"), nb::arg("index"), nb::arg("dim"),
           nb::arg("frame") = 0u)
      .def("info", &CSampler::info)
      .def("table", &CSampler::table);
  m.def(
      "store_sample_table",
      [](fpotiles::StoreHandle& store, const std::vector<uint32_t>& spp_list, U k, U seeds, S method, S missing,
         S strata, S screen) {
        return store_sample_table(store, spp_list, sampler_args(k, seeds, 0, method, missing, strata, screen));
      },
      nb::arg("store"), nb::arg("spp_list"), nb::arg("k").none() = nb::none(), nb::arg("seeds").none() = nb::none(),
      nb::arg("method").none() = nb::none(), nb::arg("missing").none() = nb::none(),
      nb::arg("strata").none() = nb::none(), nb::arg("screen").none() = nb::none());
  m.def("sampler_defaults", &sampler_defaults);
}
