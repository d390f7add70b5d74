"""Subcommands of other packages come in by entry point; a broken one never breaks the core."""

from __future__ import annotations

import sys
import types
from importlib.metadata import EntryPoint

import pytest

import thermal_core.cli as cli

GROUP = "gearheat.commands"


def _fake_command(name: str, add_arguments=lambda p: None) -> types.SimpleNamespace:
    return types.SimpleNamespace(COMMAND=name, HELP=f"the {name} command", ORDER=90,
                                 add_arguments=add_arguments, run=lambda args: 7)


@pytest.fixture
def plugins(monkeypatch):
    """Replace the installed entry points by the given ``{name: object or error}``."""

    def install(objects: dict):
        eps = []
        for name, obj in objects.items():
            mod = types.ModuleType(f"gearheat_test_plugin_{name}")
            if obj is not None:
                mod.command = obj
            monkeypatch.setitem(sys.modules, mod.__name__, mod)
            eps.append(EntryPoint(name, f"{mod.__name__}:command", GROUP))
        monkeypatch.setattr(cli, "entry_points", lambda group: eps if group == GROUP else [])

    return install


def test_a_plugin_command_runs(plugins):
    plugins({"extra": _fake_command("extra")})
    assert cli.main(["extra"]) == 7


def _raises(parser):
    raise RuntimeError("cannot declare my options\nsecond line")


@pytest.mark.parametrize(
    ("obj", "reason"),
    [
        (None, "AttributeError"),  # the named object does not exist
        (types.SimpleNamespace(COMMAND="half"), "has no HELP, ORDER, add_arguments, run"),
        (_fake_command("validate"), "command 'validate' exists already"),
        (_fake_command("broken", _raises), "RuntimeError: cannot declare my options"),
    ],
)
def test_a_broken_plugin_is_one_warning_and_the_core_works(plugins, capsys, obj, reason):
    plugins({"bad": obj})
    sub = next(a for a in cli.build_parser()._actions if a.dest == "command")  # all commands
    assert "validate" in sub.choices and "bad" not in sub.choices
    err = capsys.readouterr().err.splitlines()
    assert len(err) == 1, err
    assert err[0].startswith("gearheat: warning: command plug-in 'bad'") and reason in err[0]
    assert cli.main(["validate", "vw_id3"]) == 0  # a core command loads alone: no plug-in
    assert capsys.readouterr().err == ""
    with pytest.raises(SystemExit) as exc:        # the broken one named: warned, then unknown
        cli.main(["bad"])
    assert exc.value.code == 2
    err = capsys.readouterr().err.splitlines()
    assert err[0].startswith("gearheat: warning: command plug-in 'bad'") and reason in err[0]
    assert "invalid choice: 'bad'" in err[-1]


def test_a_named_command_loads_alone(plugins, monkeypatch):
    loaded = []
    real = _fake_command("extra")

    class Recording(types.SimpleNamespace):
        def __getattribute__(self, item):
            if item == "COMMAND":
                loaded.append("extra")
            return object.__getattribute__(self, item)

    plugins({"extra": Recording(**vars(real))})
    assert cli.main(["validate", "vw_id3"]) == 0 and loaded == []   # the plug-in not loaded
    assert cli.main(["extra"]) == 7 and loaded
    sub = next(a for a in cli.build_parser(["extra"])._actions if a.dest == "command")
    assert set(sub.choices) == {"extra"}
    sub = next(a for a in cli.build_parser(["--help"])._actions if a.dest == "command")
    assert {"extra", "validate", "simulate"} <= set(sub.choices)


def test_every_core_command_is_named_after_its_module():
    """What loading a named command alone relies on (else it loads every command)."""
    import importlib
    import pkgutil

    commands = 0
    for info in pkgutil.iter_modules(cli.__path__):
        if info.name.startswith("_"):
            continue
        mod = importlib.import_module(f"thermal_core.cli.{info.name}")
        if hasattr(mod, "COMMAND"):
            assert mod.COMMAND == info.name.replace("_", "-")
            commands += 1
    assert commands >= 10


def test_gearheat_optimize_imports_no_core_command():
    import subprocess

    code = ("import sys; from thermal_core.cli import build_parser; build_parser(['optimize']);"
            "print(sorted(m for m in sys.modules if m.startswith('thermal_core.cli.')"
            " and not m.split('.')[-1].startswith('_')))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True).stdout
    assert out.strip() == "[]"
