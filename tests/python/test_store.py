# SPDX-License-Identifier: MIT
"""fpotiles.Store: lookups equal the C API's points bit for bit, arrays are
read-only views without copies, and failures carry the library's codes."""
from __future__ import annotations

import pathlib
import shutil
import sqlite3

import numpy as np
import pytest

import fpotiles
import fpotiles._errors
from conftest import run


def c_api_points(dump_exe: pathlib.Path, store: pathlib.Path, n: int, seed_index: int, k: int,
                 method: str | None = None) -> np.ndarray:
    args = [dump_exe, store, n, seed_index, k] + ([method] if method else [])
    rows = [line.split() for line in run(*args).splitlines()]
    return np.array([[float.fromhex(x), float.fromhex(y)] for x, y in rows])


@pytest.mark.parametrize("n,seed_index,k,method", [
    (16, 0, 1, None), (16, 1, 1, None), (64, 0, 1, None), (256, 1, 1, "fpo-global"),
    (64, 0, 4, None), (64, 1, 4, None), (64, 0, 1, "random"),
])
def test_find_equals_c_api_bit_for_bit(store_path, dump_exe, n, seed_index, k, method):
    with fpotiles.Store(store_path) as store:
        points = store.find(n, seed_index, k, method)
    expected = c_api_points(dump_exe, store_path, n, seed_index, k, method)
    assert points.shape == (n, 2) and points.dtype == np.float64
    assert points.tobytes() == expected.tobytes()


def test_find_equals_fpo_export(store_path, fpo_exe):
    """`fpo export` prints 17 significant digits: lossless, so equal as floats."""
    with fpotiles.Store(store_path) as store:
        points = store.find(64, 1)
        seed = store.lookup(64, 1).stored_seed
    text = run(fpo_exe, "export", "--store", store_path, "--n", 64, "--stored-seed", seed)
    exported = np.array([[float(v) for v in line.split()] for line in text.splitlines()])
    assert np.array_equal(points, exported)


def test_arrays_are_read_only_views_without_copy(store_path):
    store = fpotiles.Store(store_path)
    a = store.find(256)
    b = store.find(256)  # a cache hit: the same decoded set
    assert not a.flags.writeable and not a.flags.owndata
    assert np.shares_memory(a, b)
    with pytest.raises(ValueError):
        a[0, 0] = 0.5
    store.close()
    assert a.shape == (256, 2) and np.all((a >= 0) & (a < 1))  # still valid after close


def test_lookup_metadata_and_subsets(store_path, dump_exe):
    with fpotiles.Store(store_path) as store:
        plain = store.lookup(64, 0)
        split = store.lookup(64, 0, subset_count=4)
    assert plain.subset_count == 1 and plain.permutation is None and plain.partition_method == ""
    assert split.subset_count == 4 and split.method == plain.method == "fpo-global"
    assert split.stored_seed == plain.stored_seed and split.set_id == plain.set_id and len(split) == 64
    perm = split.permutation
    assert perm.dtype == np.uint32 and sorted(perm.tolist()) == list(range(64))
    assert np.array_equal(split.points, plain.points[perm])


def test_catalog_count_nearest(store_path):
    with fpotiles.Store(store_path) as store:
        catalog = store.catalog()
        assert ("fpo-global", 64, 4, 2) in [(e.method, e.n, e.subset_count, e.seed_count) for e in catalog]
        assert ("random", 64, 1, 1, ()) in catalog
        split = [e for e in catalog if e.subset_count == 4][0]
        assert split.partition_methods and all(m in ("greedy", "refined") for m in split.partition_methods)
        assert store.count(64) == 2 and store.count(64, "random") == 1 and store.count(100) == 0
        assert store.nearest(100) == (64, 256)
        assert store.nearest(16) == (0, 64)
        assert store.nearest(64, "random") == (0, 0)
        assert store.schema_version() == fpotiles.STORE_SCHEMA_VERSION


def test_nearest_above_substitutes_the_next_stored_n(store_path):
    with fpotiles.Store(store_path) as store:
        assert store.find(100, nearest_above=True).shape == (256, 2)
        with pytest.raises(fpotiles.NotFoundError):
            store.find(300, nearest_above=True)


def test_lookup_errors_carry_code_and_message(store_path):
    with fpotiles.Store(store_path) as store:
        with pytest.raises(fpotiles.NotFoundError) as missing:
            store.find(100)
        assert missing.value.code == 1 and "64 below, 256 above" in missing.value.message
        with pytest.raises(fpotiles.NotFoundError) as seed:
            store.find(64, seed_index=2)
        assert seed.value.code == 1
        with pytest.raises(fpotiles.PartitionNotFoundError) as part:
            store.find(64, subset_count=8)
        assert part.value.code == 10 and "k = 4" in part.value.message
        with pytest.raises(fpotiles.Error) as bad_n:
            store.find(1)
        assert bad_n.value.code in (1, 2)
        with pytest.raises(fpotiles.InvalidArgumentError):
            store.find(-1)
        with pytest.raises(TypeError):
            store.find(64.0)
    with pytest.raises(fpotiles.InvalidHandleError) as closed:
        store.count(64)
    assert closed.value.code == 3 and isinstance(closed.value, fpotiles.Error)


def test_open_errors(tmp_path, store_path):
    with pytest.raises(fpotiles.CannotOpenError) as missing:
        fpotiles.Store(tmp_path / "missing.sqlite")
    assert missing.value.code == 4 and "missing.sqlite" in missing.value.message

    text = tmp_path / "text.sqlite"
    text.write_text("not a database\n" * 100)
    with pytest.raises(fpotiles.NotAStoreError) as not_store:
        fpotiles.Store(text)
    assert not_store.value.code == 5

    newer = tmp_path / "newer.sqlite"
    shutil.copy(store_path, newer)
    with sqlite3.connect(newer) as db:
        db.execute("pragma user_version = 99")
    with pytest.raises(fpotiles.UnsupportedVersionError) as version:
        fpotiles.Store(newer)
    assert version.value.code == 6

    truncated = tmp_path / "truncated.sqlite"
    truncated.write_bytes(store_path.read_bytes()[:8192])
    with pytest.raises(fpotiles.CorruptError) as corrupt:
        fpotiles.Store(truncated)
    assert corrupt.value.code == 7
    assert store_path.stat().st_size > 8192


def test_empty_and_memory_paths_are_invalid_arguments(tmp_path, monkeypatch):
    # SQLite's temporary ("") and in-memory (":memory:") databases hold no
    # store; the library itself refuses them, so the binding does too.
    for bad in ("", ":memory:"):
        with pytest.raises(fpotiles.InvalidArgumentError) as refused:
            fpotiles.Store(bad)
        assert refused.value.code == 2 and "\n" not in refused.value.message
    # "file::memory:" is a file name like any other: here a missing file.
    monkeypatch.chdir(tmp_path)
    with pytest.raises(fpotiles.CannotOpenError):
        fpotiles.Store("file::memory:")
    assert not (tmp_path / "file::memory:").exists()


def test_measure_equals_fpo_stats(store_path, fpo_exe, tmp_path):
    with fpotiles.Store(store_path) as store:
        for points in (store.find(64), store.find(256, 1), store.find(64, method="random")):
            q = fpotiles.measure(points)
            file = tmp_path / "points.txt"
            np.savetxt(file, points, fmt="%.17g")
            fields = dict(line.split() for line in run(fpo_exe, "stats", "--points", file).splitlines())
            assert int(fields["n"]) == len(points)
            for name in ("d_min", "d_avg", "d_max"):
                assert getattr(q, name) == float(fields[name]), name
            assert abs(q.delta_min - float(fields["delta_min"])) <= 5e-7
            assert abs(q.delta_avg - float(fields["delta_avg"])) <= 5e-7
            assert q.delta_min == q.d_min / q.d_max


def test_measure_against_brute_force():
    rng = np.random.default_rng(7)
    points = rng.random((300, 2))
    d = np.abs(points[:, None, :] - points[None, :, :])
    d = np.minimum(d, 1 - d)
    dist = np.sqrt((d ** 2).sum(-1))
    np.fill_diagonal(dist, np.inf)
    q = fpotiles.measure(points)
    assert q.d_min == dist.min()
    assert q.d_avg == pytest.approx(dist.min(1).mean(), rel=1e-14)
    assert q.d_max == fpotiles.d_max(300)


def test_measure_errors():
    with pytest.raises(fpotiles.InvalidArgumentError) as outside:
        fpotiles.measure([[0.1, 0.2], [1.0, 0.5]])
    assert outside.value.code == 2
    with pytest.raises(fpotiles.InvalidArgumentError):
        fpotiles.measure([[0.1, 0.2]])
    with pytest.raises(fpotiles.InvalidArgumentError):
        fpotiles.measure([[0.1, np.nan], [0.2, 0.3]])
    with pytest.raises(fpotiles.InvalidArgumentError):
        fpotiles.measure(np.zeros((4, 3)))


def test_help_is_readable():
    assert "numpy" in fpotiles.__doc__
    for item in (fpotiles.Store, fpotiles.Store.find, fpotiles.measure, fpotiles.Error):
        assert item.__doc__ and len(item.__doc__) > 40
    assert fpotiles.version() == fpotiles.__version__


def test_fpo_export_npy_is_the_set(store_path, fpo_exe, tmp_path):
    with fpotiles.Store(store_path) as store:
        plain = store.lookup(64, 1)
        split = store.find(64, 1, subset_count=4)
    out = tmp_path / "set.npy"
    run(fpo_exe, "export", "--store", store_path, "--n", 64, "--stored-seed", plain.stored_seed, "--format", "npy", "--out", out)
    loaded = np.load(out)
    assert loaded.dtype == np.float64 and loaded.shape == (64, 2)
    assert loaded.tobytes() == np.asarray(plain.points).tobytes()

    run(fpo_exe, "export", "--store", store_path, "--n", 64, "--stored-seed", plain.stored_seed, "--subsets", 4,
        "--subset", 3, "--format", "npy", "--out", out)
    assert np.load(out).tobytes() == split[48:64].tobytes()


def test_fpo_export_npy_errors_leave_no_file(store_path, fpo_exe, tmp_path):
    import subprocess
    out = tmp_path / "missing.npy"
    done = subprocess.run([str(fpo_exe), "export", "--store", str(store_path), "--n", "64", "--stored-seed", "9",
                           "--format", "npy", "--out", str(out)], capture_output=True, text=True)
    assert done.returncode == 2 and "no set" in done.stderr and not out.exists()
    done = subprocess.run([str(fpo_exe), "export", "--store", str(store_path), "--n", "64", "--stored-seed", "0",
                           "--format", "npy"], capture_output=True, text=True)
    assert done.returncode == 2 and "--out" in done.stderr and done.stdout == ""


def test_nested_orders(nested_store_path, fpo_exe):
    with fpotiles.Store(nested_store_path) as store:
        plain = store.lookup(64, 1)
        nested = store.lookup(64, 1, nested=True)
        assert nested.order_method == "greedy" and plain.order_method == ""
        assert nested.stored_seed == plain.stored_seed and nested.set_id == plain.set_id
        points = store.find(64, 1, nested=True, order_method="greedy")
        assert points.tobytes() == np.asarray(nested.points).tobytes()
        # the same points, reordered
        assert sorted(map(tuple, points)) == sorted(map(tuple, plain.points))
        assert not np.array_equal(points, plain.points)
        # nearest_above serves a missing n by a larger nested set's prefix
        assert store.find(40, nested=True, nearest_above=True).shape == (64, 2)
        with pytest.raises(fpotiles.OrderNotFoundError) as none:
            store.find(256, nested=True)
        assert none.value.code == 12 and isinstance(none.value, LookupError)
        with pytest.raises(fpotiles.OrderNotFoundError):
            store.find(64, nested=True, order_method="halving")
        with pytest.raises(fpotiles.InvalidArgumentError):
            store.find(64, subset_count=4, nested=True)
    text = run(fpo_exe, "export", "--store", nested_store_path, "--n", 64, "--stored-seed", plain.stored_seed, "--progressive")
    exported = np.array([[float(v) for v in line.split()] for line in text.splitlines()])
    assert np.array_equal(points, exported)


def test_order_not_found_error_is_exported():
    assert "OrderNotFoundError" in fpotiles.__all__
    assert issubclass(fpotiles.OrderNotFoundError, fpotiles.Error)
    assert fpotiles._errors.error_for(12, "x").__class__ is fpotiles.OrderNotFoundError


def test_default_store_path_order(store_path, tmp_path, monkeypatch):
    """$FPO_STORE first (that path alone), then the store bundled in the
    package, then the runtime's default."""
    monkeypatch.setenv("FPO_STORE", str(store_path))
    assert fpotiles.default_store_path() == str(store_path)
    with fpotiles.Store() as store:
        assert store.path == str(store_path) and store.count(64) == 2
    monkeypatch.setenv("FPO_STORE", str(tmp_path / "missing.fpo"))
    with pytest.raises(fpotiles.CannotOpenError):
        fpotiles.Store()  # no fallback when $FPO_STORE is set
    monkeypatch.delenv("FPO_STORE")
    bundled = tmp_path / "data" / "default-store.fpo"
    bundled.parent.mkdir()
    shutil.copy(store_path, bundled)
    monkeypatch.setattr(fpotiles, "_BUNDLED_STORE", bundled)
    assert fpotiles.default_store_path() == str(bundled)
    with fpotiles.Store(None) as store:
        assert store.count(16) == 2
    monkeypatch.setattr(fpotiles, "_BUNDLED_STORE", tmp_path / "none.fpo")
    assert fpotiles.default_store_path() == fpotiles._core.c_default_store_path()
    if fpotiles.default_store_path() is None:
        with pytest.raises(fpotiles.NotFoundError, match="no default store"):
            fpotiles.Store()


def test_sampler_defaults_are_the_runtimes():
    """Store.sampler() without options, on the default store, is fpo_sampler_options_init's sampler."""
    d = fpotiles.SAMPLER_DEFAULTS
    assert d["missing"] in d["missing_names"] and d["strata"] in d["strata_names"]
    with fpotiles.Store() as store:
        default = store.sampler(16)
        c = fpotiles._core.CSampler(store._store, 16)
        assert default.info == c.info() and default.spp == c.info()["spp"]
        explicit = store.sampler(16, seed=d["seed"], subset_count=d["subset_count"], seed_count=d["seed_count"],
                                 method=d["method"], missing=d["missing"], strata=d["strata"])
        assert np.array_equal(explicit.table, default.table)


def test_renamed_names_keep_their_old_names_with_a_warning(store_path):
    # One meaning per word: subset_count (was k / subsets), stored_seed (was
    # seed), seed_count (was seeds). Each old name still works for one
    # release and warns, naming the new one.
    with fpotiles.Store(store_path) as store:
        new = store.lookup(64, 1, subset_count=4)
        with pytest.warns(DeprecationWarning, match="use subset_count"):
            old = store.lookup(64, 1, k=4)
        assert old.set_id == new.set_id and old.subset_count == 4
        with pytest.warns(DeprecationWarning, match="use subset_count"):
            assert np.array_equal(store.find(64, 1, k=4), store.find(64, 1, subset_count=4))
        with pytest.raises(fpotiles.InvalidArgumentError):
            store.find(64, 1, subset_count=4, k=4)
        with pytest.warns(DeprecationWarning, match="use PointSet.stored_seed"):
            assert new.seed == new.stored_seed
        with pytest.warns(DeprecationWarning, match="use PointSet.subset_count"):
            assert new.subsets == new.subset_count == 4
        entry = [e for e in store.catalog() if e.subset_count == 4][0]
        with pytest.warns(DeprecationWarning, match="use CatalogEntry.subset_count"):
            assert entry.k == entry.subset_count
        with pytest.warns(DeprecationWarning, match="use CatalogEntry.seed_count"):
            assert entry.seeds == entry.seed_count == 2
        table = store.sample_table(16, subset_count=4, seed_count=1, strata="none", missing="prefix")
        with pytest.warns(DeprecationWarning, match="use seed_count"):
            with pytest.warns(DeprecationWarning, match="use subset_count"):
                old_table = store.sample_table(16, k=4, seeds=1, strata="none", missing="prefix")
        assert np.array_equal(table, old_table)
        sampler = store.sampler(16, subset_count=4, strata="none", missing="prefix")
        with pytest.warns(DeprecationWarning, match="use subset_count"):
            old_sampler = store.sampler(16, k=4, strata="none", missing="prefix")
        assert np.array_equal(sampler.table, old_sampler.table)
        assert sampler.info["subset_count"] == 4
        with pytest.warns(DeprecationWarning, match="'subset_count'"):
            assert sampler.info["k"] == 4
    with pytest.warns(DeprecationWarning, match="'seed_count'"):
        assert fpotiles.SAMPLER_DEFAULTS["seeds"] == fpotiles.SAMPLER_DEFAULTS["seed_count"]
