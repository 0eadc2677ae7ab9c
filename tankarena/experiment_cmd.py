"""``tankarena experiment NAME``: rerun a robot-learning paper's comparison and write its table and plot."""

from __future__ import annotations

import json
import os
import time
from dataclasses import replace
from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import typer
from rich.console import Console
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn, TimeRemainingColumn

from tankarena.common import echo_markdown, fail

if TYPE_CHECKING:
    from brains.papers import Experiment


def experiment(
    name: Annotated[str, typer.Argument(help="The experiment, e.g. 000-table1; 'list' shows them all; several "
                                             "joined by commas, or 'all', run in turn, each into OUT/NAME.")],
    repeats: Annotated[int, typer.Option("--repeats", "-r", help="Runs per condition (seeds S, S+1, ...).")] = 3,
    seed: Annotated[int, typer.Option("--seed", "-s", help="First seed.")] = 0,
    out: Annotated[Path | None, typer.Option(help="Directory for results.json, table.md and plot.png "
                                                  "\\[default: results/experiments/NAME].", show_default=False)] = None,
    workers: Annotated[int, typer.Option("--workers", "-w", help="Processes running repeats side by side "
                                                                 "\\[default: the machine's cores].",
                                         show_default=False)] = 0,
    only: Annotated[list[str] | None, typer.Option("--only", help="Run only the conditions whose label contains "
                                                                 "this text (repeat the option for several).",
                                                  show_default=False)] = None,
    retable: Annotated[bool, typer.Option("--retable", help="Train nothing: redraw the table and plot from the "
                                                           "results.json already in the output directory.")] = False,
) -> None:
    """Run one of the robot-learning papers' experiments; print its table next to the paper's numbers."""
    from brains.papers import EXPERIMENTS, rerender, run, write_outputs

    if name == "list":
        for key, exp in EXPERIMENTS.items():
            typer.echo(f"{key:<15} {exp.paper}: {exp.title}")
        return
    names = list(EXPERIMENTS) if name == "all" else name.split(",")
    for key in names:
        if key not in EXPERIMENTS:
            fail(f"no experiment {key!r}; choose one of {', '.join(EXPERIMENTS)} or all "
                 "('tankarena experiment list' describes them)")
    if repeats < 1:
        fail(f"--repeats must be at least 1, not {repeats}")
    if workers < 0:
        fail(f"--workers must be at least 1 (0: one per core), not {workers}")
    workers = workers or os.cpu_count() or 1
    base = out if out is not None else Path("results") / "experiments"
    started = time.monotonic()
    console = Console(stderr=True)
    for key in names:
        chosen = EXPERIMENTS[key]
        if only is not None:
            chosen = _only(chosen, only)
        directory = base / key if len(names) > 1 or out is None else base
        if retable:
            if chosen.runner is not None:
                fail(f"--retable redraws the trained conditions' tables; {key} has a runner of its own: rerun it")
            if not (directory / "results.json").exists():
                fail(f"--retable: no {directory / 'results.json'}; run the experiment first")
            report = rerender(chosen, json.loads((directory / "results.json").read_text()))
            paths = write_outputs(chosen, report, directory)
            echo_markdown(paths[1].read_text())
            continue
        with Progress(TextColumn(f"{key}"), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn(),
                      TextColumn("left"), TimeRemainingColumn(), TextColumn("{task.description}"),
                      console=console, transient=False) as bar:
            task = bar.add_task("", total=None)

            def advance(done: int, total: int, message: str, bar: Progress = bar, task: int = task,
                        key: str = key) -> None:
                bar.update(task, completed=done, total=total, description=message[:60])
                if not console.is_terminal:  # a log: one line per run instead of a redrawn bar
                    elapsed = time.monotonic() - started
                    typer.echo(f"{key} [{done}/{total}] {elapsed:.0f} s: {message}", err=True)

            report = run(chosen, repeats, seed, progress=advance, workers=workers)
        paths = write_outputs(chosen, report, directory)
        echo_markdown(paths[1].read_text())
        typer.echo(f"wrote {', '.join(str(p) for p in paths)}")
    if not retable:
        typer.echo(f"{len(names)} experiment(s), {repeats} repeats, {workers} worker(s): "
                   f"{time.monotonic() - started:.0f} s wall-clock", err=True)


def _only(chosen: Experiment, texts: list[str]) -> Experiment:
    """The experiment with only the conditions whose label contains one of ``texts``."""
    every = chosen.conditions()
    rows = [c for c in every if any(t and t in c.label for t in texts)]
    if not rows:
        fail(f"--only {' / '.join(texts)}: no condition of {chosen.name} matches; its conditions are "
             f"{'; '.join(c.label for c in every)}")
    return replace(chosen, conditions=lambda: rows)
