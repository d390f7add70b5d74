"""``[inherit]``: configuration variants that state only what differs from a parent."""

from __future__ import annotations

import tomllib

import pytest

from thermal_core.cli import main
from thermal_core.config_loader import load_config, resolve_config_path
from thermal_core.errors import ConfigError


def _write(path, text):
    path.write_text(text)
    return path


def test_shipped_variants_are_their_parent_minus_the_dropped_tables():
    full = tomllib.loads(resolve_config_path("vw_id3").read_text())
    bare = load_config("vw_id3_contour").raw
    assert "sump" in full["housing"] and "boundaries" in full
    assert "sump" not in bare["housing"] and "boundaries" not in bare
    for k in ("gears", "bearings", "shafts", "stages", "lubricant", "oil_volume_dm3"):
        assert bare[k] == full[k]
    assert bare["name"] == "vw_id3_contour"
    assert load_config("vw_id3_sump").boundaries.input_shaft.kind == "none"
    assert load_config("vw_id3_bench").housing.sump is None


def test_tables_merge_key_by_key_arrays_replace(tmp_path):
    p = _write(tmp_path / "thin.toml", '[inherit]\nconfig = "vw_id3"\n\n'
               '[housing]\nwall_thickness_mm = 4.0\n\n[housing.sump]\ndip_tooth_depths = 1.5\n')
    cfg = load_config(p)
    parent = load_config("vw_id3")
    assert cfg.name == "thin"                                   # the file's own name
    assert cfg.housing.wall_thickness == pytest.approx(4e-3)
    assert cfg.housing.sump.dip_tooth_depths == 1.5
    assert cfg.housing.material == parent.housing.material       # kept from the parent
    assert cfg.housing.flange == parent.housing.flange
    assert cfg.gears == parent.gears


def test_relative_parent_path_and_two_levels(tmp_path):
    _write(tmp_path / "a.toml", '[inherit]\nconfig = "vw_id3"\n\n[housing]\nemissivity = 0.5\n')
    p = _write(tmp_path / "b.toml", '[inherit]\nconfig = "a.toml"\n\n'
               '[housing]\nwall_thickness_mm = 7.0\n')
    cfg = load_config(p)
    assert cfg.housing.emissivity == 0.5 and cfg.housing.wall_thickness == pytest.approx(7e-3)


@pytest.mark.parametrize("text, match", [
    ('[inherit]\nconfig = "nope"\n', "not a file and not a shipped name"),
    ('[inherit]\nconfig = "vw_id3"\ndrop = ["housing.moat"]\n', "inherit.drop"),
    ('[inherit]\nconfig = "vw_id3"\ndrop = "housing"\n', "list of dotted table names"),
    ('[inherit]\nconfig = "vw_id3"\nfrom = "x"\n', "unknown key"),
    ('[inherit]\nconfig = 3\n', "shipped configuration name"),
    ('inherit = "vw_id3"\n', "must be a table"),
])
def test_malformed_inherit_is_one_config_error(tmp_path, text, match):
    with pytest.raises(ConfigError, match=match):
        load_config(_write(tmp_path / "v.toml", text))


def test_a_cycle_and_too_deep_a_chain_are_rejected(tmp_path):
    _write(tmp_path / "x.toml", '[inherit]\nconfig = "y.toml"\n')
    _write(tmp_path / "y.toml", '[inherit]\nconfig = "x.toml"\n')
    with pytest.raises(ConfigError, match="cycle"):
        load_config(tmp_path / "x.toml")
    _write(tmp_path / "c0.toml", '[inherit]\nconfig = "vw_id3"\n')
    for i in range(1, 10):
        _write(tmp_path / f"c{i}.toml", f'[inherit]\nconfig = "c{i - 1}.toml"\n')
    assert load_config(tmp_path / "c7.toml").gears == load_config("vw_id3").gears
    with pytest.raises(ConfigError, match="levels"):
        load_config(tmp_path / "c9.toml")


def test_cli_exit_2_with_one_line(tmp_path, capsys):
    p = _write(tmp_path / "v.toml", '[inherit]\nconfig = "vw_id3"\ndrop = ["gearbox"]\n')
    assert main(["show", str(p)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "inherit.drop" in err[0] and "gearbox" in err[0]


def _containers(tree):
    """Every dict and list of a tree, depth first."""
    out = [tree] if isinstance(tree, (dict, list)) else []
    for v in tree.values() if isinstance(tree, dict) else tree if isinstance(tree, list) else ():
        out += _containers(v)
    return out


@pytest.mark.parametrize("name", ["vw_id3", "vw_id3_drive_unit", "vw_id3_contour"])
def test_copy_tree_equals_deepcopy_and_shares_nothing_mutable(name):
    import copy
    import datetime

    from thermal_core.config_inherit import copy_tree

    raw = load_config(name).raw
    raw = {**raw, "extra": [(1, [2]), datetime.date(2024, 1, 2), None, -0.0, {"z": []}]}
    deep, fast = copy.deepcopy(raw), copy_tree(raw)
    assert fast == deep == raw
    assert repr(fast) == repr(deep)  # same key order, same -0.0
    mine = {id(c) for c in _containers(fast)}
    assert mine.isdisjoint(id(c) for c in _containers(raw))
    assert len(mine) == len(_containers(fast))
    assert fast["extra"][0] is not raw["extra"][0] and fast["extra"][0][1] is not raw["extra"][0][1]
    fast["gears"][0]["teeth"] = -1
    fast["extra"][4]["z"].append(1)
    assert raw == deep
