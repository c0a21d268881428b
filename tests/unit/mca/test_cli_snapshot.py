#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""`quasifluid snapshot`: the files it writes, parsed and compared with the same checkpoint.

Usage: test_cli_snapshot.py QUASIFLUID MCA_CHECKPOINT_TOOL   (output: TAP)

MCA_CHECKPOINT_TOOL makes the checkpoints (a small friction domain with plasticity and pair
switching, stepped until pairs have broken and the upper body has slid across the periodic
seam, and a periodic block) and dumps their arrays (qf_mca_copy_array, 17 digits). The
extended XYZ and the VTK are parsed and every value compared with those arrays (the files print
9 significant digits, so values agree to a relative 1e-8, positions to 1e-8 of the cell);
the PNG is decoded with zlib and its pixels compared with the SVG's discs; the SVG has one
disc per automaton, coloured by body and darkened by plastic strain, with a rim exactly where
a pair broke. Bad input exits 1 or 2 with a message naming the path. Standard library only.
"""
import json
import math
import os
import shlex
import struct
import subprocess
import sys
import tempfile
import zlib
import xml.etree.ElementTree as ET

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "cli"))
from tap import case, run_cases  # noqa: E402

QF = os.path.abspath(sys.argv[1])
TOOL = os.path.abspath(sys.argv[2])
SVG = "{http://www.w3.org/2000/svg}"
BODIES = ["top", "upper", "lower", "base"]
WORK = tempfile.TemporaryDirectory()
FRICTION = os.path.join(WORK.name, "friction.qfc")
PERIODIC = os.path.join(WORK.name, "periodic.qfc")


def tool(*args):
    r = subprocess.run([TOOL, *args], capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    return r.stdout


def snapshot(*args, cwd=None):
    return subprocess.run([QF, "snapshot", *args], capture_output=True, text=True, timeout=60,
                          cwd=cwd or WORK.name)


tool("make", FRICTION, "1000", "preset=soft", "pair_switching=1", "columns=20", "rows=20",
     "velocity=40", "ramp_time=1e-10")
tool("make", PERIODIC, "20", "boundary=periodic", "columns=8", "rows=8", "velocity_noise=1")
REF = {path: json.loads(tool("dump", path)) for path in (FRICTION, PERIODIC)}


def written(checkpoint, **files):
    """Runs snapshot with --KIND=PATH for each keyword; the paths in the work directory."""
    paths = {k: os.path.join(WORK.name, os.path.basename(checkpoint) + "." + v)
             for k, v in files.items()}
    args = [f"--{k.replace('_', '-')}={p}" for k, p in paths.items()]
    r = snapshot(checkpoint, *args)
    assert r.returncode == 0, r.stderr
    for p in paths.values():
        assert os.path.getsize(p) > 0 and not os.path.exists(p + ".part"), p
        assert f"wrote {p}" in r.stdout, r.stdout
    return paths


def near(a, b, scale):
    return abs(a - b) <= 1e-8 * scale + 1e-300


def cell(ref):
    return ref["length"], ref["height"]


def pair_is_direct(ref, wrapped, k):
    """The pair's ends less than half a cell apart in each direction (drawn as a line)."""
    i, j = int(ref["pairs"][5 * k]), int(ref["pairs"][5 * k + 1])
    return all(abs(wrapped[j][a] - wrapped[i][a]) <= 0.5 * cell(ref)[a] for a in (0, 1))


def parse_xyz(path):
    lines = open(path).read().splitlines()
    n = int(lines[0])
    header = dict(item.split("=", 1) for item in shlex.split(lines[1]))
    fields, spec = [], header["Properties"].split(":")
    for name, kind, cols in zip(spec[0::3], spec[1::3], spec[2::3]):
        fields.append((name, kind, int(cols)))
    rows = []
    for line in lines[2:]:
        words, row = line.split(), {}
        assert len(words) == sum(c for _, _, c in fields), line
        for name, kind, cols in fields:
            conv = {"S": str, "R": float, "I": int}[kind]
            values = [conv(w) for w in words[:cols]]
            words = words[cols:]
            row[name] = values if cols > 1 else values[0]
        rows.append(row)
    return n, header, fields, rows


@case
def xyz_header_and_rows_are_the_checkpoint():
    for checkpoint in (FRICTION, PERIODIC):
        ref = REF[checkpoint]
        n, header, fields, rows = parse_xyz(written(checkpoint, xyz="xyz")["xyz"])
        assert n == ref["automata"] == len(rows) == len(ref["body_ids"]), (n, len(rows))
        lx, ly = cell(ref)
        lattice = [float(v) for v in header["Lattice"].split()]
        assert len(lattice) == 9 and lattice[1:4] == [0, 0, 0] and lattice[5:8] == [0, 0, 0]
        assert near(lattice[0], lx, lx) and near(lattice[4], ly, ly), lattice
        assert near(lattice[8], ref["thickness"], ref["thickness"]), lattice
        periodic = ref["boundary"] == 1
        assert header["pbc"] == ("T T F" if periodic else "T F F"), header["pbc"]
        assert near(float(header["Time"]), ref["time"], ref["time"]), header["Time"]
        assert int(header["step"]) == ref["steps"]
        assert [f[0] for f in fields][:4] == ["species", "pos", "velo", "radius"], fields
        images = 0
        for i, row in enumerate(rows):
            x, y = ref["positions"][2 * i:2 * i + 2]
            vx, vy = ref["velocities"][2 * i:2 * i + 2]
            assert row["species"] == BODIES[int(ref["body_ids"][i])], (i, row["species"])
            assert row["body"] == ref["body_ids"][i] and row["origin_row"] == ref["origin_rows"][i]
            px, py, pz = row["pos"]
            ix, iy = row["image"]
            assert 0 <= px < lx and pz == 0 and (iy == 0 or periodic), (i, row)
            assert (0 <= py < ly) or not periodic, (i, py)
            assert near(px + ix * lx, x, lx) and near(py + iy * ly, y, ly), (i, row, x, y)
            assert near(row["velo"][0], vx, abs(vx)) and near(row["velo"][1], vy, abs(vy))
            assert row["velo"][2] == 0 and row["radius"] == ref["diameter"] / 2
            assert near(row["angle"], ref["angles"][i], abs(ref["angles"][i]))
            eps = ref["plastic_strain"][i]
            assert near(row["plastic_strain"], eps, eps), (i, row["plastic_strain"], eps)
            assert row["breaks"] == ref["pair_breaks"][i] and row["welds"] == ref["pair_welds"][i]
            images += ix != 0
        if checkpoint == FRICTION:  # the case is the one meant: slid across the seam, broken
            assert images > 0 and sum(ref["pair_breaks"]) > 0 and max(ref["plastic_strain"]) > 0


def parse_vtk(path):
    """{section: (header words, values)} of a legacy ASCII VTK file, data arrays by name."""
    words = open(path).read().split("\n", 2)
    assert words[0] == "# vtk DataFile Version 3.0", words[0]
    title, tokens = words[1], words[2].split()
    assert tokens[:3] == ["ASCII", "DATASET", "POLYDATA"], tokens[:3]
    out, k, where = {"title": title}, 3, None
    while k < len(tokens):
        key = tokens[k]
        if key == "POINTS":
            n = int(tokens[k + 1])
            out["POINTS"] = [float(v) for v in tokens[k + 3:k + 3 + 3 * n]]
            k += 3 + 3 * n
        elif key in ("VERTICES", "LINES"):
            cells, size = int(tokens[k + 1]), int(tokens[k + 2])
            out[key] = [int(v) for v in tokens[k + 3:k + 3 + size]]
            assert len(out[key]) == size and size == cells * (2 if key == "VERTICES" else 3)
            k += 3 + size
        elif key in ("POINT_DATA", "CELL_DATA"):
            where = key
            out[key] = int(tokens[k + 1])
            k += 2
        elif key == "SCALARS":
            name, cols = tokens[k + 1], int(tokens[k + 3])
            assert tokens[k + 4:k + 6] == ["LOOKUP_TABLE", "default"], tokens[k:k + 6]
            count = out[where] * cols
            out[where + ":" + name] = [float(v) for v in tokens[k + 6:k + 6 + count]]
            k += 6 + count
        elif key == "VECTORS":
            name, count = tokens[k + 1], 3 * out[where]
            out[where + ":" + name] = [float(v) for v in tokens[k + 3:k + 3 + count]]
            k += 3 + count
        else:
            raise AssertionError(f"unexpected VTK keyword {key!r}")
    return out


@case
def vtk_points_pairs_and_data_are_the_checkpoint():
    for checkpoint in (FRICTION, PERIODIC):
        ref = REF[checkpoint]
        v = parse_vtk(written(checkpoint, vtk="vtk")["vtk"])
        n, lx, ly = ref["automata"], *cell(ref)
        pts = v["POINTS"]
        assert len(pts) == 3 * n and v["POINT_DATA"] == n
        wrapped = [(pts[3 * i], pts[3 * i + 1]) for i in range(n)]
        image = v["POINT_DATA:image"]
        for i in range(n):
            x, y = ref["positions"][2 * i:2 * i + 2]
            assert near(wrapped[i][0] + image[2 * i] * lx, x, lx), i
            assert near(wrapped[i][1] + image[2 * i + 1] * ly, y, ly), i
            assert pts[3 * i + 2] == 0
            assert near(v["POINT_DATA:velocity"][3 * i], ref["velocities"][2 * i],
                        abs(ref["velocities"][2 * i]))
        for name, key in [("body", "body_ids"), ("origin_row", "origin_rows"),
                          ("breaks", "pair_breaks"), ("welds", "pair_welds")]:
            assert v["POINT_DATA:" + name] == ref[key], name
        assert all(near(a, b, b) for a, b in zip(v["POINT_DATA:plastic_strain"],
                                                 ref["plastic_strain"]))
        assert v["VERTICES"] == [w for i in range(n) for w in (1, i)]
        pairs = len(ref["pairs"]) // 5
        drawn = [k for k in range(pairs) if pair_is_direct(ref, wrapped, k)]
        skipped = pairs - len(drawn)
        assert f"{pairs} linked pairs ({skipped} across a periodic seam" in v["title"], v["title"]
        expect = [w for k in drawn for w in (2, int(ref["pairs"][5 * k]),
                                             int(ref["pairs"][5 * k + 1]))]
        assert v.get("LINES", []) == expect
        assert 0 < len(drawn) and (skipped > 0 or checkpoint == PERIODIC), (len(drawn), skipped)
        assert v["CELL_DATA"] == n + len(drawn)
        assert v["CELL_DATA:cell_kind"] == [0] * n + [1] * len(drawn)
        for name, field in [("normal_stress", 2), ("shear_stress", 3),
                            ("tangential_displacement", 4)]:
            values = v["CELL_DATA:" + name]
            assert values[:n] == [0] * n, name
            for got, k in zip(values[n:], drawn):
                want = ref["pairs"][5 * k + field]
                assert near(got, want, abs(want)), (name, k, got, want)


def svg_discs(path):
    root = ET.parse(path).getroot()
    group = [g for g in root.iter(SVG + "g") if g.get("id") == "automata"]
    assert len(group) == 1
    return root, list(root.iter(SVG + "circle")), group[0]


def legend_colours(root):
    """{body: RGB} of the legend's swatches (a 12 px rect followed by its text)."""
    items = list(root)
    out = {}
    for a, b in zip(items, items[1:]):
        if a.tag == SVG + "rect" and a.get("width") == "12" and b.tag == SVG + "text":
            for body, words in [("top", "top row"), ("upper", "upper body"),
                                ("lower", "lower body"), ("base", "base row")]:
                if b.text.startswith(words):
                    out[body] = rgb(a.get("fill"))
    assert sorted(out) == sorted(BODIES), out
    assert len(set(out.values())) == 4, out
    return out


def rgb(hex_colour):
    return tuple(int(hex_colour[k:k + 2], 16) for k in (1, 3, 5))


@case
def svg_has_a_disc_per_automaton_coloured_by_body_and_strain():
    ref = REF[FRICTION]
    root, circles, group = svg_discs(written(FRICTION, svg="svg")["svg"])
    assert len(circles) == ref["automata"] == len(list(group)), len(circles)
    # the discs lie where the automata are: one scale in x and y, y upwards
    x = [p % ref["length"] for p in ref["positions"][0::2]]
    y = ref["positions"][1::2]
    cx = [float(c.get("cx")) for c in circles]
    cy = [float(c.get("cy")) for c in circles]
    i, j = min(range(len(x)), key=x.__getitem__), max(range(len(x)), key=x.__getitem__)
    scale = (cx[j] - cx[i]) / (x[j] - x[i])
    assert scale > 0
    for k in range(len(x)):
        assert abs(cx[k] - (cx[i] + (x[k] - x[i]) * scale)) < 0.02, k
        assert abs(cy[k] - (cy[i] - (y[k] - y[i]) * scale)) < 0.02, k
        assert abs(float(circles[k].get("r")) - ref["diameter"] / 2 * scale) < 0.01 * scale * 1e-8
    # colour: the legend's swatch of the body, darker with plastic strain on the log scale
    # the legend states (1 - 0.8 ln(1 + eps/eps_c)/ln(1 + top/eps_c), top the largest
    # strain), a rim exactly where a pair broke
    swatch = legend_colours(root)
    eps_c = ref["breaking_strain"]
    top = max([eps_c] + ref["plastic_strain"])
    texts = [t.text for t in root.iter(SVG + "text")]
    assert f"darker: plastic strain, log scale to {top:.3g}" in texts, texts
    darker = 0
    for k, c in enumerate(circles):
        body, eps = BODIES[int(ref["body_ids"][k])], ref["plastic_strain"][k]
        f = 1 - 0.8 * min(1.0, math.log1p(eps / eps_c) / math.log1p(top / eps_c))
        want = [v * f for v in swatch[body]]
        assert all(abs(a - b) <= 1.5 for a, b in zip(rgb(c.get("fill")), want)), (k, eps, want)
        assert (c.get("stroke") == "black") == (ref["pair_breaks"][k] > 0), k
        darker += f < 1
    assert darker > 0 and len({c.get("fill") for c in circles}) > 8, darker  # shades seen
    uses = root.findall(SVG + "g/" + SVG + "use")
    assert len(uses) == 2, len(uses)  # the copies across the seam in x


def png_pixels(path):
    """(width, height, rows of RGB tuples) of an 8-bit RGB or RGBA, non-interlaced PNG."""
    data = open(path, "rb").read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", data[:8]
    pos, idat, ihdr = 8, b"", None
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        crc = struct.unpack(">I", data[pos + 8 + length:pos + 12 + length])[0]
        assert zlib.crc32(kind + body) == crc, kind
        if kind == b"IHDR":
            ihdr = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    assert kind == b"IEND"
    w, h, depth, colour, _, _, interlace = ihdr
    assert depth == 8 and colour in (2, 6) and interlace == 0, ihdr
    bpp = 3 if colour == 2 else 4
    raw, stride, rows, prev = zlib.decompress(idat), w * bpp, [], bytearray(w * bpp)
    assert len(raw) == h * (stride + 1), (len(raw), h, stride)
    for r in range(h):
        f, line = raw[r * (stride + 1)], bytearray(raw[r * (stride + 1) + 1:(r + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b, c = prev[i], prev[i - bpp] if i >= bpp else 0
            if f == 1:
                line[i] = (line[i] + a) & 255
            elif f == 2:
                line[i] = (line[i] + b) & 255
            elif f == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append([tuple(line[i:i + 3]) for i in range(0, stride, bpp)])
        prev = line
    return w, h, rows


def have_png():
    return "lacks cairo" not in snapshot("--help").stdout


@case
def png_shows_the_svg_discs():
    if not have_png():
        r = snapshot(FRICTION, "--png=x.png")
        assert r.returncode == 2 and "cairo" in r.stderr and "--svg" in r.stderr, r.stderr
        assert not os.path.exists(os.path.join(WORK.name, "x.png"))
        return
    paths = written(FRICTION, png="png", svg="svg")
    root, circles, _ = svg_discs(paths["svg"])
    w, h, rows = png_pixels(paths["png"])
    assert (w, h) == (int(float(root.get("width"))), int(float(root.get("height")))), (w, h)
    frame = root.find(f"{SVG}defs/{SVG}clipPath/{SVG}rect")
    left, top = float(frame.get("x")), float(frame.get("y"))
    right, bottom = left + float(frame.get("width")), top + float(frame.get("height"))
    compared = 0
    for c in circles:  # the pixel under each disc's centre has the disc's fill
        x, y = int(float(c.get("cx"))), int(float(c.get("cy")))
        if left + 2 <= x < right - 2 and top + 2 <= y < bottom - 2:  # off the frame's line
            compared += 1
            got, want = rows[y][x], rgb(c.get("fill"))
            assert all(abs(a - b) <= 2 for a, b in zip(got, want)), (x, y, got, want)
    assert compared > 0.8 * len(circles), compared
    assert rows[2][2] == (255, 255, 255)  # the background


@case
def profile_marks_eq1_layer_and_every_row():
    ref = REF[FRICTION]
    root = ET.parse(written(FRICTION, profile_svg="profile.svg")["profile_svg"]).getroot()
    texts = [t.text for t in root.iter(SVG + "text")]
    h = ref["viscosity"] * ref["velocity"] / ref["ultimate_strength"] * 1e9
    assert f"eq. (1): drop across h = eta V0/sigma_0 = {h:.3g} nm" in texts, texts
    paths = [p.get("d") for p in root.iter(SVG + "path")]
    assert len(paths) == 2, len(paths)
    finite = [v for v in ref["velocity_profile"] if v is not None]
    assert paths[0].count("L") + paths[0].count("M") == len(finite), paths[0]
    assert paths[1].count("L") + paths[1].count("M") == 4, paths[1]  # V0, the drop, 0
    # the periodic block has no interface: refused, naming the file
    out = os.path.join(WORK.name, "periodic-profile.svg")
    r = snapshot(PERIODIC, f"--profile-svg={out}")
    assert r.returncode == 1 and out in r.stderr and "friction" in r.stderr, r.stderr
    assert not os.path.exists(out)


@case
def bad_input_names_the_path():
    d = WORK.name
    missing = os.path.join(d, "no-such.qfc")
    r = snapshot(missing, "--xyz=a.xyz")
    assert r.returncode == 1 and missing in r.stderr, r.stderr
    junk = os.path.join(d, "junk.qfc")
    open(junk, "wb").write(b"not a checkpoint at all\n" * 10)
    r = snapshot(junk, "--xyz=a.xyz")
    assert r.returncode == 1 and junk in r.stderr, r.stderr
    for kind in ["xyz", "vtk", "svg", "profile-svg"] + (["png"] if have_png() else []):
        bad_dir = os.path.join(d, "no-such-dir", "a." + kind)
        r = snapshot(FRICTION, f"--{kind}={bad_dir}")
        assert r.returncode == 1 and f"'{bad_dir}'" in r.stderr, (kind, r.stderr)
    for args, text in [([FRICTION], "nothing to write"), ([FRICTION, "--xyz"], "needs a PATH"),
                       ([FRICTION, "--xyz="], "needs a PATH"), ([FRICTION, "--gif=a"], "--gif"),
                       (["--xyz=a.xyz"], "no CHECKPOINT"),
                       ([FRICTION, PERIODIC, "--xyz=a"], PERIODIC)]:
        r = snapshot(*args)
        assert r.returncode == 2 and text in r.stderr and r.stdout == "", (args, r.stderr)
    assert not [f for f in os.listdir(d) if f.startswith("a.")], os.listdir(d)


@case
def full_disk_is_an_error_and_leaves_no_file():
    if not os.path.exists("/dev/full"):
        return
    with tempfile.TemporaryDirectory() as d:
        # the snapshot goes to PATH.part first: make that the full device
        target = os.path.join(d, "full.xyz")
        os.symlink("/dev/full", target + ".part")
        r = snapshot(FRICTION, f"--xyz={target}")
        assert r.returncode == 1 and target in r.stderr and "No space" in r.stderr, r.stderr
        assert not os.path.exists(target)


if __name__ == "__main__":
    run_cases()
