"""All slabs of a gearbox as stacked arrays, with one classifier for points of any slab.

:class:`SlabStack` holds the per-group arrays of every
:class:`~thermal_core.geometry.arrangement.Slab` as rows of ``(S + 1, G)`` arrays (the last
row is "no slab": everything there is ambient) and the element intervals padded to
``(S + 1, K)``. :meth:`SlabStack.classify` names the regions at points that each carry
their slab index, with the same rules (and the same floating-point values) as
:func:`~thermal_core.geometry.arrangement.classify` on one slab.
"""

from __future__ import annotations

import numpy as np

__all__ = ["SlabStack"]

#: Region id of the surroundings (as in :mod:`thermal_core.geometry.arrangement`).
_AMBIENT = 0


def _boxes(slabs: list, attr: str) -> tuple[np.ndarray, np.ndarray]:
    """Group ``k`` (-1: none) and rectangle ``(x0, x1, z0, z1)`` (NaN: none) of a box."""
    k = np.full(len(slabs) + 1, -1, dtype=np.int64)
    rect = np.full((len(slabs) + 1, 4), np.nan)
    for i, s in enumerate(slabs):
        box = getattr(s, attr)
        if box is not None:
            k[i] = int(box[0])
            rect[i] = box[1:]
    return k, rect


class SlabStack:
    """The slabs ``slabs`` (index ``0 .. S - 1``; ``S`` is no slab) over axes ``centers``."""

    def __init__(self, slabs: list, centers: np.ndarray):
        g = len(centers)
        self.centers = np.asarray(centers, dtype=float)
        self.none = len(slabs)

        def stack(attr, fill, dtype):
            rows = [getattr(s, attr) for s in slabs] + [np.full(g, fill, dtype=dtype)]
            return np.array(rows, dtype=dtype).reshape(-1, g)

        self.present = stack("present", False, bool)
        self.rc, self.ro = stack("rc", 0.0, float), stack("ro", 0.0, float)
        self.oil_id, self.seg_id = stack("oil_id", -1, np.int64), stack("seg_id", -1, np.int64)
        self.w_oil, self.w_seg = stack("w_oil", 0.0, float), stack("w_seg", 0.0, float)
        nk = max([len(s.iv_id) for s in slabs], default=0)
        self.iv_group = np.zeros((len(slabs) + 1, nk), dtype=np.int64)
        self.iv_lo = np.full((len(slabs) + 1, nk), np.inf)
        self.iv_hi = np.full((len(slabs) + 1, nk), -np.inf)
        self.iv_id = np.full((len(slabs) + 1, nk), -1, dtype=np.int64)
        for i, s in enumerate(slabs):
            m = len(s.iv_id)
            self.iv_group[i, :m], self.iv_id[i, :m] = s.iv_group, s.iv_id
            self.iv_lo[i, :m], self.iv_hi[i, :m] = s.iv_lo, s.iv_hi
        self.cbox_k, self.cbox = _boxes(slabs, "cbox")
        self.obox_k, self.obox = _boxes(slabs, "obox")

    def _force_box(self, mask, k, rect, pts):
        """Points inside a sump box belong to its group ``k`` only."""
        inb = ((pts[:, 0] > rect[:, 0]) & (pts[:, 0] < rect[:, 1])
               & (pts[:, 1] > rect[:, 2]) & (pts[:, 1] < rect[:, 3]))
        own = np.arange(mask.shape[1])[None, :] == k[:, None]
        return np.where(inb[:, None], own, mask)

    def _elements(self, si, d):
        """Element part of every group's axis at the points (-1 if none): a later
        interval of the slab overwrites an earlier one, as in the slab's own loop."""
        n, g = d.shape
        elem = np.full((n, g), -1, dtype=np.int64)
        rows = np.arange(n)
        for k in range(self.iv_id.shape[1]):
            grp = self.iv_group[si, k]
            dk = d[rows, grp]
            hit = (dk >= self.iv_lo[si, k]) & (dk < self.iv_hi[si, k])
            elem[rows[hit], grp[hit]] = self.iv_id[si, k][hit]
        return elem

    def classify(self, si: np.ndarray, pts: np.ndarray):
        """Regions at points ``pts`` (N, 2) [m] of slabs ``si`` (N,): ``(prim, space,
        elem)`` as :func:`~thermal_core.geometry.arrangement.classify` returns them."""
        c = self.centers
        dx = pts[:, 0, None] - c[None, :, 0]
        dz = pts[:, 1, None] - c[None, :, 1]
        d2 = dx * dx + dz * dz
        d = np.sqrt(d2)
        pres = self.present[si]
        in_c = self._force_box(pres & (d < self.rc[si]), self.cbox_k[si], self.cbox[si], pts)
        in_o = self._force_box(pres & (d < self.ro[si]), self.obox_k[si], self.obox[si], pts)
        go = np.argmin(np.where(in_c, d2 - self.w_oil[si], np.inf), axis=1)
        gs = np.argmin(np.where(in_o, d2 - self.w_seg[si], np.inf), axis=1)
        space = np.where(in_c.any(axis=1), self.oil_id[si, go],
                         np.where(in_o.any(axis=1), self.seg_id[si, gs], _AMBIENT))
        elem = self._elements(si, d)
        prim = space.copy()
        for gi in range(len(c) - 1, -1, -1):
            prim = np.where(elem[:, gi] >= 0, elem[:, gi], prim)
        return prim, space, elem
