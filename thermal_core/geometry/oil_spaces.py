"""Oil-air subspaces ``O<i>,<pos>`` (method paper section 3.3, Fig. 7).

"The gearbox internal space is divided into subspaces. In this process, every group is
considered separately": along y by the zones of :mod:`thermal_core.geometry.zoning`
(component zones and the gaps between them), radially "bound by the housing or by the
counter-oil-subspace of a spur gear pair": where the inner spaces of two groups overlap,
the split is the plane through the pitch point normal to the line of centres (power
diagram of :mod:`thermal_core.geometry.cells`; the stage nearest in y between groups
joined by several stages). Spur and helical gear stages need one radial position; the
paper's planetary sets would add radial positions (not implemented).

The subspaces are stored as in the paper's three-dimensional structure: group ``i``,
position along y ``pos`` (1-based) and radial position (always 1 here), see
:func:`oil_space_grid`. A zone whose inner space is filled by its elements (the zone of
a seal closing the housing bore) holds less than
:attr:`~thermal_core.geometry.tolerance.Tolerance.min_oil_volume` of free volume and is
no oil space; its grid entry is ``None``.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from thermal_core.geometry.tolerance import tol

__all__ = ["OilSpace", "free_volumes", "build_oil_spaces", "oil_space_grid"]


@dataclass(frozen=True)
class OilSpace:
    """One oil-air subspace (SI units).

    Attributes
    ----------
    name : str
        ``O<i>,<pos>``.
    group, y_position, radial_position : int
        Index in the three-dimensional structure (1-based).
    y0, y1 : float
        Axial range of its zone [m].
    zone_kind : str
        ``gear``, ``bearing``, ``seal`` or ``gap``.
    components : tuple of str
        Element(s) of the zone (the gear of a gear zone).
    volume : float
        Volume of the subspace including the elements in it [m3].
    solid_volume : float
        Solid volume of the element parts inside it [m3].
    free_volume : float
        Oil-air volume ``volume - solid_volume`` [m3].
    wall_areas : dict
        Wetted housing wall area per housing segment [m2].
    interfaces : dict
        Interface area to every neighbouring oil space [m2].
    bounding_elements : tuple of str
        Element bodies (gears, bearings, seals, shaft segments) in contact with it.
    z_min, z_max : float
        Lowest and highest point [m] (the oil sump fills the lowest spaces first).
    centroid : tuple
        Centroid (x, y, z) of the subspace [m].
    """

    name: str
    node_id: int
    group: int
    y_position: int
    radial_position: int
    y0: float
    y1: float
    zone_kind: str
    components: tuple[str, ...]
    volume: float
    solid_volume: float
    free_volume: float
    wall_areas: dict
    interfaces: dict
    bounding_elements: tuple[str, ...]
    z_min: float
    z_max: float
    centroid: tuple[float, float, float]
    sump: object = field(default=None, compare=False, repr=False)

    @property
    def wall_area(self) -> float:
        """Wetted housing wall area [m2]."""
        return float(sum(self.wall_areas.values()))

    @property
    def index(self) -> tuple[int, int, int]:
        """``(group, y_position, radial_position)``."""
        return (self.group, self.y_position, self.radial_position)

    def oil_volume(self, oil_volume: float) -> float:
        """Oil in this subspace at rest for a total oil volume [m3] -> [m3]."""
        return self.sump.space_oil_volumes(oil_volume).get(self.node_id, 0.0)

    def oil_fraction(self, oil_volume: float) -> float:
        """Oil volume fraction of the free volume at rest for a total oil volume [m3] [-]."""
        return min(1.0, self.oil_volume(oil_volume) / self.free_volume)

    def oil_depth(self, oil_volume: float) -> float:
        """Height of the oil level at rest above the lowest point of this subspace [m]."""
        return max(0.0, self.sump.oil_level_z(oil_volume) - self.z_min)


def free_volumes(registry, arrangement) -> dict[int, tuple[float, float, float]]:
    """``(volume, solid volume, free volume)`` [m3] of every oil-space region id."""
    solid: dict[int, float] = {}
    for (e, s), v in arrangement.elem_space_volume.items():
        solid[s] = solid.get(s, 0.0) + registry.parts[e].fill * v
    out = {}
    for nid in registry.oil.values():
        vol = arrangement.space_volume.get(nid, 0.0)
        sv = solid.get(nid, 0.0)
        out[nid] = (vol, sv, vol - sv)
    return out


def build_oil_spaces(registry, zonings: dict, arrangement, contacts, sump) -> list[OilSpace]:
    """Oil spaces from the arrangement volumes and the contact table.

    Parameters
    ----------
    registry : Registry
    zonings : dict
        Zoning by group index.
    arrangement : Arrangement
    contacts : DataFrame
        The named contact table (:func:`thermal_core.geometry.contacts.build_contacts`).
    sump : OilSump
    """
    from thermal_core.geometry.contacts import contacts_by_node

    by_node = contacts_by_node(contacts, ("area_m2",))
    free_all = free_volumes(registry, arrangement)
    o = arrangement.origin
    out = []
    for (g, pos), nid in sorted(registry.oil.items()):
        vol, sv, free = free_all[nid]
        if free < tol.min_oil_volume:
            continue
        name = registry[nid].name
        zone = zonings[g].zones[pos - 1]
        walls: dict[str, float] = {}
        inter: dict[str, float] = {}
        elems = set()
        for r in by_node.get(name, []):
            if r["other_kind"] == "housing_segment":
                walls[r["other"]] = walls.get(r["other"], 0.0) + r["area_m2"]
            elif r["other_kind"] == "oil_space":
                inter[r["other"]] = inter.get(r["other"], 0.0) + r["area_m2"]
            elif r["other_kind"] in ("shaft_segment", "gear", "bearing", "seal"):
                elems.add(r["other_body"])
        mx, my, mz = arrangement.space_moments.get(nid, (0.0, 0.0, 0.0))
        centroid = (o[0] + mx / vol, my / vol, o[1] + mz / vol) if vol > 0 else (np.nan,) * 3
        out.append(OilSpace(
            name=name, node_id=nid, group=g, y_position=pos, radial_position=1,
            y0=zone.y0, y1=zone.y1, zone_kind=zone.kind, components=zone.components,
            volume=vol, solid_volume=sv, free_volume=free,
            wall_areas=walls, interfaces=inter, bounding_elements=tuple(sorted(elems)),
            z_min=float(arrangement.space_zmin.get(nid, np.nan)),
            z_max=float(arrangement.space_zmax.get(nid, np.nan)),
            centroid=tuple(float(c) for c in centroid), sump=sump))
    return out


def oil_space_grid(oil_spaces: list[OilSpace], zonings: dict) -> np.ndarray:
    """The paper's 3-D structure: object array ``[group - 1, pos - 1, radial - 1]``.

    Entries are :class:`OilSpace` or ``None`` (zones without free volume, and positions
    beyond the last zone of a group).
    """
    n_pos = max(len(z.zones) for z in zonings.values())
    grid = np.empty((len(zonings), n_pos, 1), dtype=object)
    for s in oil_spaces:
        grid[s.group - 1, s.y_position - 1, s.radial_position - 1] = s
    return grid
