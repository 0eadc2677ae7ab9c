"""``tankarena experiment NAME``: rerun a robot-learning paper's comparison and write its table and plot."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from tankarena.common import echo_markdown, fail


def experiment(
    name: Annotated[str, typer.Argument(help="The experiment, e.g. 000-table1; 'list' shows them all.")],
    repeats: Annotated[int, typer.Option("--repeats", "-r", help="Runs per condition (seeds S, S+1, ...).")] = 3,
    seed: Annotated[int, typer.Option("--seed", "-s", help="First seed.")] = 0,
    out: Annotated[Path | None, typer.Option(help="Directory for results.json, table.md and plot.png "
                                                  "\\[default: results/experiments/NAME].", show_default=False)] = None,
) -> None:
    """Run one of the robot-learning papers' experiments; print its table next to the paper's numbers."""
    from brains.papers import EXPERIMENTS, run, write_outputs

    if name == "list":
        for key, exp in EXPERIMENTS.items():
            typer.echo(f"{key:<12} {exp.paper}: {exp.title}")
        return
    if name not in EXPERIMENTS:
        fail(f"no experiment {name!r}; choose one of {', '.join(EXPERIMENTS)} "
             "('tankarena experiment list' describes them)")
    if repeats < 1:
        fail(f"--repeats must be at least 1, not {repeats}")
    chosen = EXPERIMENTS[name]
    directory = out if out is not None else Path("results") / "experiments" / name
    report = run(chosen, repeats, seed, progress=lambda line: typer.echo(line, err=True))
    paths = write_outputs(chosen, report, directory)
    echo_markdown(paths[1].read_text())
    typer.echo(f"wrote {', '.join(str(p) for p in paths)}")
