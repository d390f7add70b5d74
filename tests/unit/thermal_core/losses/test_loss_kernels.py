"""The compiled load passes of the loss model against the numpy reference.

:mod:`thermal_core.losses.kernels` and :mod:`thermal_core.losses.batch` restate the SKF 2004
bearing moments and the bearing loads of :mod:`thermal_core.losses.bearings.skf2004` and
:mod:`thermal_core.losses.shaft_statics` with the same operations in the same order; with
numpy's float64 ``pow``, ``exp``, ``sin`` calling the C library (x86-64 without AVX-512, as
numba does) the numbers are the same bit for bit. The comparisons allow a relative 1e-13
(SIMD builds of numpy can differ in the last bit) and report exact equality where it holds.
"""

from __future__ import annotations

import dataclasses
from functools import cache

import numpy as np
import pytest

from thermal_core.config import ModelsConfig
from thermal_core.errors import InputError
from thermal_core.gearbox import build_gearbox, load_gearbox
from thermal_core.load_case import LoadSteps
from thermal_core.losses.batch import (
    BearingPasses,
    ShaftLoads,
    skf2004_group_constants,
    skf2004_pass_moments,
    skf2004_speed_terms,
)
from thermal_core.losses.bearings import BEARING_TYPES, bearing_torque_skf2004
from thermal_core.losses.bearings import skf2004 as skf
from thermal_core.losses.churning import (
    _churning_coefficient_numpy,
    churning_moment_coefficient_changenet_2011,
)
from thermal_core.losses.elements import bearing_groups
from thermal_core.losses.evaluation import bearing_powers
from thermal_core.losses.gearbox_losses import LossModel
from thermal_core.losses.kernels import (
    bearing_loads_kernel,
    churning_coefficient_kernel,
    skf2004_group_moments,
    skf2004_group_powers,
    skf2004_speed_factors,
    warm_loss_kernels,
)
from thermal_core.losses.shaft_statics import bearing_loads
from thermal_core.model import GearboxModel
from thermal_core.state import load_state, node_powers, node_powers_stacked

RTOL = 1e-13
IMMERSION_M = {"G1": 0.0, "G2": 0.0, "G3": 0.0, "G4": 0.0038999418464991664}


def assert_same(fast, ref):
    """Within RTOL (see the module docstring); zeros exactly."""
    np.testing.assert_allclose(fast, ref, rtol=RTOL, atol=0.0)


@dataclasses.dataclass
class _Bearing:
    name: str
    type: str
    d: float
    D: float
    B: float
    series: str
    C0: float


def _bearings(rng, btype, k):
    out = []
    for j in range(k):
        d = rng.uniform(0.02, 0.08)
        out.append(_Bearing(f"{btype}{j}", btype, d, d * rng.uniform(1.6, 2.4),
                            rng.uniform(0.012, 0.03), rng.choice(["62", "63", "60", "160"]),
                            rng.uniform(8e3, 4e4)))
    return out


def _loads(rng, steps, n):
    """Radial and axial loads with both signs, exact zeros and axial loads below the
    deep-groove F_a = 0 threshold."""
    Fr = rng.normal(0.0, 3e3, (steps, n))
    Fa = rng.normal(0.0, 1.5e3, (steps, n))
    Fr[::7] = 0.0
    Fa[::5] = 0.0
    Fa[1::9] = 5e-4
    return Fr, Fa


@pytest.mark.parametrize("btype", BEARING_TYPES)
@pytest.mark.parametrize(
    "options",
    [{}, {"V_M": 1.2e-3, "K_rs": 6e-8, "mu_bl": 0.12, "n_rows": 2},
     {"mu_EHL": 0.04, "V_M": 1.49e-4}],
)
def test_skf2004_passes_match_reference(btype, options):
    rng = np.random.default_rng(10 * BEARING_TYPES.index(btype) + len(options))
    steps, k = 300, 3
    bs = _bearings(rng, btype, k)
    kw = dict(options)
    if btype == "tapered_roller":
        kw["Y"] = rng.uniform(1.2, 2.0, k)
    elif btype != "deep_groove_ball" or options:
        kw.setdefault("d_seal", np.array([b.d * 1.2 for b in bs]))
    groups = bearing_groups(bs, "skf2004", "mineral", kw)
    consts = [skf2004_group_constants(g[0], *g[2:7], g[7]) for g in groups]
    assert all(c is not None for c in consts)
    w = rng.normal(0.0, 800.0, (steps, k))
    w[::4] = 0.0  # standstill
    nu = rng.uniform(3e-6, 2e-4, (steps, k))
    passes = BearingPasses(groups, bearing_torque_skf2004, consts, w, nu)
    for _ in range(3):  # several load passes with the same speed factors
        Fr, Fa = _loads(rng, steps, k)
        fast = passes.powers(Fr, Fa)
        ref = bearing_powers(groups, bearing_torque_skf2004, Fr, Fa, w, nu)
        for f, r in zip(fast, ref, strict=True):
            assert_same(f, r)
        # the load moments evaluated beforehand (the lossless pass) give the same powers,
        # and so do the speed terms evaluated beforehand
        moments = skf2004_pass_moments(groups, consts, Fr, Fa, w)
        for f, g in zip(fast, passes.powers(Fr, Fa, moments), strict=True):
            np.testing.assert_array_equal(g, f)
        given = BearingPasses(groups, bearing_torque_skf2004, consts, w, nu,
                              skf2004_speed_terms(groups, consts, w))
        for f, g in zip(fast, given.powers(Fr, Fa), strict=True):
            np.testing.assert_array_equal(g, f)
    # the factors of the kernel and of the numpy reference
    (c,) = consts
    n = np.abs(w) * (60.0 / (2.0 * np.pi))  # rad/s to 1/min, as the reference
    ref = skf._speed_factors_skf(c["type"], c["d_mm"], c["D_mm"], c["d_m"], n, 1e6 * nu,
                                 c["opts"]["K_rs"], c["opts"]["mu_bl"], c["opts"]["mu_EHL"])
    fast = passes._fast[0][5:8]
    for f, r in zip(fast, ref, strict=True):
        assert_same(f, np.broadcast_to(r, f.shape))


def test_skf2004_group_constants_refers_unsupported_options_to_the_reference():
    rng = np.random.default_rng(3)
    bs = _bearings(rng, "cylindrical_roller", 2)
    (g,) = bearing_groups(bs, "skf2004", "mineral", {"V_M": np.zeros((5, 2))})
    assert skf2004_group_constants(g[0], *g[2:7], g[7]) is None  # V_M per step
    (g,) = bearing_groups(bs, "skf2004", "mineral", {"unknown": 1.0})
    assert skf2004_group_constants(g[0], *g[2:7], g[7]) is None
    w, nu = np.full((4, 2), 100.0), np.full((4, 2), 1e-5)
    passes = BearingPasses([g], bearing_torque_skf2004, [None], w, nu)
    with pytest.raises(TypeError):  # the reference's own error
        passes.powers(np.ones((4, 2)), np.ones((4, 2)))


def _shaft(bearings, rule, y, points, start):
    """A shaft of the statics of build_shaft_statics with force points (stage, y, r, phi,
    hand) starting at column ``start``."""
    return dict(bearings=bearings, y=y, rule=rule,
                stage=np.array([p[0] for p in points]), role=["pinion"] * len(points),
                yF=np.array([p[1] for p in points]), rF=np.array([p[2] for p in points]),
                phiF=np.array([p[3] for p in points]), hand=np.array([p[4] for p in points]),
                cols=slice(start, start + len(points)))


def _statics(rng):
    """Shafts with one, two and three force points under every axial rule."""
    def pts(n):
        return [(int(rng.integers(0, 3)), rng.uniform(-0.05, 0.15), rng.uniform(0.02, 0.12),
                 rng.uniform(-np.pi, np.pi), float(rng.choice([-1.0, 1.0]))) for _ in range(n)]
    layout = [([0, 1], "A", [0.0, 0.12], 1), ([2, 3], "B", [0.01, 0.2], 1),
              ([4, 5], "cross_located", [0.15, -0.02], 1), ([6], "single", [0.05], 1),
              ([7, 8], "A", [0.0, 0.1], 2), ([9, 10], "cross_located", [-0.03, 0.14], 2),
              ([11, 12], "B", [0.18, 0.02], 3), ([13], "single", [0.04], 2),
              ([14, 15], "cross_located", [0.2, 0.01], 3)]
    shafts, start = [], 0
    for b, rule, y, n in layout:
        shafts.append(_shaft(b, rule, y, pts(n), start))
        start += n
    cat = {k: np.concatenate([sh[k] for sh in shafts])
           for k in ("stage", "yF", "rF", "phiF", "hand")}
    cat["alpha"] = rng.uniform(0.3, 0.45, start)
    cat["beta_w"] = rng.uniform(0.0, 0.5, start)
    cat["factor"] = rng.uniform(0.3, 3.0, start)
    return shafts, cat, 16


@pytest.mark.parametrize("steps", [1, 2, 7, 40, 301])
def test_shaft_loads_match_reference(steps):
    rng = np.random.default_rng(steps)
    shafts, points, n_b = _statics(rng)
    sl = ShaftLoads(shafts, points, n_b)
    T_near = [rng.normal(0.0, 300.0, steps) for _ in range(3)]  # traction and recuperation
    T_near[1][::3] = 0.0
    fast = sl(T_near, steps)
    ref = bearing_loads(shafts, points, T_near, steps, n_b)
    for f, r in zip(fast, ref, strict=True):
        assert_same(f, r)


@cache
def _id3(bearing=None):
    gb = load_gearbox("vw_id3")
    if bearing:
        m = gb.config.models
        gb = build_gearbox(dataclasses.replace(gb.config, models=ModelsConfig(
            bearing=bearing, seal=m.seal, churning=m.churning, mesh_friction=m.mesh_friction)))
    return gb


def _inputs(rng, steps, n_gears=4):
    w = rng.uniform(0.0, 1600.0, steps)
    t = rng.normal(0.0, 150.0, steps)  # traction and recuperation
    w[::6] = 0.0  # standstill
    t[2::7] = 0.0  # coasting at zero torque
    T = rng.uniform(290.0, 400.0, (steps, n_gears))
    return w, t, T


@pytest.mark.parametrize(("bearing", "options"),
                         [(None, None), (None, {"V_M": 1.2e-3}), ("palmgren", None)])
def test_loss_model_compiled_matches_numpy(bearing, options):
    gb = _id3(bearing)
    fast = LossModel(gb, immersion_m=IMMERSION_M, bearing_options=options)
    ref = LossModel(gb, immersion_m=IMMERSION_M, bearing_options=options, compiled=False)
    rng = np.random.default_rng(11)
    for steps in (1, 20, 333):
        w, t, T = _inputs(rng, steps)
        T_b = rng.uniform(290.0, 400.0, (steps, len(fast.bearing_names)))
        a = fast.evaluate(w, t, T, T_bearing_K=T_b)
        b = ref.evaluate(w, t, T, T_bearing_K=T_b)
        assert_same(a.loss_W, b.loss_W)
        assert_same(a.load_dependent_W, b.load_dependent_W)


@cache
def _model():
    return GearboxModel(load_gearbox("vw_id3"))


@pytest.mark.parametrize("steps", [1, 3, 20, 300])
def test_node_powers_stacked_equals_one_by_one(steps):
    m = _model()
    rng = np.random.default_rng(steps)
    w, t, _ = _inputs(rng, steps)
    ld = load_state(m, LoadSteps("x", np.arange(steps + 1.0), w, t))
    T = rng.uniform(20.0, 120.0, (steps, m.network.n))
    stacked = node_powers_stacked(m, ld, [T, T + 1.0])
    for (res, P), T_i in zip(stacked, (T, T + 1.0), strict=True):
        res_1, P_1 = node_powers(m, ld, T_i)
        np.testing.assert_array_equal(P, P_1)
        np.testing.assert_array_equal(res.loss_W, res_1.loss_W)
        np.testing.assert_array_equal(res.load_dependent_W, res_1.load_dependent_W)
        np.testing.assert_array_equal(res.T_oil_K, res_1.T_oil_K)


def test_warm_loss_kernels_cover_the_evaluation():
    kernels = warm_loss_kernels()
    assert kernels == (skf2004_group_powers, bearing_loads_kernel, churning_coefficient_kernel,
                       skf2004_group_moments, skf2004_speed_factors)
    before = [len(k.signatures) for k in kernels]
    lm = _model().loss_model
    rng = np.random.default_rng(5)
    for steps in (1, 2, 40):
        w, t, T = _inputs(rng, steps)
        lm.evaluate(w, t, T)
    assert [len(k.signatures) for k in kernels] == before  # nothing compiled in the passes


def test_step_terms_raise_as_the_evaluations_one_by_one():
    from thermal_core.coupling import step_terms
    from thermal_core.errors import InputError
    from thermal_core.state import operating_state

    m = _model()
    rng = np.random.default_rng(2)
    w, t, _ = _inputs(rng, 4)
    ld = load_state(m, LoadSteps("x", np.arange(5.0), w, t))
    T = np.full((4, m.network.n), 430.0)  # 703.15 K: above the lubricant model's range
    with pytest.raises(InputError) as one_by_one:
        operating_state(m, ld, T, ambient_C=24.0)
    with pytest.raises(InputError) as stacked:
        step_terms(m, ld, T, 24.0)
    assert str(stacked.value) == str(one_by_one.value)
    assert "703.15" in str(stacked.value)


def _churning_inputs(rng, steps, n_gears=4):
    """Speeds over standstill and every regime, depths below 0 to above 2 R_p, viscosities
    across the laminar and turbulent rows."""
    w = rng.choice([-1.0, 1.0], (steps, n_gears)) * 10 ** rng.uniform(-7, 3.5, (steps, n_gears))
    w[rng.random((steps, n_gears)) < 0.05] = 0.0
    R_p = rng.uniform(0.02, 0.15, n_gears)
    h = rng.uniform(-0.01, 0.35, (steps, n_gears))
    nu = 10 ** rng.uniform(-6, -3.5, (steps, n_gears))
    return (w, R_p, rng.uniform(0.01, 0.05, n_gears), rng.uniform(1e-3, 3e-3, n_gears), h,
            rng.uniform(5e-4, 3e-3), nu)


@pytest.mark.parametrize("steps", [1, 3, 400])
def test_churning_coefficient_compiled_matches_numpy(steps):
    rng = np.random.default_rng(steps)
    for _ in range(20):
        args = _churning_inputs(rng, steps)
        fast = churning_moment_coefficient_changenet_2011(*args)
        ref = _churning_coefficient_numpy(*args, 9.80665)
        assert_same(fast, ref)
        assert np.count_nonzero(fast != ref) <= fast.size // 100  # bitwise on libm
        assert np.count_nonzero(ref == 0.0) == np.count_nonzero(fast == 0.0)


def test_churning_coefficient_other_shapes_take_numpy():
    rng = np.random.default_rng(3)
    w, R_p, b, m, h, V0, nu = _churning_inputs(rng, 5, 1)
    for shaped in ((w[:, 0], R_p[0], b[0], m[0], h[:, 0], V0, nu[:, 0]),  # 1-D, scalars
                   (w, R_p, b, m, h, V0, float(nu[0, 0])),  # scalar viscosity
                   (w[0, 0], R_p[0], b[0], m[0], h[0, 0], V0, nu[0, 0])):  # scalars
        fast = churning_moment_coefficient_changenet_2011(*shaped)
        np.testing.assert_array_equal(fast, _churning_coefficient_numpy(*shaped, 9.80665))


@pytest.mark.parametrize(("bearing", "options", "compiled"),
                         [(None, None, True), (None, {"V_M": 1.2e-3}, True),
                          ("palmgren", None, True), (None, None, False)])
def test_lossless_pass_gives_the_same_losses(bearing, options, compiled):
    lm = LossModel(_id3(bearing), immersion_m=IMMERSION_M, bearing_options=options,
                   compiled=compiled)
    rng = np.random.default_rng(21)
    for steps in (1, 2, 20, 333):
        w, t, T = _inputs(rng, steps)
        lp = lm.lossless_pass(w, t)
        assert lp.steps == steps
        ref = lm.evaluate(w, t, T)
        for res in (lm.evaluate(w, t, T, lossless=lp),
                    lm.evaluate(np.tile(w, 2), np.tile(t, 2), np.vstack([T, T + 1.0]),
                                lossless=lp.tile(2)).take_rows(slice(0, steps))):
            np.testing.assert_array_equal(res.loss_W, ref.loss_W)
            np.testing.assert_array_equal(res.load_dependent_W, ref.load_dependent_W)
    with pytest.raises(InputError, match="lossless: 2 steps, the inputs have 3"):
        lm.evaluate(np.ones(3), np.ones(3), 330.0, lossless=lm.lossless_pass([1.0, 2.0], 1.0))


def test_load_windows_cut_the_lossless_pass():
    from thermal_core.coupling import slice_load

    m = _model()
    rng = np.random.default_rng(8)
    steps = 60
    w, t, _ = _inputs(rng, steps)
    ld = load_state(m, LoadSteps("x", np.arange(steps + 1.0), w, t))
    assert ld.lossless is not None and ld.lossless.steps == steps
    T = rng.uniform(20.0, 120.0, (steps, m.network.n))
    for a, b in ((0, 20), (20, 59), (59, 60), (7, 8)):
        win = slice_load(ld, a, b)
        if b - a == 1:
            assert win.lossless is None  # one row: evaluated by the loss model
        else:
            lp = win.lossless
            assert lp.steps == b - a
            np.testing.assert_array_equal(lp.Fr, ld.lossless.Fr[a:b])
            for x, y in zip(lp.T_near, ld.lossless.T_near, strict=True):
                np.testing.assert_array_equal(x, y[a:b])
            for x, y in zip(lp.moments, ld.lossless.moments, strict=True):
                np.testing.assert_array_equal(x[1], y[1][a:b])
        bare = dataclasses.replace(win, lossless=None)
        for (r1, P1), (r2, P2) in zip(node_powers_stacked(m, win, [T[a:b], T[a:b] + 1.0]),
                                      node_powers_stacked(m, bare, [T[a:b], T[a:b] + 1.0]),
                                      strict=True):
            np.testing.assert_array_equal(P1, P2)
            np.testing.assert_array_equal(r1.loss_W, r2.loss_W)
