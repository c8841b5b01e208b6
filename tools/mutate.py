#!/usr/bin/env python3
"""mutate.py -- does the test suite notice when the code is wrong?

Applies the single-line mutations listed in tests/mutations.txt, one at a
time, to a copy of the tree (never the working tree), rebuilds the copy
incrementally (one build directory for all mutations), runs the suite,
and reports which mutations the suite kills.  Python's standard library
only.  Run by hand; it is not part of CI:

    python3 tools/mutate.py                    # every mutation (~15-25 min)
    python3 tools/mutate.py --only psd,gain    # those whose file or text matches
    python3 tools/mutate.py --check            # only check that the list applies

The list (tests/mutations.txt) is records separated by blank lines:

    file: blocks/gain.c
    find: y[0] = g * u[0];
    replace: y[0] = g + u[0];
    why: a scalar gain multiplies
    tests: blocks_ suspension          (optional: run these tests first)
    near: static int init(             (optional: see below)
    equivalent: <reason>               (optional: expected to survive)

`find` must occur exactly once in the file (so the list fails loudly when
the code moves on) -- or, with `near`, which must itself occur exactly
once, `find` is its first occurrence after `near`; it is replaced by
`replace` (which may be empty: a dropped statement).  A mutation is KILLED when a test fails (or the suite
times out or crashes), SURVIVED when the whole suite passes.  A mutation
marked `equivalent` is expected to survive, with its reason written down;
if it is killed after all, the report says so.  The copy is built without
-Werror, so that a mutant that only draws a warning still runs.

How it runs: the copy lives in a temporary directory (--work DIR to keep
and reuse one); the suite runs in two passes, the tests named by `tests:`
(or all but the slow number-formatting and plot tests) first and the rest
only if those pass, stopping at the first failure.  Exit status 0 when
every mutation is killed or survives as declared, 1 otherwise, 2 when the
list or the baseline is broken.
"""
import argparse
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def read_list(path):
    """The records of the mutation list, each a dict with its line number."""
    records, current = [], None
    with open(path, encoding="utf-8") as f:
        for number, raw in enumerate(f, 1):
            line = raw.rstrip("\n")
            if line.startswith("#"):
                continue
            if not line.strip():
                if current:
                    records.append(current)
                current = None
                continue
            key, sep, value = line.partition(":")
            if not sep or key not in ("file", "find", "replace", "why", "tests", "near",
                                      "equivalent"):
                sys.exit(f"{path}:{number}: expected 'key: value' with key file, find, "
                         f"replace, why, tests, near or equivalent")
            if current is None:
                current = {"line": number}
            if key in current:
                sys.exit(f"{path}:{number}: '{key}' given twice in one record")
            current[key] = value[1:] if value.startswith(" ") else value
    if current:
        records.append(current)
    for r in records:
        for key in ("file", "find", "replace", "why"):
            if key not in r:
                sys.exit(f"{path}:{r['line']}: the record has no '{key}'")
        r["id"] = f"{os.path.basename(path)}:{r['line']} ({r['file']})"
    return records


def locate(r, text):
    """Where the mutation's `find` starts in text, or a problem (a str)."""
    start = 0
    if "near" in r:
        n = text.count(r["near"])
        if n != 1:
            return f"near '{r['near']}' occurs {n} times in {r['file']}"
        start = text.index(r["near"])
        at = text.find(r["find"], start)
        return at if at >= 0 else f"'{r['find']}' does not follow '{r['near']}'"
    n = text.count(r["find"])
    return text.index(r["find"]) if n == 1 else f"'{r['find']}' occurs {n} times in {r['file']}"


def mutated(r, text):
    at = locate(r, text)
    return text[:at] + r["replace"] + text[at + len(r["find"]):]


def check_applies(records, src):
    """Every mutation finds its text once; returns the problems."""
    problems = []
    for r in records:
        path = os.path.join(src, r["file"])
        try:
            text = open(path, encoding="utf-8").read()
        except OSError as e:
            problems.append(f"{r['id']}: {e}")
            continue
        at = locate(r, text)
        if isinstance(at, str):
            problems.append(f"{r['id']}: {at}")
        elif r["find"] == r["replace"]:
            problems.append(f"{r['id']}: the replacement is the text itself")
    return problems


def copy_tree(dst):
    """The tracked and untracked-but-not-ignored files of the tree, into dst."""
    files = subprocess.run(["git", "ls-files", "-z", "--cached", "--others",
                            "--exclude-standard"], cwd=ROOT, check=True,
                           capture_output=True).stdout.decode().split("\0")
    for name in files:
        if not name or not os.path.isfile(os.path.join(ROOT, name)):
            continue
        target = os.path.join(dst, name)
        os.makedirs(os.path.dirname(target), exist_ok=True)
        if not os.path.exists(target) or open(target, "rb").read() != open(
                os.path.join(ROOT, name), "rb").read():
            # a new mtime, so that ninja rebuilds what changed even when the
            # copy's object is newer (a run interrupted inside a mutation)
            shutil.copy(os.path.join(ROOT, name), target)


def test_names(src):
    with open(os.path.join(src, "tests", "test_list.h"), encoding="utf-8") as f:
        return re.findall(r"^X\((\w+)\)", f.read(), re.M)


def build(build_dir, timeout):
    """0 when the copy builds; the tail of ninja's output otherwise."""
    try:
        p = subprocess.run(["ninja", "-C", build_dir], capture_output=True, text=True,
                           timeout=timeout)
    except subprocess.TimeoutExpired:
        return "the build timed out"
    return 0 if p.returncode == 0 else (p.stdout + p.stderr)[-2000:]


def run_suite(src, build_dir, names, timeout):
    """Run the tests `names` (all when empty); ('fail', test) at the first
    failure, ('timeout', None), ('crash', output) or ('pass', None)."""
    cmd = [os.path.join(build_dir, "tests", "run_tests"), "--blocksim",
           os.path.join(build_dir, "blocksim"), "--srcdir", src] + names
    p = subprocess.Popen(cmd, cwd=src, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                         text=True, start_new_session=True)
    deadline = time.monotonic() + timeout
    result, lines = None, []
    import selectors
    sel = selectors.DefaultSelector()
    sel.register(p.stdout, selectors.EVENT_READ)
    while result is None:
        left = deadline - time.monotonic()
        if left <= 0:
            result = ("timeout", None)
            break
        if not sel.select(timeout=min(left, 1.0)):
            continue
        line = p.stdout.readline()
        if not line:
            break
        lines.append(line)
        if line.startswith("FAIL "):
            result = ("fail", line.split()[1])
    if result is not None:
        try:
            os.killpg(p.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
    p.wait()
    p.stdout.close()
    if result is None:
        summary = re.search(r"^(\d+) passed, (\d+) failed$", "".join(lines), re.M)
        if p.returncode == 0 and summary and summary.group(2) == "0":
            result = ("pass", None)
        else:
            result = ("crash", "".join(lines)[-1500:])
    return result


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--list", default=os.path.join(ROOT, "tests", "mutations.txt"))
    ap.add_argument("--only", help="comma-separated texts: mutations whose file or find match")
    ap.add_argument("--work", help="a directory for the copy and its build (kept, reused)")
    ap.add_argument("--check", action="store_true", help="only check that the list applies")
    ap.add_argument("--timeout", type=float, default=0,
                    help="seconds per suite run (default: 4 times the baseline, at least 60)")
    args = ap.parse_args()

    records = read_list(args.list)
    if args.only:
        wanted = args.only.split(",")
        records = [r for r in records if any(w in r["file"] or w in r["find"] for w in wanted)]
    problems = check_applies(records, ROOT)
    if problems:
        print("the mutation list does not apply:\n  " + "\n  ".join(problems))
        return 2
    if args.check:
        print(f"{len(records)} mutations apply")
        return 0

    work = args.work or tempfile.mkdtemp(prefix="blocksim-mutate-")
    src, build_dir = os.path.join(work, "src"), os.path.join(work, "build")
    os.makedirs(src, exist_ok=True)
    copy_tree(src)
    if not os.path.exists(os.path.join(build_dir, "build.ninja")):
        subprocess.run(["meson", "setup", build_dir, src, "--buildtype=release",
                        "-Dwerror=false"], check=True, capture_output=True)
    print(f"copy and build in {work}")
    failed = build(build_dir, 1800)
    if failed:
        print("the unmutated copy does not build:\n" + failed)
        return 2
    names = test_names(src)
    started = time.monotonic()
    baseline = run_suite(src, build_dir, [], 3600)
    took = time.monotonic() - started
    if baseline[0] != "pass":
        print(f"the unmutated suite does not pass: {baseline}")
        return 2
    timeout = args.timeout or max(60.0, 4 * took)
    print(f"baseline: the suite passes in {took:.1f} s; {len(records)} mutations, "
          f"{timeout:.0f} s each at most\n")

    slow = [n for n in names if n.startswith(("test_numfmt_", "test_plot_"))]
    counts = {"killed": 0, "survived": 0, "equivalent": 0, "stillborn": 0, "wrongly equivalent": 0}
    survivors = []
    for i, r in enumerate(records, 1):
        path = os.path.join(src, r["file"])
        original = open(path, encoding="utf-8").read()
        open(path, "w", encoding="utf-8").write(mutated(r, original))
        t0 = time.monotonic()
        try:
            failed = build(build_dir, 600)
            if failed:
                verdict, detail = "stillborn", failed.strip().splitlines()[-1]
            else:
                if r.get("tests"):
                    first = [n for n in names if any(p in n for p in r["tests"].split())]
                else:
                    first = [n for n in names if n not in slow]
                rest = [n for n in names if n not in first]
                outcome = run_suite(src, build_dir, first, timeout)
                if outcome[0] == "pass" and rest:
                    outcome = run_suite(src, build_dir, rest, timeout)
                if outcome[0] == "pass":
                    verdict, detail = "survived", ""
                else:
                    verdict = "killed"
                    detail = outcome[1] if outcome[0] == "fail" else outcome[0]
        finally:
            open(path, "w", encoding="utf-8").write(original)
        equivalent = "equivalent" in r
        if verdict == "survived" and equivalent:
            verdict = "equivalent"
        elif verdict == "killed" and equivalent:
            verdict = "wrongly equivalent"
        counts[verdict] += 1
        if verdict in ("survived", "stillborn", "wrongly equivalent"):
            survivors.append((r, verdict, detail))
        shown = {"killed": "killed by", "survived": "SURVIVED", "equivalent": "equivalent",
                 "stillborn": "STILLBORN", "wrongly equivalent": "KILLED (listed as equivalent)"}
        print(f"[{i:3d}/{len(records)}] {shown[verdict]:<12} {detail or '':<34.34} "
              f"{time.monotonic() - t0:5.1f} s  {r['file']}: {r['find'].strip()[:60]}",
              flush=True)

    build(build_dir, 1800)               # leave the copy built unmutated
    total = len(records)
    killable = total - counts["equivalent"]
    print(f"\nkilled {counts['killed'] + counts['wrongly equivalent']} of {total} mutations "
          f"({counts['killed']} of the {killable} not listed as equivalent); "
          f"{counts['survived']} survived, {counts['equivalent']} equivalent (expected), "
          f"{counts['stillborn']} did not build")
    for r, verdict, detail in survivors:
        print(f"  {verdict}: {r['id']}: {r['find'].strip()} -> {r['replace'].strip()}"
              f"  ({r['why']}){'  ' + detail if detail else ''}")
    if not args.work:
        shutil.rmtree(work, ignore_errors=True)
    return 0 if not survivors else 1


if __name__ == "__main__":
    sys.exit(main())
