"""Automated geometry of a gearbox (method paper sections 3.1-3.3, Figs. 4, 5, 7, 8, 9).

:class:`GearboxGeometry` is a facade over pure functions, built once per gearbox (the
:class:`~thermal_core.model.GearboxModel` holds it):

1. zoning of every group along y (:mod:`~thermal_core.geometry.zoning`);
2. element bodies as exact annuli (:mod:`~thermal_core.geometry.elements`);
3. group housing contours, simplified (:mod:`~thermal_core.geometry.housing`);
4. collision check (:mod:`~thermal_core.geometry.collision`);
5. slabs and the planar arrangement: exact volumes, areas and contacts of every region
   (:mod:`~thermal_core.geometry.regions`, :mod:`~thermal_core.geometry.arrangement`);
6. contact table, oil-air subspaces, housing segments, oil sump
   (:mod:`~thermal_core.geometry.contacts`, :mod:`~thermal_core.geometry.oil_spaces`,
   :mod:`~thermal_core.geometry.segments`, :mod:`~thermal_core.geometry.sump`).

Opt-in (``[housing.sump]``, ``[housing.bosses]``, ``[housing.flange]``, ``[housing.ribs]``):
a sump box under the lowest group as an exact part of the arrangement
(:mod:`~thermal_core.geometry.sump_box`) and the lumped mass and outer area of bearing
bosses, flange and ribs (:mod:`~thermal_core.geometry.features`); without these keys the
geometry is the paper's.

The method paper builds point clouds and joins them with MATLAB's ``alphaShape``
because that was its tool; this package uses exact solids instead. Every body of a
parallel-axis gearbox is a prism along y over circles and straight cuts, so volumes,
areas and contact areas are closed-form (no alpha radius, no tessellation error, and
no point cloud to merge); meshes (trimesh, with manifold3d booleans) are built only for
the merged housing, the cavity and the export, and checked for watertightness.
All tolerances are in :data:`~thermal_core.geometry.tolerance.tol`.
"""

from __future__ import annotations

from functools import cached_property, partial
from pathlib import Path

import numpy as np
import pandas as pd

from thermal_core.geometry.arrangement import analyse
from thermal_core.geometry.collision import check_collisions, find_collisions
from thermal_core.geometry.contacts import build_contacts
from thermal_core.geometry.elements import ElementSet, build_elements
from thermal_core.geometry.errors import GeometryError
from thermal_core.geometry.features import apply_feature_areas, housing_features
from thermal_core.geometry.housing import GroupProfile, Housing, group_profile
from thermal_core.geometry.oil_spaces import (
    OilSpace,
    build_oil_spaces,
    free_volumes,
    oil_space_grid,
)
from thermal_core.geometry.regions import build_registry, build_slabs
from thermal_core.geometry.segments import HousingSegment, build_segments, segment_grid
from thermal_core.geometry.sump import OilSump
from thermal_core.geometry.sump_box import SumpBox, sump_box_and_slabs
from thermal_core.geometry.tolerance import Tolerance, tol
from thermal_core.geometry.zoning import GroupZoning, zoning

__all__ = [
    "GeometryError",
    "GearboxGeometry",
    "Cavity",
    "build_geometry",
    "find_collisions",
    "tol",
    "Tolerance",
    "ElementSet",
    "GroupProfile",
    "GroupZoning",
    "Housing",
    "OilSpace",
    "HousingSegment",
    "SumpBox",
]


class Cavity:
    """The inner space of the merged housing (union of the group cavities).

    Attributes
    ----------
    volume : float
        Exact volume [m3] (including the elements in it).
    element_volume : float
        Solid volume of the element parts inside it [m3].
    free_volume : float
        Oil-air volume ``volume - element_volume`` [m3].
    """

    def __init__(self, housing: Housing, volume: float, element_volume: float):
        self._housing = housing
        self.volume = volume
        self.element_volume = element_volume
        self.free_volume = volume - element_volume

    @property
    def mesh(self):
        """The cavity solid as a watertight :class:`trimesh.Trimesh` [m]."""
        return self._housing.cavity_mesh


class GearboxGeometry:
    """Geometry of one gearbox topology; treat as immutable (see :func:`build_geometry`).

    Parameters
    ----------
    gearbox : Gearbox
    shapes : tuple, optional
        ``(zonings, elements, profiles)`` of this gearbox as :func:`~.zoning.zoning`,
        :func:`~.elements.build_elements` and :func:`~.housing.group_profile` return them
        (steps 1-3), when the caller has built them already; the collision check and all
        later steps are made as without.

    Attributes
    ----------
    gearbox : Gearbox
    zonings : dict
        :class:`GroupZoning` by group index.
    elements : ElementSet
        All bodies (shaft segments, gears, bearings, seals) with their parts.
    profiles : dict
        :class:`GroupProfile` by group index.
    housing : Housing
        Merged housing: ``mesh``, ``volume``, ``outer_area``, ``inner_area``.
    cavity : Cavity
    oil_spaces : list of OilSpace
    oil_space_grid : ndarray of object (groups, positions, 1)
        The paper's 3-D structure of the oil spaces (``None`` where there is none).
    segments : list of HousingSegment
    segment_grid : ndarray of object (groups, positions)
    contacts : DataFrame
        One row per touching pair (see :mod:`thermal_core.geometry.contacts`).
    dropped_contacts : DataFrame
        Touching pairs that are no connection type (treated as adiabatic).
    sump_box : SumpBox or None
        The sump under the lowest group (``[housing.sump]``).
    features : dict
        Lumped bosses, flange and ribs per segment (empty without their keys).
    """

    def __init__(self, gearbox, shapes=None):
        self.gearbox = gearbox
        cfg = gearbox.config
        if shapes is not None:
            self.zonings, self.elements, self.profiles = shapes
        else:
            self.zonings = zoning(gearbox)
            self.elements = build_elements(gearbox, self.zonings)
            self.profiles = {g.index: group_profile(gearbox, g, self.elements,
                                                    self.zonings[g.index])
                             for g in gearbox.groups}
        check_collisions(gearbox, self.elements, self.profiles)
        self.registry = build_registry(self.elements, self.zonings)
        reg = self.registry
        fills = {i: p.fill for i, p in reg.parts.items()}
        self.sump_box, built = sump_box_and_slabs(gearbox, self.elements, self.profiles,
                                                  self.zonings, reg, fills)
        self.slabs, self.centers = built or build_slabs(
            gearbox, self.elements, self.profiles, self.zonings, reg, self.sump_box)
        arr = analyse(self.slabs, self.centers)
        self.arrangement = arr
        kinds = {n.id: n.kind for n in reg.nodes}
        centroids = {}
        for s, v in arr.space_volume.items():
            mx, my, mz = arr.space_moments[s]
            centroids[s] = np.array([arr.origin[0] + mx / v, my / v, arr.origin[1] + mz / v])
        ct = build_contacts(gearbox, self.elements, reg, arr, centroids,
                            cfg.housing.wall_thickness)
        cavity_volume = sum(v for s, v in arr.space_volume.items() if kinds[s] == "oil_space")
        housing_volume = sum(v for s, v in arr.space_volume.items()
                             if kinds[s] == "housing_segment")
        solid_in = sum(reg.parts[e].fill * v for (e, s), v in arr.elem_space_volume.items()
                       if kinds.get(s) == "oil_space")
        oil_ids = {i for i, k in kinds.items() if k == "oil_space"}
        self.sump = OilSump(self.slabs, self.centers, fills, cavity_volume - solid_in, oil_ids)
        kept = {reg[i].name for i, (_, _, free) in free_volumes(reg, arr).items()
                if free >= tol.min_oil_volume}
        tab = ct.table
        gone = np.zeros(len(tab), dtype=bool)
        for k in "ab":
            gone |= np.array([kind == "oil_space" and node not in kept for kind, node in zip(
                tab[f"kind_{k}"].tolist(), tab[f"node_{k}"].tolist(), strict=True)], dtype=bool)
        dropped = pd.concat([ct.dropped, tab.loc[gone, ["node_a", "node_b", "area_m2"]].assign(
            mode="", reason="oil space without free volume")], ignore_index=True)
        contacts = tab.loc[~gone].reset_index(drop=True)
        self.dropped_contacts = dropped
        self.oil_spaces = build_oil_spaces(reg, self.zonings, arr, contacts, self.sump)
        self.oil_space_grid = oil_space_grid(self.oil_spaces, self.zonings)
        mat = cfg.housing.material
        from thermal_core.geometry.elements import _density

        bare = build_segments(reg, self.zonings, arr, contacts, _density(mat), mat,
                              partial(_segment_solid, self.slabs, self.centers))
        self.features = housing_features(gearbox, self.elements, reg, arr, bare)
        self.contacts = apply_feature_areas(contacts, self.features)
        self.segments = bare if not self.features else build_segments(
            reg, self.zonings, arr, self.contacts, _density(mat), mat,
            partial(_segment_solid, self.slabs, self.centers),
            {k: v["volume"] for k, v in self.features.items()})
        self.segment_grid = segment_grid(self.segments, self.zonings)
        kind_a = self.contacts["kind_a"].to_numpy(dtype=object)
        kind_b = self.contacts["kind_b"].to_numpy(dtype=object)
        area = self.contacts["area_m2"]
        amb = area[(kind_a == "housing_segment") & (kind_b == "ambient")].sum()
        inner = area[(kind_b == "housing_segment") & (kind_a != "housing_segment")].sum()
        self.housing = Housing(self.profiles, housing_volume, float(amb), float(inner),
                               self.sump_box)
        self.cavity = Cavity(self.housing, cavity_volume, solid_in)
        if cfg.oil_volume > self.cavity.free_volume:
            raise GeometryError(
                f"{gearbox.name}: oil_volume_dm3 = {cfg.oil_volume*1e3:g} exceeds the free "
                f"inner volume of the generated housing {self.cavity.free_volume*1e3:.3f} dm3")
        self._frozen = True

    def __setattr__(self, name, value):
        if getattr(self, "_frozen", False):
            raise AttributeError(f"GearboxGeometry is immutable (tried to set {name!r}); build "
                                 "a new one for a new gearbox")
        object.__setattr__(self, name, value)

    # ------------------------------------------------------------------ access
    @property
    def name(self) -> str:
        return self.gearbox.name

    def oil_space(self, name: str) -> OilSpace:
        """Oil space by name (``"O2,3"``)."""
        for o in self.oil_spaces:
            if o.name == name:
                return o
        raise KeyError(name)

    def segment(self, name: str) -> HousingSegment:
        """Housing segment by name (``"H2,4"`` or ``"2,4"``)."""
        key = name if name.startswith("H") else f"H{name}"
        for s in self.segments:
            if s.name == key:
                return s
        raise KeyError(name)

    def oil_level_z(self, oil_volume: float) -> float:
        """Height of the static oil level for an oil volume [m3] -> [m]."""
        return self.sump.oil_level_z(oil_volume)

    def immersion_depth(self, gear_name: str, oil_volume: float) -> float:
        """Depth of the lowest point of a gear's tip circle below the static oil level [m].

        Parameters
        ----------
        gear_name : str
            Gear name (``"G2"``).
        oil_volume : float
            Oil volume [m3].
        """
        body = self.elements[gear_name]
        if body.kind != "gear":
            raise KeyError(f"{gear_name} is not a gear")
        return self.sump.immersion(self.oil_level_z(oil_volume), body.axis[1], body.info["r_a"])

    def oil_volumes(self, oil_volume: float) -> dict[str, float]:
        """Oil volume [m3] in every oil space at rest for a total oil volume [m3]."""
        vols = self.sump.space_oil_volumes(oil_volume)
        return {o.name: vols.get(o.node_id, 0.0) for o in self.oil_spaces}


    def housing_record(self) -> dict:
        """Key figures of the housing for ``housing.json`` (mm, dm3, kg, m2; see
        :func:`thermal_core.geometry.export.housing_record`)."""
        from thermal_core.geometry.export import housing_record

        return housing_record(self)

    @cached_property
    def element_table(self) -> pd.DataFrame:
        """One row per element part (see :meth:`ElementSet.table`)."""
        return self.elements.table()

    def segment_table(self) -> pd.DataFrame:
        """One row per housing segment (the ``segments.csv`` columns and more)."""
        rows = []
        for s in self.segments:
            rows.append({
                "id": f"{s.group},{s.element}", "name": s.name, "group": s.group,
                "element": s.element, "zone": s.zone_kind, "components": " ".join(s.components),
                "y0_m": s.y0, "y1_m": s.y1, "mass_kg": s.mass, "volume_m3": s.volume,
                "outer_area_m2": s.outer_area, "inner_area_m2": s.inner_area,
                "outer_area_vertical_m2": s.outer_areas["vertical"],
                "outer_area_up_m2": s.outer_areas["up"],
                "outer_area_down_m2": s.outer_areas["down"],
                "L_vertical_m": s.characteristic_lengths["vertical"],
                "L_up_m": s.characteristic_lengths["up"],
                "L_down_m": s.characteristic_lengths["down"],
                "holds": " ".join(s.holds),
            })
        return pd.DataFrame(rows)

    def oil_space_table(self) -> pd.DataFrame:
        """One row per oil space (the ``oil_spaces.csv`` columns and more)."""
        rows = []
        for o in self.oil_spaces:
            rows.append({
                "id": f"{o.group},{o.y_position}", "name": o.name, "group": o.group,
                "y_position": o.y_position, "radial_position": o.radial_position,
                "zone": o.zone_kind, "y0_m": o.y0, "y1_m": o.y1,
                "free_volume_m3": o.free_volume, "volume_m3": o.volume,
                "wall_area_m2": o.wall_area, "z_min_m": o.z_min,
                "bounding_elements": " ".join(o.bounding_elements),
            })
        return pd.DataFrame(rows)

    def summary(self) -> dict:
        """Key figures (SI units) for reports."""
        return {
            "name": self.name, "groups": len(self.profiles),
            "housing_volume_m3": self.housing.volume,
            "housing_mass_kg": sum(s.mass for s in self.segments),
            "housing_outer_area_m2": self.housing.outer_area,
            "housing_inner_area_m2": self.housing.inner_area,
            "cavity_volume_m3": self.cavity.volume,
            "free_volume_m3": self.cavity.free_volume,
            "element_mass_kg": self.elements.mass,
            "segments": len(self.segments), "oil_spaces": len(self.oil_spaces),
            "contacts": len(self.contacts),
            "oil_level_z_m": self.oil_level_z(self.gearbox.config.oil_volume),
        }

    def export(self, out_dir) -> dict[str, Path]:
        """Write housing.stl, segments.csv, oil_spaces.csv, contacts.csv, housing.png."""
        from thermal_core.geometry.export import export_geometry

        return export_geometry(self, out_dir)


def _segment_solid(slabs, centers, node_id: int):
    """The triangulated solid of a housing segment (what :meth:`HousingSegment.mesh` calls).

    A function of the slabs, not a method of the geometry: a segment holding a bound method
    would make geometry -> ``segment_grid`` (an object array, which Python's cycle collector
    cannot look into) -> segment -> geometry a cycle that is never freed, one geometry per
    design of a study."""
    from thermal_core.geometry.housing import to_trimesh
    from thermal_core.geometry.solids import region_solid

    return to_trimesh(region_solid(slabs, centers, node_id, "housing_segment"))


def build_geometry(gearbox) -> GearboxGeometry:
    """Geometry of a gearbox, built anew (a :class:`~thermal_core.model.GearboxModel` holds
    the one its calculations share).

    Parameters
    ----------
    gearbox : Gearbox or str or Path
        A built gearbox, or a shipped configuration name / TOML path.

    Raises
    ------
    GeometryError
        On colliding elements, bearings or seals outside the housing wall, gears outside
        the housing, or an oil volume larger than the free inner volume.
    """
    if isinstance(gearbox, (str, Path)):
        from thermal_core.gearbox import load_gearbox

        gearbox = load_gearbox(gearbox)
    return GearboxGeometry(gearbox)

