"""Every component power loss of a configured gearbox, vectorised over the steps of a cycle.

The method paper's Eq. 1 splits the total loss into gear (G), bearing (B), seal (S) and other
(X) shares, with load-dependent (P) and load-independent (0) parts:

    P_L = P_L,G,P + P_L,G,0 + P_L,B,P + P_L,B,0 + P_L,S + P_L,X

:class:`LossModel` is built once per gearbox; it precomputes every geometric constant (the
Ohlendorf loss factor of each stage, the Schlenk pitch-point geometry, bearing load centres
along each shaft, gear force application points, pitch and tip radii, power-flow topology)
and :meth:`LossModel.evaluate` then evaluates all components for all steps at once:

- mesh (P_L,G,P), per stage: P = |P_A| mu_mz H_V (ISO/TR 14179-2; physics.md section 2),
  mu_mz after Schlenk at the pitch point with the oil viscosity, X_L by base oil
  (Fernandes et al. 2015), Ra the mean of the two gears;
- churning (P_L,G,0), per gear: Changenet et al. (2011) with the immersion depth; a gear that
  does not dip gets the ISO/TR 14179-1 windage term instead (physics.md 1.2, 3);
- bearing (P_L,B,P + P_L,B,0), per bearing: the model of ``config.models.bearing`` (SKF 2004
  or Palmgren, physics.md 4) with radial and axial loads from the helical mesh forces (hand,
  stage angle) and the statics of each shaft on its two bearings;
- seal (P_L,S), per seal: the model of ``config.models.seal`` (physics.md 5).

P_L,X (pumps, clutches) is zero: none are configured.

Power flow and torques. Pass 1 uses the lossless kinematics (every shaft carries the input
torque times its speed ratio). Each further pass (``load_passes``, default 3 as in the
routine ``Getrieberechnung_Einstufig.m``, physics.md 1.1) recomputes the load-dependent
losses with the mesh power corrected by the losses of the previous pass: in traction a mesh
transmits the input power minus the losses on its input side; in recuperation power flows
from the output, so a mesh carries the input power plus the losses on its input side plus its
own loss. Churning, windage and seal losses do not depend on the load and are evaluated once.

Notes
-----
- Immersion depths are inputs (per gear and step), measured from the lowest point of the tip
  circle. Assumption: this depth is used as Changenet's h (whose other quantities refer to
  the pitch radius); the difference, one addendum, is within the scatter of the correlation.
- With the SKF model the loss of a lightly lubricated tapered roller bearing can fall with
  speed over a band of speeds (mixed-film sliding friction mu_bl = 0.15 giving way to
  mu_EHL = 0.002); the total still rises with speed for the VW ID.3.
- Validity: the ranges of the single correlations (see their docstrings); oil temperatures
  within the lubricant model's range.

References
----------
ISO/TR 14179-1:2001 and ISO/TR 14179-2:2001, Gears - Thermal capacity, Parts 1 and 2.
Niemann, G., Winter, H., "Maschinenelemente Bd. II", Springer, 2nd ed. 1989.
Schlenk, L., Diss. TU Muenchen, 1994 (mean tooth friction coefficient).
Changenet, C., Leprince, G., Ville, F., Velex, P., J. Mech. Des. 133 (2011) 121009.
SKF Group, General Catalogue 6000 EN (2005), "The SKF model for calculating the frictional
moment"; Palmgren, A., "Ball and roller bearing engineering", 3rd ed., 1959.
Fernandes, Marques, Martins, Seabra, "Gearbox power loss", Parts I-III, Tribol. Int. 88
(2015) 298-326.

Modules
-------
The model's parts live beside it: :mod:`~thermal_core.losses.result` (Component,
LossResult), :mod:`~thermal_core.losses.inputs` (broadcasting of the per-step inputs),
:mod:`~thermal_core.losses.elements` (gear and bearing constants),
:mod:`~thermal_core.losses.stages` (power-flow topology, stage constants, mesh torques),
:mod:`~thermal_core.losses.shaft_statics` (bearing loads),
:mod:`~thermal_core.losses.evaluation` (per-step component powers) and
:mod:`~thermal_core.losses.batch` with :mod:`~thermal_core.losses.kernels` (the bearing
loads and SKF 2004 moments of the load passes, compiled, with what no pass changes computed
once per evaluation; the same numbers as the numpy functions). The names importers use
(Component, LossResult, COMPONENT_KINDS, TAPERED_ROLLER_Y_DEFAULT) are re-exported here.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np

from thermal_core.errors import ConfigError, InputError
from thermal_core.losses.batch import (
    BearingPasses,
    ShaftLoads,
    skf2004_group_constants,
    skf2004_pass_moments,
    skf2004_speed_terms,
)
from thermal_core.losses.bearings import BEARING_MODELS, bearing_torque_skf2004
from thermal_core.losses.churning import CHURNING_MODELS, WINDAGE_MODELS
from thermal_core.losses.elements import (
    TAPERED_ROLLER_Y_DEFAULT,
    bearing_groups,
    gear_data,
    shaft_oil_weights,
)
from thermal_core.losses.evaluation import (
    bearing_powers,
    gear_no_load_powers,
    mesh_pitch_states,
    mesh_powers,
)
from thermal_core.losses.inputs import common_steps, immersion_array, per_component, steps_array
from thermal_core.losses.lossless import LosslessPass
from thermal_core.losses.mesh import MESH_FRICTION_MODELS, lubricant_factor_fernandes
from thermal_core.losses.result import COMPONENT_KINDS, Component, LossResult
from thermal_core.losses.seals import SEAL_MODELS
from thermal_core.losses.shaft_statics import bearing_loads, build_shaft_statics
from thermal_core.losses.stages import build_stages, stage_torques

__all__ = [
    "COMPONENT_KINDS",
    "DEFAULT_LOAD_PASSES",
    "SEAL_MODEL_ALIASES",
    "TAPERED_ROLLER_Y_DEFAULT",
    "WINDAGE_DIP_FACTOR_OUT_OF_BATH",
    "Component",
    "LossModel",
    "LossResult",
]

#: Number of load passes: 3 as in ``Getrieberechnung_Einstufig.m`` (physics.md 1.1 [V:code]).
DEFAULT_LOAD_PASSES = 3

#: Configuration names of the seal model mapped onto SEAL_MODELS keys ("iso14179" is the
#: ModelsConfig default and means the ISO/TR 14179-2 formula).
SEAL_MODEL_ALIASES: dict[str, str] = {"iso14179": "iso14179_2", "iso14179-2": "iso14179_2"}

#: Assumption [GK] unverified: dip factor f_g of the ISO/TR 14179-1 windage term for a gear
#: that does not dip into the sump (it runs in oil mist). The TR's f_g is 0 for a gear out of
#: the oil and 1 fully submerged; 0.01 stands for the oil-mist share. With it the windage of a
#: VW ID.3 wheel at full speed stays below the churning of the same wheel dipping 1 mm.
WINDAGE_DIP_FACTOR_OUT_OF_BATH = 0.01


# ------------------------------------------------------------------------------- the model

class LossModel:
    """Component loss model of one gearbox; build once, evaluate for any batch of steps.

    Parameters
    ----------
    gearbox : thermal_core.gearbox.Gearbox
        The gearbox (configuration, stages, positions, kinematics).
    load_passes : int
        Number of load passes (>= 1): 1 uses the lossless torques; every further pass corrects
        the mesh powers and bearing loads by the losses of the previous pass. Default 3
        (physics.md 1.1).
    immersion_m : mapping
        Default immersion depth per gear [m] used when :meth:`evaluate` gets none; the
        geometry's immersion at rest
        (:attr:`thermal_core.model.GearboxModel.static_immersion_m`: the loss model of a
        built :class:`~thermal_core.model.GearboxModel` has it). The loss model computes no
        immersion of its own.
    sump_volume_m3 : float or None
        Oil volume V_0 of the Changenet correlation [m3]; None: the configured oil volume
        (Assumption: all gears dip into one sump holding the whole oil charge).
    windage_dip_factor : float
        ISO/TR 14179-1 dip factor f_g for a gear that does not dip
        (WINDAGE_DIP_FACTOR_OUT_OF_BATH, an Assumption).
    bearing_options : mapping or None
        Extra keyword arguments of the bearing model (e.g. ``V_M`` of the SKF drag term,
        ``lubrication`` of Palmgren). Assumption by default: SKF drag term off (V_M = 0,
        bearings not submerged); mu_EHL 0.04 for ball bearings with synthetic base oils.
    compiled : bool
        Evaluate the bearing loads and the SKF 2004 bearing moments of the load passes with
        the compiled kernels of :mod:`thermal_core.losses.kernels`, computing what does not
        change between the passes once (:mod:`thermal_core.losses.batch`; default); False:
        the numpy reference functions. The numbers are the same (see
        :mod:`thermal_core.losses.kernels`).

    Notes
    -----
    Bearing loads: helical mesh forces (``helical_mesh_forces``) at the working pitch radius,
    mid face width, on the line of centres; rigid shaft on two point supports at mid bearing
    width (``shaft_bearing_reactions``). The axial force goes to the bearing flagged
    ``locating``; with both or neither flagged it is cross-located. Gear weights, the
    induced axial forces of tapered roller bearings and preload are neglected. A shaft with
    one bearing puts every force on it; more than two bearings per shaft are not supported.
    Every bearing turns with its shaft against the housing.
    """

    def __init__(
        self,
        gearbox,
        *,
        load_passes: int = DEFAULT_LOAD_PASSES,
        immersion_m: Mapping[str, float],
        sump_volume_m3: float | None = None,
        windage_dip_factor: float = WINDAGE_DIP_FACTOR_OUT_OF_BATH,
        bearing_options: Mapping[str, Any] | None = None,
        compiled: bool = True,
    ):
        if int(load_passes) != load_passes or load_passes < 1:
            raise InputError(f"load_passes = {load_passes}: must be an integer >= 1")
        self.gearbox = gearbox
        cfg = gearbox.config
        self.config = cfg
        self.load_passes = int(load_passes)
        self.compiled = bool(compiled)
        self.lubricant = cfg.lubricant
        self.windage_dip_factor = float(windage_dip_factor)
        self.sump_volume_m3 = float(cfg.oil_volume if sump_volume_m3 is None else sump_volume_m3)
        self._select_models(cfg)
        self.gear_names = tuple(g.name for g in cfg.gears)
        self.bearing_names = tuple(b.name for b in cfg.bearings)
        self.seal_names = tuple(s.name for s in cfg.seals)
        self.shaft_names = tuple(s.name for s in cfg.shafts)
        self._build_components(cfg)
        self._build_gears(gearbox)
        self._build_bearings(cfg, bearing_options)
        self._build_seals(cfg)
        self._build_stages(gearbox)
        self._build_shaft_statics(gearbox)
        self._T_weights = {
            "bearing": self._shaft_oil_weights(cfg.bearings),
            "seal": self._shaft_oil_weights(cfg.seals),
        }
        if not isinstance(immersion_m, Mapping):
            raise InputError("immersion_m: a mapping gear name -> immersion depth [m] is "
                             "required (GearboxModel(gearbox).loss_model has the geometry's)")
        self._default_immersion = dict(immersion_m)

    # ------------------------------------------------------------------ construction
    def _select_models(self, cfg) -> None:
        m = cfg.models
        if m.bearing not in BEARING_MODELS:
            raise ConfigError("models.bearing", m.bearing, f"known: {', '.join(BEARING_MODELS)}")
        seal = SEAL_MODEL_ALIASES.get(m.seal, m.seal)
        if seal not in SEAL_MODELS:
            known = ", ".join([*SEAL_MODEL_ALIASES, *SEAL_MODELS])
            raise ConfigError("models.seal", m.seal, f"known: {known}")
        if m.churning not in CHURNING_MODELS:
            raise ConfigError("models.churning", m.churning, f"known: {', '.join(CHURNING_MODELS)}")
        if m.mesh_friction not in MESH_FRICTION_MODELS:
            raise ConfigError(
                "models.mesh_friction", m.mesh_friction, f"known: {', '.join(MESH_FRICTION_MODELS)}"
            )
        self.bearing_model_name = m.bearing
        self.seal_model_name = seal
        self._bearing_model = BEARING_MODELS[m.bearing]
        self._seal_model = SEAL_MODELS[seal]
        self._churning_model = CHURNING_MODELS[m.churning]
        self._windage_model = WINDAGE_MODELS["iso14179_1"]
        self._mu_model = MESH_FRICTION_MODELS[m.mesh_friction]
        self.X_L = lubricant_factor_fernandes(self.lubricant.base_oil)

    def _build_components(self, cfg) -> None:
        comps = [
            Component(f"{st.name}_mesh", "mesh", st.name, (st.pinion, st.wheel))
            for st in cfg.stages
        ]
        comps += [
            Component(f"{g.name}_churning", "churning", g.name, (g.name,), g.shaft)
            for g in cfg.gears
        ]
        comps += [
            Component(f"{b.name}_bearing", "bearing", b.name, (), b.shaft) for b in cfg.bearings
        ]
        comps += [Component(f"{s.name}_seal", "seal", s.name, (), s.shaft) for s in cfg.seals]
        self.components = tuple(comps)
        self.names = tuple(c.name for c in comps)
        kinds = np.array([c.kind for c in comps])
        self._cols = {k: np.flatnonzero(kinds == k) for k in COMPONENT_KINDS}

    def _build_gears(self, gearbox) -> None:
        self._gears = gear_data(gearbox)

    def _build_bearings(self, cfg, options) -> None:
        self._b_sf = np.array([self.gearbox.speed_factor(b.shaft) for b in cfg.bearings])
        self._bearing_groups = bearing_groups(
            cfg.bearings, self.bearing_model_name, self.lubricant.base_oil, options
        )
        self._skf_constants = (
            [skf2004_group_constants(g[0], *g[2:7], g[7]) for g in self._bearing_groups]
            if self.compiled and self._bearing_model is bearing_torque_skf2004 else None
        )

    def _shaft_oil_weights(self, elements) -> np.ndarray:
        """(n_gears, n_elements) weights: mean oil temperature of the gears on each element's
        shaft, or of all gears when its shaft carries none."""
        return shaft_oil_weights(self.config.gears, elements)

    def _build_seals(self, cfg) -> None:
        self._s_d = np.array([s.diameter for s in cfg.seals])
        self._s_sf = np.array([self.gearbox.speed_factor(s.shaft) for s in cfg.seals])
        self._nu40 = self.lubricant.nu40_mm2_s * 1e-6

    def _build_stages(self, gearbox) -> None:
        self._stages = build_stages(gearbox, self.components, self.gear_names)
        self.H_V = {s.name: s.H_V for s in self._stages}

    def _build_shaft_statics(self, gearbox) -> None:
        self._shafts, self._points = build_shaft_statics(gearbox, self._stages)
        self._shaft_loads = None
        if self.compiled:
            try:
                self._shaft_loads = ShaftLoads(self._shafts, self._points,
                                               len(self.bearing_names))
            except ConfigError:  # the reference raises it when evaluated
                pass

    # ------------------------------------------------------------------ inputs
    def immersion_array(self, immersion_m: Any, steps: int) -> np.ndarray:
        """Immersion depths as an array (steps, n_gears) [m].

        Parameters
        ----------
        immersion_m : mapping, array or None
            Gear name -> depth (scalar or (steps,)) [m]; or an array (n_gears,) /
            (steps, n_gears) in the order of ``gear_names``; None: the model default.
        steps : int
            Number of steps.
        """
        if immersion_m is None:
            immersion_m = self._default_immersion
        return immersion_array(immersion_m, self.gear_names, steps)

    # ------------------------------------------------------------------ evaluation
    def evaluate(
        self,
        input_speed_rad_s: Any,
        input_torque_Nm: Any,
        T_oil_K: Any,
        immersion_m: Any = None,
        T_bearing_K: Any = None,
        T_seal_K: Any = None,
        lossless: LosslessPass | None = None,
    ) -> LossResult:
        """All component losses for a batch of steps.

        Parameters
        ----------
        input_speed_rad_s : array_like, shape () or (steps,)
            Input shaft speed [rad/s] (signed).
        input_torque_Nm : array_like, shape () or (steps,)
            Input torque [N m]; T omega > 0 traction, < 0 recuperation.
        T_oil_K : array_like, shape (), (steps,) or (steps, n_gears)
            Oil temperature [K]; per gear (local oil-space temperature) when 2-D. The mesh of
            a stage uses the mean of its two gears' values.
        immersion_m : mapping, array or None
            Immersion depth of every gear [m], see :meth:`immersion_array`.
        T_bearing_K : array_like or None, shape (), (steps,) or (steps, n_bearings)
            Bearing temperature for the viscosity [K]; None: the oil temperature of the gears
            on the same shaft (mean), or the mean oil temperature.
        T_seal_K : array_like or None, shape (), (steps,) or (steps, n_seals)
            Seal temperature [K] (used by the Linke model); None: as for bearings.
        lossless : LosslessPass or None
            The first (lossless) load pass of these input speeds and torques when already
            evaluated (:meth:`lossless_pass`; the same numbers); None: evaluated here.

        Returns
        -------
        LossResult
        """
        steps, w_in, t_in = common_steps(input_speed_rad_s, input_torque_Nm, T_oil_K)
        if lossless is not None and lossless.steps != steps:
            raise InputError(f"lossless: {lossless.steps} steps, the inputs have {steps}")
        T_gear = per_component(T_oil_K, steps, len(self.gear_names), "T_oil_K")
        T_b = self._local_T(T_bearing_K, T_gear, steps, "bearing", "T_bearing_K")
        T_s = self._local_T(T_seal_K, T_gear, steps, "seal", "T_seal_K")
        h = self.immersion_array(immersion_m, steps)

        n_comp = len(self.components)
        loss = np.zeros((steps, n_comp))
        load = np.zeros((steps, n_comp))
        self._no_load_losses(loss, w_in, T_gear, T_s, h)
        self._load_dependent_losses(loss, load, w_in, t_in, T_gear, T_b, steps, lossless)

        return LossResult(
            components=self.components,
            loss_W=loss,
            load_dependent_W=load,
            input_speed_rad_s=w_in,
            input_torque_Nm=t_in,
            output_speed_rad_s=w_in * self.gearbox.speed_factor(self.config.output_shaft),
            T_oil_K=T_gear.copy() if np.ndim(T_oil_K) == 2 else T_gear[:, 0].copy(),
            immersion_m=h,
        )

    def _local_T(self, T_given, T_gear, steps, kind, name) -> np.ndarray:
        """Temperatures of bearings or seals (steps, n): given, else their shaft's gear oil."""
        W = self._T_weights[kind]
        if T_given is not None:
            return per_component(T_given, steps, W.shape[1], name)
        return T_gear @ W

    def _no_load_losses(self, loss, w_in, T_gear, T_s, h) -> None:
        """Fill the churning / windage and seal columns of ``loss`` [W] (evaluated once)."""
        loss[:, self._cols["churning"]] = gear_no_load_powers(
            self._gears, w_in, T_gear, h, self.lubricant, self.sump_volume_m3,
            self._churning_model, self._windage_model, self.windage_dip_factor,
        )  # fmt: skip
        if self.seal_names:
            w_s = w_in[:, None] * self._s_sf
            loss[:, self._cols["seal"]] = self._seal_model(self._s_d, w_s, T_s, self._nu40)

    def lossless_pass(self, input_speed_rad_s: Any, input_torque_Nm: Any) -> LosslessPass:
        """The first load pass of a batch of steps, which needs no temperature: the lossless
        mesh torques, the pitch-point states of the meshes, the bearing loads and the SKF
        2004 load moments of the compiled bearing groups (:mod:`thermal_core.losses.lossless`);
        :meth:`evaluate` takes it as ``lossless``."""
        steps, w_in, t_in = common_steps(input_speed_rad_s, input_torque_Nm, 0.0)
        T_near = stage_torques(self._stages, t_in * w_in, t_in, w_in, None)
        pitch = mesh_pitch_states(self._stages, T_near, w_in)
        Fr = Fa = moments = speed = None
        if self.bearing_names:
            Fr, Fa = self._bearing_loads(T_near, steps)
            if self.compiled:
                w_b = w_in[:, None] * self._b_sf
                moments = skf2004_pass_moments(self._bearing_groups, self._skf_constants, Fr,
                                               Fa, w_b)
                speed = skf2004_speed_terms(self._bearing_groups, self._skf_constants, w_b)
        return LosslessPass(steps, tuple(T_near), tuple(tuple(p) for p in pitch), Fr, Fa,
                            moments, speed)

    def _bearing_loads(self, T_near, steps) -> tuple[np.ndarray, np.ndarray]:
        """(Fr, Fa) [N] of the mesh torques ``T_near``, each (steps, n_bearings)."""
        if self._shaft_loads is not None:
            return self._shaft_loads(T_near, steps)
        return bearing_loads(self._shafts, self._points, T_near, steps, len(self.bearing_names))

    def _load_dependent_losses(self, loss, load, w_in, t_in, T_gear, T_b, steps,
                               lossless=None) -> None:
        """Fill the mesh and bearing columns of ``loss`` and ``load`` [W], pass by pass.

        Pass 1 uses the lossless torques (``lossless`` when given); each further pass the
        mesh torques corrected by the losses of the previous pass
        (:func:`~thermal_core.losses.stages.stage_torques`).
        """
        lub = self.lubricant
        eta_st = [lub.eta_Pa_s(T_gear[:, list(s.gear_cols)].mean(axis=1)) for s in self._stages]
        nu_b = lub.nu_m2_s(T_b)
        w_b = w_in[:, None] * self._b_sf
        P_in = t_in * w_in
        passes = None
        if self.compiled and self.bearing_names:  # what no pass changes, once
            passes = BearingPasses(self._bearing_groups, self._bearing_model,
                                   self._skf_constants, w_b, nu_b,
                                   None if lossless is None else lossless.speed)
        for k_pass in range(self.load_passes):
            given = k_pass == 0 and lossless is not None
            pitch = None
            if given:
                T_near, pitch, Fr, Fa = lossless.T_near, lossless.pitch, lossless.Fr, lossless.Fa
            else:
                prev = loss.copy() if k_pass else None  # pass 1: lossless torques
                T_near = stage_torques(self._stages, P_in, t_in, w_in, prev)
            P_mesh = mesh_powers(self._stages, T_near, w_in, eta_st, self._mu_model, self.X_L,
                                 pitch)
            for s, P in zip(self._stages, P_mesh, strict=True):
                loss[:, s.comp] = P
                load[:, s.comp] = P
            if self.bearing_names:
                if not given:
                    Fr, Fa = self._bearing_loads(T_near, steps)
                if passes is not None:
                    P_tot, P_load = passes.powers(Fr, Fa, lossless.moments if given else None)
                else:
                    P_tot, P_load = bearing_powers(
                        self._bearing_groups, self._bearing_model, Fr, Fa, w_b, nu_b
                    )
                loss[:, self._cols["bearing"]] = P_tot
                load[:, self._cols["bearing"]] = P_load

    # ------------------------------------------------------------------ output-side input
    def input_torque_for_output(
        self,
        output_speed_rad_s: Any,
        output_torque_Nm: Any,
        T_oil_K: Any,
        iterations: int = 8,
        **kwargs: Any,
    ) -> tuple[np.ndarray, np.ndarray]:
        """Input speed and torque that give a wanted output speed and torque.

        omega_in = omega_out / (speed factor of the output shaft); T_in from the fixed point
        T_in <- T_in + (T_out,wanted - T_out(T_in)) / i (i = total ratio), started from the
        lossless T_out / i.

        Parameters
        ----------
        output_speed_rad_s : array_like
            Output speed magnitude [rad/s]; the input then turns at +|omega_out| i.
        output_torque_Nm : array_like
            Output torque [N m] in the sign convention of LossResult.output_torque_Nm.
        T_oil_K : array_like
            Oil temperature [K] (as for evaluate).
        iterations : int
            Fixed-point iterations (the map contracts by about P_loss/P per step).
        **kwargs
            Further evaluate arguments (immersion_m, T_bearing_K, T_seal_K).

        Returns
        -------
        (input_speed_rad_s, input_torque_Nm) : tuple of ndarray
        """
        w_out = steps_array(output_speed_rad_s, "output_speed_rad_s")
        t_out = steps_array(output_torque_Nm, "output_torque_Nm")
        w_out, t_out = np.broadcast_arrays(w_out, t_out)
        i = self.gearbox.total_ratio
        w_in = np.abs(w_out) * i
        t_in = t_out / i
        for _ in range(int(iterations)):
            r = self.evaluate(w_in, t_in, T_oil_K, **kwargs)
            t_in = t_in + (t_out - r.output_torque_Nm) / i
        return w_in.astype(float), t_in
