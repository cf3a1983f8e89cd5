# SPDX-License-Identifier: MIT
"""fpotiles.Sampler: the vectorized sampler gives the library's samples bit
for bit (fpo_sampler_sample_2d/1d, and fpo/sample.h's own functions), for
every shape numpy broadcasting allows."""
from __future__ import annotations

import numpy as np
import pytest

import fpotiles
from fpotiles import _core
from conftest import run


# The options these tests pin (the runtime's defaults may serve other sets).
PLAIN = dict(strata="none", missing="prefix")


def c_sampler(store: fpotiles.Store, spp: int, k: int = 1, seed: int = 0):
    return _core.CSampler(store._store, spp, k=k, seed=seed, **PLAIN)


def random_lanes(rng, spp: int, n: int = 4000):
    return (rng.integers(0, 2**32, n, dtype=np.uint32), rng.integers(0, 2**32, n, dtype=np.uint32),
            rng.integers(0, spp, n, dtype=np.uint32), rng.integers(0, 2**32, n, dtype=np.uint32))


# stored n (16, 64), a prefix (24 and 5 from the next larger sets), subsets (16 of 64 split in 4)
@pytest.mark.parametrize("spp,k,seed", [(16, 1, 0), (64, 1, 3), (24, 1, 7), (5, 1, 1), (16, 4, 9), (1, 1, 2)])
def test_equals_library_sampler_bit_for_bit(store_path, spp, k, seed):
    with fpotiles.Store(store_path) as store:
        sampler = store.sampler(spp, seed=seed, subset_count=k, **PLAIN)
        c = c_sampler(store, spp, k, seed)
    assert sampler.info == c.info() and sampler.info["spp"] == spp
    px, py, j, d = random_lanes(np.random.default_rng(spp * 31 + k), spp)
    xy, x = sampler.sample_2d(px, py, j, d), sampler.sample_1d(px, py, j, d)
    assert xy.dtype == np.float32 and xy.shape == (len(px), 2) and x.shape == (len(px),)
    for i in range(len(px)):
        args = (int(px[i]), int(py[i]), int(j[i]), int(d[i]))
        assert c.sample_2d(*args) == (xy[i, 0], xy[i, 1]), args
        assert c.sample_1d(*args) == x[i], args


def test_small_coordinates_and_header_calls_agree(store_path):
    """Pixels, indices and dimensions as renderers use them (small, dense),
    against the header's one-sample functions."""
    with fpotiles.Store(store_path) as store:
        sampler = store.sampler(24, seed=5, **PLAIN)
    px, py, j, d = np.meshgrid(np.arange(8), np.arange(5), np.arange(24), np.arange(6), indexing="ij")
    xy = sampler.sample_2d(px, py, j, d)
    x = sampler.sample_1d(px, py, j, d)
    assert xy.shape == px.shape + (2,) and x.shape == px.shape
    for idx in np.ndindex(px.shape):
        a = tuple(int(v[idx]) for v in (px, py, j, d))
        assert _core.sample_2d_one(sampler.table, sampler.entry, *a, 5) == tuple(xy[idx])
        assert _core.sample_1d_one(sampler.table, sampler.entry, *a, 5) == x[idx]


def test_broadcasting(store_path):
    with fpotiles.Store(store_path) as store:
        sampler = store.sampler(16, **PLAIN)
    px = np.arange(7)[:, None, None]
    j = np.arange(16)[None, :, None]
    d = np.arange(3)[None, None, :]
    xy = sampler.sample_2d(px, 4, j, d)
    assert xy.shape == (7, 16, 3, 2)
    full = sampler.sample_2d(*np.broadcast_arrays(px, np.uint32(4), j, d))
    assert np.array_equal(xy, full)
    assert sampler.sample_2d(1, 2, 3, 4).shape == (2,)
    assert np.array_equal(sampler.sample_2d(1, 2, 3, 4), sampler.sample_2d([1], 2, 3, 4)[0])
    assert sampler.sample_2d(np.zeros(0, np.uint32), 0, 0, 0).shape == (0, 2)


def test_pixel_pattern_is_a_shifted_stored_set_and_1d_is_stratified(store_path):
    with fpotiles.Store(store_path) as store:
        sampler = store.sampler(64, **PLAIN)
        stored = [fpotiles.measure(store.find(64, s)).d_min for s in range(store.count(64))]
    for pixel in range(5):
        points = sampler.sample_2d(pixel, 3, np.arange(64), 2).astype(np.float64)
        assert np.all((points >= 0) & (points < 1))
        # a toroidal shift keeps distances (to float32 rounding)
        assert min(abs(fpotiles.measure(points).d_min - d) for d in stored) < 1e-5
        x = sampler.sample_1d(pixel, 3, np.arange(64), 2)
        assert sorted(np.floor(x * 64).astype(int)) == list(range(64))


def test_dimensions_and_pixels_are_decorrelated_and_uniform(store_path):
    """Mean and cross-dimension product over many pixels: within 4 standard errors."""
    with fpotiles.Store(store_path) as store:
        sampler = store.sampler(16, seed=11, **PLAIN)
    px = np.arange(4096)[:, None]
    a = sampler.sample_2d(px, 0, np.arange(16), 0).reshape(-1, 2).astype(np.float64)
    b = sampler.sample_2d(px, 0, np.arange(16), 1).reshape(-1, 2).astype(np.float64)
    n = len(a)
    assert abs(a.mean() - 0.5) < 4 * np.sqrt(1 / 12 / (2 * n))
    prod = a[:, 0] * b[:, 0]
    assert abs(prod.mean() - 0.25) < 4 * prod.std() / np.sqrt(n)


def test_errors(store_path, tmp_path):
    with fpotiles.Store(store_path) as store:
        sampler = store.sampler(16, **PLAIN)
        with pytest.raises(fpotiles.InvalidArgumentError):
            sampler.sample_1d(0, 0, -1, 0)
        with pytest.raises(TypeError):
            sampler.sample_2d(0.5, 0, 0, 0)
        with pytest.raises(fpotiles.NotFoundError) as missing:
            store.sampler(24, missing="fail", strata="none")
        assert missing.value.code == 1
        with pytest.raises(fpotiles.NotFoundError):
            store.sampler(300, **PLAIN)  # nothing stored above 256
        with pytest.raises(fpotiles.InvalidArgumentError):
            store.sampler(0, **PLAIN)
        with pytest.raises(fpotiles.PartitionNotFoundError):
            store.sampler(8, subset_count=8, **PLAIN)
        table = store.sample_table([16, 64], **PLAIN)
    assert not table.flags.writeable
    with pytest.raises(fpotiles.InvalidArgumentError, match="no entry for spp = 32"):
        fpotiles.Sampler(table, 32)
    broken = table.copy()
    broken[0] = 5  # versions 1 to 4 are read
    with pytest.raises(fpotiles.InvalidArgumentError, match="rule 2"):
        fpotiles.Sampler(broken, 16)
    broken = table.copy()
    broken[-1] = 1.0
    with pytest.raises(fpotiles.InvalidArgumentError, match="rule 9"):
        fpotiles.check_table(broken)
    path = tmp_path / "table.bin"
    table.astype("<f4").tofile(path)
    assert np.array_equal(fpotiles.read_table(path), table)
    from_file = fpotiles.Sampler(path, 64, seed=2)
    with fpotiles.Store(store_path) as store:
        assert np.array_equal(from_file.sample_2d(np.arange(9), 1, 5, 3),
                              store.sampler(64, seed=2, **PLAIN).sample_2d(np.arange(9), 1, 5, 3))


def test_fpo_export_table_is_store_sample_table(store_path, fpo_exe, tmp_path):
    out = tmp_path / "table.bin"
    run(fpo_exe, "export", "--store", store_path, "--format", "table", "--spp", "5,16,24,64", "--out", out,
        "--strata", "none")
    with fpotiles.Store(store_path) as store:
        table = store.sample_table([64, 5, 24, 16, 16], **PLAIN)  # any order, duplicates ignored
        assert fpotiles.read_table(out).tobytes() == table.tobytes()
        for spp in (5, 16, 24, 64):
            from_file = fpotiles.Sampler(out, spp, seed=8)
            lib = store.sampler(spp, seed=8, **PLAIN)
            px, j = np.arange(20)[:, None], np.arange(spp)
            assert np.array_equal(from_file.sample_2d(px, 3, j, 1), lib.sample_2d(px, 3, j, 1))
