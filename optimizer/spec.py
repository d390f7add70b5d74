"""The problem contract between the optimizer and a problem (physics-independent).

A problem is a :class:`ProblemSpec`: named design variables (:class:`Variable`), named
objectives (all minimised), named normalised constraints (feasible when ``g <= 0``) and
an ``evaluate`` function mapping a design dict to ``{"objectives": {...},
"constraints": {...}, "extra": {...}}``. The optimizer never sees anything else of the
problem, so the gearbox layer only has to provide one :class:`ProblemSpec`.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import Any, Literal

from optimizer.records import canonical_json_value, design_hash, to_jsonable
from thermal_core.errors import ConfigError

__all__ = ["Variable", "ProblemSpec"]

_KINDS = ("real", "integer", "choice", "ordinal")


@dataclass(frozen=True)
class Variable:
    """One design variable; the unit belongs in the name (``module_mm``, ``oil_volume_dm3``).

    Parameters
    ----------
    name : str
        Column name of the variable, with its unit.
    kind : {"real", "integer", "choice", "ordinal"}
        ``real``: any float in [low, high]; ``integer``: any int in [low, high]
        (both inclusive); ``choice``: one of ``options`` (JSON-able scalars);
        ``ordinal``: one of ``options`` in their given order (the algorithm sees the
        index 0..n-1, so crossover and mutation move to neighbouring options, e.g. the
        modules of the ISO 54 series).
    low, high : float or None
        Bounds [unit of the variable] for ``real`` and ``integer``; None for ``choice``.
    options : tuple or None
        Allowed values for ``choice`` and ``ordinal``; None otherwise.
    periodic : bool
        ``real`` only: the variable is an angle-like quantity of period ``high - low``;
        any value maps to ``low + (value - low) mod (high - low)``, and the algorithm
        searches it without an edge at the bounds (:mod:`optimizer.pymoo_adapter`).
    """

    name: str
    kind: Literal["real", "integer", "choice", "ordinal"]
    low: float | None = None
    high: float | None = None
    options: tuple | None = None
    periodic: bool = False

    def __post_init__(self):
        if not isinstance(self.name, str) or not self.name:
            raise ConfigError("variable.name", self.name, "must be a non-empty string")
        key = f"variables.{self.name}"
        if self.kind not in _KINDS:
            raise ConfigError(f"{key}.kind", self.kind, f"must be one of {', '.join(_KINDS)}")
        if self.periodic and self.kind != "real":
            raise ConfigError(f"{key}.periodic", self.periodic, "only a real variable is periodic")
        if self.kind in ("choice", "ordinal"):
            if not self.options:
                raise ConfigError(f"{key}.options", self.options, "a choice needs options")
            opts = tuple(to_jsonable(o) for o in self.options)
            for o in opts:
                if not isinstance(o, (str, int, float, bool)):
                    raise ConfigError(f"{key}.options", o, "options must be str, int or float")
            if len(set(map(canonical_json_value, opts))) != len(opts):
                raise ConfigError(f"{key}.options", opts, "options must be distinct")
            object.__setattr__(self, "options", opts)
            return
        for bound in ("low", "high"):
            v = getattr(self, bound)
            if v is None or not math.isfinite(float(v)):
                raise ConfigError(f"{key}.{bound}", v, "must be a finite number")
        if not float(self.low) < float(self.high):
            raise ConfigError(f"{key}.high", self.high, f"must be > low = {self.low}")
        if self.kind == "integer":
            if float(self.low) != int(self.low) or float(self.high) != int(self.high):
                raise ConfigError(f"{key}.low", (self.low, self.high), "integer bounds")
            object.__setattr__(self, "low", int(self.low))
            object.__setattr__(self, "high", int(self.high))
        else:
            object.__setattr__(self, "low", float(self.low))
            object.__setattr__(self, "high", float(self.high))

    def coerce(self, value: Any) -> Any:
        """Return ``value`` as the Python type of this variable (float, int or the option)."""
        if self.kind == "real":
            v = float(value)
            if self.periodic:
                span = float(self.high) - float(self.low)
                v = float(self.low) + (v - float(self.low)) % span
            return v
        if self.kind == "integer":
            return int(round(float(value)))
        value = to_jsonable(value)
        for option in self.options:
            if option == value and type(option) is type(value):
                return option
        for option in self.options:
            if option == value:
                return option
        raise ConfigError(f"variables.{self.name}", value, f"must be one of {self.options}")

    def normalise(self, value: Any) -> float:
        """Position of ``value`` in the variable's range [-], 0 at low (first option), 1 at high."""
        if self.kind in ("choice", "ordinal"):
            if len(self.options) == 1:
                return 0.5
            return self.options.index(self.coerce(value)) / (len(self.options) - 1)
        return (float(value) - float(self.low)) / (float(self.high) - float(self.low))

    def to_dict(self) -> dict:
        """JSON-able description (stored in the run directory)."""
        d = {
            "name": self.name,
            "kind": self.kind,
            "low": self.low,
            "high": self.high,
            "options": list(self.options) if self.options is not None else None,
        }
        if self.periodic:
            d["periodic"] = True
        return d

    @classmethod
    def from_dict(cls, d: Mapping) -> Variable:
        """Inverse of :meth:`to_dict`."""
        opts = d.get("options")
        return cls(
            d["name"],
            d["kind"],
            d.get("low"),
            d.get("high"),
            tuple(opts) if opts is not None else None,
            bool(d.get("periodic", False)),
        )

    def index(self, value: Any) -> int:
        """Position of ``value`` among the options (``choice`` and ``ordinal``)."""
        return self.options.index(self.coerce(value))


@dataclass(frozen=True)
class ProblemSpec:
    """A multi-objective problem as the optimizer sees it.

    Parameters
    ----------
    variables : tuple of Variable
        Design variables (unique names).
    objectives : tuple of str
        Objective names with units, all minimised, e.g. ``("hotspot_C", "loss_energy_J")``.
    constraints : tuple of str
        Names of normalised constraints, feasible when ``g <= 0`` (may be empty).
    evaluate : callable
        ``evaluate(design: dict) -> {"objectives": {name: float}, "constraints":
        {name: float}, "extra": {...JSON-able...}}``. Must be picklable (a module-level
        function or a :func:`functools.partial` of one) for process pools and Dask.
    base_design : dict or None
        The reference design (e.g. the shipped gearbox); evaluated once as generation 0
        and marked in the report.
    metadata : dict
        JSON-able description of the problem (base config name, cycle, ...).
        ``metadata["hv_box"]`` may fix the hypervolume reference of a run from the base
        design's objectives (see :func:`optimizer.pareto.box_from_base`).
    screen : callable or None
        ``screen(design) -> {name: g}``: the cheap constraints of a design (no
        simulation), feasible when every ``g <= 0``. With a screen, sampling and mating
        breed only screened candidates (:mod:`optimizer.screening`) and the base design
        is part of the first population. ``evaluate`` must still apply the same checks
        (a design given from outside is not screened). Picklable like ``evaluate``. A
        :class:`~optimizer.screening.StagedScreen` adds a cheap first stage that rejects
        most candidates before the rest of the screen runs (the same candidates).
    tournament : bool
        Constraint-dominance binary tournament (feasibility, violation, rank, crowding)
        selects the parents of mixed-variable problems; False: random parents.
    """

    variables: tuple[Variable, ...]
    objectives: tuple[str, ...]
    constraints: tuple[str, ...]
    evaluate: Callable[[dict], dict]
    base_design: dict | None = None
    metadata: dict = field(default_factory=dict)
    screen: Callable[[dict], dict] | None = None
    tournament: bool = False

    def __post_init__(self):
        object.__setattr__(self, "variables", tuple(self.variables))
        object.__setattr__(self, "objectives", tuple(self.objectives))
        object.__setattr__(self, "constraints", tuple(self.constraints))
        if not self.variables:
            raise ConfigError("variables", (), "at least one variable is needed")
        for i, v in enumerate(self.variables):
            if not isinstance(v, Variable):
                raise ConfigError(f"variables[{i}]", v, "must be a Variable")
        if not self.objectives:
            raise ConfigError("objectives", (), "at least one objective is needed")
        names = [v.name for v in self.variables] + list(self.objectives) + list(self.constraints)
        dup = sorted({n for n in names if names.count(n) > 1})
        if dup:
            raise ConfigError("names", dup, "variable, objective and constraint names are unique")
        if not callable(self.evaluate):
            raise ConfigError("evaluate", self.evaluate, "must be callable")
        if self.screen is not None and not callable(self.screen):
            raise ConfigError("screen", self.screen, "must be callable or None")
        if self.base_design is not None:
            object.__setattr__(self, "base_design", self.coerce_design(self.base_design))
        object.__setattr__(self, "metadata", to_jsonable(dict(self.metadata)))

    @property
    def variable_names(self) -> tuple[str, ...]:
        return tuple(v.name for v in self.variables)

    @property
    def is_all_real(self) -> bool:
        """True when every variable is real (the algorithm is then plain NSGA-II)."""
        return all(v.kind == "real" for v in self.variables)

    def coerce_design(self, design: Mapping) -> dict:
        """Design dict with exactly the spec's variables, each of its Python type."""
        missing = [v.name for v in self.variables if v.name not in design]
        if missing:
            raise ConfigError("design", sorted(design), f"misses variables {missing}")
        return {v.name: v.coerce(design[v.name]) for v in self.variables}

    def describe(self) -> dict:
        """JSON-able description stored in the run directory (everything but ``evaluate``)."""
        return {
            "variables": [v.to_dict() for v in self.variables],
            "objectives": list(self.objectives),
            "constraints": list(self.constraints),
            "base_design": self.base_design,
            "base_hash": design_hash(self.base_design) if self.base_design else None,
            "metadata": self.metadata,
        }
