"""The gearbox in the method paper's notation (section 3.1, Figs. 2-3).

:func:`build_gearbox` turns a validated :class:`~thermal_core.config.GearboxConfig`
into a :class:`Gearbox`: shaft positions, the group / shaft-system / component
structure, the geometry of every gear stage and the kinematics.

Conventions
-----------
* Global coordinates: ``y`` along the shafts, ``x`` horizontal, ``z`` vertical
  (up). An element's origin is the centre of its x-z footprint and the lowest y it
  covers.
* Groups ``i`` are the parallel shaft-systems: shafts whose axes coincide in the
  x-z plane form one group. Groups are numbered 1, 2, ... in the order in which
  their first shaft appears in the configuration (list the input shaft first and
  follow the power flow, so that the paper's VW ID.3 indices hold: group 2 is the
  centre shaft, group 3 the output shaft).
* Within a group the shaft-systems ``j`` are ordered by ascending y of their
  origin; within a shaft-system the components ``k`` start with the shaft itself
  (``k = 1``), followed by its gears, bearings and seals by ascending y.
* **Stage angle**: the angle of the line from the wheel axis to the pinion axis,
  measured in the x-z plane from +x towards +z. 0 deg: side by side at equal
  height, pinion at +x; 90 deg: pinion above the wheel; 270 deg: pinion below the
  wheel. The oil-distribution tables are read in this convention.
* Shaft positions are given (``x_mm``, ``z_mm``) or derived: the input shaft sits
  at the origin when not given, every other shaft is placed from the centre
  distance and the stage angle of a stage that joins it to a placed shaft.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from thermal_core import gear_geometry as gg
from thermal_core.config import BearingConfig, GearboxConfig, GearConfig, SealConfig, ShaftConfig
from thermal_core.errors import ConfigError

__all__ = [
    "Gearbox",
    "Group",
    "ShaftSystem",
    "Stage",
    "build_gearbox",
    "load_gearbox",
    "POSITION_TOL_M",
    "CENTER_DISTANCE_TOL_M",
]

#: Shafts closer than this in the x-z plane are coaxial [m].
POSITION_TOL_M = 1e-4
#: Allowed mismatch between a configured centre distance and the gear geometry [m].
CENTER_DISTANCE_TOL_M = 0.05e-3
#: Allowed mismatch between bearing / seal bore and the shaft seat [m].
SEAT_TOL_M = 0.01e-3
#: Range of the sum of profile shifts accepted when it is derived from a centre distance.
SHIFT_SUM_RANGE = (-1.0, 2.0)


@dataclass(frozen=True)
class ShaftSystem:
    """One shaft and the components on it; ``components[0]`` is the shaft (k = 1)."""

    group: int
    index: int
    shaft: ShaftConfig
    components: tuple

    @property
    def label(self) -> str:
        return f"{self.group}.{self.index}"


@dataclass(frozen=True)
class Group:
    """A group: one or more coaxial shaft-systems at ``(x, z)`` [m]."""

    index: int
    x: float
    z: float
    shaft_systems: tuple[ShaftSystem, ...]

    @property
    def y_min(self) -> float:
        return min(_y0(c) for s in self.shaft_systems for c in s.components)

    @property
    def y_max(self) -> float:
        return max(_y1(c) for s in self.shaft_systems for c in s.components)


@dataclass(frozen=True)
class Stage:
    """A meshing gear pair with its geometry and placement."""

    index: int
    name: str
    pinion: GearConfig
    wheel: GearConfig
    angle: float
    geometry: gg.GearPairGeometry

    @property
    def ratio(self) -> float:
        """Stage ratio u = z_wheel / z_pinion."""
        return self.wheel.teeth / self.pinion.teeth


def _y0(e) -> float:
    return e.y


def _y1(e) -> float:
    return e.y_end


def _kind(e) -> str:
    if isinstance(e, ShaftConfig):
        return "shaft"
    if isinstance(e, GearConfig):
        return "gear"
    if isinstance(e, BearingConfig):
        return "bearing"
    if isinstance(e, SealConfig):
        return "seal"
    raise TypeError(type(e))


class Gearbox:
    """A validated gearbox with positions, structure, stage geometry and kinematics.

    Build it with :func:`build_gearbox` or :func:`load_gearbox`; it is treated as
    immutable afterwards.
    """

    def __init__(self, config: GearboxConfig, positions: dict[str, tuple[float, float]],
                 stages: tuple[Stage, ...], groups: tuple[Group, ...],
                 speed_factor: dict[str, float]):
        self.config = config
        self.positions = positions
        self.stages = stages
        self.groups = groups
        self._speed_factor = speed_factor

    # ------------------------------------------------------------------ access
    @property
    def name(self) -> str:
        return self.config.name

    def element(self, name: str):
        return self.config.element(name)

    @staticmethod
    def kind(element) -> str:
        """``"shaft"``, ``"gear"``, ``"bearing"`` or ``"seal"``."""
        return _kind(element)

    @cached_property
    def index(self) -> dict[str, tuple[int, int, int]]:
        """Paper index ``(i, j, k)`` of every element, all 1-based (k = 1 is the shaft)."""
        out = {}
        for g in self.groups:
            for s in g.shaft_systems:
                for k, c in enumerate(s.components, start=1):
                    out[c.name] = (g.index, s.index, k)
        return out

    def group_of(self, name: str) -> Group:
        return self.groups[self.index[name][0] - 1]

    def axis(self, name: str) -> tuple[float, float]:
        """``(x, z)`` [m] of the axis of the shaft carrying element ``name``."""
        e = self.element(name)
        return self.positions[e.name if isinstance(e, ShaftConfig) else e.shaft]

    # ------------------------------------------------------------------ kinematics
    def speed_factor(self, shaft: str) -> float:
        """Signed speed of ``shaft`` per unit input speed (negative: opposite sense)."""
        return self._speed_factor[shaft]

    @property
    def total_ratio(self) -> float:
        """|n_input / n_output|."""
        return abs(1.0 / self._speed_factor[self.config.output_shaft])

    def shaft_speeds(self, input_speed_rad_s) -> dict[str, np.ndarray]:
        """Signed speed of every shaft [rad/s] for input speed(s) [rad/s]."""
        w = np.asarray(input_speed_rad_s, dtype=float)
        return {s.name: w * self._speed_factor[s.name] for s in self.config.shafts}

    def shaft_torques(self, input_torque_Nm) -> dict[str, np.ndarray]:
        """Lossless torque carried by every shaft [N m] (input torque times the speed ratio)."""
        t = np.asarray(input_torque_Nm, dtype=float)
        return {s.name: t / abs(self._speed_factor[s.name]) for s in self.config.shafts}

    # ------------------------------------------------------------------ description
    def summary_line(self) -> str:
        n = len(self.config.shafts)
        return (f"{self.name}: valid; {len(self.groups)} groups, {n} shafts, "
                f"{len(self.stages)} stages, total ratio {self.total_ratio:.4f}, "
                f"{len(self.config.gears)} gears, {len(self.config.bearings)} bearings, "
                f"{len(self.config.seals)} seals, oil {self.config.oil_volume * 1e3:g} dm3")

    def to_dict(self) -> dict:
        """A JSON-able description (mm, deg) used by ``gearheat show --json``."""
        groups = []
        for g in self.groups:
            systems = []
            for s in g.shaft_systems:
                comps = []
                for k, c in enumerate(s.components, start=1):
                    comps.append({"k": k, "name": c.name, "kind": _kind(c),
                                  "y_mm": round(c.y * 1e3, 6), "y_end_mm": round(c.y_end * 1e3, 6)})
                systems.append({"j": s.index, "shaft": s.shaft.name, "components": comps})
            groups.append({"i": g.index, "x_mm": round(g.x * 1e3, 6), "z_mm": round(g.z * 1e3, 6),
                           "shaft_systems": systems})
        stages = []
        for st in self.stages:
            d = {"name": st.name, "pinion": st.pinion.name, "wheel": st.wheel.name,
                 "ratio": st.ratio, "angle_deg": math.degrees(st.angle),
                 "center_distance_mm": st.geometry.a_w * 1e3}
            d.update(st.geometry.to_dict_mm())
            stages.append(d)
        shafts = [{"name": s.name, "x_mm": self.positions[s.name][0] * 1e3,
                   "z_mm": self.positions[s.name][1] * 1e3,
                   "speed_factor": self._speed_factor[s.name]} for s in self.config.shafts]
        return {"name": self.name, "groups": groups, "shafts": shafts, "stages": stages,
                "total_ratio": self.total_ratio, "oil_volume_dm3": self.config.oil_volume * 1e3}


# ---------------------------------------------------------------------- building


def _path(cfg: GearboxConfig, e) -> str:
    coll = {"shaft": cfg.shafts, "gear": cfg.gears, "bearing": cfg.bearings, "seal": cfg.seals}
    kind = _kind(e)
    return f"{kind}s[{coll[kind].index(e)}]"


def _check_names_and_seats(cfg: GearboxConfig) -> dict[str, list]:
    """Unique names, known shafts, elements on their seats, no overlaps; the elements per
    shaft (by y). An error's key path (:func:`_path`) is only looked up when it is raised."""
    seen: dict[str, object] = {}  # name -> the first element of that name
    for e in (*cfg.shafts, *cfg.gears, *cfg.bearings, *cfg.seals):
        if e.name in seen:
            raise ConfigError(f"{_path(cfg, e)}.name", e.name,
                              f"already used by {_path(cfg, seen[e.name])}")
        seen[e.name] = e
    shafts = {s.name: s for s in cfg.shafts}
    on_shaft: dict[str, list] = {s.name: [] for s in cfg.shafts}
    for e in (*cfg.gears, *cfg.bearings, *cfg.seals):
        if e.shaft not in shafts:
            raise ConfigError(f"{_path(cfg, e)}.shaft", e.shaft,
                              "unknown shaft (known: " + ", ".join(shafts) + ")")
        s = shafts[e.shaft]
        seat = s.diameter_at(e.y, e.y_end)
        if seat is None:
            raise ConfigError(f"{_path(cfg, e)}.y_mm", round(e.y * 1e3, 6),
                              f"element spans y = {e.y*1e3:g}..{e.y_end*1e3:g} mm, off shaft "
                              f"'{s.name}' (y = {s.y*1e3:g}..{s.y_end*1e3:g} mm)")
        if isinstance(e, BearingConfig) and abs(e.d - seat) > SEAT_TOL_M:
            raise ConfigError(f"{_path(cfg, e)}.d_mm", e.d * 1e3,
                              f"bearing bore must equal the shaft seat diameter {seat*1e3:g} mm")
        if isinstance(e, SealConfig) and abs(e.diameter - seat) > SEAT_TOL_M:
            raise ConfigError(f"{_path(cfg, e)}.diameter_mm", e.diameter * 1e3,
                              f"seal diameter must equal the shaft seat diameter {seat*1e3:g} mm")
        on_shaft[e.shaft].append(e)
    for name, elems in on_shaft.items():
        elems.sort(key=lambda e: e.y)
        for a, b in zip(elems, elems[1:], strict=False):
            if b.y < a.y_end - 1e-9:
                raise ConfigError(f"{_path(cfg, b)}.y_mm", round(b.y * 1e3, 6),
                                  f"overlaps '{a.name}' (y = {a.y*1e3:g}..{a.y_end*1e3:g} mm) "
                                  f"on shaft '{name}'")
    if cfg.input_shaft not in shafts:
        raise ConfigError("input_shaft", cfg.input_shaft, "unknown shaft")
    if cfg.output_shaft not in shafts:
        raise ConfigError("output_shaft", cfg.output_shaft, "unknown shaft")
    if cfg.output_shaft == cfg.input_shaft:
        raise ConfigError("output_shaft", cfg.output_shaft, "must differ from input_shaft")
    return on_shaft


def _stage_geometry(cfg: GearboxConfig, i: int, st) -> tuple[GearConfig, GearConfig,
                                                             gg.GearPairGeometry]:
    gears = {g.name: g for g in cfg.gears}
    key = f"stages[{i}]"
    for role in ("pinion", "wheel"):
        n = getattr(st, role)
        if n not in gears:
            raise ConfigError(f"{key}.{role}", n, "unknown gear (known: " + ", ".join(gears) + ")")
    p, w = gears[st.pinion], gears[st.wheel]
    if p.name == w.name:
        raise ConfigError(f"{key}.wheel", w.name, "pinion and wheel must be different gears")
    if p.shaft == w.shaft:
        raise ConfigError(f"{key}.wheel", w.name, f"is on the same shaft '{p.shaft}' as the pinion")
    wp = f"gears[{cfg.gears.index(w)}]"
    if abs(p.normal_module - w.normal_module) > 1e-9:
        raise ConfigError(f"{wp}.normal_module_mm", w.normal_module * 1e3,
                          f"must equal the mating pinion's {p.normal_module*1e3:g} mm ({key})")
    if abs(p.helix_angle - w.helix_angle) > 1e-9:
        raise ConfigError(f"{wp}.helix_angle_deg", math.degrees(w.helix_angle),
                          f"must equal the mating pinion's "
                          f"{math.degrees(p.helix_angle):g} deg ({key})")
    if abs(p.normal_pressure_angle - w.normal_pressure_angle) > 1e-9:
        raise ConfigError(f"{wp}.normal_pressure_angle_deg", math.degrees(w.normal_pressure_angle),
                          f"must equal the mating pinion's "
                          f"{math.degrees(p.normal_pressure_angle):g} deg ({key})")
    if p.helix_angle > 0 and p.hand == w.hand:
        raise ConfigError(f"{wp}.hand", w.hand,
                          f"external helical mesh needs opposite hands (pinion is {p.hand}, {key})")
    for g in (p, w):
        gp = f"gears[{cfg.gears.index(g)}]"
        x = g.profile_shift or 0.0
        zmin = gg.min_teeth_no_undercut(g.normal_pressure_angle, g.helix_angle, x, 1.0)
        if g.teeth < max(7, math.ceil(zmin - 1e-9)):
            raise ConfigError(f"{gp}.teeth", g.teeth,
                              f"must be >= {max(7, math.ceil(zmin - 1e-9))} "
                              f"(undercut limit for profile shift {x:g})")
    a_given = st.center_distance
    x1, x2 = p.profile_shift, w.profile_shift
    common = dict(z1=p.teeth, z2=w.teeth, m_n=p.normal_module, alpha_n=p.normal_pressure_angle,
                  beta=p.helix_angle, b1=p.face_width, b2=w.face_width)
    if a_given is not None and x1 is None and x2 is None:
        xs = gg.sum_of_profile_shifts(p.teeth, w.teeth, p.normal_module, p.normal_pressure_angle,
                                      p.helix_angle, a_given)
        if not SHIFT_SUM_RANGE[0] <= xs <= SHIFT_SUM_RANGE[1]:
            a0 = gg.center_distance(p.teeth, w.teeth, p.normal_module, p.normal_pressure_angle,
                                    p.helix_angle, 0.0, 0.0)
            raise ConfigError(f"{key}.center_distance_mm", a_given * 1e3,
                              f"inconsistent with the gears: needs a sum of profile shifts "
                              f"{xs:.3f} "
                              f"outside {SHIFT_SUM_RANGE} (zero-shift centre distance "
                              f"{a0*1e3:.3f} mm)")
        geo = gg.pair_geometry(**common, a_w=a_given)
    else:
        geo = gg.pair_geometry(**common, x1=x1 or 0.0, x2=x2 or 0.0)
        if a_given is not None and abs(geo.a_w - a_given) > CENTER_DISTANCE_TOL_M:
            raise ConfigError(f"{key}.center_distance_mm", a_given * 1e3,
                              f"inconsistent with the gear geometry: {geo.a_w*1e3:.4f} mm from the "
                              f"profile shifts (tolerance {CENTER_DISTANCE_TOL_M*1e3:g} mm)")
    return p, w, geo


def _place_shafts(cfg: GearboxConfig, stages: list) -> tuple[dict, list[float]]:
    pos: dict[str, tuple[float, float]] = {
        s.name: (s.x, s.z) for s in cfg.shafts if s.x is not None
    }
    if cfg.input_shaft not in pos:
        pos[cfg.input_shaft] = (0.0, 0.0)
    angles: list[float | None] = [st.angle for st in cfg.stages]
    pending = list(range(len(stages)))
    while pending:
        progress = False
        for i in list(pending):
            p, w, geo = stages[i]
            a = geo.a_w
            ang = angles[i]
            if p.shaft in pos and w.shaft in pos:
                (xp, zp), (xw, zw) = pos[p.shaft], pos[w.shaft]
                dist = math.hypot(xp - xw, zp - zw)
                if abs(dist - a) > 0.5e-3:
                    raise ConfigError(f"stages[{i}].center_distance_mm", round(a * 1e3, 4),
                                      f"shafts '{p.shaft}' and '{w.shaft}' are {dist*1e3:.3f} mm "
                                      "apart at their given positions")
                derived = math.atan2(zp - zw, xp - xw) % (2 * math.pi)
                if ang is not None:
                    diff = abs((derived - ang + math.pi) % (2 * math.pi) - math.pi)
                    if diff > math.radians(0.5):
                        raise ConfigError(f"stages[{i}].angle_deg", round(math.degrees(ang), 4),
                                          f"the given shaft positions imply "
                                          f"{math.degrees(derived):.2f} deg")
                angles[i] = derived
            elif w.shaft in pos:
                ang = 0.0 if ang is None else ang
                xw, zw = pos[w.shaft]
                pos[p.shaft] = (xw + a * math.cos(ang), zw + a * math.sin(ang))
                angles[i] = ang
            elif p.shaft in pos:
                ang = 0.0 if ang is None else ang
                xp, zp = pos[p.shaft]
                pos[w.shaft] = (xp - a * math.cos(ang), zp - a * math.sin(ang))
                angles[i] = ang
            else:
                continue
            pending.remove(i)
            progress = True
        if not progress:
            i = pending[0]
            raise ConfigError(f"stages[{i}]", cfg.stages[i].name,
                              "joins two shafts whose positions cannot be derived "
                              "(give x_mm/z_mm or connect them to the input shaft)")
    for k, s in enumerate(cfg.shafts):
        if s.name not in pos:
            raise ConfigError(f"shafts[{k}].x_mm", "<missing>",
                              "position not given and no stage connects this shaft")
    return pos, angles


def _speed_factors(cfg: GearboxConfig, stages: list) -> dict[str, float]:
    f = {cfg.input_shaft: 1.0}
    changed = True
    while changed:
        changed = False
        for p, w, _ in stages:
            if p.shaft in f and w.shaft not in f:
                f[w.shaft] = -f[p.shaft] * p.teeth / w.teeth
                changed = True
            elif w.shaft in f and p.shaft not in f:
                f[p.shaft] = -f[w.shaft] * w.teeth / p.teeth
                changed = True
            elif p.shaft in f and w.shaft in f:
                expect = -f[p.shaft] * p.teeth / w.teeth
                if abs(expect - f[w.shaft]) > 1e-9 * abs(expect):
                    raise ConfigError("stages", f"{p.name}/{w.name}",
                                      "closes a kinematic loop with an inconsistent ratio")
    for k, s in enumerate(cfg.shafts):
        if s.name not in f:
            raise ConfigError(f"shafts[{k}].name", s.name, "is not driven: no stage connects it")
    return f


def _groups(cfg: GearboxConfig, pos: dict, on_shaft: dict) -> tuple[Group, ...]:
    axes: list[tuple[float, float, list[ShaftConfig]]] = []
    for s in cfg.shafts:
        x, z = pos[s.name]
        for ax in axes:
            if math.hypot(ax[0] - x, ax[1] - z) < POSITION_TOL_M:
                ax[2].append(s)
                break
        else:
            axes.append((x, z, [s]))
    groups = []
    for gi, (x, z, shafts) in enumerate(axes, start=1):
        shafts = sorted(shafts, key=lambda s: s.y)
        for a, b in zip(shafts, shafts[1:], strict=False):
            if b.y < a.y_end - 1e-9:
                k = cfg.shafts.index(b)
                raise ConfigError(f"shafts[{k}].y_mm", round(b.y * 1e3, 6),
                                  f"coaxial shaft overlaps shaft '{a.name}' "
                                  f"(y = {a.y*1e3:g}..{a.y_end*1e3:g} mm)")
        systems = tuple(
            ShaftSystem(gi, j, s, (s, *on_shaft[s.name])) for j, s in enumerate(shafts, start=1)
        )
        groups.append(Group(gi, x, z, systems))
    return tuple(groups)


def build_gearbox(cfg: GearboxConfig) -> Gearbox:
    """Validate the cross-element rules and derive positions, structure and kinematics."""
    on_shaft = _check_names_and_seats(cfg)
    stage_names: dict[str, int] = {}
    for i, st in enumerate(cfg.stages):
        if st.name in stage_names:
            raise ConfigError(f"stages[{i}].name", st.name,
                              f"already used by stages[{stage_names[st.name]}] (stage names "
                              "must be unique)")
        stage_names[st.name] = i
    raw = [_stage_geometry(cfg, i, st) for i, st in enumerate(cfg.stages)]
    for i, (p, w, geo) in enumerate(raw):
        for g, df in ((p, geo.df1), (w, geo.df2)):
            seat = cfg.element(g.shaft).diameter_at(g.y, g.y_end)
            if df <= seat:
                raise ConfigError(f"gears[{cfg.gears.index(g)}].teeth", g.teeth,
                                  f"root diameter {df*1e3:.2f} mm is not above the shaft seat "
                                  f"{seat*1e3:g} mm (stages[{i}])")
    pos, angles = _place_shafts(cfg, raw)
    factors = _speed_factors(cfg, raw)
    stages = tuple(
        Stage(i, cfg.stages[i].name, p, w, angles[i], geo) for i, (p, w, geo) in enumerate(raw)
    )
    groups = _groups(cfg, pos, on_shaft)
    return Gearbox(cfg, pos, stages, groups, factors)


def load_gearbox(name_or_path) -> Gearbox:
    """Load a configuration by path or shipped name and build the gearbox."""
    from thermal_core.config_loader import load_config

    return build_gearbox(load_config(name_or_path))
