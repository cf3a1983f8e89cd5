# SPDX-License-Identifier: MIT
"""No function of python/src (the extension's C++ and the package's Python)
is longer than 80 lines."""
from __future__ import annotations

import ast
import pathlib
import re

SRC = pathlib.Path(__file__).resolve().parents[2] / "python" / "src"
LIMIT = 80


def python_functions(path: pathlib.Path):
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
            yield node.name, node.lineno, node.end_lineno - node.lineno + 1


# A C++ function starts where a line ends in ") {" (or "... const {", "noexcept {")
# outside a class body line such as "struct X {"; it ends at its closing brace.
_CPP_START = re.compile(r"\)\s*(const\s*)?(noexcept\s*)?(override\s*)?(->\s*[\w:<>]+\s*)?\{\s*$")


def cpp_functions(path: pathlib.Path):
    lines = path.read_text().splitlines()
    i = 0
    while i < len(lines):
        if _CPP_START.search(lines[i]) and not re.match(r"\s*(if|for|while|switch|catch)\b", lines[i]):
            depth, j = 0, i
            while j < len(lines):
                depth += lines[j].count("{") - lines[j].count("}")
                if depth == 0:
                    break
                j += 1
            yield lines[i].strip()[:60], i + 1, j - i + 1
            i = j
        i += 1


def test_no_function_over_80_lines():
    long = []
    for path in sorted(SRC.rglob("*")):
        found = (python_functions(path) if path.suffix == ".py" else
                 cpp_functions(path) if path.suffix in (".cpp", ".h") else ())
        long += [f"{path.relative_to(SRC)}:{line} {name} ({n} lines)" for name, line, n in found if n > LIMIT]
    assert not long, "\n".join(long)
