"""Tests of thermal_core.gear_geometry (ISO 21771:2007 involute helical gear geometry)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from thermal_core.errors import ConfigError, InputError
from thermal_core.gear_geometry import (
    addendum_contact_ratio,
    base_diameter,
    base_helix_angle,
    center_distance,
    inverse_involute,
    involute,
    min_teeth_no_undercut,
    pair_geometry,
    reference_diameter,
    sum_of_profile_shifts,
    transverse_base_pitch,
    transverse_pressure_angle,
    transverse_tooth_thickness,
    virtual_number_of_teeth,
    working_pressure_angle,
)

DEG = math.pi / 180.0


# --------------------------------------------------------------------------- published example
@pytest.fixture(scope="module")
def khk():
    """KHK Gear Technical Reference (Kohara Gear Industry), section "Helical gears",
    Table 4.10 "The calculations for a helical gear in the normal system":
    m_n = 3 mm, alpha_n = 20 deg, beta = 30 deg, z = 12/60, x_n = +0.09809/0, with the
    addenda h_a1 = (1 + y - x2) m_n, h_a2 = (1 + y - x1) m_n, i.e. tip alteration
    k = y - (x1 + x2) that keeps the standard clearance (keep_clearance=True)."""
    return pair_geometry(
        12, 60, 3e-3, 20 * DEG, 30 * DEG, b1=0.030, x1=0.09809, x2=0.0, keep_clearance=True
    )


def test_khk_table_4_10_angles_and_center_distance(khk):
    # Independent arithmetic:
    #   alpha_t = atan(tan 20 / cos 30) = atan(0.363970 / 0.866025) = 22.79588 deg
    #   inv(alpha_t) = tan(22.79588) - 0.397865 rad = 0.420276 - 0.397865 = 0.022411
    #   inv(alpha_wt) = 0.022411 + 2 tan 20 (0.09809)/72 = 0.022411 + 0.000992 = 0.023405
    #   alpha_wt = inv^-1(0.023405) = 23.1126 deg
    #   y = 72/(2 cos 30) (cos 22.79588 / cos 23.1126 - 1) = 41.5692 * 0.0023443 = 0.09744
    #   a = (41.5692 + 0.09744) * 3 = 125.000 mm
    assert math.degrees(khk.alpha_t) == pytest.approx(22.79588, abs=1e-5)
    assert float(involute(khk.alpha_wt)) == pytest.approx(0.023405, abs=1e-6)
    assert math.degrees(khk.alpha_wt) == pytest.approx(23.1126, abs=1e-4)
    assert khk.y == pytest.approx(0.09744, abs=1e-5)
    assert khk.a_w * 1e3 == pytest.approx(125.000, abs=1e-3)


def test_khk_table_4_10_diameters(khk):
    mm = khk.to_dict_mm()
    # Table values [mm]. Independent arithmetic:
    #   d1 = 12*3/cos 30 = 41.569, d2 = 60*3/cos 30 = 207.846
    #   d_b = d cos(alpha_t): 41.569*0.921870 = 38.322, 207.846*0.921870 = 191.611
    #   d_w = d_b / cos(alpha_wt): 38.322/0.919727 = 41.667, 191.611/0.919727 = 208.333
    #   h_a1 = (1 + 0.09744 - 0) 3 = 3.292, h_a2 = (1 + 0.09744 - 0.09809) 3 = 2.998
    #   h = (2.25 + 0.09744 - 0.09809) 3 = 6.748
    #   d_a1 = 41.569 + 2*3.292 = 48.153 (table rounds h_a first; unrounded 48.1539)
    #   d_a2 = 207.846 + 2*2.998 = 213.842, d_f = d_a - 2 h: 34.657, 200.346
    expected = {
        "d1_mm": 41.569,
        "d2_mm": 207.846,
        "db1_mm": 38.322,
        "db2_mm": 191.611,
        "dw1_mm": 41.667,
        "dw2_mm": 208.333,
        "da1_mm": 48.153,
        "da2_mm": 213.842,
        "df1_mm": 34.657,
        "df2_mm": 200.346,
        "h_mm": 6.748,
    }
    for key, value in expected.items():
        assert mm[key] == pytest.approx(value, abs=1e-3), key
    assert (khk.da1 - khk.d1) / 2 * 1e3 == pytest.approx(3.292, abs=1e-3)
    assert (khk.da2 - khk.d2) / 2 * 1e3 == pytest.approx(2.998, abs=1e-3)


def test_khk_without_tip_alteration():
    # k = 0: d_a1 = d1 + 2 m_n (1 + x1) = 41.56922 + 6 * 1.09809 = 48.15776 mm
    g = pair_geometry(12, 60, 3e-3, 20 * DEG, 30 * DEG, b1=0.030, x1=0.09809, x2=0.0)
    assert g.k == 0.0
    assert g.da1 * 1e3 == pytest.approx(48.158, abs=1e-3)
    assert g.da2 * 1e3 == pytest.approx(207.846 + 6.0, abs=1e-3)


def test_overlap_ratio_closed_form(khk):
    # eps_beta = b sin(beta) / (pi m_n) = 30 * 0.5 / (3 pi) = 1.591549
    assert khk.eps_beta == pytest.approx(15.0 / (3.0 * math.pi), rel=1e-12)
    assert khk.eps_gamma == pytest.approx(khk.eps_alpha + khk.eps_beta, rel=1e-15)


# --------------------------------------------------------------------------- invariants
GEOMETRIES = [
    dict(z1=12, z2=60, m_n=3e-3, alpha_n=20 * DEG, beta=30 * DEG, b1=0.03, x1=0.09809, x2=0.0),
    dict(z1=19, z2=104, m_n=4e-3, alpha_n=20 * DEG, beta=0.0, b1=0.05, x1=0.5, x2=0.15),
    dict(z1=23, z2=71, m_n=2e-3, alpha_n=17.5 * DEG, beta=-22 * DEG, b1=0.02, x1=0.3, x2=-0.2),
    dict(z1=30, z2=31, m_n=1.5e-3, alpha_n=25 * DEG, beta=12 * DEG, b1=0.015, x1=0.0, x2=0.0),
]


@pytest.mark.parametrize("kw", GEOMETRIES)
def test_addendum_contact_ratios_add_up(kw):
    g = pair_geometry(**kw)
    assert g.eps_1 + g.eps_2 == pytest.approx(g.eps_alpha, rel=1e-12)
    assert g.eps_1 > 0.0 and g.eps_2 > 0.0
    # path of contact recomputed from the radii of curvature at tip and working pitch point
    g_alpha = (
        0.5 * math.sqrt(g.da1**2 - g.db1**2)
        + 0.5 * math.sqrt(g.da2**2 - g.db2**2)
        - g.a_w * math.sin(g.alpha_wt)
    )
    assert g.eps_alpha == pytest.approx(g_alpha / (math.pi * g.db1 / g.z1), rel=1e-12)


@pytest.mark.parametrize("kw", GEOMETRIES)
def test_working_pitch_diameters_consistent(kw):
    g = pair_geometry(**kw)
    assert g.dw1 == pytest.approx(g.db1 / math.cos(g.alpha_wt), rel=1e-12)
    assert g.dw2 == pytest.approx(g.db2 / math.cos(g.alpha_wt), rel=1e-12)
    assert 0.5 * (g.dw1 + g.dw2) == pytest.approx(g.a_w, rel=1e-12)


def test_center_distance_round_trip():
    z1, z2, m_n, a_n, beta = 17, 53, 2.5e-3, 20 * DEG, 18 * DEG
    a0 = (z1 + z2) * m_n / (2 * math.cos(beta))
    a_w = a0 + np.linspace(-0.8, 2.5, 41) * m_n
    x_sum = sum_of_profile_shifts(z1, z2, m_n, a_n, beta, a_w)
    back = center_distance(z1, z2, m_n, a_n, beta, 0.3 * x_sum, 0.7 * x_sum)
    np.testing.assert_allclose(back, a_w, rtol=0.0, atol=1e-12)
    # and the other way round: profile shifts -> a_w -> profile shifts
    xs = np.linspace(-0.5, 1.5, 21)
    again = sum_of_profile_shifts(
        z1, z2, m_n, a_n, beta, center_distance(z1, z2, m_n, a_n, beta, xs, 0.0)
    )
    np.testing.assert_allclose(again, xs, rtol=0.0, atol=1e-9)
    assert abs(sum_of_profile_shifts(z1, z2, m_n, a_n, beta, a0)) < 1e-12


def test_spur_limit_matches_spur_formulas():
    z, m, a = 20, 2e-3, 20 * DEG
    assert float(transverse_pressure_angle(a, 0.0)) == pytest.approx(a, rel=1e-15)
    assert float(base_helix_angle(a, 0.0)) == 0.0
    assert float(reference_diameter(z, m, 0.0)) == pytest.approx(z * m, rel=1e-15)
    assert float(base_diameter(z, m, a, 0.0)) == pytest.approx(z * m * math.cos(a), rel=1e-15)
    assert float(transverse_base_pitch(m, a, 0.0)) == pytest.approx(math.pi * m * math.cos(a))
    assert float(virtual_number_of_teeth(z, a, 0.0)) == pytest.approx(z, rel=1e-15)
    # spur pair z = 20/40, m = 2 mm, x = 0: a = 60 mm and textbook contact ratio
    g = pair_geometry(20, 40, m, a, 0.0, b1=0.02)
    assert g.a_w == pytest.approx(0.060, rel=1e-12)
    assert g.alpha_wt == pytest.approx(a, abs=1e-12)
    r_a1, r_b1, r_a2, r_b2 = 0.022, 0.020 * math.cos(a), 0.042, 0.040 * math.cos(a)
    eps = (math.sqrt(r_a1**2 - r_b1**2) + math.sqrt(r_a2**2 - r_b2**2) - 0.060 * math.sin(a)) / (
        math.pi * m * math.cos(a)
    )
    assert g.eps_alpha == pytest.approx(eps, rel=1e-12)
    assert g.eps_beta == 0.0


def test_spur_shifted_pair_matches_independent_implementation():
    # Cross-check (not a published table): spur m = 4 mm, z = 19/104, x = 0.5/0.15,
    # values printed by the independent DIN 3990 implementation hanslhansl/din3990
    # (tests/test_1.py): a_w = 248.506843355171 mm, alpha_wt = 21.531902292465457 deg,
    # eps_alpha = 1.5363235945832296, d_a = 88.0/425.2 mm.
    g = pair_geometry(19, 104, 4e-3, 20 * DEG, 0.0, b1=0.04864, x1=0.5, x2=0.15)
    assert g.a_w * 1e3 == pytest.approx(248.506843355171, rel=1e-12)
    assert math.degrees(g.alpha_wt) == pytest.approx(21.531902292465457, rel=1e-12)
    assert g.eps_alpha == pytest.approx(1.5363235945832296, rel=1e-12)
    assert (g.da1 * 1e3, g.da2 * 1e3) == pytest.approx((88.0, 425.2), rel=1e-12)


def test_helical_base_pitch_identities():
    m_n, a_n, beta = 3e-3, 20 * DEG, np.linspace(0.0, 40.0, 9) * DEG
    p_et = transverse_base_pitch(m_n, a_n, beta)
    alpha_t = transverse_pressure_angle(a_n, beta)
    np.testing.assert_allclose(p_et, math.pi * m_n / np.cos(beta) * np.cos(alpha_t), rtol=1e-14)
    np.testing.assert_allclose(p_et, math.pi * base_diameter(31, m_n, a_n, beta) / 31, rtol=1e-14)
    # tan(beta_b) = tan(beta) cos(alpha_t)
    np.testing.assert_allclose(
        np.tan(base_helix_angle(a_n, beta)), np.tan(beta) * np.cos(alpha_t), rtol=1e-13, atol=1e-15
    )


def test_addendum_contact_ratio_zero_at_pitch_circle():
    # tip circle through the working pitch point -> no addendum contact
    d_b, alpha_wt = 0.05, 22 * DEG
    assert float(addendum_contact_ratio(d_b / math.cos(alpha_wt), d_b, alpha_wt, 0.01)) == (
        pytest.approx(0.0, abs=1e-14)
    )


# --------------------------------------------------------------------------- undercut
def test_undercut_limit_classic_spur_value():
    # 2 / sin^2(20 deg) = 2 / 0.116978 = 17.097 -> the classic "17 teeth"
    z_min = float(min_teeth_no_undercut(20 * DEG, 0.0, 0.0, 1.0))
    assert z_min == pytest.approx(17.097, abs=1e-3)
    assert round(z_min) == 17
    # positive shift lowers the limit linearly: x = 0.5 halves it
    assert float(min_teeth_no_undercut(20 * DEG, 0.0, 0.5)) == pytest.approx(z_min / 2)
    # x = 1 - z sin^2(alpha)/2 is exactly the shift that avoids undercut for z teeth
    x12 = 1.0 - 12 * math.sin(20 * DEG) ** 2 / 2
    assert float(min_teeth_no_undercut(20 * DEG, 0.0, x12)) == pytest.approx(12.0)


def test_undercut_limit_helical_close_to_virtual_teeth_rule():
    beta = np.array([10.0, 20.0, 30.0]) * DEG
    z_min = min_teeth_no_undercut(20 * DEG, beta)
    approx = 2.0 * np.cos(beta) ** 3 / math.sin(20 * DEG) ** 2
    assert np.all(z_min < 17.1)
    np.testing.assert_allclose(z_min, approx, rtol=0.06)
    assert np.all(np.diff(z_min) < 0.0)


# --------------------------------------------------------------------------- involute
def test_involute_published_value():
    # inv 20 deg = 0.0149044 (involute function tables)
    assert float(involute(20 * DEG)) == pytest.approx(0.0149044, abs=1e-7)
    assert float(inverse_involute(0.0149044)) == pytest.approx(20 * DEG, abs=1e-6)


def test_inverse_involute_round_trip():
    alpha = np.linspace(0.0, 1.3, 20001)
    np.testing.assert_allclose(inverse_involute(involute(alpha)), alpha, rtol=0.0, atol=1e-12)
    inv = np.geomspace(1e-12, 5.0, 500)
    np.testing.assert_allclose(involute(inverse_involute(inv)), inv, rtol=1e-12)
    assert inverse_involute(np.zeros((2, 3))).shape == (2, 3)
    assert float(inverse_involute(0.0)) == 0.0


def test_inverse_involute_rejects_negative():
    with pytest.raises(InputError, match="inv"):
        inverse_involute(-0.01)


def test_working_pressure_angle_zero_shift_is_transverse_angle():
    alpha_t = transverse_pressure_angle(20 * DEG, 25 * DEG)
    assert float(working_pressure_angle(20, 45, 0.2, -0.2, 20 * DEG, 25 * DEG)) == (
        pytest.approx(float(alpha_t), abs=1e-13)
    )


# --------------------------------------------------------------------------- tooth thickness
def test_tooth_thickness_on_reference_and_base_circle():
    z, m_n, a_n, beta, x = 25, 2e-3, 20 * DEG, 15 * DEG, 0.3
    d = float(reference_diameter(z, m_n, beta))
    s_t = m_n / math.cos(beta) * (math.pi / 2 + 2 * x * math.tan(a_n))
    assert float(transverse_tooth_thickness(z, m_n, a_n, beta, x, d)) == pytest.approx(s_t)
    alpha_t = float(transverse_pressure_angle(a_n, beta))
    d_b = d * math.cos(alpha_t)
    s_b = d_b * (s_t / d + math.tan(alpha_t) - alpha_t)
    assert float(transverse_tooth_thickness(z, m_n, a_n, beta, x, d_b)) == pytest.approx(s_b)


def test_large_shift_makes_small_pinion_pointed():
    # thickness falls with diameter; a strong shift on 10 teeth gives a pointed tip
    d_y = np.linspace(0.021, 0.026, 6)
    s = transverse_tooth_thickness(10, 2e-3, 20 * DEG, 0.0, 0.3, d_y)
    assert np.all(np.diff(s) < 0.0)
    d_a = 10 * 2e-3 + 2 * 2e-3 * (1.0 + 1.2)
    assert float(transverse_tooth_thickness(10, 2e-3, 20 * DEG, 0.0, 1.2, d_a)) < 0.0


# --------------------------------------------------------------------------- builder
def test_profile_shift_split_rules():
    base = dict(z1=17, z2=103, m_n=8e-3, alpha_n=20 * DEG, beta=15.8 * DEG, b1=0.1, a_w=0.5)
    x_sum = float(sum_of_profile_shifts(17, 103, 8e-3, 20 * DEG, 15.8 * DEG, 0.5))
    keep_x1 = pair_geometry(**base, x1=0.145)
    assert keep_x1.x1 == 0.145 and keep_x1.x2 == pytest.approx(x_sum - 0.145, abs=1e-15)
    keep_x2 = pair_geometry(**base, x2=0.1)
    assert keep_x2.x2 == 0.1 and keep_x2.x1 == pytest.approx(x_sum - 0.1, abs=1e-15)
    equal = pair_geometry(**base)
    assert equal.x1 == equal.x2 == pytest.approx(x_sum / 2)
    for g in (keep_x1, keep_x2, equal):
        assert g.a_w == pytest.approx(0.5, rel=1e-12)


def test_to_dict_mm_units(khk):
    out = khk.to_dict_mm()
    assert out["a_w_mm"] == pytest.approx(khk.a_w * 1e3)
    assert out["beta_deg"] == pytest.approx(30.0)
    assert out["m_n_mm"] == pytest.approx(3.0)
    assert out["z1"] == 12 and out["eps_alpha"] == khk.eps_alpha
    assert "d1" not in out and "alpha_wt" not in out


@pytest.mark.parametrize(
    ("kw", "key"),
    [
        (dict(z1=2), "z1"),
        (dict(m_n=-1e-3), "m_n"),
        (dict(beta=50 * DEG), "beta"),
        (dict(b1=0.0), "b1"),
        (dict(a_w=0.05), "a_w"),
        (dict(a_w=0.126, x1=0.1, x2=0.1), "x2"),
        (dict(x1=-2.0), "x1"),
        (dict(x1=-3.0), "x1"),
    ],
)
def test_bad_input_raises_config_error(kw, key):
    args = dict(z1=12, z2=60, m_n=3e-3, alpha_n=20 * DEG, beta=30 * DEG, b1=0.03)
    args.update(kw)
    with pytest.raises(ConfigError) as err:
        pair_geometry(**args)
    assert err.value.key == key
    assert str(err.value).startswith(f"{key} = ")


def _bits(v) -> bytes:
    return np.asarray(v, dtype=float).tobytes()


def test_scalar_involute_paths_give_the_bits_of_the_array_paths():
    """A float (or np.float64) takes the scalar paths; a 0-d array the array ones."""
    rng = np.random.default_rng(3)
    alphas = [0.0, -0.0, 1e-300, 1e-8, 0.05, 0.0999999999, 0.1, 0.1000000001, 0.35, 0.6,
              1.2, 1.5, math.radians(20.0), *rng.uniform(0.0, 1.5, 400),
              *rng.uniform(0.0, 0.1, 200), *(-rng.uniform(0.0, 0.1, 50))]
    for a in alphas:
        for x in (float(a), np.float64(a)):
            fast, ref = involute(x), involute(np.asarray(a))
            assert type(fast) is type(ref) and _bits(fast) == _bits(ref), a
    invs = [0.0, -0.0, 1e-300, 1e-12, 1e-6, 0.0149, 0.02, 0.5, 3.0, 50.0,
            *rng.uniform(0.0, 0.1, 400), *(10.0 ** rng.uniform(-12, 2, 200))]
    for c in invs:
        for x in (float(c), np.float64(c)):
            fast, ref = inverse_involute(x), inverse_involute(np.asarray(c))
            assert type(fast) is type(ref) and _bits(fast) == _bits(ref), c
    for bad in (-1e-3, math.inf, math.nan):
        with pytest.raises(InputError) as fast:
            inverse_involute(bad)
        with pytest.raises(InputError) as ref:
            inverse_involute(np.asarray(bad))
        assert str(fast.value) == str(ref.value)
