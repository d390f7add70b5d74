"""Design variables of the gearbox optimisation and the one function that maps them to a gearbox.

Variables per stage ``s`` (named after the stage in the base configuration):

* ``<s>.pinion_teeth`` (integer): teeth of the stage's pinion;
* ``<s>.ratio`` (real, every stage but the last): the stage ratio; the wheel gets
  ``round(ratio * pinion_teeth)`` teeth. The last stage's ratio follows from the target
  total ratio of the base design, so the total ratio stays close to the target by
  construction; the rounding error is checked by a constraint (default +-1 %);
* ``<s>.module_mm`` (ordinal; a choice with ``encoding="absolute"``): the normal module,
  both gears of the stage, from the ISO 54 series between 1.25 and 4 mm
  (:data:`MODULES_MM`) plus the base design's module, in ascending order, so that the
  algorithm steps to the neighbouring module;
* ``<s>.angle_deg`` (real, periodic 0-360, or the 45 deg steps of the SPH table with
  ``angle_steps=True``): the stage angle of the first stage; with the default
  ``encoding="relative"`` every later stage has ``<s>.rel_angle_deg`` instead, its angle
  relative to the stage before (``angle_s = angle_(s-1) + rel``, periodic): whether two
  stages collide depends on the relative angle, not on the absolute ones.
  ``encoding="absolute"`` keeps an absolute ``<s>.angle_deg`` per stage (non-periodic);
* ``oil_volume_dm3`` (real): from ``oil_low_dm3`` (e.g. the physical minimum of
  :func:`optimizer.gearbox.limits.min_oil_volume_dm3`) or ``oil_span[0]`` x the base
  volume, to ``oil_span[1]`` x the base volume.

Rules of :func:`design_to_config` (everything not listed is kept from the base):

* the helix angle, pressure angle, face widths, hands, axial positions, shafts, bearings,
  seals, housing, lubricant and vehicle stay as in the base configuration;
* a stage whose pinion teeth, wheel teeth and module equal the base's is the base's stage:
  its gears keep the base's profile shifts and the stage its ``center_distance_mm``, and
  the shaft seats under its gears stay as they are. So the base design maps to the base
  configuration itself;
* a stage that differs in teeth or module gets zero profile shifts and the zero-shift
  centre distance ``m_n (z1 + z2) / (2 cos beta)`` (the base's ``profile_shift`` and
  ``center_distance_mm`` are dropped), and a shaft section under one of its gears that
  carries no bearing or seal shrinks to :data:`SEAT_TO_ROOT` x the gear's root diameter
  when the gear would not fit on it;
* a stage angle equal to the base's (to 1e-9 deg) keeps the base's entry, any other is
  set from the design;
* shaft positions follow from the centre distances and stage angles: explicit shaft
  positions of the base are kept only when every stage keeps the base's teeth, module and
  angle, otherwise they are dropped (the input shaft stays at the origin).

A design whose gears do not fit their shaft seats, whose teeth undercut, or whose elements
collide is rejected by the ordinary validation of the configuration and geometry: the
optimizer records it as a failed (infeasible) evaluation.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from optimizer.spec import Variable
from thermal_core import gear_geometry as gg
from thermal_core.config import GearboxConfig
from thermal_core.config_inherit import copy_tree
from thermal_core.config_loader import parse_config
from thermal_core.gearbox import Gearbox, build_gearbox

__all__ = ["MODULES_MM", "SPH_ANGLES_DEG", "ENCODINGS", "DesignSpace", "design_space",
           "design_to_config"]

#: Normal modules [mm]: ISO 54 series I and II between 1.25 and 4 mm.
MODULES_MM = (1.25, 1.375, 1.5, 1.75, 2.0, 2.25, 2.5, 2.75, 3.0, 3.5, 4.0)
#: Stage angles of the SPH table of the method paper (Table 5) [deg].
SPH_ANGLES_DEG = (0.0, 45.0, 90.0, 135.0, 180.0, 225.0, 270.0, 315.0)


@dataclass(frozen=True)
class DesignSpace:
    """The variables of one base gearbox and the data needed to map a design to it."""

    base: GearboxConfig
    variables: tuple[Variable, ...]
    target_ratio: float
    ratio_tolerance: float
    encoding: str = "absolute"

    def base_design(self) -> dict:
        """The base configuration expressed in the design variables."""
        cfg = self.base
        gears = {g.name: g for g in cfg.gears}
        d: dict = {}
        for i, st in enumerate(cfg.stages):
            p, w = gears[st.pinion], gears[st.wheel]
            d[f"{st.name}.pinion_teeth"] = p.teeth
            if i < len(cfg.stages) - 1:
                d[f"{st.name}.ratio"] = w.teeth / p.teeth
            d[f"{st.name}.module_mm"] = round(p.normal_module * 1e3, 6)
            if self.encoding == "relative" and i > 0:
                rel = (_angle_deg(cfg, i) - _angle_deg(cfg, i - 1)) % 360.0
                d[f"{st.name}.rel_angle_deg"] = round(rel, 9)
            else:
                d[f"{st.name}.angle_deg"] = _angle_deg(cfg, i)
        d["oil_volume_dm3"] = cfg.oil_volume * 1e3
        return d


def _angle_deg(cfg: GearboxConfig, i: int) -> float:
    a = cfg.stages[i].angle
    return 0.0 if a is None else round(a * 180.0 / 3.141592653589793, 9) % 360.0


ENCODINGS = ("relative", "absolute")


def _angle_variable(name: str, angle_steps: bool, periodic: bool) -> Variable:
    if angle_steps:
        return Variable(name, "choice", None, None, SPH_ANGLES_DEG)
    return Variable(name, "real", 0.0, 360.0, periodic=periodic)


def design_space(base: Gearbox, *, teeth_span=(-6, 8), ratio_span=(0.75, 1.25),
                 module_span=(0.7, 1.45), oil_span=(0.5, 2.0), angle_steps: bool = False,
                 ratio_tolerance: float = 0.01, encoding: str = "absolute",
                 oil_low_dm3: float | None = None) -> DesignSpace:
    """Variables around a base gearbox; the target total ratio is kept within the tolerance.

    Ranges relative to the base design (defaults): pinion teeth ``z0 - 6 .. z0 + 8`` (at
    least 12), stage ratios ``0.75 .. 1.25`` times the base ratio, modules of the ISO 54
    series between ``0.7`` and ``1.45`` times the base module (and the base module), oil
    volume ``0.5 .. 2`` times the base volume (or ``oil_low_dm3 .. 2`` times), stage
    angles over the full circle. ``encoding``: see the module docstring.
    """
    from thermal_core.errors import ConfigError

    if encoding not in ENCODINGS:
        raise ConfigError("encoding", encoding, f"one of {', '.join(ENCODINGS)}")
    relative = encoding == "relative"
    cfg = base.config
    vs: list[Variable] = []
    for i, st in enumerate(cfg.stages):
        p, w = cfg.element(st.pinion), cfg.element(st.wheel)
        z0 = p.teeth
        z_min = math.ceil(gg.min_teeth_no_undercut(p.normal_pressure_angle, p.helix_angle) - 1e-9)
        vs.append(Variable(f"{st.name}.pinion_teeth", "integer",
                           max(12, z_min, z0 + teeth_span[0]), z0 + teeth_span[1]))
        if i < len(cfg.stages) - 1:
            u0 = w.teeth / p.teeth
            vs.append(Variable(f"{st.name}.ratio", "real", ratio_span[0] * u0,
                               ratio_span[1] * u0))
        m0 = round(p.normal_module * 1e3, 6)
        options = tuple(sorted({m for m in MODULES_MM
                                if module_span[0] * m0 <= m <= module_span[1] * m0} | {m0}))
        vs.append(Variable(f"{st.name}.module_mm", "ordinal" if relative else "choice", None,
                           None, options))
        angle = f"{st.name}.rel_angle_deg" if relative and i > 0 else f"{st.name}.angle_deg"
        vs.append(_angle_variable(angle, angle_steps, relative))
    V0 = cfg.oil_volume * 1e3
    low = oil_span[0] * V0 if oil_low_dm3 is None else float(oil_low_dm3)
    vs.append(Variable("oil_volume_dm3", "real", low, oil_span[1] * V0))
    return DesignSpace(cfg, tuple(vs), base.total_ratio, ratio_tolerance, encoding)


#: A gear seat whose diameter exceeds this share of the gear's root diameter is reduced to
#: it (the gear becomes a pinion shaft section). Assumption of the design rules.
SEAT_TO_ROOT = 0.85


def _fit_gear_seats(raw: dict, gear_names: set[str]) -> None:
    """Shrink a shaft section under a gear to ``SEAT_TO_ROOT`` x its root diameter if needed.

    Only the gears named in ``gear_names`` (those of stages changed from the base) and only
    sections that carry no bearing or seal are considered (those seats are fixed by the
    bearing and seal sizes); the shaft's strength is not re-checked (Assumption).
    """
    fixed = {(e["shaft"], float(e["y_mm"])) for e in raw.get("bearings", []) + raw.get(
        "seals", [])}
    for shaft in raw["shafts"]:
        y = float(shaft.get("y_mm", 0.0))
        for sec in shaft["sections"]:
            y0, y1 = y, y + float(sec["length_mm"])
            y = y1
            holds_fixed = any(n == shaft["name"] and y0 - 1e-9 <= yy < y1 for n, yy in fixed)
            if holds_fixed:
                continue
            for g in raw["gears"]:
                gy0 = float(g["y_mm"])
                gy1 = gy0 + float(g["face_width_mm"])
                if g["name"] not in gear_names:
                    continue
                if g["shaft"] != shaft["name"] or gy1 <= y0 or gy0 >= y1:
                    continue
                beta = math.radians(float(g.get("helix_angle_deg", 0.0)))
                m = float(g["normal_module_mm"])
                df = g["teeth"] * m / math.cos(beta) - 2.5 * m
                sec["diameter_mm"] = min(float(sec["diameter_mm"]), round(SEAT_TO_ROOT * df, 3))


def _stage_teeth(space: DesignSpace, design: dict, i: int, name: str, ratio_so_far: float):
    """Pinion and wheel teeth of stage ``i``; the last stage's ratio follows the target."""
    z1 = int(design[f"{name}.pinion_teeth"])
    if i < len(space.base.stages) - 1:
        u = float(design[f"{name}.ratio"])
    else:
        u = space.target_ratio / ratio_so_far
    return z1, max(int(round(u * z1)), 1)


def _is_base_stage(space: DesignSpace, i: int, z1: int, z2: int, m_mm: float) -> bool:
    """True when stage ``i`` has the base's pinion teeth, wheel teeth and module."""
    st = space.base.stages[i]
    p, w = space.base.element(st.pinion), space.base.element(st.wheel)
    m0 = round(p.normal_module * 1e3, 6)
    return z1 == p.teeth and z2 == w.teeth and abs(m_mm - m0) <= 1e-9


def _is_base_angle(space: DesignSpace, i: int, angle_deg: float) -> bool:
    """True when ``angle_deg`` is the base's angle of stage ``i`` (to 1e-9 deg)."""
    d = abs(angle_deg % 360.0 - _angle_deg(space.base, i)) % 360.0
    return min(d, 360.0 - d) <= 1e-9


def design_to_config(space: DesignSpace, design: dict) -> Gearbox:
    """Map a design dict to a complete, validated gearbox (raises ConfigError if invalid).

    The rules are those of the module docstring: stages with the base's teeth and module
    keep the base's profile shifts, centre distance and seats, so
    ``design_to_config(space, space.base_design())`` is the base configuration (but for
    its name); a changed stage gets zero profile shifts and the zero-shift centre distance.
    """
    raw = copy_tree(space.base.raw)
    gears = {g["name"]: g for g in raw["gears"]}
    changed_gears: set[str] = set()
    layout_kept = True
    ratio_so_far = 1.0
    prev_angle = 0.0
    for i, st in enumerate(raw["stages"]):
        name = st.get("name", f"stage{i + 1}")
        z1, z2 = _stage_teeth(space, design, i, name, ratio_so_far)
        ratio_so_far *= z2 / z1
        m = float(design[f"{name}.module_mm"])
        if not _is_base_stage(space, i, z1, z2, m):
            layout_kept = False
            for gname, z in ((st["pinion"], z1), (st["wheel"], z2)):
                g = gears[gname]
                g["teeth"] = z
                g["normal_module_mm"] = m
                g.pop("profile_shift", None)
                changed_gears.add(gname)
            st.pop("center_distance_mm", None)
        if f"{name}.rel_angle_deg" in design:
            angle = (prev_angle + float(design[f"{name}.rel_angle_deg"])) % 360.0
        else:
            angle = float(design[f"{name}.angle_deg"]) % 360.0
        prev_angle = angle
        if not _is_base_angle(space, i, angle):
            layout_kept = False
            st["angle_deg"] = angle
    _fit_gear_seats(raw, changed_gears)
    if not layout_kept:
        for s in raw["shafts"]:
            s.pop("x_mm", None)
            s.pop("z_mm", None)
    raw["oil_volume_dm3"] = float(design["oil_volume_dm3"])
    raw["name"] = f"{space.base.name}-design"
    return build_gearbox(parse_config(raw, name=raw["name"]))
