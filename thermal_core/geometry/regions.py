"""Region registry (one id per thermal node) and the slabs of a gearbox.

Every node of the later thermal network that has a place in space gets an integer id:
0 is the ambient, then the element parts, the oil spaces ``O<i>,<pos>`` and the housing
segments ``H<i>,<pos>`` of every zone of every group. :func:`build_slabs` cuts the
gearbox at every axial position where a cross-section changes and fills the
:class:`~thermal_core.geometry.arrangement.Slab` data for each slab.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from thermal_core.geometry.arrangement import AMBIENT, Slab
from thermal_core.geometry.cells import oil_weights_at, segment_weights
from thermal_core.geometry.tolerance import tol

__all__ = ["Node", "Registry", "build_registry", "build_slabs", "oil_name", "segment_name"]


def oil_name(group: int, pos: int) -> str:
    """Name of oil space ``(group, pos)``: ``O1,2`` (radial position 1 implied)."""
    return f"O{group},{pos}"


def segment_name(group: int, pos: int) -> str:
    """Name of housing segment ``(group, pos)``: ``H2,4`` (the paper's "2,4")."""
    return f"H{group},{pos}"


@dataclass(frozen=True)
class Node:
    """A region id with its names: ``kind`` is shaft_segment, gear, bearing, seal,
    oil_space, housing_segment or ambient; ``part`` is "" for one-part bodies."""

    id: int
    name: str
    body: str
    part: str
    kind: str
    group: int
    pos: int


class Registry:
    """All nodes by id and by name, with the element part behind each element node."""

    def __init__(self, nodes: list[Node], parts: dict[int, object]):
        self.nodes = nodes
        self.parts = parts
        self.by_name = {n.name: n for n in nodes}
        self.oil: dict[tuple[int, int], int] = {}
        self.seg: dict[tuple[int, int], int] = {}
        for n in nodes:
            if n.kind == "oil_space":
                self.oil[(n.group, n.pos)] = n.id
            elif n.kind == "housing_segment":
                self.seg[(n.group, n.pos)] = n.id

    def __getitem__(self, i: int) -> Node:
        return self.nodes[i]

    def __len__(self) -> int:
        return len(self.nodes)


def build_registry(elements, zonings: dict) -> Registry:
    """Ids for the ambient, every element part, every oil space and housing segment."""
    nodes = [Node(AMBIENT, "ambient", "ambient", "", "ambient", 0, 0)]
    parts: dict[int, object] = {}
    for p in elements.parts:
        i = len(nodes)
        part = "" if p.kind in ("shaft_segment", "seal") else p.name
        nodes.append(Node(i, p.node, p.body, part, p.kind, p.group, 0))
        parts[i] = p
    for kind, fmt in (("oil_space", oil_name), ("housing_segment", segment_name)):
        for g, zn in zonings.items():
            for z in zn.zones:
                name = fmt(g, z.pos)
                nodes.append(Node(len(nodes), name, name, "", kind, g, z.pos))
    return Registry(nodes, parts)


def _snapper(values: list[float]) -> np.ndarray:
    """Representatives of radii: each is more than ``tol.length`` above the one before."""
    vals = np.unique(np.asarray(values, dtype=float))
    reps = []
    for v in vals:
        if not reps or v - reps[-1] > tol.length:
            reps.append(v)
    return np.array(reps)


def _snap(reps: np.ndarray, r) -> np.ndarray:
    """Radii ``r`` within ``tol.length`` of a representative mapped onto the nearest one
    (the lower one on a tie); the others unchanged."""
    r = np.asarray(r, dtype=float)
    if len(reps) == 0:
        return r
    k = np.searchsorted(reps, r)
    lo, hi = np.clip(k - 1, 0, len(reps) - 1), np.clip(k, 0, len(reps) - 1)
    d_lo = np.where(k >= 1, np.abs(reps[lo] - r), np.inf)
    d_hi = np.where(k < len(reps), np.abs(reps[hi] - r), np.inf)
    best = reps[np.where(d_hi < d_lo, hi, lo)]
    return np.where(np.abs(best - r) <= tol.length, best, r)


def _cuts(gearbox, profiles: dict, zonings: dict, region_parts, sump) -> list:
    """Axial positions where any cross-section changes, merged within ``tol.length``."""
    ys = set()
    for s in gearbox.config.shafts:
        ys.update((s.y, s.y_end))
    for _, p in region_parts:
        ys.update((p.y0, p.y1))
    for gi in profiles:
        ys.update(zonings[gi].boundaries)
        ys.update(float(v) for v in profiles[gi].ys)
        ys.update(float(v) for v in profiles[gi].ys_out)
    if sump is not None:
        ys.update(sump.cuts())
    ys = sorted(ys)
    cuts = [ys[0]]
    for y in ys[1:]:
        if y - cuts[-1] > tol.length:
            cuts.append(y)
    return cuts


def _at(ys: np.ndarray, values: np.ndarray, y: np.ndarray) -> np.ndarray:
    """Value of the piece containing each ``y`` (pieces ``ys``, clipped to the ends)."""
    return values[np.clip(np.searchsorted(ys, y, side="right") - 1, 0, len(values) - 1)]


def _group_columns(groups, profiles, zonings, registry, reps, ym):
    """``present, rc, ro, oil_id, seg_id`` (S, G) of slabs with mid-planes ``ym``."""
    ns, ng = len(ym), len(groups)
    present = np.zeros((ns, ng), dtype=bool)
    rc, ro = np.zeros((ns, ng)), np.zeros((ns, ng))
    oil_id = np.full((ns, ng), -1, dtype=np.int64)
    seg_id = np.full((ns, ng), -1, dtype=np.int64)
    for k, gi in enumerate(groups):
        zn, pr = zonings[gi], profiles[gi]
        on = (zn.y0 < ym) & (ym < zn.y1)
        present[:, k] = on
        rc[on, k] = _snap(reps[k], _at(pr.ys, pr.r_inner, ym[on]))
        ro[on, k] = _snap(reps[k], _at(pr.ys_out, pr.r_out, ym[on]))
        # zn.pos_at of the mid-planes inside the group's housing
        pos = np.clip(np.searchsorted(np.array(zn.boundaries), ym[on], side="right"), 1,
                      len(zn.zones))
        for i, p in zip(np.flatnonzero(on).tolist(), pos.tolist(), strict=True):
            oil_id[i, k] = registry.oil[(gi, p)]
            seg_id[i, k] = registry.seg[(gi, p)]
    return present, rc, ro, oil_id, seg_id


def build_slabs(gearbox, elements, profiles: dict, zonings: dict, registry: Registry,
                sump=None):
    """Slabs covering the gearbox from its lowest to its highest y.

    ``sump`` is the optional :class:`~thermal_core.geometry.sump_box.SumpBox`: its axial
    ends are cuts, and the slabs it covers carry its cavity and wall boxes.

    Returns
    -------
    slabs : list of Slab
    centers : ndarray (G, 2)
        Group axes [m] (group index i at row i - 1).
    """
    groups = [g.index for g in gearbox.groups]
    centers = np.array([(g.x, g.z) for g in gearbox.groups], dtype=float)
    region_parts = [(i, p) for i, p in registry.parts.items() if p.region]
    reps = []
    for gi in groups:
        vals = [v for _, p in region_parts if p.group == gi for v in (p.r_in, p.r_out)]
        pr = profiles[gi]
        vals += list(pr.r_inner) + list(pr.r_outer)
        reps.append(_snapper(vals))
    cuts = _cuts(gearbox, {gi: profiles[gi] for gi in groups}, zonings, region_parts, sump)
    r_max = np.array([profiles[gi].r_outer_max for gi in groups])
    extents = np.array([(zonings[gi].y0, zonings[gi].y1) for gi in groups])
    w_seg = segment_weights(centers, r_max, extents)
    iv_all = np.array([(groups.index(p.group), p.y0, p.y1, p.r_in, p.r_out, i)
                       for i, p in region_parts], dtype=float).reshape(-1, 6)
    iv_snapped = np.zeros((len(iv_all), 2))
    for k in range(len(groups)):
        on = iv_all[:, 0] == k
        iv_snapped[on] = _snap(reps[k], iv_all[on, 3:5])
    ym = np.array([0.5 * (y0 + y1) for y0, y1 in zip(cuts, cuts[1:], strict=False)])
    present, rc, ro, oil_id, seg_id = _group_columns(groups, profiles, zonings, registry,
                                                     reps, ym)
    w_oil = oil_weights_at(gearbox, ym.tolist())
    inside = (iv_all[None, :, 1] < ym[:, None]) & (iv_all[None, :, 2] > ym[:, None])
    slabs = []
    for i, (y0, y1) in enumerate(zip(cuts, cuts[1:], strict=False)):
        sel = inside[i]
        cbox, obox = sump.slab_boxes(float(ym[i])) if sump is not None else (None, None)
        slabs.append(Slab(
            y0, y1, present[i].copy(), rc[i].copy(), ro[i].copy(), oil_id[i].copy(),
            seg_id[i].copy(), w_oil[i], w_seg, iv_all[sel, 0].astype(np.int64),
            iv_snapped[sel, 0], iv_snapped[sel, 1], iv_all[sel, 5].astype(np.int64), cbox,
            obox))
    return slabs, centers
