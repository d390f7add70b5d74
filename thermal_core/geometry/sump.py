"""The oil sump at rest: oil level for an oil volume, immersion of the gears.

At rest the oil fills the free inner space (cavity minus the solid of the elements,
including the gaps between teeth and between rolling elements) from its lowest point
up to a horizontal level ``z``. The free volume below ``z`` is

    V(z) = sum_slabs h_k * int_{z_min}^{z} w_k(z') dz'

with the free width ``w_k`` of slab ``k`` at height ``z'``: the length of the union of
the horizontal chords of the groups' cavity discs minus the solid chords of the element
annuli (times their solid fractions). ``w`` is evaluated on
:attr:`~thermal_core.geometry.tolerance.Tolerance.level_samples` heights and integrated
with the trapezoidal rule; the table is scaled to the exact free volume of the
arrangement (a correction of order 1e-3). :meth:`OilSump.oil_level_z` inverts it.

The immersion depth of a gear is the oil level minus the lowest point of its tip
circle, clipped to ``[0, d_a]``; it feeds the churning losses. The oil volume of each
oil space at that level is computed exactly on the planar arrangement with the level as
an extra cutting line (:meth:`OilSump.space_oil_volumes`).
"""

from __future__ import annotations

import numpy as np

from thermal_core.geometry.arrangement import (
    accumulate_first_seen,
    curves,
    region_codes,
    region_sums,
)
from thermal_core.geometry.cutting import cut_pieces
from thermal_core.geometry.errors import GeometryError
from thermal_core.geometry.slab_stack import SlabStack, probes
from thermal_core.geometry.tolerance import tol

__all__ = ["OilSump", "free_width", "free_widths", "free_volume_below", "union_length",
           "gear_immersion"]


def gear_immersion(level, tip_bottom, tip_diameter):
    """Immersion depth of a gear's tip circle below an oil level [m]: the one immersion rule.

    ``level - tip_bottom`` clipped to ``[0, tip_diameter]``; every argument may be an array
    (broadcast). Used for the sump at rest (:meth:`OilSump.immersion`, level and tip bottom
    as heights) and for the oil in the chambers at every step
    (:func:`thermal_core.oil_state.oil_state`, heights above the chamber floor).

    >>> round(float(gear_immersion(0.05, 0.02, 0.2)), 12)
    0.03
    """
    return np.clip(level - tip_bottom, 0.0, tip_diameter)



def union_length(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Length of the union of intervals ``[a_j, b_j]`` per row (invalid: a > b) [m].

    Parameters
    ----------
    a, b : ndarray (N, J)
        Interval starts and ends [m].
    """
    a = np.where(a <= b, a, np.inf)
    order = np.argsort(a, axis=1)
    a = np.take_along_axis(a, order, axis=1)
    b = np.take_along_axis(b, order, axis=1)
    total = np.zeros(a.shape[0])
    end = np.full(a.shape[0], -np.inf)
    for j in range(a.shape[1]):
        valid = np.isfinite(a[:, j])
        start = np.maximum(a[:, j], end)
        total += np.where(valid, np.maximum(b[:, j] - start, 0.0), 0.0)
        end = np.where(valid, np.maximum(end, b[:, j]), end)
    return total


def _chord(r, dz):
    return 2.0 * np.sqrt(np.maximum(r * r - dz * dz, 0.0))


def free_width(z: np.ndarray, discs: np.ndarray, annuli: np.ndarray,
               box=None) -> np.ndarray:
    """Free horizontal width at heights ``z`` of one slab [m].

    Parameters
    ----------
    z : ndarray (N,)
        Heights [m].
    discs : ndarray (G, 3)
        Cavity discs ``(x, z, r)`` of the present groups [m].
    annuli : ndarray (K, 5)
        Element annuli ``(x, z, r_in, r_out, fill)`` inside the cavity [m, -].
    box : tuple, optional
        The sump's cavity box ``(k, x0, x1, z0, z1)`` in this slab [m].
    """
    w = _disc_union(z, discs, box)
    if len(annuli):
        w = w - _annulus_solid(z, annuli).sum(axis=1)
    return np.maximum(w, 0.0)


def _disc_union(z: np.ndarray, discs: np.ndarray, box=None) -> np.ndarray:
    """Length of the union of the chords of the cavity discs (G, 3) and of the box
    ``(k, x0, x1, z0, z1)`` at heights ``z`` (N,) [m]: :func:`free_width` without the
    element annuli."""
    dz = z[:, None] - discs[None, :, 1]
    hw = np.sqrt(np.maximum(discs[None, :, 2] ** 2 - dz * dz, 0.0))
    inside = np.abs(dz) < discs[None, :, 2]
    a = np.where(inside, discs[None, :, 0] - hw, np.inf)
    b = np.where(inside, discs[None, :, 0] + hw, -np.inf)
    if box is not None:
        _, x0, x1, z0, z1 = box
        inb = ((z > z0) & (z < z1))[:, None]
        a = np.hstack([a, np.where(inb, x0, np.inf)])
        b = np.hstack([b, np.where(inb, x1, -np.inf)])
    return union_length(a, b)


def _annulus_solid(z: np.ndarray, annuli: np.ndarray) -> np.ndarray:
    """Solid width (N, K) of every element annulus ``(x, z, r_in, r_out, fill)`` at heights
    ``z`` (N,): its fill times the difference of its outer and inner chords [m]."""
    dze = z[:, None] - annuli[None, :, 1]
    chords = _chord(annuli[None, :, 3], dze) - _chord(annuli[None, :, 2], dze)
    return annuli[None, :, 4] * chords


def _layouts(slabs: list, centers: np.ndarray, fills: dict):
    """The cavity discs ``(x, z, r)`` of the present groups, the element annuli ``(x, z,
    r_in, r_out, fill)`` of the present groups' intervals and the cavity box ``(x0, x1, z0,
    z1)`` of every slab with a present group (:func:`free_width`'s arguments), stacked for
    :func:`~thermal_core.geometry.compiled.free_width_kernel`: ``(slab indices, disc
    offsets, discs (D, 3), annulus offsets, annuli (A, 5), boxes (S, 4))`` (NaN rows: no
    box)."""
    cx, cz = centers[:, 0].tolist(), centers[:, 1].tolist()
    live, discs, ann, boxes, nd, na = [], [], [], [], [0], [0]
    for i, s in enumerate(slabs):
        present = s.present.tolist()
        pres = [g for g, p in enumerate(present) if p]
        if not pres:
            continue
        rc = s.rc.tolist()
        discs += [(cx[g], cz[g], rc[g]) for g in pres]
        ann += [(cx[g], cz[g], lo, hi, fills[int(k)]) for g, lo, hi, k in zip(
            s.iv_group.astype(np.int64).tolist(), s.iv_lo.tolist(), s.iv_hi.tolist(),
            s.iv_id.tolist(), strict=True) if present[g]]
        boxes.append((np.nan,) * 4 if s.cbox is None else tuple(s.cbox[1:]))
        live.append(i)
        nd.append(len(discs))
        na.append(len(ann))
    return (live, np.array(nd, dtype=np.int64), np.array(discs, dtype=float).reshape(-1, 3),
            np.array(na, dtype=np.int64), np.array(ann, dtype=float).reshape(-1, 5),
            np.array(boxes, dtype=float).reshape(-1, 4))


def free_widths(z: np.ndarray, slabs: list, centers: np.ndarray,
                fills: dict) -> dict[int, np.ndarray]:
    """:func:`free_width` at heights ``z`` (N,) of every slab with a present group, by slab
    index [m].

    One compiled loop over the distinct slab layouts (equal discs, annuli and box: the same
    widths) and the heights (:func:`~thermal_core.geometry.compiled.free_width_kernel`),
    the same operations on the same numbers as :func:`free_width` of each slab alone; at a
    height where two chords of a slab start at the same point (whose order ``np.argsort``
    leaves open) the width is :func:`free_width`'s."""
    from thermal_core.geometry.compiled import free_width_kernel

    z = np.ascontiguousarray(z, dtype=float)
    live, *lay = _layouts(slabs, np.asarray(centers, dtype=float), fills)
    unique_of, (nd, discs, na, ann, boxes) = _distinct_layouts(*lay)
    width, tie = free_width_kernel(z, nd, discs, na, ann, boxes)
    for t in np.flatnonzero(tie.any(axis=1)).tolist():
        rows = np.flatnonzero(tie[t])
        box = None if np.isnan(boxes[t, 0]) else (0, *boxes[t])
        width[t, rows] = free_width(z[rows], discs[nd[t]:nd[t + 1]], ann[na[t]:na[t + 1]], box)
    return {i: width[u] for i, u in zip(live, unique_of, strict=True)}


def _distinct_layouts(nd, discs, na, ann, boxes):
    """The distinct slab layouts of :func:`_layouts` (equal bytes of discs, annuli and box:
    the same widths), stacked the same way, and the distinct layout of every slab."""
    first: dict[tuple, int] = {}
    unique_of, reps = [], []
    for t in range(len(boxes)):
        key = (discs[nd[t]:nd[t + 1]].tobytes(), ann[na[t]:na[t + 1]].tobytes(),
               boxes[t].tobytes())
        if key not in first:
            first[key] = len(reps)
            reps.append(t)
        unique_of.append(first[key])
    di = [np.arange(nd[t], nd[t + 1]) for t in reps]
    ai = [np.arange(na[t], na[t + 1]) for t in reps]
    cat = (np.concatenate(di) if di else np.zeros(0, dtype=np.int64),
           np.concatenate(ai) if ai else np.zeros(0, dtype=np.int64))
    offsets = [np.concatenate([[0], np.cumsum([len(i) for i in ix])]).astype(np.int64)
               for ix in (di, ai)]
    return unique_of, (offsets[0], discs[cat[0]], offsets[1], ann[cat[1]], boxes[reps])


def _level_grid(slabs, centers: np.ndarray) -> tuple[float, float, np.ndarray]:
    """Lowest and highest point of the cavity and the heights of the level table [m]."""
    zlo, zhi = np.inf, -np.inf
    cz = centers[:, 1].tolist()
    for s in slabs:
        rc = s.rc.tolist()
        for gi, p in enumerate(s.present.tolist()):
            if p:
                zlo = min(zlo, cz[gi] - rc[gi])
                zhi = max(zhi, cz[gi] + rc[gi])
        if s.cbox is not None:
            zlo = min(zlo, s.cbox[3])
    return float(zlo), float(zhi), np.linspace(zlo, zhi, tol.level_samples)


def _volume_table(z: np.ndarray, slabs, centers: np.ndarray, fills: dict) -> np.ndarray:
    """Free volume below each height of ``z`` (trapezoidal rule, not scaled) [m3]."""
    dvdz = np.zeros_like(z)
    widths = free_widths(z, slabs, centers, fills)
    for i, s in enumerate(slabs):
        if i in widths:
            dvdz += s.h * widths[i]
    return np.concatenate([[0.0], np.cumsum(0.5 * (dvdz[1:] + dvdz[:-1]) * np.diff(z))])


def free_volume_below(slabs, centers, fills: dict, z: float) -> float:
    """``OilSump(slabs, centers, fills, None, set()).free_volume_below(z)`` [m3]: the level
    table is evaluated only up to the second height above ``z`` (each entry depends on the
    heights below it only)."""
    centers = np.asarray(centers, dtype=float)
    grid = _level_grid(slabs, centers)[2]
    n = min(int(np.searchsorted(grid, z, side="right")) + 2, len(grid))
    return float(np.interp(z, grid[:n], _volume_table(grid[:n], slabs, centers, fills)))


class OilSump:
    """Oil level and oil per space at rest for the slabs of a gearbox.

    Parameters
    ----------
    slabs : list of Slab
        The slabs of :func:`thermal_core.geometry.regions.build_slabs`.
    centers : ndarray (G, 2)
        Group axes [m].
    fills : dict
        Solid fraction of every element region id [-].
    free_volume : float or None
        Exact free inner volume [m3] (the table is scaled to it; None: not scaled, the
        trapezoidal integral as it is).
    oil_ids : set of int
        Region ids of the oil spaces.
    """

    def __init__(self, slabs, centers, fills: dict[int, float], free_volume: float,
                 oil_ids: set[int]):
        self.slabs = slabs
        self.oil_ids = set(oil_ids)
        self._cache: dict[float, dict[int, float]] = {}
        self.centers = np.asarray(centers, dtype=float)
        self.fills = fills
        self.free_volume = free_volume
        self.z_bottom, self.z_top, z = _level_grid(slabs, self.centers)
        v = _volume_table(z, slabs, self.centers, fills)
        if free_volume is None:
            free_volume = self.free_volume = float(v[-1])
        elif v[-1] > 0.0:
            v *= free_volume / v[-1]
        self.z_table, self.v_table = z, v

    def free_volume_below(self, z: float) -> float:
        """Free inner volume below height ``z`` [m3]."""
        return float(np.interp(z, self.z_table, self.v_table))

    def oil_level_z(self, oil_volume: float) -> float:
        """Height of the oil level at rest for an oil volume [m3] -> [m].

        Raises
        ------
        GeometryError
            If the oil volume exceeds the free inner volume.
        """
        if oil_volume > self.free_volume * (1.0 + tol.rel):
            raise GeometryError(f"oil volume {oil_volume*1e3:.4g} dm3 exceeds the free inner "
                                f"volume of the housing {self.free_volume*1e3:.4g} dm3")
        if oil_volume <= 0.0:
            return self.z_bottom
        v, z = self.v_table, self.z_table
        k = int(np.searchsorted(v, oil_volume, side="left"))
        k = min(max(k, 1), len(v) - 1)
        dv = v[k] - v[k - 1]
        f = (oil_volume - v[k - 1]) / dv if dv > 0 else 0.0
        return float(z[k - 1] + f * (z[k] - z[k - 1]))

    @staticmethod
    def immersion(level: float, z_axis: float, r_tip: float) -> float:
        """Immersion depth of a tip circle (axis height, tip radius [m]) below a level [m]."""
        return float(gear_immersion(level, z_axis - r_tip, 2.0 * r_tip))

    def space_oil_volumes(self, oil_volume: float) -> dict[int, float]:
        """Oil volume [m3] in every oil-space region id at rest for an oil volume [m3]."""
        key = float(oil_volume)
        if key not in self._cache:
            self._cache[key] = self._space_oil_volumes(key)
        return dict(self._cache[key])

    def _space_oil_volumes(self, oil_volume: float) -> dict[int, float]:
        level = self.oil_level_z(oil_volume)
        out = self._oil_below(level)
        total = sum(v for v in out.values() if v > 0)
        if total > 0.0:
            out = {k: max(v, 0.0) * oil_volume / total for k, v in out.items()}
        return out

    def _oil_below(self, level: float) -> dict[int, float]:
        """Free volume below ``level`` of every oil space [m3] (exact, on the arrangement of
        every slab's curves and the level line), summed slab by slab."""
        c = self.centers
        live = [i for i, s in enumerate(self.slabs) if s.present.any()]
        if not live:
            return {}
        sets, index, slab_set, memo = [], {}, [], {}
        for i in live:
            circ, lines = curves(self.slabs[i], c, memo)
            lines = set(lines) | {(0.0, 1.0, level)}
            key = (frozenset(circ), frozenset(lines))
            if key not in index:
                index[key] = len(sets)
                sets.append((circ, lines))
            slab_set.append(index[key])
        pc = cut_pieces(c, sets, c.mean(axis=0))
        stack = SlabStack(self.slabs, c)
        jp, job, m, p = stack.classify_pieces(pc, np.array(slab_set), np.array(live))
        sides = [np.column_stack([job, space, elem, probe[:, 1] < level])
                 for (_, space, elem), probe in zip((m, p), probes(pc, jp), strict=True)]
        uniq, cm, cp = region_codes(*sides)
        (area,) = region_sums(cm, cp, len(uniq), (0.5 * pc["G0"][jp],))
        sp = uniq[:, 1]
        keep = (uniq[:, -1] != 0) & np.isin(sp, list(self.oil_ids)) & ~(np.abs(area) < tol.area)
        e = uniq[keep, 2:-1]
        fill = np.array([self.fills.get(int(i), 0.0) for i in range(int(e.max(initial=-1)) + 1)]
                        + [0.0])
        solid = np.zeros(len(e))
        for col in e.T:  # in column order, as a sum over the parts
            solid = solid + fill[col]  # index -1: the trailing 0.0 (no part)
        h = np.array([self.slabs[i].h for i in live])[uniq[keep, 0]]
        keys, (vol,) = accumulate_first_seen(sp[keep], ((1.0 - solid) * area[keep] * h,))
        return dict(zip(keys.tolist(), vol, strict=True))
