#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Example outputs quoted in the docs are what the examples print today.

A quoted output is marked in the text (markdown, or a comment of an example's source):

    <!-- example-output ID: COMMAND [| file OUTPUT=DOCFILE ...] -->
    ```
    lines the docs show (a subset of the output, in its order; "..." skips)
    ```
    <!-- /example-output -->

Without COMMAND the block holds prompt lines "$ COMMAND" each followed by what it prints.
The text before "<!--" on the marker line (a comment leader such as " * ") is stripped from
every line of the block. COMMAND's first word is `quasifluid`, `engine-wear`, `chain_layer`,
`surface_on_chain` (the programs of the build tree) or `python3` (the examples under
examples/python with the build's library); relative paths are the source tree's. Commands run in
a scratch directory, so the files they write land there. `file OUTPUT=DOCFILE` says that the
file OUTPUT the command writes is shown by the docs as DOCFILE (relative to the marked file).

Check (default): every quoted line must appear in the output, in order, with the same text
and numbers equal within the precision printed (half a unit of the last digit shown, of the
quote or of the output, whichever is coarser), and every DOCFILE must equal its OUTPUT; the
IDs run are the ones named, or all. TAP output; exit 1 on any difference.
--write: replace the quoted lines and the DOCFILEs by what the commands print today.
--list: print the IDs found.
--commands DOC ...: run every `quasifluid ...` line of the code blocks of DOC that no marker
covers (examples of invocations without a quoted output) and fail on a non-zero exit status.
--expect-ids LIST: fail unless the marker IDs, and the docs whose code blocks show commands,
are exactly those LIST names (lines "ID" and "commands DOC").

Usage: doc_examples.py --source ROOT --build BUILD [--write | --list] [ID ...]
       doc_examples.py --source ROOT --build BUILD --commands DOC ...
       doc_examples.py --source ROOT --build BUILD --expect-ids LIST
"""
import argparse
import os
import pathlib
import re
import shlex
import subprocess
import sys
import tempfile

SCANNED = ["README.md", "docs/*.md", "examples/**/*.c", "examples/**/*.py", "examples/**/*.md"]
OPEN = re.compile(r"^(?P<lead>.*?)<!--\s*example-output\s+(?P<id>[A-Za-z0-9_.-]+)\s*"
                  r"(?::\s*(?P<spec>.*?))?\s*-->\s*$")
CLOSE = re.compile(r"<!--\s*/example-output\s*-->")
# A number as printed: not glued to a word on its left (rk4, x86_64 and C1D are words).
NUMBER = re.compile(r"(?<![A-Za-z_\d.])[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?")
PROGRAMS = {
    "quasifluid": "tools/quasifluid/quasifluid",
    "engine-wear": "examples/engine-wear/engine-wear",
    "chain_layer": "examples/c/chain_layer",
    "surface_on_chain": "examples/c/surface_on_chain",
}
TIMEOUT = 60


class Example:
    def __init__(self, path, start, end, lead, ident, spec):
        self.path, self.start, self.end, self.lead = path, start, end, lead
        self.id = ident
        self.command, self.files = None, []
        if spec:
            parts = [p.strip() for p in spec.split("|")]
            self.command = parts[0] or None
            for p in parts[1:]:
                m = re.fullmatch(r"file\s+(\S+)=(\S+)", p)
                if not m:
                    raise SystemExit("%s:%d: bad marker part '%s'" % (path, start + 1, p))
                self.files.append((m.group(1), m.group(2)))


def find_examples(root):
    found = []
    for pattern in SCANNED:
        for path in sorted(root.glob(pattern)):
            lines = path.read_text().splitlines()
            i = 0
            while i < len(lines):
                m = OPEN.match(lines[i])
                if m:
                    j = i + 1
                    while j < len(lines) and not CLOSE.search(lines[j]):
                        j += 1
                    if j == len(lines):
                        raise SystemExit("%s:%d: example-output not closed" % (path, i + 1))
                    found.append(Example(path, i, j, m.group("lead"), m.group("id"),
                                         m.group("spec")))
                    i = j
                i += 1
    ids = [e.id for e in found]
    dup = sorted({i for i in ids if ids.count(i) > 1})
    if dup:
        raise SystemExit("example ids used twice: %s" % ", ".join(dup))
    return found


def strip_lead(line, lead):
    """The block line without the marker's comment leader (a line indented less than a
    leader of blanks loses its blanks)."""
    if line.startswith(lead):
        return line[len(lead):]
    if line.strip() == lead.strip():
        return ""
    return line.lstrip() if not lead.strip() else line


def block_lines(ex):
    """(index in file, text) of the quoted lines: fences and blank lines left out."""
    lines = ex.path.read_text().splitlines()
    out = []
    for k in range(ex.start + 1, ex.end):
        text = strip_lead(lines[k], ex.lead)
        if text.strip().startswith("```") or not text.strip():
            continue
        out.append((k, text))
    return out


def run(command, source, build, cwd):
    """stdout then stderr of command, and its exit status."""
    argv = shlex.split(command)
    env = dict(os.environ)
    env["QUASIFLUID_LIBRARY"] = str(build / "lib" / "libquasifluid.so.1")
    env["PYTHONPATH"] = str(source / "bindings" / "python")
    env.pop("QUASIFLUID_NO_NUMPY", None)
    if argv[0] in PROGRAMS:
        argv[0] = str(build / PROGRAMS[argv[0]])
    elif argv[0] == "python3":
        argv[0] = sys.executable
    else:
        raise SystemExit("unknown program '%s' in example command: %s" % (argv[0], command))
    r = subprocess.run(argv, cwd=cwd, env=env, capture_output=True, text=True,
                       timeout=TIMEOUT)
    return r.stdout + r.stderr, r.returncode


def skeleton(line):
    return " ".join(NUMBER.sub("#", line).split())


def quantum(token):
    """Half a unit of the last digit printed."""
    m = re.fullmatch(r"[-+]?(\d*)\.?(\d*)(?:[eE]([-+]?\d+))?", token)
    decimals = len(m.group(2)) if "." in token else 0
    exponent = int(m.group(3)) if m.group(3) else 0
    return 0.5 * 10.0 ** (exponent - decimals)


def agreeing(quoted, printed):
    """((whether the first number agrees, how many do), whether all do) for a quoted line
    against a printed one: the first number of a table row is usually its key."""
    a, b = NUMBER.findall(quoted), NUMBER.findall(printed)
    agree = [abs(float(x) - float(y)) <= max(quantum(x), quantum(y)) * (1 + 1e-9)
             for x, y in zip(a, b)]
    return (bool(agree and agree[0]), sum(agree)), len(a) == len(b) == sum(agree)


def align(quoted, output):
    """For every quoted line, the output line it stands for (None if its text is not in the
    output after the previous one) and whether the numbers agree."""
    result, pos = [], 0
    for q in quoted:
        if q.strip() == "...":
            result.append(("...", True))
            continue
        shape = skeleton(q)
        candidates = [i for i in range(pos, len(output)) if skeleton(output[i]) == shape]
        if not candidates:
            result.append((None, False))
            continue
        # the line it stands for: the first that agrees in the most numbers (a table row
        # whose value changed is still found by its other columns)
        scored = [(agreeing(q, output[i]), i) for i in candidates]
        best = max(score for (score, _), _ in scored)
        pick, exact = next((i, ok) for (score, ok), i in scored if score == best)
        result.append((output[pick], exact))
        pos = pick + 1
    return result


def indent(text):
    return len(text) - len(text.lstrip(" "))


def evaluate(ex, source, build):
    """What one example prints against what the docs quote: (problems, edits {file line:
    printed line}, whole [(command, output lines)] when the quote's shape no longer matches,
    produced {DOCFILE: bytes}, the block's own indentation)."""
    quoted = block_lines(ex)
    problems, edits, outputs, produced, shifts = [], {}, [], {}, []
    reshaped = False
    with tempfile.TemporaryDirectory(prefix="qf-doc-example-") as tmp:
        tmpdir = pathlib.Path(tmp)
        for entry in ("examples", "bindings"):  # relative paths as in the source tree
            os.symlink(source / entry, tmpdir / entry)
        if ex.command:
            groups = [(ex.command, quoted)]
        else:
            groups, current = [], None
            for k, text in quoted:
                if text.lstrip().startswith("$ "):
                    current = (text.lstrip()[2:].strip(), [])
                    groups.append(current)
                elif current is None:
                    problems.append("line %d: output before any '$ COMMAND'" % (k + 1))
                else:
                    current[1].append((k, text))
        for command, lines in groups:
            output, status = run(command, source, build, tmpdir)
            out_lines = output.splitlines()
            if ex.command and status != 0:
                problems.append("'%s' exited with %d:" % (command, status))
                problems += out_lines
                continue
            matched = align([t for _, t in lines], out_lines)
            outputs.append((command, out_lines))
            reshaped = reshaped or any(m is None for m, _ in matched)
            for (k, text), (printed, same) in zip(lines, matched):
                if printed == "...":
                    continue
                if printed is None:
                    problems.append("%s:%d: not in the output of '%s': %s"
                                    % (ex.path.name, k + 1, command, text.strip()))
                    continue
                shifts.append(indent(text) - indent(printed))
                if not same:
                    problems.append("%s:%d: the docs quote\n  %s\n'%s' prints\n  %s"
                                    % (ex.path.name, k + 1, text.strip(), command,
                                       printed.strip()))
                    edits[k] = printed
        for out_name, doc_name in ex.files:
            made = tmpdir / out_name
            shown = ex.path.parent / doc_name
            if not made.is_file():
                problems.append("'%s' wrote no %s" % (ex.command, out_name))
                continue
            produced[shown] = made.read_bytes()
            if not shown.is_file() or shown.read_bytes() != produced[shown]:
                problems.append("%s differs from the %s that '%s' writes today"
                                % (doc_name, out_name, ex.command))
    if shifts:
        base = max(0, min(shifts))
    else:
        base = min([indent(t) for _, t in quoted] or [0])
    return problems, edits, outputs if reshaped else [], produced, base


def rewrite(ex, edits, whole, base):
    """Puts today's output into the file: line by line where the quote still has the
    output's shape, else the whole output in place of the quote."""
    lines = ex.path.read_text().splitlines(keepends=True)
    pad = ex.lead + " " * base

    def line(text):
        return (pad + text).rstrip() + "\n"

    if whole:
        block = [strip_lead(l.rstrip("\n"), ex.lead) for l in lines[ex.start + 1:ex.end]]
        fence = [b.strip() for b in block if b.strip().startswith("```")]
        body = [line(fence[0])] if fence else []
        for command, out_lines in whole:
            if not ex.command:
                body.append(line("$ " + command))
            body += [line(o) for o in out_lines]
        if fence:
            body.append(line("```"))
        lines[ex.start + 1:ex.end] = body
    else:
        for k, printed in edits.items():
            lines[k] = line(printed)
    ex.path.write_text("".join(lines))


def documented_commands(path, examples):
    """(line number, command) of the `quasifluid` invocations shown in the code blocks
    (fenced, or indented by 4) of a markdown file, outside the example-output markers."""
    covered, quoted = set(), {e.command for e in examples if e.command}
    for e in examples:
        if e.path == path:
            covered.update(range(e.start, e.end + 1))
    out, fenced = [], False
    for no, line in enumerate(path.read_text().splitlines()):
        if line.strip().startswith("```"):
            fenced = not fenced
            continue
        if no in covered or not (fenced or line.startswith("    ")):
            continue
        text = line.strip()
        if text.startswith("$ "):
            text = text[2:]
        words = shlex.split(text, comments=True) if text.startswith("quasifluid") else []
        if not words or words[0] != "quasifluid" or (len(words) > 1 and words[1].endswith(":")):
            continue
        if ">" in words:  # the shell's redirection is not part of the command
            words = words[:words.index(">")]
        if shlex.join(words) not in quoted:  # run by its example test already
            out.append((no + 1, shlex.join(words)))
    return out


def run_commands(docs, source, build, examples):
    checks = [(doc, no, cmd) for doc in docs
              for no, cmd in documented_commands(source / doc, examples)]
    print("1..%d" % len(checks))
    failed = 0
    for n, (doc, no, cmd) in enumerate(checks, 1):
        with tempfile.TemporaryDirectory(prefix="qf-doc-command-") as tmp:
            for entry in ("examples", "bindings"):
                os.symlink(source / entry, pathlib.Path(tmp) / entry)
            output, status = run(cmd, source, build, tmp)
        if status == 0:
            print("ok %d - %s:%d: %s" % (n, doc, no, cmd))
        else:
            failed += 1
            print("not ok %d - %s:%d: %s (exit status %d)" % (n, doc, no, cmd, status))
            for line in output.splitlines()[-10:]:
                print("#   " + line)
    return 1 if failed else 0


def check_index(listing, source, examples):
    entries = [l.split() for l in open(listing) if l.strip() and not l.startswith("#")]
    listed_ids = sorted(e[0] for e in entries if e[0] != "commands")
    listed_docs = sorted(e[1] for e in entries if e[0] == "commands")
    found_ids = sorted(e.id for e in examples)
    found_docs = sorted(str(p.relative_to(source)) for pattern in ("README.md", "docs/*.md")
                        for p in sorted(source.glob(pattern))
                        if documented_commands(p, examples))
    print("1..2")
    status = 0
    for n, (what, listed, found) in enumerate([("quoted example outputs", listed_ids,
                                                found_ids),
                                               ("docs that show commands", listed_docs,
                                                found_docs)], 1):
        if listed == found:
            print("ok %d - every one of the %s is registered" % (n, what))
            continue
        status = 1
        print("not ok %d - the %s and %s differ" % (n, what, listing))
        print("#   only in the docs: %s" % " ".join(sorted(set(found) - set(listed))))
        print("#   only in the list: %s" % " ".join(sorted(set(listed) - set(found))))
    return status


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--source", required=True, type=pathlib.Path)
    ap.add_argument("--build", required=True, type=pathlib.Path)
    ap.add_argument("--write", action="store_true")
    ap.add_argument("--list", action="store_true")
    ap.add_argument("--expect-ids", metavar="FILE",
                    help="fail unless the ids and docs with commands are those FILE lists")
    ap.add_argument("--commands", action="store_true",
                    help="run the commands shown in the code blocks of the docs named")
    ap.add_argument("ids", nargs="*", help="example ids (docs with --commands)")
    args = ap.parse_args()
    source, build = args.source.resolve(), args.build.resolve()
    examples = find_examples(source)
    if args.list:
        for e in examples:
            print(e.id)
        return 0
    if args.expect_ids:
        return check_index(args.expect_ids, source, examples)
    if args.commands:
        return run_commands(args.ids, source, build, examples)
    chosen = [e for e in examples if not args.ids or e.id in args.ids]
    unknown = set(args.ids) - {e.id for e in examples}
    if unknown:
        raise SystemExit("no example with id %s" % ", ".join(sorted(unknown)))
    if not args.write:
        print("1..%d" % len(chosen))
    failed = 0
    # rewrite from the bottom of each file up, so that line numbers stay valid
    for n, ex in enumerate(sorted(chosen, key=lambda e: (str(e.path), -e.start)), 1):
        problems, edits, whole, produced, base = evaluate(ex, source, build)
        if args.write:
            if edits or whole:
                rewrite(ex, edits, whole, base)
            for shown, data in produced.items():
                shown.write_bytes(data)
            print("%s %s (%s)" % ("updated" if problems else "current", ex.id,
                                  ex.path.relative_to(source)))
            continue
        if problems:
            failed += 1
            print("not ok %d - %s (%s)" % (n, ex.id, ex.path.relative_to(source)))
            for p in problems:
                for line in p.splitlines():
                    print("#   " + line)
            print("#   refresh: %s --source %s --build %s --write %s"
                  % (sys.argv[0], source, build, ex.id))
        else:
            print("ok %d - %s (%s)" % (n, ex.id, ex.path.relative_to(source)))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
