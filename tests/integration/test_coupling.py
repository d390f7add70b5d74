"""The one-pass ``step`` coupling against the ``picard`` reference (thermal_core.coupling).

The default coupling must agree with whole-cycle Picard passes to 0.1 K at every node and
every step; reduced loads keep the tests fast: two windows of the WLTC (its
start and its extra-high phase from a warm gearbox) and a stationary heat-up.
"""

from __future__ import annotations

import json

import numpy as np
import pytest

from thermal_core.cli import main
from thermal_core.coupling import predict_trajectory, slice_load
from thermal_core.cycles import load_cycle
from thermal_core.load_case import CycleLoad, StationaryLoad, load_steps
from thermal_core.model import GearboxModel
from thermal_core.simulation import simulate
from thermal_core.state import capacities, load_state, operating_state

AGREEMENT_K = 0.1


@pytest.fixture(scope="module")
def model():
    return GearboxModel("vw_id3")


def _temps(res) -> np.ndarray:
    return res.temperatures.drop(columns="time_s").to_numpy()


LOADS = {
    "wltc_start": (lambda: CycleLoad(load_cycle("wltc3b").segment(0.0, 400.0)), 26.4),
    "wltc_extra_high": (lambda: CycleLoad(load_cycle("wltc3b").segment(1400.0, 1800.0)), 60.0),
    "stationary": (lambda: StationaryLoad(2000.0, 20.0, 1800.0, 2.0), 26.4),
}


@pytest.mark.parametrize("case", LOADS)
def test_step_agrees_with_picard_at_every_node_and_step(model, case):
    make, start = LOADS[case]
    kw = dict(start_temp_C=start, ambient_C=24.0)
    ref = simulate(model, make(), coupling="picard", picard_tol_K=1e-4, passes=12, **kw)
    one = simulate(model, make(), coupling="step", window_steps=150, **kw)
    assert ref.summary.coupling == "picard" and one.summary.coupling == "step"
    assert ref.temperatures.shape == one.temperatures.shape
    dev = np.abs(_temps(one) - _temps(ref)).max()
    assert dev < AGREEMENT_K
    s = one.summary
    assert abs(s.energy_residual_J) < 1e-9 * s.loss_energy_J
    assert s.picard_passes == 0 and s.picard_change_K is None
    assert s.loss_energy_J == pytest.approx(ref.summary.loss_energy_J, rel=1e-3)


def test_the_correction_improves_on_the_prediction(model):
    """The predicted trajectory alone is off by tenths of a kelvin; the corrected one is not
    (fails if the step coupling returned its prediction uncorrected)."""
    load = CycleLoad(load_cycle("wltc3b").segment(1400.0, 1800.0))
    ref = simulate(model, load, coupling="picard", picard_tol_K=1e-4, passes=12,
                   start_temp_C=60.0, ambient_C=24.0)
    ld = load_state(model, load_steps(load, model.gearbox))
    cap = capacities(model, ld.oil.mean_oil_volume_m3)
    pred, _ = predict_trajectory(model, ld, cap, 60.0, 24.0, window_steps=150)
    dev_pred = np.abs(pred - _temps(ref)[:-1]).max()
    one = simulate(model, load, coupling="step", window_steps=150, start_temp_C=60.0,
                   ambient_C=24.0)
    dev_step = np.abs(_temps(one) - _temps(ref)).max()
    assert dev_pred > 0.1
    assert dev_step < dev_pred / 5
    assert one.summary.coupling_correction_K == pytest.approx(
        np.abs(_temps(one)[:-1] - pred).max(), rel=1e-9)


def test_a_window_of_the_load_evaluates_like_those_steps_of_the_whole(model):
    ld = load_state(model, load_steps(CycleLoad(load_cycle("wltc3b").segment(0.0, 200.0)),
                                      model.gearbox))
    T = np.linspace(30.0, 70.0, ld.steps.steps)[:, None] + np.zeros(model.network.n)
    whole = operating_state(model, ld, T, ambient_C=24.0)
    part = operating_state(model, slice_load(ld, 50, 120), T[50:120], ambient_C=24.0)
    np.testing.assert_array_equal(part.conductance_W_per_K, whole.conductance_W_per_K[50:120])
    np.testing.assert_array_equal(part.power_W, whole.power_W[50:120])
    np.testing.assert_array_equal(part.capacity_flow_W_per_K,
                                  whole.capacity_flow_W_per_K[50:120])


def test_cli_coupling_flag(tmp_path, capsys):
    args = ["simulate", "vw_id3", "--speed-rpm", "2000", "--torque-Nm", "20",
            "--duration-s", "300"]
    assert main([*args, "--coupling", "picard", "--out", str(tmp_path / "p")]) == 0
    assert main([*args, "--coupling", "step", "--out", str(tmp_path / "s")]) == 0
    p = json.loads((tmp_path / "p" / "summary.json").read_text())
    s = json.loads((tmp_path / "s" / "summary.json").read_text())
    assert (p["coupling"], s["coupling"]) == ("picard", "step")
    assert abs(p["hotspot_C"] - s["hotspot_C"]) < AGREEMENT_K
    assert main([*args, "--coupling", "newton", "--out", str(tmp_path / "x")]) == 2
    assert "coupling = 'newton'" in capsys.readouterr().err
