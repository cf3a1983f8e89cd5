#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Runs the examples of README.md (and of the guides that opt in), taken from the text itself, so
the two cannot drift.

Every fenced block of such a file carries a marker comment on the line before it
(blank lines between are allowed):

  <!-- readme-test: sh -->          run it: every command in order, in one work dir
  <!-- readme-test: sh; skip-line "TEXT" (why) -->   ... except the commands holding TEXT
  <!-- readme-test: c -->           compile it as main()'s body (C99) against fpo::runtime, run it
  <!-- readme-test: c++ -->         the same in C++17
  <!-- readme-test: jobs-file -->   validate it with `fpo generate --jobs-file` (an empty shard)
  <!-- readme-test: program NAME --> a whole program, file NAME (.c or .cpp): built by the cmake
                                    block against the installed package and run with no store path
  <!-- readme-test: cmake -->       the CMakeLists.txt those programs are built with
  <!-- readme-test: python -->      run it with the venv's python (skipped where fpotiles is missing);
                                    every float32 array it makes must hold values in [0, 1)
  <!-- readme-test: skip (why) -->  not run; the reason is required

A fenced block without a marker, a marker without a block, an unknown kind, a
skip without a reason and a skip-line that matches no command all fail `check`.

How an `sh` block runs: a fresh work dir holds a copy of the default store under
every *.sqlite name the block uses, `points.txt` (a stored set, exported) when
it is named, and a `scripts` link to the source tree's scripts; `fpo` is the
built binary. Each command (continued lines joined) must exit 0, and each
`sqlite3` command must print something. The README's notation in `fpo` lines is
expanded: `[X]` runs without and with X, `a|b|c` runs each choice.

C and C++ blocks may use what the README leaves to the caller: a pixel (px, py),
a sample index i, a subset j and a buffer `out` of 2 x 65536 floats. They run in
a dir holding the default store as fpo-tiles.sqlite and must exit 0 with nothing
on stderr.

How the programs run (`installed-programs`): the build is installed into a fresh
prefix (cmake --install), the cmake block, with an add_executable for each program it
does not name, is configured against that prefix alone (find_package) with warnings as
errors, and each program runs in an empty dir with FPO_STORE unset, so it opens the
shipped store. Each must exit 0 with a silent stderr and write a PGM image whose total
brightness is the area of the disc the program draws (its `radius`, within 2 %); all
programs write the same image (the C and C++ samplers give the same bits), and so does each
program run again with FPO_STORE naming the store the package installed.

Inline code spans that start with `sqlite3 ` are queries too: `inline-sqlite`
runs each in such a work dir (the placeholder store S is a copy of the default
store) and wants output from each.
"""
import argparse
import math
import os
import re
import shutil
import subprocess
import sys
import time

KINDS = ("sh", "c", "c++", "jobs-file", "program", "cmake", "python", "skip")
PROGRAM_NAME = re.compile(r"^[\w-]+\.(c|cpp)$")
MARKER = re.compile(r"^<!--\s*readme-test:\s*(.*?)\s*-->\s*$")
FENCE = re.compile(r"^(```+|~~~+)\s*([^`\s]*)")
STORE_NAME = re.compile(r"(?<![\w./-])([\w-]+\.sqlite)\b")


class Block:
    def __init__(self, number, line, info, lines, marker, marker_line):
        self.number = number  # 1-based ordinal among the fenced blocks
        self.line = line  # line of the opening fence (1-based)
        self.info = info  # the fence's info string (sh, c, cpp, json, ...)
        self.lines = lines  # the block's text lines
        self.marker = marker  # the marker's text, or None
        self.marker_line = marker_line
        self.kind = None
        self.reason = None
        self.skip_lines = []  # (text, reason)
        self.program = None  # a program block's file name

    @property
    def name(self):
        return "block%02d_%s" % (self.number, self.kind.replace("+", "p").replace("-", "_"))


def parse_readme(path):
    with open(path, encoding="utf-8") as f:
        text = f.read().split("\n")
    blocks, pending, errors = [], None, []
    i = 0
    while i < len(text):
        line = text[i]
        m = MARKER.match(line)
        if m:
            if pending:
                errors.append("%s:%d: marker without a fenced block after it" % (path, pending[1]))
            pending = (m.group(1), i + 1)
            i += 1
            continue
        f = FENCE.match(line)
        if f:
            fence = f.group(1)
            start = i
            i += 1
            body = []
            while i < len(text) and not text[i].startswith(fence):
                body.append(text[i])
                i += 1
            if i == len(text):
                errors.append("%s:%d: fenced block is never closed" % (path, start + 1))
            marker, marker_line = (pending if pending else (None, None))
            blocks.append(Block(len(blocks) + 1, start + 1, f.group(2), body, marker, marker_line))
            pending = None
        elif pending and line.strip():
            errors.append("%s:%d: marker is not followed by a fenced block" % (path, pending[1]))
            pending = None
        i += 1
    if pending:
        errors.append("%s:%d: marker without a fenced block after it" % (path, pending[1]))
    for b in blocks:
        errors.extend(parse_marker(path, b))
    errors.extend(check_programs(path, blocks))
    return blocks, text, errors


def check_programs(path, blocks):
    """Programs have distinct names and exactly one cmake block to build them, and it has programs."""
    programs = [b for b in blocks if b.kind == "program" and b.program]
    cmakes = [b for b in blocks if b.kind == "cmake"]
    names = [b.program for b in programs]
    errors = ["%s:%d: a second program named %s" % (path, b.line, b.program)
              for n, b in enumerate(programs) if b.program in names[:n]]
    if programs and len(cmakes) != 1:
        errors.append("%s: %d program blocks need exactly one cmake block (found %d)" %
                      (path, len(programs), len(cmakes)))
    if cmakes and not programs:
        errors.append("%s:%d: a cmake block without a program block to build" % (path, cmakes[0].line))
    return errors


def parse_marker(path, b):
    where = "%s:%d" % (path, b.line)
    if b.marker is None:
        return ["%s: fenced block without a marker: put <!-- readme-test: KIND --> before it "
                "(KIND: %s; skip needs a reason)" % (where, ", ".join(KINDS))]
    parts = [p.strip() for p in re.split(r";\s*(?=skip-line\b)", b.marker)]
    head = parts[0]
    m = re.match(r"^(sh|c\+\+|c|jobs-file|program|cmake|python|skip)(?![\w+-])\s*(.*)$", head)
    if not m:
        return ["%s: unknown readme-test kind '%s' (one of %s)" % (where, head, ", ".join(KINDS))]
    b.kind, rest = m.group(1), m.group(2)
    errors = []
    if b.kind == "skip":
        r = re.match(r"^\((.+)\)$", rest)
        if not r:
            errors.append("%s: skip needs a reason: <!-- readme-test: skip (why) -->" % where)
        else:
            b.reason = r.group(1)
    elif b.kind == "program":
        if not PROGRAM_NAME.match(rest):
            errors.append("%s: a program needs a file name: <!-- readme-test: program NAME.cpp -->" % where)
        b.program = rest
    elif rest:
        errors.append("%s: unexpected text after '%s': %s" % (where, b.kind, rest))
    for opt in parts[1:]:
        s = re.match(r'^skip-line\s+"([^"]+)"\s*\((.+)\)$', opt)
        if b.kind != "sh" or not s:
            errors.append("%s: bad option '%s' (sh blocks take: skip-line \"TEXT\" (why))" % (where, opt))
            continue
        b.skip_lines.append((s.group(1), s.group(2)))
    if b.kind == "sh":
        commands = join_commands(b.lines)
        for text, _ in b.skip_lines:
            if not any(text in c for c in commands):
                errors.append('%s: skip-line "%s" matches no command of the block' % (where, text))
    return errors


def join_commands(lines):
    """Shell commands of a block: continued lines (a trailing backslash or an open quote) joined."""
    commands, current = [], ""
    for line in lines:
        current = line if not current else current + "\n" + line
        if current.endswith("\\"):
            current = current[:-1].rstrip() + " "
            continue
        if current.count("'") % 2 == 1:
            continue
        if current.strip():
            commands.append(current.strip())
        current = ""
    if current.strip():
        commands.append(current.strip())
    return commands


def expand_notation(command):
    """The README's option notation in an `fpo` line: [X] is optional, a|b|c a choice."""
    if not command.startswith("fpo "):
        return [command]
    m = re.search(r"\[([^\[\]]+)\]", command)
    if m:
        without = re.sub(r"\s+", " ", command[:m.start()] + command[m.end():]).strip()
        with_it = command[:m.start()] + m.group(1) + command[m.end():]
        return expand_notation(without) + expand_notation(with_it)
    m = re.search(r"(?<!\S)([^\s|'\"]+(?:\|[^\s|'\"]+)+)(?!\S)", command)
    if m:
        out = []
        for choice in m.group(1).split("|"):
            out += expand_notation(command[:m.start()] + choice + command[m.end():])
        return out
    return [command]


def fresh_dir(path):
    shutil.rmtree(path, ignore_errors=True)
    os.makedirs(path)
    return path


def tool_env(fpo, work):
    """PATH with `fpo` (the built binary) first."""
    bindir = os.path.join(work, ".bin")
    os.makedirs(bindir, exist_ok=True)
    link = os.path.join(bindir, "fpo")
    if not os.path.exists(link):
        os.symlink(os.path.abspath(fpo), link)
    env = dict(os.environ)
    env["PATH"] = bindir + os.pathsep + env.get("PATH", "")
    return env


def provide_inputs(text, work, store, fpo, source, env, extra_stores=()):
    """A copy of the default store per store name, points.txt, and scripts/."""
    names = set(STORE_NAME.findall(text)) | set(extra_stores)
    for name in sorted(names):
        shutil.copyfile(store, os.path.join(work, name))
    if "points.txt" in text:
        with open(os.path.join(work, "points.txt"), "w") as f:
            subprocess.run([fpo, "export", "--store", store, "--n", "1024", "--stored-seed", "0"], stdout=f,
                           check=True, env=env)
    os.symlink(os.path.join(source, "scripts"), os.path.join(work, "scripts"))


def run_command(command, work, env):
    """One shell command; returns (ok, message)."""
    print("+ " + command.replace("\n", "\n  "), flush=True)
    start = time.monotonic()
    p = subprocess.run(["bash", "-o", "pipefail", "-c", command], cwd=work, env=env,
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    seconds = time.monotonic() - start
    out = p.stdout if len(p.stdout) < 2000 else p.stdout[:2000] + "\n... (%d bytes)\n" % len(p.stdout)
    sys.stdout.write(out)
    sys.stdout.write(p.stderr[-4000:])
    print("  (exit %d, %.2f s)" % (p.returncode, seconds), flush=True)
    if p.returncode != 0:
        return False, "exit %d: %s" % (p.returncode, command)
    if command.startswith("sqlite3 ") and not p.stdout.strip():
        return False, "no output: %s" % command
    return True, ""


def block_and_work_dir(args):
    """The block args.block of a well-marked README, and a fresh work dir for it."""
    blocks, _, errors = parse_readme(args.readme)
    if errors:
        sys.exit("\n".join(errors))
    for b in blocks:
        if b.kind and b.name == args.block:
            return b, fresh_dir(os.path.join(args.work, b.name))
    sys.exit("readme_examples: no block %s in the README" % args.block)


def cmd_check(args):
    blocks, text, errors = parse_readme(args.readme)
    lines = len(text) - 1 if text and text[-1] == "" else len(text)
    if args.max_lines and lines > args.max_lines:
        errors.append("%s: %d lines, more than the %d allowed" % (args.readme, lines, args.max_lines))
    for e in errors:
        print(e, file=sys.stderr)
    if errors:
        return 1
    for b in blocks:
        note = " (%s)" % b.reason if b.reason else ""
        print("%s: line %d, ```%s%s" % (b.name, b.line, b.info, note))
    return 0


def cmd_list(args):
    """For CMake: one `name:kind` line per test (a broken file lists nothing): a block that runs
    alone, `installed_programs:programs` for the program blocks, `inline_sqlite:inline` when the
    text has inline sqlite3 queries."""
    blocks, text, errors = parse_readme(args.readme)
    if errors:
        return 0
    for b in blocks:
        if b.kind not in ("skip", "program", "cmake"):
            print("%s:%s" % (b.name, b.kind))
    if any(b.kind == "program" for b in blocks):
        print("installed_programs:programs")
    if inline_sqlite_spans("\n".join(text)):
        print("inline_sqlite:inline")
    return 0


PRELUDE = {
    "c": ("#include <fpo/fpo.h>\n#include <stdint.h>\n#include <stdio.h>\n",
          "  /* What the README leaves to the caller: a pixel, a sample index, a subset, a buffer. */\n"
          "  uint32_t px = 3, py = 5, i = 0, j = 1;\n"
          "  static float out[2 * 65536];\n"
          "  (void)px; (void)py; (void)i; (void)j; (void)out;\n"),
    "c++": ("#include <fpo/fpo.hpp>\n#include <cstdint>\n#include <cstdio>\n",
            "  // What the README leaves to the caller: a pixel, a sample index, a subset, a buffer.\n"
            "  uint32_t px = 3, py = 5, i = 0, j = 1;\n"
            "  static float out[2 * 65536];\n"
            "  (void)px; (void)py; (void)i; (void)j; (void)out;\n"),
}


def cmd_write_snippets(args):
    """Each c / c++ block as a program: its #include lines first, the rest as main()'s body."""
    blocks, _, errors = parse_readme(args.readme)
    os.makedirs(args.out_dir, exist_ok=True)
    readme = os.path.abspath(args.readme)
    for b in blocks:
        if errors or b.kind not in ("c", "c++"):
            continue
        includes, head_body = PRELUDE[b.kind]
        body = []
        for n, line in enumerate(b.lines):
            if line.startswith("#include"):
                includes += '#line %d "%s"\n%s\n' % (b.line + 1 + n, readme, line)
            else:
                body.append((b.line + 1 + n, line))
        src = "/* Generated from %s (fenced block %d, line %d) by tests/readme/readme_examples.py. */\n" % (
            readme, b.number, b.line)
        src += includes + "\nint main(void) {\n" + head_body
        next_line = None
        for n, line in body:  # a #line where the README's lines are not consecutive
            if n != next_line:
                src += '#line %d "%s"\n' % (n, readme)
            src += line + "\n"
            next_line = n + 1
        src += "  return 0;\n}\n"
        path = os.path.join(args.out_dir, b.name + (".c" if b.kind == "c" else ".cpp"))
        old = open(path).read() if os.path.exists(path) else None
        if old != src:  # unchanged files keep their time stamps: no rebuild
            with open(path, "w") as f:
                f.write(src)
    return 0


def cmd_run_sh(args):
    b, work = block_and_work_dir(args)
    env = tool_env(args.fpo, work)
    commands = join_commands(b.lines)
    provide_inputs("\n".join(commands), work, args.store, args.fpo, args.source, env)
    failures = []
    for command in commands:
        skipped = [r for t, r in b.skip_lines if t in command]
        if skipped:
            print("- skipped (%s): %s" % (skipped[0], command), flush=True)
            continue
        for variant in expand_notation(command):
            ok, message = run_command(variant, work, env)
            if not ok:
                failures.append(message)
    for f in failures:
        print("README.md:%d: %s" % (b.line, f), file=sys.stderr)
    return 1 if failures else 0


def cmd_run_jobs_file(args):
    b, work = block_and_work_dir(args)
    jobs = os.path.join(work, "jobs.json")
    with open(jobs, "w") as f:
        f.write("\n".join(b.lines) + "\n")
    # The whole file is validated before any work; the last of a million shards holds no set.
    command = [args.fpo, "generate", "--store", os.path.join(work, "S.sqlite"), "--jobs-file", jobs,
               "--shard", "999999/1000000", "--quiet"]
    print("+ " + " ".join(command), flush=True)
    p = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    sys.stdout.write(p.stdout + p.stderr)
    if p.returncode != 0 or "generated 0 sets" not in p.stdout:
        print("README.md:%d: the jobs file is refused (exit %d)" % (b.line, p.returncode), file=sys.stderr)
        return 1
    return 0


def cmd_run_program(args):
    """A compiled c / c++ block, run beside the default store; exit 0 and a silent stderr."""
    work = fresh_dir(os.path.join(args.work, args.name))
    shutil.copyfile(args.store, os.path.join(work, "fpo-tiles.sqlite"))
    p = subprocess.run([os.path.abspath(args.program)], cwd=work, stdout=subprocess.PIPE,
                       stderr=subprocess.PIPE, text=True)
    sys.stdout.write(p.stdout + p.stderr)
    if p.returncode != 0 or p.stderr.strip():
        print("%s: exit %d%s" % (args.name, p.returncode, ", wrote to stderr" if p.stderr.strip() else ""),
              file=sys.stderr)
        return 1
    return 0


def inline_sqlite_spans(text):
    return [s for s in re.findall(r"`([^`\n]+)`", text) if s.startswith("sqlite3 ")]


def cmd_inline_sqlite(args):
    with open(args.readme, encoding="utf-8") as f:
        text = f.read()
    spans = inline_sqlite_spans(text)
    if not spans:
        print("no inline sqlite3 commands in %s" % args.readme, file=sys.stderr)
        return 1
    work = fresh_dir(os.path.join(args.work, "inline_sqlite"))
    env = tool_env(args.fpo, work)
    provide_inputs("\n".join(spans), work, args.store, args.fpo, args.source, env, extra_stores=("S",))
    failures = [m for ok, m in (run_command(s, work, env) for s in spans) if not ok]
    for f in failures:
        print("README.md: %s" % f, file=sys.stderr)
    return 1 if failures else 0


WARNINGS = "-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion -Werror"


def run_checked(command, **kwargs):
    print("+ " + " ".join(command), flush=True)
    p = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, **kwargs)
    sys.stdout.write(p.stdout[-6000:])
    if p.returncode != 0:
        sys.exit("readme_examples: exit %d: %s" % (p.returncode, " ".join(command)))


def read_pgm(path):
    """(width, height, pixels) of a binary 8-bit PGM (P5, maxval 255), or an error message."""
    with open(path, "rb") as f:
        data = f.read()
    m = re.match(rb"P5\s+(\d+)\s+(\d+)\s+255\s", data)
    if not m:
        return "%s: not a binary 8-bit PGM" % path
    width, height = int(m.group(1)), int(m.group(2))
    pixels = data[m.end():]
    if len(pixels) != width * height:
        return "%s: %d pixel bytes, %d x %d expected" % (path, len(pixels), width, height)
    return width, height, pixels


def check_disc_image(path, source):
    """The image's brightness adds up to the disc's area (pi r^2 pixels) and it has an edge."""
    image = read_pgm(path)
    if isinstance(image, str):
        return image
    _, _, pixels = image
    r = re.search(r"\bradius = ([0-9.]+)", source)
    if not r:
        return "%s: no `radius = R` in the program" % path
    exact = math.pi * float(r.group(1)) ** 2
    area = sum(pixels) / 255.0
    print("%s: disc area %.2f pixels, exact %.2f" % (os.path.basename(path), area, exact), flush=True)
    if abs(area - exact) > 0.02 * exact:
        return "%s: the disc covers %.2f pixels, not %.2f" % (path, area, exact)
    if not (0 in pixels and 255 in pixels and any(0 < v < 255 for v in pixels)):
        return "%s: no inside, outside and edge pixels" % path
    return None


def cmd_installed_programs(args):
    """The program blocks, built by the cmake block against the installed package, run with no store path."""
    blocks, _, errors = parse_readme(args.readme)
    if errors:
        sys.exit("\n".join(errors))
    programs = [b for b in blocks if b.kind == "program"]
    cmake = next(b for b in blocks if b.kind == "cmake")
    work = fresh_dir(args.work)
    prefix = os.path.join(work, "prefix")
    run_checked(["cmake", "--install", args.build_dir, "--prefix", prefix, "--config", args.config])
    installed_store = os.path.join(prefix, args.datadir, "fpotiles", "default-store.fpo")
    if not os.path.isfile(installed_store) or os.path.getsize(installed_store) == 0:
        sys.exit("readme_examples: the package installs no default store (%s)" % installed_store)
    project = fresh_dir(os.path.join(work, "project"))
    lists = "\n".join(cmake.lines) + "\n"
    targets = dict((src, exe) for exe, src in re.findall(r"add_executable\((\w+)\s+([\w.-]+)\)", lists))
    for b in programs:
        with open(os.path.join(project, b.program), "w") as f:
            f.write("\n".join(b.lines) + "\n")
        if b.program not in targets:  # the README names one; the others are built the same way
            exe = re.sub(r"\W", "_", b.program)
            lists += "add_executable(%s %s)\ntarget_link_libraries(%s PRIVATE fpo::runtime)\n" % (
                exe, b.program, exe)
            targets[b.program] = exe
    with open(os.path.join(project, "CMakeLists.txt"), "w") as f:
        f.write(lists)
    flags = (WARNINGS + " " + args.sanitize_flags).strip()
    build = os.path.join(project, "build")
    run_checked(["cmake", "-S", project, "-B", build, "-G", args.generator, "-DCMAKE_BUILD_TYPE=" + args.config,
                 "-DCMAKE_PREFIX_PATH=" + prefix, "-DCMAKE_C_COMPILER=" + args.c_compiler,
                 "-DCMAKE_CXX_COMPILER=" + args.cxx_compiler, "-DCMAKE_C_FLAGS=" + flags,
                 "-DCMAKE_CXX_FLAGS=" + flags, "-DCMAKE_EXE_LINKER_FLAGS=" + args.sanitize_flags])
    run_checked(["cmake", "--build", build, "--config", args.config])
    env = dict(os.environ)
    env.pop("FPO_STORE", None)  # no store path of any kind: the shipped store
    # Then once more on the installed copy ($FPO_STORE): the same store, so the same image.
    installed_env = dict(env, FPO_STORE=installed_store)
    failures, images = [], []
    runs = [(b, "", env) for b in programs] + [(b, "-installed", installed_env) for b in programs]
    for b, suffix, run_env in runs:
        exe = os.path.join(build, targets[b.program])
        run = fresh_dir(os.path.join(work, "run-" + targets[b.program] + suffix))
        print("+ %s%s (in %s)" % ("FPO_STORE=%s " % installed_store if suffix else "", exe, run), flush=True)
        p = subprocess.run([exe], cwd=run, env=run_env, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                           text=True)
        sys.stdout.write(p.stdout + p.stderr)
        if p.returncode != 0 or p.stderr.strip():
            failures.append("%s:%d: %s exit %d%s" % (args.readme, b.line, b.program, p.returncode,
                                                     ", wrote to stderr" if p.stderr.strip() else ""))
            continue
        written = sorted(f for f in os.listdir(run) if f.endswith(".pgm"))
        if len(written) != 1:
            failures.append("%s:%d: %s wrote %d PGM images, not one" % (args.readme, b.line, b.program,
                                                                       len(written)))
            continue
        problem = check_disc_image(os.path.join(run, written[0]), "\n".join(b.lines))
        if problem:
            failures.append(problem)
        with open(os.path.join(run, written[0]), "rb") as f:
            images.append((b.program + suffix, f.read()))
    if len(set(i for _, i in images)) > 1:
        failures.append("the programs %s wrote different images" % ", ".join(n for n, _ in images))
    for f in failures:
        print(f, file=sys.stderr)
    return 1 if failures else 0


def find_python(candidates):
    """The first candidate interpreter that imports fpotiles, or None."""
    for python in candidates:
        if python and os.path.exists(python):
            p = subprocess.run([python, "-c", "import fpotiles, numpy"], stdout=subprocess.DEVNULL,
                               stderr=subprocess.DEVNULL)
            if p.returncode == 0:
                return python
    return None


# Appended to a python block: every float32 array it made holds samples, in [0, 1).
PYTHON_CHECK = """
import numpy as _np
_arrays = [(_k, _v) for _k, _v in list(globals().items()) if isinstance(_v, _np.ndarray) and _v.dtype == _np.float32]
assert _arrays, "the block made no float32 samples"
for _k, _v in _arrays:
    assert _v.size and ((_v >= 0) & (_v < 1)).all(), "%s: values outside [0, 1)" % _k
"""


def cmd_run_python(args):
    """A python block, run with no store path; exit 77 (skipped) where no venv has fpotiles."""
    b, work = block_and_work_dir(args)
    venv = os.environ.get("FPO_VENV", "")
    python = find_python([os.path.join(venv, "bin", "python") if venv else "",
                          os.path.join(args.build_dir, "venv", "bin", "python")])
    if python is None:
        print("skipped: no venv with fpotiles and numpy ($FPO_VENV or %s/venv; scripts/python-venv makes it)" %
              args.build_dir)
        return 77
    script = os.path.join(work, b.name + ".py")
    with open(script, "w") as f:
        f.write("\n".join(b.lines) + "\n" + PYTHON_CHECK)
    env = dict(os.environ)
    env.pop("FPO_STORE", None)
    print("+ %s %s" % (python, script), flush=True)
    p = subprocess.run([python, script], cwd=work, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                       text=True)
    sys.stdout.write(p.stdout + p.stderr)
    if p.returncode != 0:
        print("%s:%d: the python block exits %d" % (args.readme, b.line, p.returncode), file=sys.stderr)
        return 1
    return 0


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = p.add_subparsers(dest="command", required=True)

    def add(name, func, *options):
        s = sub.add_parser(name)
        s.add_argument("readme")
        for o in options:
            s.add_argument("--" + o, required=True)
        s.set_defaults(func=func)
        return s

    s = add("check", cmd_check)
    s.add_argument("--max-lines", type=int, default=0)
    add("list", cmd_list)
    add("write-snippets", cmd_write_snippets, "out-dir")
    add("run-sh", cmd_run_sh, "block", "fpo", "store", "work", "source")
    add("run-jobs-file", cmd_run_jobs_file, "block", "fpo", "work")
    add("run-program", cmd_run_program, "name", "program", "store", "work")
    add("inline-sqlite", cmd_inline_sqlite, "fpo", "store", "work", "source")
    s = add("installed-programs", cmd_installed_programs, "build-dir", "config", "work", "generator",
            "c-compiler", "cxx-compiler", "datadir")
    s.add_argument("--sanitize-flags", default="")
    add("run-python", cmd_run_python, "block", "work", "build-dir")
    args = p.parse_args()
    return args.func(args)


if __name__ == "__main__":
    sys.exit(main())
