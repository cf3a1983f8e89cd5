# SPDX-License-Identifier: MIT
"""Strata (fpo.h "Strata", sample.h "2D with strata") through Python: the
vectorized sampler gives the C sampler's bits, a pixel's samples of a
stratified dimension are exactly n-rooks, `fpo export --strata` writes
Store.sample_table(strata=...), and the errors carry the library's codes."""
from __future__ import annotations

import numpy as np
import pytest

import fpotiles
from fpotiles import _core
from fpotiles.sampler import PIXEL_DIM
from conftest import run

@pytest.mark.parametrize("strata", ["pixel", "all"])
@pytest.mark.parametrize("spp,seed,method", [(16, 0, None), (24, 5, None), (64, 3, None), (16, 0, "fpo-net"),
                                             (64, 3, "fpo-net")])
def test_equals_library_sampler_bit_for_bit(strata_store_path, strata, spp, seed, method):
    with fpotiles.Store(strata_store_path) as store:
        sampler = store.sampler(spp, seed=seed, strata=strata, method=method)
        c = _core.CSampler(store._store, spp, seed=seed, missing="prefix", strata=strata, method=method)
    assert sampler.info == c.info() and sampler.info["n"] == spp
    # The default method: n-rooks sets (additive shift); fpo-net sets: the XOR shift (32).
    assert sampler.flags == (8 if strata == "pixel" else 16) | (32 if method == "fpo-net" else 0)
    rng = np.random.default_rng(spp + seed)
    n = 3000
    px, py = rng.integers(0, 2**32, n, dtype=np.uint32), rng.integers(0, 2**32, n, dtype=np.uint32)
    j = rng.integers(0, spp, n, dtype=np.uint32)
    d = rng.integers(0, 2**32, n, dtype=np.uint32)
    d[::3] = PIXEL_DIM  # a third of the lanes ask for the film position
    d[1::3] %= 4
    xy, x = sampler.sample_2d(px, py, j, d), sampler.sample_1d(px, py, j, d)
    for i in range(n):
        args = (int(px[i]), int(py[i]), int(j[i]), int(d[i]))
        assert c.sample_2d(*args) == (xy[i, 0], xy[i, 1]), args
        assert c.sample_1d(*args) == x[i], args


@pytest.mark.parametrize("strata", ["pixel", "all"])
def test_a_pixels_samples_are_n_rooks(strata_store_path, strata):
    spp = 24
    with fpotiles.Store(strata_store_path) as store:
        sampler = store.sampler(spp, seed=2, strata=strata)
    px, py, j = np.arange(32)[:, None, None], np.arange(32)[None, :, None], np.arange(spp)[None, None, :]
    for dim in ([PIXEL_DIM] if strata == "pixel" else [PIXEL_DIM, 0, 1, 5]):
        xy = sampler.sample_2d(px, py, j, dim).astype(np.float64)  # (32, 32, spp, 2)
        strata_of = np.floor(xy * spp).astype(np.int64)  # exact: float32 times spp in double
        for axis in (0, 1):
            assert (np.sort(strata_of[..., axis], axis=-1) == np.arange(spp)).all(), (dim, axis)


def is_net(xy, spp):
    """Whether each row of spp points (..., spp, 2) is a base-2 (0,w,2)-net:
    every box 2^-a wide and 2^-(w-a) high, a = 0 .. w, holds one point."""
    w = spp.bit_length() - 1
    for a in range(w + 1):
        box = np.floor(xy[..., 0] * 2.0 ** a) * 2 ** (w - a) + np.floor(xy[..., 1] * 2.0 ** (w - a))
        if not (np.sort(box, axis=-1) == np.arange(spp)).all():
            return False
    return True


@pytest.mark.parametrize("strata", ["pixel", "all"])
@pytest.mark.parametrize("spp", [16, 64])
def test_a_pixels_samples_of_net_sets_are_nets(strata_store_path, strata, spp):
    """The XOR shift keeps the fpo-net sets nets in every pixel; the additive
    shift of the n-rooks sets (the default) does not."""
    with fpotiles.Store(strata_store_path) as store:
        sampler = store.sampler(spp, seed=6, strata=strata, method="fpo-net")
        nrooks = store.sampler(spp, seed=6, strata=strata)
    assert sampler.flags & fpotiles.sampler.FLAG_STRATA_XOR and not nrooks.flags & fpotiles.sampler.FLAG_STRATA_XOR
    px, py, j = np.arange(16)[:, None, None], np.arange(16)[None, :, None], np.arange(spp)[None, None, :]
    for dim in ([PIXEL_DIM] if strata == "pixel" else [PIXEL_DIM, 0, 3]):
        assert is_net(sampler.sample_2d(px, py, j, dim).astype(np.float64), spp), dim
    assert not is_net(nrooks.sample_2d(px, py, j, PIXEL_DIM).astype(np.float64), spp)


def test_export_strata_table_and_errors(strata_store_path, fpo_exe, tmp_path):
    out = tmp_path / "strata.bin"
    run(fpo_exe, "export", "--store", strata_store_path, "--format", "table", "--spp", "16,24,64", "--strata", "all",
        "--out", out)
    with fpotiles.Store(strata_store_path) as store:
        table = store.sample_table([16, 24, 64], strata="all")
        assert fpotiles.read_table(out).tobytes() == table.tobytes() and table[0] == 2  # n-rooks entries
        assert store.sample_table([16, 64], strata="all", method="fpo-net")[0] == 3  # 3: XOR entries
        from_file = fpotiles.Sampler(out, 24, seed=4)
        px, j = np.arange(20)[:, None], np.arange(24)
        assert np.array_equal(from_file.sample_2d(px, 3, j, PIXEL_DIM),
                              store.sampler(24, seed=4, strata="all").sample_2d(px, 3, j, PIXEL_DIM))
        # Without strata the same store serves toroidal shifts of any FPO set (version 1).
        assert store.sample_table([16], strata="none")[0] == 1
        with pytest.raises(fpotiles.NotFoundError, match="prefix of a larger n-rooks set") as e:
            store.sampler(32, strata="pixel", missing="prefix")  # only n = 64 above: a prefix is not n-rooks
        assert e.value.code == 1
        if "round-up" in fpotiles.SAMPLER_DEFAULTS["missing_names"]:  # whole n-rooks sets of the next n
            assert store.sampler(32, strata="pixel", missing="round-up").spp == 64
        with pytest.raises(fpotiles.NotFoundError, match="not n-rooks"):
            store.sampler(16, strata="pixel", method="fpo-global")
        with pytest.raises(fpotiles.InvalidArgumentError):
            store.sampler(16, strata="rows")
        with pytest.raises(fpotiles.InvalidArgumentError, match="k >= 2"):
            store.sampler(16, strata="all", subset_count=2, missing="prefix")
    broken = table.copy()
    broken[0] = 1  # a version-1 reader would serve the toroidal shift
    with pytest.raises(fpotiles.InvalidArgumentError, match="rule 2"):
        fpotiles.check_table(broken)
