"""A geometry is freed once nothing holds it (a study builds one per design)."""

from __future__ import annotations

import gc
import weakref

from thermal_core.gearbox import load_gearbox
from thermal_core.geometry import GearboxGeometry
from thermal_core.model import GearboxModel


def test_a_dropped_geometry_and_model_are_freed():
    gb = load_gearbox("vw_id3")
    geo = GearboxGeometry(gb)
    geo.segments[0].mesh()  # the segment solids still work
    model = GearboxModel(gb)
    refs = [weakref.ref(geo), weakref.ref(model), weakref.ref(model.geometry)]
    del geo, model
    gc.collect()
    assert all(r() is None for r in refs)  # no cycle through the object-array grids
