#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# ctest "dask": scripts/dask-generate on a LocalCluster with 2 workers must
# give the same store as one fpo process. Exit 77 (skip) when dask cannot be
# installed from PyPI here. Usage: run.sh FPO_EXE SOURCE_DIR WORK_DIR BUILD_DIR
# The venv is the project's one: $FPO_VENV, default BUILD_DIR/venv (docs/python-venv.md).
set -euo pipefail
fpo=$1 source=$2 work=$3 build=${4:-$(dirname "$(dirname "$3")")}
rm -rf "$work" && mkdir -p "$work"
export FPO_VENV=${FPO_VENV:-$build/venv}

if ! "$FPO_VENV/bin/python" -c 'import dask.distributed' 2>/dev/null; then
  if ! { python3 -m venv "$FPO_VENV" &&
         "$FPO_VENV/bin/pip" install --quiet --disable-pip-version-check 'dask[distributed]>=2023.1'; } \
       >"$work/pip.log" 2>&1; then
    echo "SKIP: cannot install dask[distributed] from PyPI into $FPO_VENV (see $work/pip.log):"
    tail -3 "$work/pip.log"
    exit 77
  fi
fi

cat >"$work/jobs.json" <<'JSON'
{"groups": [{"n": "16,32", "seeds": "0-1", "max-passes": 30, "subsets": [2]}]}
JSON
"$fpo" generate --store "$work/single.sqlite" --jobs-file "$work/jobs.json" --quiet
"$source/scripts/dask-generate" --jobs-file "$work/jobs.json" --into "$work/dask.sqlite" --workers 2 --fpo "$fpo"
python3 "$source/scripts/compare_stores.py" "$work/single.sqlite" "$work/dask.sqlite"
