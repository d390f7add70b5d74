"""Driving cycles: speed over time, shipped standard cycles and user CSV files.

A :class:`DriveCycle` holds samples ``(t_k, v_k)`` with strictly increasing time. Between two
samples the speed is linear in time (the cycle is a piecewise-linear speed trace), so

* the distance is the trapezoidal integral ``sum 0.5 (v_k + v_{k+1}) dt_k``,
* the STEP MODEL used by the load calculation (:mod:`thermal_core.vehicle`) gives interval
  ``k`` (from ``t_k`` to ``t_{k+1}``) the mean speed ``0.5 (v_k + v_{k+1})`` and the constant
  acceleration ``(v_{k+1} - v_k) / dt_k``: exactly the mean speed and the acceleration of the
  piecewise-linear trace on that interval,
* :attr:`DriveCycle.acceleration_m_s2` gives the acceleration AT the samples by central
  differences: the average of the two adjacent step accelerations, weighted inversely to the
  interval lengths (second order on non-uniform grids, numpy ``gradient``), and the adjacent
  step acceleration at the first and the last sample. On a uniform grid it is the plain mean
  of the two adjacent step accelerations.

Shipped cycles (``thermal_core/data/cycles``, sources and licences in the README there):
WLTC classes 1, 2, 3a, 3b (UN GTR 15), NEDC, US EPA UDDS, FTP-75, US06, HWFET and the four
Artemis (CADC) cycles. CSV format: header ``time_s,speed_kmh``, one sample a row; UTF-8,
at most 100 000 data rows (:data:`thermal_core.inputs.MAX_CYCLE_ROWS`), speeds 0-1000 km/h,
times within a year.
"""

from __future__ import annotations

import csv
import functools
import io
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from thermal_core.errors import InputError
from thermal_core.inputs import MAX_CYCLE_ROWS, read_text

__all__ = [
    "CYCLE_DIR",
    "CYCLE_FILES",
    "DEFAULT_CYCLE",
    "WLTC_CLASS3_PHASES_S",
    "DriveCycle",
    "load_cycle",
    "cycle_names",
]

#: Folder of the shipped cycle CSV files.
CYCLE_DIR = Path(__file__).parent / "data" / "cycles"

#: Shipped cycles: name -> file in :data:`CYCLE_DIR`.
CYCLE_FILES: dict[str, str] = {
    "wltc3b": "wltc_class3b.csv",
    "wltc3a": "wltc_class3a.csv",
    "wltc2": "wltc_class2.csv",
    "wltc1": "wltc_class1.csv",
    "nedc": "nedc.csv",
    "udds": "udds.csv",
    "ftp75": "ftp75.csv",
    "us06": "us06.csv",
    "hwfet": "hwfet.csv",
    "artemis_urban": "artemis_urban.csv",
    "artemis_rural": "artemis_rural.csv",
    "artemis_motorway130": "artemis_motorway130.csv",
    "artemis_motorway150": "artemis_motorway150.csv",
}

#: The default cycle (the method paper, section 4.2, uses the WLTC; class 3b for the ID.3).
DEFAULT_CYCLE = "wltc3b"

#: WLTC class 3 phases, inclusive seconds (UN GTR 15, Annex 1; classes 3a and 3b).
WLTC_CLASS3_PHASES_S: dict[str, tuple[int, int]] = {
    "low": (0, 589),
    "medium": (590, 1022),
    "high": (1023, 1477),
    "extra_high": (1478, 1800),
}

_KMH = 1.0 / 3.6
#: Largest speed of a cycle file [km/h] (beyond any road vehicle).
_MAX_SPEED_KMH = 1000.0
#: Largest time of a cycle file [s] (a year).
_MAX_TIME_S = 3.2e7


def cycle_names() -> tuple[str, ...]:
    """Names of the shipped cycles (keys of :data:`CYCLE_FILES`)."""
    return tuple(CYCLE_FILES)


def _readonly(a: np.ndarray) -> np.ndarray:
    a = np.array(a, dtype=float, copy=True)
    a.setflags(write=False)
    return a


@dataclass(frozen=True, eq=False)
class DriveCycle:
    """A vehicle speed trace, piecewise linear between samples.

    Parameters
    ----------
    name : str
        Name of the cycle.
    time_s : array
        Sample times [s], strictly increasing (1 Hz typical, any spacing allowed).
    speed_m_s : array
        Vehicle speed at the samples [m/s], finite and >= 0.

    Raises
    ------
    InputError
        Arrays not 1-D of equal length, fewer than two samples, non-finite values,
        non-increasing time or negative speed (the message names the first bad sample).
    """

    name: str
    time_s: np.ndarray
    speed_m_s: np.ndarray

    def __post_init__(self) -> None:
        t = np.asarray(self.time_s, dtype=float)
        v = np.asarray(self.speed_m_s, dtype=float)
        where = f"cycle {self.name!r}"
        if t.ndim != 1 or v.ndim != 1 or t.shape != v.shape:
            raise InputError(
                f"{where}: time_s and speed_m_s must be 1-D arrays of equal length "
                f"(got shapes {t.shape} and {v.shape})"
            )
        if t.size < 2:
            raise InputError(f"{where}: needs at least 2 samples (got {t.size})")
        for label, a in (("time_s", t), ("speed_m_s", v)):
            bad = np.flatnonzero(~np.isfinite(a))
            if bad.size:
                raise InputError(f"{where}: {label}[{bad[0]}] = {a[bad[0]]}: must be finite")
        bad = np.flatnonzero(np.diff(t) <= 0.0)
        if bad.size:
            k = bad[0] + 1
            raise InputError(
                f"{where}: time_s[{k}] = {t[k]:g} <= time_s[{k - 1}] = {t[k - 1]:g}: "
                "time must increase strictly"
            )
        bad = np.flatnonzero(v < 0.0)
        if bad.size:
            raise InputError(f"{where}: speed_m_s[{bad[0]}] = {v[bad[0]]:g}: must be >= 0")
        object.__setattr__(self, "time_s", _readonly(t))
        object.__setattr__(self, "speed_m_s", _readonly(v))

    # ----- samples
    @property
    def speed_kmh(self) -> np.ndarray:
        """Speed at the samples [km/h]."""
        return self.speed_m_s * 3.6

    @property
    def duration_s(self) -> float:
        """Duration t_end - t_start [s]."""
        return float(self.time_s[-1] - self.time_s[0])

    @property
    def distance_m(self) -> float:
        """Distance [m]: trapezoidal integral of the piecewise-linear speed."""
        return float(np.sum(self.step_speed_m_s * self.step_dt_s))

    @property
    def acceleration_m_s2(self) -> np.ndarray:
        """Acceleration at the samples [m/s2], central differences (see module notes).

        Interior samples: the average of the adjacent step accelerations, each weighted by the
        length of the other interval (exact for a quadratic speed); end samples: the adjacent
        step acceleration. Uniform grid: ``(v_{k+1} - v_{k-1}) / (2 dt)``.
        """
        if self.time_s.size == 2:
            return np.full(2, self.step_acceleration_m_s2[0])
        return np.gradient(self.speed_m_s, self.time_s, edge_order=1)

    # ----- step model (interval k: t_k -> t_{k+1})
    @property
    def step_dt_s(self) -> np.ndarray:
        """Interval lengths t_{k+1} - t_k [s], shape (N - 1,)."""
        return np.diff(self.time_s)

    @property
    def step_speed_m_s(self) -> np.ndarray:
        """Mean speed of each interval 0.5 (v_k + v_{k+1}) [m/s], shape (N - 1,)."""
        return 0.5 * (self.speed_m_s[1:] + self.speed_m_s[:-1])

    @property
    def step_acceleration_m_s2(self) -> np.ndarray:
        """Acceleration of each interval (v_{k+1} - v_k) / dt_k [m/s2], shape (N - 1,)."""
        return np.diff(self.speed_m_s) / self.step_dt_s

    # ----- derived cycles
    def repeat(self, k: int) -> DriveCycle:
        """The cycle driven ``k`` times in a row.

        Parameters
        ----------
        k : int
            Number of repetitions [-], >= 1.

        Returns
        -------
        DriveCycle
            Named ``"<name>x<k>"``. When the cycle ends at the speed it starts with (standard
            cycles: standstill) copies share the joining sample: duration ``k * duration_s``,
            distance ``k * distance_m``. Otherwise each copy follows after one more interval
            (the length of the last one) over which the speed ramps linearly from the end
            speed to the start speed.
        """
        if isinstance(k, bool) or not isinstance(k, (int, np.integer)) or k < 1:
            raise InputError(f"repeat k = {k!r}: must be an integer >= 1")
        k = int(k)
        if k == 1:
            return self
        t = self.time_s - self.time_s[0]
        v = self.speed_m_s
        if v[-1] == v[0]:
            period = self.duration_s
            t_copy, v_copy = t[1:], v[1:]
        else:
            period = self.duration_s + float(t[-1] - t[-2])
            t_copy, v_copy = t, v
        times = [t] + [t_copy + j * period for j in range(1, k)]
        speeds = [v] + [v_copy] * (k - 1)
        return DriveCycle(
            f"{self.name}x{k}",
            np.concatenate(times) + self.time_s[0],
            np.concatenate(speeds),
        )

    def resample(self, dt_s: float) -> DriveCycle:
        """The cycle sampled every ``dt_s`` by linear interpolation.

        Parameters
        ----------
        dt_s : float
            Time step [s], > 0.

        Returns
        -------
        DriveCycle
            Samples at ``t_0 + j dt_s`` up to the end; the end sample is appended when the
            duration is not a multiple of ``dt_s`` (last step shorter). A finer grid keeps the
            distance exactly (the speed stays the same piecewise-linear function where the
            original samples are grid points).
        """
        dt = float(dt_s)
        if not math.isfinite(dt) or dt <= 0.0:
            raise InputError(f"resample dt_s = {dt_s!r}: must be a finite number > 0")
        d = self.duration_s
        m = int(math.floor(d / dt + 1e-9))
        t = self.time_s[0] + dt * np.arange(m + 1)
        if d - m * dt > 1e-9 * max(d, 1.0):
            t = np.append(t, self.time_s[-1])
        else:
            t[-1] = self.time_s[-1]
        v = np.interp(t, self.time_s, self.speed_m_s)
        return DriveCycle(self.name, t, v)

    def segment(self, start_s: float, end_s: float) -> DriveCycle:
        """The part of the cycle between two times [s] (interpolated at the ends)."""
        t0, t1 = float(start_s), float(end_s)
        if not (self.time_s[0] <= t0 < t1 <= self.time_s[-1]):
            raise InputError(
                f"segment [{start_s}, {end_s}] s: must satisfy "
                f"{self.time_s[0]:g} <= start < end <= {self.time_s[-1]:g}"
            )
        inner = (self.time_s > t0) & (self.time_s < t1)
        t = np.concatenate([[t0], self.time_s[inner], [t1]])
        v = np.interp(t, self.time_s, self.speed_m_s)
        return DriveCycle(f"{self.name}[{t0:g}-{t1:g}]", t, v)


def _read_cycle_csv(path: Path, name: str) -> DriveCycle:
    """Read a ``time_s,speed_kmh`` CSV; InputError names the file, row and column."""
    text = read_text(path, "cycle")
    try:
        with io.StringIO(text, newline="") as fh:
            reader = csv.reader(fh)
            header = next(reader, None)
            if header is None:
                raise InputError(f"{path}: empty file (expected header time_s,speed_kmh)")
            header = [h.strip() for h in header]
            for col in ("time_s", "speed_kmh"):
                if col not in header:
                    raise InputError(
                        f"{path}: row 1: missing column '{col}' (header must hold "
                        f"time_s,speed_kmh; got {','.join(header)})"
                    )
            it, iv = header.index("time_s"), header.index("speed_kmh")
            times: list[float] = []
            speeds: list[float] = []
            for row_no, cells in enumerate(reader, start=2):
                if not cells or all(not c.strip() for c in cells):
                    continue
                vals = []
                for col, idx in (("time_s", it), ("speed_kmh", iv)):
                    text = cells[idx].strip() if idx < len(cells) else ""
                    try:
                        val = float(text)
                    except ValueError:
                        raise InputError(
                            f"{path}: row {row_no}, column '{col}' = {text!r}: not a number"
                        ) from None
                    if math.isnan(val) or math.isinf(val):
                        raise InputError(
                            f"{path}: row {row_no}, column '{col}' = {text!r}: must be finite"
                        )
                    vals.append(val)
                t, v = vals
                if len(times) >= MAX_CYCLE_ROWS:
                    raise InputError(f"{path}: more than {MAX_CYCLE_ROWS} data rows (the "
                                     "largest cycle file read)")
                if abs(t) > _MAX_TIME_S:
                    raise InputError(f"{path}: row {row_no}, column 'time_s' = {t:g}: must "
                                     f"lie within +-{_MAX_TIME_S:g} s")
                if v > _MAX_SPEED_KMH:
                    raise InputError(f"{path}: row {row_no}, column 'speed_kmh' = {v:g}: must "
                                     f"be <= {_MAX_SPEED_KMH:g}")
                if v < 0.0:
                    raise InputError(
                        f"{path}: row {row_no}, column 'speed_kmh' = {v:g}: must be >= 0"
                    )
                if times and t <= times[-1]:
                    raise InputError(
                        f"{path}: row {row_no}, column 'time_s' = {t:g}: time must increase "
                        f"strictly (previous row: {times[-1]:g})"
                    )
                times.append(t)
                speeds.append(v)
    except csv.Error as exc:
        raise InputError(f"{path}: malformed CSV ({exc})") from exc
    if len(times) < 2:
        raise InputError(f"{path}: needs at least 2 data rows (got {len(times)})")
    return DriveCycle(name, np.asarray(times), np.asarray(speeds) * _KMH)


@functools.cache
def _shipped_cycle(name: str) -> DriveCycle:
    """A shipped cycle, read once per process (the files ship with the package and a
    :class:`DriveCycle` is frozen with read-only arrays, so every caller may share it; an
    optimisation run reads its cycle for every design otherwise, about 20 ms each)."""
    return _read_cycle_csv(CYCLE_DIR / CYCLE_FILES[name], name)


def load_cycle(name_or_path: str | Path = DEFAULT_CYCLE) -> DriveCycle:
    """A shipped cycle by name or a user cycle from a CSV file.

    Parameters
    ----------
    name_or_path : str or Path
        A name of :data:`CYCLE_FILES` (``wltc3b`` default, ``wltc3a``, ``wltc2``, ``wltc1``,
        ``nedc``, ``udds``, ``ftp75``, ``us06``, ``hwfet``, ``artemis_urban``,
        ``artemis_rural``, ``artemis_motorway130``, ``artemis_motorway150``) or the path of a
        CSV with header ``time_s,speed_kmh`` (time [s], speed [km/h]; further columns ignored).

    Returns
    -------
    DriveCycle
        Speeds converted to m/s.

    Raises
    ------
    InputError
        Unknown name and no such file; missing column, non-numeric or non-finite value,
        non-increasing time, negative speed (the message names the file, the row, with the
        header as row 1, and the column).
    """
    if isinstance(name_or_path, str) and name_or_path in CYCLE_FILES:
        return _shipped_cycle(name_or_path)
    path = Path(name_or_path)
    if not path.is_file():
        raise InputError(
            f"cycle = {str(name_or_path)!r}: neither a shipped cycle "
            f"({', '.join(CYCLE_FILES)}) nor an existing CSV file"
        )
    return _read_cycle_csv(path, path.stem)
