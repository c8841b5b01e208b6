#!/usr/bin/env python3
"""doc_outputs.py -- do the docs show what the commands really print?

The docs paste the output of commands into indented (four-space) blocks:

        $ blocksim run models/suspension.yaml -p c1=1000 --out out/c1000
        models/suspension.yaml: complete, t = 60

        scope 'fig11_bounce'  -> out/c1000/fig11_bounce.csv
        ...

For each markdown file given, this script runs every such command with
the built program and compares what it prints with what the doc shows.
Python's standard library only.

    python3 tools/doc_outputs.py docs/*.md README.md          # check; exit 1 if stale
    python3 tools/doc_outputs.py --update docs/*.md README.md # rewrite stale blocks
    python3 tools/doc_outputs.py --blocksim build-asan/blocksim docs/suspension.md

Which blocks, which commands
  - A block is checked when its first line is `$ blocksim ...`, or
    `$ awk ...` (which reads what the file's earlier commands wrote, e.g.
    a row of a CSV file; see CHECKED_PROGRAMS).  Blocks inside ``` fences
    are not indented blocks and are ignored.  A block that starts with any
    other command (`$ build/tests/run_tests`, whose lines carry timings)
    is prose, not checked.
  - Inside a checked block every line starting with `$ ` is a command;
    a command line ending in `\\` continues on the next line.  The lines
    after a command, up to the next command or the end of the block, are
    its output.  A leading `blocksim` is replaced by the program given
    with --blocksim (default build/blocksim); the command runs with
    /bin/sh, so quotes and continuation lines mean what they mean to a
    reader's shell.
  - Not run at all: `blocksim lab` (a server that runs until stopped) and
    any command whose text contains the comment `# not run`.
  - A command shown with no output lines is run (a later command may read
    what it wrote) and must exit with status 0; what it prints is not
    compared -- the doc shows the command, not its output.

Where the commands run
  All commands of one markdown file run in order in one scratch directory
  holding a fresh copy of the repository's models/, tests/, bench/,
  examples/ and docs/ (a few MB), so relative paths in the docs work,
  files written by one command (`--csv partg.csv`, `--out out/partd`) can
  be read by the next, and nothing is ever written into the tree, not
  even by `blocksim graph ... -o docs/images/fig11.svg`.  The directory
  is removed afterwards.

How output is compared
  - The command's stdout is compared line by line with the doc's lines;
    if it also wrote to stderr, stdout followed by stderr (and stderr
    followed by stdout) are accepted as well, for docs that show both.
  - Trailing white space is ignored on every line, and trailing blank
    lines at the end of the output and of the doc's lines.
  - A doc line that is exactly `...` matches any run of output lines,
    empty included (the doc elides).  Everything else must be equal.
  - Output that legitimately differs from run to run is normalised, on
    both sides, by the short list NORMALISE below (the scratch directory's
    path, wall-clock durations in parentheses, process ids, elapsed_ms /
    cpu_ms in JSON).  Nothing else is relaxed: a number that changes in
    its last digit is stale.

--update rewrites each stale output block with the real output (stdout;
stdout then stderr when the doc showed a line of stderr's or the command
wrote only to stderr, as an error message does).  A block
without `...` is replaced whole.  A block with elisions stays an
excerpt: each line the doc kept is looked for, in order, in the new
output (exactly, else by its leading words, e.g. `fig8_x [mm]` or
`signal final` when the numbers or the columns changed), each run of
kept lines becomes the output's current lines from the first to the last
found, and every stretch of output between them (and before the first,
after the last) becomes a `...` line.  Kept lines that are no longer in
the output are dropped.  Review the result with `git diff`: a number
that moved is a finding, not noise.

Exit status: 0 when every checked block matches (or, with --update, when
every stale block could be rewritten), 1 otherwise, after a list of the
mismatches: file:line of the command, the command, and the first
differing line.
"""

import argparse
import os
import re
import shlex
import shutil
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# Directories of the repository copied into the scratch directory.
COPIED_DIRS = ("models", "tests", "bench", "examples", "docs")

# The programs whose blocks are checked: blocksim, and awk for the docs
# that read a row out of a file an earlier command wrote.
CHECKED_PROGRAMS = ("blocksim", "awk")

# Seconds one command may take before it counts as a failure.
TIMEOUT = 300

# Commands never run: (regular expression on the command text, why).
SKIPPED = (
    (re.compile(r"^\s*blocksim\s+lab\b"), "blocksim lab serves until stopped"),
    (re.compile(r"#\s*not run\b"), "marked '# not run'"),
)

# What varies from run to run, normalised on both sides before comparing
# (besides the scratch directory's path, which normaliser() removes).
NORMALISE = (
    (re.compile(r"\((\d+(\.\d+)?) ?(s|ms)\)"), r"(<time> \3)"),   # "(0.06 s)"
    (re.compile(r"\bpid \d+\b"), "pid <pid>"),                     # "pid 12345"
    (re.compile(r'"(elapsed_ms|cpu_ms)": *[0-9.e+-]+'), r'"\1": <ms>'),
)

ELISION = "..."


# ------------------------------------------------------------------------
# Reading the blocks
# ------------------------------------------------------------------------

class Command:
    """One `$ ...` command of a block and the doc's lines of its output."""

    def __init__(self, path, line, text, first, end):
        self.path = path        # the markdown file
        self.line = line        # 1-based line of the `$` in the file
        self.text = text        # the command, continuation lines joined by newlines
        self.first = first      # 0-based index in the file of the first output line
        self.end = end          # one past the last output line (trailing blanks excluded)
        self.shown = []         # the doc's output lines, indentation removed

    def title(self):
        one = " ".join(part.rstrip("\\").strip() for part in self.text.split("\n"))
        return one if len(one) <= 100 else one[:97] + "..."


def indented(line):
    return line.startswith("    ") or line.startswith("\t")


def dedent(line):
    if line.startswith("\t"):
        return line[1:].rstrip()
    return line[4:].rstrip()


def read_commands(path, lines):
    """The commands of the checked blocks of one markdown file, in order."""
    commands = []
    fence = None
    i = 0
    n = len(lines)
    while i < n:
        line = lines[i]
        stripped = line.lstrip(" ")
        if len(line) - len(stripped) < 4 and (stripped.startswith("```") or
                                              stripped.startswith("~~~")):
            mark = stripped[:3]
            fence = None if fence == mark else (fence or mark)
            i += 1
            continue
        if fence or not indented(line) or (i > 0 and lines[i - 1].strip() != ""):
            i += 1
            continue
        # An indented block: indented lines and blank lines, trailing blanks excluded.
        start = i
        while i < n and (indented(lines[i]) or lines[i].strip() == ""):
            i += 1
        end = i
        while end > start and lines[end - 1].strip() == "":
            end -= 1
        words = dedent(lines[start]).split()
        if len(words) > 1 and words[0] == "$" and words[1] in CHECKED_PROGRAMS:
            commands.extend(split_block(path, lines, start, end))
    return commands


def split_block(path, lines, start, end):
    """The commands of the block lines[start:end]."""
    commands = []
    j = start
    while j < end:
        text = dedent(lines[j])
        if not text.startswith("$ "):
            j += 1          # cannot happen for the first line; stray text otherwise
            continue
        line = j + 1
        parts = [text[2:]]
        while parts[-1].endswith("\\") and j + 1 < end:
            j += 1
            parts.append(dedent(lines[j]))
        j += 1
        first = j
        while j < end and not dedent(lines[j]).startswith("$ "):
            j += 1
        last = j
        while last > first and lines[last - 1].strip() == "":
            last -= 1
        command = Command(path, line, "\n".join(parts), first, last)
        command.shown = [dedent(l) if l.strip() else "" for l in lines[first:last]]
        commands.append(command)
    return commands


# ------------------------------------------------------------------------
# Running
# ------------------------------------------------------------------------

def skip_reason(command):
    for pattern, why in SKIPPED:
        if pattern.search(command.text):
            return why
    return None


def make_scratch():
    scratch = tempfile.mkdtemp(prefix="doc_outputs.")
    for name in COPIED_DIRS:
        source = os.path.join(ROOT, name)
        if os.path.isdir(source):
            shutil.copytree(source, os.path.join(scratch, name), symlinks=True)
    return scratch


def run(command, blocksim, scratch):
    """(exit status or None on timeout, stdout lines, stderr lines)."""
    text = command.text
    match = re.match(r"(\s*)blocksim\b", text)
    if match:
        text = match.group(1) + shlex.quote(blocksim) + text[match.end():]
    env = dict(os.environ)
    env["BLOCKSIM_SOURCE"] = "never"
    # the program under test first on the path, for anything that runs `blocksim` itself
    env["PATH"] = os.path.dirname(blocksim) + os.pathsep + env.get("PATH", "")
    try:
        done = subprocess.run(["/bin/sh", "-c", text], cwd=scratch, env=env,
                              stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                              stderr=subprocess.PIPE, timeout=TIMEOUT)
    except subprocess.TimeoutExpired:
        return None, [], ["(timed out after %d s)" % TIMEOUT]
    return (done.returncode, as_lines(done.stdout), as_lines(done.stderr))


def as_lines(data):
    lines = [l.rstrip() for l in data.decode("utf-8", "replace").split("\n")]
    while lines and lines[-1] == "":
        lines.pop()
    return lines


# ------------------------------------------------------------------------
# Comparing: doc lines with `...` against output lines
# ------------------------------------------------------------------------

def normaliser(scratch):
    scratch_path = re.compile(re.escape(os.path.realpath(scratch)) + "/|" +
                              re.escape(scratch) + "/")

    def normalise(line):
        line = scratch_path.sub("", line)
        for pattern, replacement in NORMALISE:
            line = pattern.sub(replacement, line)
        return line
    return normalise


def compare(shown, output, normalise):
    """None if the doc's lines match the output, else (doc index, text)
    describing the first difference (doc index into `shown`, or None)."""
    doc = [normalise(l) for l in shown]
    out = [normalise(l) for l in output]
    # Indices of the doc lines, grouped into runs between elisions.
    runs = []               # (elided before it?, [indices into doc])
    wild = False
    current = None
    for k, line in enumerate(doc):
        if line.strip() == ELISION:
            wild = True
            current = None
            continue
        if current is None:
            current = (wild, [])
            runs.append(current)
            wild = False
        current[1].append(k)
    wild_end = wild
    if not runs:
        return None if (wild_end or not out) else (None, "output not shown: " + out[0])
    pos = 0
    for r, (wild_before, indices) in enumerate(runs):
        run_lines = [doc[k] for k in indices]
        last = r == len(runs) - 1
        if not wild_before:
            candidates = [pos]
        elif last and not wild_end:
            candidates = [len(out) - len(run_lines)] if len(out) - len(run_lines) >= pos else []
        else:
            candidates = range(pos, len(out) - len(run_lines) + 1)
        found = None
        for p in candidates:
            if out[p:p + len(run_lines)] == run_lines:
                found = p
                break
        if found is None:
            return first_difference(doc, indices, out, pos, wild_before)
        pos = found + len(run_lines)
    if pos < len(out) and not wild_end:
        return (None, "the output goes on: %r" % out[pos])
    return None


def first_difference(doc, indices, out, pos, wild_before):
    """Where the run doc[indices] fails against out[pos:]: the start that
    matches the most of its leading lines (only pos itself when the run is
    anchored there)."""
    starts = range(pos, max(pos, len(out)) + 1) if wild_before else [pos]
    best, best_k = pos, -1
    for p in starts:
        k = 0
        while k < len(indices) and p + k < len(out) and out[p + k] == doc[indices[k]]:
            k += 1
        if k > best_k:
            best, best_k = p, k
    k = best_k
    if k == len(indices):       # the run matches, but not at the end of the output
        got = out[best + k] if best + k < len(out) else "(end of output)"
        return (indices[-1], "after %r the output goes on: %r" % (doc[indices[-1]], got))
    d = indices[k]
    if wild_before and k == 0:
        return (d, "not in the output: %r" % doc[d])
    got = out[best + k] if best + k < len(out) else "(end of output)"
    return (d, "doc: %r\n      run: %r" % (doc[d], got))


# ------------------------------------------------------------------------
# Updating: the real output, keeping the doc's elisions
# ------------------------------------------------------------------------

NUMBER = re.compile(r"^[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$")


def key(line):
    """A line's identity when its numbers or columns change: its leading
    words up to the first number (at most two), else its first word."""
    words = line.split()
    lead = []
    for word in words:
        if NUMBER.match(word) or len(lead) == 2:
            break
        lead.append(word)
    if lead:
        return " ".join(lead)
    return words[0] if words else ""


def excerpt(shown, output, normalise):
    """The doc's excerpt of `output`: see the module comment."""
    if not any(l.strip() == ELISION for l in shown):
        return list(output)
    out_norm = [normalise(l) for l in output]
    out_keys = [key(l) for l in out_norm]
    regions = []            # [first, last] of the output lines of each run of kept lines
    cursor = 0
    previous_was_kept = False
    for line in shown:
        if line.strip() == ELISION:
            previous_was_kept = False
            continue
        norm = normalise(line)
        found = None
        # The next output line, if it is this one (same text or same key);
        # else the first exact occurrence after the cursor; else the first by key.
        if previous_was_kept and cursor < len(output) and \
                (out_norm[cursor] == norm or out_keys[cursor] == key(norm)):
            found = cursor
        if found is None:
            found = next((p for p in range(cursor, len(output)) if out_norm[p] == norm), None)
        if found is None:
            found = next((p for p in range(cursor, len(output))
                          if out_keys[p] == key(norm)), None)
        if found is None:
            continue                # no longer printed: dropped
        if previous_was_kept and regions:
            regions[-1][1] = found  # (a run that grew keeps the lines in between)
        else:
            regions.append([found, found])
        cursor = found + 1
        previous_was_kept = True
    result = []
    position = 0
    for first, last in regions:
        if first > position:
            result.append(ELISION)
        result.extend(output[first:last + 1])
        position = last + 1
    if position < len(output) or not regions:
        result.append(ELISION)
    return result


# ------------------------------------------------------------------------
# Main
# ------------------------------------------------------------------------

def check_file(path, blocksim, update, problems):
    with open(path, encoding="utf-8") as f:
        text = f.read()
    lines = text.split("\n")
    commands = read_commands(path, lines)
    shown_name = path
    replacements = []       # (first, end, new lines)
    counts = {"checked": 0, "skipped": 0, "stale": 0}
    scratch = make_scratch()
    try:
        normalise = normaliser(scratch)
        for command in commands:
            where = "%s:%d" % (shown_name, command.line)
            why = skip_reason(command)
            if why:
                counts["skipped"] += 1
                continue
            counts["checked"] += 1
            status, out, err = run(command, blocksim, scratch)
            if not command.shown:
                if status != 0:
                    problems.append("%s: %s\n      exits with %s: %s" % (
                        where, command.title(), status, (err or out or [""])[-1]))
                continue
            candidates = [out]
            if err:
                candidates += [out + err, err + out]
            failures = [compare(command.shown, c, normalise) for c in candidates]
            if any(f is None for f in failures):
                continue
            counts["stale"] += 1
            doc_index, message = failures[0 if out or not err else 1]
            line = command.line if doc_index is None else command.first + doc_index + 1
            note = "" if status == 0 else " (exit status %s)" % status
            problems.append("%s: %s%s\n      at line %d: %s" % (
                where, command.title(), note, line, message))
            if update:
                shows_err = not out or any(l in command.shown for l in err)
                real = out + err if shows_err else out
                new = excerpt(command.shown, real, normalise)
                replacements.append((command.first, command.end,
                                     ["    " + l if l else "" for l in new]))
    finally:
        shutil.rmtree(scratch, ignore_errors=True)
    if update and replacements:
        for first, end, new in sorted(replacements, reverse=True):
            lines[first:end] = new
        with open(path, "w", encoding="utf-8") as f:
            f.write("\n".join(lines))
    return counts


def main():
    parser = argparse.ArgumentParser(
        description="Check (or --update) the command output pasted in markdown files.")
    parser.add_argument("files", nargs="+", help="markdown files")
    parser.add_argument("--blocksim", default=os.path.join(ROOT, "build", "blocksim"),
                        help="the program to run for `blocksim` (default build/blocksim)")
    parser.add_argument("--update", action="store_true",
                        help="rewrite stale blocks with the real output")
    args = parser.parse_args()
    blocksim = os.path.abspath(args.blocksim)
    if not os.access(blocksim, os.X_OK):
        print("doc_outputs.py: %s is not an executable program (build it, or "
              "give --blocksim)" % args.blocksim, file=sys.stderr)
        return 2
    problems = []
    total = {"checked": 0, "skipped": 0, "stale": 0}
    for path in args.files:
        counts = check_file(path, blocksim, args.update, problems)
        for name in total:
            total[name] += counts[name]
    for problem in problems:
        print(problem)
    verb = "rewritten" if args.update else "stale"
    print("doc_outputs.py: %d commands run, %d skipped, %d %s" % (
        total["checked"], total["skipped"], total["stale"], verb))
    failed_to_run = [p for p in problems if "\n      exits with " in p]
    if args.update:
        return 1 if failed_to_run else 0
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
