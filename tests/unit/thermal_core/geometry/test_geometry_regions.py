"""Slabs of a gearbox: snapping of radii and the oil-split weights per slab."""

from __future__ import annotations

import numpy as np
import pytest

from thermal_core.config_loader import shipped_configs
from thermal_core.gearbox import load_gearbox
from thermal_core.geometry.cells import oil_weights, oil_weights_at
from thermal_core.geometry.regions import _snap, _snapper
from thermal_core.geometry.tolerance import tol


def _snap_one(reps, r):
    """The rule for one radius: the nearest representative (the lower on a tie) if it is
    within tol.length, else the radius itself."""
    best = min(range(len(reps)), key=lambda c: (abs(reps[c] - r), c))
    return float(reps[best]) if abs(reps[best] - r) <= tol.length else float(r)


def test_snap_maps_radii_onto_their_representatives():
    values = [0.01, 0.01 + 0.5 * tol.length, 0.02, 0.03, 0.03 + 3 * tol.length, 0.05]
    reps = _snapper(values)
    assert reps.tolist() == [0.01, 0.02, 0.03, 0.03 + 3 * tol.length, 0.05]
    rng = np.random.default_rng(0)
    r = np.concatenate([reps + rng.uniform(-2, 2, len(reps)) * tol.length,
                        rng.uniform(0.0, 0.06, 50), [0.0, 0.06, 0.03 + 1.5 * tol.length]])
    got = _snap(reps, r)
    assert got.tolist() == [_snap_one(reps, x) for x in r]
    assert np.any(got != r) and np.any(got == r)


@pytest.mark.parametrize("name", shipped_configs())
def test_oil_weights_at_many_positions_equal_each_position(name):
    gb = load_gearbox(name)
    ys = np.linspace(min(s.y for s in gb.config.shafts) - 0.01,
                     max(s.y_end for s in gb.config.shafts) + 0.01, 40).tolist()
    many = oil_weights_at(gb, ys)
    for y, w in zip(ys, many, strict=True):
        assert np.array_equal(w, oil_weights(gb, y))
    many[0][:] = 1e9  # every position owns its array
    assert all(np.all(w < 1e9) for w in many[1:])


@pytest.mark.parametrize("name", shipped_configs())
def test_slab_zone_ids_are_those_of_pos_at(name):
    """The oil space and housing segment of every present group in a slab are those of the
    zone ``GroupZoning.pos_at`` gives for the slab's mid-plane; the element intervals are
    those whose axial range holds the mid-plane."""
    from thermal_core.geometry import GearboxGeometry

    geo = GearboxGeometry(load_gearbox(name))
    groups = [g.index for g in geo.gearbox.groups]
    parts = {i: p for i, p in geo.registry.parts.items() if p.region}
    for s in geo.slabs:
        ym = 0.5 * (s.y0 + s.y1)
        for k, gi in enumerate(groups):
            if s.present[k]:
                pos = geo.zonings[gi].pos_at(ym)
                assert s.oil_id[k] == geo.registry.oil[(gi, pos)]
                assert s.seg_id[k] == geo.registry.seg[(gi, pos)]
        want = [i for i, p in parts.items() if p.y0 < ym < p.y1]
        assert s.iv_id.tolist() == want
