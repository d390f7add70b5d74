"""Solid materials library: thermal properties read from ``thermal_core/data/materials.toml``.

Every entry carries its source and an ``assumption`` flag; see
``thermal_core/data/README_materials.md``.
"""

from __future__ import annotations

import tomllib
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

from thermal_core.errors import ConfigError

__all__ = ["MATERIALS_FILE", "Material", "get_material", "list_materials", "load_materials"]

MATERIALS_FILE = Path(__file__).resolve().parent.parent / "data" / "materials.toml"
"""The shipped materials file."""


@dataclass(frozen=True)
class Material:
    """Thermal properties of one solid near room temperature.

    Attributes
    ----------
    name : str
        Table key, e.g. ``steel_100Cr6``
    k_W_per_mK : float
        Thermal conductivity [W/(m K)]
    rho_kg_per_m3 : float
        Density [kg/m3]
    c_J_per_kgK : float
        Specific heat [J/(kg K)]
    source : str
        Where the values come from
    assumption : bool
        True if the values are typical or assumed rather than from a cited data set
    description : str
        Long name
    note : str
        Remarks on the values
    aliases : tuple of str
        Other names accepted by :func:`get_material`
    """

    name: str
    k_W_per_mK: float
    rho_kg_per_m3: float
    c_J_per_kgK: float
    source: str
    assumption: bool
    description: str = ""
    note: str = ""
    aliases: tuple[str, ...] = ()

    def __post_init__(self):
        for key in ("k_W_per_mK", "rho_kg_per_m3", "c_J_per_kgK"):
            value = getattr(self, key)
            if not (isinstance(value, (int, float)) and value > 0.0):
                raise ConfigError(f"materials.{self.name}.{key}", value, "must be a number > 0")

    @property
    def diffusivity_m2_per_s(self) -> float:
        """Thermal diffusivity k/(rho c) [m2/s]."""
        return self.k_W_per_mK / (self.rho_kg_per_m3 * self.c_J_per_kgK)

    @property
    def volumetric_heat_capacity_J_per_m3K(self) -> float:
        """Volumetric heat capacity rho c [J/(m3 K)]."""
        return self.rho_kg_per_m3 * self.c_J_per_kgK


_REQUIRED = ("k_W_per_mK", "rho_kg_per_m3", "c_J_per_kgK", "source", "assumption")


def _parse(path: Path) -> dict[str, Material]:
    with open(path, "rb") as fh:
        data = tomllib.load(fh)
    table = data.get("materials")
    if not isinstance(table, dict) or not table:
        raise ConfigError(f"{path}: materials", table, "a non-empty [materials.<name>] table")
    out: dict[str, Material] = {}
    for name, entry in table.items():
        for key in _REQUIRED:
            if key not in entry:
                raise ConfigError(f"materials.{name}.{key}", None, "required entry is missing")
        if not isinstance(entry["assumption"], bool):
            raise ConfigError(f"materials.{name}.assumption", entry["assumption"], "true or false")
        out[name] = Material(
            name=name,
            k_W_per_mK=entry["k_W_per_mK"],
            rho_kg_per_m3=entry["rho_kg_per_m3"],
            c_J_per_kgK=entry["c_J_per_kgK"],
            source=str(entry["source"]),
            assumption=entry["assumption"],
            description=str(entry.get("description", "")),
            note=str(entry.get("note", "")),
            aliases=tuple(str(a) for a in entry.get("aliases", ())),
        )
    return out


@lru_cache(maxsize=8)
def _load_cached(path: str) -> tuple[dict[str, Material], dict[str, str]]:
    materials = _parse(Path(path))
    lookup: dict[str, str] = {}
    for name, mat in materials.items():
        for alias in (name, *mat.aliases):
            key = alias.strip().lower()
            if key in lookup and lookup[key] != name:
                raise ConfigError(
                    "materials alias", alias, f"used by both {lookup[key]} and {name}"
                )
            lookup[key] = name
    return materials, lookup


@lru_cache(maxsize=1)
def _default_key() -> str:
    return str(Path(MATERIALS_FILE).resolve())


def _key(path: str | Path | None) -> str:
    """The cache key of a materials file: its resolved path (the shipped file's resolved
    once per process: resolving costs about 0.1 ms, and a model build looks up thousands of
    materials)."""
    return _default_key() if not path else str(Path(path).resolve())


def load_materials(path: str | Path | None = None) -> dict[str, Material]:
    """Read a materials TOML file (default: the shipped one) into ``{name: Material}``.

    Parameters
    ----------
    path : str or Path, optional
        TOML file with ``[materials.<name>]`` tables; default :data:`MATERIALS_FILE`

    Returns
    -------
    dict
        Materials by table key (a copy; the parsed file is cached).
    """
    materials, _ = _load_cached(_key(path))
    return dict(materials)


def list_materials(path: str | Path | None = None) -> tuple[str, ...]:
    """Names (table keys) of the known materials, sorted."""
    return tuple(sorted(load_materials(path)))


def get_material(name: str, path: str | Path | None = None) -> Material:
    """Material by table key or alias (case-insensitive), e.g. ``"steel_100Cr6"`` or ``"100Cr6"``.

    Parameters
    ----------
    name : str
        Table key or alias
    path : str or Path, optional
        Materials file; default the shipped :data:`MATERIALS_FILE`

    Returns
    -------
    Material

    Raises
    ------
    ConfigError
        ``material = '<name>': known: ...`` for an unknown name.
    """
    materials, lookup = _load_cached(_key(path))
    key = lookup.get(str(name).strip().lower()) if isinstance(name, str) else None
    if key is None:
        raise ConfigError("material", name, "known: " + ", ".join(sorted(materials)))
    return materials[key]
