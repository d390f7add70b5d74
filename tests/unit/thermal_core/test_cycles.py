"""Driving cycles: shipped data against shared/data/cycles/SOURCES.md, DriveCycle behaviour."""

from __future__ import annotations

import hashlib

import numpy as np
import pytest

from thermal_core.cycles import (
    CYCLE_DIR,
    CYCLE_FILES,
    DEFAULT_CYCLE,
    WLTC_CLASS3_PHASES_S,
    DriveCycle,
    cycle_names,
    load_cycle,
)
from thermal_core.errors import InputError

MI = 1609.344

# SOURCES.md: samples, duration [s], v_max [km/h], distance, unit (km or mi).
SOURCES = {
    "wltc3b": (1801, 1800, 131.3, 23.2663, "km"),
    "wltc3a": (1801, 1800, 131.3, 23.1936, "km"),
    "wltc2": (1801, 1800, 123.1, 22.6491, "km"),
    "wltc1": (1612, 1611, 64.4, 11.4277, "km"),
    "nedc": (1181, 1180, 120.0, 11.0132, "km"),
    "udds": (1370, 1369, 91.25, 7.4504, "mi"),
    "ftp75": (1875, 1874, 91.25, 11.0414, "mi"),
    "us06": (601, 600, 129.23, 8.008, "mi"),
    "hwfet": (766, 765, 96.40, 10.2567, "mi"),
    "artemis_urban": (994, 993, 57.7, 4.8698, "km"),
    "artemis_rural": (1083, 1082, 111.5, 17.2725, "km"),
    "artemis_motorway130": (1069, 1068, 131.8, 28.7357, "km"),
    "artemis_motorway150": (1069, 1068, 150.4, 29.5450, "km"),
}


def test_all_names_shipped():
    assert set(cycle_names()) == set(SOURCES)
    assert DEFAULT_CYCLE == "wltc3b"
    assert load_cycle().name == "wltc3b"


def test_shipped_files_match_checksums():
    sums = {}
    for line in (CYCLE_DIR / "SHA256SUMS").read_text().splitlines():
        digest, name = line.split()
        sums[name] = digest
    assert set(sums) == set(CYCLE_FILES.values())
    for name, digest in sums.items():
        assert hashlib.sha256((CYCLE_DIR / name).read_bytes()).hexdigest() == digest, name


@pytest.mark.parametrize("name", sorted(SOURCES))
def test_cycle_against_sources_md(name):
    samples, duration, vmax, dist, unit = SOURCES[name]
    c = load_cycle(name)
    assert c.time_s.size == samples
    assert c.duration_s == duration
    assert c.speed_kmh.max() == pytest.approx(vmax, abs=0.01)
    km = dist * (MI / 1000.0 if unit == "mi" else 1.0)
    assert c.distance_m / 1000.0 == pytest.approx(km, abs=1e-3)  # to 1e-3 km
    assert np.all(np.diff(c.time_s) == 1.0)


def test_wltc3b_distance_published():
    # UN GTR 15: 23.266 km; SOURCES.md trapezoid 23.2663 km
    assert load_cycle("wltc3b").distance_m == pytest.approx(23266.3, abs=1.0)


def test_wltc3b_phase_boundaries_and_distances():
    c = load_cycle("wltc3b")
    v = dict(zip(c.time_s.astype(int).tolist(), c.speed_m_s.tolist(), strict=True))
    for start, end in WLTC_CLASS3_PHASES_S.values():
        assert v[start] == 0.0 and v[end] == 0.0  # SOURCES.md: 0 at every phase boundary
    # SOURCES.md phase distances [km]
    expect = {"low": 3.095, "medium": 4.756, "high": 7.162, "extra_high": 8.254}
    for phase, (start, end) in WLTC_CLASS3_PHASES_S.items():
        seg = c.segment(max(start - 1, 0), end)
        assert seg.distance_m / 1000.0 == pytest.approx(expect[phase], abs=1e-3)


def test_arrays_are_read_only_and_cycle_is_frozen():
    c = load_cycle("us06")
    with pytest.raises(ValueError):
        c.speed_m_s[0] = 1.0
    with pytest.raises(AttributeError):
        c.name = "x"


def test_step_model_and_central_differences():
    t = np.array([0.0, 1.0, 2.0, 4.0, 5.0])
    v = np.array([0.0, 2.0, 3.0, 3.0, 0.0])
    c = DriveCycle("t", t, v)
    np.testing.assert_allclose(c.step_dt_s, [1, 1, 2, 1])
    np.testing.assert_allclose(c.step_speed_m_s, [1.0, 2.5, 3.0, 1.5])
    np.testing.assert_allclose(c.step_acceleration_m_s2, [2.0, 1.0, 0.0, -3.0])
    a = c.acceleration_m_s2
    # ends: adjacent step value; interior: weighted mean of adjacent steps (weights = the
    # length of the other interval)
    assert a[0] == 2.0 and a[-1] == -3.0
    assert a[1] == pytest.approx(0.5 * (2.0 + 1.0))
    assert a[2] == pytest.approx((1.0 * 0.0 + 2.0 * 1.0) / 3.0)
    assert a[3] == pytest.approx((2.0 * -3.0 + 1.0 * 0.0) / 3.0)
    # exact for a quadratic speed on a non-uniform grid
    tq = np.array([0.0, 0.5, 2.0, 2.5, 4.0])
    cq = DriveCycle("q", tq, 1.0 + 0.3 * tq**2)
    np.testing.assert_allclose(cq.acceleration_m_s2[1:-1], 0.6 * tq[1:-1], rtol=1e-12)
    # distance = trapezoid of the piecewise-linear trace
    assert c.distance_m == pytest.approx(np.trapezoid(v, t))


def test_uniform_grid_central_difference():
    c = load_cycle("wltc3b")
    a = c.acceleration_m_s2
    s = c.step_acceleration_m_s2
    np.testing.assert_allclose(a[1:-1], 0.5 * (s[:-1] + s[1:]), rtol=0, atol=1e-12)


def test_repeat_shares_the_standstill_sample():
    c = load_cycle("wltc3b")
    r = c.repeat(3)
    assert r.name == "wltc3bx3"
    assert r.duration_s == 3 * c.duration_s
    assert r.time_s.size == 3 * (c.time_s.size - 1) + 1
    assert r.distance_m == pytest.approx(3 * c.distance_m, rel=1e-12)
    assert np.all(np.diff(r.time_s) > 0)
    assert c.repeat(1) is c


def test_repeat_with_different_end_speed_inserts_a_ramp():
    c = DriveCycle("ramp", [0.0, 1.0, 2.0], [0.0, 1.0, 2.0])
    r = c.repeat(2)
    np.testing.assert_allclose(r.time_s, [0, 1, 2, 3, 4, 5])
    np.testing.assert_allclose(r.speed_m_s, [0, 1, 2, 0, 1, 2])
    assert r.distance_m == pytest.approx(2 * c.distance_m + 1.0)  # ramp 2 -> 0 over 1 s


@pytest.mark.parametrize("k", [0, -1, 1.5, True])
def test_repeat_rejects_bad_k(k):
    with pytest.raises(InputError, match="repeat k"):
        load_cycle("us06").repeat(k)


def test_resample_finer_keeps_distance_and_samples():
    c = load_cycle("nedc")
    r = c.resample(0.25)
    assert r.time_s.size == 4 * (c.time_s.size - 1) + 1
    assert r.distance_m == pytest.approx(c.distance_m, rel=1e-12)
    np.testing.assert_allclose(r.speed_m_s[::4], c.speed_m_s, rtol=0, atol=1e-12)
    # linear in between
    assert r.speed_m_s[2] == pytest.approx(0.5 * (c.speed_m_s[0] + c.speed_m_s[1]))


def test_resample_non_multiple_appends_end():
    c = DriveCycle("t", [0.0, 1.0, 2.5], [0.0, 1.0, 1.0])
    r = c.resample(1.0)
    np.testing.assert_allclose(r.time_s, [0.0, 1.0, 2.0, 2.5])
    np.testing.assert_allclose(r.speed_m_s, [0.0, 1.0, 1.0, 1.0])
    with pytest.raises(InputError, match="dt_s"):
        c.resample(0.0)


def test_user_csv_with_any_increasing_time(tmp_path):
    p = tmp_path / "mine.csv"
    p.write_text("time_s,speed_kmh,comment\n0,0,a\n0.5,3.6,b\n2,7.2,c\n")
    c = load_cycle(p)
    assert c.name == "mine"
    np.testing.assert_allclose(c.speed_m_s, [0.0, 1.0, 2.0])
    assert c.distance_m == pytest.approx(0.25 + 2.25)
    assert load_cycle(str(p)).time_s.size == 3


@pytest.mark.parametrize(
    "text, pattern",
    [
        ("time,speed_kmh\n0,0\n1,1\n", r"row 1: missing column 'time_s'"),
        ("time_s,v\n0,0\n1,1\n", r"missing column 'speed_kmh'"),
        ("time_s,speed_kmh\n0,0\n1,5\n1,6\n", r"row 4, column 'time_s' = 1: time must increase"),
        ("time_s,speed_kmh\n0,0\n2,5\n1,6\n", r"row 4, column 'time_s' = 1"),
        ("time_s,speed_kmh\n0,0\n1,-2\n", r"row 3, column 'speed_kmh' = -2: must be >= 0"),
        ("time_s,speed_kmh\n0,0\n1,nan\n", r"row 3, column 'speed_kmh' = 'nan': must be finite"),
        ("time_s,speed_kmh\n0,0\nx,1\n", r"row 3, column 'time_s' = 'x': not a number"),
        ("time_s,speed_kmh\n0,0\n1\n", r"row 3, column 'speed_kmh' = '': not a number"),
        ("time_s,speed_kmh\n0,0\n", r"at least 2 data rows"),
        ("", r"empty file"),
    ],
)
def test_bad_user_csv(tmp_path, text, pattern):
    p = tmp_path / "bad.csv"
    p.write_text(text)
    with pytest.raises(InputError, match=pattern) as exc:
        load_cycle(p)
    assert str(p) in str(exc.value)


def test_unknown_name():
    with pytest.raises(InputError, match="neither a shipped cycle"):
        load_cycle("wltc4")


@pytest.mark.parametrize(
    "t, v, pattern",
    [
        ([0.0, 1.0], [0.0, -1.0], r"speed_m_s\[1\] = -1"),
        ([0.0, 0.0], [0.0, 1.0], r"time_s\[1\] = 0 <= time_s\[0\]"),
        ([0.0, np.nan], [0.0, 1.0], r"time_s\[1\] = nan: must be finite"),
        ([0.0], [0.0], "at least 2 samples"),
        ([0.0, 1.0], [0.0], "equal length"),
    ],
)
def test_drive_cycle_validation(t, v, pattern):
    with pytest.raises(InputError, match=pattern):
        DriveCycle("x", np.array(t), np.array(v))


def test_shipped_cycle_is_read_once_and_shared_read_only():
    """A shipped cycle is parsed once per process; the shared object cannot be altered."""
    a = load_cycle("wltc3b")
    b = load_cycle("wltc3b")
    assert a is b
    with pytest.raises(ValueError):
        a.speed_m_s[0] = 99.0
    with pytest.raises(AttributeError):
        a.name = "other"  # frozen
