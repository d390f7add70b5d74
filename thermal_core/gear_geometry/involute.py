"""Involute function and its inverse (ISO 21771:2007).

Angles in radians; both functions broadcast over numpy arrays.

References
----------
ISO 21771:2007, Gears - Cylindrical involute gears and gear pairs - Concepts and geometry.
"""

from __future__ import annotations

import math

import numpy as np

from thermal_core.errors import InputError

__all__ = [
    "involute",
    "inverse_involute",
]

_NEWTON_MAX_ITER = 60
_SERIES_LIMIT = 0.1
# tan(a) - a = a^3 (1/3 + 2/15 a^2 + 17/315 a^4 + ...): Taylor coefficients of tan, used for
# |a| < 0.1 where tan(a) - a loses digits to cancellation (truncation error < 1e-15 relative).
_TAN_SERIES = np.array(
    [1 / 3, 2 / 15, 17 / 315, 62 / 2835, 1382 / 155925, 21844 / 6081075, 929569 / 638512875]
)
# The same coefficients, highest order first, as Python floats (the scalar Horner loop).
_TAN_SERIES_HORNER = tuple(float(c) for c in _TAN_SERIES[::-1])
#: Scalar types that take the scalar paths (the same operations on one float64, no arrays).
_SCALARS = (float, np.float64)


def _involute_scalar(a: float) -> float:
    """:func:`involute` of one float: the same operations in the same order, so the same bits.

    ``np.polyval`` is Horner's scheme from ``y = 0`` (``y = y * x + p``); the loop below
    starts at the first coefficient (``0 * x + p[0]`` is ``p[0]``) and goes on alike.
    """
    if abs(a) < _SERIES_LIMIT:
        a2 = a * a
        y = _TAN_SERIES_HORNER[0]
        for p in _TAN_SERIES_HORNER[1:]:
            y = y * a2 + p
        return a * a2 * y
    return float(np.tan(a)) - a


def involute(alpha):
    """Involute function inv(alpha) = tan(alpha) - alpha (ISO 21771:2007).

    For |alpha| < 0.1 rad the Taylor series of tan is used to avoid cancellation.

    Parameters
    ----------
    alpha : float or array
        Profile (pressure) angle [rad], 0 <= alpha < pi/2.

    Returns
    -------
    float or array
        inv(alpha) [rad].

    Examples
    --------
    >>> round(float(involute(np.radians(20.0))), 6)
    0.014904
    """
    if type(alpha) in _SCALARS:
        return np.asarray(_involute_scalar(float(alpha)))
    alpha = np.asarray(alpha, dtype=float)
    small = np.abs(alpha) < _SERIES_LIMIT
    a2 = alpha * alpha
    series = alpha * a2 * np.polyval(_TAN_SERIES[::-1], a2)
    return np.where(small, series, np.tan(alpha) - alpha)


def inverse_involute(inv):
    """Inverse involute function: alpha with tan(alpha) - alpha = inv (Newton iteration).

    f(a) = tan(a) - a - inv is increasing and convex on [0, pi/2), so Newton's method
    started right of the root converges monotonically. The start value
    min(cbrt(3 inv), arctan(inv + pi/2)) lies right of the root because
    tan(a) - a >= a**3/3 and a = arctan(inv + a) < arctan(inv + pi/2).

    Parameters
    ----------
    inv : float or array
        Value of the involute function [rad], >= 0.

    Returns
    -------
    float or array
        alpha [rad] in [0, pi/2), accurate to better than 1e-12 rad.

    Raises
    ------
    InputError
        If ``inv`` is negative or not finite.
    """
    if type(inv) in _SCALARS:
        return _inverse_involute_scalar(float(inv))
    c = np.asarray(inv, dtype=float)
    if not np.all(np.isfinite(c)) or np.any(c < 0.0):
        raise InputError(f"inv = {c.tolist()!r}: must be finite and >= 0 [rad]")
    a = np.minimum(np.cbrt(3.0 * c), np.arctan(c + 0.5 * np.pi))
    for _ in range(_NEWTON_MAX_ITER):
        t = np.tan(a)
        slope = t * t
        positive = slope > 0.0
        step = np.where(positive, (involute(a) - c) / np.where(positive, slope, 1.0), 0.0)
        a = a - step
        if np.all(np.abs(step) <= 1e-15 * (1.0 + np.abs(a))):
            break
    return a


def _inverse_involute_scalar(c: float) -> np.float64:
    """:func:`inverse_involute` of one float, step for step as the array version (same bits)."""
    if not math.isfinite(c) or c < 0.0:
        raise InputError(f"inv = {c!r}: must be finite and >= 0 [rad]")
    a = float(np.minimum(np.cbrt(3.0 * c), np.arctan(c + 0.5 * np.pi)))
    for _ in range(_NEWTON_MAX_ITER):
        t = float(np.tan(a))
        slope = t * t
        step = (_involute_scalar(a) - c) / slope if slope > 0.0 else 0.0
        a = a - step
        if abs(step) <= 1e-15 * (1.0 + abs(a)):
            break
    return np.float64(a)
