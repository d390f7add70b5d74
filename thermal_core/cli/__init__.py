"""The ``gearheat`` command line.

Every core subcommand lives in its own module of this package and exposes
``COMMAND`` (its name: the module's name with ``-`` for ``_``), ``HELP`` (one line),
``ORDER`` (position in the help), ``add_arguments(parser)`` and ``run(args) -> int``.
Modules are discovered automatically, so adding a subcommand never touches this file.

A command line that names a command loads that command alone (its module, or its entry
point); the list of all commands (``gearheat --help``, no command, an unknown one) loads
every one. The core modules import the simulation's libraries (scipy, numba) on import:
``gearheat optimize`` would spend 1.4 s on them before its first line of work, the time
in which its worker pool's server starts (:func:`optimizer.backends.pool_started_early`).

Other packages add subcommands through the entry-point group ``gearheat.commands``
(:data:`ENTRY_POINT_GROUP`): each entry point names a module or an object with the same
five attributes (the optimizer registers ``optimize`` and ``report`` this way, so this
package never imports it). A plug-in that fails to load, lacks an attribute, takes a
core command's name or whose ``add_arguments`` raises is left out with a one-line
warning on stderr; the core commands keep working.

Expected errors (:class:`thermal_core.errors.GearheatError`) are printed as one
line on stderr and end the process with exit code 2, never with a traceback.
"""

from __future__ import annotations

import argparse
import importlib
import pkgutil
import sys
from importlib.metadata import entry_points

from thermal_core.errors import GearheatError

__all__ = ["main", "build_parser", "ENTRY_POINT_GROUP"]

#: Entry-point group of subcommands registered by other packages.
ENTRY_POINT_GROUP = "gearheat.commands"

_PROTOCOL = ("COMMAND", "HELP", "ORDER", "add_arguments", "run")


class _Parser(argparse.ArgumentParser):
    def error(self, message: str):  # argparse exits 2 already; keep it to one line
        self.exit(2, f"gearheat: error: {message}\n")


def _command_modules(name: str | None = None):
    """The command modules (and plug-in objects) in help order; with ``name``, only the
    command of that name when it is found without loading the others (:func:`_one_command`)."""
    one = _one_command(name) if name is not None else None
    if one is not None:
        return [one]
    mods = [mod for mod in map(_core_module, _core_modules().values())
            if hasattr(mod, "COMMAND")]
    mods += _plugin_commands({m.COMMAND for m in mods})
    return sorted(mods, key=lambda m: (getattr(m, "ORDER", 100), m.COMMAND))


def _core_modules() -> dict[str, str]:
    """The modules of this package that may hold a command, by the command name they would
    hold (the module name with ``-`` for ``_``), in discovery order; not imported."""
    return {info.name.replace("_", "-"): info.name for info in pkgutil.iter_modules(__path__)
            if not info.name.startswith("_")}


def _core_module(module: str):
    return importlib.import_module(f"{__name__}.{module}")


def _one_command(name: str):
    """The command ``name`` alone, or None (then every command is loaded): the core module
    of that name, else the one entry point of that name if it loads and checks out (a
    broken one is left out with its warning, as among all commands)."""
    core = _core_modules()
    if name in core:
        mod = _core_module(core[name])
        return mod if getattr(mod, "COMMAND", None) == name else None
    eps = [ep for ep in entry_points(group=ENTRY_POINT_GROUP) if ep.name == name]
    if len(eps) != 1:
        return None
    found = _plugin_commands(set(core), eps)
    return found[0] if found and found[0].COMMAND == name else None


def _named_command(argv) -> str | None:
    """The command a command line names (its first word, when it is not an option)."""
    return argv[0] if argv and not str(argv[0]).startswith("-") else None


def _warn(message: str) -> None:
    print(f"gearheat: warning: {message}", file=sys.stderr)


def _plugin_commands(taken: set[str], eps=None) -> list:
    """Subcommands of the ``gearheat.commands`` entry points (or of ``eps``) that load and
    check out."""
    found = []
    eps = entry_points(group=ENTRY_POINT_GROUP) if eps is None else eps
    for ep in sorted(eps, key=lambda e: e.name):
        where = f"command plug-in {ep.name!r} ({ep.value})"
        try:
            cmd = ep.load()
            missing = [a for a in _PROTOCOL if not hasattr(cmd, a)]
            if missing:
                raise AttributeError(f"has no {', '.join(missing)}")
            if cmd.COMMAND in taken:
                raise ValueError(f"command {cmd.COMMAND!r} exists already")
            cmd.add_arguments(_Parser(prog=f"gearheat {cmd.COMMAND}"))  # fails here, not later
        except Exception as exc:  # a broken plug-in never breaks the core commands
            text = str(exc).strip().splitlines()
            _warn(f"{where} left out: {type(exc).__name__}: {text[0] if text else ''}".rstrip(": "))
            continue
        taken.add(cmd.COMMAND)
        found.append(cmd)
    return found


def build_parser(argv: list[str] | None = None) -> argparse.ArgumentParser:
    """The ``gearheat`` parser: every command, or with ``argv`` only the command it names
    (every command when it names none or an unknown one)."""
    from thermal_core import __version__

    parser = _Parser(prog="gearheat", description="Thermal networks of automotive gearboxes.")
    parser.add_argument("--version", action="version", version=f"gearheat {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    for mod in _command_modules(_named_command(argv)):
        p = sub.add_parser(mod.COMMAND, help=mod.HELP, description=mod.HELP)
        mod.add_arguments(p)
        p.set_defaults(_run=mod.run)
    return parser


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else list(argv)
    parser = build_parser(argv)
    args = parser.parse_args(argv)
    if not getattr(args, "_run", None):
        parser.print_help()
        return 2
    try:
        return int(args._run(args) or 0)
    except GearheatError as exc:  # one line, also when a quoted library message had several
        text = " ".join(part.strip() for part in str(exc).splitlines())
        print(f"gearheat: error: {text}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("gearheat: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:  # the reader went away (``gearheat show ... | head``)
        _silence_stdout()
        return 141


def _silence_stdout() -> None:
    """Point stdout at /dev/null so the interpreter's final flush finds no broken pipe."""
    import os

    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
    except (OSError, ValueError):  # no real file descriptor (a captured stream)
        pass


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
