"""The cheap checks of a gearbox design, before any simulation (milliseconds per design).

:func:`cheap_checks` builds the configuration of a design and computes, without the
thermal network, the normalised constraints (feasible when ``g <= 0``):

* ``ratio``: ``|i / i_target - 1| / tolerance - 1``;
* ``root_safety``, ``flank_safety``: ``1 - S / S_min`` of the simplified ISO 6336 safeties
  at the motor's peak torque (:func:`safeties`);
* ``geometry``: the deepest overlap of two elements (or an element and a housing wall)
  over :data:`OVERLAP_SCALE_M`, from the element shapes and group outlines
  (:func:`thermal_core.geometry.collision.find_collisions`, the check the full geometry
  makes first);
* ``envelope``: ``max over x, y, z of extent / allowed extent - 1``: the housing's
  bounding box inside the installation envelope.

and the extras the optional objectives use (mass of the internals, package volume,
minimum strength margin). :func:`screen_gearbox_design` is the ``screen`` of the
gearbox :class:`~optimizer.spec.ProblemSpec`. :func:`checked_design` also returns the
element shapes and group outlines it built, which the design's
:class:`~thermal_core.model.GearboxModel` takes instead of building them again.

:func:`first_checks` are the ``ratio`` and the two safeties alone (the configuration and the
gear pairs, about a quarter of the screen's time: no element shapes, no collision search),
the first stage of the problem's :class:`~optimizer.screening.StagedScreen`. The gearbox
of the last design a process built is kept (:func:`_gearbox`), so that the whole screen
after a passed first stage does not build it again.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from optimizer.gearbox.design_space import DesignSpace, design_to_config

__all__ = ["CHEAP_CONSTRAINTS", "OVERLAP_SCALE_M", "PEAK_Z_NT", "PEAK_Y_NT", "S_MIN_ROOT",
           "S_MIN_FLANK", "ScreenContext", "envelope_extents", "safeties", "cheap_checks",
           "checked_design", "first_checks", "screen_gearbox_design", "screen_gearbox_first"]

#: Constraints known before the simulation.
CHEAP_CONSTRAINTS = ("geometry", "ratio", "root_safety", "flank_safety", "envelope")
#: Overlap depth that counts as a violation of 1 in the ``geometry`` constraint [m].
OVERLAP_SCALE_M = 0.010
#: Life factors for the motor's peak torque, a short-time load: the static values of
#: ISO 6336-2/-3 for case-hardened steels (Z_NT = 1.6, Y_NT = 2.5 at N_L <= 1e5 and 1e3).
#: Assumption: the peak torque acts for few load cycles over the life.
PEAK_Z_NT = 1.6
PEAK_Y_NT = 2.5
#: Minimum safeties (simplified ISO 6336), as set in the design brief.
S_MIN_ROOT = 1.4
S_MIN_FLANK = 1.1


@dataclass(frozen=True)
class ScreenContext:
    """What the cheap checks need besides the design: the space and the allowed extents [m]."""

    space: DesignSpace
    allowed_extents_m: tuple[float, float, float]


def envelope_extents(profiles) -> np.ndarray:
    """Extent (x, y, z) of the housing's bounding box [m], from the group outer contours."""
    prof = profiles.values()
    lo = np.min([[p.axis[0] - p.r_outer_max, p.y0, p.axis[1] - p.r_outer_max] for p in prof],
                axis=0)
    hi = np.max([[p.axis[0] + p.r_outer_max, p.y1, p.axis[1] + p.r_outer_max] for p in prof],
                axis=0)
    return hi - lo


def safeties(gearbox) -> tuple[float, float]:
    """Lowest root and flank safety over the stages at the motor's peak torque [-]."""
    from thermal_core.gear_strength import STEEL_18CRNIMO7_6, safety_factors

    motor = gearbox.config.motor
    T_peak = motor.max_torque_Nm if motor is not None else 0.0
    torques = gearbox.shaft_torques(T_peak)
    s_root, s_flank = np.inf, np.inf
    for st in gearbox.stages:
        sh1, sh2, sf1, sf2 = safety_factors(st.geometry, float(torques[st.pinion.shaft]),
                                            STEEL_18CRNIMO7_6, Z_NT=PEAK_Z_NT, Y_NT=PEAK_Y_NT)
        s_root = min(s_root, float(sf1), float(sf2))
        s_flank = min(s_flank, float(sh1), float(sh2))
    return s_root, s_flank


def _shapes(gearbox):
    """Zonings, elements and group outlines of a gearbox (the first, cheap steps of its
    geometry, as :class:`~thermal_core.geometry.GearboxGeometry` takes them)."""
    from thermal_core.geometry.elements import build_elements
    from thermal_core.geometry.housing import group_profile
    from thermal_core.geometry.zoning import zoning

    zonings = zoning(gearbox)
    elements = build_elements(gearbox, zonings)
    profiles = {g.index: group_profile(gearbox, g, elements, zonings[g.index])
                for g in gearbox.groups}
    return zonings, elements, profiles


def cheap_checks(ctx: ScreenContext, design: dict):
    """The gearbox, the cheap constraints and their extras of one design
    (:func:`checked_design` without the shapes).

    Returns
    -------
    (Gearbox, dict, dict, str)
        The gearbox, ``{constraint: g}`` of :data:`CHEAP_CONSTRAINTS`, extras
        (``total_ratio``, ``S_root_min``, ``S_flank_min``, ``mass_kg``,
        ``package_volume_dm3``, ``strength_margin``) and the first collision's text ("" if
        none). Raises ``ConfigError`` / ``GeometryError`` for a design that cannot be built.
    """
    return checked_design(ctx, design)[:4]


def checked_design(ctx: ScreenContext, design: dict):
    """:func:`cheap_checks` of one design and the shapes it built.

    Returns
    -------
    (Gearbox, dict, dict, str, tuple)
        As :func:`cheap_checks`, and ``(zonings, elements, profiles)`` of the gearbox (the
        ``shapes`` of :class:`~thermal_core.geometry.GearboxGeometry`).
    """
    from thermal_core.geometry.collision import find_collisions

    space = ctx.space
    gb = _gearbox(space, design)
    first, s_root, s_flank = _first(space, gb)
    shapes = _shapes(gb)
    _, elements, profiles = shapes
    found = find_collisions(gb, elements, profiles)
    ext = envelope_extents(profiles)
    margin = min(s_root / S_MIN_ROOT, s_flank / S_MIN_FLANK) - 1.0
    g = {
        "geometry": max((f.depth for f in found), default=0.0) / OVERLAP_SCALE_M,
        **first,
        "envelope": float(np.max(ext / np.asarray(ctx.allowed_extents_m))) - 1.0,
    }
    extra = {
        "total_ratio": gb.total_ratio,
        "S_root_min": s_root,
        "S_flank_min": s_flank,
        "mass_kg": float(elements.mass),
        "package_volume_dm3": float(np.prod(ext)) * 1e3,
        "strength_margin": float(margin),
    }
    return gb, g, extra, (found[0].message if found else ""), shapes


def _first(space: DesignSpace, gb) -> tuple[dict, float, float]:
    """``ratio``, ``root_safety`` and ``flank_safety`` of a gearbox, and its two safeties."""
    ratio_err = abs(gb.total_ratio / space.target_ratio - 1.0)
    s_root, s_flank = safeties(gb)
    return {"ratio": ratio_err / space.ratio_tolerance - 1.0,
            "root_safety": 1.0 - s_root / S_MIN_ROOT,
            "flank_safety": 1.0 - s_flank / S_MIN_FLANK}, s_root, s_flank


def first_checks(ctx: ScreenContext, design: dict) -> dict:
    """``ratio``, ``root_safety`` and ``flank_safety`` of one design: the same numbers as
    :func:`checked_design` gives, from the configuration and the gear pairs alone."""
    return _first(ctx.space, _gearbox(ctx.space, design))[0]


#: (space, design key, gearbox) of the last design built in this process.
_LAST_GEARBOX: list = [None, None, None]


def _gearbox(space: DesignSpace, design: dict):
    """:func:`~optimizer.gearbox.design_space.design_to_config` of ``design``, the last one
    built (of the same space and design values) again instead of building it twice (a
    gearbox is not changed after its build; a design that raises is not kept)."""
    key = tuple(sorted(design.items()))
    last_space, last_key, gb = _LAST_GEARBOX
    if last_space is space and last_key == key:
        return gb
    gb = design_to_config(space, design)
    _LAST_GEARBOX[:] = [space, key, gb]
    return gb


def screen_gearbox_first(design: dict, *, ctx: ScreenContext) -> dict:
    """The first stage of the gearbox problem's screen: :func:`first_checks`."""
    return first_checks(ctx, design)


def screen_gearbox_design(design: dict, *, ctx: ScreenContext) -> dict:
    """The ``screen`` of the gearbox problem: the cheap constraints of ``design``."""
    _, g, _, _ = cheap_checks(ctx, design)
    return g
