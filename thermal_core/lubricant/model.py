"""The Lubricant: Ubbelohde-Walther viscosity, linear density, Cragoe-shaped k and c_p.

Temperatures are in kelvin (SI) in every method; the ``*_C`` helpers take deg C.
Kinematic viscosity is returned in m2/s, dynamic viscosity in Pa s.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, fields
from functools import cached_property
from typing import Any

import numpy as np

from thermal_core.errors import ConfigError
from thermal_core.lubricant.correlations import (
    _WALTHER_C_RANGE,
    BASE_OILS,
    DENSITY_COEFFICIENT_PER_K,
    PRESSURE_VISCOSITY_COEFFICIENTS,
    PROPERTY_T_REF_C,
    T_ZERO_C_IN_K,
    _kelvin,
    walther_fit,
)

__all__ = ["Lubricant"]


def _check_values(v: Mapping[str, Any], key_prefix: str) -> None:
    """Validate lubricant values; raise ConfigError naming ``key_prefix.key``."""

    def positive(key: str) -> float:
        x = v[key]
        if isinstance(x, bool) or not isinstance(x, (int, float)) or not np.isfinite(x) or x <= 0:
            raise ConfigError(f"{key_prefix}.{key}", x, "must be a positive number")
        return float(x)

    nu40 = positive("nu40_mm2_s")
    nu100 = positive("nu100_mm2_s")
    if nu100 >= nu40:
        raise ConfigError(
            f"{key_prefix}.nu100_mm2_s", v["nu100_mm2_s"], f"must be < nu40_mm2_s = {nu40}"
        )
    rho = positive("rho15_kg_m3")
    if not 500.0 <= rho <= 1500.0:
        raise ConfigError(f"{key_prefix}.rho15_kg_m3", rho, "must be within 500...1500 kg/m3")
    positive("k_W_per_mK")
    positive("cp_J_per_kgK")
    if v["base_oil"] not in BASE_OILS:
        raise ConfigError(f"{key_prefix}.base_oil", v["base_oil"], f"known: {', '.join(BASE_OILS)}")
    c = v["walther_c"]
    if not isinstance(c, (int, float)) or not _WALTHER_C_RANGE[0] <= c <= _WALTHER_C_RANGE[1]:
        raise ConfigError(
            f"{key_prefix}.walther_c", c, "0.7 (ASTM D341) or 0.8 (DIN 51563); range 0.6...1.0"
        )
    a = v["alpha_T_per_K"]
    if a is not None and (not isinstance(a, (int, float)) or not -3e-3 <= a <= 0.0):
        raise ConfigError(f"{key_prefix}.alpha_T_per_K", a, "must be within -3e-3...0 1/K")



@dataclass(frozen=True)
class Lubricant:
    """A gear oil: Ubbelohde-Walther viscosity, linear density, Cragoe-shaped k and c_p.

    Parameters
    ----------
    name : str
        Identifier.
    nu40_mm2_s, nu100_mm2_s : float
        Kinematic viscosity at 40 and 100 deg C [mm2/s] (datasheet values).
    rho15_kg_m3 : float
        Density at 15 deg C [kg/m3].
    k_W_per_mK : float
        Thermal conductivity at PROPERTY_T_REF_C = 40 deg C [W/(m K)].
    cp_J_per_kgK : float
        Specific heat at 40 deg C [J/(kg K)].
    base_oil : str
        One of BASE_OILS ("mineral", "pao", "ester", "pag").
    walther_c : float
        Walther constant [mm2/s]: 0.7 (ASTM D341) or 0.8 (DIN 51563, default).
    alpha_T_per_K : float or None
        Density temperature coefficient [1/K]; None takes DENSITY_COEFFICIENT_PER_K[base_oil].
    sources : tuple of (str, str)
        (field name, source) pairs.
    assumptions : tuple of str
        Names of fields whose values are assumptions rather than datasheet values.

    Notes
    -----
    - Viscosity: log10 log10(nu + c) = A - B log10 T (T in K, nu in mm2/s), fitted through
      nu40 and nu100 (ASTM D341 / DIN 51563; physics.md section 6 [V:code]). The ASTM
      low-viscosity correction for nu < 2 mm2/s is not applied.
    - Density: rho = rho15 [1 + alpha_T (theta - 15)] (GEARpie, physics.md 6 [V:code]).
    - k and c_p: the stored 40 deg C values scaled with the temperature shape of Cragoe's
      correlations, k ~ (1 - 0.00054 theta) and c_p ~ (1.684 + 0.00339 theta).
      [GK] unverified: the Cragoe slopes are not checked against a primary source.
    - Pressure-viscosity coefficient: alpha_p = s nu^t 1e-8 1/Pa (Gear-Calculation, Fernandes
      et al. 2015) [V:code, pairs for PAO/ester/PAG uncertain].

    Examples
    --------
    >>> from thermal_core.lubricant import get_lubricant
    >>> oil = get_lubricant("vw_id3_ev_oil_70w75")
    >>> round(float(oil.nu_m2_s_C(80.0)) * 1e6, 2)
    9.12
    """

    name: str
    nu40_mm2_s: float
    nu100_mm2_s: float
    rho15_kg_m3: float
    k_W_per_mK: float
    cp_J_per_kgK: float
    base_oil: str
    walther_c: float = 0.8
    alpha_T_per_K: float | None = None
    sources: tuple[tuple[str, str], ...] = ()
    assumptions: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        values = {f.name: getattr(self, f.name) for f in fields(self)}
        _check_values(values, "lubricant")
        if self.alpha_T_per_K is None:
            object.__setattr__(self, "alpha_T_per_K", DENSITY_COEFFICIENT_PER_K[self.base_oil])
        object.__setattr__(self, "sources", tuple((str(k), str(s)) for k, s in self.sources))
        object.__setattr__(self, "assumptions", tuple(str(a) for a in self.assumptions))

    # ---- Walther viscosity -------------------------------------------------------------
    @cached_property
    def _walther(self) -> tuple[float, float]:
        return walther_fit(
            self.nu40_mm2_s,
            40.0 + T_ZERO_C_IN_K,
            self.nu100_mm2_s,
            100.0 + T_ZERO_C_IN_K,
            c=self.walther_c,
        )

    def walther_constants(self) -> tuple[float, float]:
        """Ubbelohde-Walther constants (A, B) for nu in mm2/s and T in K (ASTM D341/DIN 51563).

        Returns
        -------
        (A, B) : tuple of float
            log10 log10(nu + walther_c) = A - B log10 T.
        """
        return self._walther

    def nu_m2_s(self, T_K: Any) -> Any:
        """Kinematic viscosity, Ubbelohde-Walther (ASTM D341 / DIN 51563).

        nu = 10^(10^(A - B log10 T)) - c  [mm2/s], returned in m2/s.

        Parameters
        ----------
        T_K : array_like
            Oil temperature [K].

        Returns
        -------
        nu : ndarray
            Kinematic viscosity [m2/s].

        Notes
        -----
        Validity: interpolation between 40 and 100 deg C; the extrapolation to -30...150 deg C
        is the usual practice of ASTM D341.
        """
        A, B = self._walther
        T = _kelvin(T_K)
        return (10.0 ** (10.0 ** (A - B * np.log10(T))) - self.walther_c) * 1e-6

    def rho(self, T_K: Any) -> Any:
        """Density, linear in temperature: rho = rho15 [1 + alpha_T (theta - 15)] [kg/m3].

        Parameters
        ----------
        T_K : array_like
            Oil temperature [K].

        Returns
        -------
        rho : ndarray
            Density [kg/m3].

        Notes
        -----
        Source of alpha_T by base oil: GEARpie LUBRICANT_LIBRARY (physics.md 6 [V:code]).
        """
        theta = _kelvin(T_K) - T_ZERO_C_IN_K
        return self.rho15_kg_m3 * (1.0 + self.alpha_T_per_K * (theta - 15.0))

    def eta_Pa_s(self, T_K: Any) -> Any:
        """Dynamic viscosity eta = rho(T) nu(T) [Pa s].

        Parameters
        ----------
        T_K : array_like
            Oil temperature [K].

        Returns
        -------
        eta : ndarray
            Dynamic viscosity [Pa s].
        """
        return self.rho(T_K) * self.nu_m2_s(T_K)

    def k(self, T_K: Any) -> Any:
        """Thermal conductivity [W/(m K)], stored 40 deg C value with Cragoe's slope.

        k(theta) = k_40 (1 - 0.00054 theta) / (1 - 0.00054 * 40)

        Parameters
        ----------
        T_K : array_like
            Oil temperature [K].

        Returns
        -------
        k : ndarray
            Thermal conductivity [W/(m K)].

        Notes
        -----
        [GK] unverified temperature slope (Cragoe 1929, physics.md 6).
        """
        theta = _kelvin(T_K) - T_ZERO_C_IN_K
        return self.k_W_per_mK * (1.0 - 0.00054 * theta) / (1.0 - 0.00054 * PROPERTY_T_REF_C)

    def cp(self, T_K: Any) -> Any:
        """Specific heat [J/(kg K)], stored 40 deg C value with Cragoe's slope.

        c_p(theta) = c_p,40 (1.684 + 0.00339 theta) / (1.684 + 0.00339 * 40)

        Parameters
        ----------
        T_K : array_like
            Oil temperature [K].

        Returns
        -------
        cp : ndarray
            Specific heat [J/(kg K)].

        Notes
        -----
        [GK] unverified temperature slope (Cragoe 1929, physics.md 6).
        """
        theta = _kelvin(T_K) - T_ZERO_C_IN_K
        return self.cp_J_per_kgK * (1.684 + 0.00339 * theta) / (1.684 + 0.00339 * PROPERTY_T_REF_C)

    def pressure_viscosity_Pa(self, T_K: Any) -> Any:
        """Pressure-viscosity coefficient alpha_p [1/Pa] (note: the unit is 1/Pa).

        alpha_p = s nu^t 1e-8,  nu in mm2/s, (s, t) from PRESSURE_VISCOSITY_COEFFICIENTS.

        Parameters
        ----------
        T_K : array_like
            Oil temperature [K].

        Returns
        -------
        alpha_p : ndarray
            Pressure-viscosity coefficient [1/Pa].

        Notes
        -----
        Source: Gear-Calculation GearC/oils.py after Fernandes et al., Tribol. Int. 88 (2015)
        298-309 [V:code]. The (s, t) pairs for PAO, ester and PAG disagree between two codes
        of the same group (physics.md 6); only the mineral pair is consistent.

        References
        ----------
        Fernandes, Marques, Martins, Seabra, "Gearbox power loss. Part I", Tribol. Int. 88
        (2015), doi:10.1016/j.triboint.2014.11.017.
        """
        s, t = PRESSURE_VISCOSITY_COEFFICIENTS[self.base_oil]
        return s * (self.nu_m2_s(T_K) * 1e6) ** t * 1e-8

    # ---- deg C helpers -----------------------------------------------------------------
    def nu_m2_s_C(self, T_C: Any) -> Any:
        """Kinematic viscosity [m2/s] at T_C [deg C]; see nu_m2_s."""
        return self.nu_m2_s(np.asarray(T_C, dtype=float) + T_ZERO_C_IN_K)

    def rho_C(self, T_C: Any) -> Any:
        """Density [kg/m3] at T_C [deg C]; see rho."""
        return self.rho(np.asarray(T_C, dtype=float) + T_ZERO_C_IN_K)

    def eta_Pa_s_C(self, T_C: Any) -> Any:
        """Dynamic viscosity [Pa s] at T_C [deg C]; see eta_Pa_s."""
        return self.eta_Pa_s(np.asarray(T_C, dtype=float) + T_ZERO_C_IN_K)

    def k_C(self, T_C: Any) -> Any:
        """Thermal conductivity [W/(m K)] at T_C [deg C]; see k."""
        return self.k(np.asarray(T_C, dtype=float) + T_ZERO_C_IN_K)

    def cp_C(self, T_C: Any) -> Any:
        """Specific heat [J/(kg K)] at T_C [deg C]; see cp."""
        return self.cp(np.asarray(T_C, dtype=float) + T_ZERO_C_IN_K)

    # ---- provenance --------------------------------------------------------------------
    def source(self, field_name: str) -> str:
        """Source text of one field ("" if none was given)."""
        return dict(self.sources).get(field_name, "")
