"""Tests of thermal_core.lubricant (Walther fit, properties, library, config parsing)."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from thermal_core.errors import ConfigError, InputError
from thermal_core.lubricant import (
    Lubricant,
    available_lubricants,
    get_lubricant,
    lubricant_from_dict,
    walther_fit,
)

K0 = 273.15


def test_walther_fit_id3_oil_published_values():
    # physics.md section 6 [V:calc]: Liqui Moly 70W-75W GL-4, nu40 = 30.8, nu100 = 5.9, c = 0.8.
    # W40 = log10 log10(31.6) = log10(1.49969) = 0.176001,
    # W100 = log10 log10(6.7) = log10(0.826075) = -0.082981,
    # B = (W40 - W100)/(log10 373.15 - log10 313.15) = 0.258981/0.0761310 = 3.40178,
    # A = W40 + B log10 313.15 = 0.176001 + 3.40178 * 2.495752 = 8.66601.
    oil = get_lubricant("vw_id3_ev_oil_70w75")
    A, B = oil.walther_constants()
    assert A == pytest.approx(8.6660, abs=5e-5)
    assert B == pytest.approx(3.40178, abs=5e-6)
    assert (A, B) == pytest.approx(walther_fit(30.8, 313.15, 5.9, 373.15, 0.8))
    # Datasheet values reproduced by the fit (physics.md 6): nu50 = 21.46, nu80 = 9.12,
    # nu90 = 7.25 mm2/s, e.g. nu80 = 10^(10^(8.66601 - 3.40178 log10 353.15)) - 0.8
    #                        = 10^(10^(8.66601 - 8.66760)) - 0.8 = 10^0.996353 - 0.8 = 9.116.
    nu = oil.nu_m2_s(np.array([50.0, 80.0, 90.0]) + K0) * 1e6
    np.testing.assert_allclose(nu, [21.46, 9.12, 7.25], atol=0.01)
    # the fit passes through its two data points
    np.testing.assert_allclose(oil.nu_m2_s_C([40.0, 100.0]) * 1e6, [30.8, 5.9], rtol=1e-12)


def test_paper_oil_matches_method_paper_table4():
    # Method paper Table 4: rho = 857.95 kg/m3 and eta = 0.05019 Pa s at 50 C,
    # hence nu50 = 0.05019 / 857.95 = 58.50e-6 m2/s.
    oil = get_lubricant("paper_gl4_sae80w")
    assert float(oil.nu_m2_s_C(50.0)) * 1e6 == pytest.approx(58.50, abs=0.01)
    assert float(oil.rho_C(50.0)) == pytest.approx(857.95, abs=0.01)
    assert float(oil.eta_Pa_s_C(50.0)) == pytest.approx(0.05019, abs=2e-5)
    assert "nu40_mm2_s" in oil.assumptions and "nu100_mm2_s" in oil.assumptions
    assert 9.0 <= oil.nu100_mm2_s <= 10.0


def test_iso_vg68_nominal():
    oil = get_lubricant("iso_vg_68_mineral")
    assert float(oil.nu_m2_s_C(40.0)) == pytest.approx(68e-6, rel=1e-12)
    assert oil.walther_c == 0.7
    assert oil.base_oil == "mineral"


def test_density_linear_law_and_eta():
    # rho(80 C) = 845 (1 - 5.5e-4 * 65) = 845 * 0.96425 = 814.79 kg/m3
    oil = get_lubricant("vw_id3_ev_oil_70w75")
    assert float(oil.rho_C(80.0)) == pytest.approx(814.79, abs=0.01)
    T = np.array([300.0, 350.0, 400.0])
    np.testing.assert_allclose(oil.eta_Pa_s(T), oil.rho(T) * oil.nu_m2_s(T), rtol=1e-14)


def test_k_cp_reference_and_slope():
    oil = get_lubricant("vw_id3_ev_oil_70w75")
    assert float(oil.k_C(40.0)) == pytest.approx(oil.k_W_per_mK)
    assert float(oil.cp_C(40.0)) == pytest.approx(oil.cp_J_per_kgK)
    # Cragoe slope: cp(90)/cp(40) = (1.684 + 0.3051)/(1.684 + 0.1356) = 1.9891/1.8196 = 1.09315
    assert float(oil.cp_C(90.0) / oil.cp_C(40.0)) == pytest.approx(1.09315, rel=1e-5)
    # k(90)/k(40) = (1 - 0.0486)/(1 - 0.0216) = 0.9514/0.9784 = 0.972404
    assert float(oil.k_C(90.0) / oil.k_C(40.0)) == pytest.approx(0.972404, rel=1e-5)
    assert {"k_W_per_mK", "cp_J_per_kgK"} <= set(oil.assumptions)
    assert oil.source("k_W_per_mK").startswith("Assumption")


def test_pressure_viscosity_mineral():
    # alpha_p = 0.1390 nu^0.9904 1e-8 1/Pa; VG68 at 40 C: 0.139 * 68^0.9904 = 0.139 * 65.30
    # = 9.077 -> 9.08e-8 1/Pa
    oil = get_lubricant("iso_vg_68_mineral")
    assert float(oil.pressure_viscosity_Pa(313.15)) == pytest.approx(9.077e-8, rel=1e-4)


def test_vectorised_shapes():
    oil = get_lubricant("vw_id3_ev_oil_70w75")
    T = np.linspace(290.0, 400.0, 1800).reshape(900, 2)
    for f in (oil.nu_m2_s, oil.rho, oil.eta_Pa_s, oil.k, oil.cp, oil.pressure_viscosity_Pa):
        assert f(T).shape == (900, 2)


def test_celsius_passed_as_kelvin_is_rejected():
    oil = get_lubricant("vw_id3_ev_oil_70w75")
    with pytest.raises(InputError, match="T_K"):
        oil.nu_m2_s(80.0)


def test_get_lubricant_unknown_name():
    with pytest.raises(ConfigError) as exc:
        get_lubricant("castor_oil")
    msg = str(exc.value)
    assert msg.startswith("lubricant.name = 'castor_oil': known:")
    for name in available_lubricants():
        assert name in msg


def test_library_entries_have_sources_for_assumptions():
    for name in available_lubricants():
        oil = get_lubricant(name)
        for field in oil.assumptions:
            assert oil.source(field), (name, field)


def test_from_dict_inline_defaults_to_cragoe():
    oil = lubricant_from_dict(
        {
            "name": "x",
            "nu40_mm2_s": 46.0,
            "nu100_mm2_s": 6.8,
            "rho15_kg_m3": 870.0,
            "base_oil": "mineral",
        },
        key_prefix="gearbox.lubricant",
    )
    # Cragoe at 40 C: k = 0.1172 * 0.9784 / 0.870 = 0.13180; cp = 1819.6/sqrt(0.87) = 1950.8
    assert oil.k_W_per_mK == pytest.approx(0.1318, abs=1e-4)
    assert oil.cp_J_per_kgK == pytest.approx(1950.8, abs=0.1)
    assert oil.walther_c == 0.8
    assert oil.alpha_T_per_K == -5.8e-4
    assert "k_W_per_mK" in oil.assumptions


def test_from_dict_library_override():
    oil = lubricant_from_dict({"name": "vw_id3_ev_oil_70w75", "rho15_kg_m3": 850.0})
    assert oil.rho15_kg_m3 == 850.0
    assert oil.nu40_mm2_s == 30.8
    assert oil.source("rho15_kg_m3") == "configuration"


@pytest.mark.parametrize(
    ("d", "key"),
    [
        (
            {"name": "x", "nu40_mm2_s": 46.0, "rho15_kg_m3": 870.0, "base_oil": "pao"},
            "cfg.oil.nu100_mm2_s",
        ),
        (
            {
                "name": "x",
                "nu40_mm2_s": 5.0,
                "nu100_mm2_s": 6.0,
                "rho15_kg_m3": 870.0,
                "base_oil": "pao",
            },
            "cfg.oil.nu100_mm2_s",
        ),
        (
            {
                "name": "x",
                "nu40_mm2_s": 46.0,
                "nu100_mm2_s": 6.0,
                "rho15_kg_m3": 870.0,
                "base_oil": "olive",
            },
            "cfg.oil.base_oil",
        ),
        ({"name": "vw_id3_ev_oil_70w75", "walther_c": 2.0}, "cfg.oil.walther_c"),
        ({"name": "vw_id3_ev_oil_70w75", "viscosity": 2.0}, "cfg.oil.viscosity"),
        ({"name": "vw_id3_ev_oil_70w75", "rho15_kg_m3": -1.0}, "cfg.oil.rho15_kg_m3"),
    ],
)
def test_from_dict_errors_name_the_key(d, key):
    with pytest.raises(ConfigError) as exc:
        lubricant_from_dict(d, key_prefix="cfg.oil")
    assert str(exc.value).startswith(key + " = ")


def test_dataclass_is_frozen_and_validated():
    oil = get_lubricant("vw_id3_ev_oil_70w75")
    with pytest.raises(AttributeError):
        oil.nu40_mm2_s = 10.0  # type: ignore[misc]
    with pytest.raises(ConfigError):
        Lubricant("bad", 30.0, 5.0, 845.0, 0.13, 2000.0, "wax")


@settings(max_examples=50, deadline=None)
@given(
    nu40=st.floats(10.0, 500.0),
    ratio=st.floats(3.0, 15.0),
    T1=st.floats(250.0, 450.0),
    dT=st.floats(1.0, 50.0),
)
def test_viscosity_decreases_with_temperature(nu40, ratio, T1, dT):
    oil = Lubricant("p", nu40, nu40 / ratio, 850.0, 0.13, 2000.0, "pao")
    assert oil.nu_m2_s(T1 + dT) < oil.nu_m2_s(T1)
    assert oil.nu_m2_s(T1 + dT) > 0.0
    assert oil.rho(T1 + dT) < oil.rho(T1)
