"""Result types of the gearbox loss model: loss components and per-step component losses.

:class:`Component` names one column of the loss tables (a mesh, the churning or windage of a
gear, a bearing, a seal); :class:`LossResult` holds the losses of every component for a batch
of steps and derives from them the totals of the method paper's Eq. 1,

    P_L = P_L,G,P + P_L,G,0 + P_L,B,P + P_L,B,0 + P_L,S + P_L,X,

the output power P_out = P_in - P_L, the output torque and the efficiency (P_out / P_in in
traction, P_in / P_out in recuperation). Units: SI throughout (W, N m, rad/s, K, m); the
tables of :meth:`LossResult.to_frame` give speeds in 1/min.

Assumptions: P_L,X (pumps, clutches) is zero; the load-independent part of a component is
its total loss minus its load-dependent part. The losses themselves come from
:class:`thermal_core.losses.gearbox_losses.LossModel` (see its module for sources and
validity).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pandas as pd

from thermal_core.errors import InputError

__all__ = ["COMPONENT_KINDS", "Component", "LossResult"]

COMPONENT_KINDS = ("mesh", "churning", "bearing", "seal")

_RPM = 60.0 / (2.0 * math.pi)


@dataclass(frozen=True)
class Component:
    """One loss component.

    Attributes
    ----------
    name : str
        ``<element>_<kind>``, e.g. ``stage1_mesh``, ``G1_churning``, ``B1_bearing``, ``S1_seal``.
    kind : str
        One of COMPONENT_KINDS.
    element : str
        Name of the stage, gear, bearing or seal.
    gears : tuple of str
        (pinion, wheel) for a mesh, (gear,) for churning, () otherwise.
    shaft : str
        Shaft carrying the element ("" for a mesh, which joins two shafts).
    """

    name: str
    kind: str
    element: str
    gears: tuple[str, ...] = ()
    shaft: str = ""


@dataclass(frozen=True)
class LossResult:
    """Component losses of a gearbox for a batch of steps.

    Attributes
    ----------
    components : tuple of Component
        Loss components in column order (meshes, churning, bearings, seals).
    loss_W : ndarray, shape (steps, n_components)
        Power loss of every component [W].
    load_dependent_W : ndarray, shape (steps, n_components)
        Load-dependent part [W] (the whole mesh loss; the SKF rolling + sliding or the
        Palmgren M_1 part of a bearing; zero for churning and seals).
    input_speed_rad_s, input_torque_Nm : ndarray, shape (steps,)
        Input shaft speed [rad/s] and torque [N m] (signed about the shaft axis; their product
        is the input power, > 0 in traction, < 0 in recuperation).
    output_speed_rad_s : ndarray, shape (steps,)
        Signed output shaft speed [rad/s].
    T_oil_K : ndarray, shape (steps,) or (steps, n_gears)
        Oil temperature used [K].
    immersion_m : ndarray, shape (steps, n_gears)
        Immersion depth of every gear used [m].
    """

    components: tuple[Component, ...]
    loss_W: np.ndarray
    load_dependent_W: np.ndarray
    input_speed_rad_s: np.ndarray
    input_torque_Nm: np.ndarray
    output_speed_rad_s: np.ndarray
    T_oil_K: np.ndarray
    immersion_m: np.ndarray

    # ---------------------------------------------------------------- names
    @property
    def names(self) -> tuple[str, ...]:
        """Component names in column order."""
        return tuple(c.name for c in self.components)

    @property
    def kinds(self) -> tuple[str, ...]:
        """Component kinds in column order."""
        return tuple(c.kind for c in self.components)

    @property
    def steps(self) -> int:
        return self.loss_W.shape[0]

    def take_rows(self, rows: slice) -> LossResult:
        """The result of the steps ``rows`` (every per-step array cut to them; views).

        :func:`thermal_core.state.node_powers_stacked` evaluates several temperature fields
        as one batch of stacked rows and splits the result back with it.
        """
        return LossResult(
            components=self.components,
            loss_W=self.loss_W[rows],
            load_dependent_W=self.load_dependent_W[rows],
            input_speed_rad_s=self.input_speed_rad_s[rows],
            input_torque_Nm=self.input_torque_Nm[rows],
            output_speed_rad_s=self.output_speed_rad_s[rows],
            T_oil_K=self.T_oil_K[rows],
            immersion_m=self.immersion_m[rows],
        )

    def component(self, name: str) -> np.ndarray:
        """Loss of one component [W], shape (steps,)."""
        try:
            return self.loss_W[:, self.names.index(name)]
        except ValueError:
            raise InputError(f"component = {name!r}: known: {', '.join(self.names)}") from None

    def by_kind(self, kind: str) -> np.ndarray:
        """Summed loss of one kind ("mesh", "churning", "bearing", "seal") [W], shape (steps,)."""
        if kind not in COMPONENT_KINDS:
            raise InputError(f"kind = {kind!r}: known: {', '.join(COMPONENT_KINDS)}")
        cols = [i for i, k in enumerate(self.kinds) if k == kind]
        return self.loss_W[:, cols].sum(axis=1)

    # ---------------------------------------------------------------- totals
    @property
    def total_loss_W(self) -> np.ndarray:
        """Total power loss [W], shape (steps,)."""
        return self.loss_W.sum(axis=1)

    @property
    def no_load_W(self) -> np.ndarray:
        """Load-independent part of every component [W], shape (steps, n_components)."""
        return self.loss_W - self.load_dependent_W

    @property
    def input_power_W(self) -> np.ndarray:
        """Input power T_in omega_in [W]: > 0 traction, < 0 recuperation."""
        return self.input_torque_Nm * self.input_speed_rad_s

    @property
    def output_power_W(self) -> np.ndarray:
        """Power leaving through the output shaft [W]: P_in - P_loss (< 0 in recuperation:
        the output then takes |P_in| + P_loss from the wheels)."""
        return self.input_power_W - self.total_loss_W

    @property
    def output_torque_Nm(self) -> np.ndarray:
        """Output torque [N m] in the input's sign convention (> 0 drives the wheels).

        P_out / |omega_out| where the output turns; the lossless torque otherwise.
        """
        w = np.abs(self.output_speed_rad_s)
        win = np.abs(self.input_speed_rad_s)
        ratio = np.where(w > 0.0, win / np.where(w > 0.0, w, 1.0), np.nan)
        lossless = self.input_torque_Nm * ratio
        with np.errstate(invalid="ignore", divide="ignore"):
            t = self.output_power_W / w
        return np.where(w > 0.0, t, lossless)

    @property
    def efficiency(self) -> np.ndarray:
        """Efficiency [-]: P_out / P_in in traction, P_in / P_out in recuperation.

        NaN where the input power is zero. Can fall below 0 in traction when the no-load
        losses exceed the input power.
        """
        p_in = self.input_power_W
        p_out = self.output_power_W
        with np.errstate(invalid="ignore", divide="ignore"):
            eta = np.where(p_in > 0.0, p_out / p_in, p_in / p_out)
        return np.where(p_in == 0.0, np.nan, eta)

    def eq1_terms(self) -> dict[str, np.ndarray]:
        """The terms of the method paper's Eq. 1 [W], each of shape (steps,).

        Keys: ``P_L_G_P`` (mesh), ``P_L_G_0`` (churning/windage), ``P_L_B_P``, ``P_L_B_0``,
        ``P_L_S``, ``P_L_X`` (zero).
        """
        kinds = np.array(self.kinds)
        ld, nl = self.load_dependent_W, self.no_load_W
        gear = (kinds == "mesh") | (kinds == "churning")
        bear = kinds == "bearing"
        return {
            "P_L_G_P": ld[:, gear].sum(axis=1),
            "P_L_G_0": nl[:, gear].sum(axis=1),
            "P_L_B_P": ld[:, bear].sum(axis=1),
            "P_L_B_0": nl[:, bear].sum(axis=1),
            "P_L_S": self.loss_W[:, kinds == "seal"].sum(axis=1),
            "P_L_X": np.zeros(self.steps),
        }

    # ---------------------------------------------------------------- tables
    def to_frame(self) -> pd.DataFrame:
        """One row per step: speeds, torques, powers, ``<name>_loss_W`` columns, totals."""
        data = {
            "input_speed_rpm": self.input_speed_rad_s * _RPM,
            "input_torque_Nm": self.input_torque_Nm,
            "output_speed_rpm": self.output_speed_rad_s * _RPM,
            "output_torque_Nm": self.output_torque_Nm,
            "input_power_W": self.input_power_W,
            "output_power_W": self.output_power_W,
        }
        for i, name in enumerate(self.names):
            data[f"{name}_loss_W"] = self.loss_W[:, i]
        data["total_loss_W"] = self.total_loss_W
        data["efficiency"] = self.efficiency
        return pd.DataFrame(data)

    def components_frame(self, step: int = 0) -> pd.DataFrame:
        """One row per component at one step: name, kind, element, loss_W, load_dependent_W."""
        return pd.DataFrame(
            {
                "name": self.names,
                "kind": self.kinds,
                "element": [c.element for c in self.components],
                "loss_W": self.loss_W[step],
                "load_dependent_W": self.load_dependent_W[step],
            }
        )

