# SPDX-License-Identifier: MIT
"""fpotiles.mitsuba with screen-space keys (entries with FPO_SAMPLE_FLAG_SCREEN):
the plugin's next_2d/next_1d equal a numpy evaluation of the runtime contract
and the library's own samples (fpotiles.Sampler, frames included) lane by lane,
for XOR and toroidal entries, several spp, seeds and frames; the samples are
uniform over seeds and over frames; `screen` and `frame` are checked when the
plugin is created. Skipped where the Mitsuba wheel or Dr.Jit's LLVM backend is
not available."""
from __future__ import annotations

import numpy as np
import pytest

import fpotiles

mi = pytest.importorskip("mitsuba", reason="the mitsuba wheel is not installed (pip install mitsuba)")
dr = pytest.importorskip("drjit", reason="drjit is not installed")

import fpotiles.mitsuba as fm  # noqa: E402
from test_mitsuba import make_sampler, use_variant  # noqa: E402

U32 = np.uint32
GOLDEN = 0x9E3779B9
FLAG_SCREEN, FLAG_SCREEN_XOR = 64, 128


# ---- the contract in numpy (uint32 arithmetic mod 2^32) -----------------------


def mix(x):
    with np.errstate(over="ignore"):  # uint32 arithmetic wraps mod 2^32 by design
        return _mix(np.asarray(x, dtype=U32))


def _mix(x):
    x = x ^ (x >> U32(17))
    x = x * U32(0xED5AD4BB)
    x = x ^ (x >> U32(11))
    x = x * U32(0xAC4C1B51)
    x = x ^ (x >> U32(15))
    x = x * U32(0x31848BAB)
    return x ^ (x >> U32(14))


def add(x, c):
    return (np.asarray(x, dtype=np.uint64) + np.uint64(c % 2**32)).astype(np.uint64) % np.uint64(2**32)


def pixel_key(k, px, py):
    return mix(mix(k ^ add(px, 2 * GOLDEN).astype(U32)) ^ add(py, 3 * GOLDEN).astype(U32))


def dim_key(k, dim):
    return mix(k ^ add(dim, 4 * GOLDEN).astype(U32))


def permute_round(i, p, m):
    i = (i ^ p) * U32(0xE170893D)
    i = i ^ (p >> U32(16))
    i = i ^ ((i & m) >> U32(4))
    i = (i ^ (p >> U32(8))) * U32(0x0929EB3F)
    i = i ^ (p >> U32(23))
    i = i ^ ((i & m) >> U32(1))
    i = i * (U32(1) | (p >> U32(27))) * U32(0x6935FA69)
    i = (i ^ ((i & m) >> U32(11))) * U32(0x74DCB303)
    i = (i ^ ((i & m) >> U32(2))) * U32(0x9E501CC3)
    i = (i ^ ((i & m) >> U32(2))) * U32(0xC860A3DF)
    i = i & m
    return i ^ (i >> U32(5))


def permute(i, l, p):
    m = U32((1 << int(l - 1).bit_length()) - 1)
    i = np.asarray(i, dtype=U32) & m
    i = np.where(i >= l, i - U32(l), i).astype(U32)
    i = permute_round(i, p, m)
    while (i >= l).any():
        i = np.where(i >= l, permute_round(i, p, m), i).astype(U32)
    i = i + (((p >> U32(16)) * U32(l)) >> U32(16))
    return np.where(i >= l, i - U32(l), i).astype(U32)


def contract_2d(table, row, px, py, index, dim, seed, frame):
    """Section 2 of the screen-space contract, word for word."""
    px, py, index, dim = (np.asarray(v, dtype=U32) for v in (px, py, index, dim))
    sk = mix(U32((seed + GOLDEN) % 2**32))
    j = permute(index, row["spp"], dim_key(pixel_key(sk, px, py), dim))
    tile = int(table[row["bounds"]])
    look = dim_key(mix(sk ^ U32(0x2545F491)), dim)
    lx = (px + (look & U32(0xFF))) & U32(tile - 1)
    ly = (py + ((look >> U32(16)) & U32(0xFF))) & U32(tile - 1)
    rec = row["bounds"] + 1 + 3 * (ly.astype(np.int64) * tile + lx)
    s, ox, oy = (table[rec + w].astype(U32) for w in range(3))
    fk = mix(mix(sk ^ U32(0x5CEE5CEE)) ^ U32((frame + 5 * GOLDEN) % 2**32))
    t = U32(tile.bit_length() - 1)
    gh = dim_key(pixel_key(fk, px >> t, py >> t), dim)
    gx, gy = mix(gh ^ U32(0x68E31DA4)) >> U32(8), mix(gh ^ U32(0xB5297A4D)) >> U32(8)
    at = row["offset"] + 2 * (s.astype(np.int64) * row["n"] + j)
    out = []
    for z0, o, g in ((table[at], ox, gx), (table[at + 1], oy, gy)):
        z = (z0 * np.float32(16777216.0)).astype(U32)
        z = z ^ o ^ g if row["flags"] & FLAG_SCREEN_XOR else (z + o + g) & U32(0xFFFFFF)
        out.append(z.astype(np.float32) * np.float32(2.0 ** -24))
    return np.stack(out, axis=-1)


def test_screen_constants_are_the_headers():
    from test_sample_spec import c_int, defines, function_body
    d = defines()
    assert fm._SALT_LOOK == c_int(d["FPO_SAMPLE_SALT_LOOK"]) and fm._SALT_TILE == c_int(d["FPO_SAMPLE_SALT_TILE"])
    assert fm._FLAG_SCREEN == c_int(d["FPO_SAMPLE_FLAG_SCREEN"]) == FLAG_SCREEN == fpotiles.sampler.FLAG_SCREEN
    assert fm._FLAG_SCREEN_XOR == c_int(d["FPO_SAMPLE_FLAG_SCREEN_XOR"]) == FLAG_SCREEN_XOR
    assert fm._RECORD_WORDS == c_int(d["FPO_SAMPLE_SCREEN_RECORD_WORDS"])
    frame_key = function_body("fpo_sample_screen_frame_key")
    assert f"frame + {fm._FRAME_MULTIPLE}u * FPO_SAMPLE_GOLDEN" in frame_key, frame_key
    record = function_body("fpo_sample_screen_record")
    assert f"(look >> {fm._LOOK_Y_SHIFT}) & 0xffu" in record and "look & 0xffu" in record, record


# ---- a table with screen entries ----------------------------------------------

# (spp, sets, tile side, flags): XOR with a power-of-two spp, toroidal with a
# cycle-walking spp, the one-point spp 1.
ENTRIES = [(1, 1, 4, FLAG_SCREEN), (4, 3, 8, FLAG_SCREEN | FLAG_SCREEN_XOR), (6, 2, 4, FLAG_SCREEN)]


def screen_table(rng: np.random.Generator) -> np.ndarray:
    """A version-4 table of ENTRIES: random float32 points in [0,1) (not all
    on the 2^-24 grid, so the truncating conversion matters), random key
    records."""
    words = [4.0, 0.0, float(len(ENTRIES)), 6.0] + [0.0] * (6 * len(ENTRIES))
    for e, (spp, sets, tile, flags) in enumerate(ENTRIES):
        offset = len(words)
        points = np.zeros(2 * spp * sets) if spp == 1 else rng.random(2 * spp * sets).astype(np.float32)
        points = np.minimum(points.astype(np.float32), np.float32(1 - 2.0 ** -24))
        records = np.stack([rng.integers(0, sets, tile * tile), rng.integers(0, 2**24, tile * tile),
                            rng.integers(0, 2**24, tile * tile)], axis=1)
        words[4 + 6 * e:10 + 6 * e] = [spp, spp, sets, offset, float(np.float32(1) / np.float32(spp)), flags]
        words += list(points) + [float(tile)] + list(records.reshape(-1).astype(np.float64))
    words[1] = float(len(words))
    return np.array(words, dtype=np.float32)


@pytest.fixture
def screen_table_path(tmp_path):
    path = tmp_path / "screen.table"
    screen_table(np.random.default_rng(7)).astype("<f4").tofile(path)
    return path


@pytest.fixture
def llvm():
    use_variant("llvm_ad_rgb")


def entry_row(table, spp):
    return next(r for r in fpotiles.sampler.table_entries(table) if r["spp"] == spp)


# ---- the plugin's samples are the contract's and the library's ----------------


@pytest.mark.parametrize("spp", [1, 4, 6])
@pytest.mark.parametrize("seed,render_seed,frame", [(0, 0, 0), (5, 3, 0), (0, 1, 2), (123456, 7, 0xFFFFFFFF)])
def test_llvm_screen_lanes_are_the_contract_and_library_samples(llvm, screen_table_path, spp, seed, render_seed,
                                                                frame):
    width, height, calls = 11, 9, ("2d", "1d", "2d", "2d", "1d")
    sampler = make_sampler({"table": str(screen_table_path), "sample_count": spp, "seed": seed, "width": width,
                            "samples_per_pass": spp, "frame": frame})
    lanes = width * height * spp
    sampler.seed(render_seed, lanes)
    got = [sampler.next_2d() if c == "2d" else sampler.next_1d() for c in calls]
    lane = np.arange(lanes)
    px, py, j = (lane // spp) % width, (lane // spp) // width, lane % spp
    table = np.fromfile(screen_table_path, dtype="<f4")
    row, s = entry_row(table, spp), (seed + render_seed) % 2**32
    ref = fpotiles.Sampler(table, spp, seed=s)
    for dim, (kind, value) in enumerate(zip(calls, got)):
        want = contract_2d(table, row, px, py, j, dim, s, frame)
        assert np.array_equal(ref.sample_2d(px, py, j, dim, frame=frame), want), dim
        if kind == "1d":
            assert np.array_equal(ref.sample_1d(px, py, j, dim, frame=frame), want[:, 0]), dim
        if kind == "2d":
            assert np.array_equal(np.array(value.x), want[:, 0]) and np.array_equal(np.array(value.y), want[:, 1])
        else:
            assert np.array_equal(np.array(value), want[:, 0]), dim
    if spp == 4:  # XOR entry: every pixel's spp samples are its set moved by one word
        pixel_samples = np.stack([np.array(got[0].x), np.array(got[0].y)], axis=1).reshape(-1, spp, 2)
        assert len(np.unique(pixel_samples.round(7), axis=0)) > 1  # neighbouring pixels differ


def test_scalar_screen_calls_are_the_library_samples(screen_table_path):
    use_variant("scalar_rgb")
    spp, table = 6, np.fromfile(screen_table_path, dtype="<f4")
    ref = fpotiles.Sampler(table, spp, seed=3)
    for frame in (0, 5):
        sampler = make_sampler({"table": str(screen_table_path), "sample_count": spp, "seed": 3, "frame": frame})
        for pixel_seed in (0, 7, 123456):
            sampler.seed(pixel_seed)
            for j in range(spp):
                a, b = sampler.next_2d(), sampler.next_1d()
                assert (a[0], a[1]) == tuple(ref.sample_2d(pixel_seed, 0, j, 0, frame=frame))
                assert b == ref.sample_1d(pixel_seed, 0, j, 1, frame=frame)
                sampler.advance()


def test_llvm_screen_frame_moves_only_the_tiles(llvm, screen_table_path):
    """Another frame keeps permute's index and the key record (the set) and
    changes the move g alike for every pixel of a tile."""
    spp, width = 4, 16
    samples = {}
    for frame in (0, 1):
        sampler = make_sampler({"table": str(screen_table_path), "sample_count": spp, "width": width,
                                "samples_per_pass": spp, "frame": frame})
        sampler.seed(0, width * width * spp)
        p = sampler.next_2d()
        samples[frame] = np.stack([np.array(p.x), np.array(p.y)], axis=1)
    fixed = lambda v: (v.astype(np.float64) * 2**24).astype(np.int64)  # noqa: E731 exact: on the 2^-24 grid
    moved = (fixed(samples[0]) ^ fixed(samples[1])).reshape(width, width, spp, 2)  # XOR entry: g0 ^ g1
    assert (moved != 0).any()
    tiles = moved.reshape(2, 8, 2, 8, spp, 2)  # tile side 8: one move per tile and coordinate
    assert (tiles == tiles[:, :1, :, :1, :1, :]).all()


def test_set_frame_changes_the_frame_of_the_next_seed(llvm, screen_table_path):
    props = {"table": str(screen_table_path), "sample_count": 4, "samples_per_pass": 4, "width": 4}
    a, b = make_sampler({**props, "frame": 3}), make_sampler(props)
    b.set_frame(3)
    copy = b.fork()
    for s in (a, b, copy):
        s.seed(0, 64)
    x = [np.array(s.next_2d().x) for s in (a, b, copy)]
    assert np.array_equal(x[0], x[1]) and np.array_equal(x[0], x[2])


# ---- a store's screen keys (fpo screen-keys) ----------------------------------


@pytest.fixture(scope="module")
def screen_store_path(tmp_path_factory, fpo_exe):
    """fpo-net sets of n = 4 and 16 (seeds 0-3) and their key tiles (8 x 8, a quick optimisation)."""
    from conftest import run
    path = tmp_path_factory.mktemp("screen") / "screen.sqlite"
    run(fpo_exe, "generate", "--store", path, "--n", "4,16", "--seeds", "0-3", "--method", "fpo-net", "--quiet")
    run(fpo_exe, "screen-keys", "--store", path, "--spp", "4,16", "--tile", "8", "--integrands", "16", "--sweeps", "2",
        "--quiet")
    return path


def test_llvm_store_screen_keys_are_the_library_samples(llvm, screen_store_path):
    spp, width, height, frame = 16, 10, 3, 2
    sampler = make_sampler({"store": str(screen_store_path), "sample_count": spp, "screen": "keys", "seed": 1,
                            "width": width, "samples_per_pass": spp, "frame": frame})
    lanes = width * height * spp
    sampler.seed(4, lanes)
    got = [sampler.next_2d(), sampler.next_1d(), sampler.next_2d()]
    lane = np.arange(lanes)
    px, py, j = (lane // spp) % width, (lane // spp) // width, lane % spp
    with fpotiles.Store(screen_store_path) as store:
        ref = store.sampler(spp, seed=5, screen="keys")
    assert ref.flags & FLAG_SCREEN_XOR and ref.info["screen_tile"] == 8
    for dim, value in enumerate(got):
        want = ref.sample_2d(px, py, j, dim, frame=frame)
        if dim == 1:
            assert np.array_equal(np.array(value), ref.sample_1d(px, py, j, dim, frame=frame))
        else:
            assert np.array_equal(np.array(value.x), want[:, 0]) and np.array_equal(np.array(value.y), want[:, 1])


def test_llvm_cornell_box_with_screen_keys_is_unbiased(llvm, screen_store_path):
    """32 x 32, 16 spp, 8 render seeds (and 8 frames of one seed): image means within 3 standard errors of
    independent's."""
    from test_mitsuba import cornell
    size, spp = 32, 16
    fpo = {"type": "fpo", "store": str(screen_store_path), "sample_count": spp, "screen": "keys", "width": size}
    means = {}
    for name, props in (("keys", fpo), ("frames", fpo), ("independent", {"type": "independent", "sample_count": spp})):
        scene = cornell(props, size)
        sampler = scene.sensors()[0].sampler()
        values = []
        for k in range(8):
            if name == "frames":
                sampler.set_frame(k)
            values.append(float(np.array(mi.render(scene, seed=0 if name == "frames" else k)).mean()))
        means[name] = (np.mean(values), np.std(values, ddof=1) / np.sqrt(len(values)))
    for name in ("keys", "frames"):
        (m, se), (mi_, se_i) = means[name], means["independent"]
        assert abs(m - mi_) <= 3 * np.hypot(se, se_i), means


# ---- unbiased: uniform over seeds and over frames -----------------------------


def ks_uniform(values: np.ndarray) -> float:
    """Kolmogorov-Smirnov distance of values to the uniform distribution on [0,1)."""
    v = np.sort(values.astype(np.float64))
    n = len(v)
    return float(max((np.arange(1, n + 1) / n - v).max(), (v - np.arange(n) / n).max()))


@pytest.mark.parametrize("spp", [4, 6])
@pytest.mark.parametrize("over", ["seeds", "frames"])
def test_llvm_screen_samples_are_uniform(llvm, screen_table_path, spp, over):
    """For a fixed (pixel, index, dimension), x and y over 400 seeds (or 400
    frames of one seed) are uniform: KS distance below its 0.1 % critical
    value, and x * y of two dimensions averages 1/4 (independent dimensions)."""
    draws, width = 400, 4
    lanes = width * width * spp
    sampler = make_sampler({"table": str(screen_table_path), "sample_count": spp, "width": width,
                            "samples_per_pass": spp})
    rows = []
    for k in range(draws):
        if over == "frames":
            sampler.set_frame(k)
        sampler.seed(k if over == "seeds" else 0, lanes)
        a, b = sampler.next_2d(), sampler.next_1d()
        rows.append(np.stack([np.array(a.x), np.array(a.y), np.array(b)]))
    v = np.stack(rows)  # (draws, 3, lanes)
    critical = 1.95 / np.sqrt(draws)
    for lane in (0, 1, lanes // 2 + 3, lanes - 1):
        for c in range(3):
            assert ks_uniform(v[:, c, lane]) < critical, (lane, c)
    means = v.mean(axis=0)  # per coordinate and lane: 1/2 within 5 standard errors of the pooled mean
    assert abs(means.mean() - 0.5) < 5 * np.sqrt(1 / 12 / draws / 3), means.mean()
    product = (v[:, 0, :] * v[:, 2, :]).mean()
    assert abs(product - 0.25) < 5 * np.sqrt(7 / 144 / draws), product


# ---- properties ---------------------------------------------------------------


@pytest.mark.parametrize("props,words", [
    ({"screen": "tiles"}, "screen"),
    ({"frame": -1}, "frame"),
])
def test_bad_screen_properties_raise_when_the_plugin_is_created(llvm, store_path, props, words):
    with pytest.raises(Exception, match=words):
        make_sampler({"store": str(store_path), "sample_count": 16, **props})


def test_screen_needs_a_store(llvm, screen_table_path):
    with pytest.raises(Exception, match="need a 'store'"):
        make_sampler({"table": str(screen_table_path), "sample_count": 4, "screen": "keys"})


def test_frame_leaves_entries_without_keys_alone(llvm, store_path):
    props = {"store": str(store_path), "sample_count": 16, "samples_per_pass": 16, "strata": "none",
             "missing_spp": "prefix"}
    x = []
    for frame in (0, 9):
        sampler = make_sampler({**props, "frame": frame})
        sampler.seed(0, 64)
        x.append(np.array(sampler.next_2d().x))
    assert np.array_equal(x[0], x[1])
