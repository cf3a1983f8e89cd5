#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Prototype of the screen-space option: is the error of a tile of pixels whose
samples are the blocks of one hierarchically partitioned FPO set blue noise
across the screen, and how does it compare with independent pixels and a
ZSobol-style sampler?

Samplers, each giving every pixel `spp` points of [0,1)^2 for one 2D dimension:
  current      each pixel: an independently chosen stored set of spp points
               (spp = 1: one uniform point), one toroidal shift per pixel
  tile         per T x T tile: one stored set of T^2 * spp points with its
               hierarchical order (fpo hierarchy), one toroidal shift; the pixel
               of Morton index m takes block scramble(m), where scramble permutes
               the 4 children of every quadtree node by a key of the tile
  zsobol       Morton pixel index with base-4 digit permutations (keyed by the
               higher digits), consecutive blocks of one Owen-scrambled Sobol
               sequence (Ahmed & Wonka 2020)
  owen-sobol   independent Owen-scrambled Sobol points per pixel
  keys         per T x T tile: per-pixel keys (stored set, toroidal offset)
               optimised offline (screen_keys_main.cpp) so that the blurred
               error of random half-planes is least; plus one uniform shift
               per (dimension, seed, frame) for the whole image (unbiased)
  keys-tile    the same keys, the uniform shift drawn per tile instead

Usage: screen_space.py --store S [--width 128] [--tile 8] [--seeds 8] [--out DIR]
The store needs fpo-global sets of n = spp (spp >= 2) and of n = T^2 * spp with
hierarchies (fpo hierarchy --tile T --spp spp), for spp in 1, 2, 4, 8, 16.
"""
import argparse
import json
import os
import sqlite3
import sys

import numpy as np

SPPS = (1, 2, 4, 8, 16)
MASK64 = np.uint64(0xFFFFFFFFFFFFFFFF)


# ---------------------------------------------------------------- hashing


def mix64(x):
    """SplitMix64's finalizer on uint64 arrays."""
    x = np.asarray(x, dtype=np.uint64)
    with np.errstate(over="ignore"):
        x = (x ^ (x >> np.uint64(30))) * np.uint64(0xBF58476D1CE4E5B9)
        x = (x ^ (x >> np.uint64(27))) * np.uint64(0x94D049BB133111EB)
        x = x ^ (x >> np.uint64(31))
    return x


def hash_of(*parts):
    """A 64-bit hash of integer arrays (broadcast)."""
    h = np.uint64(0x9E3779B97F4A7C15)
    for p in parts:
        with np.errstate(over="ignore"):
            h = mix64(np.asarray(p, dtype=np.uint64) ^ (h * np.uint64(0x100000001B3)))
    return h


def unit_float(h):
    """[0,1) from the top 53 bits of a hash."""
    return (np.asarray(h, dtype=np.uint64) >> np.uint64(11)).astype(np.float64) * (1.0 / (1 << 53))


# ---------------------------------------------------------------- Morton order


def morton_encode(x, y, bits):
    m = np.zeros_like(x, dtype=np.int64)
    for b in range(bits):
        m |= ((x >> b) & 1) << (2 * b)
        m |= ((y >> b) & 1) << (2 * b + 1)
    return m


PERMS4 = np.array([p for p in __import__("itertools").permutations(range(4))], dtype=np.int64)  # 24 x 4


def scramble_base4(m, levels, key, frame_offset=None):
    """Permutes the base-4 digits of m (levels digits, most significant first):
    digit l is sent through one of the 24 permutations of 4, chosen by a hash
    of (key, level, the higher original digits). A bijection on [0, 4^levels)
    that keeps every aligned block of 4^j indices an aligned block.
    frame_offset (optional, same digits) is added digit-wise mod 4 before."""
    m = np.asarray(m, dtype=np.int64)
    if frame_offset is not None:
        shifted = np.zeros_like(m)
        for l in range(levels):
            d = ((m >> (2 * l)) + (frame_offset >> (2 * l))) & 3
            shifted |= d << (2 * l)
        m = shifted
    out = np.zeros_like(m)
    for l in range(levels - 1, -1, -1):
        prefix = m >> (2 * (l + 1))
        digit = (m >> (2 * l)) & 3
        choice = (hash_of(key, l, prefix) % np.uint64(24)).astype(np.int64)
        out |= PERMS4[choice, digit] << (2 * l)
    return out


def reverse_bits32(v):
    v = np.asarray(v, dtype=np.uint64) & np.uint64(0xFFFFFFFF)
    out = np.zeros_like(v)
    for b in range(32):
        out |= ((v >> np.uint64(b)) & np.uint64(1)) << np.uint64(31 - b)
    return out


def scramble_fast(m, levels, key, frame_offset=None):
    """An O(1) nested scramble of the 2*levels Morton bits: reverse the bits,
    apply operations whose output bit k is input bit k flipped by a function
    of the bits below k (adding a key; x ^= x * even), reverse back. So bit b
    of m flips by a keyed function of the higher bits only: a bijection that
    keeps aligned blocks aligned, like scramble_base4, at the cost of one hash
    and three multiplications instead of one hash per level."""
    m = np.asarray(m, dtype=np.int64)
    if frame_offset is not None:
        shifted = np.zeros_like(m)
        for l in range(levels):
            shifted |= (((m >> (2 * l)) + (frame_offset >> (2 * l))) & 3) << (2 * l)
        m = shifted
    h = hash_of(key, 0xF457)
    lo = h & np.uint64(0xFFFFFFFF)
    hi = h >> np.uint64(32)
    x = reverse_bits32(m.astype(np.uint64))
    mask = np.uint64(0xFFFFFFFF)
    with np.errstate(over="ignore"):
        x = (x + lo) & mask
        x ^= (x * ((hi << np.uint64(1)) & mask)) & mask
        x ^= (x * (((lo ^ hi) * np.uint64(0x9E3779B9) << np.uint64(1)) & mask)) & mask
        x ^= (x * ((hi * np.uint64(0x85EBCA6B) << np.uint64(1)) & mask)) & mask
    return (reverse_bits32(x) & np.uint64((1 << (2 * levels)) - 1)).astype(np.int64)


# ---------------------------------------------------------------- Owen-scrambled Sobol


def sobol_2d(index):
    """The first two Sobol dimensions of uint32 indices, as uint32 (0.32 fixed
    point): dimension 0 the van der Corput sequence, dimension 1 the Pascal
    matrix (direction numbers v_k = v_{k-1} ^ (v_{k-1} >> 1))."""
    index = np.asarray(index, dtype=np.uint64)
    x = np.zeros(index.shape, dtype=np.uint64)
    y = np.zeros(index.shape, dtype=np.uint64)
    v = 1 << 31
    for k in range(32):
        bit = (index >> np.uint64(k)) & np.uint64(1)
        on = bit.astype(bool)
        x[on] ^= np.uint64(1 << (31 - k))
        y[on] ^= np.uint64(v)
        v ^= v >> 1
    return x, y


def owen_scramble(bits32, seed, depth=32):
    """Owen's nested uniform scramble of 0.32 fixed-point values: bit b (from the
    most significant) flips by a random bit of (seed, b, the b higher bits)."""
    v = np.asarray(bits32, dtype=np.uint64)
    out = v.copy()
    for b in range(depth):
        prefix = v >> np.uint64(32 - b) if b > 0 else np.zeros_like(v)
        flip = hash_of(seed, b, prefix) & np.uint64(1)
        out ^= flip << np.uint64(31 - b)
    return out


def to_unit(bits32):
    return bits32.astype(np.float64) * (1.0 / 4294967296.0)


def owen_sobol(index, seed_x, seed_y):
    x, y = sobol_2d(index)
    return to_unit(owen_scramble(x, seed_x)), to_unit(owen_scramble(y, seed_y))


# ---------------------------------------------------------------- the store


def read_sets(store, n):
    db = sqlite3.connect(f"file:{store}?mode=ro", uri=True)
    rows = db.execute(
        "SELECT set_id, points FROM point_set WHERE method = 'fpo-global' AND n = ? ORDER BY seed", (n,)
    ).fetchall()
    db.close()
    return [np.frombuffer(blob, dtype="<f8").reshape(n, 2) for _, blob in rows]


def read_hierarchies(store, tile, spp):
    """The fpo-global sets of tile^2 * spp points in hierarchical order."""
    db = sqlite3.connect(f"file:{store}?mode=ro", uri=True)
    n = tile * tile * spp
    rows = db.execute(
        "SELECT s.points, h.permutation FROM point_hierarchy AS h JOIN point_set AS s USING (set_id) "
        "WHERE s.method = 'fpo-global' AND h.tile = ? AND h.spp = ? ORDER BY s.seed",
        (tile, spp),
    ).fetchall()
    db.close()
    out = []
    for points, perm in rows:
        p = np.frombuffer(points, dtype="<f8").reshape(n, 2)
        out.append(p[np.frombuffer(perm, dtype="<u4")])
    return out


# ---------------------------------------------------------------- samplers
# Each returns u of shape (W, W, spp, 2) for image seed `seed` and dimension `dim`.


def sampler_current(sets, W, spp, seed, dim, frame=0):
    y, x = np.mgrid[0:W, 0:W]
    key = hash_of(seed, dim, frame, y * W + x)
    if spp == 1:
        return np.stack([unit_float(hash_of(key, 1)), unit_float(hash_of(key, 2))], -1)[:, :, None, :]
    pick = (hash_of(key, 0) % np.uint64(len(sets))).astype(np.int64)
    base = np.stack(sets)[pick]  # W, W, spp, 2
    shift = np.stack([unit_float(hash_of(key, 1)), unit_float(hash_of(key, 2))], -1)
    return (base + shift[:, :, None, :]) % 1.0


def sampler_tile(hier, W, T, spp, seed, dim, frame=0, complementary=False, scramble=None, frame_level=0):
    """The tile rule. Frames: complementary keeps the tile keys and adds the
    frame's base-4 digits to the Morton index's digits from level frame_level
    up (0: the pixel's own digit); otherwise each frame draws new keys."""
    levels = T.bit_length() - 1
    y, x = np.mgrid[0:W, 0:W]
    tile_id = (y // T) * (W // T) + (x // T)
    key_frame = 0 if complementary else frame
    key = hash_of(seed, dim, key_frame, tile_id)
    m = morton_encode(x % T, y % T, levels)
    offset = None
    if complementary and frame:
        offset = np.int64(frame << (2 * frame_level))  # the frame's base-4 digits, lowest at frame_level
    block = (scramble or scramble_base4)(m, levels, key, offset)
    pick = (hash_of(key, 0) % np.uint64(len(hier))).astype(np.int64)
    sets = np.stack(hier)  # S, T*T*spp, 2
    idx = block[..., None] * spp + np.arange(spp)
    base = sets[pick[..., None], idx]  # W, W, spp, 2
    shift = np.stack([unit_float(hash_of(key, 1)), unit_float(hash_of(key, 2))], -1)
    return (base + shift[:, :, None, :]) % 1.0


def sampler_zsobol(W, spp, seed, dim, frame=0):
    """Pixel p takes Sobol indices [m' spp, (m' + 1) spp) with m' its Morton index
    after the base-4 digit permutations. pbrt also permutes the sample digits
    (and, for odd log2 spp, a last single bit): that reorders indices inside a
    pixel's block only, so each pixel's point set is the same."""
    levels = (W - 1).bit_length()
    y, x = np.mgrid[0:W, 0:W]
    key = hash_of(seed, dim, frame)
    pixel = scramble_base4(morton_encode(x, y, levels), levels, key)
    index = (pixel[..., None] * spp + np.arange(spp)).astype(np.uint64)
    ux, uy = owen_sobol(index, hash_of(key, 11), hash_of(key, 12))
    return np.stack([ux, uy], -1)


def sampler_keys(sets, keys, W, spp, seed, dim, frame=0, per_tile=False):
    """Pixel p reads the key of tile pixel (p + lookup) mod T: stored set s and
    offset o; its samples are set s + o + g on the torus, g uniform per
    (dimension, seed, frame), or per tile with per_tile."""
    T = keys["set"].shape[0]
    y, x = np.mgrid[0:W, 0:W]
    look = hash_of(0x10C, dim)
    lx = (x + int(look % np.uint64(T))) % T
    ly = (y + int((look >> np.uint64(32)) % np.uint64(T))) % T
    tile = (y // T) * (W // T) + (x // T) if per_tile else np.zeros_like(x)
    key = hash_of(seed, dim, frame, 0x5CEE, tile)
    g = np.stack([unit_float(hash_of(key, 1)), unit_float(hash_of(key, 2))], -1)
    base = np.stack(sets)[keys["set"][ly, lx]]  # W, W, spp, 2
    offset = keys["offset"][ly, lx] + g
    return (base + offset[:, :, None, :]) % 1.0


def optimised_keys(sets, T, sigma, integrands, sweeps, out):
    """Runs the C++ key optimiser (built here with the system compiler) on the
    candidate sets; returns {"set": T x T ints, "offset": T x T x 2}."""
    import subprocess

    here = os.path.dirname(os.path.abspath(__file__))
    root = os.path.dirname(os.path.dirname(here))
    exe = os.path.join(out, "screen_keys")
    if not os.path.exists(exe):
        sources = [os.path.join(here, "screen_keys_main.cpp"), os.path.join(root, "generator/src/analysis/render_screen_keys.cpp")]
        subprocess.run(["c++", "-O2", "-std=c++17", "-I" + os.path.join(root, "generator/src"),
                        "-I" + os.path.join(root, "lib/src/shared"), "-o", exe] + sources, check=True)
    n = len(sets[0])
    sets_file = os.path.join(out, f"sets-{n}.bin")
    with open(sets_file, "wb") as f:
        f.write(np.array([len(sets), n], dtype="<u4").tobytes())
        f.write(np.ascontiguousarray(np.stack(sets), dtype="<f8").tobytes())
    keys_file = os.path.join(out, f"keys-{n}-T{T}-s{sigma}.bin")
    run = subprocess.run([exe, sets_file, keys_file, str(T), str(sigma), str(integrands), str(sweeps), "0"],
                         check=True, capture_output=True, text=True)
    print(f"keys spp {n}: {run.stdout.strip()}", file=sys.stderr)
    raw = np.fromfile(keys_file, dtype=np.dtype([("set", "<u4"), ("x", "<f8"), ("y", "<f8")]))
    return {"set": raw["set"].astype(np.int64).reshape(T, T),
            "offset": np.stack([raw["x"], raw["y"]], -1).reshape(T, T, 2)}


def sampler_owen_sobol(W, spp, seed, dim, frame=0):
    y, x = np.mgrid[0:W, 0:W]
    key = hash_of(seed, dim, frame, y * W + x)[..., None]
    index = np.broadcast_to(np.arange(spp, dtype=np.uint64), (W, W, spp))
    ux, uy = owen_sobol(index, hash_of(key, 11), hash_of(key, 12))
    return np.stack([ux, uy], -1)


# ---------------------------------------------------------------- integrands


def smooth(px, py, u):
    """sin(w (x + u)) sin(w (y + v)) + 1 on pixel footprints: analytic mean."""
    w = 0.9
    val = np.sin(w * (px[..., None] + u[..., 0])) * np.sin(w * (py[..., None] + u[..., 1])) + 1.0
    return val


def smooth_ref(px, py):
    w = 0.9
    ix = (np.cos(w * px) - np.cos(w * (px + 1))) / w
    iy = (np.cos(w * py) - np.cos(w * (py + 1))) / w
    return ix * iy + 1.0


def disc(W):
    return W * 0.52, W * 0.47, W * 0.33


def disc_edge(px, py, u, W):
    cx, cy, r = disc(W)
    dx = px[..., None] + u[..., 0] - cx
    dy = py[..., None] + u[..., 1] - cy
    return (dx * dx + dy * dy < r * r).astype(np.float64)


def disc_edge_ref(px, py, W):
    cx, cy, r = disc(W)
    d = np.hypot(px + 0.5 - cx, py + 0.5 - cy) - r
    ref = (d < 0).astype(np.float64)
    edge = np.abs(d) < 0.75
    g = (np.arange(512) + 0.5) / 512
    gx, gy = np.meshgrid(g, g)
    for i, j in zip(*np.nonzero(edge)):
        ref[i, j] = np.mean((px[i, j] + gx - cx) ** 2 + (py[i, j] + gy - cy) ** 2 < r * r)
    return ref


def shadow_threshold(px, py, W):
    return 0.55 + 0.4 * np.sin(2 * np.pi * px / (0.9 * W)) * np.cos(2 * np.pi * py / (0.7 * W))


def light_visibility(px, py, u, W):
    """A square light sampled by u; an occluder edge across the light that moves
    slowly over the screen, so neighbouring pixels share almost the same term."""
    t = shadow_threshold(px, py, W)[..., None]
    return (u[..., 0] + 0.35 * u[..., 1] < t).astype(np.float64)


def light_visibility_ref(px, py, W):
    t = shadow_threshold(px, py, W)
    v = (np.arange(4096) + 0.5) / 4096
    return np.mean(np.clip(t[..., None] - 0.35 * v, 0.0, 1.0), axis=-1)


INTEGRANDS = {
    "smooth": (lambda px, py, u, W: smooth(px, py, u), lambda px, py, W: smooth_ref(px, py)),
    "disc-edge": (disc_edge, disc_edge_ref),
    "light-visibility": (light_visibility, light_visibility_ref),
}


# ---------------------------------------------------------------- error measures


def blur(image, sigma):
    """Periodic Gaussian blur (FFT)."""
    W = image.shape[0]
    k = np.fft.fftfreq(W)
    kx, ky = np.meshgrid(k, k)
    transfer = np.exp(-2 * np.pi**2 * sigma**2 * (kx**2 + ky**2))
    return np.real(np.fft.ifft2(np.fft.fft2(image) * transfer))


def raps(image):
    W = image.shape[0]
    power = np.abs(np.fft.fftshift(np.fft.fft2(image))) ** 2 / image.size
    y, x = np.mgrid[0:W, 0:W] - W // 2
    r = np.round(np.hypot(x, y)).astype(np.int64)
    sums = np.bincount(r.ravel(), power.ravel())
    counts = np.bincount(r.ravel())
    return (sums / np.maximum(counts, 1))[: W // 2]


def measures(err):
    return {
        "mse": float(np.mean(err**2)),
        "blur1": float(np.mean(blur(err, 1.0) ** 2)),
        "blur2": float(np.mean(blur(err, 2.0) ** 2)),
    }


def mean_se(values):
    a = np.asarray(values)
    return float(a.mean()), float(a.std(ddof=1) / np.sqrt(len(a))) if len(a) > 1 else 0.0


# ---------------------------------------------------------------- runs


def make_samplers(store, T, spp, args):
    small = read_sets(store, spp) if spp >= 2 else []
    if spp >= 2 and not small:
        sys.exit(f"screen_space.py: no fpo-global set of n = {spp} in {store}")
    keyed = {}
    if any(n.startswith("keys") for n in args.samplers.split(",")):
        candidates = small if spp >= 2 else [np.zeros((1, 2))]
        keys = optimised_keys(candidates, args.key_tile, args.key_sigma, args.key_integrands, args.key_sweeps, args.out)
        keyed = {
            "keys": lambda W, s, d, f=0: sampler_keys(candidates, keys, W, spp, s, d, f),
            "keys-tile": lambda W, s, d, f=0: sampler_keys(candidates, keys, W, spp, s, d, f, per_tile=True),
        }
    base = keyed | {
        "current": lambda W, s, d, f=0: sampler_current(small, W, spp, s, d, f),
        "zsobol": lambda W, s, d, f=0: sampler_zsobol(W, spp, s, d, f),
        "owen-sobol": lambda W, s, d, f=0: sampler_owen_sobol(W, spp, s, d, f),
    }
    if not any(n.startswith("tile") for n in args.samplers.split(",")):
        return base
    hier = read_hierarchies(store, T, spp)
    if not hier:
        sys.exit(f"screen_space.py: no hierarchy for tile {T}, spp {spp} in {store} (run fpo hierarchy)")
    framed = {
        f"tile-frames{k}": (lambda k: lambda W, s, d, f=0: sampler_tile(hier, W, T, spp, s, d, f, True, None, k))(k)
        for k in range(1, T.bit_length() - 1)
    }
    return base | framed | {
        "tile": lambda W, s, d, f=0: sampler_tile(hier, W, T, spp, s, d, f),
        "tile-frames": lambda W, s, d, f=0: sampler_tile(hier, W, T, spp, s, d, f, complementary=True),
        "tile-fast": lambda W, s, d, f=0: sampler_tile(hier, W, T, spp, s, d, f, scramble=scramble_fast),
        "tile-fast-frames": lambda W, s, d, f=0: sampler_tile(
            hier, W, T, spp, s, d, f, complementary=True, scramble=scramble_fast
        ),
    }


def error_image(integrand, sampler, W, seed, frames=1):
    f, ref_f = INTEGRANDS[integrand]
    py, px = np.mgrid[0:W, 0:W].astype(np.float64)
    if (integrand, W) not in REFS:
        REFS[(integrand, W)] = ref_f(px, py, W)
    ref = REFS[(integrand, W)]
    total = np.zeros((W, W))
    for frame in range(frames):
        u = sampler(W, seed, 0, frame)
        total += np.mean(f(px, py, u, W), axis=-1)
    return total / frames - ref


REFS = {}


def summary(per_seed):
    return {k: mean_se([m[k] for m in per_seed]) for k in ("mse", "blur1", "blur2")}


def run(args):
    W, T = args.width, args.tile
    names = args.samplers.split(",")
    results = {"width": W, "tile": T, "seeds": args.seeds, "single": {}, "frames": {}, "raps": {}}
    for spp in [int(v) for v in args.spps.split(",")]:
        samplers = make_samplers(args.store, T, spp, args)
        for integrand in INTEGRANDS:
            for name in names:
                errors = [error_image(integrand, samplers[name], W, s) for s in range(args.seeds)]
                results["single"][f"{integrand}/{spp}/{name}"] = summary([measures(e) for e in errors])
                results["raps"][f"{integrand}/{spp}/{name}"] = np.mean([raps(e) for e in errors], axis=0).tolist()
            if spp not in (1, 4):
                continue
            framed = ["current"] + [n for n in names if n.startswith("keys")]
            framed += [f for n in names if n.startswith("tile") for f in (n, n + "-frames")]
            framed += [f"tile-frames{k}" for k in range(1, T.bit_length() - 1)] if "tile" in names else []
            for name in dict.fromkeys(framed):
                errors = [error_image(integrand, samplers[name], W, s, frames=8) for s in range(args.seeds)]
                results["frames"][f"{integrand}/{spp}/{name}"] = summary([measures(e) for e in errors])
        print(f"spp {spp} done", file=sys.stderr)
    return results


def print_tables(results):
    print(f"W = {results['width']}, tile = {results['tile']}, seeds = {results['seeds']}")
    print("| integrand | spp | sampler | MSE | blurred MSE σ=1 | blurred MSE σ=2 |")
    print("|---|---:|---|---:|---:|---:|")
    for key, row in results["single"].items():
        integrand, spp, name = key.split("/")
        cells = " | ".join(f"{m:.3e} ± {se:.1e}" for m, se in (row["mse"], row["blur1"], row["blur2"]))
        print(f"| {integrand} | {spp} | {name} | {cells} |")
    print()
    print("8 accumulated frames: new keys per frame vs the frame's base-4 digits added to the Morton index (-frames)")
    print("| integrand | spp | sampler | MSE | blurred MSE σ=1 | blurred MSE σ=2 |")
    print("|---|---:|---|---:|---:|---:|")
    for key, row in results["frames"].items():
        integrand, spp, name = key.split("/")
        cells = " | ".join(f"{m:.3e} ± {se:.1e}" for m, se in (row["mse"], row["blur1"], row["blur2"]))
        print(f"| {integrand} | {spp} | {name} | {cells} |")


def plot_spectra(results, out):
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return False
    fig, axes = plt.subplots(len(INTEGRANDS), 3, figsize=(13, 10), squeeze=False)
    for r, integrand in enumerate(INTEGRANDS):
        for c, spp in enumerate((1, 4, 16)):
            ax = axes[r][c]
            for name in ("current", "tile", "keys", "zsobol", "owen-sobol"):
                if f"{integrand}/{spp}/{name}" not in results["raps"]:
                    continue
                spectrum = results["raps"][f"{integrand}/{spp}/{name}"]
                freq = np.arange(len(spectrum)) / results["width"]
                ax.semilogy(freq[1:], spectrum[1:], label=name)
            ax.set_title(f"{integrand}, {spp} spp")
            ax.set_xlabel("frequency (cycles / pixel)")
            if c == 0:
                ax.set_ylabel("radially averaged power")
            ax.legend(fontsize=7) if ax.lines else None
    fig.tight_layout()
    fig.savefig(os.path.join(out, "screen-space-raps.png"), dpi=90)
    return True


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--store", required=True)
    parser.add_argument("--width", type=int, default=128)
    parser.add_argument("--tile", type=int, default=8)
    parser.add_argument("--seeds", type=int, default=8)
    parser.add_argument("--out", default=".")
    parser.add_argument("--spps", default=",".join(str(v) for v in SPPS))
    parser.add_argument("--samplers", default="current,tile,tile-fast,zsobol,owen-sobol")
    parser.add_argument("--key-tile", type=int, default=64)
    parser.add_argument("--key-sigma", type=float, default=1.0)
    parser.add_argument("--key-integrands", type=int, default=512)
    parser.add_argument("--key-sweeps", type=float, default=100)
    args = parser.parse_args()
    if args.width % args.tile or args.tile & (args.tile - 1) or args.width & (args.width - 1):
        sys.exit("screen_space.py: --width and --tile must be powers of two, the tile dividing the width")
    os.makedirs(args.out, exist_ok=True)
    results = run(args)
    with open(os.path.join(args.out, "screen-space.json"), "w") as f:
        json.dump(results, f)
    print_tables(results)
    if not plot_spectra(results, args.out):
        print("matplotlib unavailable: the spectra are in screen-space.json", file=sys.stderr)


if __name__ == "__main__":
    main()
