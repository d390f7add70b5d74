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

from thermal_core.geometry.tolerance import tol

__all__ = ["SlabStack", "piece_ranges", "probes"]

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


def piece_ranges(pset: np.ndarray, job_set: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Piece indices of every job (the pieces of its curve set) and their job index."""
    start = np.searchsorted(pset, np.arange(job_set.max(initial=-1) + 2))
    cnt = (start[1:] - start[:-1])[job_set]
    job = np.repeat(np.arange(len(job_set)), cnt)
    off = np.repeat(start[job_set] - (np.cumsum(cnt) - cnt), cnt)
    return off + np.arange(len(job)), job


def probes(pc: dict, jp: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Probe points just on the minus and the plus side of the pieces ``jp``."""
    eps = tol.probe
    mid, n = pc["mid"][jp], pc["n"][jp]
    return mid - eps * n, mid + eps * n


class SlabStack:
    """The slabs ``slabs`` (index ``0 .. S - 1``; ``S`` is no slab) over axes ``centers``.

    The per-group arrays are stored as ``(G, S + 1)`` and the points are classified in
    ``(G, N)`` arrays (long inner loops over the points); the element intervals as
    ``(K, S + 1)``.
    """

    def __init__(self, slabs: list, centers: np.ndarray):
        g = len(centers)
        self.centers = np.asarray(centers, dtype=float)
        self.none = len(slabs)

        def stack(attr, fill, dtype):
            rows = [getattr(s, attr) for s in slabs] + [np.full(g, fill, dtype=dtype)]
            return np.ascontiguousarray(np.array(rows, dtype=dtype).reshape(-1, g).T)

        self.present = stack("present", False, bool)
        self.rc, self.ro = stack("rc", 0.0, float), stack("ro", 0.0, float)
        self.oil_id, self.seg_id = stack("oil_id", -1, np.int64), stack("seg_id", -1, np.int64)
        self.w_oil, self.w_seg = stack("w_oil", 0.0, float), stack("w_seg", 0.0, float)
        nk = max([len(s.iv_id) for s in slabs], default=0)
        self.iv_group = np.zeros((nk, len(slabs) + 1), dtype=np.int64)
        self.iv_lo = np.full((nk, len(slabs) + 1), np.inf)
        self.iv_hi = np.full((nk, len(slabs) + 1), -np.inf)
        self.iv_id = np.full((nk, len(slabs) + 1), -1, dtype=np.int64)
        for i, s in enumerate(slabs):
            m = len(s.iv_id)
            self.iv_group[:m, i], self.iv_id[:m, i] = s.iv_group, s.iv_id
            self.iv_lo[:m, i], self.iv_hi[:m, i] = s.iv_lo, s.iv_hi
        self.iv_count = np.array([len(s.iv_id) for s in slabs] + [0], dtype=np.int64)
        self.cbox_k, self.cbox = _boxes(slabs, "cbox")
        self.obox_k, self.obox = _boxes(slabs, "obox")

    @staticmethod
    def _force_box(mask, k_all, rect_all, si, pts):
        """Points inside a sump box belong to its group ``k`` only (``mask`` (G, N), in
        place)."""
        idx = np.flatnonzero(np.take(k_all, si) >= 0)
        if len(idx) == 0:
            return mask
        rect, p = rect_all[si[idx]], pts[idx]
        inb = ((p[:, 0] > rect[:, 0]) & (p[:, 0] < rect[:, 1])
               & (p[:, 1] > rect[:, 2]) & (p[:, 1] < rect[:, 3]))
        idx = idx[inb]
        mask[:, idx] = np.arange(mask.shape[0])[:, None] == k_all[si[idx]][None, :]
        return mask

    def _elements(self, si, d):
        """Element part of every group's axis at the points, ``(G, N)`` (-1 if none): a
        later interval of the slab overwrites an earlier one, as in the slab's own loop."""
        g, n = d.shape
        elem = np.full((g, n), -1, dtype=np.int64)
        flat, dflat = elem.reshape(-1), d.reshape(-1)
        rows = np.arange(n)
        count = np.take(self.iv_count, si)
        for k in range(self.iv_id.shape[0]):
            rows = rows[np.take(count, rows) > k]  # points whose slab has interval k
            sk = np.take(si, rows)
            at = np.take(self.iv_group[k], sk) * n + rows
            dk = np.take(dflat, at)
            hit = (dk >= np.take(self.iv_lo[k], sk)) & (dk < np.take(self.iv_hi[k], sk))
            flat[at[hit]] = np.take(self.iv_id[k], sk[hit])
        return elem

    @staticmethod
    def _argmin(v):
        """``np.argmin(v, axis=0)`` of a ``(G, N)`` array without NaN (first minimum)."""
        best, low = np.zeros(v.shape[1], dtype=np.int64), v[0]
        for gi in range(1, len(v)):
            better = v[gi] < low
            best = np.where(better, gi, best)
            low = np.where(better, v[gi], low)
        return best

    def classify(self, si: np.ndarray, pts: np.ndarray):
        """Regions at points ``pts`` (N, 2) [m] of slabs ``si`` (N,): ``(prim, space,
        elem)`` as :func:`~thermal_core.geometry.arrangement.classify` returns them.

        One compiled loop over the points
        (:func:`~thermal_core.geometry.compiled.classify_kernel`), the same values as
        :meth:`classify_numpy`."""
        from thermal_core.geometry.compiled import classify_kernel

        pts = np.asarray(pts, dtype=float)
        return classify_kernel(
            np.ascontiguousarray(self.centers[:, 0]), np.ascontiguousarray(self.centers[:, 1]),
            np.ascontiguousarray(pts[:, 0]), np.ascontiguousarray(pts[:, 1]),
            np.ascontiguousarray(si, dtype=np.int64), self.present, self.rc, self.ro,
            self.w_oil, self.w_seg, self.oil_id, self.seg_id, self.iv_group, self.iv_lo,
            self.iv_hi, self.iv_id, self.iv_count, self.cbox_k, self.cbox, self.obox_k,
            self.obox)

    def classify_numpy(self, si: np.ndarray, pts: np.ndarray):
        """:meth:`classify` with ``(G, N)`` array expressions (the reference of the
        compiled loop)."""
        c = self.centers
        n = len(si)
        dx = pts[:, 0][None, :] - c[:, 0, None]
        dz = pts[:, 1][None, :] - c[:, 1, None]
        d2 = dx * dx + dz * dz
        d = np.sqrt(d2)
        pres = np.take(self.present, si, axis=1)
        in_c = self._force_box(pres & (d < np.take(self.rc, si, axis=1)), self.cbox_k,
                               self.cbox, si, pts)
        in_o = self._force_box(pres & (d < np.take(self.ro, si, axis=1)), self.obox_k,
                               self.obox, si, pts)
        go = self._argmin(np.where(in_c, d2 - np.take(self.w_oil, si, axis=1), np.inf))
        gs = self._argmin(np.where(in_o, d2 - np.take(self.w_seg, si, axis=1), np.inf))
        ns = self.none + 1
        oil = np.take(self.oil_id.reshape(-1), go * ns + si)
        seg = np.take(self.seg_id.reshape(-1), gs * ns + si)
        space = np.where(in_c.any(axis=0), oil, np.where(in_o.any(axis=0), seg, _AMBIENT))
        elem = self._elements(si, d)
        prim = space.copy()
        for gi in range(len(c) - 1, -1, -1):
            prim = np.where(elem[gi] >= 0, elem[gi], prim)
        return prim, space, np.ascontiguousarray(elem.T).reshape(n, len(c))

    def classify_pieces(self, pc: dict, req_set, req_slab):
        """Regions at the probes of the pieces of curve set ``req_set[r]`` in slab
        ``req_slab[r]`` for every request ``r``, each distinct (set, slab) classified once.

        Returns the pieces of the requests in order, their request index and ``(prim,
        space, elem)`` at their minus and at their plus probes."""
        width = self.none + 1
        upair, inv = np.unique(req_set * width + req_slab, return_inverse=True)
        uset = upair // width
        jp_u, owner = piece_ranges(pc["set"], uset)
        pm, pp = probes(pc, jp_u)
        si = (upair % width)[owner]
        prim, space, elem = self.classify(np.concatenate([si, si]), np.concatenate([pm, pp]))
        count = np.bincount(pc["set"], minlength=len(uset) and int(uset.max()) + 1)
        set_start = np.concatenate([[0], np.cumsum(count)])
        u_start = np.concatenate([[0], np.cumsum(count[uset])])
        jp, req = piece_ranges(pc["set"], req_set)
        at = u_start[inv.ravel()[req]] + (jp - set_start[req_set[req]])
        nu = len(jp_u)
        return jp, req, (prim[at], space[at], elem[at]), (prim[nu + at], space[nu + at],
                                                          elem[nu + at])
