"""``gearheat simulate CONFIG``: a gearbox over a driving cycle or a stationary load point."""

from __future__ import annotations

import math
import sys
from pathlib import Path

from thermal_core.cli._args import out_dir
from thermal_core.cli.config_arg import config_source
from thermal_core.errors import InputError
from thermal_core.gearbox import load_gearbox
from thermal_core.load_case import CycleLoad, StationaryLoad
from thermal_core.validity import dumps

__all__ = ["COMMAND", "HELP", "ORDER", "add_arguments", "run", "load_case_from_args",
           "write_result"]

COMMAND = "simulate"
HELP = "simulate a gearbox over a driving cycle or a stationary load point"
ORDER = 50


def add_arguments(p):
    p.add_argument("config", metavar="CONFIG",
                   help="TOML file, shipped name (e.g. vw_id3) or a design of an "
                        "optimisation run (RUN_DIR/D17)")
    src = p.add_mutually_exclusive_group()
    src.add_argument("--cycle", default=None,
                     help="shipped cycle name (wltc3b default, wltc3a, nedc, ftp75, us06, "
                          "artemis_*) or a CSV file time_s,speed_kmh")
    src.add_argument("--speed-rpm", type=float, default=None,
                     help="stationary input speed, 0..30000")
    p.add_argument("--torque-Nm", type=float, default=None,
                   help="stationary input torque, -5000..5000")
    p.add_argument("--duration-s", type=float, default=None,
                   help=f"stationary duration (default {STATIONARY_DURATION_S:g} s)")
    p.add_argument("--repeat", type=int, default=1, help="repeat the cycle K times, 1..10000")
    p.add_argument("--dt-s", type=float, default=1.0, help="time step [s], (0, 3600]")
    p.add_argument("--method", default="trbdf2", help="trbdf2 (default), euler or paper")
    p.add_argument("--coupling", default="step",
                   help="step (default: one pass, every step corrected once) or picard "
                        "(whole-cycle passes, the reference)")
    p.add_argument("--start-temp-C", type=float, default=None,
                   help="start temperature, -60..300")
    p.add_argument("--ambient-C", type=float, default=None, help="ambient temperature, -60..150")
    p.add_argument("--out", required=True, type=Path, help="output directory")


#: Duration of a stationary load point without ``--duration-s`` [s].
STATIONARY_DURATION_S = 3600.0

_FLAG_RANGES = {"dt_s": (0.0, 3600.0), "repeat": (1, 10000), "start_temp_C": (-60.0, 300.0),
                "ambient_C": (-60.0, 150.0)}


def _check_flags(args) -> None:
    """Every numeric flag finite and in its range (speed and torque: the load case)."""
    for key, (lo, hi) in _FLAG_RANGES.items():
        v = getattr(args, key)
        if v is not None and not (math.isfinite(v) and lo <= v <= hi and (key != "dt_s" or v > 0)):
            flag = "--" + key.replace("_", "-")
            raise InputError(f"{flag} = {v:g}: must lie in "
                             f"{'(' if key == 'dt_s' else '['}{lo:g}, {hi:g}]")


def _check_load_flags(args) -> None:
    """No flag of the other kind of load: a stationary point takes no ``--repeat``, a cycle
    no ``--torque-Nm`` or ``--duration-s`` (its duration is its own)."""
    if args.speed_rpm is not None:
        if args.torque_Nm is None:
            raise InputError("--torque-Nm = <missing>: a stationary load needs --speed-rpm and "
                             "--torque-Nm")
        if args.repeat != 1:
            raise InputError(f"--repeat = {args.repeat}: repeats a cycle; a stationary load "
                             "(--speed-rpm) sets its length with --duration-s")
        return
    for flag, v in (("--torque-Nm", args.torque_Nm), ("--duration-s", args.duration_s)):
        if v is not None:
            raise InputError(f"{flag} = {v:g}: applies to a stationary load (with --speed-rpm);"
                             " a cycle has its own speeds and duration (--repeat repeats it)")


def load_case_from_args(args):
    _check_flags(args)
    _check_load_flags(args)
    if args.speed_rpm is not None:
        duration = STATIONARY_DURATION_S if args.duration_s is None else args.duration_s
        return StationaryLoad(args.speed_rpm, args.torque_Nm, duration, args.dt_s)
    return CycleLoad(args.cycle or "wltc3b", repeat=args.repeat, dt_s=args.dt_s)


def write_result(res, out: Path, provenance: dict | None = None) -> None:
    """The output files of a simulation; ``provenance`` goes into summary.json."""
    from thermal_core.plots import plot_temperatures

    out.mkdir(parents=True, exist_ok=True)
    res.temperatures.to_csv(out / "temperatures.csv", index=False)
    res.losses.to_csv(out / "losses.csv", index=False)
    res.components.to_csv(out / "component_losses.csv", index=False)
    res.operating_points.to_csv(out / "operating_points.csv", index=False)
    doc = res.summary.to_dict() | {"timings_s": res.timings_s}
    if provenance is not None:
        doc["provenance"] = provenance
    (out / "summary.json").write_text(dumps(doc, indent=2))
    plot_temperatures(res, out / "temperatures.png")


def _provenance(args, gb, load, res) -> dict:
    from thermal_core.cli._provenance import config_record, load_record, provenance

    amb = (gb.config.ambient.temperature_K - 273.15 if args.ambient_C is None
           else float(args.ambient_C))
    return provenance("simulate", res.method, config=config_record(args.config, gb),
                      load=load_record(load, res.load_name), ambient_C=amb,
                      start_temp_C=amb if args.start_temp_C is None else float(args.start_temp_C))


def _print_drive_unit(s) -> None:
    """With the motor template: the hottest node of motor, inverter and coolant and the heat
    across the couplings."""
    parts = [f"{k} {v['C']:.1f} C at {v['node']}" for k, v in s.subsystem_hotspots.items()
             if k != "gearbox"]
    if parts:
        heat = ", ".join(f"{k.removesuffix('_J')} {v / 3.6e3:.1f} Wh"
                         for k, v in s.coupling_energy_J.items())
        print("drive unit: " + "; ".join(parts) + (f"; heat {heat}" if heat else ""))


def run(args) -> int:
    from thermal_core.model import GearboxModel
    from thermal_core.simulation import simulate

    out_dir(args.out)
    load = load_case_from_args(args)
    gb = load_gearbox(config_source(args.config))
    res = simulate(GearboxModel(gb), load, method=args.method, coupling=args.coupling,
                   start_temp_C=args.start_temp_C, ambient_C=args.ambient_C, progress=True)
    write_result(res, args.out, _provenance(args, gb, load, res))
    s = res.summary
    if s.motor_limited_steps:
        print(f"gearheat: warning: the motor envelope clipped the torque demand in "
              f"{s.motor_limited_steps} of {s.steps} steps ({100 * s.motor_limited_share:.1f} %;"
              f" the vehicle does not follow the cycle there)", file=sys.stderr)
    for note in s.range_notes:
        print(f"gearheat: note: {note}", file=sys.stderr)
    eta = "undefined" if s.cycle_efficiency_note else f"{s.cycle_efficiency:.4f}"
    print(f"{gb.name} / {res.load_name}: hotspot {s.hotspot_C:.1f} C at {s.hotspot_node} "
          f"(t = {s.hotspot_time_s:.0f} s); loss energy {s.loss_energy_J / 3.6e3:.1f} Wh"
          + (f" (gearbox {s.component_loss_energy_J / 3.6e3:.1f} Wh)" if s.coupling_energy_J
             else "") + "; "
          f"cycle efficiency {eta}; energy residual {s.energy_residual_rel:.1e}")
    _print_drive_unit(s)
    print(f"results in {args.out}")
    return 0
