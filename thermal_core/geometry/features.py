"""Bearing bosses, split-line flange and ribs: lumped mass and outer area of the housing.

The simplified housing (:mod:`thermal_core.geometry.housing`) is a plain wall of constant
thickness. Real die-cast housings carry more material where it is exposed: bosses around
the bearing seats, the flange along the parting line and ribs. Their shapes do not change
the oil space (they sit outside the wall), so they are lumped: each adds a volume (mass =
volume x housing density) and an outer area to the housing segment(s) where it sits, and the
area is added to that segment's housing-ambient contacts (Table 2 type 7), so the network's
capacities and convection/radiation links follow. The solid meshes do not show them. Each
is opt-in (``[housing.bosses]``, ``[housing.flange]``, ``[housing.ribs]``); its keys have
the defaults below (every default an Assumption [GK]).

Bearing boss (per bearing; ``radial_thickness_mm`` b, default the wall thickness t:
the wall around a seat doubled; ``axial_length_mm`` L, default the bearing width B):
a ring ``R <= r <= R + b`` over ``L`` with ``R = D/2 + t`` the wall's outer radius at the
seat. Volume ``pi ((R + b)^2 - R^2) L``; outer area ``2 pi (R + b) L`` (its outer cylinder;
its end annulus replaces the footprint it covers), split 1/2 vertical, 1/4 up, 1/4 down
(a cylinder about a horizontal axis). Segment: the one holding most of the outer ring.

Split-line flange (``width_mm`` w, default 15 mm: an M6 bolt with edge distances;
``thickness_mm`` s, default 2 t; ``y_mm`` the parting plane, default the mid-face of the
largest gear, where the housing must open to assemble it): a rim around the outer contour
of the cross-section at ``y``, perimeter P (exact, from the arrangement). Volume
``(P w + pi w^2) s`` and outer area ``2 (P w + pi w^2) + 2 pi w s`` (the offset of a
convex outline; at the concave cusps where two group outlines meet it is slightly high),
all vertical, shared among the segments cut by the plane in proportion to their perimeter.

Ribs (``height_mm`` h, default 3 t; ``thickness_mm`` s, default 0.8 t; ``pitch_mm`` p,
default 40 mm; ``coverage`` c, default 0.5: the share of the outer area that is ribbed):
straight ribs on every segment's outer area A. Volume ``c A h s / p``, outer area
``c A 2 h / p`` (the rib flanks; rib tips replace the base they cover), in proportion to the
segment's faces of each orientation.
"""

from __future__ import annotations

import math

import numpy as np

from thermal_core.geometry.arrangement import AMBIENT
from thermal_core.geometry.contacts import ORIENTATIONS

__all__ = ["housing_features", "apply_feature_areas"]

_CYLINDER_SPLIT = {"vertical": 0.5, "up": 0.25, "down": 0.25}


def _add(out: dict, seg: str, feature: str, volume: float, areas: dict) -> None:
    d = out.setdefault(seg, {"volume": 0.0, "areas": dict.fromkeys(ORIENTATIONS, 0.0),
                             "by_feature": {}})
    d["volume"] += volume
    for k, a in areas.items():
        d["areas"][k] += a
    f = d["by_feature"].setdefault(feature, [0.0, 0.0])
    f[0] += volume
    f[1] += sum(areas.values())


def _bosses(cfg, gearbox, segments, out: dict) -> None:
    t = gearbox.config.housing.wall_thickness
    b = cfg.radial_thickness or t
    for brg in gearbox.config.bearings:
        node = f"{brg.name}.outer_ring"
        held = [(s.held.get(node, 0.0), s.name) for s in segments if node in s.held]
        if not held:
            continue
        seg = max(held)[1]
        r = 0.5 * brg.D + t
        length = cfg.axial_length or brg.B
        vol = math.pi * ((r + b) ** 2 - r * r) * length
        area = 2.0 * math.pi * (r + b) * length
        _add(out, seg, "bosses", vol, {k: f * area for k, f in _CYLINDER_SPLIT.items()})


def _flange(cfg, gearbox, elements, registry, arrangement, out: dict) -> None:
    t = gearbox.config.housing.wall_thickness
    if cfg.y is None:
        big = max(gearbox.config.gears, key=lambda g: elements[g.name].info["r_a"])
        y = big.y + 0.5 * big.face_width
    else:
        y = cfg.y
    lat = arrangement.lateral
    cut = lat[(lat["y0"] <= y) & (lat["y1"] > y)]
    per: dict[str, float] = {}
    for a, b, area, y0, y1 in zip(*(cut[c].tolist() for c in ("a", "b", "area_m2", "y0", "y1")),
                                  strict=True):
        pair = {registry[int(a)].kind, registry[int(b)].kind}
        if pair == {"housing_segment", "ambient"}:
            seg = registry[int(a) if int(b) == AMBIENT else int(b)].name
            per[seg] = per.get(seg, 0.0) + area / (y1 - y0)
    p_tot = sum(per.values())
    if p_tot <= 0.0:
        return
    w, s = cfg.width, cfg.thickness or 2.0 * t
    ring = p_tot * w + math.pi * w * w
    vol, area = ring * s, 2.0 * ring + 2.0 * math.pi * w * s
    for seg, p in per.items():
        _add(out, seg, "flange", vol * p / p_tot, {"vertical": area * p / p_tot})


def _ribs(cfg, gearbox, segments, out: dict) -> None:
    t = gearbox.config.housing.wall_thickness
    h, s = cfg.height or 3.0 * t, cfg.thickness or 0.8 * t
    for seg in segments:
        a = seg.outer_area
        if a <= 0.0:
            continue
        vol = cfg.coverage * a * h * s / cfg.pitch
        add = cfg.coverage * 2.0 * h / cfg.pitch
        _add(out, seg.name, "ribs", vol, {k: add * v for k, v in seg.outer_areas.items()})


def housing_features(gearbox, elements, registry, arrangement, segments) -> dict:
    """Lumped volume and outer area of the bosses, flange and ribs per segment.

    Returns
    -------
    dict
        Segment name -> ``{"volume": m3, "areas": {orientation: m2}, "by_feature":
        {feature: [m3, m2]}}``; empty without the keys.
    """
    h = gearbox.config.housing
    out: dict = {}
    if h.bosses is not None:
        _bosses(h.bosses, gearbox, segments, out)
    if h.flange is not None:
        _flange(h.flange, gearbox, elements, registry, arrangement, out)
    if h.ribs is not None:
        _ribs(h.ribs, gearbox, segments, out)
    return out


def apply_feature_areas(contacts, features: dict):
    """The contact table with the features' outer areas added to the housing-ambient rows
    (per segment and orientation; to the segment's largest such row where that orientation
    has none)."""
    if not features:
        return contacts
    tab = contacts.copy()
    amb = ((tab["kind_a"].to_numpy(dtype=object) == "housing_segment")
           & (tab["kind_b"].to_numpy(dtype=object) == "ambient"))
    area = tab["area_m2"].to_numpy(dtype=float).copy()
    node_a, orientation = tab["node_a"].to_numpy(), tab["orientation"].to_numpy()
    by_segment: dict[str, list[int]] = {}
    for i in np.flatnonzero(amb):
        by_segment.setdefault(node_a[i], []).append(int(i))
    for seg, d in features.items():
        rows = np.array(by_segment.get(seg, []), dtype=np.int64)
        if not len(rows):
            continue
        for orient, a in d["areas"].items():
            if a == 0.0:
                continue
            hit = rows[orientation[rows] == orient]
            i = hit[0] if len(hit) else rows[np.argmax(area[rows])]
            area[i] += a
    tab["area_m2"] = area
    return tab
