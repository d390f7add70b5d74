"""Boundary nodes outside the gearbox: what holds the input shaft end and the mounting flange.

A gearbox on a test bench (or in a car) is not alone: its input shaft end sits in the
coupling of a drive machine (or in the e-motor's rotor), its mounting flange is bolted to
an adapter plate (or to the motor housing). ``[boundaries]`` of the configuration
(:class:`~thermal_core.config.BoundariesConfig`) adds these as nodes and contacts of the
network; without it the network is the gearbox alone (today's numbers, exactly).

Nodes (kind / role, see :mod:`thermal_core.network.types`):

* ``drive_coupling`` / ``drive_coupling``: the coupling between the input shaft end and
  the drive machine, a steel cylinder of the configured length and diameter with its heat
  capacity, turning with the input shaft;
* ``drive_machine`` / ``drive_machine``: the drive machine, at a prescribed temperature;
* ``fixed_temperature`` or ``external_node`` / ``external``: a prescribed-temperature node
  joined to the shaft end by a configured conductance (``node``: named like the node of
  another network that will replace it, e.g. an e-motor network's rotor);
* ``adapter_plate`` / ``mounting``: the bench adapter plate, a node with capacity, free
  convection and radiation to ambient;
* ``motor_housing`` / ``mounting``: the motor housing, at a prescribed temperature.

Contacts (the geometry's contact-table columns plus ``h_contact``, ``emissivity``,
``conductance`` and ``shaft``; typed 25-30 by their roles):

* shaft end - coupling (25) over the protruding stub's surface (the coupling hub encloses
  it), or shaft end - external node (28); either replaces the stub's fin to ambient (2);
* coupling - drive machine (26) and coupling - ambient (27): the coupling as a fin
  between its node and the drive machine (pi network of Bergman et al. Table 3.4 case C);
  the contact at the drive machine's end is taken as part of the machine (Assumption);
* housing segment - mounting (29) over the end wall of the flange segments: on the input
  side along y (the end where the input shaft leaves the housing through its seal), the
  end segment of every group, unless the configuration names the segments. The end wall's
  area is the segment solid's face normal to y in the end plane; the contact covers
  ``contact_fraction`` of it, and the segment's vertical face to ambient (7) loses the
  covered area. The stepped end walls of the simplified housing are taken as one flange
  face (Assumption: the adapter or the bell housing follows them);
* mounting - ambient (30): the plate's exposed area as a vertical plate of its height.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import pandas as pd

from thermal_core.errors import ConfigError
from thermal_core.properties.solids import get_material

__all__ = ["BoundarySet", "boundary_set", "input_side", "flange_segments", "end_wall_area",
           "BOUNDARY_KINDS"]

_ZERO_C = 273.15
#: Node kinds of the boundary nodes (none of them counts for the hotspot).
BOUNDARY_KINDS = ("drive_coupling", "drive_machine", "fixed_temperature", "external_node",
                  "adapter_plate", "motor_housing")
#: Distance of a drawn boundary node beyond the housing or the shaft end [m] (layout only).
_DRAW_OFFSET_M = 0.02


@dataclass(frozen=True)
class BoundarySet:
    """The boundary nodes and contacts of a gearbox (empty without ``[boundaries]``)."""

    nodes: list = field(default_factory=list)         # rows of the nodes table
    contacts: list = field(default_factory=list)      # rows of the contact table
    drop: tuple = ()                                  # contact rows replaced (index labels)
    covered: dict = field(default_factory=dict)       # segment -> covered outer area [m2]
    fixed_K: dict = field(default_factory=dict)       # node -> prescribed temperature [K]
    flows: list = field(default_factory=list)         # (from, to, capacity rate [W/K])

    def nodes_table(self, nodes_all: pd.DataFrame) -> pd.DataFrame:
        """The nodes table with the boundary nodes before the ambient (node ids renumbered)."""
        if not self.nodes:
            return nodes_all
        extra = pd.DataFrame(self.nodes, columns=[c for c in nodes_all.columns
                                                  if c != "node_id"])
        df = pd.concat([nodes_all.iloc[:-1], extra, nodes_all.iloc[-1:]], ignore_index=True)
        df["node_id"] = np.arange(1, len(df) + 1)  # the first column, renumbered
        return df

    def contact_table(self, contacts: pd.DataFrame) -> pd.DataFrame:
        """The contact table without the replaced rows, the covered areas taken off the
        vertical faces to ambient, and the boundary contacts appended."""
        if not (self.contacts or self.drop or self.covered):
            return contacts
        ct = contacts[~contacts.index.isin(list(self.drop))].copy()
        if self.covered:
            face = ((ct["role_b"].to_numpy(dtype=object) == "ambient")
                    & (ct["orientation"].to_numpy(dtype=object) == "vertical"))
            node_a = ct["node_a"].to_numpy(dtype=object)
            area_m2 = ct["area_m2"].to_numpy(dtype=float, copy=True)
            for seg, area in self.covered.items():
                sel = face & (node_a == seg)
                area_m2[sel] = np.maximum(area_m2[sel] - area, 0.0)
            ct["area_m2"] = area_m2
        return pd.concat([ct, pd.DataFrame(self.contacts)], ignore_index=True)

    def fixed_C(self, names) -> np.ndarray:
        """Prescribed temperature of every node [C], NaN for a free node."""
        return np.array([self.fixed_K.get(n, np.nan) - _ZERO_C for n in names])


def input_side(cfg, choice: str = "auto") -> str:
    """``y_min`` or ``y_max``: the input shaft's end that leaves the housing.

    ``auto``: the end nearer to a seal on the input shaft (the seal closes the housing
    where the shaft leaves it), ``y_min`` without a seal there.
    """
    if choice != "auto":
        return choice
    sh = cfg.element(cfg.input_shaft)
    seals = [s for s in cfg.seals if s.shaft == sh.name]
    if not seals:
        return "y_min"
    y_seal = min(0.5 * (s.y + s.y_end) for s in seals)
    return "y_min" if y_seal <= 0.5 * (sh.y + sh.y_end) else "y_max"


def _row(name, kind, role, mass=0.0, material=None, xyz=(np.nan, np.nan, np.nan)) -> dict:
    k = c = np.nan
    if material is not None:
        m = get_material(material)
        k, c = m.k_W_per_mK, m.c_J_per_kgK
    return dict(name=name, kind=kind, role=role, group=0, element="", mass_kg=mass,
                c_J_per_kgK=c, k_W_per_mK=k, x_m=xyz[0], y_m=xyz[1], z_m=xyz[2])


def _contact(a: str, role_a: str, b: str, role_b: str, area: float, **kw) -> dict:
    row = dict(body_a=a, part_a="", kind_a=role_a, role_a=role_a, node_a=a, body_b=b,
               part_b="", kind_b=role_b, role_b=role_b, node_b=b, area_m2=float(area),
               distance_m=np.nan, orientation="", characteristic_length_m=np.nan,
               radius_m=np.nan, perimeter_m=np.nan, fin_length_m=np.nan)
    row.update(kw)
    return row


def _shaft_end(cfg, geo, nodes_all: pd.DataFrame, side: str):
    """(contact index, row, node row) of the input shaft's protruding end on ``side``."""
    ct = geo.contacts
    names = nodes_all["name"].tolist()
    shaft_of = dict(zip(names, nodes_all["element"].tolist(), strict=True))
    y_of = dict(zip(names, nodes_all["y_m"].tolist(), strict=True))
    fins = [(i, a) for i, a, ra, rb in zip(ct.index, ct["node_a"].tolist(),
                                           ct["role_a"].tolist(), ct["role_b"].tolist(),
                                           strict=True)
            if ra == "shaft_segment" and rb == "ambient" and shaft_of.get(a) == cfg.input_shaft]
    if not fins:
        raise ConfigError("boundaries.input_shaft.kind", cfg.boundaries.input_shaft.kind,
                          f"shaft {cfg.input_shaft!r} has no end outside the housing")
    pick = min if side == "y_min" else max
    i, a = pick(fins, key=lambda f: y_of[f[1]])
    return i, ct.loc[i], nodes_all.iloc[names.index(a)]


def _input_shaft(cfg, geo, nodes_all, taken: set, motor_nodes=frozenset()) -> BoundarySet:
    """Nodes and contacts of ``[boundaries.input_shaft]``."""
    b = cfg.boundaries.input_shaft
    side = input_side(cfg, b.end)
    i, fin, end = _shaft_end(cfg, geo, nodes_all, side)
    sign = -1.0 if side == "y_min" else 1.0
    y_tip = end["y_m"] + sign * (fin["fin_length_m"] + _DRAW_OFFSET_M)
    if b.kind != "drive_machine":
        name = b.node if b.kind == "node" else "input_shaft_boundary"
        if name in taken:
            raise ConfigError("boundaries.input_shaft.node", name,
                              "must differ from the gearbox's node names and 'ambient'")
        kind = "external_node" if b.kind == "node" else "fixed_temperature"
        hooked = name in motor_nodes      # the drive unit's free rotor shaft takes over
        return BoundarySet(
            nodes=[] if hooked else [_row(name, kind, "external",
                                          xyz=(end["x_m"], y_tip, end["z_m"]))],
            contacts=[_contact(fin["node_a"], "shaft_segment", name, "external",
                               fin["area_m2"], conductance=b.conductance)],
            drop=(i,), fixed_K={} if hooked else {name: b.temperature_K})
    L, d = b.coupling_length, b.coupling_diameter
    rho = get_material(b.coupling_material).rho_kg_per_m3
    y_c = y_tip + sign * 0.5 * L
    fin_kw = dict(radius_m=0.5 * d, perimeter_m=np.pi * d, fin_length_m=L,
                  emissivity=b.emissivity, shaft=cfg.input_shaft)
    return BoundarySet(
        nodes=[_row("drive_coupling", "drive_coupling", "drive_coupling",
                    rho * np.pi * d * d / 4 * L, b.coupling_material,
                    (end["x_m"], y_c, end["z_m"])),
               _row("drive_machine", "drive_machine", "drive_machine",
                    xyz=(end["x_m"], y_c + sign * (0.5 * L + _DRAW_OFFSET_M), end["z_m"]))],
        contacts=[_contact(fin["node_a"], "shaft_segment", "drive_coupling",
                           "drive_coupling", fin["area_m2"], h_contact=b.h_contact),
                  _contact("drive_coupling", "drive_coupling", "drive_machine",
                           "drive_machine", np.pi * d * d / 4, **fin_kw),
                  _contact("drive_coupling", "drive_coupling", "ambient", "ambient",
                           np.pi * d * L, **fin_kw)],
        drop=(i,), fixed_K={"drive_machine": b.temperature_K})


def flange_segments(cfg, geo) -> list:
    """The housing segments that carry the mounting flange (configured or the input-side
    end segment of every group)."""
    b = cfg.boundaries.mounting_flange
    by_name = {s.name: s for s in geo.segments}
    if b.segments:
        for s in b.segments:
            if s not in by_name:
                raise ConfigError("boundaries.mounting_flange.segments", s,
                                  "unknown housing segment (known: "
                                  + ", ".join(by_name) + ")")
        return [by_name[s] for s in b.segments]
    side = input_side(cfg, b.side)
    pick = min if side == "y_min" else max
    groups = sorted({s.group for s in geo.segments})
    return [pick((s for s in geo.segments if s.group == g), key=lambda s: s.element)
            for g in groups]


def end_wall_area(geo, segment, side: str) -> float:
    """Area of the segment solid's face normal to y in its end plane on ``side`` [m2].

    The exact planar area from the arrangement's axial contacts (Green's theorem over the
    slab regions, :func:`thermal_core.geometry.arrangement.analyse`): the contacts of the
    segment's region across its lowest (``y_min``) or highest (``y_max``) slab plane, with
    whatever lies beyond. The triangulated solid (:meth:`HousingSegment.mesh`) gives the
    same face to its polygon error (about 3e-7 relative for ``vw_id3``).
    """
    ax = geo.arrangement.axial
    node = segment.node_id
    a, b, y = ax["a"].to_numpy(), ax["b"].to_numpy(), ax["y"].to_numpy()
    touching = (a == node) | (b == node)
    if not touching.any():
        return 0.0
    if side == "y_min":
        sel = (b == node) & (y == y[touching].min())
    else:
        sel = (a == node) & (y == y[touching].max())
    return float(ax["area_m2"].to_numpy()[sel].sum())


def _mounting_flange(cfg, geo, motor_nodes=frozenset()) -> BoundarySet:
    """Nodes and contacts of ``[boundaries.mounting_flange]`` (``motor_housing``: the drive
    unit's free ``motor.housing`` when the configuration has the motor template)."""
    b = cfg.boundaries.mounting_flange
    side = input_side(cfg, b.side)
    segs = flange_segments(cfg, geo)
    areas = {s.name: b.contact_fraction * end_wall_area(geo, s, side) for s in segs}
    y_end = min(s.y0 for s in segs) if side == "y_min" else max(s.y1 for s in segs)
    xyz = (float(np.mean([s.centroid[0] for s in segs])),
           y_end + (-1.0 if side == "y_min" else 1.0) * _DRAW_OFFSET_M,
           float(np.mean([s.centroid[2] for s in segs])))
    name = "mounting_plate" if b.kind == "adapter_plate" else "motor_housing"
    contacts = [_contact(s, "housing_segment", name, "mounting", a, h_contact=b.h_contact)
                for s, a in areas.items()]
    if b.kind == "motor_housing" and "motor.housing" in motor_nodes:
        contacts = [_contact(s, "housing_segment", "motor.housing", "mounting", a,
                             h_contact=b.h_contact) for s, a in areas.items()]
        return BoundarySet(contacts=contacts, covered=areas)
    if b.kind == "motor_housing":
        return BoundarySet(nodes=[_row(name, "motor_housing", "mounting", xyz=xyz)],
                           contacts=contacts, covered=areas,
                           fixed_K={name: b.temperature_K})
    contacts.append(_contact(name, "mounting", "ambient", "ambient", b.exposed_area,
                             orientation="vertical", characteristic_length_m=b.height,
                             emissivity=b.emissivity))
    return BoundarySet(nodes=[_row(name, "adapter_plate", "mounting", b.mass, b.material,
                                   xyz)],
                       contacts=contacts, covered=areas)


def boundary_set(gearbox, geo, nodes_all: pd.DataFrame, du=None) -> BoundarySet:
    """The boundary nodes and contacts of ``gearbox.config.boundaries`` (empty if none),
    with the drive unit ``du`` of the motor template
    (:func:`thermal_core.motor.coupling.drive_unit_set`, None without) last."""
    cfg = gearbox.config
    hooks = frozenset(r["name"] for r in du.nodes) if du is not None else frozenset()
    parts = []
    if cfg.boundaries.input_shaft.kind != "none":
        parts.append(_input_shaft(cfg, geo, nodes_all, set(nodes_all["name"].tolist()), hooks))
    if cfg.boundaries.mounting_flange.kind != "none":
        parts.append(_mounting_flange(cfg, geo, hooks))
    if du is not None:
        parts.append(BoundarySet(nodes=du.nodes, contacts=du.contacts, fixed_K=du.fixed_K,
                                 flows=du.flows))
    out = BoundarySet()
    for p in parts:
        out = BoundarySet(nodes=out.nodes + p.nodes, contacts=out.contacts + p.contacts,
                          drop=out.drop + p.drop, covered={**out.covered, **p.covered},
                          fixed_K={**out.fixed_K, **p.fixed_K}, flows=out.flows + p.flows)
    return out
