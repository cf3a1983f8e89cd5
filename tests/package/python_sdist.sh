#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The Python package from its sdist alone: `python -m build --sdist python`, then pip install of that
# sdist into a fresh venv in a directory with no checkout beside it, then the package's default store
# (inside the wheel) through the sampler. Needs PyPI for the build requirements; exits 77 (skipped)
# with a one-line reason when it is unreachable.
# Usage: python_sdist.sh SOURCE_DIR
set -euo pipefail
source=$1
python=${PYTHON:-python3}
if ! "$python" -c "import urllib.request; urllib.request.urlopen('https://pypi.org/simple/pip/', timeout=10)" \
  2>/dev/null; then
  echo "skipped: PyPI is unreachable (the sdist's build requirements come from it)"
  exit 77
fi
work=$(mktemp -d /tmp/fpotiles-sdist.XXXXXX)
trap 'rm -rf "$work"' EXIT
"$python" -m venv "$work/tools"
"$work/tools/bin/pip" install -q build
"$work/tools/bin/python" -m build --sdist --outdir "$work/dist" "$source/python"
sdist=$(ls "$work"/dist/fpotiles-*.tar.gz)
listing=$(tar tzf "$sdist")
for f in fpo-tiles/CMakeLists.txt fpo-tiles/lib/include/fpo/fpo.h fpo-tiles/lib/src/sampler.cpp \
  fpo-tiles/data/default-store.fpo; do
  grep -q "/$f\$" <<<"$listing" || { echo "the sdist lacks $f" >&2; exit 1; }
done
"$python" -m venv "$work/venv"
cd "$work"  # nothing of the checkout here: the sdist must build alone
"$work/venv/bin/pip" install -q "$sdist"
store=$("$work/venv/bin/python" -c \
  "import os, fpotiles; p = os.path.join(os.path.dirname(fpotiles.__file__), 'data', 'default-store.fpo'); print(p)")
[[ -f $store ]] || { echo "the installed package lacks $store" >&2; exit 1; }
"$work/venv/bin/python" -c "import fpotiles, sys; print(fpotiles.Store(sys.argv[1]).sampler(16).sample_2d(0, 0, 0, 0))" \
  "$store"
if ! "$work/venv/bin/python" -c "import fpotiles; fpotiles.default_store_path" 2>/dev/null; then
  echo "skipped: this fpotiles has no default store API yet (fpotiles.Store() without a path)"
  exit 77
fi
"$work/venv/bin/python" -c "import fpotiles; print(fpotiles.Store().sampler(16).sample_2d(0,0,0,0))"
