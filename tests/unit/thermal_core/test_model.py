"""The built model: built once, shared by simulate, operating_state and ISO/TR 14179-2."""

from __future__ import annotations

import numpy as np
import pytest

from thermal_core.gearbox import load_gearbox
from thermal_core.load_case import StationaryLoad
from thermal_core.model import GearboxModel, as_model
from thermal_core.results import SimulationSummary
from thermal_core.simulation import simulate
from thermal_core.state import capacities, load_state, operating_state, single_step


@pytest.fixture(scope="module")
def id3():
    return GearboxModel(load_gearbox("vw_id3_contour"))


def test_model_holds_one_of_each(id3):
    assert id3.network.n == len(id3.network.nodes) == 91
    assert id3.loss_model.gearbox is id3.gearbox
    assert set(id3.static_immersion_m) == {g.name for g in id3.config.gears}
    assert as_model(id3) is id3
    assert "vw_id3_contour" in repr(id3)


def test_compiled_structure_lives_on_the_model(id3):
    res = simulate(id3, StationaryLoad(3000.0, 50.0, 30.0))
    assert len(id3._compiled) == 1
    first = next(iter(id3._compiled.values()))
    simulate(id3, StationaryLoad(2000.0, 80.0, 20.0))
    assert next(iter(id3._compiled.values())) is first  # same topology: reused
    assert id3.compiled(res.problem) is first
    other = GearboxModel(id3.gearbox)
    assert other.compiled(res.problem) is first    # another model of the topology shares it


def test_compiled_structure_is_built_once_per_topology(id3, monkeypatch):
    import thermal_core.model as model_mod

    monkeypatch.setattr(model_mod, "_SHARED", model_mod.OrderedDict())
    pb = simulate(id3, StationaryLoad(3000.0, 50.0, 30.0)).problem
    first = model_mod.shared_compiled(pb)
    # another design: other values on the same nodes and links -> the same structure
    pb2 = simulate(GearboxModel(id3.gearbox), StationaryLoad(1000.0, 20.0, 10.0)).problem
    assert model_mod.shared_compiled(pb2) is first and len(model_mod._SHARED) == 1
    bench = simulate(GearboxModel("vw_id3"), StationaryLoad(1000.0, 20.0, 10.0)).problem
    assert bench.topology_key() != pb.topology_key()
    assert model_mod.shared_compiled(bench) is not first and len(model_mod._SHARED) == 2
    monkeypatch.setattr(model_mod, "SHARED_TOPOLOGIES", 1)
    model_mod.shared_compiled(pb)  # used last: the bench's structure is dropped
    assert list(model_mod._SHARED.values()) == [first]


def test_summary_is_typed_and_dict_round_trips(id3):
    s = simulate(id3, StationaryLoad(3000.0, 50.0, 30.0)).summary
    assert isinstance(s, SimulationSummary)
    d = s.to_dict()
    assert d["hotspot_C"] == s.hotspot_C and d["final_C"] == s.final_C
    assert SimulationSummary(**d) == s
    with pytest.raises(TypeError):
        s["hotspot_C"]  # noqa: B018 - read by attribute, not by string


def test_operating_state_broadcasts_and_matches_per_step(id3):
    steps = single_step(4000.0, 150.0)
    one = operating_state(id3, steps, 60.0)
    n, m = id3.network.n, len(id3.network.links)
    assert one.conductance_W_per_K.shape == (1, m)
    assert one.power_W.shape == (1, n)
    # the node powers carry the whole component loss
    assert one.power_W.sum() == pytest.approx(one.losses.total_loss_W[0], rel=1e-12)
    # a LoadState and the LoadSteps it came from give the same state
    again = operating_state(id3, load_state(id3, steps), np.full(n, 60.0))
    np.testing.assert_array_equal(again.conductance_W_per_K, one.conductance_W_per_K)
    # hotter: the oil-side convection moves with the oil properties, solid conduction not
    from thermal_core.network.types import ConnectionType as CT

    hot = operating_state(id3, steps, 90.0)
    t = id3.network.links["type_id"].to_numpy()
    solid = np.isin(t, [CT.SHAFT_SHAFT, CT.HOUSING_HOUSING, CT.FLANK_TOOTH, CT.TOOTH_BODY])
    np.testing.assert_array_equal(hot.conductance_W_per_K[0, solid],
                                  one.conductance_W_per_K[0, solid])
    flank = t == CT.FLANK_OIL
    assert not np.allclose(hot.conductance_W_per_K[0, flank], one.conductance_W_per_K[0, flank])


def test_capacities_fill_oil_spaces(id3):
    ld = load_state(id3, single_step(0.0, 0.0))
    cap = capacities(id3, ld.oil.oil_volume_m3[0])
    net = id3.network
    assert (cap > 0).all()
    solid = np.ones(net.n, dtype=bool)
    solid[net.oil_nodes] = False
    np.testing.assert_array_equal(cap[solid], net.solid_capacity[solid])
    # all oil at rest: the oil-space capacities hold about V rho cp
    rho_cp = float(id3.config.lubricant.rho(313.15) * id3.config.lubricant.cp(313.15))
    assert cap[net.oil_nodes].sum() == pytest.approx(id3.config.oil_volume * rho_cp, rel=0.02)


def test_negative_speed_is_an_input_error():
    from thermal_core.errors import InputError

    with pytest.raises(InputError, match="speed_rpm"):
        single_step(-1.0, 10.0)


def test_hotspots_by_component_class(id3):
    res = simulate(id3, StationaryLoad(6000.0, 100.0, 600.0))
    h = res.summary.hotspots
    assert set(h) == {"gear", "bearing", "seal", "shaft", "oil", "housing"}
    T = res.temperatures
    for cls, v in h.items():
        assert T[v["node"]].max() == pytest.approx(v["C"], abs=1e-12), cls
        assert v["node"] in T.columns
    kinds = dict(zip(id3.network.nodes["name"], id3.network.nodes["kind"], strict=True))
    assert kinds[h["oil"]["node"]] == "oil_space" and kinds[h["housing"]["node"]] == \
        "housing_segment"
    # the overall hotspot is the hottest of the element classes
    elems = max(h[c]["C"] for c in ("gear", "bearing", "seal", "shaft"))
    assert res.summary.hotspot_C == pytest.approx(elems, abs=1e-12)
    assert res.summary.to_dict()["hotspots"] == h


def test_convection_at_band_ends(id3):
    """Every convective link at the band's end; conduction untouched; the envelope brackets
    nothing by construction but stays energy-balanced."""
    from thermal_core.correlations.table1 import table1_band
    from thermal_core.errors import InputError
    from thermal_core.network.types import ConnectionType as CT

    steps = single_step(4000.0, 150.0)
    base = operating_state(id3, steps, 60.0)
    low = operating_state(id3, steps, 60.0, convection="band_low")
    t = id3.network.links["type_id"].to_numpy()
    A = id3.network.link_table.area
    flank = t == CT.FLANK_OIL
    np.testing.assert_allclose(low.conductance_W_per_K[0, flank],
                               table1_band("gear_oil")[0] * A[flank], rtol=1e-15)
    cond = t == CT.SHAFT_SHAFT
    np.testing.assert_array_equal(low.conductance_W_per_K[0, cond],
                                  base.conductance_W_per_K[0, cond])
    with pytest.raises(InputError, match="convection"):
        operating_state(id3, steps, 60.0, convection="band_middle")
    res = simulate(id3, StationaryLoad(3000.0, 50.0, 60.0), convection="band_high")
    assert abs(res.summary.energy_residual_rel) < 1e-9
