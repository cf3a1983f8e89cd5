# SPDX-License-Identifier: MIT
"""Damaged stores through fpotiles: every case of the seeded corpus that
tests/fpo_damaged_corpus writes (byte flips, truncations, pages, header
fields, SQL mutations, broken partitions and orders) gives fpotiles.Error or
correct data from every call, never another exception or a crash. The cases
run in a child process, so that a crash is reported with its case, and the
run goes on after it."""
from __future__ import annotations

import json
import os
import pathlib
import subprocess
import sys

import pytest

CASES = int(os.environ.get("FPO_DAMAGED_CASES", "250"))

# The child: runs every call on each case from argv[2] on, printing one JSON
# line per case ("start" before it, so that a crash names its case).
CHILD = r'''
import json, sys, pathlib
import numpy as np
import fpotiles

def in_unit(a):
    a = np.asarray(a, dtype=np.float64)
    return bool(np.all(np.isfinite(a)) and np.all((a >= 0) & (a < 1)))

def check(problems, what, call, verify=None):
    try:
        value = call()
    except fpotiles.Error as e:
        if not isinstance(e.message, str) or not isinstance(e.code, int):
            problems.append(f"{what}: fpotiles.Error without code or message")
        return None
    except BaseException as e:
        problems.append(f"{what}: {type(e).__name__}: {e}")
        return None
    if verify is not None and not verify(value):
        problems.append(f"{what}: wrong data returned without an error")
    return value

def entry_calls(problems, store, e):
    name = f"{e.method} n={e.n} k={e.subset_count}"
    check(problems, f"count {name}", lambda: store.count(e.n, e.method), lambda c: isinstance(c, int))
    check(problems, f"nearest {name}", lambda: store.nearest(e.n, e.method),
          lambda t: len(t) == 2 and all(isinstance(v, int) for v in t))
    parts = list(e.partition_methods) or [None]
    for i in range(min(e.seed_count, 2)):
        for part in parts:
            check(problems, f"find {name} seed {i} {part}",
                  lambda: store.find(e.n, i, e.subset_count, e.method, partition_method=part),
                  lambda p: p.shape == (e.n, 2) and in_unit(p))
        if e.subset_count == 1:
            check(problems, f"nested {name} seed {i}", lambda: store.find(e.n, i, method=e.method, nested=True),
                  lambda p: p.shape == (e.n, 2) and in_unit(p))
    if e.subset_count == 1 and e.n <= 4096:
        s = check(problems, f"sampler {name}",
                  lambda: store.sampler(e.n, method=e.method, strata="none", missing="prefix"),
                  lambda s: s.n >= e.n)
        if s is not None:
            check(problems, f"samples {name}", lambda: s.sample_2d(np.arange(8), 1, np.arange(e.n)[:, None], 2),
                  in_unit)
        check(problems, f"sample_table {name}",
              lambda: store.sample_table([1, e.n], method=e.method, strata="none", missing="prefix"),
              lambda t: t.dtype == np.float32)

def run_case(path):
    problems = []
    store = check(problems, "open", lambda: fpotiles.Store(path))
    if store is None:
        return problems
    with store:
        catalog = check(problems, "catalog", store.catalog) or []
        for e in catalog[:12]:
            entry_calls(problems, store, e)
        for n in (16, 64):
            check(problems, f"find {n}", lambda: store.find(n, nearest_above=True), in_unit)
            check(problems, f"sampler {n}", lambda: store.sampler(n, strata="none", missing="prefix"))
        check(problems, "schema_version", store.schema_version)
    return problems

cases = sorted(pathlib.Path(sys.argv[1]).glob("case-*.fpo"))
for path in cases[int(sys.argv[2]):]:
    print(json.dumps({"start": path.name}), flush=True)
    print(json.dumps({"case": path.name, "problems": run_case(str(path))}), flush=True)
'''


def corpus_exe() -> pathlib.Path:
    return pathlib.Path(os.environ.get("FPO_BUILD_DIR", "build")) / "tests" / "fpo_damaged_corpus"


@pytest.mark.skipif(not corpus_exe().is_file(), reason="tests/fpo_damaged_corpus is not built")
def test_damaged_stores_give_fpotiles_errors_or_correct_data(tmp_path):
    out = tmp_path / "corpus"
    out.mkdir()
    made = subprocess.run([str(corpus_exe()), str(out), "--count", str(CASES), "--seed", "1"], capture_output=True,
                          text=True, timeout=300)
    assert made.returncode == 0, made.stderr
    cases = sorted(out.glob("case-*.fpo"))
    assert cases, "the corpus tool wrote no case"
    failures, done, start = [], set(), 0
    while start < len(cases):
        child = subprocess.run([sys.executable, "-c", CHILD, str(out), str(start)], capture_output=True, text=True,
                               timeout=600)
        last = None
        for line in child.stdout.splitlines():
            record = json.loads(line)
            if "start" in record:
                last = record["start"]
            else:
                done.add(record["case"])
                failures += [f"{record['case']}: {p}" for p in record["problems"]]
        if child.returncode == 0:
            break
        failures.append(f"{last}: the process died ({child.returncode}): {child.stderr.strip()[-300:]}")
        start = [c.name for c in cases].index(last) + 1 if last else len(cases)
    described = {c.name: (c.with_suffix(".txt").read_text().strip().splitlines() or [""])[0]
                 for c in cases if c.with_suffix(".txt").is_file()}
    report = [f"{f} [{described.get(f.split(':')[0], '')}]" for f in failures]
    assert not failures, f"{len(failures)} problems in {len(cases)} cases:\n" + "\n".join(report[:40])
