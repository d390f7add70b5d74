"""Definition and validation of a thermal-network problem on a time grid.

:class:`NetworkProblem` holds the nodes, the links and capacity flows and every input on
the time grid (method paper Eqs. 2-4 and 8); :func:`make_problem` builds one with defaults
and :func:`time_grid` gives a uniform grid. Every field is validated at construction and a
bad value raises :class:`~thermal_core.errors.InputError` naming the field, the value and
what is allowed.

Per-step inputs have one row per *input step*; an input step spans ``substeps`` solver steps
of the time grid (default 1: one row per solver step), so that a load step split into
solver substeps carries its inputs once instead of repeated for every substep.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from thermal_core.errors import InputError

__all__ = [
    "AMBIENT",
    "NetworkProblem",
    "make_problem",
    "time_grid",
]

AMBIENT = "ambient"
"""Reserved name of the reference node; index -1 in link and flow arrays."""

_RESERVED_NAMES = (AMBIENT, "time_s")


_ABS_ZERO_C = -273.15


def _fail(key: str, value: object, allowed: str) -> InputError:
    shown = value if isinstance(value, (int, float, np.integer, np.floating)) else repr(value)
    return InputError(f"{key} = {shown}: {allowed}")


def _first_bad(mask: np.ndarray) -> tuple[int, ...]:
    return tuple(int(i) for i in np.argwhere(mask)[0])


def _where(name: str, idx: tuple[int, ...], per: str) -> str:
    if len(idx) == 2:
        return f"{name}[step {idx[0]}, {per} {idx[1]}]"
    return f"{name}[{idx[0]}]"


def _float_array(name: str, value, shapes: Sequence[tuple[int, ...]], per: str,
                 note: str = "") -> np.ndarray:
    """``value`` as a float array of one of ``shapes``; ``note`` explains the row count."""
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise _fail(name, type(value).__name__, "must be numeric") from None
    if arr.shape not in shapes:
        allowed = " or ".join(str(s) for s in shapes)
        raise _fail(f"{name}.shape", arr.shape, f"must be {allowed} ({per}s{note})")
    return arr


def _index_array(name: str, value, n: int) -> np.ndarray:
    arr = np.asarray(value)
    if arr.ndim != 1:
        raise _fail(f"{name}.shape", arr.shape, "must be one-dimensional")
    if arr.size and not np.issubdtype(arr.dtype, np.integer):
        as_float = np.asarray(arr, dtype=float)
        if not np.all(np.isfinite(as_float) & (as_float == np.round(as_float))):
            raise _fail(name, arr.dtype.name, "must be integer node indices (-1 = ambient)")
    arr = arr.astype(np.int64)
    bad = (arr < -1) | (arr >= n)
    if np.any(bad):
        i = int(np.argmax(bad))
        raise _fail(f"{name}[{i}]", int(arr[i]), f"must be a node index in [-1, {n - 1}]")
    return arr


def _values_ok(arr: np.ndarray, *, nonneg: bool, allow_nan: bool, temperature: bool) -> bool:
    """Whether ``arr`` certainly passes :func:`_check_values`, from its minimum and maximum.

    Two reductions without temporary arrays instead of a mask per condition; a NaN makes
    ``min``/``max`` NaN and the answer False (``fmin``/``fmax`` skip NaN where it is allowed),
    and then :func:`_check_values` looks for the first bad entry.
    """
    if arr.size == 0:
        return True
    if allow_nan:
        lo, hi = np.fmin.reduce(arr, axis=None), np.fmax.reduce(arr, axis=None)
        if np.isnan(lo):  # all NaN
            return True
    else:
        lo, hi = arr.min(), arr.max()
    if not hi < math.inf:
        return False
    if temperature:
        return bool(lo > _ABS_ZERO_C)
    return bool(lo >= 0.0) if nonneg else bool(lo > -math.inf)


def _check_values(name: str, arr: np.ndarray, per: str, *, nonneg: bool = False,
                  allow_nan: bool = False, temperature: bool = False) -> None:
    """Raise an InputError naming the first entry that is not finite (NaN allowed with
    ``allow_nan``), negative (``nonneg``) or at or below absolute zero (``temperature``)."""
    if _values_ok(arr, nonneg=nonneg, allow_nan=allow_nan, temperature=temperature):
        return
    if temperature:
        with np.errstate(invalid="ignore"):
            cold = arr <= _ABS_ZERO_C
        if np.any(cold):
            idx = _first_bad(cold)
            raise _fail(_where(name, idx, per), float(arr[idx]),
                        f"must lie above absolute zero ({_ABS_ZERO_C} C)")
    bad = ~np.isfinite(arr)
    if allow_nan:
        bad &= ~np.isnan(arr)
    if np.any(bad):
        idx = _first_bad(bad)
        allowed = "must be finite or NaN" if allow_nan else "must be finite"
        raise _fail(_where(name, idx, per), float(arr[idx]), allowed)
    if nonneg:
        neg = arr < 0
        if np.any(neg):
            idx = _first_bad(neg)
            raise _fail(_where(name, idx, per), float(arr[idx]), "must be >= 0")


def _check_names(names) -> tuple[str, ...]:
    names = tuple(names)
    for i, name in enumerate(names):
        if not isinstance(name, str) or not name:
            raise _fail(f"names[{i}]", name, "must be a non-empty string")
        if name in _RESERVED_NAMES:
            raise _fail(f"names[{i}]", name, f"is reserved ({', '.join(_RESERVED_NAMES)})")
    if len(set(names)) != len(names):
        seen: set[str] = set()
        dup = next(x for x in names if x in seen or seen.add(x))
        raise _fail("names", dup, "duplicate node name")
    if not names:
        raise _fail("names", (), "need at least one node")
    return names


def _check_time(value) -> np.ndarray:
    """The time grid as a strictly increasing float array of at least two points."""
    try:
        t = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise _fail("time_s", type(value).__name__, "must be numeric") from None
    if t.ndim != 1 or t.size < 2:
        raise _fail("time_s.shape", t.shape, "must be (steps+1,) with at least 2 points")
    _check_values("time_s", t, "point")
    dt = np.diff(t)
    if np.any(dt <= 0):
        i = int(np.argmax(dt <= 0))
        raise _fail(f"time_s[{i + 1}]", float(t[i + 1]), f"must be > time_s[{i}] = {t[i]}")
    return t


def _check_edges(kind: str, keys: tuple[str, str, str], ends_a, ends_b, values, n: int,
                 rows: int, note: str) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """End indices and values of the links or flows (``kind``), named by ``keys``; per-step
    values have ``rows`` rows (``note`` explains the count in the error)."""
    ka, kb, kv = keys
    a = _index_array(ka, ends_a, n)
    b = _index_array(kb, ends_b, n)
    if a.shape != b.shape:
        raise _fail(f"{kb}.shape", b.shape, f"must equal {ka}.shape = {a.shape}")
    same = a == b
    if np.any(same):
        i = int(np.argmax(same))
        what = "both ends are the ambient" if a[i] < 0 else "both ends are the same node"
        raise _fail(f"{kb}[{i}]", int(b[i]), f"{what}; a {kind} needs two ends")
    m = a.size
    v = values
    if np.ndim(v) == 0:
        v = np.full(m, v, dtype=float)
    v = _float_array(kv, v, [(m,), (rows, m)], kind, note)
    _check_values(kv, v, kind, nonneg=True)
    return a, b, v


def _check_ambient(amb, steps: int) -> float | np.ndarray:
    """The ambient as a finite float or a finite array at the ``steps + 1`` grid points."""
    if np.ndim(amb) == 0:
        amb_f = float(amb)
        if not math.isfinite(amb_f):
            raise _fail("ambient_C", amb_f, "must be finite")
        if amb_f <= _ABS_ZERO_C:
            raise _fail("ambient_C", amb_f, f"must lie above absolute zero ({_ABS_ZERO_C} C)")
        return amb_f
    arr = _float_array("ambient_C", amb, [(steps + 1,)], "point")
    _check_values("ambient_C", arr, "point", temperature=True)
    return arr


def _check_substeps(value, steps: int) -> int:
    """Solver steps per input row: an integer >= 1 that divides the number of steps."""
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < 1:
        raise _fail("substeps", value, "must be an integer >= 1")
    if steps % int(value):
        raise _fail("substeps", int(value), f"must divide the number of time steps ({steps})")
    return int(value)


def _rows_note(rows: int, steps: int, substeps: int) -> str:
    """How the row count of a per-step input follows from the grid (empty for one substep)."""
    if substeps == 1:
        return ""
    return f"; {rows} input steps = {steps} time steps / substeps {substeps}"


@dataclass(frozen=True, eq=False)
class NetworkProblem:
    """A thermal network with its inputs on a time grid (all SI, temperatures in C).

    Parameters
    ----------
    names : tuple of str
        Node names, ``n`` of them, unique; ``"ambient"`` and ``"time_s"`` are reserved.
    capacity_J_per_K : ndarray (n,)
        Heat capacity of each node [J/K]; > 0 for nodes that are free in any step, ignored
        for prescribed-temperature nodes.
    time_s : ndarray (steps+1,)
        Strictly increasing time grid [s]; step ``k`` covers ``[t_k, t_k+1)``.
    initial_C : ndarray (n,)
        Initial temperatures [C] (prescribed nodes start at their step-0 value).
    link_a, link_b : ndarray (m,) of int
        End nodes of the undirected conductances, ``-1`` = ambient.
    conductance_W_per_K : ndarray (m,) or (rows, m)
        Conductance of each link [W/K], >= 0, constant or per input step (paper Eq. 2);
        ``rows = steps / substeps``.
    flow_from, flow_to : ndarray (k,) of int
        Directed capacity flows, ``-1`` = ambient; node ``to`` receives
        ``Cdot (T_from - T_to)`` (paper Eq. 8).
    capacity_flow_W_per_K : ndarray (k,) or (rows, k)
        Capacity flow rate ``m_dot c_p`` of each flow [W/K], >= 0.
    power_W : ndarray (n,) or (rows, n)
        Heat source of each node at its reference temperature [W], piecewise constant.
    power_temp_coeff_per_K : ndarray (n,) or (rows, n)
        Temperature coefficient ``c`` [1/K]: ``P = power_W (1 + c (T - power_ref_C))``,
        treated implicitly.
    power_ref_C : ndarray (n,) or (rows, n)
        Reference temperature of the temperature coefficient [C].
    fixed_C : ndarray (n,) or (rows, n)
        Prescribed temperature [C]; NaN marks a free node.
    ambient_C : float or ndarray (steps+1,)
        Ambient temperature at the grid points [C], linear in between.
    substeps : int
        Solver steps per input step (default 1), a divisor of ``steps``: solver step ``k``
        uses row ``k // substeps`` of every per-step input, so the per-step arrays have
        ``rows = steps / substeps`` rows (a load step split into equal solver substeps
        carries its inputs once). Each substep is stepped by the input step's length over
        ``substeps``; the grid points inside an input step mark the outputs and the ambient
        only (their differences may differ from it in the last bits).

    Notes
    -----
    Scalars are accepted for the per-node arrays and broadcast to ``(n,)``. Every field is
    validated at construction; a bad value raises :class:`~thermal_core.errors.InputError`
    naming the field, the value and what is allowed. Use :func:`make_problem` for defaults.
    """

    names: tuple[str, ...]
    capacity_J_per_K: np.ndarray
    time_s: np.ndarray
    initial_C: np.ndarray
    link_a: np.ndarray
    link_b: np.ndarray
    conductance_W_per_K: np.ndarray
    flow_from: np.ndarray
    flow_to: np.ndarray
    capacity_flow_W_per_K: np.ndarray
    power_W: np.ndarray
    power_temp_coeff_per_K: np.ndarray
    power_ref_C: np.ndarray
    fixed_C: np.ndarray
    ambient_C: float | np.ndarray
    substeps: int = 1

    def __post_init__(self):
        set_ = object.__setattr__
        names = _check_names(self.names)
        n = len(names)
        set_(self, "names", names)

        t = _check_time(self.time_s)
        set_(self, "time_s", t)
        steps = t.size - 1
        sub = _check_substeps(self.substeps, steps)
        set_(self, "substeps", sub)
        rows = steps // sub
        note = _rows_note(rows, steps, sub)
        node_shapes = [(n,), (rows, n)]

        def per_node(name, value, **kw):
            if np.ndim(value) == 0:
                value = np.full(n, value, dtype=float)
            arr = _float_array(name, value, node_shapes, "node", note)
            _check_values(name, arr, "node", **kw)
            return arr

        fixed = per_node("fixed_C", self.fixed_C, allow_nan=True, temperature=True)
        set_(self, "fixed_C", fixed)
        ever_free = np.any(np.isnan(np.atleast_2d(fixed)), axis=0)
        cap = _float_array("capacity_J_per_K",
                           np.full(n, self.capacity_J_per_K, dtype=float)
                           if np.ndim(self.capacity_J_per_K) == 0 else self.capacity_J_per_K,
                           [(n,)], "node")
        bad = ever_free & ~(np.isfinite(cap) & (cap > 0))
        if np.any(bad):
            i = int(np.argmax(bad))
            raise _fail(f"capacity_J_per_K[{i}] ({names[i]})", float(cap[i]),
                        "must be finite and > 0 for a free node")
        set_(self, "capacity_J_per_K", np.where(ever_free, cap, 0.0))

        init = per_node("initial_C", self.initial_C, temperature=True)
        if init.ndim != 1:
            raise _fail("initial_C.shape", init.shape, f"must be ({n},)")
        set_(self, "initial_C", init)
        set_(self, "power_W", per_node("power_W", self.power_W))
        set_(self, "power_temp_coeff_per_K",
             per_node("power_temp_coeff_per_K", self.power_temp_coeff_per_K))
        set_(self, "power_ref_C", per_node("power_ref_C", self.power_ref_C))

        for kind, (ka, kb, kv) in {
            "link": ("link_a", "link_b", "conductance_W_per_K"),
            "flow": ("flow_from", "flow_to", "capacity_flow_W_per_K"),
        }.items():
            a, b, v = _check_edges(kind, (ka, kb, kv), getattr(self, ka), getattr(self, kb),
                                   getattr(self, kv), n, rows, note)
            set_(self, ka, a)
            set_(self, kb, b)
            set_(self, kv, v)

        set_(self, "ambient_C", _check_ambient(self.ambient_C, steps))

    # -- convenience --------------------------------------------------------------------
    @property
    def n_nodes(self) -> int:
        """Number of nodes (the ambient excluded)."""
        return len(self.names)

    @property
    def steps(self) -> int:
        """Number of time steps (solver steps)."""
        return self.time_s.size - 1

    @property
    def input_steps(self) -> int:
        """Number of input steps, the rows of a per-step input: ``steps / substeps``."""
        return self.steps // self.substeps

    def input_row(self, step: int) -> int:
        """Row of the per-step inputs used by solver step ``step``: ``step // substeps``."""
        return step // self.substeps

    def index(self, name: str) -> int:
        """Index of node ``name`` (``-1`` for ``"ambient"``)."""
        if name == AMBIENT:
            return -1
        try:
            return self.names.index(name)
        except ValueError:
            raise _fail("node", name, f"unknown node (known: {_known(self.names)})") from None

    def ambient_at_points(self) -> np.ndarray:
        """Ambient temperature at every grid point [C], shape (steps+1,)."""
        if np.ndim(self.ambient_C) == 0:
            return np.full(self.time_s.size, float(self.ambient_C))
        return np.asarray(self.ambient_C, dtype=float)

    def topology_key(self) -> tuple:
        """Hashable description of the sparsity structure (what :func:`prepare` depends on)."""
        return (self.n_nodes, self.link_a.tobytes(), self.link_b.tobytes(),
                self.flow_from.tobytes(), self.flow_to.tobytes())


def _known(names: Sequence[str], limit: int = 12) -> str:
    shown = list(names[:limit])
    more = f", ... ({len(names) - limit} more)" if len(names) > limit else ""
    return ", ".join(shown) + more


def time_grid(end_s: float, step_s: float = 1.0) -> np.ndarray:
    """Uniform time grid ``0, step_s, ..., end_s`` [s].

    Parameters
    ----------
    end_s : float
        End time [s], an integer multiple of ``step_s`` (relative tolerance 1e-9).
    step_s : float
        Time step [s], > 0.

    Returns
    -------
    ndarray
        Grid points [s], shape (steps+1,).
    """
    if not (step_s > 0 and math.isfinite(step_s)):
        raise _fail("step_s", step_s, "must be finite and > 0")
    if not (end_s > 0 and math.isfinite(end_s)):
        raise _fail("end_s", end_s, "must be finite and > 0")
    steps = round(end_s / step_s)
    if steps < 1 or abs(steps * step_s - end_s) > 1e-9 * end_s:
        raise _fail("end_s", end_s, f"must be a positive integer multiple of step_s = {step_s}")
    return np.arange(steps + 1) * float(step_s)


def _resolve_ends(name: str, ends, names: Sequence[str]) -> np.ndarray:
    ends = list(ends) if not isinstance(ends, np.ndarray) else ends
    if isinstance(ends, list) and any(isinstance(e, str) for e in ends):
        lookup = {nm: i for i, nm in enumerate(names)}
        lookup[AMBIENT] = -1
        out = []
        for i, e in enumerate(ends):
            if isinstance(e, str):
                if e not in lookup:
                    raise _fail(f"{name}[{i}]", e, f"unknown node (known: {_known(names)})")
                out.append(lookup[e])
            else:
                out.append(e)
        return np.asarray(out, dtype=np.int64)
    return np.asarray(ends, dtype=np.int64) if len(ends) else np.zeros(0, dtype=np.int64)


def _per_edge(value, m: int) -> np.ndarray:
    """Link or flow values as a float array; a scalar is repeated for the ``m`` edges."""
    arr = np.asarray(value, dtype=float)
    if arr.ndim == 0:
        arr = np.full(m, float(arr))
    return arr


def make_problem(
    names: Sequence[str],
    capacity_J_per_K,
    time_s,
    *,
    initial_C=None,
    link_a: Sequence = (),
    link_b: Sequence = (),
    conductance_W_per_K=(),
    flow_from: Sequence = (),
    flow_to: Sequence = (),
    capacity_flow_W_per_K=(),
    power_W=0.0,
    power_temp_coeff_per_K=0.0,
    power_ref_C=0.0,
    fixed_C=None,
    ambient_C=20.0,
    substeps: int = 1,
) -> NetworkProblem:
    """Build and validate a :class:`NetworkProblem` with defaults.

    Parameters
    ----------
    names : sequence of str
        Node names.
    capacity_J_per_K : float or array (n,)
        Heat capacities [J/K].
    time_s : array (steps+1,)
        Time grid [s] (see :func:`time_grid`).
    initial_C : float or array (n,), optional
        Initial temperatures [C]; default the ambient at ``time_s[0]``.
    link_a, link_b : sequence of int or str
        Link ends as indices (``-1`` = ambient) or node names (``"ambient"``).
    conductance_W_per_K : float or array (m,) or (rows, m)
        Link conductances [W/K], constant or per input step (``rows = steps / substeps``).
    flow_from, flow_to : sequence of int or str
        Capacity flow ends, as for links.
    capacity_flow_W_per_K : float or array (k,) or (rows, k)
        Capacity flow rates [W/K].
    power_W, power_temp_coeff_per_K, power_ref_C : float or array (n,) or (rows, n)
        Sources [W], their temperature coefficients [1/K] and reference temperatures [C];
        default no source, no coefficient.
    fixed_C : float or array (n,) or (rows, n), optional
        Prescribed temperatures [C], NaN = free; default all nodes free.
    ambient_C : float or array (steps+1,)
        Ambient temperature [C], default 20.
    substeps : int
        Solver steps per input step (default 1), see :class:`NetworkProblem`.

    Returns
    -------
    NetworkProblem
        The validated problem; a bad value raises ``InputError`` naming the field.
    """
    names = _check_names(names)
    n = len(names)
    la = _resolve_ends("link_a", link_a, names)
    lb = _resolve_ends("link_b", link_b, names)
    ff = _resolve_ends("flow_from", flow_from, names)
    ft = _resolve_ends("flow_to", flow_to, names)
    amb0 = float(np.ravel(ambient_C)[0]) if np.size(ambient_C) else 20.0
    if initial_C is None:
        initial_C = np.full(n, amb0)
    if fixed_C is None:
        fixed_C = np.full(n, np.nan)
    return NetworkProblem(
        names=names, capacity_J_per_K=capacity_J_per_K, time_s=time_s, initial_C=initial_C,
        link_a=la, link_b=lb, conductance_W_per_K=_per_edge(conductance_W_per_K, la.size),
        flow_from=ff, flow_to=ft,
        capacity_flow_W_per_K=_per_edge(capacity_flow_W_per_K, ff.size),
        power_W=power_W, power_temp_coeff_per_K=power_temp_coeff_per_K,
        power_ref_C=power_ref_C, fixed_C=fixed_C, ambient_C=ambient_C, substeps=substeps,
    )

