"""Oil sump under the lowest group: a box of the planar arrangement (``[housing.sump]``).

The paper's housing (section 3.2) is the tightest monotone contour per group, so it has no
sump: the oil charge stands high in the lowest wheel. A real housing has a sump under the
lowest group. It is modelled here as an exact part of the planar arrangement, not as an
additive node: in every slab of its axial range the cavity of the lowest group ``k`` is the
union of its disc and the rectangle ``x0 <= x <= x1, z_floor <= z <= z_top`` (``z_top`` the
group's axis, so the box is the lower half of the housing made flat-bottomed and deepened);
the wall is the same rectangle dilated by the wall thickness ``t`` sideways and downwards and
over ``[y0 - t, y1 + t]`` (end walls). Points in a box belong to group ``k``. The box
boundaries are four straight lines per slab, which the arrangement already handles (it cuts
circles and lines at their analytic intersections), so every volume, area, moment and
contact stays exact and closed-form, the box is split into the existing oil spaces
``O<k>,<pos>`` and housing segments ``H<k>,<pos>`` by the zones it spans, and the network
keeps its nodes and Table 2 link types (oil-oil 3, oil-housing 6, housing-housing 4,
housing-ambient 7) with larger volumes and areas. Why not an additive region with its own
node: the sump is one fluid with the oil space above it (no interface to model), and the
oil model (:mod:`thermal_core.oil_state`) needs the chamber of the wheel to include its sump.

Plan extent (defaults): x centred on the group axis over the cavity diameter ``2 R`` of the
group's widest band (the box sides are tangent to the cavity disc at the axis height), y over
that band (the axial range where the inner contour has its maximum radius, the largest gear
with its axial clearance). Explicit ``width_mm``, ``y_mm``, ``length_mm`` must keep the box
inside that band and ``width <= 2 R`` (so the box top lies inside the disc); otherwise a
:class:`GeometryError` names the key.

Floor rules
-----------
* ``rule = "depth"``: the floor lies ``depth_mm`` below the lowest point of the group's
  cavity (the tip circle bottom of the largest gear minus the radial gear clearance).
* ``rule = "auto"`` (also ``sump = "auto"``): the floor is lowered until the configured oil
  volume at rest stands a target dip ``h*`` above the tip circle bottom of the lowest wheel:
  ``h* = min(n * h_t, r_a / 6)`` with ``h_t = r_a - r_f`` the tooth depth and ``n =
  dip_tooth_depths`` (default 2). Sources: *The Tribology Handbook* (Neale, ed.), section C16
  "Dip, splash systems": "In general, gears dip into oil for twice tooth depth, to provide
  sufficient splash for pinions, bearings, etc. and to reduce churning loss to a minimum";
  Chinese machine-design teaching (Harbin Engineering University course notes on gear
  drives): oil bath for v <= 12 m/s, lowest level one full tooth depth (>= 10 mm), highest
  level at most 1/3 to 1/6 of the wheel radius; the stricter 1/6 is the cap here (EV wheels
  run above 12 m/s at top speed). "1-3 modules at high circumferential speed" (Niemann/Winter
  Maschinenelemente II) could not be checked [GK]. Lowering the floor by ``d`` adds exactly
  the prism ``A_plan d`` below the old floor, so ``d = (V - V_0(z*)) / A_plan`` with ``V_0``
  the free volume below the target level for the floor at the cavity bottom (one pass,
  clipped to ``d >= 0``: when even that floor leaves the oil below the target, the dip is
  smaller than ``h*``).
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from thermal_core.geometry.collision import Finding
from thermal_core.geometry.errors import GeometryError
from thermal_core.geometry.tolerance import tol

__all__ = ["SumpBox", "build_sump_box", "sump_box_and_slabs", "rebox_slabs", "target_dip",
           "lowest_wheel"]


@dataclass(frozen=True)
class SumpBox:
    """The sump box of the lowest group (SI units, global x, y, z).

    ``k`` is the row of the group in the centres array; the cavity rectangle is
    ``[x0, x1] x [z_floor, z_top]`` over ``[y0, y1]``, the wall rectangle that dilated by
    ``wall`` sideways and downwards over ``[y0 - wall, y1 + wall]``.
    """

    group: int
    k: int
    x0: float
    x1: float
    z_floor: float
    z_top: float
    y0: float
    y1: float
    wall: float
    depth: float
    rule: str
    wheel: str
    target_dip: float | None = None

    @property
    def cavity_rect(self) -> tuple[float, float, float, float]:
        return (self.x0, self.x1, self.z_floor, self.z_top)

    @property
    def outer_rect(self) -> tuple[float, float, float, float]:
        t = self.wall
        return (self.x0 - t, self.x1 + t, self.z_floor - t, self.z_top)

    @property
    def outer_y(self) -> tuple[float, float]:
        return (self.y0 - self.wall, self.y1 + self.wall)

    @property
    def plan_area(self) -> float:
        """Horizontal area of the sump floor [m2]."""
        return (self.x1 - self.x0) * (self.y1 - self.y0)

    @property
    def box_volume(self) -> float:
        """Volume of the cavity box (disc part included) [m3]."""
        return self.plan_area * (self.z_top - self.z_floor)

    def slab_boxes(self, ym: float):
        """``(cavity box, wall box)`` of a slab with mid-plane ``ym``: ``(k, x0, x1, z0, z1)``
        or None."""
        cb = (self.k, *self.cavity_rect) if self.y0 < ym < self.y1 else None
        oy0, oy1 = self.outer_y
        ob = (self.k, *self.outer_rect) if oy0 < ym < oy1 else None
        return cb, ob

    def cuts(self) -> tuple[float, ...]:
        """Axial positions where the box changes the cross-section [m]."""
        return (self.y0, self.y1, *self.outer_y)

    def manifolds(self):
        """``(wall box, cavity box)`` as :class:`manifold3d.Manifold` cubes [m].

        The boxes' side faces are tangent to the group's cylinders at the axis height (their
        top edge on the tangent line) and their end faces lie in the planes of the contour's
        steps: a union along shared lines and planes leaves pinched vertices that an STL file
        (vertices merged by position) cannot carry. The cubes therefore stop
        :data:`_MESH_GAP` short of the axis and of both ends. This is the exported mesh only
        (about 1e-8 m3 less wall); volumes, masses and areas come from the exact solids.
        """
        import manifold3d as m3d

        def cube(rect, y0, y1):
            x0, x1, z0, z1 = rect
            z1, y0, y1 = z1 - _MESH_GAP, y0 + _MESH_GAP, y1 - _MESH_GAP
            return m3d.Manifold.cube((x1 - x0, y1 - y0, z1 - z0)).translate((x0, y0, z0))

        return (cube(self.outer_rect, *self.outer_y),
                cube(self.cavity_rect, self.y0, self.y1))


#: Meshing tolerance [m]: the sump boxes stop this far below the axis (see ``manifolds``).
_MESH_GAP = 1e-6


def lowest_wheel(gearbox, elements, group) -> str:
    """The gear of ``group`` whose tip circle reaches lowest (the wheel that dips)."""
    gears = [c.name for s in group.shaft_systems for c in s.components[1:]
             if elements[c.name].kind == "gear"]
    if not gears:
        raise GeometryError(f"housing.sump: the lowest group {group.index} holds no gear")
    return min(gears, key=lambda g: elements[g].axis[1] - elements[g].info["r_a"])


def target_dip(body, n_tooth_depths: float) -> float:
    """Target immersion of a wheel at rest: ``min(n (r_a - r_f), r_a / 6)`` [m]."""
    r_a, r_f = body.info["r_a"], body.info["r_f"]
    return min(n_tooth_depths * (r_a - r_f), r_a / 6.0)


def _band(profile) -> tuple[float, float]:
    """Axial range of the widest band of a group's inner contour [m]."""
    top = np.flatnonzero(profile.r_inner >= profile.r_max - tol.length)
    return float(profile.ys[top[0]]), float(profile.ys[top[-1] + 1])


def _plan(cfg, gearbox, profile, zoning) -> tuple[float, float, float, float]:
    """``(x0, x1, y0, y1)`` of the box, checked against the group's contour."""
    r = profile.r_max
    b0, b1 = _band(profile)
    width = 2.0 * r if cfg.width is None else cfg.width
    y0 = b0 if cfg.y0 is None else cfg.y0
    y1 = (b1 if cfg.y0 is None else y0 + (b1 - b0)) if cfg.length is None else y0 + cfg.length
    if width > 2.0 * r + tol.length:
        raise GeometryError(f"housing.sump.width_mm = {width*1e3:g}: must be <= the cavity "
                            f"diameter {2e3*r:.6g} of group {profile.group}")
    if y0 < b0 - tol.length or y1 > b1 + tol.length:
        key = "y_mm" if cfg.y0 is not None and y0 < b0 - tol.length else "length_mm"
        raise GeometryError(f"housing.sump.{key}: the sump [{y0*1e3:g}, {y1*1e3:g}] mm must lie "
                            f"within the widest band [{b0*1e3:.6g}, {b1*1e3:.6g}] mm of group "
                            f"{profile.group}")
    t = gearbox.config.housing.wall_thickness
    if y0 - t < zoning.y0 - tol.length or y1 + t > zoning.y1 + tol.length:
        out = max(zoning.y0 - (y0 - t), (y1 + t) - zoning.y1)  # how far a wall sticks out
        msg = (f"housing.sump.y_mm: the sump's end walls leave the housing of group "
               f"{profile.group} by {out * 1e3:.2f} mm")
        raise GeometryError(msg, findings=(Finding(1, float(out), msg),))
    xc = profile.axis[0]
    return xc - 0.5 * width, xc + 0.5 * width, y0, y1


def _box(gearbox, profile, k, plan, depth, rule, wheel, dip=None) -> SumpBox:
    x0, x1, y0, y1 = plan
    zc = profile.axis[1]
    return SumpBox(profile.group, k, x0, x1, zc - profile.r_max - depth, zc, y0, y1,
                   gearbox.config.housing.wall_thickness, depth, rule, wheel, dip)


def rebox_slabs(slabs: list, box: SumpBox) -> list:
    """The slabs of a box with the same axial extent as that of ``slabs`` but another floor:
    the same slabs with the cavity and wall boxes of ``box`` (the cuts of a box depend on
    its axial extent and wall only)."""
    out = []
    for s in slabs:
        cbox, obox = box.slab_boxes(0.5 * (s.y0 + s.y1))
        out.append(replace(s, cbox=cbox, obox=obox))
    return out


def build_sump_box(gearbox, elements, profiles, zonings, registry, fills) -> SumpBox | None:
    """The :class:`SumpBox` of a gearbox (None without ``[housing.sump]``).

    Parameters
    ----------
    fills : dict
        Solid fraction of every element region id (for the auto rule's free volume).
    """
    return sump_box_and_slabs(gearbox, elements, profiles, zonings, registry, fills)[0]


def sump_box_and_slabs(gearbox, elements, profiles, zonings, registry, fills):
    """``(box, slabs)``: :func:`build_sump_box` and, where the auto rule has built the
    slabs of the box with its floor at the cavity bottom, the slabs of the final box
    ``(slabs, centers)`` as :func:`~thermal_core.geometry.regions.build_slabs` returns
    them (:func:`rebox_slabs`); else None."""
    cfg = gearbox.config.housing.sump
    if cfg is None:
        return None, None
    groups = list(gearbox.groups)
    k = int(np.argmin([profiles[g.index].axis[1] - profiles[g.index].r_max for g in groups]))
    group = groups[k]
    prof = profiles[group.index]
    plan = _plan(cfg, gearbox, prof, zonings[group.index])
    wheel = lowest_wheel(gearbox, elements, group)
    if cfg.rule == "depth":
        return _box(gearbox, prof, k, plan, cfg.depth, "depth", wheel), None
    from thermal_core.geometry.regions import build_slabs
    from thermal_core.geometry.sump import free_volume_below

    body = elements[wheel]
    dip = target_dip(body, cfg.dip_tooth_depths)
    zero = _box(gearbox, prof, k, plan, 0.0, "auto", wheel, dip)
    slabs, centers = build_slabs(gearbox, elements, profiles, zonings, registry, zero)
    z_star = body.axis[1] - body.info["r_a"] + dip
    depth = max(0.0, (gearbox.config.oil_volume
                      - free_volume_below(slabs, centers, fills, z_star)) / zero.plan_area)
    box = _box(gearbox, prof, k, plan, depth, "auto", wheel, dip)
    return box, (rebox_slabs(slabs, box), centers)
