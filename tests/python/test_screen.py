# SPDX-License-Identifier: MIT
"""Screen-space keys (fpo.h "Screen-space keys", sample.h "Screen-space keys")
through Python: `fpo screen-keys` writes key tiles, the vectorized sampler and
the one-sample calls give the C sampler's bits for every frame, the table
check and the options name the rules, a missing tile raises NotFoundError
naming the command."""
from __future__ import annotations

import numpy as np
import pytest

import fpotiles
from fpotiles import _core
from fpotiles.sampler import FLAG_SCREEN, FLAG_SCREEN_XOR, PIXEL_DIM
from conftest import run


@pytest.fixture(scope="module")
def screen_store_path(tmp_path_factory, fpo_exe):
    """fpo-net sets of n = 4, 16 (seeds 0-2) with small key tiles (T = 16) for
    spp 1, 4 and 16; fpo-net sets of n = 8 without keys."""
    path = tmp_path_factory.mktemp("screen") / "screen.fpo"
    run(fpo_exe, "generate", "--store", path, "--n", "4,8,16", "--seeds", "0-2", "--method", "fpo-net", "--quiet")
    run(fpo_exe, "screen-keys", "--store", path, "--spp", "1,4,16", "--tile", "16", "--integrands", "64",
        "--sweeps", "10", "--quiet")
    return path


@pytest.mark.parametrize("spp", [1, 4, 16])
def test_equals_library_sampler_bit_for_bit(screen_store_path, spp):
    with fpotiles.Store(screen_store_path) as store:
        sampler = store.sampler(spp, seed=3, screen="keys")
        c = _core.CSampler(store._store, spp, seed=3, screen="keys")
    assert sampler.info == c.info()
    assert sampler.flags == FLAG_SCREEN | FLAG_SCREEN_XOR and sampler.info["screen_tile"] == 16
    rng = np.random.default_rng(spp)
    n = 2000
    px, py = rng.integers(0, 2**32, n, dtype=np.uint32), rng.integers(0, 300, n, dtype=np.uint32)
    j = rng.integers(0, spp, n, dtype=np.uint32)
    d = rng.integers(0, 6, n, dtype=np.uint32)
    d[::4] = PIXEL_DIM
    for frame in (0, 7):
        xy, x = sampler.sample_2d(px, py, j, d, frame=frame), sampler.sample_1d(px, py, j, d, frame=frame)
        for i in range(0, n, 7):
            args = (int(px[i]), int(py[i]), int(j[i]), int(d[i]))
            assert c.sample_2d(*args, frame=frame) == (xy[i, 0], xy[i, 1]), args
            assert c.sample_1d(*args, frame=frame) == x[i] == xy[i, 0], args
            one = _core.sample_2d_one(sampler.table, sampler.entry, *args, 3, frame)
            assert one == (xy[i, 0], xy[i, 1])
    assert (sampler.sample_2d(px, py, j, d) == sampler.sample_2d(px, py, j, d, frame=0)).all()
    if spp > 1:
        assert (sampler.sample_2d(px, py, j, d, frame=1) != sampler.sample_2d(px, py, j, d)).any()


def test_table_and_options(screen_store_path):
    with fpotiles.Store(screen_store_path) as store:
        table = store.sample_table([1, 4, 16], screen="keys")
        assert table[0] == fpotiles.sampler.TABLE_VERSION == 4
        for spp in (1, 4, 16):
            s = fpotiles.Sampler(table, spp, seed=3)
            assert (s.sample_2d(np.arange(20), 5, 0, 2, frame=2)
                    == store.sampler(spp, seed=3, screen="keys").sample_2d(np.arange(20), 5, 0, 2, frame=2)).all()
        broken = table.copy()
        broken[int(fpotiles.sampler.table_entries(table)[1]["bounds"])] = 12.0  # a tile side that is no power of two
        with pytest.raises(fpotiles.InvalidArgumentError, match="rule 11"):
            fpotiles.sampler.check_table(broken)
        with pytest.raises(fpotiles.InvalidArgumentError, match="screen"):
            store.sampler(4, screen="blue")
        with pytest.raises(fpotiles.NotFoundError, match="fpo screen-keys --store STORE --method fpo-net --spp 8"):
            store.sampler(8, screen="keys", missing="fail")
    assert fpotiles.sampler.SAMPLER_DEFAULTS["screen"] == "none"
    assert fpotiles.sampler.SAMPLER_DEFAULTS["screen_names"] == ["none", "keys"]
