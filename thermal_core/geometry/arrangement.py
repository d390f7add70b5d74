"""Exact volumes, areas and contacts of the gearbox from planar arrangements of circles.

Every body of the model is a prism along y over a cross-section bounded by circles
(element annuli, inner and outer housing contours) and straight lines (the radial splits
of :mod:`thermal_core.geometry.cells`). Cutting the gearbox at every y where anything
changes gives slabs of constant cross-section. In each slab a vectorised classifier
names the region at any point (element part, oil space, housing segment, ambient).

The boundaries of all regions lie on the slab's circles and lines, so each curve is cut
at its analytic intersections with all others, at the points where it touches another
curve without crossing it (tangent circles, a split line tangent to a circle: the
midpoint of an uncut piece could lie on the other curve and be probed on the wrong side)
and at 45 deg steps on circles (for the orientation of the faces) into pieces of
constant left/right regions; probing each piece at its midpoint on both sides names
them. Then, exactly (no sampling):

* the area of every region follows from the divergence theorem,
  ``A = 1/2 sum (p - o) . n ds`` over its boundary pieces, and its first moments from
  ``int x dA = sum x^2 / 2 n_x ds`` (closed forms on arcs and segments);
* the lateral contact between two regions is the length of their common pieces times
  the slab height, with the face orientation from the piece normal;
* the axial contact across the plane between two slabs is the area of the overlay
  region "a below, b above", computed the same way on the union of both slabs' curves.

This replaces the point clouds and alphaShape meshes of the method paper (section 3.1)
for all quantities; meshes are used only for the merged housing solid and exports.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import pandas as pd

from thermal_core.geometry.cutting import cut_pieces
from thermal_core.geometry.rows import unique_rows
from thermal_core.geometry.slab_stack import SlabStack
from thermal_core.geometry.tolerance import tol

__all__ = ["AMBIENT", "Slab", "classify", "curves", "pieces", "analyse", "Arrangement"]

#: Region id of the surroundings.
AMBIENT = 0
_S45 = np.sin(np.pi / 4)


@dataclass
class Slab:
    """Cross-section data of one slab ``y0 <= y < y1`` [m] (arrays over the G groups).

    Attributes
    ----------
    cbox, obox : tuple or None
        Cavity and wall box of the sump ``(k, x0, x1, z0, z1)`` in this slab
        (:mod:`thermal_core.geometry.sump_box`); points inside belong to group ``k``.
    present : bool array (G,)
        Groups whose housing covers the slab.
    rc, ro : float arrays (G,)
        Inner (cavity) and outer housing radius of every present group [m].
    oil_id, seg_id : int arrays (G,)
        Region id of the oil space and of the housing segment of every present group in
        this slab (its zone), -1 where absent.
    w_oil, w_seg : float arrays (G,)
        Power weights of the radial splits [m2].
    iv_group, iv_lo, iv_hi, iv_id : arrays (K,)
        Element regions in the slab: annulus ``iv_lo <= r < iv_hi`` about the axis of group
        ``iv_group`` is region ``iv_id`` [m].
    """

    y0: float
    y1: float
    present: np.ndarray
    rc: np.ndarray
    ro: np.ndarray
    oil_id: np.ndarray
    seg_id: np.ndarray
    w_oil: np.ndarray
    w_seg: np.ndarray
    iv_group: np.ndarray
    iv_lo: np.ndarray
    iv_hi: np.ndarray
    iv_id: np.ndarray
    cbox: tuple | None = None
    obox: tuple | None = None

    @property
    def h(self) -> float:
        return self.y1 - self.y0

    @property
    def boxes(self) -> tuple:
        """The sump's cavity and wall boxes ``(k, x0, x1, z0, z1)`` in this slab."""
        return tuple(b for b in (self.cbox, self.obox) if b is not None)


def classify(slab: Slab | None, centers: np.ndarray, pts: np.ndarray):
    """Regions at points ``pts`` (N, 2) [m] of a slab.

    Returns
    -------
    prim : int array (N,)
        The region: element part if any, else oil space, housing segment or ambient.
    space : int array (N,)
        Oil space, housing segment or ambient, ignoring the elements.
    elem : int array (N, G)
        Element part of every group's axis at the point (-1 if none).
    """
    n, g = len(pts), len(centers)
    if slab is None:
        return (np.full(n, AMBIENT), np.full(n, AMBIENT), np.full((n, g), -1))
    return SlabStack([slab], centers).classify(np.zeros(n, dtype=np.int64), pts)


def curves(slab: Slab | None, centers: np.ndarray, memo: dict | None = None):
    """Circles ``(group, r)`` and lines ``(nx, nz, s)`` bounding the regions of a slab.

    ``memo``: a dict shared by the slabs of one set of ``centers``, which keeps the axis
    distance of every pair of groups and the quantised split line of every pair and pair
    of weights (each computed once, with the same values)."""
    circ: set[tuple[int, float]] = set()
    lines: set[tuple[float, float, float]] = set()
    if slab is None:
        return circ, lines
    from thermal_core.geometry.cells import radical_line

    memo = {} if memo is None else memo
    pres = np.flatnonzero(slab.present).tolist()
    rc, ro = slab.rc.tolist(), slab.ro.tolist()
    for gi in pres:
        circ.add((gi, rc[gi]))
        circ.add((gi, ro[gi]))
    for gi, lo, hi in zip(slab.iv_group.astype(np.int64).tolist(), slab.iv_lo.tolist(),
                          slab.iv_hi.tolist(), strict=True):
        if lo > 0.0:
            circ.add((gi, lo))
        circ.add((gi, hi))
    weights = ((rc, slab.w_oil.tolist()), (ro, slab.w_seg.tolist()))
    for a in range(len(pres)):
        for b in range(a + 1, len(pres)):
            i, j = pres[a], pres[b]
            d = memo.get((i, j))
            if d is None:
                d = memo[(i, j)] = float(np.hypot(*(centers[j] - centers[i])))
            for rr, w in weights:
                if d < rr[i] + rr[j]:
                    key = (i, j, w[i], w[j])
                    line = memo.get(key)
                    if line is None:
                        nrm, s = radical_line(centers[i], centers[j], w[i], w[j])
                        # quantised so that coinciding splits are one line
                        q = tol.quantum
                        line = memo[key] = (round(float(nrm[0]) / q) * q,
                                            round(float(nrm[1]) / q) * q,
                                            round(float(s) / q) * q)
                    lines.add(line)
    for _, x0, x1, z0, z1 in slab.boxes:
        lines.update({(1.0, 0.0, float(x0)), (1.0, 0.0, float(x1)), (0.0, 1.0, float(z0)),
                      (0.0, 1.0, float(z1))})
    return circ, lines


def pieces(centers: np.ndarray, circ, lines, origin: np.ndarray) -> dict[str, np.ndarray]:
    """Cut all curves at their mutual intersections into pieces with exact integrals.

    Returns arrays over the pieces: ``mid`` (P, 2) midpoint, ``n`` (P, 2) unit normal at
    the midpoint (circles: outward, the minus side is inside), ``L`` length, ``G0`` =
    int (p - o).n ds, ``Mx``/``Mz`` = int (x - o_x)^2/2 n_x ds and the z^2 analogue,
    ``zmin``, ``zmax``, ``xmin``, ``xmax`` [m, m2, m3]. Many curve sets at once:
    :func:`~thermal_core.geometry.cutting.cut_pieces`.
    """
    pc = cut_pieces(centers, [(circ, lines)], origin)
    del pc["set"]
    return pc


def orientation(n: np.ndarray) -> np.ndarray:
    """Face orientation of outward normals in the x-z plane: 0 vertical, 1 up, 2 down."""
    return np.where(n[:, 1] > _S45, 1, np.where(n[:, 1] < -_S45, 2, 0))


@dataclass
class Arrangement:
    """Results of :func:`analyse` (region ids as in the slabs; SI units).

    Attributes
    ----------
    space_volume : dict
        Volume of every oil space / housing segment region (elements not removed) [m3].
    space_moments : dict
        ``(int (x - o_x) dV, int y dV, int (z - o_z) dV)`` of these regions [m4].
    elem_space_volume : dict
        Volume of the annulus of element region ``e`` inside space ``s``, ``(e, s)`` [m3]
        (solid fractions not applied).
    space_zmin, space_zmax : dict
        Lowest and highest z of every space region [m].
    lateral : DataFrame
        Pieces of lateral contact: ``a`` (minus side), ``b``, the space (oil space,
        housing segment or ambient, ignoring elements) on each side ``sa``, ``sb``,
        ``area_m2``, ``orient_a``
        (orientation of a's face: 0 vertical, 1 up, 2 down), ``zmin``, ``zmax``,
        ``xmin``, ``xmax``, ``y0``, ``y1``.
    axial : DataFrame
        Axial contacts across slab planes: ``a`` (below), ``b`` (above), ``sa``, ``sb``,
        ``area_m2``,
        ``zmin``, ``zmax``, ``xmin``, ``xmax``, ``y``.
    origin : ndarray
        The origin ``o`` of the moments [m].
    """

    space_volume: dict = field(default_factory=dict)
    space_moments: dict = field(default_factory=dict)
    elem_space_volume: dict = field(default_factory=dict)
    space_zmin: dict = field(default_factory=dict)
    space_zmax: dict = field(default_factory=dict)
    lateral: pd.DataFrame | None = None
    axial: pd.DataFrame | None = None
    origin: np.ndarray | None = None


def _frame(cols: dict[str, np.ndarray]) -> pd.DataFrame:
    """The table of ``cols`` (untyped empty columns when it has no rows)."""
    if len(next(iter(cols.values()))) == 0:
        return pd.DataFrame(columns=list(cols))
    return pd.DataFrame(cols)


def region_codes(table_m: np.ndarray, table_p: np.ndarray):
    """Unique rows of both sides' tables and the row index of each piece's two sides."""
    uniq, inv = unique_rows(np.vstack([table_m, table_p]))
    return uniq, inv[:len(table_m)], inv[len(table_m):]


def region_sums(code_m, code_p, ncode: int, values):
    """Green sums per region code: + for the minus side, - for the plus side."""
    diff = code_m != code_p
    out = []
    for v in values:
        s = np.bincount(code_m[diff], v[diff], minlength=ncode)
        s -= np.bincount(code_p[diff], v[diff], minlength=ncode)
        out.append(s)
    return out


def accumulate_first_seen(keys: np.ndarray, values) -> tuple[np.ndarray, list]:
    """Sums of ``values`` per key, in the order of the keys' first appearance, each sum
    accumulated in input order (as a dict updated entry by entry)."""
    uk, first, inv = np.unique(keys, return_index=True, return_inverse=True)
    order = np.argsort(first, kind="stable")
    sums = [np.bincount(inv.ravel(), v, minlength=len(uk))[order] for v in values]
    return uk[order], sums


def _add_slab_regions(res: Arrangement, uniq, area, mx, mz, h, ym) -> None:
    """Volumes, moments and element-in-space volumes of the slabs' region codes ``uniq``
    (job, prim, space, elements...), in the order of the slabs and their codes."""
    keep = ~(np.abs(area) < tol.area)
    u, a, hk = uniq[keep], area[keep], h[uniq[keep, 0]]
    ah = a * hk
    s = u[:, 2]
    sp = s != AMBIENT
    keys, (vol, m0, m1, m2) = accumulate_first_seen(s[sp], (ah[sp], mx[keep][sp] * hk[sp],
                                                  ah[sp] * ym[u[sp, 0]], mz[keep][sp] * hk[sp]))
    for t, k in enumerate(keys.tolist()):
        res.space_volume[k] = vol[t]
        res.space_moments[k] = (m0[t], m1[t], m2[t])
    e = u[:, 3:]
    has = (e >= 0).ravel()
    es = np.column_stack([e.ravel(), np.repeat(s, e.shape[1])])[has]
    if len(es) == 0:
        return
    rows, inv = unique_rows(es)
    keys, (ev,) = accumulate_first_seen(inv, (np.repeat(ah, e.shape[1])[has],))
    for t, (ei, si) in enumerate(rows[keys].tolist()):
        res.elem_space_volume[(ei, si)] = ev[t]


def _add_space_extents(res: Arrangement, job, space_m, space_p, zmin, zmax) -> None:
    """Lowest and highest points of the space regions, in the order of the slabs and,
    per slab, the minus sides before the plus sides."""
    dsp = space_m != space_p
    side = np.concatenate([np.zeros(dsp.sum(), dtype=np.int64),
                           np.ones(dsp.sum(), dtype=np.int64)])
    order = np.argsort(np.concatenate([job[dsp], job[dsp]]) * 2 + side, kind="stable")
    s = np.concatenate([space_m[dsp], space_p[dsp]])[order]
    z0 = np.concatenate([zmin[dsp], zmin[dsp]])[order]
    z1 = np.concatenate([zmax[dsp], zmax[dsp]])[order]
    sp = s != AMBIENT
    uk, first, inv = np.unique(s[sp], return_index=True, return_inverse=True)
    lo, hi = np.full(len(uk), np.inf), np.full(len(uk), -np.inf)
    np.minimum.at(lo, inv.ravel(), z0[sp])
    np.maximum.at(hi, inv.ravel(), z1[sp])
    for t in np.argsort(first, kind="stable"):
        res.space_zmin[int(uk[t])], res.space_zmax[int(uk[t])] = lo[t], hi[t]


def _slabs(res: Arrangement, slabs: list[Slab], pc: dict, jp, job, cls) -> dict:
    """Add all slabs' regions to ``res``; the columns of their lateral contact pieces.

    ``cls`` is ``(prim, space, elem)`` of the minus and the plus probes of the pieces
    ``jp`` of the slabs ``job``."""
    (prim_m, space_m, elem_m), (prim_p, space_p, elem_p) = cls
    uniq, cm, cp = region_codes(np.column_stack([job, prim_m, space_m, elem_m]),
                          np.column_stack([job, prim_p, space_p, elem_p]))
    area, mx, mz = region_sums(cm, cp, len(uniq),
                                (0.5 * pc["G0"][jp], pc["Mx"][jp], pc["Mz"][jp]))
    y0 = np.array([s.y0 for s in slabs], dtype=float)
    y1 = np.array([s.y1 for s in slabs], dtype=float)
    h = np.array([s.h for s in slabs], dtype=float)
    _add_slab_regions(res, uniq, area, mx, mz, h, 0.5 * (y0 + y1))
    _add_space_extents(res, job, space_m, space_p, pc["zmin"][jp], pc["zmax"][jp])
    dp = prim_m != prim_p
    sel, j = jp[dp], job[dp]
    return {
        "a": prim_m[dp], "b": prim_p[dp], "sa": space_m[dp], "sb": space_p[dp],
        "area_m2": pc["L"][sel] * h[j], "orient_a": orientation(pc["n"][sel]),
        "zmin": pc["zmin"][sel], "zmax": pc["zmax"][sel],
        "xmin": pc["xmin"][sel], "xmax": pc["xmax"][sel], "y0": y0[j], "y1": y1[j]}


def _extents(ncode: int, cm, cp, pc: dict, jp) -> tuple[np.ndarray, ...]:
    """(zmin, zmax, xmin, xmax) of every overlay region code [m]."""
    diff = cm != cp
    out = []
    for key, init, fn in (("zmin", np.inf, np.minimum), ("zmax", -np.inf, np.maximum),
                          ("xmin", np.inf, np.minimum), ("xmax", -np.inf, np.maximum)):
        v = np.full(ncode, init)
        for side in (cm[diff], cp[diff]):
            fn.at(v, side, pc[key][jp][diff])
        out.append(v)
    return tuple(out)


def _planes(slabs: list[Slab], pc: dict, jp, job, cls) -> dict:
    """Axial contacts across the slab planes (plane ``i`` between slabs ``i - 1`` and
    ``i``, the two ends included) as columns.

    ``cls`` is ``(prim, space)`` below and above the plane at the minus and the plus
    probes of the pieces ``jp`` of the planes ``job``."""
    (pa_m, sa_m, pb_m, sb_m), (pa_p, sa_p, pb_p, sb_p) = cls
    uniq, cm, cp = region_codes(np.column_stack([job, pa_m, pb_m, sa_m, sb_m]),
                          np.column_stack([job, pa_p, pb_p, sa_p, sb_p]))
    (area,) = region_sums(cm, cp, len(uniq), (0.5 * pc["G0"][jp],))
    codes = np.flatnonzero((np.abs(area) > tol.area) & (uniq[:, 1] != uniq[:, 2]))
    z0, z1, x0, x1 = _extents(len(uniq), cm, cp, pc, jp)
    y = np.array([s.y0 for s in slabs] + [slabs[-1].y1], dtype=float)
    u = uniq[codes]
    return {
        "a": u[:, 1], "b": u[:, 2], "sa": u[:, 3], "sb": u[:, 4], "area_m2": area[codes],
        "zmin": z0[codes], "zmax": z1[codes], "xmin": x0[codes], "xmax": x1[codes],
        "y": y[u[:, 0]]}


def _curve_sets(slabs: list[Slab], centers) -> tuple[list, np.ndarray]:
    """The distinct curve sets of the slabs and of the slab planes (the union of the two
    slabs' curves; the ends have the one slab's) and the set index of every job (the
    slabs, then the planes)."""
    memo: dict = {}
    per_slab = [curves(s, centers, memo) for s in slabs]
    ends = [(set(), set())]
    below, above = ends + per_slab, per_slab + ends
    jobs = per_slab + [(a[0] | b[0], a[1] | b[1]) for a, b in zip(below, above, strict=True)]
    index: dict = {}
    sets, job_set = [], []
    for c, v in jobs:
        key = (frozenset(c), frozenset(v))
        if key not in index:
            index[key] = len(sets)
            sets.append((c, v))
        job_set.append(index[key])
    return sets, np.array(job_set, dtype=np.int64)


def analyse(slabs: list[Slab], centers: np.ndarray) -> Arrangement:
    """Volumes, moments, contacts of all regions of a list of contiguous slabs.

    All slabs and slab planes are handled at once: the pieces of every distinct curve
    set (:func:`~thermal_core.geometry.cutting.cut_pieces`), one classification of the
    probe points of every distinct (curve set, slab) pair
    (:class:`~thermal_core.geometry.slab_stack.SlabStack`) and one table of region codes
    per kind, keyed by the slab or plane index."""
    centers = np.asarray(centers, dtype=float)
    origin = centers.mean(axis=0)
    res = Arrangement(origin=origin)
    ns = len(slabs)
    sets, job_set = _curve_sets(slabs, centers)
    pc = cut_pieces(centers, sets, origin)
    stack = SlabStack(slabs, centers)
    planes = np.arange(ns + 1)
    below = np.where(planes > 0, planes - 1, stack.none)
    above = np.where(planes < ns, planes, stack.none)
    jp, req, m, p = stack.classify_pieces(
        pc, np.concatenate([job_set[:ns], job_set[ns:], job_set[ns:]]),
        np.concatenate([np.arange(ns), below, above]))
    first = np.searchsorted(req, [ns, 2 * ns + 1])  # slabs | planes below | planes above
    s, lo, hi = np.split(np.arange(len(req)), first)
    lat = _slabs(res, slabs, pc, jp[s], req[s], [tuple(a[s] for a in m), tuple(a[s] for a in p)])
    ax = _planes(slabs, pc, jp[lo], req[lo] - ns, [
        (side[0][lo], side[1][lo], side[0][hi], side[1][hi]) for side in (m, p)])
    res.lateral = _frame(lat)
    res.axial = _frame(ax)
    return res
