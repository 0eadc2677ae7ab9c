"""``tankarena tournament`` runs a tournament into a directory; ``tankarena report`` rebuilds its report."""

from __future__ import annotations

import os
import sys
import time
from pathlib import Path
from typing import Annotated, Any

import typer

from tankarena.common import fail

_STORED = "; with --resume: the stored value"


def tournament(
    bots: Annotated[list[str] | None, typer.Argument(
        help="Bots: a built-in name, path/to/file.py:Class or module:Class (with --resume: the stored ones).",
        show_default=False)] = None,
    mode: Annotated[str | None, typer.Option(
        help=f"round-robin, gauntlet (the first bot against the others) or melee (default: round-robin{_STORED})",
        show_default=False)] = None,
    rounds: Annotated[int | None, typer.Option(
        "--rounds", "-r", help=f"Rounds per pairing (default: 10{_STORED})", show_default=False)] = None,
    seed: Annotated[int | None, typer.Option(
        help=f"Tournament seed: the same seed gives the same results (default: random{_STORED})",
        show_default=False)] = None,
    width: Annotated[int | None, typer.Option(
        help=f"Battlefield width, 400-5000 (default: 800{_STORED})", show_default=False)] = None,
    height: Annotated[int | None, typer.Option(
        help=f"Battlefield height, 400-5000 (default: 600{_STORED})", show_default=False)] = None,
    gun_cooling_rate: Annotated[float | None, typer.Option(
        help=f"Gun heat lost per turn (default: 0.1{_STORED})", show_default=False)] = None,
    inactivity_time: Annotated[int | None, typer.Option(
        help=f"Turns before the inactivity zap (default: 450{_STORED})", show_default=False)] = None,
    hide_enemy_names: Annotated[bool | None, typer.Option(
        "--hide-enemy-names/--show-enemy-names",
        help=f"Robots see anonymous enemy names (default: shown{_STORED})", show_default=False)] = None,
    turn_time_limit: Annotated[float | None, typer.Option(
        help=f"Seconds a bot may think per turn before it skips turns; 0: no limit, so that results do not "
             f"depend on the machine's load (default: 0.1{_STORED})", show_default=False)] = None,
    rounds_per_match: Annotated[int | None, typer.Option(
        help=f"Rounds per match, the unit of work and of resuming (default: 10{_STORED})",
        show_default=False)] = None,
    workers: Annotated[int, typer.Option(help="Worker processes (or Ray CPUs).")] = os.cpu_count() or 1,
    backend: Annotated[str, typer.Option(help="serial, process or ray.")] = "process",
    ray_address: Annotated[str | None, typer.Option(help="Ray cluster address (default: a local Ray).")] = None,
    out: Annotated[Path | None, typer.Option(
        help="Results directory (default: results/MODE-DATE-TIME).", show_default=False)] = None,
    resume: Annotated[bool, typer.Option(
        help="Finish the tournament in --out: play only its missing matches.")] = False,
    retry_failed: Annotated[bool, typer.Option(help="With --resume, play failed matches again too.")] = False,
    memory_limit: Annotated[int, typer.Option(help="Memory limit of each worker in MB; 0: none.")] = 2048,
    match_timeout: Annotated[float, typer.Option(
        help="Seconds after which a match's worker is killed and the match recorded as failed; 0: none.",
    )] = 600.0,
    sandbox: Annotated[bool, typer.Option(
        "--sandbox/--no-sandbox",
        help="Play bots from files and modules each in a confined process (the default); --no-sandbox plays "
             "them in the workers, for your own bots, faster.")] = True,
) -> None:
    """Run a tournament: every match's result appended to --out as it ends, then a summary and report."""
    from bots.sandbox import warn_if_partial
    from tournaments import RunOptions, run_tournament
    from tournaments.backends import BACKENDS
    from tournaments.progress import ProgressBar, ProgressLines
    from tournaments.report import REPORT_MD
    from tournaments.runner import check_bots
    from tournaments.store import CONFIG_FILE, StoreError
    from tournaments.tables import print_summary

    if backend not in BACKENDS:
        fail(f"unknown backend {backend!r}; choose one of {', '.join(BACKENDS)}")
    if backend == "ray" and not _has_ray():
        fail("the ray backend needs Ray: pip install 'tankarena[ray]'")
    if workers < 1:
        fail(f"--workers must be at least 1, not {workers}")
    if retry_failed and not resume:
        fail("--retry-failed goes with --resume")
    given = {"bots": tuple(bots) if bots else None, "mode": mode, "rounds": rounds, "seed": seed,
             "width": width, "height": height, "gun_cooling_rate": gun_cooling_rate,
             "inactivity_time": inactivity_time, "hide_enemy_names": hide_enemy_names,
             "turn_time_limit": turn_time_limit, "rounds_per_match": rounds_per_match}
    if out is None:
        if resume:
            fail("--resume needs the --out directory of the tournament to finish")
        out = Path("results") / f"{mode or 'round-robin'}-{time.strftime('%Y%m%d-%H%M%S')}"
    resuming = resume and (out / CONFIG_FILE).exists()
    if resume and not resuming and not bots:
        fail(f"--resume: {out} holds no tournament (no {CONFIG_FILE}); name the bots to start one there")
    try:  # the options first: a wrong one is refused before any bot is loaded
        options = RunOptions(backend=backend, workers=workers, memory_limit_mb=memory_limit or None,  # type: ignore[arg-type]
                             match_timeout=match_timeout or None, ray_address=ray_address, sandbox=sandbox)
        config = _config(given, out if resuming else None)
        check_bots(config, sandbox)
    except (ValueError, StoreError) as exc:  # BotLoadError is a ValueError
        fail(str(exc))
    partial = warn_if_partial(list(config.bots), sandbox)
    if partial:
        typer.echo(f"warning: {partial}", err=True)
    console = _console()
    where = "in this process" if backend == "serial" else f"on {workers} {backend} worker(s)"
    typer.echo(f"tournament: {config.mode} of {len(config.bots)} bots, {config.rounds} rounds per pairing, "
               f"seed {config.seed}, {where}, results in {out}", err=True)
    progress = ProgressBar() if sys.stderr.isatty() else ProgressLines()
    try:
        summary = run_tournament(config, out, options, resume=resume, retry_failed=retry_failed,
                                 progress=progress)
    except (ValueError, StoreError) as exc:
        fail(str(exc))
    except KeyboardInterrupt:
        typer.echo(f"\ninterrupted: every finished match is stored in {out}; finish with "
                   f"'tankarena tournament --resume --out {out}'", err=True)
        raise typer.Exit(130) from None
    print_summary(summary, console)
    typer.echo(f"results: {out / 'summary.json'}, {out / 'summary.csv'}, {out / REPORT_MD}", err=True)


def report(
    directory: Annotated[Path, typer.Argument(help="A tournament's results directory (its --out).")],
) -> None:
    """Rebuild a tournament's summary.json, summary.csv, report.md and heatmap from its match lines alone."""
    from tournaments import summarize
    from tournaments.report import write_reports
    from tournaments.store import ResultStore, StoreError
    from tournaments.tables import print_summary

    try:
        store = ResultStore.open(directory)
        summary = summarize(store.config, store.records())
    except (StoreError, ValueError) as exc:
        fail(str(exc))
    paths = write_reports(directory, summary)
    print_summary(summary, _console())
    if not summary.complete:
        missing = summary.scheduled_matches - summary.played_matches - len(summary.failures)
        typer.echo(f"note: {missing} matches are missing; finish with "
                   f"'tankarena tournament --resume --out {directory}'", err=True)
    typer.echo("wrote " + ", ".join(str(p) for p in paths), err=True)


def _config(given: dict[str, Any], stored_in: Path | None) -> Any:  # noqa: ANN401 - TournamentConfig, lazily
    """The config from the options given; those not given come from the stored tournament, or the defaults."""
    from tournaments import TournamentConfig
    from tournaments.store import ResultStore

    if stored_in is not None:
        base = ResultStore.open(stored_in).config.to_dict()
    else:
        if not given["bots"]:
            raise ValueError("name the bots, e.g. 'tankarena tournament SpinBot Walls Crazy'")
        base = {}
        if given["seed"] is None:
            import numpy as np

            given = {**given, "seed": int(np.random.SeedSequence().generate_state(1)[0])}
    chosen = {key: value for key, value in given.items() if value is not None}
    if chosen.get("turn_time_limit") == 0:
        chosen["turn_time_limit"] = None
    return TournamentConfig.from_dict({**base, **chosen})


def _console() -> Any:  # noqa: ANN401 - rich.console.Console, imported lazily
    """The terminal's width on a terminal; wide when the tables go to a file or a pipe."""
    from rich.console import Console

    return Console() if sys.stdout.isatty() else Console(width=200)


def _has_ray() -> bool:
    import importlib.util

    return importlib.util.find_spec("ray") is not None
