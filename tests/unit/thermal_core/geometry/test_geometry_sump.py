"""Oil sump box, bearing bosses, flange and ribs (opt-in keys of ``[housing]``)."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from thermal_core.gearbox import load_gearbox
from thermal_core.geometry import GeometryError, build_geometry
from thermal_core.geometry.elements import _density


def _with_housing(tmp_path: Path, extra: str, name: str = "vw_id3_contour") -> Path:
    """A variant of the shipped ``name`` (default: the bare contour) with ``extra`` tables."""
    path = tmp_path / f"{name}_{abs(hash(extra))}.toml"
    path.write_text(f'[inherit]\nconfig = "{name}"\n\n{extra}\n')
    return path


@pytest.fixture(scope="module")
def base():
    return build_geometry(load_gearbox("vw_id3_contour"))


@pytest.fixture(scope="module")
def deep(tmp_path_factory):
    p = _with_housing(tmp_path_factory.mktemp("sump"), '[housing.sump]\ndepth_mm = 30.0')
    return build_geometry(load_gearbox(p))


@pytest.fixture(scope="module")
def shipped():
    return build_geometry(load_gearbox("vw_id3_sump"))


def test_without_keys_there_is_no_sump_and_no_feature(base):
    assert base.sump_box is None and base.features == {}
    assert all(s.feature_volume == 0.0 for s in base.segments)
    assert base.housing_record()["sump"] is None


def test_sump_box_adds_the_closed_form_cavity_volume(base, deep):
    b = deep.sump_box
    prof = deep.profiles[b.group]
    r, length = prof.r_max, b.y1 - b.y0
    assert b.group == 3 and b.wheel == "G4"
    assert b.x1 - b.x0 == pytest.approx(2 * r, rel=1e-12)
    assert b.z_floor == pytest.approx(prof.axis[1] - r - 0.030, rel=1e-12)
    added = b.plan_area * (b.z_top - b.z_floor) - 0.5 * math.pi * r * r * length
    assert deep.cavity.volume - base.cavity.volume == pytest.approx(added, rel=1e-9)
    # the box holds no element: the free volume grows by the same amount
    assert deep.cavity.free_volume - base.cavity.free_volume == pytest.approx(added, rel=1e-9)


def test_deeper_floor_adds_exact_prisms_of_cavity_and_wall(tmp_path, deep):
    d2 = build_geometry(load_gearbox(_with_housing(tmp_path, "[housing.sump]\ndepth_mm = 40.0")))
    b, t = deep.sump_box, deep.sump_box.wall
    w, length = b.x1 - b.x0, b.y1 - b.y0
    assert d2.cavity.volume - deep.cavity.volume == pytest.approx(w * length * 0.010, rel=1e-9)
    wall = ((w + 2 * t) * (length + 2 * t) - w * length) * 0.010
    assert d2.housing.volume - deep.housing.volume == pytest.approx(wall, rel=1e-9)


@pytest.mark.parametrize("which", ["deep", "shipped"])
def test_sump_invariants_segments_oil_spaces_and_meshes(which, request):
    geo = request.getfixturevalue(which)
    assert sum(s.volume for s in geo.segments) == pytest.approx(geo.housing.volume, rel=1e-12)
    assert sum(o.free_volume for o in geo.oil_spaces) == pytest.approx(geo.cavity.free_volume,
                                                                       rel=1e-12)
    assert sum(geo.oil_volumes(0.5e-3).values()) == pytest.approx(0.5e-3, rel=1e-9)
    mesh, cav = geo.housing.mesh, geo.cavity.mesh
    assert mesh.is_watertight and cav.is_watertight and mesh.body_count == 1
    assert mesh.volume == pytest.approx(geo.housing.volume, rel=5e-3)
    assert cav.volume == pytest.approx(geo.cavity.volume, rel=5e-3)
    seg = geo.segment("H3,4")
    assert seg.mesh().volume == pytest.approx(seg.volume, rel=5e-3)
    # the sump floor is the lowest point of the oil spaces below G4
    assert geo.oil_space("O3,4").z_min == pytest.approx(geo.sump_box.z_floor, abs=1e-12)
    assert geo.sump.z_bottom == pytest.approx(geo.sump_box.z_floor, abs=1e-12)


def test_same_network_nodes_and_link_types_with_a_sump(base, deep):
    def pairs(g):
        t = g.contacts
        return sorted(zip(t["node_a"], t["node_b"], strict=True))

    assert [o.name for o in deep.oil_spaces] == [o.name for o in base.oil_spaces]
    assert [s.name for s in deep.segments] == [s.name for s in base.segments]
    assert pairs(deep) == pairs(base)


def test_auto_sump_gives_the_target_dip_well_below_the_axis(base, shipped):
    b = shipped.sump_box
    g4 = shipped.elements["G4"]
    r_a, r_f = g4.info["r_a"], g4.info["r_f"]
    assert b.rule == "auto" and b.target_dip == pytest.approx(min(2 * (r_a - r_f), r_a / 6))
    dip = shipped.immersion_depth("G4", 0.5e-3)
    assert dip == pytest.approx(b.target_dip, abs=0.2e-3)
    assert dip < 0.15 * r_a                      # 11.7 mm of a 110 mm tip radius
    assert base.immersion_depth("G4", 0.5e-3) > r_a   # without a sump: above the axis


def test_features_add_the_masses_and_areas_of_their_rules(tmp_path, shipped):
    """Bosses, flange and ribs of vw_id3_sump against their closed forms."""
    cfg = shipped.gearbox.config
    rho, t = _density(cfg.housing.material), cfg.housing.wall_thickness
    rec = shipped.housing_record()
    boss = sum(math.pi * ((0.5 * b.D + 2 * t) ** 2 - (0.5 * b.D + t) ** 2) * b.B
               for b in cfg.bearings)
    assert rec["features"]["bosses"]["mass_kg"] == pytest.approx(boss * rho, rel=1e-12)
    boss_area = sum(2 * math.pi * (0.5 * b.D + 2 * t) * b.B for b in cfg.bearings)
    assert rec["features"]["bosses"]["outer_area_m2"] == pytest.approx(boss_area, rel=1e-12)
    bare = build_geometry(load_gearbox(_with_housing(
        tmp_path, '[housing.sump]\nrule = "auto"\ndip_tooth_depths = 2.0')))
    ribs = sum(0.5 * s.outer_area * 0.015 * 0.004 / 0.040 for s in bare.segments)
    assert rec["features"]["ribs"]["mass_kg"] == pytest.approx(ribs * rho, rel=1e-9)
    added_area = sum(f["outer_area_m2"] for f in rec["features"].values())
    added_mass = sum(f["mass_kg"] for f in rec["features"].values())
    assert rec["outer_area_m2"] == pytest.approx(
        sum(s.outer_area for s in shipped.segments), rel=1e-12)
    assert rec["mass_kg"] - rec["wall_mass_kg"] == pytest.approx(added_mass, rel=1e-12)
    assert rec["wall_mass_kg"] == pytest.approx(shipped.housing.volume * rho, rel=1e-12)
    assert bare.housing.volume == pytest.approx(shipped.housing.volume, rel=1e-12)
    assert shipped.housing.outer_area - bare.housing.outer_area == pytest.approx(added_area,
                                                                                 rel=1e-9)
    assert sum(s.mass for s in shipped.segments) - sum(s.mass for s in bare.segments) == \
        pytest.approx(added_mass, rel=1e-9)


def test_flange_rule_on_the_parting_plane(tmp_path, base):
    geo = build_geometry(load_gearbox(_with_housing(
        tmp_path, "[housing.flange]\nwidth_mm = 10.0\nthickness_mm = 8.0\ny_mm = 60.0")))
    lat = base.arrangement.lateral
    reg = base.registry
    cut = lat[(lat["y0"] <= 0.060) & (lat["y1"] > 0.060)]
    per = sum(area / (y1 - y0) for a, b, y0, y1, area in zip(
        cut["a"], cut["b"], cut["y0"], cut["y1"], cut["area_m2"], strict=True)
        if {reg[int(a)].kind, reg[int(b)].kind} == {"housing_segment", "ambient"})
    ring = per * 0.010 + math.pi * 0.010 ** 2
    rec = geo.housing_record()["features"]["flange"]
    rho = _density(base.gearbox.config.housing.material)
    assert rec["mass_kg"] == pytest.approx(ring * 0.008 * rho, rel=1e-9)
    assert rec["outer_area_m2"] == pytest.approx(2 * ring + 2 * math.pi * 0.010 * 0.008,
                                                 rel=1e-9)
    assert geo.housing.outer_area - base.housing.outer_area == pytest.approx(
        rec["outer_area_m2"], rel=1e-9)


def test_sump_wider_than_the_cavity_is_a_geometry_error(tmp_path):
    p = _with_housing(tmp_path, "[housing.sump]\ndepth_mm = 10.0\nwidth_mm = 400.0")
    with pytest.raises(GeometryError, match="housing.sump.width_mm"):
        build_geometry(load_gearbox(p))


def test_housing_json_is_written(tmp_path):
    import json

    from thermal_core.cli import main

    assert main(["housing", "vw_id3_sump", "--out", str(tmp_path)]) == 0
    doc = json.loads((tmp_path / "housing.json").read_text())
    for k in ("oil_level_z_mm", "immersion_mm", "mass_kg", "outer_area_m2",
              "cavity_volume_dm3", "free_volume_dm3", "sump", "features"):
        assert k in doc
    assert set(doc["immersion_mm"]) == {"G1", "G2", "G3", "G4"}
    assert 5.0 < doc["immersion_mm"]["G4"] < 20.0


def test_reboxed_slabs_equal_slabs_built_for_the_box(shipped):
    """The auto rule's slabs (floor at the cavity bottom) given the final box are the slabs
    that build_slabs makes for the final box."""
    from dataclasses import replace

    import numpy as np

    from thermal_core.geometry.regions import build_slabs
    from thermal_core.geometry.sump_box import rebox_slabs

    g = shipped
    box = g.sump_box
    assert box is not None and box.depth > 0.0
    zero = replace(box, z_floor=box.z_floor + box.depth, depth=0.0)  # another floor
    args = (g.gearbox, g.elements, g.profiles, g.zonings, g.registry)
    built, _ = build_slabs(*args, box)
    reboxed = rebox_slabs(build_slabs(*args, zero)[0], box)
    assert len(built) == len(reboxed)
    assert any(s.cbox is not None for s in built)
    for a, b in zip(built, reboxed, strict=True):
        assert (a.y0, a.y1, a.cbox, a.obox) == (b.y0, b.y1, b.cbox, b.obox)
        for f in ("present", "rc", "ro", "oil_id", "seg_id", "w_oil", "w_seg", "iv_group",
                  "iv_lo", "iv_hi", "iv_id"):
            assert np.array_equal(getattr(a, f), getattr(b, f)), f
