# SPDX-License-Identifier: MIT
"""scripts/mitsuba-compare.py's screen-space measures without rendering: the
periodic Gaussian blur keeps a constant error and scales white noise by the
kernel's sum of squares, the radial spectrum of white noise is flat at its
variance, the reference's noise is subtracted from both; a single-frame
render keeps the cache key it always had, accumulated frames get their own;
`fpo:METHOD:keys` is the screen option."""
from __future__ import annotations

import argparse
import importlib.util
import pathlib

import numpy as np
import pytest

SCRIPT = pathlib.Path(__file__).resolve().parents[2] / "scripts" / "mitsuba-compare.py"


@pytest.fixture(scope="module")
def compare():
    spec = importlib.util.spec_from_file_location("mitsuba_compare", SCRIPT)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_blur_keeps_a_constant_and_scales_white_noise(compare):
    size = 64
    blurs = compare.Blurs(size, [1.0, 2.0])
    flat = blurs.measures(np.full((size, size, 3), 0.5), 0.0)
    assert flat["blur1"] == pytest.approx(0.25) and flat["blur2"] == pytest.approx(0.25)
    assert flat["spectrum"][0] == pytest.approx(0.25 * size * size) and max(map(abs, flat["spectrum"][1:])) < 1e-9
    noise = np.random.default_rng(1).normal(0.0, 1.0, (size, size, 3))
    white = blurs.measures(noise, 0.0)
    for sigma in (1.0, 2.0):
        k2 = blurs.square_sums[sigma]
        assert k2 < 0.1 and white[f"blur{sigma:g}"] == pytest.approx(k2, rel=0.25)
    assert np.mean(white["spectrum"][1:]) == pytest.approx(1.0, rel=0.05)
    assert len(white["spectrum"]) == blurs.bins == size // 2 + 1
    # The reference's white noise, subtracted: the same noise measures about zero.
    assert abs(blurs.measures(noise, 1.0)["blur1"]) < 0.25 * blurs.square_sums[1.0]
    assert abs(np.mean(blurs.measures(noise, 1.0)["spectrum"][1:])) < 0.05


def args_for(compare, **kw):
    base = dict(variant="llvm_ad_rgb", size=128, max_depth=6, ref_spp=8192, frames=1, samplers="",
                store="s.fpo", fpo_k=1, fpo_method="")
    return argparse.Namespace(**{**base, **kw})


def test_cache_keys(compare):
    props = {"type": "fpo", "sample_count": 4}
    one = compare.render_key(args_for(compare), props, 3, "salt", False)
    assert one == "llvm_ad_rgb|128|6|8192|" + '{"sample_count": 4, "type": "fpo"}' + "|3|salt"  # as before --frames
    eight = args_for(compare, frames=8)
    keys = {one, compare.render_key(eight, props, 3, "salt", False), compare.render_key(eight, props, 3, "salt", True)}
    assert len(keys) == 3


def test_screen_spec_and_frames_rows(compare):
    args = args_for(compare, frames=8, samplers="independent,fpo,fpo:fpo-net:keys,fpo:fpo-nrooks:pixel")
    assert compare.sampler_props(args, "fpo:fpo-net:keys", 4)["screen"] == "keys"
    assert "strata" not in compare.sampler_props(args, "fpo:fpo-net:keys+frames", 4)
    assert compare.sampler_props(args, "fpo:fpo-nrooks:pixel", 4)["strata"] == "pixel"
    assert compare.expand_samplers(args) == ["independent", "fpo", "fpo:fpo-net:keys", "fpo:fpo-net:keys+frames",
                                             "fpo:fpo-nrooks:pixel"]
    assert compare.expand_samplers(args_for(compare, samplers="fpo:fpo-net:keys")) == ["fpo:fpo-net:keys"]
