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
@pytest.mark.parametrize("spp,method", [(24, None), (16, None), (16, "fpo-net")])  # 24: cycle walking; fpo-net: XOR
def test_llvm_strata_lanes_are_the_library_samples(llvm, strata_store_path, strata, spp, method):
    """With strata the first call (Mitsuba's film position) is the pixel dimension."""
    from fpotiles.sampler import FLAG_STRATA_XOR, PIXEL_DIM
    width, height, seed, render_seed = 5, 3, 4, 2
    props = {"store": str(strata_store_path), "sample_count": spp, "seed": seed, "width": width,
             "strata": strata, "samples_per_pass": spp}
    sampler = make_sampler({**props, "method": method} if method else props)
    lanes = width * height * spp
    sampler.seed(render_seed, lanes)
    calls = [sampler.next_2d(), sampler.next_1d(), sampler.next_2d(), sampler.next_2d()]
    lane = np.arange(lanes)
    pixel, j = lane // spp, lane % spp
    with fpotiles.Store(strata_store_path) as store:
        ref = store.sampler(spp, seed=seed + render_seed, strata=strata, method=method)
    assert bool(ref.flags & FLAG_STRATA_XOR) == (method == "fpo-net")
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


def cornell(sampler: dict, size: int, samples_per_pass: int | None = None):
    scene = mi.cornell_box()
    scene["sensor"]["film"]["width"] = scene["sensor"]["film"]["height"] = size
    scene["sensor"]["film"]["rfilter"] = {"type": "box"}
    scene["integrator"] = {"type": "path", "max_depth": 6}
    if samples_per_pass:
        scene["integrator"]["samples_per_pass"] = samples_per_pass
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


@pytest.mark.parametrize("spp", [3, 5, 16, 24])
def test_llvm_indices_past_spp_fold_like_the_header(llvm, store_path, spp):
    """Advancing past sample_count: index pass * spp + j is folded into
    [0, spp) exactly as sample.h's permute folds it."""
    from test_sample_spec import header_folds_the_index
    if not header_folds_the_index():
        pytest.skip("sample.h's permute does not fold an index >= spp yet")
    sampler = make_sampler({"store": str(store_path), "sample_count": spp, "samples_per_pass": spp, "seed": 1,
                            **PLAIN})
    pixels = 7
    sampler.seed(0, pixels * spp)
    lane = np.arange(pixels * spp)
    with fpotiles.Store(store_path) as store:
        ref = store.sampler(spp, seed=1, strata="none", missing="prefix")
    for p in range(4):
        got_2d, got_1d = sampler.next_2d(), sampler.next_1d()
        index = p * spp + lane % spp
        want = ref.sample_2d(lane // spp, 0, index, 0)
        assert np.array_equal(np.array(got_2d.x), want[:, 0]) and np.array_equal(np.array(got_2d.y), want[:, 1])
        assert np.array_equal(np.array(got_1d), ref.sample_1d(lane // spp, 0, index, 1))
        sampler.advance()


@pytest.mark.parametrize("props,words", [
    ({"sample_count": 0}, "sample_count"),
    ({"sample_count": 16, "seed": -1}, "seed"),
    ({"sample_count": 16, "strata": "rows"}, "strata"),
    ({"sample_count": 16, "missing_spp": "nearest"}, "missing"),
    ({"sample_count": 16, "method": "no-such-method", "strata": "none"}, "no-such-method"),
    ({"sample_count": 24, "missing_spp": "fail", "strata": "none"}, "24"),
    ({"sample_count": 16, "subset_count": 3, "strata": "none"}, "3"),
    ({"sample_count": 16, "width": -4}, "width"),
])
@pytest.mark.parametrize("variant", ["llvm_ad_rgb", "scalar_rgb"])
def test_bad_properties_raise_when_the_plugin_is_created(store_path, props, words, variant):
    use_variant(variant)
    with pytest.raises(Exception, match=words):
        make_sampler({"store": str(store_path), **props})


def test_property_k_is_the_deprecated_name_of_subset_count(llvm, store_path):
    new = make_sampler({"store": str(store_path), "sample_count": 16, "subset_count": 4, "strata": "none"})
    with pytest.warns(DeprecationWarning, match="use 'subset_count'"):
        old = make_sampler({"store": str(store_path), "sample_count": 16, "k": 4, "strata": "none"})
    assert old.sample_count() == new.sample_count() == 16
    with pytest.raises(Exception, match="subset_count only"):
        make_sampler({"store": str(store_path), "sample_count": 16, "k": 4, "subset_count": 4})


def test_bad_store_or_table_raises_when_the_plugin_is_created(llvm, store_path, tmp_path):
    with pytest.raises(Exception, match="missing.sqlite"):
        make_sampler({"store": str(tmp_path / "missing.sqlite"), "sample_count": 16})
    bad = tmp_path / "bad.bin"
    bad.write_bytes(b"\0" * 100)
    with pytest.raises(Exception, match="not a valid sample table"):
        make_sampler({"table": str(bad), "sample_count": 16})
    with pytest.raises(Exception, match="at most one"):
        make_sampler({"table": str(bad), "store": str(store_path), "sample_count": 16})
    with pytest.raises(Exception, match="need a 'store'"):
        make_sampler({"table": str(bad), "strata": "all", "sample_count": 16})


def test_without_store_or_table_the_default_store_serves(llvm, store_path, monkeypatch):
    monkeypatch.setenv("FPO_STORE", str(store_path))
    sampler = make_sampler({"sample_count": 16, "samples_per_pass": 16, **PLAIN})
    sampler.seed(0, 3 * 16)
    with fpotiles.Store(store_path) as store:
        ref = store.sampler(16, strata="none", missing="prefix")
    lane = np.arange(3 * 16)
    assert np.array_equal(np.array(sampler.next_2d().x), ref.sample_2d(lane // 16, 0, lane % 16, 0)[:, 0])


def test_round_up_reports_the_served_spp(llvm, store_path):
    if "round-up" not in fpotiles.SAMPLER_DEFAULTS["missing_names"]:
        pytest.skip("the runtime has no missing_spp round-up yet")
    sampler = make_sampler({"store": str(store_path), "sample_count": 24, "missing_spp": "round-up",
                            "strata": "none"})
    assert sampler.sample_count() == 64
    sampler.set_sample_count(100)
    assert sampler.sample_count() == 256


@pytest.mark.parametrize("strata", ["none", "all"])
def test_llvm_integrator_passes_give_the_one_pass_samples(llvm, store_path, strata_store_path, strata):
    """The integrator's samples_per_pass (set_samples_per_wavefront) is
    followed: 4 passes render the image of one pass, far below independent."""
    size, spp = 32, 16
    store = store_path if strata == "none" else strata_store_path
    fpo = {"type": "fpo", "store": str(store), "sample_count": spp, "width": size, "strata": strata,
           "missing_spp": "prefix"}
    ref = np.array(mi.render(cornell({"type": "independent", "sample_count": 256}, size), seed=1000))
    mse = {}
    for name, sampler, per_pass in (("one pass", fpo, None), ("4 passes", fpo, spp // 4),
                                    ("independent", {"type": "independent", "sample_count": spp}, None)):
        scene = cornell(sampler, size, per_pass)
        images = [np.array(mi.render(scene, seed=s)) for s in range(4)]
        mse[name] = float(np.mean([((img - ref) ** 2).mean() for img in images]))
        if name == "one pass":
            one = images
        elif name == "4 passes":
            for a, b in zip(one, images):
                assert np.allclose(a, b, rtol=1e-4, atol=1e-6)
    assert mse["4 passes"] < 0.7 * mse["independent"], mse
    assert abs(mse["4 passes"] - mse["one pass"]) <= 0.01 * mse["one pass"], mse
