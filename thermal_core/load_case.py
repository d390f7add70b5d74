"""Load cases: what the gearbox input sees at every time step.

A load case is turned into per-step arrays once, before the time loop: the time grid,
the input speed [rad/s] and the input torque [N m] (negative torque: recuperation), piecewise
constant over each step. Two kinds:

* :class:`StationaryLoad`: constant input speed and torque for a duration (the paper's
  stationary heat-up test, section 4.1);
* :class:`CycleLoad`: a driving cycle (shipped name or CSV) through the longitudinal
  vehicle model (:mod:`thermal_core.vehicle`), the total ratio and the motor's torque and
  power limits (the paper's WLTC case, section 4.2). Cycles can repeat.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from thermal_core.cycles import DriveCycle, load_cycle
from thermal_core.errors import InputError
from thermal_core.inputs import check_steps
from thermal_core.vehicle import gearbox_input_demand

__all__ = ["LoadSteps", "StationaryLoad", "CycleLoad", "load_steps"]

_RPM = 2.0 * math.pi / 60.0
#: Largest stationary input speed [rpm] and torque magnitude [N m].
MAX_SPEED_RPM = 30000.0
MAX_TORQUE_NM = 5000.0


@dataclass(frozen=True)
class LoadSteps:
    """Per-step inputs of a load case: ``time_s`` has steps + 1 points, the rest steps."""

    name: str
    time_s: np.ndarray
    input_speed_rad_s: np.ndarray
    input_torque_Nm: np.ndarray
    vehicle_speed_m_s: np.ndarray | None = None
    motor_limited: np.ndarray | None = None

    @property
    def steps(self) -> int:
        return int(self.input_speed_rad_s.size)

    @property
    def dt_s(self) -> np.ndarray:
        return np.diff(self.time_s)

    @property
    def input_power_W(self) -> np.ndarray:
        return self.input_speed_rad_s * self.input_torque_Nm


@dataclass(frozen=True)
class StationaryLoad:
    """Constant input speed [rpm] and torque [N m] for ``duration_s`` in steps of ``dt_s``."""

    speed_rpm: float
    torque_Nm: float
    duration_s: float
    dt_s: float = 1.0

    def __post_init__(self):
        if not (math.isfinite(self.speed_rpm) and 0 <= self.speed_rpm <= MAX_SPEED_RPM):
            raise InputError(f"speed_rpm = {self.speed_rpm}: must be >= 0 and <= "
                             f"{MAX_SPEED_RPM:g}")
        if not (math.isfinite(self.torque_Nm) and abs(self.torque_Nm) <= MAX_TORQUE_NM):
            raise InputError(f"torque_Nm = {self.torque_Nm}: must be a finite number within "
                             f"+-{MAX_TORQUE_NM:g}")
        if not (math.isfinite(self.duration_s) and self.duration_s > 0):
            raise InputError(f"duration_s = {self.duration_s}: must be > 0")
        if not (math.isfinite(self.dt_s) and 0 < self.dt_s <= self.duration_s):
            raise InputError(f"dt_s = {self.dt_s}: must be > 0 and <= duration_s")
        check_steps(self.duration_s / self.dt_s,
                    f"duration_s = {self.duration_s:g} / dt_s = {self.dt_s:g}")

    def steps(self) -> LoadSteps:
        n = int(math.ceil(self.duration_s / self.dt_s - 1e-9))
        t = np.minimum(np.arange(n + 1) * self.dt_s, self.duration_s)
        return LoadSteps(
            name=f"stationary {self.speed_rpm:g} rpm {self.torque_Nm:g} Nm",
            time_s=t,
            input_speed_rad_s=np.full(n, self.speed_rpm * _RPM),
            input_torque_Nm=np.full(n, float(self.torque_Nm)),
        )


@dataclass(frozen=True)
class CycleLoad:
    """A driving cycle through the vehicle model: ``cycle`` is a shipped name or a CSV path."""

    cycle: str | DriveCycle = "wltc3b"
    repeat: int = 1
    dt_s: float = 1.0

    def __post_init__(self):
        if not isinstance(self.repeat, int) or self.repeat < 1:
            raise InputError(f"repeat = {self.repeat}: must be an integer >= 1")
        if not (math.isfinite(self.dt_s) and self.dt_s > 0):
            raise InputError(f"dt_s = {self.dt_s}: must be > 0")

    def drive_cycle(self) -> DriveCycle:
        c = self.cycle if isinstance(self.cycle, DriveCycle) else load_cycle(self.cycle)
        resampled = abs(self.dt_s - 1.0) > 1e-12
        steps = (c.duration_s * self.repeat / self.dt_s if resampled
                 else (c.time_s.size - 1) * self.repeat)
        check_steps(steps,
                    f"cycle {c.name!r} x repeat = {self.repeat} at dt_s = {self.dt_s:g}")
        if self.repeat > 1:
            c = c.repeat(self.repeat)
        if resampled:
            c = c.resample(self.dt_s)
        return c

    def steps_for(self, vehicle, motor, total_ratio: float) -> LoadSteps:
        if vehicle is None:
            raise InputError("vehicle = <missing>: a driving cycle needs a [vehicle] table "
                             "in the configuration")
        c = self.drive_cycle()
        d = gearbox_input_demand(vehicle, motor, c, total_ratio)
        return LoadSteps(
            name=c.name,
            time_s=np.asarray(c.time_s, dtype=float),
            input_speed_rad_s=np.asarray(d["input_speed_rad_s"], dtype=float),
            input_torque_Nm=np.asarray(d["input_torque_Nm"], dtype=float),
            vehicle_speed_m_s=np.asarray(c.step_speed_m_s, dtype=float),
            motor_limited=np.asarray(d["motor_limited"], dtype=bool),
        )


def load_steps(load, gearbox) -> LoadSteps:
    """Per-step arrays of a load case for a gearbox (its vehicle, motor and total ratio)."""
    if isinstance(load, StationaryLoad):
        return load.steps()
    if isinstance(load, CycleLoad):
        cfg = gearbox.config
        return load.steps_for(cfg.vehicle, cfg.motor, gearbox.total_ratio)
    raise InputError(f"load case = {type(load).__name__}: must be StationaryLoad or CycleLoad")
