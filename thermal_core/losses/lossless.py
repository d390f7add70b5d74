"""The first load pass of the loss model, which depends on the load only: ``LosslessPass``.

Pass 1 of :meth:`thermal_core.losses.gearbox_losses.LossModel.evaluate` uses the lossless
kinematics (every shaft carries the input torque times its speed ratio, physics.md 1.1):
its mesh torques (:func:`~thermal_core.losses.stages.stage_torques` without losses), the
Schlenk pitch-point states of the meshes
(:func:`~thermal_core.losses.mesh.schlenk_pitch_point_state`: normal load per face width,
sum velocity, reduced radius), the bearing loads of the shaft statics
(:func:`~thermal_core.losses.shaft_statics.bearing_loads`) and with them the SKF 2004 load
moments G_rr, G_sl of the bearings (:func:`thermal_core.losses.batch.skf2004_pass_moments`)
follow from the input speed and torque alone, not from any temperature; so do the terms of
the SKF 2004 friction that depend on the bearing speeds only
(:func:`thermal_core.losses.batch.skf2004_speed_terms`: speed, the speed part of phi_ish,
drag and seal moments), which every pass uses.
:meth:`LossModel.lossless_pass` evaluates them once for the steps of a load
(:func:`thermal_core.state.load_state` keeps them in the
:class:`~thermal_core.state.LoadState`, and a window of the ``step`` coupling cuts them,
:func:`thermal_core.coupling.slice_load`); ``evaluate(..., lossless=...)`` then starts from
them instead of computing them again, with the same numbers (every quantity is evaluated
step by step, row by row).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["LosslessPass"]


@dataclass(frozen=True, eq=False)
class LosslessPass:
    """Pass-1 quantities of ``steps`` load steps (arrays with a leading step axis)."""

    steps: int
    T_near: tuple            # per stage: torque on the input-side gear [N m], (steps,)
    pitch: tuple             # per stage: (F_bt/b, v_sum, rho_red) of the Schlenk state
    Fr: np.ndarray | None    # (steps, n_bearings) radial bearing loads [N]; None: no bearings
    Fa: np.ndarray | None    # (steps, n_bearings) axial bearing loads [N]
    moments: tuple | None = None  # per bearing group: (G_rr, G_sl), each (steps, group
    #                               bearings), or None (evaluated by the reference)
    speed: tuple | None = None    # per bearing group: the terms of the SKF 2004 friction
    #                               that depend on the speeds only (skf2004_speed_terms)

    def tile(self, k: int) -> LosslessPass:
        """The pass of the steps repeated ``k`` times (the rows of a stacked evaluation)."""
        n = self.steps
        return LosslessPass(n * k, _tile(self.T_near, n, k), _tile(self.pitch, n, k),
                            _tile(self.Fr, n, k), _tile(self.Fa, n, k),
                            _tile(self.moments, n, k), _tile(self.speed, n, k))


def _tile(x, n: int, k: int):
    """``x`` with the rows of every array of ``n`` rows repeated ``k`` times (tuples
    nested)."""
    if isinstance(x, tuple):
        return tuple(_tile(v, n, k) for v in x)
    if isinstance(x, np.ndarray) and x.ndim >= 1 and x.shape[0] == n:
        return np.concatenate([x] * k)
    return x
