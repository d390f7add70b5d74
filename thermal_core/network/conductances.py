"""Conductance of every link as a function of the state, vectorised over steps and links.

The link table is static (built once per topology by :mod:`thermal_core.network.build`);
:func:`evaluate_conductances` maps a state (shaft speeds, oil fractions, temperatures
for all steps at once) to an array ``G[steps, links]`` [W/K]. Each Table 2 type has one
vectorised kernel in the registry :data:`G_KERNELS` (convective types through their
coefficient kernels in :data:`H_KERNELS`); there is no loop over links.

Models per connection type (paper Table 2 IDs); sources in the functions called:

* conduction (1, 4, 19, 21): ``A / (L/2/k_a + L/2/k_b)``, centre-to-centre length L.
* fitted joints (14, 16, 23, 10, 8): contact conductance ``h_fit A`` in series with
  the conduction of both half bodies; for the seal lip on the shaft (8) only the shaft
  half conducts (the seal node is the lip contact zone where the friction heat arises).
  ``h_fit`` values are Assumptions ([GK] band
  1e3-1e4 W/(m2 K) for fitted steel-aluminium joints, physics.md 7.3).
* shaft end to ambient (2): adiabatic-tip fin (Incropera eq. 3.76) with rotating
  shaft convection in air (Kreith/Becker) combined with free convection.
* rotating parts to oil-air (5 shaft, 15 inner ring, 20 tooth, 22 body): Kreith/Becker
  rotating shaft (5) and Cobb & Saunders rotating disc (15, 20, 22) with oil-air mist
  properties mixed by the local oil volume fraction.
* flank to oil (18): tooth as flat plate normal to the flow (Jakob/Hilpert, as used
  by Fernandes' gear heat model) at the pitch-line velocity.
* bearing rollers / outer ring / seal to oil (13, 17, 9): Harris & Kotzalas [GK].
* oil-air to housing (6): flat plate (Incropera mixed boundary layer) at a splash
  velocity ``SPLASH_VELOCITY_FACTOR`` x the tip speed of the gear that stirs the
  space (Assumption), mist properties; at least free convection in liquid.
* oil to oil (3): conduction through the mist (the circulation is in the enthalpy
  flows, :mod:`thermal_core.network.enthalpy`).
* housing to ambient (7): free convection per face orientation (Churchill-Chu,
  VDI), mixed with forced flat-plate convection at the ambient air speed (n = 3),
  plus linearised radiation with the housing emissivity.
* rollers to rings (11, 12): Schäfer (FAG 1993) bearing conductance [GK].
* flank to flank (24): not a heat path in this model (G = 0, kept for the record);
  the mesh loss is put on both flanks instead.

Boundary types (25-30, ``[boundaries]``, :mod:`thermal_core.network.boundaries`):

* shaft end to drive coupling (25) and housing segment to mounting (29): contact
  conductance ``h_contact A`` over the joint (plane contact resistance ``R = 1/(h A)``,
  Bergman et al. sec. 3.1.4; ``h_contact`` from the configuration, [GK] band 1e3-1e4
  W/(m2 K) for bolted or fitted joints, physics.md 7.3).
* drive coupling to drive machine (26) and to ambient (27): the coupling as a fin
  between the coupling node and the drive machine's prescribed temperature, as a pi network
  (Bergman et al. Table 3.4 case C, :func:`~thermal_core.correlations.fin.G_fin_prescribed_tip`):
  ``G_26 = kA/L mL/sinh(mL)`` (-> plane-wall conduction ``kA/L`` when still),
  ``G_27 = sqrt(hPkA) tanh(mL/2)``; ``h`` as for a shaft end (Kreith/Becker rotating
  cylinder at the input shaft's speed mixed with free convection, plus radiation with the
  coupling's emissivity) at the coupling node's temperature.
* shaft end to external node (28): the configured conductance.
* mounting to ambient (30): free convection of a vertical plate (Churchill-Chu), mixed
  with forced convection at the ambient air speed as for the housing, plus linearised
  radiation with the plate's emissivity.

Motor template types (31-40, :mod:`thermal_core.motor`): the conductances fixed by the
geometry are computed by the template and given (31-34, 38-40); the air gap (35) by Becker &
Kaye at the rotor speed, each half link ``2 h A`` (the two halves in series give ``h A``),
and the end space (36, 37) by ``h = k1 (1 + k2 v^k3)`` at the rotor's peripheral speed
(:mod:`thermal_core.motor.correlations`), air properties at the air node's temperature.

Evaluation. The kernels of :data:`G_KERNELS` (:mod:`thermal_core.network.conductance_kernels`)
are the numpy reference.
:func:`evaluate_conductances` takes the links whose conductance depends on neither speed
nor temperature (conduction, fitted joints, contact, given, flank-flank) from a row
computed once per link table (:attr:`LinkTable.plan`), and the convective links of the
oil-air space (3, 5, 6, 9, 13, 15, 17, 18, 20, 22), the faces to ambient (7, 30), the
rotating cylinders in air (2, 26, 27) and the rollers to rings (11, 12) from the compiled
kernels of :mod:`thermal_core.network.compiled`, which perform the same operations element
by element (bitwise the same conductances where numpy's pow, exp and log are libm's,
checked by ``tests/unit/thermal_core/network/test_compiled.py``); the other types (motor
air gap and end space) through their kernel.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np

from thermal_core.compiled_math import kernel_array as _c  # the kernels' float arrays
from thermal_core.correlations.bearing_conductance import (
    OMEGA_MIN_SCHAEFER,
)
from thermal_core.correlations.fin import G_fin_adiabatic_tip, G_fin_prescribed_tip
from thermal_core.network.compiled import (
    OIL_BEARING,
    OIL_DISC,
    OIL_FLANK,
    OIL_HOUSING,
    OIL_OIL,
    OIL_SHAFT,
    air_face_conductances,
    mist_fields,
    oil_side_conductances,
    ring_conductances,
    rotating_cylinder_air_h,
)
from thermal_core.network.conductance_kernels import (
    G_KERNELS,
    H_FIT_W_PER_M2K,
    H_KERNELS,
    H_MIN_OIL_W_PER_M2K,
    ORIENTATIONS,
    SPLASH_VELOCITY_FACTOR,
    convective_coefficients,
)
from thermal_core.network.types import ConnectionType
from thermal_core.properties.mixture import MistProperties, _check_fraction, mist_properties

__all__ = [
    "LinkTable",
    "ConductanceState",
    "evaluate_conductances",
    "convective_coefficients",
    "G_KERNELS",
    "H_KERNELS",
    "H_FIT_W_PER_M2K",
    "SPLASH_VELOCITY_FACTOR",
    "H_MIN_OIL_W_PER_M2K",
    "ORIENTATIONS",
]

@dataclass(frozen=True)
class LinkTable:
    """Static parameters of all links (arrays of shape (m,); -1 / NaN where not used)."""

    type_id: np.ndarray
    area: np.ndarray              # contact or wetted area [m2]
    length: np.ndarray            # conduction length centre to centre [m]
    k_a: np.ndarray               # conductivity of side a [W/(m K)] (NaN for fluids)
    k_b: np.ndarray
    shaft: np.ndarray             # index of the shaft whose speed drives the convection
    speed_factor: np.ndarray      # omega_surface = speed_factor * omega_shaft
    radius: np.ndarray            # radius of the moving surface [m]
    char_length: np.ndarray       # characteristic length of the correlation [m]
    oil: np.ndarray               # index of the oil space of the link
    surface_node: np.ndarray      # node whose temperature is the surface temperature (2, 7)
    orientation: np.ndarray       # 0 vertical, 1 up, 2 down (type 7)
    n_rolling: np.ndarray         # bearing: number of rolling elements (11, 12)
    d_rolling: np.ndarray         # bearing: rolling element diameter [m]
    d_inner_race: np.ndarray      # bearing: inner raceway diameter [m]
    perimeter: np.ndarray         # fin perimeter [m] (type 2)
    fin_length: np.ndarray        # protruding length [m] (type 2), coupling length (26, 27)
    h_contact: np.ndarray         # contact conductance [W/(m2 K)] (25, 29)
    surface_emissivity: np.ndarray  # emissivity of a boundary surface (27, 30)
    given_conductance: np.ndarray   # configured conductance [W/K] (28)
    emissivity: float = 0.9
    bearing_oil_constant: float = 0.332  # constant of the bearing-oil correlation (13, 15, 17)

    @property
    def m(self) -> int:
        return int(self.type_id.size)

    @cached_property
    def plan(self) -> _Plan:
        """What :func:`evaluate_conductances` computes how, prepared once per link table
        (whose arrays are not changed after the build): the links of every type, the
        conductance row of the state-independent types and the per-link parameters of the
        compiled kernels."""
        return _make_plan(self)


@dataclass(frozen=True)
class ConductanceState:
    """State of all steps: arrays with a leading step axis.

    omega_shaft : (steps, n_shafts) [rad/s]; alpha_oil, T_oil_K : (steps, n_oil) [-], [K];
    T_node_K : (steps, n_nodes) [K]; T_amb_K : (steps,) [K]; air_speed : (steps,) or
    scalar [m/s] air flow over the housing;
    oil properties rho [kg/m3], nu [m2/s], k [W/(m K)], cp [J/(kg K)] at T_oil, (steps, n_oil).
    """

    omega_shaft: np.ndarray
    alpha_oil: np.ndarray
    T_oil_K: np.ndarray
    T_node_K: np.ndarray
    T_amb_K: np.ndarray
    air_speed: np.ndarray | float
    rho_oil: np.ndarray
    nu_oil: np.ndarray
    k_oil: np.ndarray
    cp_oil: np.ndarray

    @cached_property
    def mist(self) -> MistProperties:
        """Mist properties of every oil space at every step, (steps, n_oil) each: evaluated
        once per state and gathered per link (:func:`_mist`); by the compiled
        :func:`~thermal_core.network.compiled.mist_fields` (the operations of
        :func:`~thermal_core.properties.mixture.mist_properties`) for 2-D states."""
        args = (self.alpha_oil, self.T_oil_K, self.rho_oil, self.nu_oil, self.k_oil,
                self.cp_oil)
        a = np.asarray(self.alpha_oil)
        if a.ndim != 2 or any(np.shape(x) != a.shape for x in args):
            return mist_properties(*args)
        _check_fraction(a)
        return MistProperties(*mist_fields(*(np.ascontiguousarray(x, dtype=np.float64)
                                             for x in args)))


def evaluate_conductances(lt: LinkTable, st: ConductanceState) -> np.ndarray:
    """Conductance of every link for every step, ``G[steps, m]`` [W/K].

    One vectorised kernel per connection type present (:data:`G_KERNELS`), no loop over
    links; the state-independent types from the row of :attr:`LinkTable.plan`, the
    convective types of the oil-air space, the faces to ambient, the rotating cylinders in
    air and the rollers to rings through the compiled kernels of
    :mod:`thermal_core.network.compiled` (the same numbers as their numpy kernels).
    """
    plan = lt.plan
    steps = st.omega_shaft.shape[0]
    G = np.empty((steps, lt.m))
    G[:] = plan.static_row
    if plan.oil is not None or plan.cylinders or plan.rings is not None:
        omega = np.ascontiguousarray(st.omega_shaft, dtype=float)
    if plan.oil is not None:
        mp = st.mist
        oil_side_conductances(G, *plan.oil, omega, _c(mp.k), _c(mp.nu), _c(mp.Pr))
    if plan.faces is not None or plan.cylinders:
        T_node, T_amb = _c(st.T_node_K), _c(st.T_amb_K)
    if plan.faces is not None:
        u = np.asarray(st.air_speed, dtype=float)
        forced = bool(np.any(u > 0))
        air_face_conductances(G, *plan.faces, T_node, T_amb, _c(np.broadcast_to(u, (steps,))),
                              forced)
    if plan.cylinders:
        args, fins = plan.cylinders
        h = np.empty((steps, args[0].size))
        rotating_cylinder_air_h(h, *args, omega, T_node, T_amb)
        for cols, idx, pick, fin in fins:
            if pick is None:
                G[:, idx] = G_fin_adiabatic_tip(h[:, cols], *fin)
            else:
                pair = G_fin_prescribed_tip(h[:, cols], *fin)
                for p, sel in enumerate(pick):
                    G[:, idx[sel]] = pair[p][:, sel]
    if plan.rings is not None:
        ring_conductances(G, *plan.rings, omega)
    for t, idx in plan.generic:
        G[:, idx] = G_KERNELS[t](lt, st, idx)
    return G


CT = ConnectionType

#: Model code of the compiled oil-side kernel per type.
_OIL_CODES = {CT.SHAFT_OIL: OIL_SHAFT, CT.INNER_RING_OIL: OIL_DISC, CT.TOOTH_OIL: OIL_DISC,
              CT.BODY_OIL: OIL_DISC, CT.FLANK_OIL: OIL_FLANK, CT.SEAL_OIL: OIL_BEARING,
              CT.ROLLER_OIL: OIL_BEARING, CT.OUTER_RING_OIL: OIL_BEARING,
              CT.OIL_HOUSING: OIL_HOUSING, CT.OIL_OIL: OIL_OIL}
#: Faces in air to ambient: type -> emissivity of the link table's field (None: the
#: housing's ``emissivity``).
_FACE_TYPES = {CT.HOUSING_AMBIENT: None, CT.MOUNTING_AMBIENT: "surface_emissivity"}
#: Rotating cylinders in air: type -> (pick of the fin pair, -1: adiabatic tip; emissivity).
_CYLINDER_TYPES = {CT.SHAFT_AMBIENT: (-1, None), CT.COUPLING_MACHINE: (0, "surface_emissivity"),
                   CT.COUPLING_AMBIENT: (1, "surface_emissivity")}
#: Rollers to rings (Schäfer; both halves of the pair are equal).
_RING_TYPES = (CT.ROLLER_INNER_RING, CT.ROLLER_OUTER_RING)


@dataclass(frozen=True, eq=False)
class _Plan:
    """The prepared evaluation of a link table (see :func:`evaluate_conductances`)."""

    static_row: np.ndarray    # (m,) conductance of the state-independent links, 0 elsewhere
    oil: tuple | None         # per-link arguments of ``oil_side_conductances``
    faces: tuple | None       # per-link arguments of ``air_face_conductances``
    cylinders: tuple          # (kernel arguments, fins): ``rotating_cylinder_air_h`` of the
    #                           distinct cylinder links; per fin kind (columns of h, links, pick:
    #                           None adiabatic tip, else a boolean mask per half of the
    #                           pi network, fin arguments)
    rings: tuple | None       # per-link arguments of ``ring_conductances``
    generic: tuple            # (type, idx): through ``G_KERNELS``


class _OneStep:
    """The step count the state-independent kernels read (one step)."""

    omega_shaft = np.zeros((1, 0))


def _emissivity(lt: LinkTable, field: str | None, idx: np.ndarray) -> np.ndarray:
    if field is None:
        return np.full(idx.size, float(lt.emissivity))
    return np.ascontiguousarray(getattr(lt, field)[idx], dtype=float)


def _make_plan(lt: LinkTable) -> _Plan:
    static_row = np.zeros(lt.m)
    oil, faces, cylinders, rings, generic = [], [], [], [], []
    for t in np.unique(lt.type_id):
        t = ConnectionType(int(t))
        idx = np.flatnonzero(lt.type_id == t)
        kernel = G_KERNELS[t]
        if getattr(kernel, "state_independent", False):
            static_row[idx] = kernel(lt, _OneStep, idx)[0]
        elif t in _OIL_CODES:
            oil.append((idx, np.full(idx.size, _OIL_CODES[t], dtype=np.int64)))
        elif t in _FACE_TYPES and np.isin(lt.orientation[idx], (0, 1, 2)).all():
            faces.append((idx, _emissivity(lt, _FACE_TYPES[t], idx)))
        elif t in _CYLINDER_TYPES:
            pick, field = _CYLINDER_TYPES[t]
            cylinders.append((idx, pick, _emissivity(lt, field, idx)))
        elif t in _RING_TYPES:
            rings.append(idx)
        else:
            generic.append((t, idx))
    oil_args = face_args = None
    if oil:
        idx = np.concatenate([i for i, _ in oil])
        code = np.concatenate([c for _, c in oil])
        oil_args = (_int(idx), code, _int(lt.shaft[idx]), _flt(lt.speed_factor[idx]),
                    _flt(lt.radius[idx]), _flt(lt.char_length[idx]), _int(lt.oil[idx]),
                    _flt(lt.area[idx]), _flt(lt.length[idx]), float(lt.bearing_oil_constant),
                    float(H_MIN_OIL_W_PER_M2K), float(SPLASH_VELOCITY_FACTOR))
    if faces:
        idx = np.concatenate([i for i, _ in faces])
        order = np.argsort(lt.surface_node[idx], kind="stable")  # faces of a node together
        idx, eps = idx[order], np.concatenate([e for _, e in faces])[order]
        face_args = (_int(idx), _int(lt.orientation[idx]), _flt(lt.char_length[idx]),
                     _int(lt.surface_node[idx]), _flt(eps), _flt(lt.area[idx]))
    cylinder_args = ()
    if cylinders:
        idx = np.concatenate([i for i, _, _ in cylinders])
        pick = np.concatenate([np.full(i.size, p) for i, p, _ in cylinders])
        args = (_int(lt.shaft[idx]), _flt(lt.speed_factor[idx]), _flt(2 * lt.radius[idx]),
                _int(lt.surface_node[idx]), _flt(np.concatenate([e for _, _, e in cylinders])))
        # links with the same shaft, speed factor, diameter, node and emissivity (the two
        # halves of a drive coupling) have the same h: one column of h each
        _, first, same = np.unique(np.column_stack(args), axis=0, return_index=True,
                                   return_inverse=True)
        order = np.argsort(first)
        col_of = np.empty(order.size, dtype=np.int64)
        col_of[order] = np.arange(order.size)
        col_of = col_of[np.ravel(same)]          # link -> column of h
        args = tuple(a[np.sort(first)] for a in args)
        fins = []
        for prescribed in (False, True):  # adiabatic tip; prescribed tip, both halves
            tip = (pick >= 0) if prescribed else (pick < 0)
            if tip.any():
                cols, links = col_of[tip], idx[tip]
                fin = (lt.perimeter[links], lt.k_a[links], np.pi * lt.radius[links] ** 2,
                       lt.fin_length[links])
                halves = tuple(pick[tip] == p for p in (0, 1)) if prescribed else None
                fins.append((cols, links, halves, fin))
        cylinder_args = (args, tuple(fins))
    ring_args = None
    if rings:
        idx = np.concatenate(rings)
        ring_args = (_int(idx), _int(lt.shaft[idx]), _flt(lt.n_rolling[idx]),
                     _flt(lt.d_rolling[idx]), _flt(lt.d_inner_race[idx]),
                     _flt(np.log(np.asarray(lt.d_rolling[idx], dtype=float))),
                     float(OMEGA_MIN_SCHAEFER))
    return _Plan(static_row, oil_args, face_args, cylinder_args, ring_args, tuple(generic))


def _int(a) -> np.ndarray:
    return np.ascontiguousarray(a, dtype=np.int64)


def _flt(a) -> np.ndarray:
    return np.ascontiguousarray(a, dtype=np.float64)
