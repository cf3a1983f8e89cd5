#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Runs README.md's examples, taken from README.md itself, so the two cannot drift.

Every fenced block in the README carries a marker comment on the line before it
(blank lines between are allowed):

  <!-- readme-test: sh -->          run it: every command in order, in one work dir
  <!-- readme-test: sh; skip-line "TEXT" (why) -->   ... except the commands holding TEXT
  <!-- readme-test: c -->           compile it as main()'s body (C99) against fpo::runtime, run it
  <!-- readme-test: c++ -->         the same in C++17
  <!-- readme-test: jobs-file -->   validate it with `fpo generate --jobs-file` (an empty shard)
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

Inline code spans that start with `sqlite3 ` are queries too: `inline-sqlite`
runs each in such a work dir (the placeholder store S is a copy of the default
store) and wants output from each.
"""
import argparse
import os
import re
import shutil
import subprocess
import sys
import time

KINDS = ("sh", "c", "c++", "jobs-file", "skip")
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
    return blocks, text, errors


def parse_marker(path, b):
    where = "%s:%d" % (path, b.line)
    if b.marker is None:
        return ["%s: fenced block without a marker: put <!-- readme-test: KIND --> before it "
                "(KIND: %s; skip needs a reason)" % (where, ", ".join(KINDS))]
    parts = [p.strip() for p in re.split(r";\s*(?=skip-line\b)", b.marker)]
    head = parts[0]
    m = re.match(r"^(sh|c\+\+|c|jobs-file|skip)(?![\w+-])\s*(.*)$", head)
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
            subprocess.run([fpo, "export", "--store", store, "--n", "1024", "--seed", "0"], stdout=f,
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
    blocks, _, errors = parse_readme(args.readme)
    for e in errors:
        print(e, file=sys.stderr)
    if errors:
        return 1
    for b in blocks:
        note = " (%s)" % b.reason if b.reason else ""
        print("%s: line %d, ```%s%s" % (b.name, b.line, b.info, note))
    return 0


def cmd_list(args):
    """For CMake: one `name:kind` line per block that runs (a broken README lists nothing)."""
    blocks, _, errors = parse_readme(args.readme)
    if not errors:
        for b in blocks:
            if b.kind != "skip":
                print("%s:%s" % (b.name, b.kind))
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


def cmd_inline_sqlite(args):
    with open(args.readme, encoding="utf-8") as f:
        text = f.read()
    spans = [s for s in re.findall(r"`([^`\n]+)`", text) if s.startswith("sqlite3 ")]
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


def cmd_build_store(args):
    """The default store, afresh, as scripts/quickstart makes it (scripts/make-default-store)."""
    os.makedirs(os.path.dirname(args.store), exist_ok=True)
    for suffix in ("", "-journal"):
        if os.path.exists(args.store + suffix):
            os.remove(args.store + suffix)
    command = ["bash", args.make_script, args.fpo, args.store, str(args.jobs), "--quiet"]
    print("+ " + " ".join(command), flush=True)
    return subprocess.run(command).returncode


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

    add("check", cmd_check)
    add("list", cmd_list)
    add("write-snippets", cmd_write_snippets, "out-dir")
    add("run-sh", cmd_run_sh, "block", "fpo", "store", "work", "source")
    add("run-jobs-file", cmd_run_jobs_file, "block", "fpo", "work")
    add("run-program", cmd_run_program, "name", "program", "store", "work")
    add("inline-sqlite", cmd_inline_sqlite, "fpo", "store", "work", "source")
    s = add("build-store", cmd_build_store, "fpo", "store", "make-script")
    s.add_argument("--jobs", type=int, default=2)
    args = p.parse_args()
    return args.func(args)


if __name__ == "__main__":
    sys.exit(main())
