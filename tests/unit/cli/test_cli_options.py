#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The command line every subcommand shares, run as a user would.

Usage: test_cli_options.py QUASIFLUID [ENGINE_WEAR_EXAMPLE DUTY_CYCLE_CSV]   (output: TAP)

Common flags (--no-files everywhere, an option's PATH never taken from the next option), names
a command refuses instead of ignoring, the nearest name offered for a typo, summaries that do
not describe what was not used, and plots a reader can read (legend inside, few tick labels,
a dense PSD thinned to what the picture shows). Parameter names come from each command's
--help, so nothing here is a copy of the tables.
"""
import json
import math
import os
import re
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

from tap import case, run_cases

QF = os.path.abspath(sys.argv[1])
ENGINE_WEAR, DUTY = (os.path.abspath(p) for p in sys.argv[2:4]) if len(sys.argv) > 3 else (None,
                                                                                      None)
SVG = "{http://www.w3.org/2000/svg}"
# Short runs of each command.
SMALL = {
    "chain": ["units=reduced", "layers=4", "duration=400", "ramp_time=100", "average_time=100"],
    "wear": [],
    "engine": ["crank_steps=360", "profile_points=41"],
    "surface": ["points=64"],
    "mca": ["steps=1"],
    "friction": ["columns=8", "rows=8", "duration=1e-12"],
}

def run(*args, cwd=None):
    return subprocess.run([QF, *args], capture_output=True, text=True, cwd=cwd, timeout=60)


def commands():
    """The model commands (the "commands:" list; those on a saved state follow apart)."""
    out = run("--help").stdout
    names = re.findall(r"^  ([a-z]+)\s", out.split("commands:\n")[1].split("\n\n")[0], re.M)
    assert "chain" in names and len(names) >= 2, out
    return names


def help_sections(command):
    """The names of the command's --help: (parameters it uses, names it refuses)."""
    out = run(command, "--help").stdout
    used, refused, section = [], [], None
    for line in out.splitlines():
        if line.startswith("parameters of"):
            section = used
        elif line.startswith("not used by this command"):
            section = refused
        elif not line.strip():
            continue
        elif section is not None and line.startswith("  "):
            name = line.split()[0]
            if name != "name":
                section.append(name)
        else:
            section = None
    assert used, out
    return used, refused


@case
def no_files_accepted_everywhere():
    for command in commands():
        with tempfile.TemporaryDirectory() as d:
            r = run(command, "--no-files", *SMALL.get(command, []), cwd=d)
            assert r.returncode == 0, (command, r.stderr)
            assert os.listdir(d) == [], (command, os.listdir(d))


@case
def option_path_is_never_the_next_option():
    for command in commands():
        for flag in ["--csv", "--svg", "--plot"]:
            with tempfile.TemporaryDirectory() as d:
                r = run(command, flag, "--no-files", cwd=d)
                assert r.returncode == 2, (command, flag, r.returncode)
                assert f"'{flag}' needs a PATH" in r.stderr, r.stderr
                assert os.listdir(d) == [], (command, flag, os.listdir(d))
                r = run(command, *SMALL.get(command, []), flag, cwd=d)  # last on the line
                assert r.returncode == 2 and f"'{flag}' needs a PATH" in r.stderr, r.stderr
    # the separate form still takes a path, and "-" (stdout) for the CSV
    with tempfile.TemporaryDirectory() as d:
        r = run("chain", *SMALL["chain"], "--json", "--svg", "p.svg", cwd=d)
        assert r.returncode == 0 and os.listdir(d) == ["p.svg"], (r.stderr, os.listdir(d))
        r = run("chain", *SMALL["chain"], "--quiet", "--no-files", "--csv", "-", cwd=d)
        assert r.returncode == 0 and r.stdout.startswith("step,time,"), r.stdout[:80]


@case
def unused_names_refused_not_ignored():
    used, refused = help_sections("engine")
    for name in ["velocity", "pressure", "zone_length"]:
        assert name in refused and name not in used, (name, used, refused)
    for command in commands():
        used, refused = help_sections(command)
        assert not set(used) & set(refused), command
        for name in refused:
            r = run(command, f"{name}=1", "--no-files", *SMALL.get(command, []))
            assert r.returncode == 2 and r.stdout == "", (command, name)
            assert r.stderr.startswith(f"quasifluid {command}: {name} is not used"), r.stderr


def typo(name):
    """The name with two neighbouring letters swapped (or its last letter doubled)."""
    for i in range(len(name) - 1):
        if name[i] != name[i + 1] and name[i] != "_" and name[i + 1] != "_":
            return name[:i] + name[i + 1] + name[i] + name[i + 2:]
    return name + name[-1]


@case
def typo_gets_the_nearest_name():
    for command in commands():
        used, _ = help_sections(command)
        for name in used[::max(1, len(used) // 5)]:  # a spread of each command's names
            wrong = typo(name)
            if wrong in used:
                continue
            r = run(command, f"{wrong}=1")
            assert r.returncode == 2, (command, wrong)
            assert f"did you mean '{name}'?" in r.stderr, (command, wrong, r.stderr)
    r = run("chain", "zzzzzzzzzz=1")  # nothing near: no guess
    assert r.returncode == 2 and "did you mean" not in r.stderr and "zzzzzzzzzz" in r.stderr


@case
def flat_surface_summary_names_no_generator():
    r = run("surface", "initial=flat", "steps=10", "dt=1e-3", "points=256", "--no-files")
    assert r.returncode == 0, r.stderr
    assert "flat start" in r.stdout and "H = " not in r.stdout and "target" not in r.stdout, \
        r.stdout
    r = run("surface", "points=256", "--no-files")
    assert "H = 0.8" in r.stdout and "target" in r.stdout, r.stdout
    r = run("surface", "initial=flat", "steps=10", "dt=1e-3", "points=256", "--json")
    assert json.loads(r.stdout)["initial"] == "flat"


@case
def chain_plot_title_counts_in_words():
    seen = set()
    with tempfile.TemporaryDirectory() as d:
        for v in ["2", "10", "50"]:
            r = run("chain", *SMALL["chain"], f"velocity={v}", "--json", "--svg=c.svg", cwd=d)
            assert r.returncode == 0, r.stderr
            n = json.loads(r.stdout)["sliding_interfaces"]
            title = ET.parse(os.path.join(d, "c.svg")).getroot().find(SVG + "text[@font-weight]")
            words = "interface" if n == 1 else "interfaces"
            assert re.search(rf"\b{n} sliding {words}$", title.text), (n, title.text)
            seen.add(n == 1)
    assert seen == {True, False}, "no run with exactly one sliding interface to check"


def tick_labels(root):
    """Numeric labels along each axis: (x labels, y labels) by their anchor."""
    xs = [t for t in root.iter(SVG + "text") if t.get("text-anchor") == "middle"
          and re.fullmatch(r"-?[0-9.e+-]+", t.text or "")]
    ys = [t for t in root.iter(SVG + "text") if t.get("text-anchor") == "end"
          and re.fullmatch(r"-?[0-9.e+-]+", t.text or "")]
    return xs, ys


def is_nice(values):
    """Equally spaced by 1, 2 or 5 times a power of ten, and no "-0"."""
    steps = {round(b - a, 12) for a, b in zip(values, values[1:])}
    if len(steps) != 1:
        return False
    step = steps.pop()
    mantissa = step / 10 ** math.floor(math.log10(step))
    return any(abs(mantissa - m) < 1e-9 for m in (1, 2, 5))


@case
def plots_have_readable_ticks_and_legend():
    with tempfile.TemporaryDirectory() as d:
        assert run("engine", "--svg=e.svg", "--json", cwd=d).returncode == 0
        assert run("chain", *SMALL["chain"], "--svg=c.svg", "--json", cwd=d).returncode == 0
        files = ["e.svg", "c.svg"]
        if ENGINE_WEAR:
            args = [ENGINE_WEAR, DUTY, "x.csv", "x.svg"]
            r = subprocess.run(args, capture_output=True, text=True, cwd=d, timeout=60)
            assert r.returncode == 0, r.stderr
            files.append("x.svg")
        for name in files:
            root = ET.parse(os.path.join(d, name)).getroot()
            width = float(root.get("width"))
            for labels in tick_labels(root):
                assert 3 <= len(labels) <= 11, (name, [t.text for t in labels])
                assert "-0" not in [t.text for t in labels], name
                values = sorted(float(t.text) for t in labels)
                assert is_nice(values), (name, values)
            for text in root.iter(SVG + "text"):  # 7.2 px a glyph bounds 12 px sans-serif
                x, anchor, n = float(text.get("x", 0)), text.get("text-anchor"), len(text.text)
                if text.get("transform") or anchor == "end":
                    continue
                right = x + (3.6 if anchor == "middle" else 7.2) * n
                assert right <= width, (name, text.text, right, width)


@case
def dense_psd_plot_is_small():
    with tempfile.TemporaryDirectory() as d:
        r = run("surface", "points=65536", "--json", "--svg=p.svg", cwd=d)
        assert r.returncode == 0, r.stderr
        size = os.path.getsize(os.path.join(d, "p.svg"))
        assert size < 300_000, size  # 2.4 MB with one marker per mode
        root = ET.parse(os.path.join(d, "p.svg")).getroot()
        assert len(root.findall(SVG + "circle")) > 200


if __name__ == "__main__":
    run_cases()
