# SPDX-License-Identifier: MIT
"""Fixtures of the fpotiles tests: the build's executables and one small store.

scripts/test-python runs these with FPO_BUILD_DIR set to the CMake build tree
(for `fpo` and `fpo_dump_set`); fpotiles itself comes from the venv.
"""
from __future__ import annotations

import os
import pathlib
import subprocess

import pytest


def _build_dir() -> pathlib.Path:
    build = os.environ.get("FPO_BUILD_DIR")
    if not build:
        pytest.exit("FPO_BUILD_DIR is not set (run scripts/test-python)", returncode=2)
    return pathlib.Path(build)


@pytest.fixture(scope="session")
def fpo_exe() -> pathlib.Path:
    exe = _build_dir() / "generator" / "fpo"
    assert exe.is_file(), f"{exe} is missing: build the generator first"
    return exe


@pytest.fixture(scope="session")
def dump_exe() -> pathlib.Path:
    exe = _build_dir() / "tests" / "python" / "fpo_dump_set"
    assert exe.is_file(), f"{exe} is missing: build with -DFPO_BUILD_TESTS=ON"
    return exe


def run(*args: object) -> str:
    """Runs a command, returns its stdout; fails the test with its stderr."""
    done = subprocess.run([str(a) for a in args], capture_output=True, text=True)
    assert done.returncode == 0, f"{args[0]} failed ({done.returncode}): {done.stderr.strip()}"
    return done.stdout


@pytest.fixture(scope="session")
def store_path(tmp_path_factory: pytest.TempPathFactory, fpo_exe: pathlib.Path) -> pathlib.Path:
    """n = 16, 64, 256 with seeds 0-1 (fpo-global), 64 split into k = 4,
    and one random set of n = 64: a second method."""
    path = tmp_path_factory.mktemp("store") / "small.sqlite"
    run(fpo_exe, "generate", "--store", path, "--n", "16,64,256", "--seeds", "0-1", "--quiet")
    run(fpo_exe, "generate", "--store", path, "--n", "64", "--seeds", "5", "--method", "random", "--quiet")
    run(fpo_exe, "partition", "--store", path, "--n", "64", "--subsets", "4")
    return path


@pytest.fixture(scope="session")
def strata_store_path(tmp_path_factory: pytest.TempPathFactory, fpo_exe: pathlib.Path) -> pathlib.Path:
    """n-rooks sets (fpo-nrooks) of n = 16 and 64 (seeds 0-1) and 24 (seed 0),
    base-2 net sets (fpo-net, served with the XOR shift when named) of
    n = 16 and 64 (seeds 0-1), and plain FPO sets of n = 16 (not n-rooks)."""
    path = tmp_path_factory.mktemp("strata") / "strata.sqlite"
    run(fpo_exe, "generate", "--store", path, "--n", "16,64", "--seeds", "0-1", "--method", "fpo-nrooks", "--quiet")
    run(fpo_exe, "generate", "--store", path, "--n", "24", "--seeds", "0", "--method", "fpo-nrooks", "--quiet")
    run(fpo_exe, "generate", "--store", path, "--n", "16,64", "--seeds", "0-1", "--method", "fpo-net", "--quiet")
    run(fpo_exe, "generate", "--store", path, "--n", "16", "--seeds", "0", "--quiet")
    return path


@pytest.fixture(scope="session")
def nested_store_path(tmp_path_factory: pytest.TempPathFactory, fpo_exe: pathlib.Path) -> pathlib.Path:
    """n = 64 and 256 (seeds 0-1), the 64-point sets with a greedy nested order."""
    path = tmp_path_factory.mktemp("nested") / "nested.sqlite"
    run(fpo_exe, "generate", "--store", path, "--n", "64,256", "--seeds", "0-1", "--quiet")
    run(fpo_exe, "order", "--store", path, "--n", "64", "--quiet")
    return path
