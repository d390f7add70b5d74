"""The gearbox design problem as the optimizer sees it: a thin adapter (one ProblemSpec).

``evaluate(design)`` maps the design vector to a gearbox (:mod:`optimizer.gearbox.design_space`),
checks it, simulates it over the driving cycle(s) (:func:`thermal_core.simulation.simulate`)
and returns objectives and normalised constraints (feasible when ``g <= 0``).

Formulations (``GearboxProblemOptions.formulation``)
    ``"screened"`` (default): the cheap checks of :mod:`optimizer.gearbox.screen`
    (configuration, ratio, ISO 6336 strength, collision, installation envelope) run first;
    a design that fails one of them is recorded as infeasible with its graded values and
    is not simulated (:class:`~optimizer.records.InfeasibleDesign`), nor is a design whose
    dip-lubricated wheels do not reach the oil (``immersion``, from the full geometry).
    The spec's ``screen`` lets sampling and mating breed only screened designs, the base
    design is in the first population and parents are chosen by constraint-dominance
    tournament. The encoding is the relative, periodic stage angle and the ordinal module;
    the oil volume starts at the physical minimum and the envelope is the one of the study
    file (:mod:`optimizer.gearbox.limits`).

    ``"legacy"``: the formulation before the screen, kept to compare against: absolute
    stage angles, module as a plain choice, oil volume from half the base volume, the
    base's bounding box + :data:`LEGACY_ENVELOPE_MARGIN` as envelope, a 2 mm immersion of
    the sump stage, random parents and every design that builds and does not collide
    simulated.

Objectives (minimised; ``objectives``): ``hotspot_C`` (the hottest node over the cycles of
the component classes in ``hotspot_of``, ``("all",)`` = every component node),
``loss_energy_J`` (over the main cycle), optionally ``mass_kg`` (internals),
``package_volume_dm3`` (the housing's bounding box) and ``neg_strength_margin``
(``1 - min(S_F / S_F,min, S_H / S_H,min)``).

Constraints: the cheap ones, ``immersion`` (``1 - min over the dip stages of h / h_min``),
``hotspot`` (``T_hot / hotspot_limit_C - 1``) and ``<class>_limit`` = ``T_class / limit - 1``
for every class of :data:`~optimizer.gearbox.limits.LIMIT_CLASSES` (its material limit).

A design that cannot be built (an invalid configuration, e.g. a gear below the undercut
limit) raises; the runner records the error and penalises it, so the run continues.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import partial

import numpy as np

from optimizer.gearbox import limits as lim
from optimizer.gearbox.design_space import DesignSpace, design_space
from optimizer.gearbox.screen import (
    CHEAP_CONSTRAINTS,
    OVERLAP_SCALE_M,
    S_MIN_FLANK,
    S_MIN_ROOT,
    ScreenContext,
    checked_design,
    envelope_extents,
    screen_gearbox_design,
    screen_gearbox_first,
)
from optimizer.screening import StagedScreen
from optimizer.spec import ProblemSpec
from thermal_core.errors import ConfigError

__all__ = ["GearboxProblemOptions", "gearbox_problem", "evaluate_gearbox_design",
           "FORMULATIONS", "OBJECTIVE_NAMES", "HOTSPOT_CLASSES", "LEGACY_MIN_IMMERSION_M",
           "LEGACY_ENVELOPE_MARGIN", "S_MIN_ROOT", "S_MIN_FLANK", "OVERLAP_SCALE_M"]

FORMULATIONS = ("screened", "legacy")
#: Objective names and the hypervolume box of each, from the base design's value:
#: [kind, ideal, nadir] (:func:`optimizer.pareto.box_from_base`).
OBJECTIVE_NAMES = {
    "hotspot_C": ["offset", -20.0, 5.0],
    "loss_energy_J": ["factor", 0.5, 1.05],
    "mass_kg": ["factor", 0.5, 1.2],
    "package_volume_dm3": ["factor", 0.5, 1.2],
    "neg_strength_margin": ["offset", -1.0, 0.5],
}
HOTSPOT_CLASSES = ("gear", "bearing", "seal", "shaft", "oil", "housing")
#: Minimum static immersion of the sump stage's wheel in the legacy formulation [m].
LEGACY_MIN_IMMERSION_M = 2e-3
#: Allowed growth of the housing extents over the base design, legacy formulation [-].
LEGACY_ENVELOPE_MARGIN = 0.10

CONSTRAINTS = CHEAP_CONSTRAINTS + ("immersion", "hotspot") + tuple(
    f"{c}_limit" for c in lim.LIMIT_CLASSES)


@dataclass(frozen=True)
class GearboxProblemOptions:
    base: str = "vw_id3"
    cycle: str = "wltc3b"
    hotspot_limit_C: float = 150.0
    ratio_tolerance: float = 0.01
    angle_steps: bool = False
    start_temp_C: float | None = None
    curves_dir: str | None = None
    formulation: str = "screened"
    hotspot_of: tuple[str, ...] = ("gear", "oil")
    objectives: tuple[str, ...] = ("hotspot_C", "loss_energy_J")
    extra_cycles: tuple[tuple[str, int], ...] = ()
    limits_C: tuple[tuple[str, float], ...] = ()
    envelope: lim.Envelope = lim.Envelope()


@dataclass(frozen=True)
class _Context:
    """Everything ``evaluate`` needs besides the design (picklable)."""

    screen: ScreenContext
    options: GearboxProblemOptions
    limits_C: dict
    dip_stages: tuple[int, ...]


def _check_options(o: GearboxProblemOptions) -> None:
    if o.formulation not in FORMULATIONS:
        raise ConfigError("--formulation", o.formulation, f"one of {', '.join(FORMULATIONS)}")
    allowed = ", ".join(HOTSPOT_CLASSES + ("all",))
    if not o.hotspot_of or any(c not in HOTSPOT_CLASSES + ("all",) for c in o.hotspot_of):
        raise ConfigError("--hotspot-of", ",".join(o.hotspot_of), f"classes of {allowed}")
    if "all" in o.hotspot_of and len(o.hotspot_of) > 1:
        raise ConfigError("--hotspot-of", ",".join(o.hotspot_of), "'all' stands alone")
    bad = [n for n in o.objectives if n not in OBJECTIVE_NAMES]
    if not o.objectives or bad or len(set(o.objectives)) != len(o.objectives):
        raise ConfigError("--objectives", ",".join(o.objectives),
                          f"distinct names of {', '.join(OBJECTIVE_NAMES)}")


def _hotspots(options: GearboxProblemOptions, summaries) -> tuple[float, str, dict]:
    """The ranked hotspot [C] and its node, and the hottest node of every class, over cycles."""
    by_class: dict[str, dict] = {}
    for s in summaries:
        for cls, h in s.hotspots.items():
            if cls not in by_class or h["C"] > by_class[cls]["C"]:
                by_class[cls] = h
    if options.hotspot_of == ("all",):
        best = max(summaries, key=lambda s: s.hotspot_C)
        return best.hotspot_C, best.hotspot_node, by_class
    ranked = [by_class[c] for c in options.hotspot_of if c in by_class]
    top = max(ranked, key=lambda h: h["C"])
    return top["C"], top["node"], by_class


def _immersion(ctx: _Context, gb, layout) -> tuple[float, float]:
    """(constraint value, the smallest immersion of the checked wheels [mm])."""
    if ctx.options.formulation == "legacy":
        st = gb.stages[layout.sump_stage]
        imm = max(layout.static_immersion.get(st.pinion.name, 0.0),
                  layout.static_immersion.get(st.wheel.name, 0.0))
        return 1.0 - imm / LEGACY_MIN_IMMERSION_M, imm * 1e3
    worst, imm_min = -np.inf, np.inf
    for i in ctx.dip_stages:
        st = gb.stages[i]
        imm = layout.static_immersion.get(st.wheel.name, 0.0)
        worst = max(worst, 1.0 - imm / lim.min_immersion_m(st))
        imm_min = min(imm_min, imm)
    return float(worst), float(imm_min) * 1e3


def _simulate(ctx: _Context, model) -> list:
    from thermal_core.load_case import CycleLoad
    from thermal_core.simulation import simulate

    o = ctx.options
    runs = [simulate(model, CycleLoad(o.cycle), start_temp_C=o.start_temp_C)]
    for name, repeat in o.extra_cycles:
        runs.append(simulate(model, CycleLoad(name, repeat=repeat), start_temp_C=o.start_temp_C))
    return runs


def _write_curve(options, design, res, node) -> None:
    from pathlib import Path

    from optimizer.records import design_hash

    d = Path(options.curves_dir)
    d.mkdir(parents=True, exist_ok=True)
    cols = ["time_s", node] + [c for c in ("H2,4", "H3,3") if c in res.temperatures]
    res.temperatures[list(dict.fromkeys(cols))].iloc[::10].to_csv(
        d / f"{design_hash(design)}.csv", index=False)


def _prechecks(ctx: _Context, design: dict):
    """The gearbox, its model, the constraints and extras known before the simulation.

    Raises :class:`InfeasibleDesign` (no simulation) for a collision and, in the screened
    formulation, for any violated cheap check or a too shallow immersion.
    """
    from optimizer.records import InfeasibleDesign
    from thermal_core.geometry import GeometryError
    from thermal_core.model import GearboxModel

    screened = ctx.options.formulation == "screened"
    gb, g, extra, collision, shapes = checked_design(ctx.screen, design)
    extra = {**extra, "simulated": False}
    if g["geometry"] > 0:
        raise InfeasibleDesign(collision, g, extra)
    if screened and any(v > 0 for v in g.values()):
        bad = ", ".join(f"{k} {v:+.3g}" for k, v in g.items() if v > 0)
        raise InfeasibleDesign(f"screened out before simulation: {bad}", g, extra)
    try:
        model = GearboxModel(gb, shapes=shapes)
    except GeometryError as exc:
        if not exc.findings:
            raise
        depth = max(f.depth for f in exc.findings)
        raise InfeasibleDesign(str(exc), {**g, "geometry": depth / OVERLAP_SCALE_M},
                               extra) from None
    g["immersion"], extra["immersion_mm"] = _immersion(ctx, gb, model.oil_layout)
    if screened and g["immersion"] > 0:
        raise InfeasibleDesign(f"screened out before simulation: immersion "
                               f"{extra['immersion_mm']:.3g} mm too shallow", g, extra)
    return gb, model, g, extra


def evaluate_gearbox_design(design: dict, *, ctx: _Context) -> dict:
    """Objectives, constraints and extras of one design (module level: picklable)."""
    o = ctx.options
    gb, model, g, extra = _prechecks(ctx, design)
    runs = _simulate(ctx, model)
    s = runs[0].summary
    hot_C, hot_node, by_class = _hotspots(o, [r.summary for r in runs])
    if o.curves_dir:
        _write_curve(o, design, runs[0], hot_node if hot_node in runs[0].temperatures
                     else s.hotspot_node)
    g["hotspot"] = hot_C / o.hotspot_limit_C - 1.0
    for cls in lim.LIMIT_CLASSES:
        T = by_class[cls]["C"] if cls in by_class else -273.15
        g[f"{cls}_limit"] = T / ctx.limits_C[cls] - 1.0
    values = {"hotspot_C": hot_C, "loss_energy_J": s.loss_energy_J,
              "mass_kg": extra["mass_kg"], "package_volume_dm3": extra["package_volume_dm3"],
              "neg_strength_margin": -extra["strength_margin"]}
    extra.update(simulated=True, cycle_efficiency=s.cycle_efficiency, hotspot_node=hot_node,
                 energy_residual_rel=s.energy_residual_rel,
                 range_notes=len({n for r in runs for n in r.summary.range_notes}),
                 **{f"hotspot_{c}_C": h["C"] for c, h in by_class.items()},
                 **{f"hotspot_{c}_node": h["node"] for c, h in by_class.items()})
    return {"objectives": {n: values[n] for n in o.objectives}, "constraints": g,
            "extra": extra}


def _space_and_context(options: GearboxProblemOptions, base) -> tuple[DesignSpace, _Context]:
    from thermal_core.model import GearboxModel

    model = GearboxModel(base)
    base_ext = envelope_extents(model.geometry.profiles)
    limits_C = lim.material_limits(base.config, dict(options.limits_C))
    dips = lim.dip_stages(base, model.oil_layout.static_immersion)
    if options.formulation == "legacy":
        space = design_space(base, angle_steps=options.angle_steps,
                             ratio_tolerance=options.ratio_tolerance)
        allowed = tuple(float(v) * (1.0 + LEGACY_ENVELOPE_MARGIN) for v in base_ext)
    else:
        v_min = lim.oil_floor_dm3(base, model.geometry, dips)
        space = design_space(base, angle_steps=options.angle_steps,
                             ratio_tolerance=options.ratio_tolerance, encoding="relative",
                             oil_low_dm3=v_min)
        allowed = options.envelope.extents_m(base_ext)
    ctx = _Context(ScreenContext(space, tuple(float(v) for v in allowed)), options, limits_C,
                   dips)
    return space, ctx


def _metadata(options: GearboxProblemOptions, space: DesignSpace, ctx: _Context) -> dict:
    legacy = options.formulation == "legacy"
    oil = next(v for v in space.variables if v.name == "oil_volume_dm3")
    return {
        "base": options.base, "cycle": options.cycle,
        "start_temp_C": options.start_temp_C,
        "extra_cycles": [f"{n}x{k}" for n, k in options.extra_cycles],
        "formulation": options.formulation,
        "hotspot_of": list(options.hotspot_of),
        "hotspot_limit_C": options.hotspot_limit_C,
        "limits_C": ctx.limits_C,
        "limit_sources": lim.LIMIT_SOURCES,
        "envelope": (f"base housing bounding box + {100 * LEGACY_ENVELOPE_MARGIN:g} %" if legacy
                     else options.envelope.describe()),
        "envelope_extents_mm": [round(v * 1e3, 3) for v in ctx.screen.allowed_extents_m],
        "oil_volume_bounds_dm3": [oil.low, oil.high],
        "oil_volume_low_rule": ("0.5 x base volume" if legacy else
                                f"every dip-lubricated wheel (stages {list(ctx.dip_stages)}) "
                                f"immersed {lim.IMMERSION_TOOTH_HEIGHTS:g} tooth height "
                                "(2.25 m_n) at rest"),
        "ratio_tolerance": options.ratio_tolerance,
        "angle_steps": options.angle_steps,
        "target_ratio": space.target_ratio,
        "hv_box": {n: OBJECTIVE_NAMES[n] for n in options.objectives},
        "report_axes": (["cycle_efficiency", "hotspot_C"]
                        if options.objectives[:2] == ("hotspot_C", "loss_energy_J")
                        else list(options.objectives[:2])),
    }


def gearbox_problem(options: GearboxProblemOptions | None = None) -> ProblemSpec:
    """The ProblemSpec of the gearbox optimisation on a base configuration."""
    from thermal_core.errors import InputError
    from thermal_core.gearbox import load_gearbox
    from thermal_core.load_case import CycleLoad

    options = options or GearboxProblemOptions()
    _check_options(options)
    for name, k in options.extra_cycles:
        try:
            CycleLoad(name, repeat=k)
        except Exception as exc:
            raise ConfigError("--extra-cycle", f"{name}x{k}", str(exc).splitlines()[0]) from None
    base = load_gearbox(options.base)
    if base.config.vehicle is None:
        raise InputError(f"--base = {options.base!r}: the configuration has no [vehicle] table; "
                         "the driving-cycle evaluation needs one")
    space, ctx = _space_and_context(options, base)
    screened = options.formulation == "screened"
    return ProblemSpec(
        variables=space.variables,
        objectives=tuple(options.objectives),
        constraints=CONSTRAINTS,
        evaluate=partial(evaluate_gearbox_design, ctx=ctx),
        base_design=space.base_design(),
        metadata=_metadata(options, space, ctx),
        screen=StagedScreen(partial(screen_gearbox_design, ctx=ctx.screen),
                            partial(screen_gearbox_first, ctx=ctx.screen)) if screened else None,
        tournament=screened,
    )
