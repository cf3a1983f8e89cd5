# SPDX-License-Identifier: MIT
"""Mitsuba 3's Cornell box with every built-in sampler and fpotiles' `fpo`:
MSE against a high-spp reference, as ratios to `independent`, split into the
pixels that see the light (and its edges) and the rest, plus render times.

Run through scripts/mitsuba-compare (venv and LLVM set up there). The
reference is the mean of `--ref-spp / 1024` independent renders of 1024 spp
each, cached in --cache; its own noise (the variance of that mean, estimated
from the spread of the parts) is subtracted from every MSE.
"""
from __future__ import annotations

import argparse
import hashlib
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
                        "(none, pixel or all), e.g. fpo:fpo-nrooks:pixel")
    p.add_argument("--fpo-k", type=int, default=1, help="fpo: subsets k (>= 2: partitioned sets)")
    p.add_argument("--fpo-method", default="", help="fpo: the sets' method (default: any FPO method)")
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


def main() -> int:
    args = parse_args()
    import mitsuba as mi
    mi.set_variant(args.variant)
    mi.set_log_level(mi.LogLevel.Error)
    import fpotiles
    import fpotiles.mitsuba
    fpotiles.mitsuba.register()

    spps = [int(s) for s in args.spp.split(",")]
    samplers = args.samplers.split(",")
    ref, ref_noise = reference(mi, args)
    luma = ref.max(axis=2)
    light = luma > 1.0  # the emitter is far brighter than any lit surface
    edge = light.copy()  # and every pixel next to it: the light's edges
    for dy in (-1, 0, 1):
        for dx in (-1, 0, 1):
            edge |= np.roll(np.roll(light, dy, 0), dx, 1)
    share = edge.mean()

    results = {}
    for spp in spps:
        for name in samplers:
            kind, *fpo_opts = name.split(":")
            props = {"type": kind, "sample_count": spp}
            if kind == "fpo":
                props.update(store=args.store, width=args.size)
                if args.fpo_k > 1:
                    props["k"] = args.fpo_k
                if args.fpo_method:
                    props["method"] = args.fpo_method
                if len(fpo_opts) >= 1 and fpo_opts[0]:
                    props["method"] = fpo_opts[0]
                if len(fpo_opts) >= 2:
                    props["strata"] = fpo_opts[1]
            scene = cornell(mi, props, args.size, args.max_depth)
            err_all, err_edge, err_rest, times, means = [], [], [], [], []
            for seed in range(args.seeds):
                t0 = time.perf_counter()
                img = np.array(mi.render(scene, seed=seed))
                times.append(time.perf_counter() - t0)
                sq = ((img - ref) ** 2).mean(axis=2) - ref_noise
                err_all.append(sq.mean())
                err_edge.append(sq[edge].sum() / sq.size)  # the edge pixels' part of the image MSE
                err_rest.append(sq[~edge].mean())
                means.append(img.mean())
            sd = lambda v: np.std(v, ddof=1) / np.sqrt(len(v)) if len(v) > 1 else 0.0  # noqa: E731
            results[(spp, name)] = dict(mse=np.mean(err_all), edge=np.mean(err_edge), rest=np.mean(err_rest),
                                        mse_se=sd(err_all), edge_se=sd(err_edge), rest_se=sd(err_rest),
                                        time=float(np.median(times[1:] if len(times) > 1 else times)),
                                        first=times[0], mean=np.mean(means),
                                        mean_se=np.std(means, ddof=1) / np.sqrt(len(means)) if len(means) > 1 else 0)
            r = results[(spp, name)]
            print(f"  {name:12s} spp {spp:3d}: MSE {r['mse']:.4e}  render {r['time']:.3f} s "
                  f"(first {r['first']:.2f} s)", file=sys.stderr)

    print(f"Cornell box {args.size}x{args.size}, path max_depth {args.max_depth}, box filter, {args.variant}; "
          f"{args.seeds} seeds; reference {max(1, args.ref_spp // 1024) * 1024} spp independent "
          f"(its noise, {ref_noise:.2e} per pixel, subtracted); light and light-edge pixels: "
          f"{share * 100:.2f} %")
    print()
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
    print("With standard errors (delta method over the seeds, both samplers' errors): MSE ratio all pixels | "
          "edge pixels' part of the MSE, ratio to independent's | off the edges:")

    def ratio(r, b, key):
        q = r[key] / b[key]
        return q, q * np.sqrt((r[key + "_se"] / r[key]) ** 2 + (b[key + "_se"] / b[key]) ** 2)

    print("| spp | sampler | all pixels | light-edge pixels' part | off the light and its edges |")
    print("|---|---|---|---|---|")
    for spp in spps:
        base = results.get((spp, "independent"))
        if base is None:
            break
        for s in samplers:
            r = results[(spp, s)]
            cells = [f"{q:.3f} +- {e:.3f}" for q, e in (ratio(r, base, k) for k in ("mse", "edge", "rest"))]
            print(f"| {spp} | {s} | " + " | ".join(cells) + " |")
    print()
    print("Render time, median over seeds after the first (kernel compiled), seconds; image mean +- standard error:")
    print("| spp | " + " | ".join(samplers) + " |")
    print("|---|" + "---|" * len(samplers))
    for spp in spps:
        print(f"| {spp} | " + " | ".join(
            f"{results[(spp, s)]['time']:.3f} ({results[(spp, s)]['mean']:.5f} +- {results[(spp, s)]['mean_se']:.5f})"
            for s in samplers) + " |")
    if "ldsampler" in samplers:
        for s in samplers:
            if s.split(":")[0] == "fpo":
                for spp in spps:
                    print(f"{s} / ldsampler render time at {spp} spp: "
                          f"{results[(spp, s)]['time'] / results[(spp, 'ldsampler')]['time']:.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
