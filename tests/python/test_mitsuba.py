# SPDX-License-Identifier: MIT
"""fpotiles.mitsuba: the `fpo` Mitsuba 3 sampler gives the library's samples
(llvm_ad_rgb, traced; scalar_rgb) and renders the Cornell box unbiased with
less error than `independent`. Skipped, with the reason, where the Mitsuba
wheel or Dr.Jit's LLVM backend is not available."""
from __future__ import annotations

import os

import numpy as np
import pytest

import fpotiles

mi = pytest.importorskip("mitsuba", reason="the mitsuba wheel is not installed (pip install mitsuba)")
dr = pytest.importorskip("drjit", reason="drjit is not installed")

import fpotiles.mitsuba as fm  # noqa: E402


def use_variant(name: str) -> None:
    if name.startswith("llvm_") and os.environ.get("FPO_SKIP_LLVM"):
        pytest.skip(f"Mitsuba variant {name} unavailable: {os.environ['FPO_SKIP_LLVM']}")
    try:
        mi.set_variant(name)
        mi.Float(1.0) + 1.0  # the LLVM backend initializes lazily
    except Exception as e:  # ImportError when libLLVM is missing or too old
        pytest.skip(f"Mitsuba variant {name} unavailable: {str(e).splitlines()[0]} "
                    f"(DRJIT_LIBLLVM_PATH={os.environ.get('DRJIT_LIBLLVM_PATH', 'unset')})")
    fm.register()


# The options these tests pin (the runtime's defaults may serve other sets).
PLAIN = {"strata": "none", "missing_spp": "prefix"}


def make_sampler(props_dict: dict):
    """An `fpo` sampler of the current variant, as mi.load_dict would make it."""
    return mi.load_dict({"type": "fpo", **props_dict})


@pytest.fixture
def llvm():
    use_variant("llvm_ad_rgb")


@pytest.fixture
def scalar():
    use_variant("scalar_rgb")


def test_llvm_lanes_are_the_library_samples(llvm, store_path):
    spp, width, height, seed, render_seed = 24, 5, 3, 4, 2  # 24: a prefix entry, cycle walking
    sampler = make_sampler({"store": str(store_path), "sample_count": spp, "seed": seed, "width": width,
                            "samples_per_pass": spp, **PLAIN})
    lanes = width * height * spp
    sampler.seed(render_seed, lanes)
    calls = [sampler.next_2d(), sampler.next_1d(), sampler.next_2d(), sampler.next_1d()]
    sampler.seed(render_seed, 1)  # Mitsuba seeds once more, with one lane, after a render
    again = sampler.next_2d()
    lane = np.arange(lanes)
    pixel, j = lane // spp, lane % spp
    with fpotiles.Store(store_path) as store:
        ref = store.sampler(spp, seed=seed + render_seed, strata="none", missing="prefix")
    for dim, got in enumerate(calls):
        if dim % 2 == 0:
            want = ref.sample_2d(pixel % width, pixel // width, j, dim)
            assert np.array_equal(np.array(got.x), want[:, 0]) and np.array_equal(np.array(got.y), want[:, 1])
        else:
            assert np.array_equal(np.array(got), ref.sample_1d(pixel % width, pixel // width, j, dim))
    assert dr.width(again) == 1 and np.array(again.x)[0] == ref.sample_2d(0, 0, 0, 0)[0]


def test_llvm_passes(llvm, store_path):
    spp, per_pass = 16, 4
    sampler = make_sampler({"store": str(store_path), "sample_count": spp, "samples_per_pass": per_pass, **PLAIN})
    pixels = 6
    sampler.seed(0, pixels * per_pass)
    lane = np.arange(pixels * per_pass)
    with fpotiles.Store(store_path) as store:
        ref = store.sampler(spp, strata="none", missing="prefix")
    for p in range(spp // per_pass):
        got = sampler.next_2d()
        want = ref.sample_2d(lane // per_pass, 0, p * per_pass + lane % per_pass, 0)
        assert np.array_equal(np.array(got.x), want[:, 0])
        sampler.advance()


def test_scalar_calls_are_the_library_samples(scalar, store_path):
    spp = 16
    sampler = make_sampler({"store": str(store_path), "sample_count": spp, "seed": 3, **PLAIN})
    with fpotiles.Store(store_path) as store:
        ref = store.sampler(spp, seed=3, strata="none", missing="prefix")
    for pixel_seed in (0, 7, 123456):
        sampler.seed(pixel_seed)
        for j in range(spp):
            a, b = sampler.next_2d(), sampler.next_1d()
            assert (a[0], a[1]) == tuple(ref.sample_2d(pixel_seed, 0, j, 0))
            assert b == ref.sample_1d(pixel_seed, 0, j, 1)
            sampler.advance()


@pytest.mark.parametrize("strata", ["pixel", "all"])
def test_llvm_strata_lanes_are_the_library_samples(llvm, strata_store_path, strata):
    """With strata the first call (Mitsuba's film position) is the pixel dimension."""
    from fpotiles.sampler import PIXEL_DIM
    spp, width, height, seed, render_seed = 24, 5, 3, 4, 2  # 24: cycle walking
    sampler = make_sampler({"store": str(strata_store_path), "sample_count": spp, "seed": seed, "width": width,
                            "strata": strata, "samples_per_pass": spp})
    lanes = width * height * spp
    sampler.seed(render_seed, lanes)
    calls = [sampler.next_2d(), sampler.next_1d(), sampler.next_2d(), sampler.next_2d()]
    lane = np.arange(lanes)
    pixel, j = lane // spp, lane % spp
    with fpotiles.Store(strata_store_path) as store:
        ref = store.sampler(spp, seed=seed + render_seed, strata=strata)
    for dim, got in zip([PIXEL_DIM, 0, 1, 2], calls):
        if dim == 0:
            assert np.array_equal(np.array(got), ref.sample_1d(pixel % width, pixel // width, j, dim))
            continue
        want = ref.sample_2d(pixel % width, pixel // width, j, dim)
        assert np.array_equal(np.array(got.x), want[:, 0]) and np.array_equal(np.array(got.y), want[:, 1]), dim
    film = np.stack([np.array(calls[0].x), np.array(calls[0].y)], axis=1).reshape(width * height, spp, 2)
    strata_of = np.floor(film.astype(np.float64) * spp)
    assert (np.sort(strata_of, axis=1) == np.arange(spp)[:, None]).all()  # n-rooks film positions per pixel


def test_scalar_strata_calls_are_the_library_samples(scalar, strata_store_path):
    from fpotiles.sampler import PIXEL_DIM
    spp = 16
    sampler = make_sampler({"store": str(strata_store_path), "sample_count": spp, "seed": 3, "strata": "pixel"})
    with fpotiles.Store(strata_store_path) as store:
        ref = store.sampler(spp, seed=3, strata="pixel")
    for pixel_seed in (0, 7):
        sampler.seed(pixel_seed)
        for j in range(spp):
            a, b, c = sampler.next_2d(), sampler.next_1d(), sampler.next_2d()
            assert (a[0], a[1]) == tuple(ref.sample_2d(pixel_seed, 0, j, PIXEL_DIM))
            assert b == ref.sample_1d(pixel_seed, 0, j, 0)
            assert (c[0], c[1]) == tuple(ref.sample_2d(pixel_seed, 0, j, 1))
            sampler.advance()


def cornell(sampler: dict, size: int):
    scene = mi.cornell_box()
    scene["sensor"]["film"]["width"] = scene["sensor"]["film"]["height"] = size
    scene["sensor"]["film"]["rfilter"] = {"type": "box"}
    scene["integrator"] = {"type": "path", "max_depth": 6}
    scene["sensor"]["sampler"] = sampler
    return mi.load_dict(scene)


@pytest.mark.parametrize("strata", ["none", "all"])
def test_llvm_cornell_box_unbiased_and_better_than_independent(llvm, store_path, strata_store_path, strata):
    """64 x 64, 16 spp, 8 render seeds per sampler; reference: independent at 256 spp."""
    size, spp, seeds = 64, 16, range(8)
    ref = np.array(mi.render(cornell({"type": "independent", "sample_count": 256}, size), seed=1000))
    store = store_path if strata == "none" else strata_store_path
    samplers = {"fpo": {"type": "fpo", "store": str(store), "sample_count": spp, "width": size, "strata": strata,
                        "missing_spp": "prefix"},
                "independent": {"type": "independent", "sample_count": spp}}
    mean, se, mse = {}, {}, {}
    for name, props in samplers.items():
        scene = cornell(props, size)
        images = np.stack([np.array(mi.render(scene, seed=s)) for s in seeds])
        assert np.all(np.isfinite(images))
        means = images.mean(axis=(1, 2, 3))
        mean[name] = float(means.mean())
        # The spread of the seeds' image means: per-pixel (img - ref)^2 sums
        # underestimate it, the light's edge pixels being heavy-tailed.
        se[name] = float(means.std(ddof=1) / np.sqrt(len(means)))
        mse[name] = float(((images - ref) ** 2).mean())
    assert abs(mean["fpo"] - mean["independent"]) <= 3 * np.hypot(se["fpo"], se["independent"]), (mean, se)
    assert mse["fpo"] < mse["independent"], mse


def test_scalar_cornell_box_renders(scalar, store_path):
    size, spp = 12, 4
    img = np.array(mi.render(cornell({"type": "fpo", "store": str(store_path), "sample_count": spp, **PLAIN}, size)))
    ind = np.array(mi.render(cornell({"type": "independent", "sample_count": 64}, size)))
    assert img.shape == ind.shape and np.all(np.isfinite(img))
    se = np.sqrt(((img - ind) ** 2).sum()) / img.size
    assert abs(img.mean() - ind.mean()) <= 4 * se
