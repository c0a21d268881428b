# SPDX-License-Identifier: GPL-3.0-or-later
"""The Surface: heights, PSD, statistics and fits of the handle's and of host data, text
files, and the evolution with callbacks, through the bindings."""
import math

import pytest

import quasifluid
from quasifluid import errors

PROFILE = dict(dimension=1, points=256, seed=5)
MAP = dict(dimension=2, points=32, seed=6)


@pytest.fixture
def profile():
    with quasifluid.Surface(**PROFILE) as s:
        yield s


def test_heights_shapes(profile):
    np = pytest.importorskip("numpy")
    assert profile.shape() == (256, 1)
    z = profile.heights()
    assert isinstance(z, np.ndarray) and z.shape == (256,)
    assert z.tolist() == profile.heights(numpy=False)
    with quasifluid.Surface(**MAP) as m:
        assert m.shape() == (32, 32)
        zm = m.heights()
        assert zm.shape == (32, 32)
        rows = m.heights(numpy=False)
        assert len(rows) == 32 and all(len(r) == 32 for r in rows)
        assert zm.tolist() == rows


def test_handle_and_host_analysis_agree(profile):
    cfg = profile.config()
    z = profile.heights(numpy=False)
    mine, host = profile.stats(), quasifluid.Surface.analyse_stats(z, cfg["length"])
    # the same heights through two code paths (FFT round-off only): 1e-10 relative, and the
    # mean, which is ~0, to 1e-12 of the rms height
    for field in ("rms_height", "rms_slope", "rms_curvature"):
        assert getattr(mine, field) == pytest.approx(getattr(host, field), rel=1e-10)
    assert mine.mean_height == pytest.approx(host.mean_height, abs=1e-12 * mine.rms_height)
    mine = profile.psd(numpy=False)
    host = quasifluid.Surface.analyse_psd(z, cfg["length"], window=cfg["window"],
                                          bins=cfg["psd_bins"], numpy=False)
    assert mine.q == host.q and mine.modes == host.modes
    # FFT round-off relative to the total power: the smallest modes carry errors of
    # eps * sum(C), so the bound is absolute, 1e-12 of the largest C
    assert mine.c == pytest.approx(host.c, rel=0, abs=1e-12 * max(host.c))


def test_set_heights_round_trip(profile):
    z = [math.sin(2 * math.pi * 3 * i / 256) * 1e-6 for i in range(256)]
    profile.set_heights(z)
    assert profile.heights(numpy=False) == z
    with pytest.raises(errors.Error):
        profile.set_heights(z[:10])
    with pytest.raises(errors.Error):
        profile.set_heights([math.nan] * 256)


def test_fit_recovers_the_exponent_of_an_exact_power_law():
    q = [10.0 * 1.1 ** i for i in range(40)]
    hurst = 0.7
    c = [x ** (-1 - 2 * hurst) for x in q]  # 1-D: C ~ q^-(1+2H)
    fit = quasifluid.Surface.fit_psd(q, c, q[0], q[-1], dimension=1)
    assert fit.hurst == pytest.approx(hurst, abs=1e-9) and fit.points == 40
    with pytest.raises(ValueError):
        quasifluid.Surface.fit_psd(q, c[:-1], q[0], q[-1])


def test_model_psd(profile):
    q = [1e3, 1e4, 1e5]
    c = quasifluid.Surface.model_psd(q, numpy=False, **PROFILE)
    assert len(c) == 3 and all(v >= 0 for v in c)


def test_text_round_trip(profile, tmp_path):
    path = tmp_path / "profile.txt"
    profile.write_file(path)
    data = quasifluid.Surface.read_file(path, dimension=1, numpy=False)
    assert (data.nx, data.ny) == (256, 1)
    assert data.heights == pytest.approx(profile.heights(numpy=False), rel=1e-15, abs=0)
    assert data.length_x == pytest.approx(profile.config()["length"], rel=1e-12)
    assert math.isnan(data.length_y)  # a profile has no second side
    parsed = quasifluid.Surface.parse_text(path.read_text(), dimension=1, numpy=False)
    assert parsed[:4] == data[:4] and math.isnan(parsed.length_y)
    with pytest.raises(errors.FormatError) as info:
        quasifluid.Surface.parse_text("0 1\n1 x\n", dimension=1)
    assert "line" in info.value.message
    with pytest.raises(errors.QfIOError):
        quasifluid.Surface.read_file(tmp_path / "missing.txt")
    # a path with a NUL would be cut short by the library: refused, and nothing is written
    cut = str(tmp_path / "cut.txt")
    with pytest.raises(ValueError) as info:
        profile.write_file(cut + "\x00junk")
    assert "path" in str(info.value) and "NUL" in str(info.value)
    assert not (tmp_path / "cut.txt").exists()
    with pytest.raises(ValueError):
        quasifluid.Surface.read_file(str(path) + "\x00junk")


def test_evolution_with_callbacks(profile):
    seen = []
    profile.set_observer(lambda obs: seen.append(obs.step), 2)
    assert profile.step(6) is quasifluid.Status.OK
    assert seen == [2, 4, 6]
    profile.set_observer(lambda obs: obs.step >= 8)
    assert profile.step(10) is quasifluid.Status.STOPPED and profile.observe().step == 8


def test_drive_sets_the_layer_transport():
    with quasifluid.Surface(transport="layer", **PROFILE) as s:
        def drive(d):
            d.velocity, d.layer_depth = 2.0, 3e-8

        s.set_drive(drive)
        s.step(1)
        obs = s.observe()
        assert (obs.sliding_velocity, obs.layer_depth) == (2.0, 3e-8)
        # D_s = h v / 2 (order 2), as the header defines it
        assert s.transport_coefficient() == pytest.approx(3e-8 * 2.0 / 2, rel=1e-12)


def test_same_seed_same_bits():
    def run(seed):
        with quasifluid.Surface(dimension=1, points=128, seed=seed) as s:
            s.step(20)
            return s.state_hash()
    assert run(3) == run(3) != run(4)


def test_extreme_numbers_read_and_analysed():
    data = quasifluid.Surface.parse_text("0 4e-320\n1 -4e-320\n", dimension=1, numpy=False)
    assert data.heights == [4e-320, -4e-320]  # subnormals are numbers
    for text, reason in [("0 1\n1 1e-400\n", "underflows"), ("0 1\n1 1e400\n", "overflows"),
                         ("0 1\n7.5e307 2\n1.5e308 3\n", "overflows")]:
        with pytest.raises(errors.FormatError) as info:
            quasifluid.Surface.parse_text(text, dimension=1)
        assert reason in info.value.message
    # heights of 1e308: finite statistics where they are representable, an error where not
    big = [1e308, -1e308, 1e308, -1e308]
    assert quasifluid.Surface.analyse_stats(big, 4e10).rms_height == pytest.approx(1e308,
                                                                                  rel=1e-15)
    with pytest.raises(errors.OutOfRangeError) as info:
        quasifluid.Surface.analyse_stats(big, 4.0)
    assert "rms_slope overflows" in info.value.message
