"""Free (natural) convection: Churchill-Chu plate and cylinder, VDI horizontal plate.

The Nusselt correlations are vectorised reimplementations of the ``ht`` package
functions of the same formula (``ht.conv_free_immersed``); tests check them
against ``ht`` to 1e-12 relative. ``ht`` is not imported here.
"""

from __future__ import annotations

import numpy as np

from thermal_core.errors import ConfigError
from thermal_core.properties.air import air_properties

__all__ = [
    "STANDARD_GRAVITY",
    "grashof",
    "rayleigh",
    "nu_vertical_plate_churchill_chu",
    "nu_horizontal_cylinder_churchill_chu",
    "nu_horizontal_plate_vdi",
    "L_horizontal_plate_vdi",
    "HOUSING_FACE_ORIENTATIONS",
    "h_free_housing_face",
]

STANDARD_GRAVITY = 9.80665
"""Standard acceleration of gravity [m/s2] (CGPM 1901; same as ``fluids.constants.g``)."""


def grashof(L, beta, T1, T2, nu, g=STANDARD_GRAVITY):
    r"""Grashof number, the form of ``fluids.core.Grashof``.

    .. math:: Gr = \frac{g \beta |T_2 - T_1| L^3}{\nu^2}

    Parameters
    ----------
    L : array_like
        Characteristic length [m]
    beta : array_like
        Volumetric expansion coefficient [1/K] (1/T for an ideal gas)
    T1, T2 : array_like
        Surface and fluid temperatures [K]
    nu : array_like
        Kinematic viscosity [m2/s]
    g : float, optional
        Gravity [m/s2]

    Returns
    -------
    Gr : ndarray
        Grashof number [-]

    References
    ----------
    Bergman, Lavine, Incropera, DeWitt, Fundamentals of Heat and Mass Transfer,
    7th ed., Wiley 2011, eq. 9.12; ``fluids.core.Grashof``.
    """
    L = np.asarray(L, dtype=float)
    nu = np.asarray(nu, dtype=float)
    dT = np.abs(np.asarray(T2, dtype=float) - np.asarray(T1, dtype=float))
    return g * np.asarray(beta, dtype=float) * dT * L * L * L / (nu * nu)


def rayleigh(Pr, Gr):
    r"""Rayleigh number :math:`Ra = Pr\,Gr` [-] (``fluids.core.Rayleigh``).

    Parameters
    ----------
    Pr : array_like
        Prandtl number [-]
    Gr : array_like
        Grashof number [-]

    Returns
    -------
    Ra : ndarray
        Rayleigh number [-]
    """
    return np.asarray(Pr, dtype=float) * np.asarray(Gr, dtype=float)


def nu_vertical_plate_churchill_chu(Pr, Gr):
    r"""Mean Nusselt number of an isothermal vertical plate, Churchill & Chu (1975).

    .. math:: Nu_L = \left[0.825 + \frac{0.387 Ra_L^{1/6}}{[1 + (0.492/Pr)^{9/16}]^{8/27}}\right]^2

    Parameters
    ----------
    Pr : array_like
        Prandtl number at film temperature [-]
    Gr : array_like
        Grashof number with respect to plate height [-]

    Returns
    -------
    Nu : ndarray
        Nusselt number h L / k with respect to plate height [-]

    Notes
    -----
    Smooth over laminar and turbulent flow; valid for all Ra (Churchill-Chu
    quote 1e-1 < Ra < 1e12). Vectorised reimplementation of
    ``ht.Nu_vertical_plate_Churchill`` (same operation order).

    References
    ----------
    S. W. Churchill, H. H. S. Chu, Correlating equations for laminar and
    turbulent free convection from a vertical plate, Int. J. Heat Mass Transfer
    18 (1975) 1323-1329, doi:10.1016/0017-9310(75)90243-4; Bergman et al.,
    Fundamentals of Heat and Mass Transfer, 7th ed., eq. 9.26.

    Examples
    --------
    >>> float(nu_vertical_plate_churchill_chu(0.69, 2.63e9))  # ht test value
    147.16185223770603
    """
    Pr = np.asarray(Pr, dtype=float)
    Ra = Pr * np.asarray(Gr, dtype=float)
    term = 0.825 + (0.387 * Ra ** (1 / 6.0) * (1.0 + (Pr / 0.492) ** (-0.5625)) ** (-8.0 / 27.0))
    return term * term


def nu_horizontal_cylinder_churchill_chu(Pr, Gr):
    r"""Mean Nusselt number of an isothermal horizontal cylinder, Churchill & Chu (1975).

    .. math:: Nu_D = \left[0.60 + \frac{0.387 Ra_D^{1/6}}{[1 + (0.559/Pr)^{9/16}]^{8/27}}\right]^2

    Parameters
    ----------
    Pr : array_like
        Prandtl number at film temperature [-]
    Gr : array_like
        Grashof number with respect to the diameter [-]

    Returns
    -------
    Nu : ndarray
        Nusselt number h D / k [-]

    Notes
    -----
    Valid for 1e-5 < Ra_D < 1e12. Vectorised reimplementation of
    ``ht.Nu_horizontal_cylinder_Churchill_Chu``.

    References
    ----------
    S. W. Churchill, H. H. S. Chu, Correlating equations for laminar and
    turbulent free convection from a horizontal cylinder, Int. J. Heat Mass
    Transfer 18 (1975) 1049-1053, doi:10.1016/0017-9310(75)90222-7; Bergman et al.,
    7th ed., eq. 9.34.

    Examples
    --------
    >>> float(nu_horizontal_cylinder_churchill_chu(0.69, 2.63e9))  # ht test value
    139.13493970073597
    """
    Pr = np.asarray(Pr, dtype=float)
    Ra = Pr * np.asarray(Gr, dtype=float)
    return (0.6 + 0.387 * Ra ** (1 / 6.0) / (1.0 + (0.559 / Pr) ** (9 / 16.0)) ** (8 / 27.0)) ** 2


def nu_horizontal_plate_vdi(Pr, Gr, buoyancy=True):
    r"""Mean Nusselt number of an isothermal horizontal plate, VDI Heat Atlas (2010).

    Buoyancy-assisted face (hot face up or cold face down):

    .. math:: Nu = 0.766 (Ra f_2)^{1/5} \ (Ra f_2 < 7\cdot10^4), \quad
              Nu = 0.15 (Ra f_2)^{1/3} \ \text{otherwise},\quad
              f_2 = [1 + (0.322/Pr)^{0.55}]^{20/11}

    Stable face (hot face down or cold face up):

    .. math:: Nu = 0.6 (Ra f_1)^{1/5},\quad f_1 = [1 + (0.492/Pr)^{9/16}]^{-16/9}

    Parameters
    ----------
    Pr : array_like
        Prandtl number at film temperature [-]
    Gr : array_like
        Grashof number with respect to L = ab/(2(a+b)) [-] (see :func:`L_horizontal_plate_vdi`)
    buoyancy : array_like of bool, optional
        True where the face is buoyancy-assisted, broadcast with Pr and Gr

    Returns
    -------
    Nu : ndarray
        Nusselt number h L / k [-]

    Notes
    -----
    Vectorised reimplementation of ``ht.Nu_horizontal_plate_VDI`` (both
    branches are evaluated and selected elementwise). The stable-face form is
    recommended for laminar flow (about 1e3 < Ra f_1 < 1e10).

    References
    ----------
    VDI Heat Atlas, 2nd ed., Springer 2010, chapter F2; K. Stewartson, On the
    free convection from a horizontal plate, ZAMP 9 (1958) 276-282,
    doi:10.1007/BF02033031; ``ht.conv_free_immersed.Nu_horizontal_plate_VDI``.

    Examples
    --------
    >>> float(nu_horizontal_plate_vdi(5.54, 3.21e8, True))  # ht test value
    203.89681224927565
    >>> float(nu_horizontal_plate_vdi(5.54, 3.21e8, False))
    39.16864971535617
    """
    Pr, Gr, assisted = np.broadcast_arrays(np.asarray(Pr, dtype=float),
                                           np.asarray(Gr, dtype=float),
                                           np.asarray(buoyancy, dtype=bool))
    Ra = Pr * Gr
    Nu = np.empty(Ra.shape)
    # each element through its own branch only (the fractional powers are the cost)
    Nu[assisted] = _vdi_assisted(Pr[assisted], Ra[assisted])
    stable = ~assisted
    f1 = (1.0 + (0.492 / Pr[stable]) ** (9.0 / 16.0)) ** (-16.0 / 9.0)
    Nu[stable] = 0.6 * (Ra[stable] * f1) ** 0.2
    return Nu


def _vdi_assisted(Pr: np.ndarray, Ra: np.ndarray) -> np.ndarray:
    """The buoyancy-assisted VDI plate (1-D arrays): laminar below Ra f_2 = 7e4."""
    Raf2 = Ra * (1.0 + (0.322 / Pr) ** 0.55) ** (20.0 / 11.0)
    Nu = np.empty(Raf2.shape)
    lam = Raf2 < 7e4
    Nu[lam] = 0.766 * Raf2[lam] ** 0.2
    Nu[~lam] = 0.15 * Raf2[~lam] ** (1.0 / 3.0)
    return Nu


def L_horizontal_plate_vdi(a, b):
    r"""Characteristic length of a horizontal rectangular plate, :math:`L = ab/(2(a+b))` [m].

    Parameters
    ----------
    a, b : array_like
        Side lengths [m]

    Returns
    -------
    L : ndarray
        Area over perimeter [m]

    References
    ----------
    VDI Heat Atlas, 2nd ed., Springer 2010, chapter F2 (as in ``ht.Nu_horizontal_plate_VDI``).
    """
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    return a * b / (2.0 * (a + b))


def _nu_vertical(Pr, Gr, buoyancy_up):
    return nu_vertical_plate_churchill_chu(Pr, Gr)


def _nu_cylinder(Pr, Gr, buoyancy_up):
    return nu_horizontal_cylinder_churchill_chu(Pr, Gr)


def _nu_face_up(Pr, Gr, hot):
    # An upward face is buoyancy-assisted when it is hotter than the air.
    return nu_horizontal_plate_vdi(Pr, Gr, hot)


def _nu_face_down(Pr, Gr, hot):
    # A downward face is buoyancy-assisted when it is colder than the air.
    return nu_horizontal_plate_vdi(Pr, Gr, ~hot)


HOUSING_FACE_ORIENTATIONS = {
    "vertical": _nu_vertical,
    "up": _nu_face_up,
    "down": _nu_face_down,
    "cylinder": _nu_cylinder,
}
"""Orientation of a housing face -> Nusselt function (Pr, Gr, surface hotter than air)."""


def h_free_housing_face(orientation, L, T_surface, T_air):
    r"""Free-convection coefficient of a housing face in still air [W/(m2 K)].

    .. math:: h = Nu(Pr, Gr)\,\frac{k}{L},\quad Gr = \frac{g \beta |T_s - T_\infty| L^3}{\nu^2},
              \quad \beta = 1/T_\infty

    Air properties (k, nu, Pr) at the film temperature (T_s + T_inf)/2
    (:func:`thermal_core.properties.air.air_properties`).

    Parameters
    ----------
    orientation : str
        ``"vertical"`` (Churchill-Chu plate, L = height), ``"up"`` (face looking up,
        VDI plate), ``"down"`` (face looking down, VDI plate), with L = ab/(2(a+b))
        for both, or ``"cylinder"`` (horizontal cylinder, Churchill-Chu, L = diameter)
    L : array_like
        Characteristic length [m]
    T_surface : array_like
        Surface temperature [K]
    T_air : array_like
        Ambient air temperature far from the surface [K]

    Returns
    -------
    h : ndarray
        Mean convective heat-transfer coefficient [W/(m2 K)]

    Raises
    ------
    ConfigError
        For an unknown orientation.

    Notes
    -----
    For "up" and "down" the buoyancy-assisted VDI form is used where the flow is
    unstable (hot face up, cold face down) and the stable form otherwise.
    beta = 1/T_inf for air follows the physics reference, section 7.1. Radiation
    is not included (see :mod:`thermal_core.correlations.radiation`).

    References
    ----------
    See :func:`nu_vertical_plate_churchill_chu`, :func:`nu_horizontal_plate_vdi`,
    :func:`nu_horizontal_cylinder_churchill_chu`.
    """
    try:
        nu_func = HOUSING_FACE_ORIENTATIONS[orientation]
    except (KeyError, TypeError):
        raise ConfigError(
            "orientation", orientation, "known: " + ", ".join(HOUSING_FACE_ORIENTATIONS)
        ) from None
    L = np.asarray(L, dtype=float)
    T_s = np.asarray(T_surface, dtype=float)
    T_a = np.asarray(T_air, dtype=float)
    air = air_properties(0.5 * (T_s + T_a))
    Gr = grashof(L, 1.0 / T_a, T_s, T_a, air.nu)
    return nu_func(air.Pr, Gr, T_s > T_a) * air.k / L
