"""Housing segments ``H<i>,<pos>`` (method paper section 3.3, Fig. 8).

First the merged housing is cut into one piece per group: between every pair of groups
whose housings overlap, the split plane is normal to the line joining their axes and
divides it in the ratio of the groups' maximum housing radii (the paper's "balance
volume": ``point = c_1 + (c_2 - c_1) R_1 / (R_1 + R_2)``; power diagram of
:mod:`thermal_core.geometry.cells`). Then each group piece is cut with the same
y-boundaries as its oil-air subspaces (:mod:`thermal_core.geometry.zoning`). Segments are
named "group,element" as in the paper (``H2,4``: group 2, fourth segment along y).

Each segment knows its volume and mass, its outer (ambient) area split by face
orientation with a characteristic length, its inner (oil-air) area per adjacent oil
space, its contact areas with neighbouring segments, and the bearing outer rings and
seals it holds. :meth:`HousingSegment.mesh` builds its solid on demand (2-D booleans of
the cross-sections, extruded).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from thermal_core.geometry.contacts import ORIENTATIONS, contacts_by_node

__all__ = ["HousingSegment", "build_segments", "segment_grid"]


@dataclass(frozen=True)
class HousingSegment:
    """One housing segment (SI units).

    Attributes
    ----------
    name : str
        ``H<i>,<pos>``.
    group, element : int
        Group and position along y (the paper's "group,element").
    y0, y1 : float
        Axial range of its zone [m].
    zone_kind, components
        Kind and element(s) of the zone.
    volume, mass : float
        [m3], [kg]; ``volume`` is the wall solid, ``mass`` includes the lumped
        ``feature_volume`` of bosses, flange and ribs (:mod:`thermal_core.geometry.features`).
    material : str
        Housing material.
    outer_areas : dict
        Area towards ambient per orientation ``vertical``, ``up``, ``down`` [m2].
    characteristic_lengths : dict
        Characteristic length of each orientation's faces [m] (NaN if no such face).
    inner_areas : dict
        Area towards every adjacent oil space [m2].
    neighbour_areas : dict
        Contact area with every neighbouring segment [m2].
    held : dict
        Contact area with every bearing outer ring / seal it holds, by node [m2].
    centroid : tuple
        (x, y, z) [m].
    """

    name: str
    node_id: int
    group: int
    element: int
    y0: float
    y1: float
    zone_kind: str
    components: tuple[str, ...]
    volume: float
    mass: float
    material: str
    outer_areas: dict
    characteristic_lengths: dict
    inner_areas: dict
    neighbour_areas: dict
    held: dict
    centroid: tuple[float, float, float]
    z_min: float
    z_max: float
    solid_builder: object = field(default=None, compare=False, repr=False)
    feature_volume: float = 0.0

    @property
    def outer_area(self) -> float:
        """Total area towards ambient [m2]."""
        return float(sum(self.outer_areas.values()))

    @property
    def inner_area(self) -> float:
        """Total area towards the oil-air spaces [m2]."""
        return float(sum(self.inner_areas.values()))

    @property
    def holds(self) -> tuple[str, ...]:
        """Bodies (bearings, seals) seated in this segment."""
        return tuple(sorted({n.split(".")[0] for n in self.held}))

    def mesh(self):
        """The segment solid as a :class:`trimesh.Trimesh` [m] (built on each call)."""
        return self.solid_builder(self.node_id)


def build_segments(registry, zonings, arrangement, contacts, density: float, material: str,
                   solid_builder=None, feature_volume=None) -> list[HousingSegment]:
    """Housing segments from the arrangement volumes and the contact table.

    Parameters
    ----------
    registry : Registry
    zonings : dict
    arrangement : Arrangement
    contacts : DataFrame
    density : float
        Housing density [kg/m3].
    material : str
        Housing material name.
    solid_builder : callable, optional
        ``f(node_id) -> Trimesh`` for :meth:`HousingSegment.mesh`.
    feature_volume : dict, optional
        Lumped volume of bosses, flange and ribs per segment name [m3].
    """
    feature_volume = feature_volume or {}
    by_node = contacts_by_node(contacts, ("area_m2", "orientation", "characteristic_length_m"))
    o = arrangement.origin
    out = []
    for (g, pos), nid in sorted(registry.seg.items()):
        vol = arrangement.space_volume.get(nid, 0.0)
        if vol <= 0.0:
            continue
        name = registry[nid].name
        zone = zonings[g].zones[pos - 1]
        outer = {k: 0.0 for k in ORIENTATIONS}
        char = {k: float("nan") for k in ORIENTATIONS}
        inner: dict[str, float] = {}
        neigh: dict[str, float] = {}
        held: dict[str, float] = {}
        for r in by_node.get(name, []):
            k, a = r["other_kind"], r["area_m2"]
            if k == "ambient":
                outer[r["orientation"]] += a
                char[r["orientation"]] = r["characteristic_length_m"]
            elif k == "oil_space":
                inner[r["other"]] = inner.get(r["other"], 0.0) + a
            elif k == "housing_segment":
                neigh[r["other"]] = neigh.get(r["other"], 0.0) + a
            elif r["other_role"] in ("outer_ring", "seal"):
                held[r["other"]] = held.get(r["other"], 0.0) + a
        mx, my, mz = arrangement.space_moments.get(nid, (0.0, 0.0, 0.0))
        extra = feature_volume.get(name, 0.0)
        out.append(HousingSegment(
            name=name, node_id=nid, group=g, element=pos, y0=zone.y0, y1=zone.y1,
            zone_kind=zone.kind, components=zone.components, volume=vol,
            mass=(vol + extra) * density if extra else vol * density, feature_volume=extra,
            material=material, outer_areas=outer, characteristic_lengths=char,
            inner_areas=inner, neighbour_areas=neigh, held=held,
            centroid=(float(o[0] + mx / vol), float(my / vol), float(o[1] + mz / vol)),
            z_min=float(arrangement.space_zmin.get(nid, np.nan)),
            z_max=float(arrangement.space_zmax.get(nid, np.nan)),
            solid_builder=solid_builder))
    return out


def segment_grid(segments: list[HousingSegment], zonings: dict) -> np.ndarray:
    """Segments in the group structure: object array ``[group - 1, element - 1]``."""
    n_pos = max(len(z.zones) for z in zonings.values())
    grid = np.empty((len(zonings), n_pos), dtype=object)
    for s in segments:
        grid[s.group - 1, s.element - 1] = s
    return grid
