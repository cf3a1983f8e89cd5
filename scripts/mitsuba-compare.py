# SPDX-License-Identifier: MIT
"""Mitsuba 3's Cornell box with every built-in sampler and fpotiles' `fpo`:
MSE against a high-spp reference, as ratios to `independent`, split into the
pixels that see the light (and its edges) and the rest, plus render times;
and screen-space measures of the error image: its MSE after a periodic
Gaussian blur (sigma 1 and 2 pixels by default: the error a viewer sees from a
little farther, where blue-noise error cancels) and its radially averaged
power spectrum (CSV, and a PNG per sampler when matplotlib is installed).

Run through scripts/mitsuba-compare (venv and LLVM set up there). The
reference is the mean of `--ref-spp / 1024` independent renders of 1024 spp
each, cached in --cache; its own noise (the variance of that mean, estimated
from the spread of the parts) is subtracted from every MSE.
"""
from __future__ import annotations

import argparse
import hashlib
import json
import os
import pathlib
import sys
import time

import numpy as np

SAMPLERS = ["independent", "stratified", "multijitter", "ldsampler", "fpo"]


def parse_args() -> argparse.Namespace:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--store", default="fpo-tiles.sqlite", help="fpo-tiles store with sets of n = spp")
    p.add_argument("--size", type=int, default=128, help="image width and height (default 128)")
    p.add_argument("--spp", default="16,64", help="comma-separated spp (default 16,64)")
    p.add_argument("--seeds", type=int, default=16, help="render seeds per sampler and spp (default 16)")
    p.add_argument("--ref-spp", type=int, default=8192, help="reference spp, a multiple of 1024 (default 8192)")
    p.add_argument("--max-depth", type=int, default=6)
    p.add_argument("--variant", default="llvm_ad_rgb")
    p.add_argument("--samplers", default=",".join(SAMPLERS),
                   help="comma-separated; fpo:METHOD[:STRATA] is fpo with that set method and strata "
                        "(none, pixel or all), e.g. fpo:fpo-nrooks:pixel; fpo:METHOD:keys is fpo with the "
                        "store's screen-space keys of that method (fpo screen-keys), e.g. fpo:fpo-net:keys")
    p.add_argument("--fpo-k", type=int, default=1, help="fpo: subsets k (>= 2: partitioned sets)")
    p.add_argument("--fpo-method", default="", help="fpo: the sets' method (default: any FPO method)")
    p.add_argument("--seeds-above", default="", metavar="SPP:SEEDS",
                   help="SEEDS render seeds from SPP on (e.g. 300:8 where a render takes minutes)")
    p.add_argument("--frames", type=int, default=1, metavar="F",
                   help="average F renders per seed s: every sampler re-seeded per frame (render seeds "
                        "s F .. s F + F - 1, the fpo frame 0); for fpo with screen keys also NAME+frames, "
                        "frames 0 .. F-1 of the one seed s (the frame index moves only the keys' tiles)")
    p.add_argument("--blur", default="1,2", help="sigmas in pixels of the periodic Gaussian blurs (default 1,2)")
    p.add_argument("--spectra", default="", help="directory of the spectra's CSV and PNG files "
                   "(default: CACHE/spectra)")
    p.add_argument("--results", default="", help="per-render results cache, JSON (default: CACHE/renders.json); "
                   "renders already in it are not repeated (fpo's only while the store and the package are unchanged)")
    p.add_argument("--cache", default=os.path.join(os.environ.get("FPO_BUILD_DIR", "build"), "mitsuba-compare"))
    return p.parse_args()


def cornell(mi, sampler: dict, size: int, depth: int):
    scene = mi.cornell_box()
    scene["sensor"]["film"]["width"] = scene["sensor"]["film"]["height"] = size
    scene["sensor"]["film"]["rfilter"] = {"type": "box"}
    scene["integrator"] = {"type": "path", "max_depth": depth}
    scene["sensor"]["sampler"] = sampler
    return mi.load_dict(scene)


def reference(mi, args) -> tuple[np.ndarray, float]:
    """(mean image, mean over pixels of the variance of that mean)."""
    parts = max(1, args.ref_spp // 1024)
    key = f"{mi.variant()}-{args.size}-{args.max_depth}-{parts}x1024"
    cache = pathlib.Path(args.cache)
    cache.mkdir(parents=True, exist_ok=True)
    path = cache / f"reference-{hashlib.sha1(key.encode()).hexdigest()[:10]}.npy"
    if path.exists():
        stack = np.load(path)
        print(f"reference: {path} ({key}, cached)", file=sys.stderr)
    else:
        t0 = time.perf_counter()
        scene = cornell(mi, {"type": "independent", "sample_count": 1024}, args.size, args.max_depth)
        stack = np.stack([np.array(mi.render(scene, seed=1_000_000 + i)) for i in range(parts)])
        np.save(path, stack)
        print(f"reference: {key} in {time.perf_counter() - t0:.0f} s -> {path}", file=sys.stderr)
    mean = stack.mean(0)
    noise = float((stack.var(0, ddof=1) / len(stack)).mean()) if len(stack) > 1 else 0.0
    return mean, noise


def parse_spps(text: str) -> list[int]:
    return [int(s) for s in text.split(",")]


def seeds_for(args, spp: int) -> int:
    """--seeds, or --seeds-above's count from its threshold spp on."""
    if args.seeds_above:
        threshold, count = (int(v) for v in args.seeds_above.split(":"))
        if spp >= threshold:
            return count
    return args.seeds


FRAMES_SUFFIX = "+frames"


def sampler_props(args, name: str, spp: int) -> dict:
    kind, *fpo_opts = name.removesuffix(FRAMES_SUFFIX).split(":")
    props = {"type": kind, "sample_count": spp}
    if kind == "fpo":
        props.update(store=args.store, width=args.size)
        if args.fpo_k > 1:
            props["subset_count"] = args.fpo_k
        if args.fpo_method:
            props["method"] = args.fpo_method
        if len(fpo_opts) >= 1 and fpo_opts[0]:
            props["method"] = fpo_opts[0]
        if len(fpo_opts) >= 2 and fpo_opts[1] == "keys":
            props["screen"] = "keys"  # the key tile's move replaces the strata shift
        elif len(fpo_opts) >= 2:
            props["strata"] = fpo_opts[1]
    return props


def expand_samplers(args) -> list[str]:
    """--samplers, each screen-keys fpo followed by its NAME+frames row when --frames > 1."""
    names = []
    for name in args.samplers.split(","):
        names.append(name)
        if args.frames > 1 and sampler_props(args, name, 1).get("screen") == "keys":
            names.append(name + FRAMES_SUFFIX)
    return names


def file_digest(path) -> str:
    h = hashlib.sha1()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()[:12]


def fpo_fingerprint(args) -> str:
    """What decides the fpo plugin's samples: the store's bytes and the package's code (so a cached fpo
    render is reused only while neither changed)."""
    import fpotiles
    package = pathlib.Path(fpotiles.__file__).parent
    parts = [file_digest(args.store)] + [file_digest(f) for f in sorted(package.rglob("*"))
                                           if f.suffix in (".so", ".py", ".pyd")]
    return hashlib.sha1(" ".join(parts).encode()).hexdigest()[:12]


class RenderCache:
    """Per-render results in a JSON file, so a long comparison can be resumed and runs combined."""

    def __init__(self, path: pathlib.Path):
        self.path = path
        self.data = json.loads(path.read_text()) if path.exists() else {}

    def get(self, key: str):
        return self.data.get(key)

    def put(self, key: str, value: dict) -> None:
        self.data[key] = value
        tmp = self.path.with_suffix(".tmp")
        tmp.write_text(json.dumps(self.data, indent=0, sort_keys=True))
        os.replace(tmp, self.path)  # never a half-written cache


class Blurs:
    """Periodic Gaussian blurs of an error image (FFT: the image wraps around at its borders, as the
    screen-space key tiles do; a reflect-padded blur would weigh the border pixels twice) and the radial
    bins of its power spectrum."""

    def __init__(self, size: int, sigmas: list[float]):
        d = np.minimum(np.arange(size), size - np.arange(size))  # wrapped distance to pixel 0
        self.transfer, self.square_sums = {}, {}
        for sigma in sigmas:
            g = np.exp(-(d[:, None] ** 2 + d[None, :] ** 2) / (2.0 * sigma * sigma))
            g /= g.sum()
            self.transfer[sigma] = np.fft.fft2(g)
            self.square_sums[sigma] = float((g * g).sum())  # white noise's variance factor
        f = np.fft.fftfreq(size)
        self.radius = np.rint(np.hypot(f[:, None], f[None, :]) * size).astype(int)  # in 1/size cycles/pixel
        self.bins = size // 2 + 1  # up to the Nyquist frequency along an axis

    def measures(self, err: np.ndarray, ref_noise: float) -> dict:
        """Blurred MSEs and the radially averaged power spectrum |FFT|^2 / pixels, channels averaged,
        the reference's noise (white, ref_noise per pixel) subtracted from both."""
        spectrum = np.fft.fft2(err, axes=(0, 1))
        out = {}
        for sigma, transfer in self.transfer.items():
            blurred = np.fft.ifft2(spectrum * transfer[:, :, None], axes=(0, 1)).real
            out[blur_key(sigma)] = float((blurred ** 2).mean() - ref_noise * self.square_sums[sigma])
        power = (np.abs(spectrum) ** 2).mean(axis=2) / (err.shape[0] * err.shape[1])
        sums = np.bincount(self.radius.ravel(), weights=power.ravel())[:self.bins]
        counts = np.bincount(self.radius.ravel())[:self.bins]
        out["spectrum"] = [float(v) for v in sums / counts - ref_noise]
        return out


def blur_key(sigma: float) -> str:
    return f"blur{sigma:g}"


def render_image(mi, scene, seed: int, frames: int, by_frame: bool) -> np.ndarray:
    """The mean of `frames` renders: frames 0 .. frames-1 of render seed `seed` (by_frame: the fpo
    plugin's frame index), else render seeds seed * frames .. seed * frames + frames - 1 at frame 0."""
    if frames == 1:
        return np.array(mi.render(scene, seed=seed))
    sampler = scene.sensors()[0].sampler()
    total = 0.0
    for f in range(frames):
        if by_frame:
            sampler.set_frame(f)
        total = total + np.array(mi.render(scene, seed=seed if by_frame else seed * frames + f))
    if by_frame:
        sampler.set_frame(0)
    return total / frames


def render_errors(mi, scene, seed: int, ref, ref_noise: float, edge, blurs: Blurs, frames: int,
                  by_frame: bool) -> dict:
    t0 = time.perf_counter()
    img = render_image(mi, scene, seed, frames, by_frame)
    elapsed = time.perf_counter() - t0
    sq = ((img - ref) ** 2).mean(axis=2) - ref_noise
    return dict(mse=float(sq.mean()), edge=float(sq[edge].sum() / sq.size),  # the edge pixels' part of the MSE
                rest=float(sq[~edge].mean()), time=elapsed, mean=float(img.mean()),
                **blurs.measures(img - ref, ref_noise))


def render_key(args, props: dict, seed: int, salt: str, by_frame: bool) -> str:
    """A render's cache key. One frame: the key the script always had (so earlier results stay valid);
    accumulated frames add their count and kind. The blur and spectrum fields are checked in the row."""
    parts = [args.variant, str(args.size), str(args.max_depth), str(args.ref_spp),
             json.dumps(props, sort_keys=True), str(seed), salt]
    if args.frames > 1 or by_frame:
        parts.append(f"frames={args.frames}:{'frame-index' if by_frame else 'reseeded'}")
    return "|".join(parts)


def measure(mi, args, name: str, spp: int, ref, ref_noise, edge, cache: RenderCache, fingerprint: str,
            blurs: Blurs) -> dict:
    """Renders (or reads from the cache) every seed of one sampler at one spp; means and standard errors."""
    props = sampler_props(args, name, spp)
    by_frame = name.endswith(FRAMES_SUFFIX)
    scene = cornell(mi, props, args.size, args.max_depth)
    taken = int(scene.sensors()[0].sampler().sample_count()) * args.frames
    salt = fingerprint if props["type"] == "fpo" else ""
    needed = ["spectrum"] + [blur_key(s) for s in blurs.transfer]
    rows = []
    for seed in range(seeds_for(args, spp)):
        key = render_key(args, props, seed, salt, by_frame)
        row = cache.get(key)
        if row is None or any(k not in row for k in needed) or len(row["spectrum"]) != blurs.bins:
            row = render_errors(mi, scene, seed, ref, ref_noise, edge, blurs, args.frames, by_frame)
            cache.put(key, row)
        rows.append(row)
    col = {k: np.array([r[k] for r in rows]) for k in ["mse", "edge", "rest", "time", "mean"] + needed}
    sd = lambda v: float(np.std(v, ddof=1) / np.sqrt(len(v))) if len(v) > 1 else 0.0  # noqa: E731
    r = dict(mse=col["mse"].mean(), edge=col["edge"].mean(), rest=col["rest"].mean(),
             mse_se=sd(col["mse"]), edge_se=sd(col["edge"]), rest_se=sd(col["rest"]),
             time=float(np.median(col["time"][1:] if len(rows) > 1 else col["time"])), first=col["time"][0],
             mean=col["mean"].mean(), mean_se=sd(col["mean"]), seeds=len(rows), taken=taken,
             spectrum=col["spectrum"].mean(axis=0))
    for k in needed[1:]:
        r[k], r[k + "_se"] = col[k].mean(), sd(col[k])
    print(f"  {name:12s} spp {spp:4d} ({taken} taken, {len(rows)} seeds): MSE {r['mse']:.4e}", file=sys.stderr)
    return r


def light_edge_mask(ref):
    light = ref.max(axis=2) > 1.0  # the emitter is far brighter than any lit surface
    edge = light.copy()  # and every pixel next to it: the light's edges
    for dy in (-1, 0, 1):
        for dx in (-1, 0, 1):
            edge |= np.roll(np.roll(light, dy, 0), dx, 1)
    return edge


def ratio(r, b, key):
    q = r[key] / b[key]
    return q, q * np.sqrt((r[key + "_se"] / r[key]) ** 2 + (b[key + "_se"] / b[key]) ** 2)


def print_ratio_tables(results, spps, samplers) -> None:
    print("MSE ratio to independent (all pixels):")
    print("| spp | " + " | ".join(samplers) + " |")
    print("|---|" + "---|" * len(samplers))
    for spp in spps:
        base = results[(spp, "independent")]["mse"] if "independent" in samplers else 1.0
        print(f"| {spp} | " + " | ".join(f"{results[(spp, s)]['mse'] / base:.3f}" for s in samplers) + " |")
    print()
    print("MSE ratio to independent, pixels off the light and its edges / share of the MSE on the light edges:")
    print("| spp | " + " | ".join(samplers) + " |")
    print("|---|" + "---|" * len(samplers))
    for spp in spps:
        base = results[(spp, "independent")]["rest"] if "independent" in samplers else 1.0
        print(f"| {spp} | " + " | ".join(
            f"{results[(spp, s)]['rest'] / base:.3f} / {100 * results[(spp, s)]['edge'] / results[(spp, s)]['mse']:.0f} %"
            for s in samplers) + " |")
    print()


def difference_in_se(r, other) -> str:
    """(MSE - other's MSE) in standard errors of the difference; per sample taken where the counts differ
    (MSE times the count, as a variance per sample)."""
    a, sa = r["mse"] * r["taken"], r["mse_se"] * r["taken"]
    b, sb = other["mse"] * other["taken"], other["mse_se"] * other["taken"]
    return f"{(a - b) / np.hypot(sa, sb):+.1f}" if sa or sb else "–"


def print_se_table(results, spps, samplers) -> None:
    print("With standard errors (delta method over the seeds, both samplers' errors): MSE ratio all pixels | "
          "edge pixels' part of the MSE, ratio to independent's | off the edges; samples taken; the difference "
          "to multijitter and to ldsampler in standard errors (per sample taken; negative: lower MSE):")
    print("| spp | sampler | seeds | taken | all pixels | light-edge pixels' part | off the light and its edges "
          "| vs multijitter | vs ldsampler |")
    print("|---|---|---|---|---|---|---|---|---|")
    for spp in spps:
        base = results.get((spp, "independent"))
        if base is None:
            break
        for s in samplers:
            r = results[(spp, s)]
            cells = [f"{q:.3f} +- {e:.3f}" for q, e in (ratio(r, base, k) for k in ("mse", "edge", "rest"))]
            versus = [difference_in_se(r, results[(spp, o)]) if (spp, o) in results and o != s else "–"
                      for o in ("multijitter", "ldsampler")]
            print(f"| {spp} | {s} | {r['seeds']} | {r['taken']} | " + " | ".join(cells + versus) + " |")
    print()


def print_time_table(results, spps, samplers) -> None:
    print("Render time, median over seeds after the first (kernel compiled), seconds; image mean +- standard error:")
    print("| spp | " + " | ".join(samplers) + " |")
    print("|---|" + "---|" * len(samplers))
    for spp in spps:
        print(f"| {spp} | " + " | ".join(
            f"{results[(spp, s)]['time']:.3f} ({results[(spp, s)]['mean']:.5f} +- {results[(spp, s)]['mean_se']:.5f})"
            for s in samplers) + " |")


def print_blur_table(results, spps, samplers, sigmas) -> None:
    keys = ["mse"] + [blur_key(s) for s in sigmas]
    print("Screen-space error: MSE of the error image (render - reference) raw and after a periodic Gaussian "
          "blur of sigma " + ", ".join(f"{s:g}" for s in sigmas) + " px (reference noise subtracted), "
          "ratio to independent's +- standard error (the MSE in parentheses):")
    print("| spp | sampler | seeds | taken | " + " | ".join(["raw"] + [f"sigma {s:g}" for s in sigmas]) + " |")
    print("|---|---|---|---|" + "---|" * len(keys))
    for spp in spps:
        base = results.get((spp, "independent"))
        for s in samplers:
            r = results[(spp, s)]
            cells = [f"{q:.3f} +- {e:.3f} ({r[k]:.3e})" for k, (q, e) in
                     ((k, ratio(r, base, k)) for k in keys)] if base else [f"{r[k]:.3e}" for k in keys]
            print(f"| {spp} | {s} | {r['seeds']} | {r['taken']} | " + " | ".join(cells) + " |")
    print()


def write_spectra(results, spps, samplers, size: int, directory: pathlib.Path) -> None:
    """Per sampler a CSV (frequency in cycles per pixel, then the radially averaged power of the error
    image at each spp) and, with matplotlib, a PNG of the same on log axes."""
    directory.mkdir(parents=True, exist_ok=True)
    freq = np.arange(len(next(iter(results.values()))["spectrum"])) / size
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        plt = None
    written = []
    for s in samplers:
        stem = directory / ("spectrum-" + "".join(c if c.isalnum() or c in "-_" else "_" for c in s))
        cols = np.column_stack([freq] + [results[(spp, s)]["spectrum"] for spp in spps])
        tmp = stem.with_suffix(".csv.tmp")
        np.savetxt(tmp, cols, delimiter=",", fmt="%.6g", comments="",
                   header="frequency," + ",".join(f"spp{spp}" for spp in spps))
        os.replace(tmp, stem.with_suffix(".csv"))
        written.append(stem.with_suffix(".csv"))
        if plt is not None:
            fig, ax = plt.subplots(figsize=(5, 3.5), dpi=100)
            for spp in spps:
                ax.loglog(freq[1:], np.maximum(results[(spp, s)]["spectrum"][1:], 1e-12), label=f"{spp} spp")
            ax.set(xlabel="frequency (cycles per pixel)", ylabel="error power", title=s)
            ax.legend(fontsize=7)
            fig.tight_layout()
            fig.savefig(stem.with_suffix(".png"))
            plt.close(fig)
            written.append(stem.with_suffix(".png"))
    note = "" if plt is not None else " (matplotlib is not installed in the venv: CSV only, no PNG)"
    print(f"Radially averaged power spectra of the error image{note}: " + ", ".join(str(w) for w in written))
    print()


def main() -> int:
    args = parse_args()
    import mitsuba as mi
    mi.set_variant(args.variant)
    mi.set_log_level(mi.LogLevel.Error)
    import fpotiles
    import fpotiles.mitsuba
    fpotiles.mitsuba.register()

    spps = parse_spps(args.spp)
    samplers = expand_samplers(args)
    sigmas = [float(v) for v in args.blur.split(",") if v]
    ref, ref_noise = reference(mi, args)
    edge = light_edge_mask(ref)
    blurs = Blurs(args.size, sigmas)
    cache = RenderCache(pathlib.Path(args.results or os.path.join(args.cache, "renders.json")))
    fingerprint = fpo_fingerprint(args) if any(s.startswith("fpo") for s in samplers) else ""
    results = {(spp, name): measure(mi, args, name, spp, ref, ref_noise, edge, cache, fingerprint, blurs)
               for spp in spps for name in samplers}

    print(f"Cornell box {args.size}x{args.size}, path max_depth {args.max_depth}, box filter, {args.variant}; "
          f"seeds as in the table; reference {max(1, args.ref_spp // 1024) * 1024} spp independent "
          f"(its noise, {ref_noise:.2e} per pixel, subtracted); light and light-edge pixels: "
          f"{edge.mean() * 100:.2f} %")
    print()
    print_ratio_tables(results, spps, samplers)
    print_se_table(results, spps, samplers)
    print_time_table(results, spps, samplers)
    print()
    if args.frames > 1:
        print(f"Each image is the mean of {args.frames} renders: render seeds s*{args.frames} .. "
              f"s*{args.frames}+{args.frames - 1} for seed s (the fpo frame 0); NAME{FRAMES_SUFFIX}: frames "
              f"0 .. {args.frames - 1} of render seed s. Samples taken per pixel: all frames'.")
        print()
    print_blur_table(results, spps, samplers, sigmas)
    write_spectra(results, spps, samplers, args.size, pathlib.Path(args.spectra or os.path.join(args.cache,
                                                                                                  "spectra")))
    return 0


if __name__ == "__main__":
    sys.exit(main())
