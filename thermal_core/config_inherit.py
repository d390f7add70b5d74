"""Configuration variants: a gearbox TOML that starts from another one (``[inherit]``).

A variant names its parent and states only what differs::

    [inherit]
    config = "vw_id3"                       # a shipped name, or a path relative to this file
    drop = ["housing.sump", "boundaries"]   # tables of the parent to leave out (optional)

    [housing]
    wall_thickness_mm = 6.0                 # overrides the parent's value

The merged document is what the file would say written out in full: the parent's document
(itself resolved first, at most :data:`MAX_INHERIT_DEPTH` levels, no cycle), the dotted
tables of ``drop`` removed, then the variant's own keys on top: tables merge key by key,
every other value (numbers, strings, arrays, arrays of tables such as ``[[gears]]``)
replaces the parent's whole. The variant's ``name`` and ``description`` never come from
the parent (a variant is another gearbox): without its own ``name`` it takes its file name.
"""

from __future__ import annotations

import copy
from pathlib import Path

from thermal_core.config_files import read_document, resolve_config_path
from thermal_core.errors import ConfigError

__all__ = ["MAX_INHERIT_DEPTH", "resolve_inheritance", "merge_tables", "copy_tree"]

#: Most levels of ``[inherit]`` above a configuration (a variant of a variant of ...).
MAX_INHERIT_DEPTH = 8

_ALLOWED = {"config", "drop"}
#: Values a parsed document holds that a deep copy returns as they are (immutable).
_ATOMIC = frozenset({str, int, float, bool, type(None)})


def copy_tree(data):
    """A deep copy of a parsed document (nested dicts and lists), as ``copy.deepcopy`` makes it.

    Dicts and lists are copied level by level (keys and insertion order kept), the
    immutable leaves (str, int, float, bool, None) are shared as ``deepcopy`` shares them,
    anything else (a tuple, a date) goes to ``copy.deepcopy``. About six times faster
    than ``deepcopy`` on a gearbox document. Unlike ``deepcopy`` it does not keep two
    references to one list or dict as one in the copy (a parsed TOML document has none).

    >>> d = {"a": [1, {"b": 2.5}], "c": "x"}
    >>> e = copy_tree(d)
    >>> e == d and e["a"] is not d["a"] and e["a"][1] is not d["a"][1]
    True
    """
    t = type(data)
    if t is dict:
        out = data.copy()
        for k, v in data.items():
            if type(v) not in _ATOMIC:
                out[k] = copy_tree(v)
        return out
    if t is list:
        return [v if type(v) in _ATOMIC else copy_tree(v) for v in data]
    if t in _ATOMIC:
        return data
    return copy.deepcopy(data)


def merge_tables(base: dict, over: dict) -> dict:
    """``over`` on top of ``base``: tables merged key by key, other values replaced.

    >>> merge_tables({"a": {"x": 1, "y": 2}, "b": [1]}, {"a": {"y": 3}, "b": [2, 3]})
    {'a': {'x': 1, 'y': 3}, 'b': [2, 3]}
    """
    out = copy.deepcopy(base)
    for k, v in over.items():
        if isinstance(v, dict) and isinstance(out.get(k), dict):
            out[k] = merge_tables(out[k], v)
        else:
            out[k] = copy.deepcopy(v)
    return out


def _drop(data: dict, dotted: str, source: str) -> None:
    *parents, last = dotted.split(".")
    node = data
    for p in parents:
        node = node.get(p) if isinstance(node, dict) else None
    if not isinstance(node, dict) or last not in node:
        raise ConfigError(f"{source}: inherit.drop", dotted,
                          "must name a table or key of the parent configuration")
    del node[last]


def _inherit_table(data: dict, source: str) -> tuple[str, list[str]]:
    inh = data["inherit"]
    if not isinstance(inh, dict):
        raise ConfigError(f"{source}: inherit", str(inh)[:40],
                          'must be a table: [inherit] config = "NAME-OR-PATH"')
    unknown = sorted(set(inh) - _ALLOWED)
    if unknown:
        raise ConfigError(f"{source}: inherit.{unknown[0]}", str(inh[unknown[0]])[:40],
                          "unknown key (allowed: config, drop)")
    parent = inh.get("config")
    if not isinstance(parent, str) or not parent.strip():
        raise ConfigError(f"{source}: inherit.config", str(parent),
                          "must be a shipped configuration name or a TOML path")
    drop = inh.get("drop", [])
    if not isinstance(drop, list) or not all(isinstance(d, str) and d for d in drop):
        raise ConfigError(f"{source}: inherit.drop", str(drop)[:60],
                          'must be a list of dotted table names, e.g. ["housing.sump"]')
    return parent, drop


def resolve_inheritance(data: dict, path: Path, _chain: tuple[str, ...] = ()) -> dict:
    """The full document of a configuration that may start with ``[inherit]``.

    Parameters
    ----------
    data : dict
        The parsed TOML document of the file at ``path``.
    path : Path
        Its file (a relative parent path is taken relative to its folder).

    Raises
    ------
    ConfigError
        A malformed ``[inherit]`` table, a parent that does not exist, a cycle, more than
        :data:`MAX_INHERIT_DEPTH` levels, or a ``drop`` entry the parent does not have.
    """
    if "inherit" not in data:
        return data
    source = path.name
    key = str(path.resolve())
    if key in _chain:
        raise ConfigError(f"{source}: inherit.config", data["inherit"].get("config"),
                          "inherits from itself (a cycle of [inherit])")
    if len(_chain) >= MAX_INHERIT_DEPTH:
        raise ConfigError(f"{source}: inherit.config", data["inherit"].get("config"),
                          f"more than {MAX_INHERIT_DEPTH} levels of [inherit]")
    parent_name, drop = _inherit_table(data, source)
    rel = path.parent / parent_name
    parent_path = rel if parent_name.endswith(".toml") and rel.is_file() \
        else resolve_config_path(parent_name)
    parent = resolve_inheritance(read_document(parent_path), parent_path, (*_chain, key))
    for dotted in drop:
        _drop(parent, dotted, source)
    own = {k: v for k, v in data.items() if k != "inherit"}
    merged = merge_tables({k: v for k, v in parent.items()
                           if k not in ("name", "description")}, own)
    merged.setdefault("name", path.stem)
    return merged
