# SPDX-License-Identifier: MIT
"""What fpotiles promises on bad input: damaged stores raise fpotiles.Error
with the library's code (never UnicodeDecodeError or RuntimeError), close()
while another thread looks up is safe, a sampler cannot be reached through
the array it was given, arguments are never coerced, and a NUL inside a path
raises instead of truncating it."""
from __future__ import annotations

import pathlib
import shutil
import sqlite3
import subprocess
import sys
import textwrap

import numpy as np
import pytest

import fpotiles

CORRUPT = 7


def damaged_copy(store_path: pathlib.Path, tmp_path: pathlib.Path, name: str, *sql: str) -> pathlib.Path:
    path = tmp_path / name
    shutil.copy(store_path, path)
    db = sqlite3.connect(path)
    for statement in sql:
        db.execute(statement)
    db.commit()
    db.close()
    return path


def test_a_method_name_that_is_not_utf8_is_corrupt(store_path, tmp_path):
    path = damaged_copy(store_path, tmp_path, "method.sqlite",
                        "UPDATE point_set SET method = CAST(x'66706fff2d676c6f62616c' AS TEXT) WHERE n = 64 "
                        "AND method = 'random'")
    with fpotiles.Store(path) as store:
        with pytest.raises(fpotiles.CorruptError) as e:
            store.catalog()
        assert e.value.code == CORRUPT and "UTF-8" in e.value.message
        assert store.count(16) == 2  # the rest of the store still answers
        # a set of that method, looked up by another route
        for call in (lambda: store.lookup(64, method=None).method, lambda: store.find(64, subset_count=4)):
            call()


def test_a_view_with_byte_ff_raises_the_librarys_error(store_path, tmp_path):
    """SQLite's message quotes the byte: the message keeps it as an escape."""
    sql = b"CREATE VIEW set_quality AS \xff"
    path = damaged_copy(store_path, tmp_path, "view.sqlite", "PRAGMA writable_schema = ON",
                        f"UPDATE sqlite_master SET sql = CAST(x'{sql.hex()}' AS TEXT) "
                        "WHERE type = 'view' AND name = 'set_quality'")
    with pytest.raises(fpotiles.CorruptError) as e:
        fpotiles.Store(path)
    assert e.value.code == CORRUPT and "\\xff" in e.value.message


def test_close_while_other_threads_look_up(store_path):
    """Run in a child: the parent sees a crash as a signal, not as its own death.
    Without the cache every lookup decodes its set with the GIL released."""
    script = textwrap.dedent(f"""
        import threading, time, fpotiles
        for round in range(10):
            store = fpotiles.Store({str(store_path)!r}, cache_bytes=0)
            failures = []
            def reader():
                try:
                    while True:
                        store.find(256, 1)
                        store.lookup(64, 0, subset_count=4)
                        store.sampler(16, strata="none", missing="prefix")
                except fpotiles.InvalidHandleError:
                    pass
                except BaseException as e:
                    failures.append(repr(e))
            threads = [threading.Thread(target=reader) for _ in range(3)]
            for t in threads:
                t.start()
            time.sleep(0.02)
            store.close()
            for t in threads:
                t.join()
            assert store.closed and not failures, failures
        print("ok")
    """)
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=120)
    assert done.returncode == 0 and done.stdout.strip() == "ok", (done.returncode, done.stderr[-2000:])


def test_sampler_keeps_its_own_table(store_path):
    with fpotiles.Store(store_path) as store:
        table = np.array(store.sample_table(16, strata="none", missing="prefix"))  # writable
    assert table.flags.writeable
    sampler = fpotiles.Sampler(table, 16, seed=3)
    px, j = np.arange(64)[:, None], np.arange(16)
    before = sampler.sample_2d(px, 2, j, 1)
    table[4:] = 1e9  # offsets and points far outside the table
    assert np.array_equal(sampler.sample_2d(px, 2, j, 1), before)
    assert not sampler.table.flags.writeable
    with pytest.raises(ValueError):
        sampler.table[0] = 0


@pytest.mark.parametrize("spp", ["16", b"16", True, np.bool_(True), [16.9], 16.0, [16, "64"], None, [], [True]])
def test_sample_table_refuses_what_is_not_a_spp(store_path, spp):
    with fpotiles.Store(store_path) as store:
        with pytest.raises((TypeError, fpotiles.InvalidArgumentError)):
            store.sample_table(spp)


def test_sample_table_takes_ints_and_sequences_of_ints(store_path):
    with fpotiles.Store(store_path) as store:
        one = store.sample_table(16, strata="none", missing="prefix")
        assert np.array_equal(store.sample_table([16], strata="none", missing="prefix"), one)
        assert np.array_equal(store.sample_table(np.array([16], np.uint32), strata="none", missing="prefix"), one)
        assert np.array_equal(store.sample_table((np.int64(16),), strata="none", missing="prefix"), one)


@pytest.mark.parametrize("spp,seed,error", [
    (16.9, 0, TypeError), ("16", 0, TypeError), (True, 0, TypeError), (0, 0, fpotiles.InvalidArgumentError),
    (16, -1, fpotiles.InvalidArgumentError), (16, 2**32, fpotiles.InvalidArgumentError), (16, 1.0, TypeError),
    (16, False, TypeError), (16, "3", TypeError), (2**32 + 16, 0, fpotiles.InvalidArgumentError),
])
def test_numpy_sampler_refuses_bad_spp_and_seed(store_path, spp, seed, error):
    with fpotiles.Store(store_path) as store:
        table = store.sample_table(16, strata="none", missing="prefix")
        with pytest.raises(error):
            fpotiles.Sampler(table, spp, seed=seed)
        with pytest.raises(error):
            store.sampler(spp, seed=seed, strata="none", missing="prefix")


@pytest.mark.parametrize("bad", [dict(subset_count=1.5), dict(subset_count=True), dict(seed_count=-1), dict(method=3), dict(method="fpo\0x"),
                                 dict(strata="rows"), dict(missing="nearest"), dict(missing=1)])
def test_sampler_options_are_checked(store_path, bad):
    with fpotiles.Store(store_path) as store:
        with pytest.raises((TypeError, fpotiles.InvalidArgumentError)):
            store.sampler(16, **bad)
        with pytest.raises((TypeError, fpotiles.InvalidArgumentError)):
            store.sample_table(16, **bad)


def test_a_nul_in_a_path_or_name_raises(store_path, tmp_path):
    truncated = str(store_path) + "\0-and-more"
    with pytest.raises(fpotiles.InvalidArgumentError, match="NUL"):
        fpotiles.Store(truncated)
    with pytest.raises(fpotiles.InvalidArgumentError, match="NUL"):
        fpotiles._core.Store(truncated, False, None)  # the extension checks too
    with pytest.raises(fpotiles.InvalidArgumentError):
        fpotiles.Store("")
    with pytest.raises(fpotiles.InvalidArgumentError, match="UTF-8"):
        fpotiles.Store(b"/tmp/\xff.sqlite")
    with fpotiles.Store(store_path) as store:
        with pytest.raises(fpotiles.InvalidArgumentError, match="NUL"):
            store.find(64, method="fpo-global\0junk")
        with pytest.raises(fpotiles.InvalidArgumentError, match="NUL"):
            store.count(64, "random\0")
    with pytest.raises(fpotiles.InvalidArgumentError, match="NUL"):
        fpotiles.read_table(str(tmp_path / "t.bin") + "\0x")


def test_every_extension_error_is_an_fpotiles_error(store_path):
    """Errors raised inside the extension carry the library's code."""
    with fpotiles.Store(store_path) as store:
        sampler = store.sampler(16, strata="none", missing="prefix")
    out = np.empty((3, 2), np.float32)
    with pytest.raises(fpotiles.InvalidArgumentError):
        fpotiles._core.sample_2d(sampler.table, 5, *[np.zeros(1, np.uint32)] * 4, 0, out)  # no entry 5
    with pytest.raises(fpotiles.InvalidArgumentError):
        fpotiles._core.sample_2d(sampler.table, 0, np.zeros(2, np.uint32), np.zeros(3, np.uint32),
                                 *[np.zeros(1, np.uint32)] * 2, 0, out)  # lengths 2 and 3
    with pytest.raises(fpotiles.InvalidArgumentError):
        fpotiles._core.sample_1d(sampler.table, 0, *[np.zeros(4, np.uint32)] * 4, 0, np.empty(3, np.float32))
