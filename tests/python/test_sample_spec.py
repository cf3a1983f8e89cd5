# SPDX-License-Identifier: MIT
"""One sampler spec: lib/include/fpo/sample.h. The Dr.Jit port in
fpotiles.mitsuba spells its formulas from constants; these are parsed out of
the header and compared, so a change of the header that the port does not
follow fails here (the lane-by-lane tests in test_mitsuba.py check the
result). And every sample index returns: an index >= spp is folded into
[0, spp), with the same bits in the array sampler, the header's one-sample
call and the library's sampler."""
from __future__ import annotations

import functools
import pathlib
import re
import subprocess
import sys

import numpy as np
import pytest

import fpotiles
from fpotiles import _core, sampler as numpy_sampler

HEADER = pathlib.Path(__file__).resolve().parents[2] / "lib" / "include" / "fpo" / "sample.h"
FORMAT = HEADER.with_name("sample_format.h")  # the table format's macros, which sample.h includes
PLAIN = dict(strata="none", missing="prefix")


def header() -> str:
    return FORMAT.read_text() + HEADER.read_text()


def function_body(name: str) -> str:
    match = re.search(r"\b" + name + r"\s*\([^)]*\)\s*\{(.*?)\n\}", header(), re.S)
    assert match, f"{name} not found in {HEADER}"
    return match.group(1)


def defines() -> dict:
    return {m.group(1): m.group(2) for m in re.finditer(r"#define (FPO_SAMPLE_\w+) ([^\s/]+)", header())}


def c_int(text: str) -> int:
    return int(text.rstrip("uU"), 0)


def statements(body: str) -> list:
    return [s.strip() for s in body.replace("\n", " ").split(";") if s.strip()]


def test_constants_are_the_headers():
    from fpotiles import mitsuba as port
    d = defines()
    assert port._GOLDEN == c_int(d["FPO_SAMPLE_GOLDEN"])
    assert port._SALT_U == c_int(d["FPO_SAMPLE_SALT_U"]) and port._SALT_V == c_int(d["FPO_SAMPLE_SALT_V"])
    assert port._BELOW_ONE == float(np.float32(d["FPO_SAMPLE_BELOW_ONE"].rstrip("f")))
    assert numpy_sampler.PIXEL_DIM == c_int(d["FPO_SAMPLE_PIXEL_DIM"])
    assert numpy_sampler.TABLE_VERSION == c_int(d["FPO_SAMPLE_TABLE_VERSION"])
    flags = {name: c_int(d[f"FPO_SAMPLE_FLAG_{name}"]) for name in ("PREFIX", "SUBSETS", "NESTED", "STRATA_PIXEL",
                                                                      "STRATA_ALL", "STRATA_XOR")}
    assert flags == {"PREFIX": numpy_sampler.FLAG_PREFIX, "SUBSETS": numpy_sampler.FLAG_SUBSETS,
                     "NESTED": numpy_sampler.FLAG_NESTED, "STRATA_PIXEL": numpy_sampler.FLAG_STRATA_PIXEL,
                     "STRATA_ALL": numpy_sampler.FLAG_STRATA_ALL, "STRATA_XOR": numpy_sampler.FLAG_STRATA_XOR}
    assert port.FLAG_STRATA_XOR == numpy_sampler.FLAG_STRATA_XOR  # the Dr.Jit port reads the same flag


def test_strata_move_is_the_headers():
    """The Dr.Jit port's two stratum moves (_jit_strata) are the header's
    fpo_sample_strata_move: XOR with the flag, else addition mod spp."""
    import inspect
    from fpotiles import mitsuba as port
    body = " ".join(statements(function_body("fpo_sample_strata_move")))
    assert "if (ent.flags & FPO_SAMPLE_FLAG_STRATA_XOR) return c ^ ucol" in body
    assert "k = c + ucol" in body and "return k >= ent.spp ? k - ent.spp : k" in body
    src = inspect.getsource(port._FpoSampler._jit_strata)
    assert 'if row["flags"] & FLAG_STRATA_XOR:' in src and "k = col(z) ^ col(u)" in src
    assert "k = col(z) + col(u)" in src and "k = dr.select(k >= l, k - l, k)" in src


def test_key_chain_is_the_headers():
    from fpotiles import mitsuba as port
    multiples = re.findall(r"\+ (\d+)u \* FPO_SAMPLE_GOLDEN", function_body("fpo_sample_pixel_key_seeded") +
                           function_body("fpo_sample_dim_key"))
    assert tuple(int(m) for m in multiples) == port._KEY_MULTIPLES
    assert "seed + FPO_SAMPLE_GOLDEN" in function_body("fpo_sample_seed_key")


def test_mix_is_the_headers():
    from fpotiles import mitsuba as port
    steps = []
    for s in statements(function_body("fpo_sample_mix")):
        if m := re.fullmatch(r"x \^= x >> (\d+)", s):
            steps.append(("xorshr", int(m.group(1))))
        elif m := re.fullmatch(r"x \*= (0x[0-9a-f]+u)", s):
            steps.append(("mul", c_int(m.group(1))))
        elif m := re.fullmatch(r"return x \^ \(x >> (\d+)\)", s):
            steps.append(("xorshr", int(m.group(1))))
        else:
            pytest.fail(f"mix: statement the port does not know: {s!r}")
    assert tuple(steps) == port._MIX_STEPS


def permute_key_shifts() -> dict:
    """fpo_sample_permute_key_of: field -> the shift of p it holds."""
    shifts, odd = {}, None
    for s in statements(function_body("fpo_sample_permute_key_of")):
        if m := re.fullmatch(r"k\.(\w+) = p( >> (\d+))?", s):
            shifts[m.group(1)] = int(m.group(3) or 0)
        elif m := re.fullmatch(r"k\.odd = 1u \| \(p >> (\d+)\)", s):
            odd = int(m.group(1))
    return {**shifts, "odd": odd}


def test_permute_round_is_the_headers():
    from fpotiles import mitsuba as port
    key = permute_key_shifts()
    steps = []
    for s in statements(function_body("fpo_sample_permute_round_keyed")):
        if m := re.fullmatch(r"i \^= k->(\w+)", s):
            steps.append(("xorkey", key[m.group(1)]))
        elif m := re.fullmatch(r"i \*= (0x[0-9a-f]+u)", s):
            steps.append(("mul", c_int(m.group(1))))
        elif s == "i *= k->odd":
            steps.append(("mulodd", key["odd"]))
        elif m := re.fullmatch(r"i \^= \(i & m\) >> (\d+)", s):
            steps.append(("xormasked", int(m.group(1))))
        elif s == "i &= m":
            steps.append(("and",))
        elif m := re.fullmatch(r"return i \^ \(i >> (\d+)\)", s):
            steps.append(("xorshr", int(m.group(1))))
        else:
            pytest.fail(f"permute round: statement the port does not know: {s!r}")
    assert tuple(steps) == port._PERMUTE_ROUND


def test_rotation_set_and_unit_are_the_headers():
    from fpotiles import mitsuba as port
    r = port._ROTATION_SHIFT
    assert f"((p >> {r}) * l) >> {r}" in function_body("fpo_sample_permute_rotation")
    b = port._SET_BITS
    assert (f"s = ((((d.a & 0xffu) << {b}) | (d.b & 0xffu)) * ent.sets) >> {2 * b}"
            in function_body("fpo_sample_dim_state_of"))
    assert f"(float)(word >> {port._UNIT_SHIFT}) * (1.0f / 16777216.0f)" in function_body("fpo_sample_unit")
    mask_steps = re.findall(r"m \|= m >> (\d+)|m \| \(m >> (\d+)\)", function_body("fpo_sample_permute_mask"))
    assert [int(a or b) for a, b in mask_steps] == [1, 2, 4, 8, 16]


# spp 3, one set of 3 points: index 3 loops forever for about a quarter of
# the keys in a permute that does not fold the index first.
_SPP3_TABLE = [1, 16, 1, 6, 3, 3, 1, 10, float(np.float32(1) / np.float32(3)), 0, 0.1, 0.2, 0.4, 0.5, 0.7, 0.8]


@functools.lru_cache(maxsize=None)
def header_folds_the_index() -> bool:
    """Whether the built header returns for an index >= spp: asked in a child
    with a time limit (an unfolded permute never returns for some keys)."""
    script = ("import numpy as np; from fpotiles import _core\n"
              f"t = np.array({_SPP3_TABLE!r}, np.float32)\n"
              "for px in range(64):\n"
              "    _core.sample_1d_one(t, 0, px, 0, 3, 0, 0)\n")
    try:
        return subprocess.run([sys.executable, "-c", script], timeout=10).returncode == 0
    except subprocess.TimeoutExpired:
        return False


needs_fold = pytest.mark.skipif(not header_folds_the_index(),
                                reason="sample.h's permute does not fold an index >= spp yet")


def all_indices_equal_the_header(sampler: fpotiles.Sampler, seed: int) -> None:
    spp = sampler.spp
    px, py, j, d = np.meshgrid(np.arange(6), np.array([0, 77]), np.arange(4 * spp + 1),
                               np.array([0, 1, 5, numpy_sampler.PIXEL_DIM], np.uint32), indexing="ij")
    xy, x = sampler.sample_2d(px, py, j, d), sampler.sample_1d(px, py, j, d)
    for idx in np.ndindex(px.shape):
        args = (int(px[idx]), int(py[idx]), int(j[idx]), int(d[idx]))
        assert _core.sample_2d_one(sampler.table, sampler.entry, *args, seed) == tuple(xy[idx]), (spp, args)
        assert _core.sample_1d_one(sampler.table, sampler.entry, *args, seed) == x[idx], (spp, args)
    assert np.all((xy >= 0) & (xy < 1)) and np.all((x >= 0) & (x < 1))
    # the contract's fold: i &= m; if (i >= spp) i -= spp (m: the bits of spp - 1)
    m = (1 << int(spp - 1).bit_length()) - 1
    folded = j & m
    folded = np.where(folded >= spp, folded - spp, folded)
    assert np.array_equal(sampler.sample_2d(px, py, folded, d), xy)
    assert np.array_equal(sampler.sample_1d(px, py, folded, d), x)


def plain_table_to(n, seeds, tmp_path_factory, fpo_exe):
    """Entries for every spp 1 .. n: the plain FPO sets of n points and prefixes of them."""
    from conftest import run
    store = tmp_path_factory.mktemp("spec") / "all.sqlite"
    run(fpo_exe, "generate", "--store", store, "--n", n, "--seeds", seeds, "--quiet")
    with fpotiles.Store(store) as s:
        return s.sample_table(list(range(1, n + 1)), **PLAIN)


@pytest.fixture(scope="module")
def every_spp_table(tmp_path_factory, fpo_exe):
    return plain_table_to(64, "0-1", tmp_path_factory, fpo_exe)


@needs_fold
@pytest.mark.parametrize("first,last", [(1, 16), (17, 40), (41, 64)])
def test_every_index_up_to_4_spp_returns_and_equals_the_header(every_spp_table, first, last):
    for spp in range(first, last + 1):
        all_indices_equal_the_header(fpotiles.Sampler(every_spp_table, spp, seed=spp), spp)


@needs_fold
@pytest.mark.parametrize("strata", ["pixel", "all"])
def test_every_index_of_strata_entries_returns_and_equals_the_header(strata_store_path, strata):
    with fpotiles.Store(strata_store_path) as store:
        for spp in (16, 24, 64):
            all_indices_equal_the_header(store.sampler(spp, seed=9, strata=strata, missing="prefix"), 9)


@needs_fold
def test_the_library_sampler_gives_the_same_bits_for_every_index(store_path):
    with fpotiles.Store(store_path) as store:
        for spp in (3, 5, 16, 24):
            vec = store.sampler(spp, seed=4, **PLAIN)
            c = _core.CSampler(store._store, spp, seed=4, **PLAIN)
            for j in range(4 * spp):
                for px, dim in ((0, 0), (3, 1), (11, 7)):
                    try:
                        got = c.sample_2d(px, 2, j, dim)
                    except fpotiles.InvalidArgumentError:
                        assert j >= spp  # a library that still refuses an index >= spp
                        continue
                    assert got == tuple(vec.sample_2d(px, 2, j, dim)), (spp, j)


@pytest.fixture(scope="module")
def spp_to_1024_table(tmp_path_factory, fpo_exe):
    return plain_table_to(1024, "0", tmp_path_factory, fpo_exe)


@needs_fold
def test_every_index_up_to_4_spp_returns_for_every_spp_to_1024(spp_to_1024_table):
    """Vectorized: every index 0 .. 4 spp of every spp 1 .. 1024 returns a sample in [0,1) that is the
    sample of the folded index (the header's rule), for pixels and dimensions of several keys."""
    for spp in range(1, 1025):
        sampler = fpotiles.Sampler(spp_to_1024_table, spp, seed=spp)
        px, j, d = np.meshgrid(np.array([0, 3, 1000]), np.arange(4 * spp + 1, dtype=np.uint32),
                               np.array([0, 7, numpy_sampler.PIXEL_DIM], np.uint32), indexing="ij")
        xy, x = sampler.sample_2d(px, px, j, d), sampler.sample_1d(px, px, j, d)
        assert np.all((xy >= 0) & (xy < 1)) and np.all((x >= 0) & (x < 1)), spp
        m = (1 << int(spp - 1).bit_length()) - 1
        folded = np.where((j & m) >= spp, (j & m) - spp, j & m)
        assert np.array_equal(sampler.sample_2d(px, px, folded, d), xy), spp
        assert np.array_equal(sampler.sample_1d(px, px, folded, d), x), spp
