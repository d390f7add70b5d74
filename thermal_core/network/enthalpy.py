"""Enthalpy (capacity) flows of the oil-air mixture between subspaces (paper Eq. 8).

The paper adds the enthalpy flows ``H = Cdot (T_from - T_to)`` of the oil-air mixture that
the rotating parts move between subspaces, without giving their model. This module's
model (Assumption, documented here and in the README):

* **Mesh pumping.** Each gear of a stage carries the mixture of its own subspace in its
  tooth spaces through the mesh into the mating gear's subspace; the same volume returns
  (the subspaces keep their volume), so every gear gives a pair of opposite flows of equal
  capacity rate and the set is mass balanced. The volume rate is the tooth-space volume
  passing per second, ``Q = phi_fill * (pi/4)(d_a^2 - d_f^2) b * 0.5 * n``, where 0.5 is the
  tooth-space share of the tooth annulus and ``phi_fill`` the fraction of the tooth-space
  volume that is exchanged (Assumption: ``MESH_EXCHANGE_FILL`` = 0.5).
* **Axial exchange.** Neighbouring subspaces of one group exchange mixture across their
  interface at a velocity ``AXIAL_EXCHANGE_FACTOR`` times the surface speed of the fastest
  rotating part of the group at the interface (Assumption: 0.01, i.e. 1 % of the surface
  speed), again as a pair of opposite flows.

The capacity rate is ``Cdot = rho_mix cp_mix Q`` with the mixture of the *source* space
(properties mixed linearly by oil volume fraction, physics.md 7.2). With the pair of equal
flows the exchange acts like a conductance of ``Cdot`` between the two spaces.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from thermal_core.network.compiled import capacity_flow_rates
from thermal_core.properties.mixture import mist_properties

__all__ = [
    "capacity_flows",
    "flow_plan",
    "MESH_EXCHANGE_FILL",
    "AXIAL_EXCHANGE_FACTOR",
    "tooth_space_volume_rate",
    "axial_exchange_volume_rate",
]

#: Fraction of the tooth-space volume exchanged through the mesh per tooth passage [-].
#: Assumption: no published value for splash-lubricated EV gearboxes.
MESH_EXCHANGE_FILL = 0.5
#: Axial exchange velocity as a fraction of the surface speed of the rotating part [-].
#: Assumption.
AXIAL_EXCHANGE_FACTOR = 0.01


def tooth_space_volume_rate(omega, d_a, d_f, b, fill=MESH_EXCHANGE_FILL):
    """Volume of mixture carried through the mesh by one gear per second [m3/s].

    Parameters
    ----------
    omega : array_like
        Gear speed [rad/s] (sign ignored)
    d_a, d_f : array_like
        Tip and root diameters [m]
    b : array_like
        Face width [m]
    fill : float
        Exchanged fraction of the tooth-space volume [-]

    Returns
    -------
    Q : ndarray
        Volume rate [m3/s], ``fill * 0.5 * pi/4 (d_a^2 - d_f^2) b * |omega|/(2 pi)``.
    """
    annulus = 0.25 * np.pi * (np.asarray(d_a) ** 2 - np.asarray(d_f) ** 2) * np.asarray(b)
    return fill * 0.5 * annulus * np.abs(np.asarray(omega, dtype=float)) / (2.0 * np.pi)


def axial_exchange_volume_rate(surface_speed, area, factor=AXIAL_EXCHANGE_FACTOR):
    """Volume rate across an interface between neighbouring subspaces [m3/s].

    ``Q = factor * |u| * A`` with ``u`` the surface speed of the fastest rotating part at
    the interface [m/s] and ``A`` the interface area [m2].
    """
    return factor * np.abs(np.asarray(surface_speed, dtype=float)) * np.asarray(area)


def capacity_flows(net, alpha_oil: np.ndarray, props: dict, T_oil_K: np.ndarray,
                   omega: np.ndarray, mist=None) -> np.ndarray:
    """Capacity rates of all flows of a network for all steps [W/K] (paper Eq. 8).

    Parameters
    ----------
    net : thermal_core.network.model.ThermalNetwork
        Flow ends (``flow_from``, ``flow_to``: node indices), kinds and parameters.
    alpha_oil, T_oil_K : ndarray (steps, n_oil)
        Oil volume fraction [-] and temperature [K] of every oil-air subspace.
    props : dict
        Oil ``rho_oil``, ``nu_oil``, ``k_oil``, ``cp_oil`` at ``T_oil_K`` (steps, n_oil).
    omega : ndarray (steps, n_shafts)
        Shaft speeds [rad/s].
    mist : MistProperties, optional
        The mist properties of every oil-air subspace (steps, n_oil) when already evaluated
        (:attr:`thermal_core.network.conductances.ConductanceState.mist`); else from the
        arguments above.

    Returns
    -------
    ndarray (steps, n_flows)
        The same capacity rate in both directions of a pair (mean of the two mixtures), so
        the flows balance at every node and conserve energy; a coolant-loop flow (kind 2,
        :mod:`thermal_core.motor.coupling`) at its constant ``m_dot c_p`` (``flow_param[:, 0]``).

    Notes
    -----
    The index arrays and mesh prefactors are prepared once per network; the rates are
    computed by the compiled kernel
    :func:`thermal_core.network.compiled.capacity_flow_rates` with the operations of
    :func:`tooth_space_volume_rate` and :func:`axial_exchange_volume_rate` (bitwise the
    same rates).
    """
    plan = net.flow_plan
    steps = omega.shape[0]
    out = np.empty((steps, plan.row.size))
    out[:] = plan.row                          # coolant loop: constant m_dot c_p
    if plan.col.size == 0:
        return out
    if mist is None:
        mist = mist_properties(alpha_oil, T_oil_K, props["rho_oil"], props["nu_oil"],
                               props["k_oil"], props["cp_oil"])
    f = np.float64
    capacity_flow_rates(out, plan.col, plan.mesh, plan.shaft, plan.prefactor, plan.radius,
                        plan.area, plan.o_from, plan.o_to, AXIAL_EXCHANGE_FACTOR,
                        np.ascontiguousarray(omega, dtype=f),
                        np.ascontiguousarray(mist.rho, dtype=f),
                        np.ascontiguousarray(mist.cp, dtype=f))
    return out


@dataclass(frozen=True, eq=False)
class _FlowPlan:
    """The static part of :func:`capacity_flows` of one network: the coolant-loop row, and
    per oil-air flow its column, kind, shaft column, mesh prefactor ``fill * 0.5 *
    annulus`` (:func:`tooth_space_volume_rate`), axial radius and area, and end spaces."""

    row: np.ndarray
    col: np.ndarray
    mesh: np.ndarray
    shaft: np.ndarray
    prefactor: np.ndarray
    radius: np.ndarray
    area: np.ndarray
    o_from: np.ndarray
    o_to: np.ndarray


def flow_plan(net) -> _FlowPlan:
    """The static part of :func:`capacity_flows` of a network (held by the network as
    :attr:`~thermal_core.network.model.ThermalNetwork.flow_plan`, prepared once)."""
    k = net.flow_from.size
    row = np.zeros(k)
    oil = net.flow_kind < 2
    row[~oil] = net.flow_param[~oil, 0]
    param = np.asarray(net.flow_param[oil], dtype=float).reshape(-1, 4)
    mesh = net.flow_kind[oil] == 0
    prefactor = np.zeros(mesh.size)
    p = param[mesh]
    annulus = 0.25 * np.pi * (np.asarray(p[:, 1]) ** 2 - np.asarray(p[:, 2]) ** 2) * p[:, 3]
    prefactor[mesh] = MESH_EXCHANGE_FILL * 0.5 * annulus
    ends = [np.searchsorted(net.oil_nodes, e) for e in (net.flow_from[oil], net.flow_to[oil])]
    i64, f64 = np.int64, np.float64
    c = np.ascontiguousarray
    return _FlowPlan(row, c(np.flatnonzero(oil), dtype=i64), c(mesh, dtype=np.bool_),
                     c(param[:, 0].astype(int), dtype=i64), c(prefactor, dtype=f64),
                     c(param[:, 3], dtype=f64), c(param[:, 1], dtype=f64),
                     c(ends[0], dtype=i64), c(ends[1], dtype=i64))
