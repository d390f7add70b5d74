"""Linkage of the motor, inverter and coolant loop to the gearbox network.

The drive unit joins the gearbox where the gearbox's ``[boundaries]`` already end
(:mod:`thermal_core.network.boundaries`):

* ``[boundaries.input_shaft] kind = "node"`` with ``node = "motor.rotor_shaft"``: the input
  shaft's spline end joins the template's rotor shaft (a free node then, no longer held at
  ``temperature_C``) through ``conductance_W_per_K`` (type 28); :func:`spline_conductance`
  gives the value of a spline or press fit;
* ``[boundaries.mounting_flange] kind = "motor_housing"``: the flange segments join the
  template's free ``motor.housing`` node over ``contact_fraction`` of their end walls with
  ``h_contact_W_per_m2K`` (type 29);
* the coolant loop: ``coolant.inlet`` (held at the inlet temperature: the vehicle's radiator
  or chiller) -> ``coolant.inverter`` (with an inverter) -> ``coolant.jacket`` ->
  ``coolant.oil_cooler`` (with ``oil_cooler_UA_W_per_K`` > 0; a counter-flow cooler lumped
  to one UA on the gearbox's sump oil space) -> back to the inlet. Each is an enthalpy flow
  ``m_dot c_p (T_from - T_to)`` into its downstream node (paper Eq. 8, as the oil flows);
  the return flow into the held inlet carries the heat the loop removes, so the energy
  account closes with it as ``to_boundary_energy_J``.

Without those boundary kinds the motor is a network of its own beside the gearbox (coupled
only if the oil cooler is on). The coolant nodes' volumes are Assumptions
(:data:`COOLANT_VOLUMES_M3`; the jacket's from its channel).
"""

from __future__ import annotations

import numpy as np

from thermal_core.errors import ConfigError
from thermal_core.motor.inverter import inverter_network
from thermal_core.motor.template import motor_geometry, motor_network
from thermal_core.network.boundaries import _contact, _row, input_side

__all__ = ["DriveUnitSet", "drive_unit_set", "spline_conductance", "coolant_capacity_rate",
           "COOLANT_VOLUMES_M3", "ROTOR_SHAFT", "MOTOR_HOUSING"]

#: Node names the gearbox's boundaries hook onto.
ROTOR_SHAFT = "motor.rotor_shaft"
MOTOR_HOUSING = "motor.housing"
#: Coolant held in the inverter's cold plate and in the oil cooler [m3]. Assumption.
COOLANT_VOLUMES_M3 = {"coolant.inverter": 0.15e-3, "coolant.oil_cooler": 0.15e-3}


def spline_conductance(diameter_m: float, length_m: float, h_contact_W_per_m2K: float) -> float:
    """Conductance of a spline or press fit ``h pi d L`` [W/K] (plane contact resistance,
    Bergman et al., Fundamentals of Heat and Mass Transfer, sec. 3.1.4).

    Notes
    -----
    ``h`` of fitted steel joints lies in the [GK] band 1e3-1e4 W/(m2 K) (physics.md 7.3); a
    spline touches on part of its flanks only, so the lower half of the band is the usual
    Assumption. The conduction along the two shafts to the joint is in the shaft nodes.

    Examples
    --------
    >>> round(spline_conductance(0.025, 0.030, 3000.0), 3)   # vw_id3_drive_unit
    7.069
    """
    return float(h_contact_W_per_m2K * np.pi * diameter_m * length_m)


def coolant_capacity_rate(coolant) -> float:
    """``m_dot c_p = rho V_dot c_p`` of the loop [W/K].

    Examples
    --------
    >>> from types import SimpleNamespace as NS
    >>> round(coolant_capacity_rate(NS(rho=1045.0, cp=3530.0, flow=8e-3 / 60)), 1)
    491.8
    """
    return float(coolant.rho * coolant.flow * coolant.cp)


class DriveUnitSet:
    """Nodes, contacts, held temperatures and coolant flows of a drive unit."""

    def __init__(self, nodes, contacts, fixed_K, flows, oil_space):
        self.nodes, self.contacts, self.fixed_K = nodes, contacts, fixed_K
        self.flows = flows            # (from name, to name, capacity rate [W/K])
        self.oil_space = oil_space    # the oil cooler's oil space ("" without)


def _origin(cfg, nodes_all):
    """Drawing origin beyond the input shaft's outer end and the direction along y."""
    side = input_side(cfg, cfg.boundaries.input_shaft.end)
    sel = (nodes_all["kind"] == "shaft_segment") & (nodes_all["element"] == cfg.input_shaft)
    seg = nodes_all.loc[sel]
    sign = -1.0 if side == "y_min" else 1.0
    end = seg.loc[seg["y_m"].idxmin() if sign < 0 else seg["y_m"].idxmax()]
    return (float(end["x_m"]), float(end["y_m"]) + sign * 0.05, float(end["z_m"])), sign


def _oil_cooler_space(du, layout, names) -> str:
    """The oil space the cooler draws from: configured, or the one of the deepest-dipping
    gear (the sump)."""
    name = du.coolant.oil_cooler_space
    if name:
        if name not in names:
            raise ConfigError("coolant.oil_cooler_space", name, "unknown oil space (known: "
                              + ", ".join(n for n in names if n.startswith("O")) + ")")
        return name
    gear = max(layout.static_immersion, key=layout.static_immersion.get)
    return layout.gear_oil_name[gear]


def drive_unit_set(gearbox, nodes_all, layout) -> DriveUnitSet | None:
    """The drive unit of ``gearbox.config.drive_unit`` as network rows (None without)."""
    cfg = gearbox.config
    du = cfg.drive_unit
    if du is None:
        return None
    origin, sign = _origin(cfg, nodes_all)
    nodes, contacts = motor_network(du.motor, du.coolant, cfg.input_shaft, origin, sign)
    chain = ["coolant.jacket"]
    if du.inverter is not None:
        x, y, z = origin
        n_i, c_i = inverter_network(du.inverter, (x, y, z + 0.25))
        nodes += n_i
        contacts += c_i
        chain.insert(0, "coolant.inverter")
    oil = ""
    if du.coolant.oil_cooler_ua > 0:
        oil = _oil_cooler_space(du, layout, set(nodes_all["name"].tolist()))
        chain.append("coolant.oil_cooler")
        contacts.append(_contact(oil, "oil_space", "coolant.oil_cooler", "coolant", 0.0,
                                 conductance=du.coolant.oil_cooler_ua))
    g = motor_geometry(du.motor)
    vol = dict(COOLANT_VOLUMES_M3)
    vol["coolant.jacket"] = (du.motor.jacket_channel_height * 2 * np.pi
                             * (g.r_out + 0.5 * du.motor.jacket_channel_height)
                             * du.motor.stack_length)
    x, y, z = origin
    for i, name in enumerate(["coolant.inlet", *chain]):
        r = _row(name, "coolant", "coolant", xyz=(x + 0.05 * (i + 1), y, z - 0.2))
        r.update(mass_kg=du.coolant.rho * vol.get(name, 0.0), c_J_per_kgK=du.coolant.cp)
        nodes.append(r)
    cdot = coolant_capacity_rate(du.coolant)
    loop = ["coolant.inlet", *chain, "coolant.inlet"]
    flows = [(a, b, cdot) for a, b in zip(loop[:-1], loop[1:], strict=True)]
    return DriveUnitSet(nodes, contacts, {"coolant.inlet": du.coolant.inlet_temperature},
                        flows, oil)
