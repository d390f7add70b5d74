"""Report of an optimisation run, built only from the files of its run directory.

Reads ``run.json``, ``evaluations.csv``, ``pareto.csv``, ``generations.csv`` and, when
present, ``curves/<design_hash>.csv`` (column ``time_s`` plus temperature columns
[°C]); a run that stopped before writing the CSV files has them written from its
``archive.sqlite`` first (:mod:`optimizer.report.run_data`).

Writes into the run directory ``report.html`` (one file that works offline: the verdict,
the base and Pareto designs against the base, interactive plotly figures, why designs
were infeasible, the run's metadata), the PNGs ``pareto.png``, ``parallel.png``,
``convergence.png`` and ``curves.png`` (with curve files), and for gearbox runs
``designs/D<id>.toml`` of the base and the Pareto designs
(:mod:`optimizer.report.designs`), which ``gearheat simulate RUN_DIR/D<id>`` and
``gearheat housing RUN_DIR/D<id>`` read.

Designs are named ``D<id>`` after their row ``id`` in ``evaluations.csv``.
"""

from __future__ import annotations

import html
import multiprocessing
import os
import sys
import threading
from pathlib import Path

import pandas as pd

from optimizer.report.analysis import design_table, detail_table, hypervolume_history
from optimizer.report.designs import DesignFiles, export_designs
from optimizer.report.infeasibility import constraint_table, message_table, reason_table
from optimizer.report.page import figure_div, image, page, section, table
from optimizer.report.run_data import REQUIRED_FILES, Run, load_run
from optimizer.report.verdict import verdict_html

__all__ = ["REQUIRED_FILES", "build_report", "load_run"]


def _meta_rows(run: Run, hv) -> list[tuple[str, object]]:
    info = run.info
    wall = info.get("wall_time_s")
    rows = [(f"problem: {k}", v) for k, v in run.metadata.items()]
    rows += [
        ("algorithm", f"{info.get('algorithm')} ({info.get('survival')})"),
        ("seed", info.get("seed")), ("preset", info.get("preset")),
        ("population", info.get("pop_size")),
        ("generations", f"{info.get('n_generations')} of {info.get('n_gen')}"),
        ("evaluations", info.get("n_evaluations")),
        ("failed evaluations", info.get("n_failed")),
        ("feasible evaluations", info.get("n_feasible")),
        ("Pareto designs", info.get("n_pareto")),
        ("hypervolume reference", f"{hv.source}: {hv.reference_text}"),
        ("wall time [s]", None if wall is None else f"{wall:.1f}"),
        ("evaluations per second", info.get("evaluations_per_second")),
        ("workers / engine", f"{info.get('workers')} / {info.get('engine')}"),
        ("resumed", info.get("n_resumes")),
        ("started", info.get("start_time")), ("finished", info.get("end_time")),
    ]
    rows += [(f"version {k}", v) for k, v in (info.get("versions") or {}).items()]
    return rows


def _static_figures(run: Run, hv, picks) -> list[tuple[Path, str]]:
    from optimizer.report import static_figures as sf

    out = run.run_dir
    figs = [
        (sf.plot_pareto(run, out / "pareto.png"),
         "Objectives of the simulated designs (grey: infeasible), Pareto front, knee, base"),
        (sf.plot_parallel(run, out / "parallel.png"),
         "Design variables of the Pareto designs and the base, normalised to their bounds"),
        (sf.plot_convergence(hv, out / "convergence.png"),
         f"Hypervolume per generation against {hv.source}"),
    ]
    if picks:
        figs.append((sf.plot_curves(run, picks, out / "curves.png"),
                     "Temperatures of the base, knee and extreme designs"))
    return figs


def _static_figures_started(run: Run, hv, picks):
    """Start :func:`_static_figures`; returns a function that waits for its list.

    The PNGs are drawn in a forked child process while this one builds the interactive
    figures and tables (about 1.5 s of the report's 3.5 s on 2 cores), where forking is
    safe: on Linux, from a process without other threads. Elsewhere they are drawn here and
    then. An error of the child is raised here.
    """
    ctx = None
    if sys.platform == "linux" and threading.active_count() == 1:
        ctx = multiprocessing.get_context("fork")
    if ctx is None:
        figs = _static_figures(run, hv, picks)
        return lambda: figs
    recv, send = ctx.Pipe(duplex=False)
    child = ctx.Process(target=_draw_static_figures, args=(send, run, hv, picks), daemon=True)
    child.start()
    send.close()

    def join() -> list[tuple[Path, str]]:
        try:
            got = recv.recv()
        except EOFError:
            got = None
        child.join()
        if isinstance(got, BaseException):
            raise got
        if got is None:
            raise RuntimeError(f"report: the process drawing the PNGs ended with exit code "
                               f"{child.exitcode} and no figures")
        return got

    return join


def _draw_static_figures(send, run: Run, hv, picks) -> None:
    """The forked child of :func:`_static_figures_started`: the PNGs, or the error."""
    try:
        send.send(_static_figures(run, hv, picks))
    except BaseException as exc:  # noqa: BLE001 - handed to the parent, which raises it
        send.send(exc)
    finally:
        send.close()


def _designs_section(run: Run, files: DesignFiles) -> str:
    tab = design_table(run)
    marks = list(tab["mark"]) if len(tab) else []
    cls = ["base" if "base" in m else "knee" if "knee" in m else "" for m in marks]
    cli = ""
    if files.paths:
        some = next(iter(files.paths))
        cli = (f"<p class='note'>Each design's configuration is in "
               f"<code>designs/D&lt;id&gt;.toml</code>: <code>gearheat simulate "
               f"{html.escape(str(run.run_dir))}/{some} --out DIR</code>, <code>gearheat "
               f"housing {html.escape(str(run.run_dir))}/{some} --out DIR</code>.</p>")
    elif files.note:
        cli = f"<p class='note'>{html.escape(files.note)}</p>"
    if files.paths and files.note:
        cli += f"<p class='note'>{html.escape(files.note)}</p>"
    body = table(tab, row_class=lambda k: cls[k]) if len(tab) else "<p>No feasible design.</p>"
    return section(
        f"Base and Pareto designs ({len(run.pareto)} Pareto designs)",
        "<p class='note'>Objectives are minimised; Δ is against the base; a constraint's "
        "margin is the share of its limit left (&ge; 0 is feasible).</p>", body, cli)


def _housing_configs(run: Run, files: DesignFiles) -> dict[str, Path]:
    if run.base is None or run.base["name"] not in files.paths:
        return {}
    picks = {f"base {run.base['name']}": files.paths[run.base["name"]]}
    others = [run.knee] if run.knee is not None else []
    others += [run.pareto.iloc[k] for k in run.special.values()]
    for row in others:
        if row is not None and row["name"] != run.base["name"] and row["name"] in files.paths:
            lab = "knee" if run.knee is not None and row["name"] == run.knee["name"] else "design"
            picks[f"{lab} {row['name']}"] = files.paths[row["name"]]
            break
    return picks


def _figures(run: Run, hv, picks, files: DesignFiles) -> list[str]:
    from optimizer.report import interactive as fx

    n_out = int((~run.evaluations["feasible"] & run.evaluations["status"].eq("ok")).sum())
    parts = [section("Objectives", figure_div(
        fx.pareto_figure(run), "pareto",
        f"Zoomed to the feasible designs and the base; the {n_out} simulated infeasible "
        "designs are coloured by their main reason, some lie outside the view (zoom out "
        "with the autoscale button). Hover a point for its variables and margins."))]
    parts.append(section("Design variables", figure_div(
        fx.parallel_figure(run), "parallel",
        "Every simulated design; drag along an axis to keep a range (click it to clear).")))
    if picks:
        parts.append(section("Temperatures", figure_div(
            fx.curves_figure(run, picks), "curves",
            "Designs that coincide (the knee is also the best of one objective) are drawn "
            "once, with all their labels.")))
    housings = _housing_configs(run, files)
    if housings:
        from optimizer.report.housing_view import housing_figure

        parts.append(section("Housings", figure_div(
            housing_figure(housings), "housing",
            "Same scale; the full drawings: <code>gearheat housing RUN_DIR/D&lt;id&gt; "
            "--out DIR</code>.")))
    parts.append(section("Convergence", figure_div(
        fx.hypervolume_figure(hv), "hypervolume",
        f"Fixed reference ({html.escape(hv.source)}): {html.escape(hv.reference_text)}; "
        "the volume is 0 until a design dominates it.")))
    return parts


def _infeasibility_section(run: Run) -> str:
    parts = ["<p class='note'>Main reason: the failure class of a rejected design, or the "
             "largest violation of a simulated one.</p>"]
    for df in (reason_table(run), constraint_table(run), message_table(run)):
        if len(df):
            parts.append(table(df))
    if len(parts) == 1:
        parts.append("<p>Every evaluated design is feasible.</p>")
    failed = run.evaluations["status"].ne("ok")
    title = f"Why designs are infeasible ({int((~run.evaluations['feasible']).sum())})"
    if failed.any():
        title += f"; failed evaluations ({int(failed.sum())})"
    return section(title, *parts)


def build_report(run_dir: str | os.PathLike, export=()) -> Path:
    """Write ``report.html``, the PNGs and the design files of a run; return the HTML path.

    Parameters
    ----------
    run_dir : path
        Directory written by :func:`optimizer.runner.run_optimization`.
    export : sequence of str
        Names (``D<id>``) of further designs whose configuration file is written.

    Raises
    ------
    InputError
        If ``run_dir`` is not a run directory, or a name of ``export`` is not in it.
    """
    run = load_run(run_dir)
    files = export_designs(run, tuple(export))
    hv = hypervolume_history(run)
    from optimizer.report.interactive import curve_designs

    picks = curve_designs(run)
    pngs = _static_figures_started(run, hv, picks)
    meta = pd.DataFrame(_meta_rows(run, hv), columns=["item", "value"])
    body = [
        f"<p class='run'>Run directory <code>{html.escape(str(run.run_dir.resolve()))}"
        f"</code></p>", verdict_html(run), _designs_section(run, files),
        *_figures(run, hv, picks, files), _infeasibility_section(run),
        section("All columns of the base and Pareto designs", table(detail_table(run))),
        section("Run", table(meta, "meta", header=False)),
    ]
    body.append(section("Static figures", "".join(image(p, alt) for p, alt in pngs())))
    path = run.run_dir / "report.html"
    path.write_text(page(run.title, body), encoding="utf-8")
    return path
