"""The gearbox optimisation end to end on the smoke preset (CI's reduced population)."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from optimizer.gearbox.design_space import design_space, design_to_config
from thermal_core.cli import main
from thermal_core.gearbox import load_gearbox


@pytest.fixture(scope="module")
def smoke_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("opt") / "run"
    assert main(["optimize", "--preset", "smoke", "--out", str(out), "--no-progress"]) == 0
    return out


def test_smoke_run_writes_report(smoke_run):
    for f in ("report.html", "pareto.png", "parallel.png", "convergence.png", "pareto.csv",
              "evaluations.csv", "run.json", "archive.sqlite"):
        assert (smoke_run / f).stat().st_size > 0, f
    html = (smoke_run / "report.html").read_text()
    assert "data:image/png;base64" in html


def test_smoke_pareto_designs_feasible_and_non_dominated(smoke_run):
    ev = pd.read_csv(smoke_run / "evaluations.csv")
    for col in ("hotspot_C", "cycle_efficiency", "loss_energy_J", "feasible"):
        assert col in ev.columns
    par = pd.read_csv(smoke_run / "pareto.csv")
    assert len(par) >= 1  # the base design is evaluated and feasible
    assert par["feasible"].all()
    feas = ev[ev["feasible"] & (ev["status"] == "ok")][["hotspot_C", "loss_energy_J"]].to_numpy()
    for f in par[["hotspot_C", "loss_energy_J"]].to_numpy():
        dominated = np.all(feas <= f, axis=1) & np.any(feas < f, axis=1)
        assert not dominated.any()
    base = ev[ev["is_base"]]
    assert len(base) == 1 and bool(base["feasible"].iloc[0])


def test_colliding_designs_carry_their_overlap(smoke_run):
    ev = pd.read_csv(smoke_run / "evaluations.csv")
    infeasible = ev[ev["error"].fillna("").str.startswith("InfeasibleDesign")]
    assert len(infeasible) > 0  # the smoke population has designs failing a cheap check
    screened = infeasible["error"].str.contains("screened out before simulation")
    coll = infeasible[~screened]
    assert (coll["geometry"] > 0).all()
    # a design screened out carries its graded values and was not simulated
    cheap = ["geometry", "ratio", "root_safety", "flank_safety", "envelope", "immersion"]
    assert (infeasible[screened][cheap].max(axis=1) > 0).all()
    assert not infeasible["simulated"].astype(bool).any()
    assert (ev.loc[ev["status"] == "ok", "geometry"] == 0).all()


def test_design_to_config_reproduces_the_base_kinematics():
    gb = load_gearbox("vw_id3")
    sp = design_space(gb)
    d = sp.base_design()
    g2 = design_to_config(sp, d)
    assert g2.total_ratio == pytest.approx(gb.total_ratio, rel=1e-12)
    assert [s.pinion.teeth for s in g2.stages] == [s.pinion.teeth for s in gb.stages]
    # every variable of the space is in the base design and inside its bounds
    for v in sp.variables:
        x = d[v.name]
        if v.kind == "choice":
            assert x in v.options
        else:
            assert v.low <= x <= v.high


def test_design_changes_module_and_oil():
    gb = load_gearbox("vw_id3")
    sp = design_space(gb)
    d = sp.base_design() | {"stage2.module_mm": 3.0, "oil_volume_dm3": 0.7}
    g2 = design_to_config(sp, d)
    assert g2.stages[1].pinion.normal_module == pytest.approx(3e-3)
    assert g2.config.oil_volume == pytest.approx(0.7e-3)
    # the last stage's wheel follows from the target ratio
    assert abs(g2.total_ratio / gb.total_ratio - 1) < 0.03


def test_base_without_vehicle_is_rejected(tmp_path, capsys):
    assert main(["optimize", "--base", "paper_example", "--preset", "smoke",
                 "--out", str(tmp_path / "r"), "--no-progress"]) == 2
    assert "[vehicle]" in capsys.readouterr().err


def test_a_sump_whose_end_walls_leave_the_housing_is_graded_not_failed():
    """A design whose auto sump reaches past its group's housing by the wall thickness is an
    infeasible design with a graded geometry value (how far the wall sticks out over the
    overlap scale), not a failure with the full penalty."""
    from optimizer.gearbox.problem import OVERLAP_SCALE_M, gearbox_problem
    from optimizer.records import design_hash, evaluate_design

    spec = gearbox_problem()
    d = {"stage1.pinion_teeth": 23, "stage1.ratio": 2.3298715615418883,
         "stage1.module_mm": 1.75, "stage1.angle_deg": 289.81082238298836,
         "stage2.pinion_teeth": 19, "stage2.module_mm": 2.5,
         "stage2.rel_angle_deg": 40.76873299795736, "oil_volume_dm3": 0.8172786955456876}
    rec = evaluate_design(spec.evaluate, d, spec.objectives, spec.constraints, design_hash(d))
    assert rec.error.startswith("InfeasibleDesign: housing.sump.y_mm: the sump's end walls")
    wall_m = load_gearbox("vw_id3").config.housing.wall_thickness
    assert f"by {wall_m * 1e3:.2f} mm" in rec.error
    assert np.isclose(rec.constraints["geometry"], wall_m / OVERLAP_SCALE_M)
    assert not rec.feasible and not rec.extra["simulated"]
