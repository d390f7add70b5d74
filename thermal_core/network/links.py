"""The links table and the static link parameters, one rule set per Table 2 type.

Every contact of the geometry becomes one link; its static parameters
(:class:`~thermal_core.network.conductances.LinkTable`) are filled by the rules of its
:class:`~thermal_core.network.types.ConnectionType` in :data:`LINK_RULES` (applied in
order after the common ones: conductivities, surface radius, oil space, and the shaft of
the rotating part). Modelling choices:

* a bearing's rollers and the flow at its outer ring move at the cage speed
  (:data:`CAGE_FACTOR_NOTE`); a seal's oil side and a fixed ring turn with their shaft's
  speed as reference;
* the flank correlation uses the tooth height as plate size, the rollers and outer-ring
  correlations the rolling-element diameter, the seal correlation the seal width, the
  oil-housing flat plate the height of the subspace swept by its stirring gear;
* a conduction link without a centre distance in the contact table gets 1 mm
  (Assumption: the contact is a thin joint).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pandas as pd

from thermal_core.correlations.rotating import BEARING_OIL_CONSTANTS
from thermal_core.geometry.contacts import rolling_elements
from thermal_core.geometry.rows import records
from thermal_core.network.conductances import ORIENTATIONS, LinkTable
from thermal_core.network.types import ConnectionType, type_name, type_of

__all__ = ["link_table", "LINK_RULES", "CAGE_FACTOR_NOTE"]

CAGE_FACTOR_NOTE = ("cage speed omega_c = omega_i (1 - D_w/d_m)/2 for a rotating inner ring "
                    "and a fixed outer ring (rolling kinematics, Harris & Kotzalas)")
ORIENTATION_CODE = {n: i for i, n in enumerate(ORIENTATIONS)}
_ROTATING = ("shaft_segment", "flank", "tooth", "body", "inner_ring", "rollers")
_FLOAT_FIELDS = ("k_a", "k_b", "speed_factor", "radius", "char_length", "n_rolling",
                 "d_rolling", "d_inner_race", "perimeter", "fin_length", "h_contact",
                 "surface_emissivity", "given_conductance")
_INT_FIELDS = ("shaft", "oil", "surface_node", "orientation")
#: Conduction length of a solid joint without a centre distance [m]. Assumption.
_THIN_JOINT_M = 1e-3


@dataclass
class _Link:
    """One link under construction: its row r, its contact and the tables to fill."""

    r: int
    contact: object
    ends: dict          # role -> node name
    f: dict             # float fields
    ii: dict            # integer fields
    row: dict           # the links-table row
    ctx: dict           # gearbox, geometry, node info, ids, shaft columns, stirring
    rolling: dict | None = None  # the bearing's rolling elements (set by _rolling_elements)


def _shaft_of(lk: _Link, name: str) -> int:
    return lk.ctx["col"][lk.ctx["info"][name][1].shaft]


def _fixed_part_shaft(lk: _Link) -> None:
    """A seal or outer ring refers to the speed of its shaft."""
    e = lk.ends.get("seal") or lk.ends.get("outer_ring")
    if e is not None:
        lk.ii["shaft"][lk.r] = _shaft_of(lk, e)


def _rolling_elements(lk: _Link) -> None:
    """Number and diameter of the rolling elements, inner raceway (rings, rollers)."""
    name = lk.ends.get("rollers") or lk.ends.get("outer_ring")
    body = lk.ctx["info"][name][1]
    bc = lk.ctx["cfg"].element(body.element)
    re = rolling_elements(bc.type, bc.d, bc.D, bc.B)
    lk.f["n_rolling"][lk.r], lk.f["d_rolling"][lk.r] = re["n"], re["d_w"]
    lk.f["d_inner_race"][lk.r] = re["d_inner_race"]
    lk.rolling = re


def _cage_flow(lk: _Link) -> None:
    """Rollers / outer ring to oil: the flow moves at the cage speed on the pitch circle
    (after :func:`_rolling_elements` in the link's rules)."""
    re = lk.rolling
    lk.f["speed_factor"][lk.r] = 0.5 * (1.0 - re["d_w"] / re["d_m"])
    lk.f["radius"][lk.r] = 0.5 * re["d_m"]
    lk.f["char_length"][lk.r] = re["d_w"]


def _flank(lk: _Link) -> None:
    """Tooth height as plate size of the flank correlation."""
    body = lk.ctx["info"][lk.ends["flank"]][1]
    lk.f["char_length"][lk.r] = body.info["r_a"] - body.info["r_f"]


def _seal_width(lk: _Link) -> None:
    lk.f["char_length"][lk.r] = lk.ctx["cfg"].element(
        lk.ctx["info"][lk.ends["seal"]][1].element).width


def _stirred_wall(lk: _Link) -> None:
    """Oil space to housing: swept by the space's stirring gear; plate = space height."""
    o = lk.ctx["info"][lk.ends["oil_space"]]
    lk.ii["shaft"][lk.r], lk.f["radius"][lk.r] = lk.ctx["stir"][o.name]
    lk.f["char_length"][lk.r] = max(o.z_max - o.z_min, 1e-3)


def _housing_face(lk: _Link) -> None:
    """Housing face to ambient: its node, orientation and characteristic length."""
    c = lk.contact
    lk.ii["surface_node"][lk.r] = lk.ctx["ids"][lk.ends["housing_segment"]] - 1
    lk.ii["orientation"][lk.r] = ORIENTATION_CODE[c.orientation]
    lk.f["char_length"][lk.r] = c.characteristic_length_m


def _shaft_fin(lk: _Link) -> None:
    """Protruding shaft end: fin perimeter, length and the shaft's conductivity."""
    c = lk.contact
    lk.ii["surface_node"][lk.r] = lk.ctx["ids"][lk.ends["shaft_segment"]] - 1
    lk.f["perimeter"][lk.r], lk.f["fin_length"][lk.r] = c.perimeter_m, c.fin_length_m
    lk.f["k_a"][lk.r] = lk.ctx["kcond"][lk.ends["shaft_segment"]]


def _boundary_joint(lk: _Link) -> None:
    """Bolted or fitted joint to a boundary node: its contact conductance."""
    lk.f["h_contact"][lk.r] = lk.contact.h_contact


def _coupling_fin(lk: _Link) -> None:
    """Drive coupling as a fin: its node, conductivity, perimeter, length, emissivity and
    the shaft it turns with."""
    c, name = lk.contact, lk.ends["drive_coupling"]
    lk.ii["surface_node"][lk.r] = lk.ctx["ids"][name] - 1
    lk.ii["shaft"][lk.r] = lk.ctx["col"][c.shaft]
    lk.f["k_a"][lk.r] = lk.ctx["kcond"][name]
    lk.f["perimeter"][lk.r], lk.f["fin_length"][lk.r] = c.perimeter_m, c.fin_length_m
    lk.f["surface_emissivity"][lk.r] = c.emissivity


def _given_conductance(lk: _Link) -> None:
    lk.f["given_conductance"][lk.r] = lk.contact.conductance


def _plate_face(lk: _Link) -> None:
    """Mounting plate to ambient: its node, a vertical face, its height and emissivity."""
    c = lk.contact
    lk.ii["surface_node"][lk.r] = lk.ctx["ids"][lk.ends["mounting"]] - 1
    lk.ii["orientation"][lk.r] = ORIENTATION_CODE[c.orientation]
    lk.f["char_length"][lk.r] = c.characteristic_length_m
    lk.f["surface_emissivity"][lk.r] = c.emissivity


def _motor_air(lk: _Link) -> None:
    """Motor surface to its air gap or end space: the rotor's shaft, radius and gap width,
    the air node (its temperature sets the air properties)."""
    c = lk.contact
    air = lk.ends.get("air_gap") or lk.ends["end_space"]
    lk.ii["surface_node"][lk.r] = lk.ctx["ids"][air] - 1
    lk.ii["shaft"][lk.r] = lk.ctx["col"][c.shaft]
    lk.f["radius"][lk.r] = c.radius_m
    lk.f["char_length"][lk.r] = c.characteristic_length_m


def _thin_joint(lk: _Link) -> None:
    if not math.isfinite(lk.row["length_m"]):
        lk.row["length_m"] = _THIN_JOINT_M


CT = ConnectionType
#: Parameter rules per connection type, applied in order (types not listed need only the
#: common parameters).
LINK_RULES: dict[ConnectionType, tuple] = {
    CT.SHAFT_SHAFT: (_thin_joint,),
    CT.SHAFT_AMBIENT: (_shaft_fin,),
    CT.HOUSING_HOUSING: (_thin_joint,),
    CT.OIL_HOUSING: (_stirred_wall,),
    CT.HOUSING_AMBIENT: (_housing_face,),
    CT.SEAL_SHAFT: (_fixed_part_shaft, _thin_joint),
    CT.SEAL_OIL: (_fixed_part_shaft, _seal_width),
    CT.SEAL_HOUSING: (_fixed_part_shaft, _thin_joint),
    CT.ROLLER_INNER_RING: (_rolling_elements,),
    CT.ROLLER_OUTER_RING: (_rolling_elements,),
    CT.ROLLER_OIL: (_rolling_elements, _cage_flow),
    CT.INNER_RING_SHAFT: (_thin_joint,),
    CT.OUTER_RING_HOUSING: (_fixed_part_shaft, _thin_joint),
    CT.OUTER_RING_OIL: (_fixed_part_shaft, _rolling_elements, _cage_flow),
    CT.FLANK_OIL: (_flank,),
    CT.FLANK_TOOTH: (_thin_joint,),
    CT.TOOTH_BODY: (_thin_joint,),
    CT.BODY_SHAFT: (_thin_joint,),
    CT.SHAFT_COUPLING: (_boundary_joint,),
    CT.COUPLING_MACHINE: (_coupling_fin,),
    CT.COUPLING_AMBIENT: (_coupling_fin,),
    CT.SHAFT_EXTERNAL: (_given_conductance,),
    CT.HOUSING_MOUNTING: (_boundary_joint,),
    CT.MOUNTING_AMBIENT: (_plate_face,),
    CT.MOTOR_MOTOR: (_given_conductance,),
    CT.MOTOR_ROTOR_SHAFT: (_given_conductance,),
    CT.MOTOR_HOUSING: (_given_conductance,),
    CT.ROTOR_SHAFT_HOUSING: (_given_conductance,),
    CT.MOTOR_AIR_GAP: (_motor_air,),
    CT.MOTOR_END_SPACE: (_motor_air,),
    CT.HOUSING_END_SPACE: (_motor_air,),
    CT.HOUSING_COOLANT: (_given_conductance,),
    CT.MOTOR_COOLANT: (_given_conductance,),
    CT.OIL_COOLANT: (_given_conductance,),
}


def _common(lk: _Link, a: str, b: str) -> None:
    """Conductivities, surface radius, oil space and the rotating part's shaft."""
    ctx, r = lk.ctx, lk.r
    lk.f["k_a"][r] = ctx["kcond"][a]
    lk.f["k_b"][r] = ctx["kcond"][b]
    lk.f["speed_factor"][r] = 1.0
    lk.f["radius"][r] = lk.contact.radius_m
    if "oil_space" in lk.ends:
        lk.ii["oil"][r] = ctx["oil_index"][lk.ends["oil_space"]]
    rot = next((lk.ends[x] for x in _ROTATING if x in lk.ends), None)
    if rot is not None:
        lk.ii["shaft"][r] = _shaft_of(lk, rot)


def link_table(gearbox, geo, nodes_all: pd.DataFrame, info: dict, col: dict,
               oil_index: dict, stir: dict, contacts: pd.DataFrame | None = None,
               ) -> tuple[pd.DataFrame, LinkTable]:
    """The links table (one row per contact) and the static :class:`LinkTable`.

    ``contacts`` replaces the geometry's contact table (default ``geo.contacts``): the
    boundaries' contacts (:mod:`thermal_core.network.boundaries`) enter this way.
    """
    cfg = gearbox.config
    ct = geo.contacts if contacts is None else contacts
    m = len(ct)
    f = {k: np.full(m, np.nan) for k in _FLOAT_FIELDS}
    ii = {k: np.full(m, -1, dtype=np.int64) for k in _INT_FIELDS}
    ctx = {"cfg": cfg, "info": info, "col": col, "oil_index": oil_index, "stir": stir,
           "ids": dict(zip(nodes_all["name"].tolist(), nodes_all["node_id"].tolist(),
                           strict=True)),
           "kcond": dict(zip(nodes_all["name"].tolist(), nodes_all["k_W_per_mK"].tolist(),
                             strict=True))}
    rows = []
    types: dict[tuple, tuple] = {}  # (role a, role b) -> (type, id, name, rules)
    ids = ctx["ids"]
    for r, c in enumerate(records(ct)):
        typ = types.get((c.role_a, c.role_b))
        if typ is None:
            t = type_of(c.role_a, c.role_b)
            typ = types[(c.role_a, c.role_b)] = (int(t), type_name(t), LINK_RULES.get(t, ()))
        a, b = c.node_a, c.node_b
        row = {"node_a": ids[a], "node_b": ids[b], "name_a": a, "name_b": b,
               "type_id": typ[0], "type_name": typ[1], "area_m2": float(c.area_m2),
               "length_m": float(c.distance_m) if math.isfinite(c.distance_m) else np.nan}
        rows.append(row)
        lk = _Link(r, c, {c.role_a: a, c.role_b: b}, f, ii, row, ctx)
        _common(lk, a, b)
        for rule in typ[2]:
            rule(lk)
    links = pd.DataFrame(rows)
    ii["shaft"] = np.maximum(ii["shaft"], 0)
    lt = LinkTable(type_id=links["type_id"].to_numpy(), area=links["area_m2"].to_numpy(),
                   length=links["length_m"].to_numpy(), emissivity=cfg.housing.emissivity,
                   bearing_oil_constant=BEARING_OIL_CONSTANTS[cfg.models.bearing_oil_convection],
                   **f, **ii)
    return links, lt
