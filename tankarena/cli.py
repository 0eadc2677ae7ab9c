"""The ``tankarena`` command: one small typer app per area, joined here."""

from __future__ import annotations

import contextlib
import json
import os
import sys
import threading
from pathlib import Path
from typing import Annotated

import typer

from tankarena import experiment_cmd, learn_cmd, replay_cmd, tournament_cmd
from tankarena.common import aligned_table, check_output_path, echo_rich, fail

app = typer.Typer(name="tankarena", help="Robocode-style tank battles and an RL arena, headless.",
                  no_args_is_help=True, add_completion=False, pretty_exceptions_enable=False)


@app.command()
def battle(
    bots: Annotated[list[str], typer.Argument(help="Bots: a built-in name, path/to/file.py:Class or module:Class.")],
    rounds: Annotated[int, typer.Option("--rounds", "-r", help="Rounds to play.")] = 10,
    seed: Annotated[int | None, typer.Option(help="Seed: the same seed gives the same battle.")] = None,
    width: Annotated[int, typer.Option(help="Battlefield width (400-5000).")] = 800,
    height: Annotated[int, typer.Option(help="Battlefield height (400-5000).")] = 600,
    gun_cooling_rate: Annotated[float, typer.Option(help="Gun heat lost per turn.")] = 0.1,
    inactivity_time: Annotated[int, typer.Option(help="Turns before the inactivity zap.")] = 450,
    positions: Annotated[str | None, typer.Option(
        help="Fixed starts as Robocode's initialPositions: '(50,50,0),(?,?,90)'.")] = None,
    hide_enemy_names: Annotated[bool, typer.Option(help="Robots see anonymous enemy names.")] = False,
    turn_time_limit: Annotated[float, typer.Option(
        help="Seconds of CPU time a bot may think per turn before it skips turns (0: no limit).")] = 0.1,
    results: Annotated[Path | None, typer.Option(help="Write Robocode's results file here.")] = None,
    as_json: Annotated[bool, typer.Option("--json", help="Print machine-readable results.")] = False,
    record: Annotated[Path | None, typer.Option(help="Record every turn into this file for 'tankarena replay'.",
                                                show_default=False)] = None,
    watch: Annotated[bool, typer.Option("--watch", help="Watch the battle in a window as it runs.")] = False,
    tps: Annotated[float, typer.Option(help="Turns per second with --watch.")] = 30.0,
    paint: Annotated[bool, typer.Option(
        "--paint", help="Turn the robots' painting on (on_paint), shown with --watch and kept by --record; off "
                        "by default, as in Robocode.")] = False,
    sandbox: Annotated[bool, typer.Option(
        "--sandbox/--no-sandbox",
        help="Play bots from files and modules each in a confined process (the default); --no-sandbox runs "
             "them in this process, for your own bots, faster.")] = True,
    force: Annotated[bool, typer.Option("--force", help="Overwrite --results and --record files that exist.")] = False,
) -> None:
    """Run a headless battle and print Robocode's results table."""
    from arena import BattleSettings
    from bots import create_battle, parse_positions
    from bots.loader import BotLoadError
    from bots.sandbox import warn_if_partial

    if len(bots) < 1:
        fail("name at least one bot, e.g. 'tankarena battle SpinBot Walls'")
    for option, path in (("--results", results), ("--record", record)):
        if path is not None:
            check_output_path(option, path, force)
    try:
        settings = BattleSettings(width=width, height=height, num_rounds=rounds, gun_cooling_rate=gun_cooling_rate,
                                  inactivity_time=inactivity_time, hide_enemy_names=hide_enemy_names,
                                  turn_time_limit=turn_time_limit or None)
        fixed = parse_positions(positions) if positions else None
        the_battle = create_battle(bots, settings, seed=seed, positions=fixed, sandbox=sandbox)
        partial = warn_if_partial(bots, sandbox)
        if partial:
            typer.echo(f"warning: {partial}", err=True)
    except (BotLoadError, ValueError) as exc:
        fail(str(exc))
    finish_outputs = replay_cmd.live_outputs(the_battle, record, watch, tps, paint)
    outcome = _run_with_progress(the_battle, rounds)
    finish_outputs(outcome)
    for fault in outcome.faults:
        last_line = fault.detail.strip().splitlines()[-1] if fault.detail.strip() else fault.reason
        typer.echo(f"warning: {fault.name} was stopped in round {fault.round + 1}, turn {fault.time} "
                   f"({fault.reason}): {last_line}", err=True)
    if results is not None:
        try:
            results.write_text(outcome.table())
        except OSError as exc:
            fail(f"cannot write the results file {results}: {exc.strerror}")
    if as_json:
        typer.echo(json.dumps(outcome.to_dict(), indent=2))
    else:
        print_results(outcome)


def print_results(outcome) -> None:  # noqa: ANN001 - arena types imported lazily
    """Robocode's results table aligned for a terminal (the file keeps Robocode's tabs), then notes on what it
    does not say: draws, shared places, a lone robot."""
    from rich.text import Text

    from arena.scoring import RESULTS_HEADERS, results_rows, results_title

    table = aligned_table(RESULTS_HEADERS, results_rows(outcome.robots))
    echo_rich(Text(results_title(outcome.settings.num_rounds)), table, *(Text(note) for note in result_notes(outcome)))


def result_notes(outcome) -> list[str]:  # noqa: ANN001 - arena types imported lazily
    """The lines under the results table that explain Robocode's rules where a reader would not guess them."""
    notes = []
    if len(outcome.robots) == 1:
        notes.append("One robot: as in Robocode, it wins each round from its first turn, scoring nothing, and each "
                     "round counts as a 1st.")
    else:
        draws = [r.round + 1 for r in outcome.rounds if r.winner is None]
        if draws:
            which = f"Round {draws[0]} was a draw" if len(draws) == 1 else \
                f"{len(draws)} rounds were draws ({_round_list(draws)})"
            notes.append(f"{which}: the last robots died in the same turn, and as in Robocode each of them "
                         "gets a 1st.")
        places = [r.rank for r in outcome.robots]
        if len(set(places)) < len(places):
            notes.append("Equal total scores share the lower place, as in Robocode.")
    skipped = outcome.skipped_turns_line()
    if skipped is not None:
        notes.append(skipped)
    return notes


def _round_list(rounds: list[int], shown: int = 10) -> str:
    """'2, 5, 9' or '2, 5, 9, ... (12 in all)'."""
    text = ", ".join(str(r) for r in rounds[:shown])
    return text if len(rounds) <= shown else f"{text}, ... {len(rounds)} in all"


def _run_with_progress(the_battle, rounds: int):  # noqa: ANN001, ANN202 - arena types imported lazily
    """Run a battle, with a progress bar on a terminal."""
    if not sys.stderr.isatty():
        return the_battle.run()
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeRemainingColumn

    with Progress(TextColumn("rounds"), BarColumn(), MofNCompleteColumn(), TimeRemainingColumn(),
                  transient=True) as progress:
        task = progress.add_task("battle", total=rounds)
        return the_battle.run(on_round=lambda _result: progress.advance(task))


@app.command(name="bots")
def list_bots() -> None:
    """List the built-in bots."""
    from bots.samples import SAMPLE_BOTS, describe

    width = max(len(name) for name in SAMPLE_BOTS)
    for name in SAMPLE_BOTS:
        typer.echo(f"{name:<{width}}  {describe(name)}")


app.command()(tournament_cmd.tournament)
app.command()(tournament_cmd.report)
app.command()(replay_cmd.replay)
app.command()(experiment_cmd.experiment)
learn_cmd.register(app)


BROKEN_PIPE_EXIT = 128 + 13
"""The exit code of a command whose reader went away (``| head``): the shell's code for death by SIGPIPE."""


def main() -> None:
    """Entry point of the ``tankarena`` command: the app, then an exit that neither a closed stdout nor a thread
    a bot left running can turn into a traceback or a process that never ends."""
    try:
        app()
        code = 0
    except SystemExit as exc:
        code = _exit_code(exc.code)
    except BrokenPipeError:
        code = 1
    if _stdout_broken():
        code = BROKEN_PIPE_EXIT
    stray = [t for t in threading.enumerate() if t is not threading.main_thread() and t.is_alive() and not t.daemon]
    if stray:
        names = ", ".join(t.name for t in stray)
        for stream in (sys.stdout, sys.stderr):
            with contextlib.suppress(OSError, ValueError, AttributeError):  # gone, closed or None
                stream.flush()
        with contextlib.suppress(OSError, ValueError):
            typer.echo(f"warning: a bot left {len(stray)} thread(s) running ({names}): exiting without waiting "
                       "for them", err=True)
        os._exit(code)
    sys.exit(code)


def _exit_code(code: object) -> int:
    """``SystemExit.code`` as a process exit code (a message is printed, as Python does)."""
    if code is None:
        return 0
    if isinstance(code, int):
        return code
    with contextlib.suppress(OSError, ValueError):
        print(code, file=sys.stderr)
    return 1


def _stdout_broken() -> bool:
    """Whether stdout's reader has gone; if so, stdout becomes /dev/null, so that no later flush can fail."""
    if type(sys.stdout).__name__ == "PacifyFlushWrapper":  # how click (and typer's copy of it) answer EPIPE
        broken = True
    else:
        try:
            if sys.stdout is not None:
                sys.stdout.flush()
            broken = False
        except BrokenPipeError:
            broken = True
    if broken:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.__stdout__.fileno())
        os.close(devnull)
    return broken
