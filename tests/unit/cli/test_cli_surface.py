#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Runs `quasifluid surface` as a user or a toolchain would and checks its contract.

Usage: test_cli_surface.py QUASIFLUID DOCS_CLI_MD DOCS_SURFACE_MD   (output: TAP)

The --json keys and their types are read from the `surface-keys` block of docs/cli.md. The
measured Hurst exponent is checked against the requested one within 5 of its reported errors
(and 0.05, the T6 bound), on a surface large enough for the error to be small.
"""
import csv
import json
import math
import os
import re
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

from contract import check_type, documented_keys
from tap import case, main

QF, CLI_MD, SURFACE_MD = (os.path.abspath(p) for p in sys.argv[1:4])


def run(*args, cwd=None):
    return subprocess.run([QF, "surface", *args], capture_output=True, text=True, cwd=cwd,
                          timeout=30)


def surface_keys():
    keys = documented_keys(CLI_MD, "surface-keys")
    assert len(keys) >= 10, keys
    return keys


@case
def json_contract_and_measured_hurst():
    for hurst, amplitude in [(0.8, "gaussian"), (0.4, "exact")]:
        r = run("--json", "points=65536", f"hurst={hurst}", "rolloff_wavelength=1e-7",
                f"amplitude_distribution={amplitude}")
        assert r.returncode == 0, r.stderr
        out = json.loads(r.stdout)
        for key, kind in surface_keys():
            assert key in out, key
            check_type(key, kind, out[key])
        err = out["hurst_exponent_error"]
        assert 0 < err < 0.01, err
        assert abs(out["hurst_exponent"] - hurst) <= min(0.05, 5 * err + 1e-9), out
        assert abs(out["psd_slope"] + 1 + 2 * hurst) <= 0.05, out
        assert out["rms_slope"] > 0 and out["rms_height"] > 0
        if amplitude == "exact":  # every realisation has the target h_rms
            assert abs(out["rms_height"] / out["target_rms_height"] - 1) < 1e-9, out


@case
def json_follows_parameters():
    a = json.loads(run("--json", "seed=3").stdout)
    b = json.loads(run("--json", "seed=3").stdout)
    c = json.loads(run("--json", "seed=4").stdout)
    assert a == b, "same seed, different output"
    assert a["rms_height"] != c["rms_height"]
    m = json.loads(run("--json", "dimension=2", "points=128").stdout)
    assert m["dimension"] == 2 and m["points"] == 128
    assert abs(m["hurst_exponent"] - 0.8) < 0.2, m


@case
def bad_values_exit_2_with_library_message():
    for arg, words in [("hurst=-1", ["'hurst'", "-1"]), ("points=1023", ["'points'", "1023"]),
                       ("rms_height=nan", ["'rms_height'"]), ("window=foo", ["'window'"]),
                       ("no_such=1", ["no_such"]), ("steps=-3", ["steps"]),
                       ("fit_min=1e9", ["fit"])]:
        r = run(arg, "--no-files", "fit_max=1e8" if arg.startswith("fit_min") else "-q")
        assert r.returncode == 2, (arg, r.returncode, r.stderr)
        assert r.stderr.startswith("quasifluid surface: "), r.stderr
        for w in words:
            assert w in r.stderr, (arg, w, r.stderr)


@case
def grids_that_cannot_hold_a_fit_are_refused_up_front():
    # modes 2 ... N/4 in an automatic band, 1 ... N/2 with both ends given; 3 are needed
    for args, least in [([], 16), (["fit_min=1e6"], 12), (["fit_max=1e10"], 8),
                        (["fit_min=1e6", "fit_max=1e10"], 6)]:
        too_few = {16: "14", 12: "10", 8: "6", 6: "4"}[least]
        r = run("--json", f"points={too_few}", *args)
        assert r.returncode == 2 and r.stdout == "", (args, r.returncode)
        assert r.stderr.startswith(f"quasifluid surface: points = {too_few}: "), r.stderr
        assert f"points must be >= {least}" in r.stderr, (args, r.stderr)
        r = run("--json", f"points={least}", *args)
        assert r.returncode == 0, (args, r.stderr)
        assert json.loads(r.stdout)["fit_points"] >= 3
    r = run("--json", "psd_bins=2")
    assert r.returncode == 2 and "psd_bins = 2" in r.stderr and ">= 3" in r.stderr, r.stderr


@case
def a_band_without_a_fit_names_what_set_it():
    short = ["--json", "points=64", "steps=2"]  # t = 2 ms, D = 1e-12 m^2/s: 3 q_1 = 4.7e7 1/m
    for args, words in [
            # 3 q_1 from D and t, beyond the q_Nyquist that points and length set
            (["length=1e300"], ["fit_min = 4.74342e+07 1/m (auto: 3 q_1", "length = 1e+300 m",
                                "transport_coefficient = 1e-12", "dt = 0.001 s",
                                "fit_min is above the PSD's highest wave vector"]),
            (["dt=1e-300"], ["dt = 1e-300 s", "fit_min is above"]),
            (["transport_coefficient=1e-300"], ["transport_coefficient = 1e-300", "fit_min is"]),
            # a band inside the grid where the relaxed PSD Gamma/(2 D q^2) is 0 in doubles
            (["transport_coefficient=1e300"], ["(auto: 4 pi/length, length = 1e-06 m)",
                                               "the PSD is 0 at 15 of the 15 wave vectors",
                                               "transport_coefficient = 1e+300"]),
            (["length=1e-300"], ["length = 1e-300 m", "underflows"]),
            # given ends are the user's
            (["fit_min=1e9", "fit_max=2e9"], ["fit_min = 1e+09 1/m (given)",
                                              "fit_max = 2e+09 1/m (given)"])]:
        r = run(*short, *args)
        assert r.returncode == 2 and r.stdout == "", (args, r.returncode)
        assert r.stderr.startswith("quasifluid surface: fit band fit_min = "), r.stderr
        for w in words:
            assert w in r.stderr, (args, w, r.stderr)
    r = run("--json", "long_cutoff_wavelength=1e-300")  # the roll-off follows it
    assert r.returncode == 2, r.stderr
    assert r.stderr.startswith("quasifluid surface: surface parameter 'long_cutoff_wavelength' "
                               "= 1e-300 m is out of range"), r.stderr


@case
def the_rolloff_says_where_it_is():
    # a plateau below the band: located, at the model's q_r within 3 of its standard errors
    out = json.loads(run("--json", "points=4096", "rolloff_wavelength=1e-7").stdout)
    assert out["rolloff"] == "located", out
    assert abs(out["rolloff_wavevector"] - 2 * math.pi / 1e-7) < 3 * out[
        "rolloff_wavevector_error"], out
    # no plateau: a roll-off at L (the default), a band from the lowest mode, a saturated
    # evolution (its roll-off near q_1 below the lowest mode)
    for args in [[], ["fit_min=1e-300"], ["steps=2", "dt=1e300"],
                 ["steps=2", "points=64", "smoothing_order=4"]]:
        out = json.loads(run("--json", *args).stdout)
        assert out["rolloff"] == "no_plateau", (args, out["rolloff"])
        assert out["rolloff_wavevector"] is None and out["rolloff_wavevector_error"] is None
    # after 2 ms the points below 3 q_1 have not reached the line's level: the line, nearly
    # flat, meets it far above the PSD, which is no roll-off
    out = json.loads(run("--json", "points=64", "steps=2").stdout)
    assert out["rolloff"] == "not_met" and out["rolloff_wavevector"] is None, out
    r = run("--no-files", "points=64", "steps=2")
    assert "roll-off            not located" in r.stdout, r.stdout


@case
def files_csv_svg_heights():
    with tempfile.TemporaryDirectory() as d:
        r = run("points=2048", "rolloff_wavelength=2e-7", cwd=d)
        assert r.returncode == 0, r.stderr
        assert sorted(os.listdir(d)) == ["surface.txt", "surface_psd.csv", "surface_psd.svg"]
        for word in ["rms height", "rms slope", "Hurst exponent"]:
            assert word in r.stdout, word
        with open(os.path.join(d, "surface_psd.csv"), newline="") as f:
            rows = list(csv.reader(f))
        assert rows[0] == ["q", "psd", "modes", "model"], rows[0]
        assert len(rows) == 1 + 1024
        q = [float(row[0]) for row in rows[1:]]
        assert all(b > a for a, b in zip(q, q[1:]))
        assert abs(q[0] - 2 * math.pi / 1e-6) < 1e-6 * q[0]
        model = [float(row[3]) for row in rows[1:]]
        assert all(m > 0 for m in model)
        lines = [l for l in open(os.path.join(d, "surface.txt")) if not l.startswith("#")]
        assert len(lines) == 2048 and len(lines[0].split()) == 2
        root = ET.parse(os.path.join(d, "surface_psd.svg")).getroot()
        ns = "{http://www.w3.org/2000/svg}"
        assert root.tag == ns + "svg"
        # a marker per mode, less those whose pixels other markers paint (test_cli_writers)
        assert 100 < len(root.findall(ns + "circle")) <= 1024
        texts = " ".join(t.text or "" for t in root.iter(ns + "text"))
        assert "model" in texts and "wave vector" in texts
    with tempfile.TemporaryDirectory() as d:
        assert run("--no-files", cwd=d).returncode == 0
        assert run("--json", cwd=d).returncode == 0
        assert os.listdir(d) == [], os.listdir(d)


@case
def evolution_from_flat():
    r = run("--json", "initial=flat", "steps=1", "dt=1e-3", "points=4096")
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    assert out["time"] == 1e-3 and out["steps"] == 1
    assert abs(out["psd_slope"] + 2) < 0.2, out  # Edwards-Wilkinson: C ~ q^-2 above 3 q_1


@case
def large_results_are_finite_or_errors():
    # strong noise: heights of 1e152 have a finite slope and curvature (no null in the JSON)
    r = run("--json", "steps=10", "noise_strength=1e300")
    assert r.returncode == 0, r.stderr
    obj = json.loads(r.stdout)
    for key in ["rms_height", "rms_slope", "rms_curvature", "mean_height"]:
        assert isinstance(obj[key], float) and math.isfinite(obj[key]), (key, obj[key])


@case
def help_lists_the_table():
    r = run("--help")
    assert r.returncode == 0
    for name in ["dimension", "points", "length", "hurst", "rms_height", "rolloff_wavelength",
                 "short_cutoff_wavelength", "seed", "steps", "fit_min"]:
        assert name in r.stdout, name


@case
def docs_table_is_current():
    r = run("--help-markdown")
    assert r.returncode == 0
    text = open(SURFACE_MD, encoding="utf-8").read()
    m = re.search(r"<!-- surface-help-markdown -->\n(.*?)<!-- /surface-help-markdown -->", text,
                  re.S)
    assert m, "docs/surface.md lacks the surface-help-markdown block"
    assert m.group(1) == r.stdout, "docs/surface.md's table is stale: paste --help-markdown"


if __name__ == "__main__":
    sys.exit(main())
