"""Allocation of the component power losses to the nodes of the thermal network.

Node names follow the network's convention: ``<gear>.flank``, ``<gear>.tooth``,
``<gear>.body``, ``<bearing>.inner_ring``, ``<bearing>.rollers``, ``<bearing>.outer_ring``,
``<seal>`` and the oil-space names given by the caller (e.g. ``"O1,2"``).

Shares (each component's shares sum to 1, so the node powers sum to the total loss):

- mesh loss of a stage: ``mesh_pinion_share`` to the pinion flank, the rest to the wheel flank.
  Default 1/2: Blok's heat partition between two bodies of equal thermal effusivity sliding
  past a contact is sqrt(v_1) : sqrt(v_2) of their surface speeds, and the surface speeds of
  pinion and wheel are equal at the pitch point (Blok, H., "Theoretical study of temperature
  rise at surfaces of actual contact under oiliness lubricating conditions", Proc. General
  Discussion on Lubrication, IMechE, 1937, 222-235). Assumption: the same materials and the
  pitch-point value for the whole path of contact.
- churning (or windage) loss of a gear: CHURNING_SHARES_DEFAULT to the oil space the gear
  runs in, its tooth node and its body node. The oil-space share goes to the gear (split
  between tooth and body in proportion to their shares) when no oil space is named for it.
- bearing loss: ``bearing_rolling_share`` to the rollers; the rest to the rings, split by
  Jungnickel's inner-race share (``bearing_heat_split_jungnickel``).
- seal loss: all to the seal node.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
from scipy import sparse

from thermal_core.errors import InputError
from thermal_core.losses.bearings import bearing_heat_split_jungnickel
from thermal_core.losses.gearbox_losses import TAPERED_ROLLER_Y_DEFAULT, Component, LossResult

__all__ = [
    "BEARING_CONTACT_ANGLE_RAD",
    "BEARING_ROLLING_SHARE_DEFAULT",
    "CHURNING_SHARES_DEFAULT",
    "MESH_PINION_SHARE_DEFAULT",
    "ROLLING_ELEMENT_DIAMETER_RATIO",
    "LossAllocator",
    "allocate_losses",
]

#: Pinion-flank share of a mesh loss (Blok's partition at the pitch point, see module doc).
MESH_PINION_SHARE_DEFAULT = 0.5

#: Assumption [GK] unverified: shares of a gear's churning loss. The loss is viscous
#: dissipation in the oil around the gear; half is taken to stay in the oil, the other half
#: to enter the wetted gear surface, split equally between the teeth (periphery and tooth
#: flanks of Changenet's immersed surface) and the body (the two faces).
CHURNING_SHARES_DEFAULT: dict[str, float] = {"oil_space": 0.5, "tooth": 0.25, "body": 0.25}

#: Assumption: rolling-element share of a bearing loss. The loss arises in the rolling
#: contacts; with equal materials and equal surface speeds of rolling element and raceway,
#: Blok's partition gives each body half of the contact heat. The raceway half is split
#: between inner and outer ring by Jungnickel's inner-race share.
BEARING_ROLLING_SHARE_DEFAULT = 0.5

#: Assumption [GK] unverified: rolling-element diameter D_w = 0.3 (D - d) when the bearing's
#: internal geometry is not configured (6206: 9.6 mm against the catalogue 9.525 mm).
ROLLING_ELEMENT_DIAMETER_RATIO = 0.3

#: Nominal contact angle by bearing type [rad] for the heat split. Assumption [GK]: 40 deg
#: angular contact, 35 deg four-point; tapered roller from Y = 0.4 cot(alpha) with the default
#: Y (about 15 deg).
BEARING_CONTACT_ANGLE_RAD: dict[str, float] = {
    "deep_groove_ball": 0.0,
    "angular_contact_ball": math.radians(40.0),
    "four_point_contact_ball": math.radians(35.0),
    "cylindrical_roller": 0.0,
    "tapered_roller": math.atan(0.4 / TAPERED_ROLLER_Y_DEFAULT),
}


class LossAllocator:
    """Fixed allocation matrix from loss components to thermal nodes.

    Parameters
    ----------
    gearbox : thermal_core.gearbox.Gearbox
        The gearbox (bearing dimensions for the heat split, gear names).
    components : sequence of Component
        Loss components in column order (``LossResult.components`` or
        ``LossModel.components``).
    oil_space_of_gear : mapping or None
        Gear name -> oil-space node name (e.g. ``{"G1": "O1,2"}``); gears not listed keep
        the oil share of their churning loss.
    mesh_pinion_share : float
        Pinion-flank share of a mesh loss [-], 0...1.
    churning_shares : mapping or None
        Shares of a churning loss for "oil_space", "tooth", "body" [-], summing to 1.
    bearing_rolling_share : float
        Rolling-element share of a bearing loss [-], 0...1.

    Attributes
    ----------
    node_names : tuple of str
        Node names in column order (first appearance over the components).
    matrix : ndarray, shape (n_components, n_nodes)
        Share of every component on every node; every row sums to 1.
    """

    def __init__(
        self,
        gearbox,
        components: Sequence[Component],
        oil_space_of_gear: Mapping[str, str] | None = None,
        *,
        mesh_pinion_share: float = MESH_PINION_SHARE_DEFAULT,
        churning_shares: Mapping[str, float] | None = None,
        bearing_rolling_share: float = BEARING_ROLLING_SHARE_DEFAULT,
    ):
        oil_spaces = dict(oil_space_of_gear or {})
        gear_names = [g.name for g in gearbox.config.gears]
        unknown = sorted(set(oil_spaces) - set(gear_names))
        if unknown:
            raise InputError(f"oil_space_of_gear: unknown gears {unknown}; known {gear_names}")
        shares = dict(CHURNING_SHARES_DEFAULT if churning_shares is None else churning_shares)
        if set(shares) != {"oil_space", "tooth", "body"} or any(v < 0 for v in shares.values()):
            raise InputError(
                f"churning_shares = {shares}: need non-negative 'oil_space', 'tooth', 'body'"
            )
        if not math.isclose(sum(shares.values()), 1.0, rel_tol=0, abs_tol=1e-12):
            raise InputError(f"churning_shares = {shares}: must sum to 1")
        for key, v in (
            ("mesh_pinion_share", mesh_pinion_share),
            ("bearing_rolling_share", bearing_rolling_share),
        ):
            if not 0.0 <= v <= 1.0:
                raise InputError(f"{key} = {v}: must be within 0...1")
        self.gearbox = gearbox
        self.components = tuple(components)
        self.oil_space_of_gear = oil_spaces
        bearings = {b.name: b for b in gearbox.config.bearings}
        rows: list[dict[str, float]] = []
        for comp in self.components:
            if comp.kind == "mesh":
                p, w = comp.gears
                rows.append(_row([(f"{p}.flank", mesh_pinion_share), (f"{w}.flank", None)]))
            elif comp.kind == "churning":
                g = comp.element
                tooth, body, oil = shares["tooth"], shares["body"], shares["oil_space"]
                if g in oil_spaces:
                    rows.append(
                        _row([(oil_spaces[g], oil), (f"{g}.tooth", tooth), (f"{g}.body", None)])
                    )
                else:
                    gear_sum = tooth + body
                    t = tooth / gear_sum if gear_sum > 0 else 0.5
                    rows.append(_row([(f"{g}.tooth", t), (f"{g}.body", None)]))
            elif comp.kind == "bearing":
                b = bearings[comp.element]
                d_m = 0.5 * (b.d + b.D)
                D_w = ROLLING_ELEMENT_DIAMETER_RATIO * (b.D - b.d)
                s = bearing_heat_split_jungnickel(
                    1.0, D_w, d_m, BEARING_CONTACT_ANGLE_RAD.get(b.type, 0.0),
                    bearing_rolling_share,
                )  # fmt: skip
                rows.append(
                    _row(
                        [
                            (f"{b.name}.inner_ring", float(s.inner_W)),
                            (f"{b.name}.rollers", float(s.rolling_W)),
                            (f"{b.name}.outer_ring", None),
                        ]
                    )
                )
            else:
                rows.append({comp.element: 1.0})
        names: list[str] = []
        for r in rows:
            names.extend(n for n in r if n not in names)
        col = {n: i for i, n in enumerate(names)}
        A = np.zeros((len(rows), len(names)))
        for i, r in enumerate(rows):
            for n, v in r.items():
                A[i, col[n]] += v
        self.node_names = tuple(names)
        self.matrix = A
        # its transpose as a sparse matrix: a node takes one to three components, and the
        # dense product of (steps, components) with it is slow once BLAS goes multi-threaded
        self._sparse_T = sparse.csr_matrix(A.T)

    def allocate(self, losses: LossResult | Any) -> tuple[tuple[str, ...], np.ndarray]:
        """Node powers for every step.

        Parameters
        ----------
        losses : LossResult or array_like, shape (steps, n_components)
            Component losses [W] in the model's component order.

        Returns
        -------
        (node_names, P) : tuple
            Node names and the node powers P [W], shape (steps, n_nodes).
        """
        L = losses.loss_W if isinstance(losses, LossResult) else np.asarray(losses, dtype=float)
        L = np.atleast_2d(L)
        if L.shape[1] != self.matrix.shape[0]:
            raise InputError(
                f"losses: {L.shape[1]} components, the model has {self.matrix.shape[0]}"
            )
        return self.node_names, np.asarray((self._sparse_T @ L.T).T)


def _row(parts: list[tuple[str, float | None]]) -> dict[str, float]:
    """Shares of one component; the entry given as None takes the remainder 1 - sum(others)."""
    out: dict[str, float] = {}
    rest = 1.0
    for name, v in parts:
        if v is not None:
            out[name] = out.get(name, 0.0) + v
            rest -= v
    for name, v in parts:
        if v is None:
            out[name] = out.get(name, 0.0) + rest
    return out


def allocate_losses(
    result: LossResult,
    gearbox,
    oil_space_of_gear: Mapping[str, str] | None = None,
    **shares: Any,
) -> tuple[tuple[str, ...], np.ndarray]:
    """Allocate the component losses of ``result`` to thermal nodes (see LossAllocator).

    Builds the allocation matrix on every call; for repeated use build one
    :class:`LossAllocator` (a :class:`~thermal_core.model.GearboxModel` holds one).

    Parameters
    ----------
    result : LossResult
        Component losses [W].
    gearbox : thermal_core.gearbox.Gearbox
        The gearbox of the loss model that produced ``result``.
    oil_space_of_gear : mapping or None
        Gear name -> oil-space node name.
    **shares
        mesh_pinion_share, churning_shares, bearing_rolling_share (see LossAllocator).

    Returns
    -------
    (node_names, P) : tuple
        Node names and node powers [W], shape (steps, n_nodes).
    """
    return LossAllocator(gearbox, result.components, oil_space_of_gear, **shares).allocate(
        result)
