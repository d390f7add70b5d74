"""Cutting many curve sets at once: each set as if alone, with exact closed forms."""

from __future__ import annotations

import math

import numpy as np
import pytest

from thermal_core.geometry.arrangement import pieces
from thermal_core.geometry.cutting import PIECE_KEYS, cut_pieces

CENTERS = np.array([[0.0, 0.0], [0.09, 0.0], [0.04, 0.08]])
ORIGIN = CENTERS.mean(axis=0)


def _sets():
    two = ({(0, 0.06), (1, 0.05), (0, 0.02)}, {(1.0, 0.0, 0.05)})
    box = ({(0, 0.06), (2, 0.03)}, {(1.0, 0.0, -0.06), (1.0, 0.0, 0.06), (0.0, 1.0, -0.1),
                                    (0.0, 1.0, 0.0)})
    lines_only = (set(), {(1.0, 0.0, 0.0), (0.0, 1.0, 0.0)})
    return [two, (set(), set()), box, ({(2, 0.04)}, set()), lines_only, two]


def test_each_set_is_cut_as_if_alone():
    sets = _sets()
    pc = cut_pieces(CENTERS, sets, ORIGIN)
    for k, (circ, lines) in enumerate(sets):
        alone = cut_pieces(CENTERS, [(circ, lines)], ORIGIN)
        mine = pc["set"] == k
        for key in PIECE_KEYS:
            assert np.array_equal(pc[key][mine], alone[key]), (k, key)
    assert np.all(np.diff(pc["set"]) >= 0)
    assert set(pieces(CENTERS, *sets[0], ORIGIN)) == set(PIECE_KEYS)


def test_arcs_close_the_circles_and_give_their_areas():
    circ = {(0, 0.06), (1, 0.05), (2, 0.03)}
    pc = cut_pieces(CENTERS, [(circ, {(1.0, 0.0, 0.05)})], ORIGIN)
    arcs = ~((pc["n"][:, 0] == 1.0) & (pc["n"][:, 1] == 0.0))  # the line's normal
    # every circle's arcs sum to its circumference; the Green integral to its area
    total = sum(2 * math.pi * r for _, r in circ)
    assert pc["L"][arcs].sum() == pytest.approx(total, rel=1e-12)
    assert 0.5 * pc["G0"][arcs].sum() == pytest.approx(sum(math.pi * r * r for _, r in circ),
                                                       rel=1e-12)
    # the line x = 0.05 is cut where it crosses both circles it meets
    seg = pc["mid"][~arcs]
    assert len(seg) >= 5 and np.allclose(seg[:, 0], 0.05)


def test_box_lines_reach_their_corners():
    circ, lines = _sets()[2]
    pc = cut_pieces(CENTERS, [(circ, lines)], ORIGIN)
    floor = (pc["n"][:, 1] == 1.0) & np.isclose(pc["mid"][:, 1], -0.1)
    assert pc["xmin"][floor].min() <= -0.06 and pc["xmax"][floor].max() >= 0.06
