#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Regenerates the default store with a built fpo (scripts/make-default-store, 2 jobs) and checks that
# the tracked data/default-store.fpo holds the same sets bit for bit (compare_default_store.py).
# Usage: regenerate_default_store.sh FPO SOURCE_DIR WORK_DIR
set -euo pipefail
fpo=$1 source=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
start=$(date +%s)
"$source/scripts/make-default-store" "$fpo" "$work/regenerated.fpo" 2 --quiet
echo "regenerated in $(($(date +%s) - start)) s"
python3 "$source/tests/package/compare_default_store.py" "$source/data/default-store.fpo" "$work/regenerated.fpo"
rm -rf "$work"
