"""Boundary pieces of many curve sets at once (the cutting step of the arrangement).

A curve set is the circles ``(group, r)`` and lines ``(nx, nz, s)`` of one slab or slab
plane (:func:`thermal_core.geometry.arrangement.curves`). :func:`cut_pieces` cuts the
curves of every set at their intersections with the other curves *of the same set*
(circle-circle, circle-line, line-line, tangencies, the forced 45 deg steps on circles)
and returns all pieces with their exact integrals in one array per quantity, with the
set index of each piece. The pieces of set ``k`` are those of
:func:`~thermal_core.geometry.arrangement.pieces` for that set alone, in the same order
(circle arcs by circle and angle, then line segments by line and parameter) and with
the same floating-point values: every quantity is an element-wise expression, and the
two matrix products per set (circle centres against line normals and directions) are
taken per set as before.
"""

from __future__ import annotations

import numpy as np

from thermal_core.geometry.tolerance import tol

__all__ = ["PIECE_KEYS", "cut_pieces"]

_TWO_PI = 2.0 * np.pi
_FORCED = np.array([0.0, 0.25, 0.75, 1.25, 1.75]) * np.pi
#: Arrays of a piece table (besides ``set``).
PIECE_KEYS = ("mid", "n", "L", "G0", "Mx", "Mz", "zmin", "zmax", "xmin", "xmax")


def _flat(sets: list) -> dict:
    """Circles and lines of all sets (each sorted) as flat arrays with their set index."""
    circ = [sorted(c) for c, _ in sets]
    lines = [sorted(v) for _, v in sets]
    nc = np.array([len(c) for c in circ], dtype=np.int64)
    nl = np.array([len(v) for v in lines], dtype=np.int64)
    flat_c = [c for cs in circ for c in cs]
    flat_l = [v for vs in lines for v in vs]
    return {
        "cg": np.array([c[0] for c in flat_c], dtype=int),
        "cr": np.array([c[1] for c in flat_c], dtype=float),
        "ln": np.array([(a, b) for a, b, _ in flat_l], dtype=float).reshape(-1, 2),
        "ls": np.array([s for _, _, s in flat_l], dtype=float),
        "nc": nc, "nl": nl,
        "c0": np.concatenate([[0], np.cumsum(nc)]), "l0": np.concatenate([[0], np.cumsum(nl)]),
    }


def _pairs(n_a: np.ndarray, a0: np.ndarray, n_b: np.ndarray, b0: np.ndarray):
    """Index pairs ``(i, j)`` of all items i of kind a and j of kind b of the same set,
    set by set, i-major (the row-major order of each set's ``a x b`` matrix)."""
    cnt = n_a * n_b
    tot = int(cnt.sum())
    if tot == 0:
        return np.zeros(0, dtype=np.int64), np.zeros(0, dtype=np.int64)
    s = np.repeat(np.arange(len(cnt)), cnt)
    r = np.arange(tot) - np.repeat(np.cumsum(cnt) - cnt, cnt)
    nb = n_b[s]
    return a0[s] + r // nb, b0[s] + r % nb


def _set_products(f: dict, cc: np.ndarray, u: np.ndarray):
    """``cc @ ln.T`` and ``cc @ u.T`` of every set, ravelled over the circle-line pairs."""
    dl, du = [], []
    for k in np.flatnonzero((f["nc"] > 0) & (f["nl"] > 0)):
        c = cc[f["c0"][k]:f["c0"][k + 1]]
        sl = slice(f["l0"][k], f["l0"][k + 1])
        dl.append((c @ f["ln"][sl].T).ravel())
        du.append((c @ u[sl].T).ravel())
    if not dl:
        return np.zeros(0), np.zeros(0)
    return np.concatenate(dl), np.concatenate(du)


def _circle_circle_cuts(cc, cr, ii, jj, idx, th) -> None:
    """Append the cut angles of circles ``ii`` at circles ``jj`` (pairs of one set)."""
    dv = cc[jj] - cc[ii]
    d = np.hypot(dv[:, 0], dv[:, 1])
    ri, rj = cr[ii], cr[jj]
    ok = (d > tol.length) & (d < ri + rj) & (d > np.abs(ri - rj))
    if ok.any():
        phi = np.arctan2(dv[ok, 1], dv[ok, 0])
        ca = (d[ok] ** 2 + ri[ok] ** 2 - rj[ok] ** 2) / (2.0 * d[ok] * ri[ok])
        al = np.arccos(np.clip(ca, -1.0, 1.0))
        idx += [ii[ok], ii[ok]]
        th += [phi + al, phi - al]
    # tangencies (touching within tol.length, crossing or not): cut at the touching point,
    # so that no piece has its midpoint (the probe) on the other circle
    outer = np.abs(d - (ri + rj)) <= tol.length
    inner = np.abs(d - np.abs(ri - rj)) <= tol.length
    t = (d > tol.length) & (outer | inner)
    if t.any():
        phi = np.arctan2(dv[t, 1], dv[t, 0])
        # towards the other centre, except inside a larger circle (far side)
        flip = ~outer[t] & (ri[t] < rj[t])
        idx.append(ii[t])
        th.append(np.where(flip, phi + np.pi, phi))


def _circle_line_cuts(cr, ln, pc, pl, delta, idx, th) -> None:
    """Append the cut angles of circles ``pc`` at lines ``pl`` (crossing or tangent)."""
    ok = np.abs(delta) < cr[pc]
    if ok.any():
        ii, kk = pc[ok], pl[ok]
        psi = np.arctan2(ln[kk, 1], ln[kk, 0])
        be = np.arccos(np.clip(delta[ok] / cr[ii], -1.0, 1.0))
        idx += [ii, ii]
        th += [psi + be, psi - be]
    t = np.abs(np.abs(delta) - cr[pc]) <= tol.length
    if t.any():
        ii, kk = pc[t], pl[t]
        psi = np.arctan2(ln[kk, 1], ln[kk, 0])
        idx.append(ii)
        th.append(np.where(delta[t] > 0.0, psi, psi + np.pi))


def _arc_integrals(c, r, ta, tb, o):
    """Midpoints, normals, lengths, Green integrals and extents of arcs ta..tb of circles
    (centre c, radius r) about the origin o (closed forms)."""
    a = c - o
    tm = 0.5 * (ta + tb)
    n = np.column_stack([np.cos(tm), np.sin(tm)])
    mid = c + r[:, None] * n
    sa, sb, ca_, cb = np.sin(ta), np.sin(tb), np.cos(ta), np.cos(tb)
    dth = tb - ta
    length = r * dth
    g0 = r * (r * dth + a[:, 0] * (sb - sa) - a[:, 1] * (cb - ca_))
    s2 = 0.25 * (np.sin(2 * tb) - np.sin(2 * ta))
    c1 = sb - sa
    cos2 = 0.5 * dth + s2
    cos3 = (sb - sa) - (sb**3 - sa**3) / 3.0
    t1 = -(cb - ca_)
    sin2 = 0.5 * dth - s2
    sin3 = -(cb - ca_) + (cb**3 - ca_**3) / 3.0
    mx = 0.5 * r * (a[:, 0] ** 2 * c1 + 2 * a[:, 0] * r * cos2 + r**2 * cos3)
    mz = 0.5 * r * (a[:, 1] ** 2 * t1 + 2 * a[:, 1] * r * sin2 + r**2 * sin3)
    za, zb = c[:, 1] + r * sa, c[:, 1] + r * sb
    xa, xb = c[:, 0] + r * ca_, c[:, 0] + r * cb

    def has(angle):
        return (ta <= angle) & (tb >= angle)

    zmin = np.where(has(1.5 * np.pi), c[:, 1] - r, np.minimum(za, zb))
    zmax = np.where(has(0.5 * np.pi), c[:, 1] + r, np.maximum(za, zb))
    xmin = np.where(has(np.pi), c[:, 0] - r, np.minimum(xa, xb))
    xmax = np.maximum(xa, xb)
    return dict(mid=mid, n=n, L=length, G0=g0, Mx=mx, Mz=mz, zmin=zmin, zmax=zmax,
                xmin=xmin, xmax=xmax)


def _circle_pieces(f, cc, pc, pl, delta, o) -> dict:
    """Arcs of all circles between their cuts, with their exact integrals."""
    cr, ln = f["cr"], f["ln"]
    ncirc = len(cr)
    idx = [np.repeat(np.arange(ncirc), len(_FORCED) + 1)]
    th = [np.tile(np.append(_FORCED, _TWO_PI), ncirc)]
    ii, jj = _pairs(f["nc"], f["c0"][:-1], f["nc"], f["c0"][:-1])
    _circle_circle_cuts(cc, cr, ii, jj, idx, th)
    _circle_line_cuts(cr, ln, pc, pl, delta, idx, th)
    idx, th = np.concatenate(idx), np.concatenate(th)
    forced_end = th == _TWO_PI
    th = np.where(forced_end, _TWO_PI, np.mod(th, _TWO_PI))
    ta, tb, ci = _intervals(idx, th)
    return _arc_integrals(cc[ci], cr[ci], ta, tb, o) | {"_item": ci}


def _intervals(idx, t):
    """Consecutive cut parameters ``t`` of each curve ``idx`` as pieces ``(ta, tb, curve)``,
    empty pieces dropped."""
    order = np.lexsort((t, idx))
    idx, t = idx[order], t[order]
    same = idx[1:] == idx[:-1]
    ta, tb, item = t[:-1][same], t[1:][same], idx[:-1][same]
    keep = tb - ta > tol.zero
    return ta[keep], tb[keep], item[keep]


def _line_crossings(f, u, p0, keep=None):
    """(line i, line j, parameter on i) of every crossing of two lines of one set (not
    parallel; ``keep`` a mask over the candidate pairs, beside i != j)."""
    ln, ls = f["ln"], f["ls"]
    i, j = _pairs(f["nl"], f["l0"][:-1], f["nl"], f["l0"][:-1])
    m = (i != j) if keep is None else keep(i, j) & (i != j)
    i, j = i[m], j[m]
    den = u[i, 0] * ln[j, 0] + u[i, 1] * ln[j, 1]
    m = ~(np.abs(den) < tol.zero)
    i, j, den = i[m], j[m], den[m]
    return i, j, (ls[j] - (p0[i, 0] * ln[j, 0] + p0[i, 1] * ln[j, 1])) / den


def _line_ranges(f, cc, u, p0, pc, pl, proj):
    """Parameter range ``(tlo, thi)`` of every line: beyond all circles of its set, and
    axis-parallel lines out to their crossings with each other."""
    cr, ln, ls = f["cr"], f["ln"], f["ls"]
    nl = len(ls)
    lo, hi = np.full(nl, np.inf), np.full(nl, -np.inf)
    np.minimum.at(lo, pl, proj - cr[pc])
    np.maximum.at(hi, pl, proj + cr[pc])
    base = np.einsum("ij,ij->i", p0, u)
    has = np.repeat(f["nc"] > 0, f["nl"])
    tlo = np.where(has, (lo - tol.margin) - base, -1.0)
    thi = np.where(has, (hi + tol.margin) - base, 1.0)
    # the sides and floor of a sump box below all circles meet at its corners
    axis = (np.abs(ln[:, 0]) == 1.0) | (np.abs(ln[:, 1]) == 1.0)
    i, _, t = _line_crossings(f, u, p0, keep=lambda i, j: axis[i] & axis[j])
    np.minimum.at(tlo, i, t - tol.margin)
    np.maximum.at(thi, i, t + tol.margin)
    return tlo, thi


def _line_cuts(f, cc, u, p0, pc, pl, delta, tlo, thi):
    """(line index, parameter) of every cut of the lines: ends, circles, other lines."""
    cr, nl = f["cr"], len(f["ls"])
    idx, tt = [np.arange(nl), np.arange(nl)], [tlo, thi]
    ok = np.abs(delta) < cr[pc]
    if ok.any():
        ii, kk = pc[ok], pl[ok]
        tc = np.einsum("ij,ij->i", cc[ii] - p0[kk], u[kk])
        h = np.sqrt(np.maximum(cr[ii] ** 2 - delta[ok] ** 2, 0.0))
        idx += [kk, kk]
        tt += [tc - h, tc + h]
    # tangent circles: cut at the touching point
    t = np.abs(np.abs(delta) - cr[pc]) <= tol.length
    if t.any():
        ii, kk = pc[t], pl[t]
        idx.append(kk)
        tt.append(np.einsum("ij,ij->i", cc[ii] - p0[kk], u[kk]))
    i, _, t = _line_crossings(f, u, p0)
    idx.append(i)
    tt.append(t)
    return np.concatenate(idx), np.concatenate(tt)


def _line_pieces(f, cc, pc, pl, delta, proj, o) -> dict:
    """Segments of all lines between their cuts, with their exact integrals."""
    ln = f["ln"]
    u = np.column_stack([-ln[:, 1], ln[:, 0]])
    p0 = ln * f["ls"][:, None]
    tlo, thi = _line_ranges(f, cc, u, p0, pc, pl, proj)
    idx, tt = _line_cuts(f, cc, u, p0, pc, pl, delta, tlo, thi)
    tt = np.clip(tt, tlo[idx], thi[idx])
    ta, tb, li = _intervals(idx, tt)
    n = ln[li]
    pa = p0[li] + ta[:, None] * u[li]
    pb = p0[li] + tb[:, None] * u[li]
    mid = 0.5 * (pa + pb)
    length = tb - ta
    g0 = np.einsum("ij,ij->i", mid - o, n) * length
    xa, xb = pa[:, 0] - o[0], pb[:, 0] - o[0]
    za, zb = pa[:, 1] - o[1], pb[:, 1] - o[1]
    mx = 0.5 * n[:, 0] * length * (xa * xa + xa * xb + xb * xb) / 3.0
    mz = 0.5 * n[:, 1] * length * (za * za + za * zb + zb * zb) / 3.0
    return dict(mid=mid, n=n, L=length, G0=g0, Mx=mx, Mz=mz,
                zmin=np.minimum(pa[:, 1], pb[:, 1]), zmax=np.maximum(pa[:, 1], pb[:, 1]),
                xmin=np.minimum(pa[:, 0], pb[:, 0]), xmax=np.maximum(pa[:, 0], pb[:, 0]),
                _item=li)


def cut_pieces(centers: np.ndarray, sets: list, origin: np.ndarray) -> dict[str, np.ndarray]:
    """Pieces of every curve set ``(circles, lines)`` of ``sets`` with exact integrals.

    Returns the arrays of :func:`~thermal_core.geometry.arrangement.pieces` over the
    pieces of all sets (set 0 first) and ``set`` (P,), the index of each piece's set.
    """
    f = _flat(sets)
    cc = centers[f["cg"]] if len(f["cg"]) else np.zeros((0, 2))
    ln = f["ln"]
    u = np.column_stack([-ln[:, 1], ln[:, 0]])
    pc, pl = _pairs(f["nc"], f["c0"][:-1], f["nl"], f["l0"][:-1])
    dl, proj = _set_products(f, cc, u)
    delta = f["ls"][pl] - dl
    csid = np.repeat(np.arange(len(sets)), f["nc"])
    lsid = np.repeat(np.arange(len(sets)), f["nl"])
    out = []
    if len(f["cr"]):
        p = _circle_pieces(f, cc, pc, pl, delta, origin)
        out.append(p | {"set": csid[p.pop("_item")]})
    if len(f["ls"]):
        p = _line_pieces(f, cc, pc, pl, delta, proj, origin)
        out.append(p | {"set": lsid[p.pop("_item")]})
    if not out:
        empty = {k: np.zeros((0, 2) if k in ("mid", "n") else 0) for k in PIECE_KEYS}
        return empty | {"set": np.zeros(0, dtype=np.int64)}
    res = {k: np.concatenate([o[k] for o in out]) for k in out[0]}
    order = np.argsort(res["set"], kind="stable")
    if np.any(order != np.arange(len(order))):
        res = {k: v[order] for k, v in res.items()}
    return res
