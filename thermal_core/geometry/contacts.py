"""Contact table: every touching pair of nodes with its area (method paper section 3.3, Fig. 9).

"Whether two nodes have a thermal relationship is recognised according to their
geometric contact area, which is automatically detected." The raw contacts come from
the planar arrangement (:mod:`thermal_core.geometry.arrangement`): lateral faces (lengths
of common boundary pieces times slab height) and axial faces (overlay areas between
slabs). This module names them, keeps the pairs that are connection types of the paper's
Table 2 (plus the flank-flank mesh contact of every stage), and turns the annulus model
of gear teeth and rolling elements into surface areas:

* tooth - oil space: tip cylinder x tip land fraction (ISO 21771 tooth thickness at the
  tip) + end faces of the tooth zone x tooth solid fraction;
* flank - oil space: the flank area :func:`~thermal_core.geometry.elements.flank_area`,
  shared among the oil spaces in proportion to the tooth zone inside each;
* flank - tooth: the flank area; tooth - body: root cylinder x tooth solid fraction;
* flank - flank (mesh): the plane of action
  :func:`~thermal_core.geometry.elements.mesh_contact_area`;
* rollers - oil space: the surface of the rolling elements (:func:`rolling_elements`),
  shared among the oil spaces that touch the rolling-element annulus.

Pairs that are no Table 2 type (the outer end faces of wall bearings and seals towards
ambient, a bearing's rollers against a shaft or housing shoulder, the overlapping tooth
zones of a mesh, ...) are listed in :attr:`ContactTable.dropped` and treated as adiabatic.

Columns of the table
--------------------
``body_a, part_a, kind_a, role_a, node_a`` and the same for ``b``: the two nodes
(``role`` is the part for gears and bearings, else the kind: the vocabulary of
:mod:`thermal_core.network.connection_types`); ``area_m2``; ``distance_m``: the
conduction length, i.e. for two parts on one axis the distance of their mean radii and
axial centres ``hypot(dr, dy)``, for an element part and a housing segment half the part's
radial thickness plus half the wall thickness, for the flank and its tooth pi m_n / 8, 0 for
the mesh, else the distance of the two centroids, NaN towards ambient;
``orientation`` of housing faces towards ambient (``vertical``, ``up``, ``down``: outward
normal within 45 deg of the horizontal, up or down) with ``characteristic_length_m``
(vertical: the face height; up/down: area/perimeter of the projected band; shaft ends:
the diameter); ``radius_m``: the radius of the element surface (for rotating
parts); ``perimeter_m`` and ``fin_length_m`` for shaft ends protruding to ambient.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pandas as pd

from thermal_core.geometry.elements import TOOTH_SOLID_FRACTION, mesh_contact_area
from thermal_core.geometry.rows import records, unique_rows
from thermal_core.geometry.tolerance import tol

__all__ = [
    "ALLOWED_PAIRS",
    "ORIENTATIONS",
    "ContactTable",
    "build_contacts",
    "rolling_elements",
    "contacts_by_node",
]

#: Connection roles of the paper's Table 2 (IDs 1-23) and the mesh contact, in the
#: order (role_a, role_b) used in the table.
ALLOWED_PAIRS = (
    ("shaft_segment", "shaft_segment"), ("shaft_segment", "ambient"),
    ("oil_space", "oil_space"), ("housing_segment", "housing_segment"),
    ("shaft_segment", "oil_space"), ("oil_space", "housing_segment"),
    ("housing_segment", "ambient"), ("seal", "shaft_segment"), ("seal", "oil_space"),
    ("seal", "housing_segment"), ("rollers", "inner_ring"), ("rollers", "outer_ring"),
    ("rollers", "oil_space"), ("inner_ring", "shaft_segment"), ("inner_ring", "oil_space"),
    ("outer_ring", "housing_segment"), ("outer_ring", "oil_space"), ("flank", "oil_space"),
    ("flank", "tooth"), ("tooth", "oil_space"), ("tooth", "body"), ("body", "oil_space"),
    ("body", "shaft_segment"), ("flank", "flank"),
)  # fmt: skip
_ORDER = {frozenset(p): p for p in ALLOWED_PAIRS}
ORIENTATIONS = ("vertical", "up", "down")

#: Assumption [GK]: ball diameter ~ 0.3 (D - d) and number of balls ~ 0.6 pi d_m / D_w for
#: deep groove and angular contact ball bearings (a 6206 gives D_w 9.6 mm, 9 balls);
#: roller bearings use the same diameter and count with rollers of length 0.6 B.
ROLLING_DIAMETER_FACTOR = 0.3
ROLLING_COUNT_FACTOR = 0.6
ROLLER_LENGTH_FACTOR = 0.6


def rolling_elements(bearing_type: str, d: float, D: float, B: float) -> dict[str, float]:
    """Estimated rolling elements of a bearing: count, diameter, surface [-, m, m2].

    Parameters
    ----------
    bearing_type : str
        One of :data:`thermal_core.config.BEARING_TYPES`.
    d, D, B : float
        Bore, outside diameter and width [m].

    Returns
    -------
    dict
        ``n`` number of rolling elements, ``d_w`` their diameter [m], ``d_m`` pitch
        diameter [m], ``d_inner_race`` inner raceway diameter d_m - d_w [m], ``surface``
        their total surface [m2] (balls: n pi d_w^2; rollers: n pi d_w (0.6 B)).

    Notes
    -----
    [GK] unverified rules of thumb (Assumption), see :data:`ROLLING_DIAMETER_FACTOR`.
    """
    d_m = 0.5 * (d + D)
    d_w = ROLLING_DIAMETER_FACTOR * (D - d)
    n = max(3, round(ROLLING_COUNT_FACTOR * math.pi * d_m / d_w))
    if "ball" in bearing_type:
        surface = n * math.pi * d_w**2
    else:
        surface = n * math.pi * d_w * ROLLER_LENGTH_FACTOR * B
    return {"n": float(n), "d_w": d_w, "d_m": d_m, "d_inner_race": d_m - d_w,
            "surface": surface}


@dataclass(frozen=True)
class ContactTable:
    """The contact table (:attr:`table`) and the dropped raw pairs (:attr:`dropped`)."""

    table: pd.DataFrame
    dropped: pd.DataFrame


def _role(node) -> str:
    return node.part if node.kind in ("gear", "bearing") else node.kind


def _orientation_codes(registry, a, b, orient_a, axial) -> np.ndarray:
    """Orientation of the housing face for housing-ambient rows: index into ``("", *
    ORIENTATIONS)`` (0: not such a row)."""
    kinds = np.array([n.kind for n in registry.nodes])
    ka, kb = kinds[a], kinds[b]
    o = orient_a.astype(int)
    flip = np.array([0, 2, 1])
    house_amb = (ka == "housing_segment") & (kb == "ambient")
    amb_house = (ka == "ambient") & (kb == "housing_segment")
    code = np.where(house_amb, o, np.where(amb_house, flip[o], -1))
    code = np.where(axial & (house_amb | amb_house), 0, code)
    return code + 1


def build_contacts(gearbox, elements, registry, arrangement, centroids: dict[int, np.ndarray],
                   wall_thickness: float) -> ContactTable:
    """Named contact table from the raw arrangement contacts (see the module docstring).

    Parameters
    ----------
    gearbox : Gearbox
    elements : ElementSet
    registry : Registry
    arrangement : Arrangement
    centroids : dict
        3-D centroid (x, y, z) [m] of every oil space and housing segment id.
    wall_thickness : float
        Housing wall thickness [m].
    """
    agg = _raw_pairs(arrangement, registry)
    rows: dict[tuple, dict] = {}
    dropped: list[tuple] = []
    _add_arrangement_rows(rows, dropped, agg, registry, elements)
    # shares of the tooth zones and rolling-element annuli in the oil spaces
    share = _oil_space_shares(arrangement, registry)
    _add_flank_rows(rows, elements, registry, share)
    _add_mesh_rows(rows, gearbox, registry)
    _add_roller_rows(rows, gearbox, elements, registry, share)

    cols = _columns(list(rows.values()))
    keep = cols["area_m2"] > tol.area
    table = _describe({k: v[keep] for k, v in cols.items()}, registry, centroids,
                      wall_thickness, gearbox)
    drop = pd.DataFrame(dropped, columns=["node_a", "node_b", "mode", "area_m2", "reason"])
    return ContactTable(table, drop)


def _columns(rows: list[dict]) -> dict[str, np.ndarray]:
    """The rows as columns, as a DataFrame of them has them: the keys in the order they
    first appear, NaN where a row has no value."""
    keys = dict.fromkeys(k for r in rows for k in r)
    return {k: np.array([r.get(k, math.nan) for r in rows]) for k in keys}


def _raw_columns(arrangement) -> dict[str, np.ndarray]:
    """Lateral then axial arrangement contacts as columns (``mode`` 0 lateral, 1 axial)."""
    lat, ax = arrangement.lateral, arrangement.axial
    out = {}
    for c in ("a", "b", "sa", "sb"):
        out[c] = np.concatenate([lat[c].to_numpy(), ax[c].to_numpy()]).astype(np.int64)
    for c in ("area_m2", "zmin", "zmax", "xmin", "xmax"):
        out[c] = np.concatenate([lat[c].to_numpy(), ax[c].to_numpy()]).astype(float)
    out["orient_a"] = np.concatenate([lat["orient_a"].to_numpy(), np.zeros(len(ax))])
    out["y0"] = np.concatenate([lat["y0"].to_numpy(), ax["y"].to_numpy()]).astype(float)
    out["y1"] = np.concatenate([lat["y1"].to_numpy(), ax["y"].to_numpy()]).astype(float)
    out["mode"] = np.concatenate([np.zeros(len(lat), dtype=np.int64),
                                  np.ones(len(ax), dtype=np.int64)])
    return out


def _raw_pairs(arrangement, registry) -> dict[str, np.ndarray]:
    """Lateral and axial arrangement contacts, ordered a < b, summed per pair of regions,
    space sides, orientation and mode (area summed, extents combined), in the order of
    each group's first row (columns ``a, b, sa, sb, orientation, mode, area_m2, zmin,
    zmax, xmin, xmax, y0, y1``)."""
    c = _raw_columns(arrangement)
    keep = c["area_m2"] > tol.area
    c = {k: v[keep] for k, v in c.items()}
    orient = _orientation_codes(registry, c["a"], c["b"], c["orient_a"], c["mode"] == 1)
    swap = c["a"] > c["b"]
    for x, y in (("a", "b"), ("sa", "sb")):
        c[x], c[y] = np.where(swap, c[y], c[x]), np.where(swap, c[x], c[y])
    _, inv = unique_rows(np.column_stack([c["a"], c["b"], c["sa"], c["sb"], orient,
                                          c["mode"]]))
    _, first, inv = np.unique(inv, return_index=True, return_inverse=True)
    rank = np.empty(len(first), dtype=np.int64)
    rank[np.argsort(first, kind="stable")] = np.arange(len(first))
    code = rank[inv.ravel()]
    head = np.sort(first)
    out = {k: c[k][head] for k in ("a", "b", "sa", "sb")}
    out["orientation"] = np.array(["", *ORIENTATIONS])[orient[head]]
    out["mode"] = np.array(["lateral", "axial"])[c["mode"][head]]
    # areas summed as pandas sums groups (compensated, in row order)
    out["area_m2"] = pd.Series(c["area_m2"]).groupby(code).sum().to_numpy()
    for k, fn in (("zmin", np.fmin), ("zmax", np.fmax), ("xmin", np.fmin),
                  ("xmax", np.fmax), ("y0", np.fmin), ("y1", np.fmax)):
        v = np.full(len(head), np.nan)
        fn.at(v, code, c[k])
        out[k] = v
    return out


def _add(rows: dict, registry, ia: int, ib: int, area: float, r, orientation: str = "",
         roles: tuple | None = None) -> bool:
    """Add ``area`` [m2] to the row of nodes ia, ib (in Table 2 order); False if the pair is
    no Table 2 connection type. ``roles``: the nodes' roles, if known."""
    na, nb = registry[ia], registry[ib]
    if roles is None:
        roles = (_role(na), _role(nb))
    key = frozenset(roles)
    if key not in _ORDER:
        return False
    if _ORDER[key] != roles:
        na, nb = nb, na
    k = (na.id, nb.id, orientation)
    row = rows.get(k)
    if row is None:
        row = rows[k] = {"a": na.id, "b": nb.id, "orientation": orientation, "area_m2": 0.0,
                         "zmin": r.zmin, "zmax": r.zmax, "xmin": r.xmin, "xmax": r.xmax,
                         "y0": r.y0, "y1": r.y1}
    row["area_m2"] += area
    row["zmin"], row["zmax"] = min(row["zmin"], r.zmin), max(row["zmax"], r.zmax)
    row["xmin"], row["xmax"] = min(row["xmin"], r.xmin), max(row["xmax"], r.xmax)
    row["y0"], row["y1"] = min(row["y0"], r.y0), max(row["y1"], r.y1)
    return True


def _mixed(registry, i: int) -> float | None:
    """Solid fraction of a tooth zone or rolling-element annulus, None for other nodes."""
    part = registry.parts.get(i)
    return part.fill if part is not None and part.fill < 1.0 and part.name in (
        "rollers", "tooth") else None


def _add_arrangement_rows(rows: dict, dropped: list, agg: dict, registry,
                          elements) -> None:
    """Rows of the Table 2 pairs among the arrangement contacts; the others to ``dropped``."""
    role = [_role(n) for n in registry.nodes]
    mixed = [_mixed(registry, i) for i in range(len(registry))]
    kind = [n.kind for n in registry.nodes]
    for r in records(agg):
        ia, ib, area = int(r.a), int(r.b), float(r.area_m2)
        na, nb = registry[ia], registry[ib]
        roles = (role[ia], role[ib])
        # the oil-air share of a tooth zone or rolling-element annulus (its gaps) touches
        # the neighbour through the void fraction of the mixed region
        fa, fb = mixed[ia], mixed[ib]
        if (fa is None) != (fb is None):
            p_fill, s_in, other = (fa, int(r.sa), ib) if fa is not None else (fb, int(r.sb), ia)
            if kind[s_in] == "oil_space" and other != s_in:
                if kind[other] != "ambient":
                    _add(rows, registry, other, s_in, (1.0 - p_fill) * area, r,
                         roles=(role[other], role[s_in]))
        if roles == ("tooth", "tooth"):
            dropped.append((na.name, nb.name, r.mode, area, "overlapping tooth zones of a mesh"))
            continue
        if frozenset(roles) not in _ORDER:
            dropped.append((na.name, nb.name, r.mode, area, "no Table 2 connection type"))
            continue
        tooth, oil = ("tooth" in roles), ("oil_space" in roles)
        if tooth and oil:
            gear = na.body if roles[0] == "tooth" else nb.body
            area *= (elements[gear].info["tip_land_fraction"] if r.mode == "lateral"
                     else TOOTH_SOLID_FRACTION)
        elif set(roles) == {"tooth", "body"}:
            area *= TOOTH_SOLID_FRACTION
        elif set(roles) == {"rollers", "oil_space"}:
            continue  # replaced by the rolling-element surface below
        _add(rows, registry, ia, ib, area, r, r.orientation, roles)


def _oil_space_shares(arrangement, registry) -> dict[str, dict[int, float]]:
    """Volume [m3] of every tooth zone and rolling-element annulus in each oil space."""
    share: dict[str, dict[int, float]] = {}
    for (e, s), v in arrangement.elem_space_volume.items():
        ne, ns = registry[e], registry[s]
        if ne.part in ("tooth", "rollers") and ns.kind == "oil_space" and v > 0.0:
            share.setdefault(ne.name, {})[s] = v
    return share


def _add_flank_rows(rows: dict, elements, registry, share) -> None:
    """Flank - tooth and flank - oil space rows (flank area shared by tooth-zone volume)."""
    by_name = registry.by_name
    for gear in elements.of_kind("gear"):
        f = by_name[f"{gear.name}.flank"].id
        t = by_name[f"{gear.name}.tooth"].id
        a_fl = gear.info["flank_area"]
        rows[(f, t, "")] = {"a": f, "b": t, "orientation": "", "area_m2": a_fl}
        sh = share.get(f"{gear.name}.tooth", {})
        tot = sum(sh.values())
        for s_id, v in sh.items():
            rows[(f, s_id, "")] = {"a": f, "b": s_id, "orientation": "", "area_m2": a_fl * v / tot}


def _add_mesh_rows(rows: dict, gearbox, registry) -> None:
    """Flank - flank row of every stage (the plane of action)."""
    by_name = registry.by_name
    for st in gearbox.stages:
        f1, f2 = by_name[f"{st.pinion.name}.flank"].id, by_name[f"{st.wheel.name}.flank"].id
        rows[(f1, f2, "")] = {"a": f1, "b": f2, "orientation": "",
                              "area_m2": mesh_contact_area(st.geometry)}


def _add_roller_rows(rows: dict, gearbox, elements, registry, share) -> None:
    """Rollers - oil space rows (rolling-element surface shared by annulus volume)."""
    by_name = registry.by_name
    for bearing in elements.of_kind("bearing"):
        cfg = gearbox.element(bearing.name)
        surf = rolling_elements(cfg.type, cfg.d, cfg.D, cfg.B)["surface"]
        rid = by_name[f"{bearing.name}.rollers"].id
        sh = share.get(f"{bearing.name}.rollers", {})
        tot = sum(sh.values())
        for s_id, v in sh.items():
            rows[(rid, s_id, "")] = {"a": rid, "b": s_id, "orientation": "",
                                     "area_m2": surf * v / tot}


def _centre(node, registry, centroids):
    if node.kind in ("oil_space", "housing_segment"):
        return centroids[node.id]
    p = registry.parts[node.id]
    return np.array([p.axis[0], p.y_mid, p.axis[1]])


def _distance(na, nb, pa, pb, registry, centroids, wall: float, gearbox) -> float:
    """Conduction length of a pair of nodes (see the module docstring) [m]."""
    roles = (_role(na), _role(nb))
    if roles == ("flank", "flank"):
        return 0.0
    if roles == ("flank", "tooth"):
        return math.pi * gearbox.element(na.body).normal_module / 8.0
    if nb.kind == "ambient":
        return math.nan
    if pa is not None and pb is not None and pa.group == pb.group:
        return math.hypot(pa.r_mean - pb.r_mean, pa.y_mid - pb.y_mid)
    if pa is not None and nb.kind == "housing_segment":
        return 0.5 * (pa.r_out - pa.r_in) + 0.5 * wall
    ca = _centre(na, registry, centroids)
    cb = _centre(nb, registry, centroids)
    return float(np.linalg.norm(ca - cb))


_DESCRIBED = ("body_a", "part_a", "kind_a", "role_a", "node_a", "body_b", "part_b", "kind_b",
              "role_b", "node_b", "area_m2", "distance_m", "orientation",
              "characteristic_length_m", "radius_m", "perimeter_m", "fin_length_m")


def _ambient_lengths(t: dict, amb: np.ndarray, orient: np.ndarray) -> np.ndarray:
    """Characteristic lengths of the housing faces towards ambient ``amb``: the face height
    (vertical) or area/perimeter of the projected band (up, down) [m]."""
    def col(c):
        return np.asarray(t[c], dtype=float) if c in t else np.full(len(amb), math.nan)

    w, ly = col("xmax") - col("xmin"), col("y1") - col("y0")
    band = np.full(len(amb), math.nan)
    pos = amb & (w + ly > 0)
    band[pos] = w[pos] * ly[pos] / (2.0 * (w[pos] + ly[pos]))
    return np.where(orient == "vertical", col("zmax") - col("zmin"), band)


def _describe(t: dict, registry, centroids, wall: float, gearbox) -> pd.DataFrame:
    """The named contact table: both nodes' names and roles, conduction length and the
    convection data of every row of the columns ``t``, in Table 2 order of the pairs."""
    cols: dict[str, list] = {c: [] for c in _DESCRIBED}
    lists_a, lists_b = ([cols[f"{key}_{k}"] for key in ("body", "part", "kind", "role", "node")]
                        for k in "ab")
    named: dict[int, tuple] = {}  # node id -> (node, part, (body, part, kind, role, name))

    def node(i: int) -> tuple:
        v = named.get(i)
        if v is None:
            n = registry[i]
            v = named[i] = (n, registry.parts.get(n.id), (n.body, n.part, n.kind, _role(n),
                                                         n.name))
        return v

    area_l, dist_l, orient_l = cols["area_m2"], cols["distance_m"], cols["orientation"]
    char_l, rad_l, per_l, fin_l = (cols["characteristic_length_m"], cols["radius_m"],
                                   cols["perimeter_m"], cols["fin_length_m"])
    for a, b, area, orient in zip(t["a"].tolist(), t["b"].tolist(), t["area_m2"].tolist(),
                                  t["orientation"].tolist(), strict=True):
        na, pa, va = node(int(a))
        nb, pb, vb = node(int(b))
        shaft_end = nb.kind == "ambient" and na.kind == "shaft_segment"
        for lst, v in zip(lists_a, va, strict=True):
            lst.append(v)
        for lst, v in zip(lists_b, vb, strict=True):
            lst.append(v)
        area_l.append(float(area))
        dist_l.append(_distance(na, nb, pa, pb, registry, centroids, wall, gearbox))
        orient_l.append(orient)
        char_l.append(2.0 * pa.r_out if shaft_end else math.nan)
        rad_l.append(pa.r_out if pa is not None else math.nan)
        per_l.append(2.0 * math.pi * pa.r_out if shaft_end else math.nan)
        fin_l.append(pa.length if shaft_end else math.nan)
    # characteristic lengths of housing faces towards ambient, per segment and orientation
    amb = np.array([ka == "housing_segment" and kb == "ambient"
                    for ka, kb in zip(cols["kind_a"], cols["kind_b"], strict=True)], dtype=bool)
    char = _ambient_lengths(t, amb, np.array(cols["orientation"], dtype=object))
    cols["characteristic_length_m"] = [float(char[i]) if amb[i] else v
                                       for i, v in enumerate(cols["characteristic_length_m"])]
    # Table 2 order of the pairs, then names and orientation (a stable sort)
    rank = {p: i for i, p in enumerate(ALLOWED_PAIRS)}
    key = list(zip([rank[ab] for ab in zip(cols["role_a"], cols["role_b"], strict=True)],
                   cols["node_a"], cols["node_b"], cols["orientation"], strict=True))
    order = sorted(range(len(key)), key=key.__getitem__)
    return pd.DataFrame({c: [v[i] for i in order] for c, v in cols.items()})


def contacts_by_node(table: pd.DataFrame, columns=None) -> dict[str, list[dict]]:
    """Rows of the contact table per node name, each seen from that node.

    Every entry is the row as a dict (of the ``columns``, default all) plus ``other``,
    ``other_kind``, ``other_role`` and ``other_body`` (the node on the other side), in the
    order of the rows, the row's ``a`` side before its ``b`` side.
    """
    out: dict[str, list[dict]] = {}
    cols = list(table.columns) if columns is None else list(columns)
    keys = (*cols, "other", "other_kind", "other_role", "other_body")
    side = {s: [table[f"{k}_{s}"].tolist() for k in ("node", "kind", "role", "body")]
            for s in "ab"}
    data = [table[c].tolist() for c in cols]
    seen_from_a = zip(*data, *side["b"], strict=True)  # the row and the b side
    seen_from_b = zip(*data, *side["a"], strict=True)
    for me_a, me_b, va, vb in zip(side["a"][0], side["b"][0], seen_from_a, seen_from_b,
                                  strict=True):
        out.setdefault(me_a, []).append(dict(zip(keys, va, strict=True)))
        out.setdefault(me_b, []).append(dict(zip(keys, vb, strict=True)))
    return out
