#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The user-facing text speaks to users and stands on its own.

Scans docs/, README.md, the public headers, the Python package, the examples, the sources of
the library and of the program, and the help of every `quasifluid` subcommand for references that only make sense inside the project's own
way of working: a physics.md that is not in the repository, issue numbers, "the card", "the
brief", "the lead", sessions, absolute paths of a particular machine. Each finding is printed
as FILE:LINE: the rule and the line. TAP output.

Usage: check_wording.py SOURCE_ROOT [QUASIFLUID]
"""
import pathlib
import re
import subprocess
import sys

# (name, pattern): a match is a finding. Case-insensitive.
RULES = [
    ("a physics.md outside the repository", r"(?<![\w-])physics\.md"),
    ("an issue number", r"\bissues?\s*#?\d+|(?:^|[\s(])#\d{1,5}\b"),
    ("the project's issues", r"\bthe issue(?:'s|s)?\b"),
    ("the card", r"\b(?:design\s+)?cards?\b(?:'s)?"),
    ("the brief", r"\b(?:the|task|our|a)\s+brief\b"),
    ("the lead", r"\b(?:the|by|to)\s+lead\b(?!\s*(?:time|in|out|of|-|to))"),
    ("a session", r"\bsessions?\b"),
    ("a machine path", r"(?<![\w.~])/(?:work|home|root|tmp|mnt|scratch)/"),
    ("a workplace tool", r"\bfarm-(?:bench|studio)\b"),
]
COMPILED = [(name, re.compile(p, re.IGNORECASE)) for name, p in RULES]

# Each must be caught (by the rule named), each allowed line must pass: the checker can fail.
MUST_CATCH = [
    ("a physics.md outside the repository", "specification `physics.md` §2 and §8.1"),
    ("a physics.md outside the repository", "(physics.md §4.1 [P])"),
    ("an issue number", "Part 1 (issue 5) is the elastic medium"),
    ("an issue number", "numerical extremes (issue 2)"),
    ("the project's issues", "over the issue's million create/close cycles"),
    ("the card", "where we deviate from the design card"),
    ("the card", "Status codes beyond the card's list"),
    ("the brief", "the \"eta dv/r0\" the task brief names for M8"),
    ("the lead", "found numerically by the lead"),
    ("the lead", "not done, left to the lead."),
    ("a session", "the two runs of this session"),
    ("a machine path", "`/work/shared/design.md` calls its contents examples"),
    ("a machine path", "see /home/user/notes.txt"),
    ("an issue number", "fixed in (#14)"),
]
MUST_PASS = [
    " * @brief The multi-layer Tomlinson-sheet chain, eq. (2) of Popov & Psakhie (2006).",
    "both in the same issue of Tribology International as [PP06]",
    "the physics: [physics-chain.md](physics-chain.md) §3",
    "docs/physics-wear.md §6",
    "installs into /usr/local/lib/python3/dist-packages",
    "the wildcard in `global:`",
    '<polyline stroke="#333333" fill="#1f77b4"/>',
    "#define QF_MAX 12",
]


def findings(text):
    """(line number, rule name, line) of every finding in text."""
    out = []
    for no, line in enumerate(text.splitlines(), 1):
        for name, rx in COMPILED:
            if rx.search(line):
                out.append((no, name, line.strip()))
    return out


def self_test():
    problems = []
    for name, line in MUST_CATCH:
        if name not in [f[1] for f in findings(line)]:
            problems.append("not caught as %s: %s" % (name, line))
    for line in MUST_PASS:
        for _, name, _ in findings(line):
            problems.append("flagged as %s but allowed: %s" % (name, line))
    return problems


def user_files(root):
    """The files users read: docs, README, headers, the Python package, the examples; and
    the sources of the library and the program, whose comments and strings (parameter docs,
    messages, help) reach users too."""
    pats = ["README.md", "docs/**/*.md", "docs/**/*.svg", "include/**/*.h", "include/**/*.h.in",
            "bindings/python/quasifluid/*.py", "bindings/python/*.toml", "bindings/python/*.md",
            "examples/**/*.c", "examples/**/*.py", "examples/**/*.md", "examples/**/Makefile",
            "examples/**/*.csv", "lib/**/*.c", "lib/**/*.h", "tools/**/*.c", "tools/**/*.h",
            "tools/*.sh"]
    seen = []
    for p in pats:
        for f in sorted(root.glob(p)):
            if f.is_file() and f not in seen:
                seen.append(f)
    return seen


def help_texts(cli):
    """(label, text) of `quasifluid --help` and of every subcommand's --help and
    --help-markdown."""
    def run(*args):
        r = subprocess.run([cli, *args], capture_output=True, text=True, timeout=30)
        return r.stdout + r.stderr
    top = run("--help")
    out = [("quasifluid --help", top)]
    # subcommands are listed as indented lines "  name   summary"
    for m in re.finditer(r"^\s{2,}([a-z][a-z0-9_-]*)\s{2,}\S", top, re.MULTILINE):
        sub = m.group(1)
        out.append(("quasifluid %s --help" % sub, run(sub, "--help")))
        out.append(("quasifluid %s --help-markdown" % sub, run(sub, "--help-markdown")))
    return out


def main():
    root = pathlib.Path(sys.argv[1])
    cli = sys.argv[2] if len(sys.argv) > 2 else None
    sources = [(str(f.relative_to(root)), f.read_text(errors="replace"))
               for f in user_files(root)]
    checks = [("the checker catches what it must and passes what it may", None)]
    checks += [(label, text) for label, text in sources]
    if cli:
        helps = help_texts(cli)
        checks.append(("quasifluid lists subcommands", None))
        checks += helps
    print("1..%d" % len(checks))
    failed = 0
    for n, (label, text) in enumerate(checks, 1):
        if label.startswith("the checker"):
            problems = self_test()
        elif label == "quasifluid lists subcommands":
            problems = [] if len(helps) > 3 else ["no subcommands found in quasifluid --help"]
        else:
            problems = ["%s:%d: %s: %s" % (label, no, name, line)
                        for no, name, line in findings(text)]
        if problems:
            failed += 1
            print("not ok %d - %s" % (n, label))
            for p in problems:
                print("#   " + p)
        else:
            print("ok %d - %s" % (n, label))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
