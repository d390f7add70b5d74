"""The ``gearheat optimize`` and ``gearheat report`` subcommands, registered from this side.

The ``gearheat`` console script (:mod:`thermal_core.cli`) knows nothing of the optimizer:
it finds these two commands through the entry-point group ``gearheat.commands`` of the
package metadata (``pyproject.toml``), each entry naming one of the :class:`Subcommand`
objects below, which follow the protocol of the core's command modules (``COMMAND``,
``HELP``, ``ORDER``, ``add_arguments(parser)``, ``run(args) -> int``).

The module imports nothing heavy at import time: the parser of every ``gearheat`` call is
built from it.
"""

from __future__ import annotations

import argparse
import os
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from thermal_core.errors import InputError

__all__ = ["Subcommand", "OPTIMIZE", "REPORT", "EXPORT_DESIGN", "REPAIR", "require_run_dir",
           "problem_options", "run_kwargs"]


@dataclass(frozen=True)
class Subcommand:
    """One ``gearheat`` subcommand in the protocol of :mod:`thermal_core.cli`."""

    COMMAND: str
    HELP: str
    ORDER: int
    add_arguments: Callable[[argparse.ArgumentParser], None]
    run: Callable[[argparse.Namespace], int]


# --------------------------------------------------------------------------- optimize
def _add_optimize_arguments(p: argparse.ArgumentParser) -> None:
    from optimizer.runner import PRESETS
    from thermal_core.inputs import flag_number

    p.add_argument("--base", default="vw_id3", help="base configuration (path or shipped name)")
    p.add_argument("--cycle", default="wltc3b", help="driving cycle name or CSV")
    p.add_argument("--preset", default="quick", choices=tuple(PRESETS))
    p.add_argument("--pop", type=flag_number(1, MAX_POP, integer=True), default=None,
                   help=f"population size, 1 .. {MAX_POP} (overrides preset)")
    p.add_argument("--gens", type=flag_number(1, MAX_GENS, integer=True), default=None,
                   help=f"generations, 1 .. {MAX_GENS} (overrides preset)")
    p.add_argument("--seed", type=flag_number(0, MAX_SEED, integer=True), default=None,
                   help=f"random seed, 0 .. {MAX_SEED} (default 1)")
    p.add_argument("--angle-steps", action="store_true",
                   help="stage angles in the 45 deg steps of the SPH table")
    p.add_argument("--hotspot-limit-C", type=flag_number(-273.15, 1000.0, lo_open=True),
                   default=150.0, help="hotspot limit [C], in (-273.15, 1000] (default 150)")
    par = p.add_mutually_exclusive_group()
    par.add_argument("--workers", type=flag_number(1, MAX_WORKERS, integer=True), default=1,
                     help=f"local worker processes, 1 .. {MAX_WORKERS} (with --dask: a local "
                          "Dask cluster)")
    par.add_argument("--scheduler", default=None, help="address of a Dask scheduler")
    p.add_argument("--dask", action="store_true", help="use a local Dask cluster for --workers")
    out = p.add_mutually_exclusive_group()
    out.add_argument("--out", type=Path, default=None, help="new run directory")
    out.add_argument("--resume", type=Path, default=None, help="run directory to continue")
    p.add_argument("--repair", action="store_true",
                   help="with --resume: first rebuild what is damaged (as gearheat repair)")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.add_argument("--formulation", default="screened",
                   help="screened (default: cheap checks before the simulation, screened "
                        "breeding) or legacy (the formulation before, for comparison)")
    p.add_argument("--hotspot-of", default="gear,oil",
                   help="component classes of the hotspot objective: comma list of gear, "
                        "bearing, seal, shaft, oil, housing, or all (default gear,oil);"
                        " every class with a material limit is a constraint")
    p.add_argument("--objectives", default="hotspot,loss",
                   help="comma list of hotspot, loss, mass, volume, strength "
                        "(default hotspot,loss)")
    p.add_argument("--extra-cycle", action="append", default=[], metavar="NAME[xK]",
                   help="a further cycle (K repeats), its hotspots count too; repeatable, "
                        "e.g. us06x3 or artemis_motorway130")
    p.add_argument("--study", type=Path, default=None,
                   help="study TOML: [limits] seal_C, bearing_C, oil_C, gear_C; [envelope] "
                        "box_mm = [x, y, z] or allowance_mm")


#: Largest seed of ``--seed`` (numpy's seed sequence takes 0 .. 2**32 - 1 here).
MAX_SEED = 2 ** 32 - 1
#: Largest ``--pop``, ``--gens`` and ``--workers``: past them a run asks for more memory or
#: processes than a machine has (a population of 10 000 designs is hours per generation).
MAX_POP, MAX_GENS, MAX_WORKERS = 10_000, 100_000, 1024

_OBJECTIVE_ALIASES = {"hotspot": "hotspot_C", "loss": "loss_energy_J", "mass": "mass_kg",
                      "volume": "package_volume_dm3", "strength": "neg_strength_margin"}


def _csv(text: str) -> tuple[str, ...]:
    return tuple(t.strip() for t in str(text).split(",") if t.strip())


def _objectives(text: str) -> tuple[str, ...]:
    names = _csv(text)
    bad = [n for n in names if n not in _OBJECTIVE_ALIASES]
    if not names or bad or len(set(names)) != len(names):
        raise InputError(f"--objectives = {text!r}: distinct names of "
                         f"{', '.join(_OBJECTIVE_ALIASES)}")
    return tuple(_OBJECTIVE_ALIASES[n] for n in names)


def _extra_cycle(text: str) -> tuple[str, int]:
    import re

    m = re.fullmatch(r"(.+?)(?:x(\d+))?", text.strip())
    k = int(m.group(2)) if m and m.group(2) else 1
    if not m or k < 1:
        raise InputError(f"--extra-cycle = {text!r}: NAME or NAMExK with K >= 1")
    return m.group(1), k


def problem_options(args: argparse.Namespace):
    """The :class:`~optimizer.gearbox.problem.GearboxProblemOptions` of ``optimize`` options.

    The evaluation curves go to ``<run dir>/curves`` (none without a run directory).
    """
    from optimizer.gearbox.limits import read_study
    from optimizer.gearbox.problem import GearboxProblemOptions

    out = args.resume or args.out
    curves = str(Path(out) / "curves") if out else None
    study = read_study(getattr(args, "study", None))
    return GearboxProblemOptions(
        base=args.base, cycle=args.cycle, hotspot_limit_C=args.hotspot_limit_C,
        angle_steps=args.angle_steps, curves_dir=curves,
        formulation=getattr(args, "formulation", "screened"),
        hotspot_of=_csv(getattr(args, "hotspot_of", "gear,oil")),
        objectives=_objectives(getattr(args, "objectives", "hotspot,loss")),
        extra_cycles=tuple(_extra_cycle(c) for c in getattr(args, "extra_cycle", [])),
        limits_C=tuple(sorted(study.limits_C.items())), envelope=study.envelope)


def run_kwargs(args: argparse.Namespace) -> dict:
    """Keyword arguments of :func:`optimizer.runner.run_optimization` of ``optimize`` options."""
    return {
        "preset": args.preset,
        "pop_size": args.pop,
        "n_gen": args.gens,
        "seed": args.seed,
        "workers": args.workers,
        "scheduler": args.scheduler,
        "out_dir": args.out,
        "resume": args.resume,
        "progress": not args.no_progress,
        "engine": "dask" if args.dask else "process",
    }


def _run_optimize(args: argparse.Namespace) -> int:
    from optimizer.backends import pool_started_early, require_dask
    from thermal_core.cli._args import out_dir
    from thermal_core.cycles import load_cycle

    if args.dask or args.scheduler:  # before any work
        require_dask()
    if args.repair:
        if args.resume is None:
            raise InputError("--repair: only with --resume RUN_DIR (or: gearheat repair RUN_DIR)")
        from optimizer.repair import repair_run

        print(repair_run(args.resume).line())
    if args.out is not None:  # before any work: a directory, or not there yet
        out_dir(args.out)
    load_cycle(args.cycle)  # an unknown cycle or a bad CSV fails here, not in every design
    kw = run_kwargs(args)
    # the pool's forkserver imports the simulation while the run imports and builds the rest
    with pool_started_early(kw["workers"], kw["engine"], kw["scheduler"]):
        from optimizer.gearbox.problem import gearbox_problem
        from optimizer.runner import run_optimization

        res = run_optimization(gearbox_problem(problem_options(args)), **kw)
    from optimizer.report import build_report

    report = build_report(res.run_dir)
    print(f"{res.n_evaluations} evaluations ({res.n_failed} failed), "
          f"{len(res.pareto)} Pareto designs")
    print(f"report: {report}")
    return 0


OPTIMIZE = Subcommand(
    "optimize",
    "GA over ratio, stage angle, module and oil volume; hotspot vs efficiency Pareto report",
    70, _add_optimize_arguments, _run_optimize,
)


# --------------------------------------------------------------------------- report
def require_run_dir(path: str | os.PathLike) -> Path:
    """``path`` as a Path if it is a run directory (``run.json`` or an archive), else raise.

    Raises
    ------
    InputError
        ``RUN_DIR = <path>: not a run directory (...)``.
    """
    from optimizer.archive import is_run_dir

    p = Path(path)
    if not p.is_dir():
        raise InputError(f"RUN_DIR = {p}: not a run directory (no such directory)")
    if not (is_run_dir(p) or (p / "run.json").is_file()):
        raise InputError(f"RUN_DIR = {p}: not a run directory (no run.json, no archive.sqlite)")
    return p


def _add_report_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("run_dir", metavar="RUN_DIR", help="directory of an optimisation run")
    parser.add_argument("--export", nargs="+", default=(), metavar="D<id>",
                        help="also write RUN_DIR/designs/D<id>.toml of these designs (the base "
                             "and the Pareto designs are always written)")


def _run_report(args: argparse.Namespace) -> int:
    from optimizer.report import build_report

    print(build_report(require_run_dir(args.run_dir), export=args.export))
    return 0


REPORT = Subcommand(
    "report", "build the HTML Pareto report of an optimisation run directory",
    80, _add_report_arguments, _run_report,
)


# --------------------------------------------------------------------------- export-design
def _add_export_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("run_dir", metavar="RUN_DIR", help="directory of an optimisation run")
    parser.add_argument("design", metavar="D<id>", help="the design, by its name in the report "
                        "(D<id>, id of evaluations.csv)")
    parser.add_argument("--out", required=True, type=Path, metavar="FILE.toml",
                        help="configuration file to write (an existing file is replaced)")


def _run_export(args: argparse.Namespace) -> int:
    from optimizer.report.designs import export_design
    from optimizer.report.run_data import load_run
    from thermal_core.cli.config_arg import DESIGN_NAME

    run_dir = require_run_dir(args.run_dir)
    if not DESIGN_NAME.fullmatch(args.design):
        raise InputError(f"DESIGN = {args.design!r}: a design name D<id> (the id of "
                         f"{run_dir / 'evaluations.csv'})")
    out = export_design(load_run(run_dir), args.design, args.out)
    print(f"{args.design} of {run_dir}: {out}")
    return 0


EXPORT_DESIGN = Subcommand(
    "export-design",
    "write one design of an optimisation run as a configuration file (validate, simulate, "
    "housing)",
    85, _add_export_arguments, _run_export,
)


# --------------------------------------------------------------------------- repair
def _add_repair_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("run_dir", metavar="RUN_DIR", help="directory of an optimisation run")


def _run_repair(args: argparse.Namespace) -> int:
    from optimizer.repair import repair_run

    print(repair_run(args.run_dir).line())
    return 0


REPAIR = Subcommand(
    "repair",
    "rebuild a damaged run directory (archive, evaluations.csv, states) from what survives",
    87, _add_repair_arguments, _run_repair,
)
