// SPDX-License-Identifier: GPL-3.0-or-later
// fpo zoneplate: renders the zone plate with stored sets, writes the image and
// its error as EXR, and stores the MSE of each reconstruction.
#include "analysis/measures/zoneplate.h"

#include <cstdio>
#include <fstream>

#include "analysis/measures/exr_image.h"
#include "cmd/cli.h"
#include "store/analysis_records.h"
#include "util/output_file.h"

namespace fpo::gen {

namespace {

constexpr const char* kHelp =
    R"(usage: fpo zoneplate --store PATH --method M --spp S [--seeds LIST] [--size W] --out FILE.exr

Renders f(x,y) = (1 + cos(alpha r^2)) / 2 on a W x W image, r in pixels from
the centre, alpha = pi / W (0.5 cycles per pixel at the middle of each edge).
Every pixel takes all S points of one stored set of n = S points (chosen per
pixel by a hash of the pixel), under a per-pixel toroidal shift from the
same hash, so the estimate is unbiased. Each pixel is reconstructed with a
box filter and with a truncated Gaussian (sigma 0.5, radius 1.5 pixels), and
compared with its analytic reference (Gauss-Legendre quadrature of the
separable integrals). Writes:
  FILE.exr        channels box.Y, gaussian.Y, reference_box.Y, reference_gaussian.Y
  FILE-error.exr  channels box.Y, gaussian.Y: estimate minus reference
and stores both MSEs (table zoneplate_result).

options:
  --store PATH   an existing store (upgraded if older)
  --method M     stored method, e.g. fpo-global, random (fpo = fpo-global)
  --spp S        samples per pixel: the sets' n
  --n N          accepted for --spp; must equal S when both are given
  --seeds LIST   sets to draw from (default: every stored seed)
  --size W       image width and height in pixels (default 512)
  --out FILE     the EXR file to write
  --help         this text
)";

}  // namespace

int run_zoneplate(const std::vector<std::string>& args) {
  const Options options(
      args,
      {{"store", true}, {"method", true}, {"n", true}, {"spp", true}, {"seeds", true}, {"size", true}, {"out", true}});
  if (options.help()) {
    std::fputs(kHelp, stdout);
    return kExitOk;
  }
  const std::string path = options.required("store");
  const std::string method = stored_method_name(options.required("method"));
  const std::uint64_t spp = options.get_uint("spp", options.get_uint("n", 0));
  if (spp < 2 || spp > UINT32_MAX) throw UsageError("--spp must be at least 2");
  if (options.has("n") && options.get_uint("n", 0) != spp)
    throw UsageError("each pixel uses one whole set: --n must equal --spp");
  const std::uint64_t width = options.get_uint("size", 512);
  if (width < 1 || width > 16384) throw UsageError("--size must be between 1 and 16384");
  const std::string out = options.required("out");
  const std::vector<std::uint64_t> seeds = options.get_list("seeds");
  if (!std::ifstream(path)) throw StoreError("no store at '" + path + "'");

  // Read first, without writing: a refused request (no such set) leaves an
  // older store as it was; only a result to save upgrades it.
  const auto n = static_cast<std::uint32_t>(spp);
  const std::vector<PointList> sets = load_sets(Store::open(path, Store::Mode::Inspect), method, n, seeds, nullptr);
  const analysis::ZonePlate plate = analysis::ZonePlate::with_edge_frequency(static_cast<int>(width));
  const analysis::ZonePlateRender render = analysis::render_zoneplate(plate, sets);
  // Both images are written whole under temporary names first; only then
  // are they put in place, so a failed write leaves neither.
  const std::string errors = replace_extension(out, "-error.exr");
  OutputFile image(out, OutputFile::Use::ByName), error_image(errors, OutputFile::Use::ByName);
  write_exr_file(image, analysis::zoneplate_image(render));
  write_exr_file(error_image, analysis::zoneplate_error_image(render));
  error_image.commit();
  image.commit();

  std::vector<ZonePlateResult> results;
  for (const analysis::Reconstruction filter : {analysis::Reconstruction::Box, analysis::Reconstruction::Gaussian})
    results.push_back({method, n, n, analysis::reconstruction_name(filter), static_cast<int>(width), plate.alpha,
                       sets.size(), render.mse(filter)});
  Store store = Store::open(path, Store::Mode::CreateOrOpen);
  save_zoneplate_results(store, results);
  std::printf("%s spp=%u, %zu sets, %llux%llu: MSE box %.4e, gaussian %.4e\n", method.c_str(), n, sets.size(),
              static_cast<unsigned long long>(width), static_cast<unsigned long long>(width), render.box_mse,
              render.gaussian_mse);
  std::printf("wrote %s and %s\n", out.c_str(), errors.c_str());
  return finish_writing(store, "zoneplate", kExitOk);
}

}  // namespace fpo::gen
