"""``tankarena train lut|nn`` and ``tankarena compare``: the LUT vs NN study from the command line.

Shell::

    tankarena train lut --opponent SmoothSpinBot --rounds 4000 --seed 1 --out table.npz
    tankarena train nn --from-lut table.npz --opponent SmoothSpinBot --rounds 1000 --out model.pt
    tankarena compare lut:table.npz nn:model.pt --opponent SmoothSpinBot --rounds 1000 --report study
"""

from __future__ import annotations

import shlex
import sys
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Annotated

import typer

from tankarena.common import aligned_table, check_output_path, echo_rich, fail

train_app = typer.Typer(help="Train learning bots: a look-up table, then a network pretrained on it.",
                        no_args_is_help=True)

Opponent = Annotated[str, typer.Option(help="The bot to train against: a built-in name or a bot spec.")]
Seed = Annotated[int, typer.Option(help="Seed of the battles and of exploration (same seed, same run).")]
EpsilonStart = Annotated[float, typer.Option(help="Exploration rate of the first round.")]
EpsilonEnd = Annotated[float, typer.Option(help="Exploration rate after the decay.")]
DecayFraction = Annotated[float, typer.Option(help="Share of the rounds over which epsilon decays linearly.")]
Discount = Annotated[float, typer.Option(help="Discount per decision (one held action).")]
StepExponent = Annotated[float, typer.Option(
    help="omega: a table cell's n-th update steps alpha / n**omega (0: constant alpha; README).")]
MaxTurns = Annotated[int, typer.Option(help="Cut a training round off after this many turns (0: never).")]
CheckpointEvery = Annotated[int, typer.Option(help="Save the brain every this many rounds (resume point).")]
Resume = Annotated[bool, typer.Option(help="Continue the run whose checkpoint is at --out.")]


def register(app: typer.Typer) -> None:
    """Add ``train`` and ``compare`` to the ``tankarena`` app."""
    app.add_typer(train_app, name="train")
    app.command()(compare)
    app.command()(study)


def _need(command: str, *modules: str) -> None:
    """Stop with one line naming the extra to install if a module ``command`` needs is missing."""
    import importlib.util

    extras = {"torch": "learn", "matplotlib": "report"}
    for module in modules:
        if importlib.util.find_spec(module) is None:
            fail(f"{command} needs {module}: pip install 'tankarena[{extras[module]}]'")


def _floats(text: str, what: str) -> tuple[float, ...]:
    try:
        values = tuple(float(v) for v in text.split(",") if v.strip())
    except ValueError:
        fail(f"{what} is a comma-separated list of numbers, like 0.01,0.03, not {text!r}")
    if not values:
        fail(f"give at least one {what}")
    return values


def _sizes(text: str) -> tuple[int, ...]:
    """'4-25' or '4,8,16' as hidden sizes."""
    try:
        if "-" in text:
            low, high = (int(v) for v in text.split("-", 1))
            return tuple(range(low, high + 1))
        return tuple(int(v) for v in text.split(",") if v.strip())
    except ValueError:
        fail(f"hidden sizes are a range like 4-25 or a list like 4,8,16, not {text!r}")
    return ()


def _check_outputs(*paths: Path | None) -> None:
    for path in paths:
        if path is not None:
            check_output_path("--out" if path is paths[0] else "output", path)


def _check_opponent(opponent: str) -> None:
    from bots.loader import BotLoadError, load_bot_class

    try:
        load_bot_class(opponent)
    except BotLoadError as exc:
        fail(str(exc))


@contextmanager
def _progress(label: str, total: int, first: int) -> Iterator[Callable[[dict], None]]:
    """A per-round callback: a progress bar on a terminal, a line every 10% otherwise. The bar appears with the
    first round, so that work before it (pretraining) does not sit under a bar that does not move."""
    if sys.stderr.isatty():
        from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeRemainingColumn

        columns = (TextColumn(label), BarColumn(), MofNCompleteColumn(), TimeRemainingColumn(),
                   TextColumn("{task.fields[info]}"))
        progress = Progress(*columns, transient=True)
        tasks = []

        def advance(row: dict) -> None:
            if not tasks:
                progress.start()
                tasks.append(progress.add_task(label, total=total, completed=first, info=""))
            info = (f"eps {row['epsilon']:.3f}  reward {row['reward']:+.0f}  "
                    f"states {row['states_visited']}")
            progress.update(tasks[0], advance=1, info=info)

        try:
            yield advance
        finally:
            if tasks:
                progress.stop()
        return
    step = max(total // 10, 1)

    def report(row: dict) -> None:
        done = row["round"] + 1
        if done % step == 0 or done == total:
            typer.echo(f"{label}: {done}/{total} rounds, epsilon {row['epsilon']:.3f}, "
                       f"{row['seconds']:.0f} s", err=True)

    yield report


def _pilot(turns_per_action: int, rewards: str, win_reward: float | None, death_reward: float | None, gun: str,
           power: float | None):  # noqa: ANN202 - lazy import
    from dataclasses import replace

    from brains.pilot import PilotSettings
    from envs.macro import FireRule

    try:
        pilot = PilotSettings.preset(rewards, turns_per_action=turns_per_action,
                                     fire=FireRule(aim=gun, fixed_power=power))
        terminal = {"win": win_reward, "death": death_reward}
        return replace(pilot, rewards=replace(pilot.rewards, **{k: v for k, v in terminal.items() if v is not None}))
    except ValueError as exc:
        fail(str(exc))


Gun = Annotated[str, typer.Option(help="How the shared gun aims: head-on, linear or circular.")]
Power = Annotated[float | None, typer.Option(
    help="A fixed bullet power (0.1-3) [default: 3 up to 300 px, else 2]", show_default=False)]
Rewards = Annotated[str, typer.Option(
    help="winning (energy gained on the enemy, +-10 at the end) or seed (the seed study's event rewards, "
         "+-10 at the end); README, 'Learning bots'.")]


def _summary(what: str, out: Path, metrics: Path, rounds: int, first: int, seconds: float) -> None:
    played = rounds - first
    rate = f"{played / seconds:.1f} rounds/s" if played and seconds > 0 else "nothing to do"
    typer.echo(f"{what}: {out} ({rounds} rounds; {played} played in {seconds:.0f} s, {rate}); "
               f"metrics {metrics}", err=True)


def _last_seconds(metrics: Path) -> float:
    """The ``seconds`` of a metrics file's last row: the online training time."""
    lines = metrics.read_text().splitlines() if metrics.is_file() else []
    return float(lines[-1].rsplit(",", 1)[1]) if len(lines) > 1 else 0.0


@train_app.command("lut")
def train_lut(
    opponent: Opponent = "SmoothSpinBot",
    rounds: Annotated[int, typer.Option("--rounds", "-r", help="Training rounds in total.")] = 5000,
    seed: Seed = 0,
    out: Annotated[Path, typer.Option(help="The table (.npz), saved at checkpoints.")] = Path("table.npz"),
    metrics: Annotated[Path | None, typer.Option(
        help="Per-round metrics CSV [default: --out with .csv]", show_default=False)] = None,
    checkpoint_every: CheckpointEvery = 250,
    resume: Resume = False,
    algorithm: Annotated[str, typer.Option(help="q-learning or sarsa.")] = "q-learning",
    learning_rate: Annotated[float, typer.Option(help="Step size alpha of a cell's first update.")] = 1.0,
    step_exponent: StepExponent = 0.7,
    discount: Discount = 0.9,
    epsilon_start: EpsilonStart = 0.9,
    epsilon_end: EpsilonEnd = 0.05,
    decay_fraction: DecayFraction = 0.8,
    turns_per_action: Annotated[int, typer.Option(help="Turns each macro action is held.")] = 10,
    gun: Gun = "head-on",
    power: Power = None,
    rewards: Rewards = "winning",
    win_reward: Annotated[float | None, typer.Option(
        help="Terminal reward for winning a round [default: 10]", show_default=False)] = None,
    death_reward: Annotated[float | None, typer.Option(
        help="Terminal reward for dying [default: -10]", show_default=False)] = None,
    max_turns: MaxTurns = 2000,
) -> None:
    """Train the study's look-up table with Q-learning (or SARSA) against an opponent."""
    from brains.base import BrainFileError
    from brains.lut import LookupTableBrain, TabularSettings
    from brains.train import Exploration, TrainSettings
    from brains.train import train_lut as run

    _check_outputs(out, metrics)
    _check_opponent(opponent)
    metrics = metrics or out.with_suffix(".csv")
    try:
        tabular = TabularSettings(algorithm, learning_rate, discount,  # type: ignore[arg-type]
                                  step_exponent=step_exponent)
        exploration = Exploration(epsilon_start, epsilon_end, decay_fraction)
        settings = TrainSettings(opponent, rounds, seed, exploration,
                                 _pilot(turns_per_action, rewards, win_reward, death_reward, gun, power),
                                 max_turns or None,
                                 checkpoint_every)
        first = LookupTableBrain.load(out).rounds_trained if resume and out.is_file() else 0
    except (ValueError, BrainFileError) as exc:
        fail(str(exc))
    if out.exists() and not resume:
        fail(f"{out} exists: continue its training with --resume, or name a new --out")
    started = time.perf_counter()
    try:
        with _progress("train lut", rounds, first) as on_round:
            run(settings, out, tabular, metrics, resume=resume, on_round=on_round)
    except (ValueError, BrainFileError) as exc:
        fail(str(exc))
    except KeyboardInterrupt:
        typer.echo(f"\ninterrupted: continue from the last checkpoint with --resume --out {out}", err=True)
        raise typer.Exit(130) from None
    _summary("table", out, metrics, rounds, first, time.perf_counter() - started)


@train_app.command("nn")
def train_nn(
    from_lut: Annotated[Path, typer.Option(help="The trained table (.npz) to pretrain on.")],
    opponent: Opponent = "SmoothSpinBot",
    rounds: Annotated[int, typer.Option("--rounds", "-r", help="Online refinement rounds in total.")] = 1000,
    seed: Seed = 0,
    out: Annotated[Path, typer.Option(help="The model (.pt), saved at every checkpoint.")] = Path("model.pt"),
    metrics: Annotated[Path | None, typer.Option(
        help="Per-round metrics CSV [default: --out with .csv]", show_default=False)] = None,
    cv_table: Annotated[Path | None, typer.Option(
        help="Cross-validation rows CSV [default: --out with .cv.csv]", show_default=False)] = None,
    checkpoint_every: CheckpointEvery = 250,
    resume: Resume = False,
    folds: Annotated[int, typer.Option(help="k of the k-fold cross-validation.")] = 2,
    hidden_sizes: Annotated[str, typer.Option(help="Hidden sizes to try: 4-25 or 4,8,16.")] = "4-25",
    learning_rates: Annotated[str, typer.Option(help="Step sizes to cross-validate.")] = "0.01,0.03,0.1",
    momenta: Annotated[str, typer.Option(help="Momenta to cross-validate.")] = "0,0.5,0.9",
    epochs: Annotated[int, typer.Option(help="Pretraining passes over the training folds.")] = 150,
    activation: Annotated[str, typer.Option(
        help="bipolar-sigmoid, tanh, sigmoid or relu.")] = "bipolar-sigmoid",
    head: Annotated[str, typer.Option(help="action-input, action-outputs, net-per-action.")] = "action-input",
    action_encoding: Annotated[str, typer.Option(help="one-hot or the study's scalar 1..4.")] = "one-hot",
    replay: Annotated[int, typer.Option(
        help="Experience replay size online; 0 updates once per transition as the study did, which undoes "
             "the pretraining (README).")] = 2000,
    batch_size: Annotated[int, typer.Option(help="Replay batch size.")] = 32,
    target_sync: Annotated[int, typer.Option(help="Target network sync period in updates (0: none).")] = 100,
    adam: Annotated[bool, typer.Option(help="Refine with Adam instead of SGD with momentum.")] = False,
    anchor: Annotated[float, typer.Option(
        help="Pull every weight towards its pretrained value online with this strength (L2-SP; 0: none).")] = 0.0,
    refine_learning_rate: Annotated[float, typer.Option(
        help="Online step size (0: keep the cross-validated one).")] = 0.00001,
    discount: Discount = 0.9,
    epsilon_start: EpsilonStart = 0.2,
    epsilon_end: EpsilonEnd = 0.05,
    decay_fraction: DecayFraction = 0.8,
    max_turns: MaxTurns = 2000,
    gun: Annotated[str | None, typer.Option(
        help="Refine with this gun (head-on, linear, circular) [default: the table's]", show_default=False)] = None,
    power: Power = None,
) -> None:
    """Pretrain a Q-network on a table (k-fold cross-validation), then refine it online against an opponent.

    The network flies the same pilot (held turns, rewards, gun) the table was trained with, unless --gun says
    otherwise.
    """
    _need("train nn", "torch")
    import torch

    from brains.base import BrainFileError
    from brains.lut import LookupTableBrain
    from brains.nn import NetSettings, QNetworkBrain
    from brains.pretrain import PretrainResult, PretrainSettings
    from brains.specs import trained_pilot
    from brains.train import Exploration, TrainSettings
    from brains.train import train_nn as run

    torch.set_num_threads(1)  # the nets are tiny: one thread is faster, and the machine is shared
    _check_outputs(out, metrics, cv_table)
    if out.exists() and not resume:
        fail(f"{out} exists: continue its refinement with --resume, or name a new --out")
    _check_opponent(opponent)
    metrics = metrics or out.with_suffix(".csv")
    cv_table = cv_table or out.with_suffix(".cv.csv")
    try:
        table = LookupTableBrain.load(from_lut)
        net = NetSettings(activation=activation, head=head, action_encoding=action_encoding,  # type: ignore[arg-type]
                          optimizer="adam" if adam else "sgd", discount=discount, replay_size=replay,
                          batch_size=batch_size, target_sync=target_sync, anchor=anchor)
        pretrain = PretrainSettings(folds, _sizes(hidden_sizes), _floats(learning_rates, "learning rate"),
                                    _floats(momenta, "momentum"), epochs)
        exploration = Exploration(epsilon_start, epsilon_end, decay_fraction)
        pilot = trained_pilot(table)
        if gun is not None:
            from dataclasses import replace

            from envs.macro import FireRule

            pilot = replace(pilot, fire=FireRule(aim=gun, fixed_power=power))
        elif power is not None:
            fail("--power changes the gun: give --gun too")
        settings = TrainSettings(opponent, rounds, seed, exploration, pilot, max_turns or None, checkpoint_every)
        first = QNetworkBrain.load(out).rounds_trained if resume and out.is_file() else 0
    except (ValueError, BrainFileError) as exc:
        fail(str(exc))
    started = time.perf_counter()

    def pretrained(result: PretrainResult) -> None:
        typer.echo(f"pretraining (cross-validation and the final fit): {time.perf_counter() - started:.0f} s",
                   err=True)
        c = result.chosen
        typer.echo(f"cross-validation: {c.hidden} hidden neurons, step size {c.learning_rate:g}, momentum "
                   f"{c.momentum:g}: training RMS {c.train_rms:.3f}, validation RMS {c.validation_rms:.3f} "
                   f"(all rows in {cv_table})", err=True)

    try:
        if first == 0:
            grid = len(pretrain.hidden_sizes) * len(pretrain.learning_rates) * len(pretrain.momenta)
            typer.echo(f"pretraining on {from_lut}: {grid} settings x {folds} folds", err=True)
        with _progress("train nn", rounds, first) as on_round:
            run(settings, from_lut, out, net, pretrain, refine_learning_rate or None, metrics, cv_table,
                resume=resume, on_round=on_round, on_pretrained=pretrained)
    except (ValueError, BrainFileError) as exc:
        fail(str(exc))
    except KeyboardInterrupt:
        typer.echo(f"\ninterrupted: continue from the last checkpoint with --resume --out {out}", err=True)
        raise typer.Exit(130) from None
    refining = _last_seconds(metrics) if rounds > first else 0.0
    _summary("model", out, metrics, rounds, first, refining)


def compare(
    specs: Annotated[list[str], typer.Argument(help="Learned bots: lut:path/table.npz, nn:path/model.pt.")],
    opponent: Annotated[str, typer.Option(help="The bot every learner plays against.")] = "SmoothSpinBot",
    rounds: Annotated[int, typer.Option("--rounds", "-r", help="Greedy rounds per learner.")] = 1000,
    seed: Annotated[int, typer.Option(help="Seed of the evaluation battles (same for each learner).")] = 0,
    report: Annotated[Path | None, typer.Option(
        help="Write report.md and the study's plots into this directory.")] = None,
    baselines: Annotated[bool, typer.Option(
        help="Also evaluate the baselines: the all-zero table, random actions, each fixed action.")] = True,
    gun: Annotated[str | None, typer.Option(
        help="Play every bot with this gun (head-on, linear, circular) instead of the one it was trained with.",
        show_default=False)] = None,
    power: Power = None,
    keep_learning: Annotated[bool, typer.Option(
        help="Greedy actions, but every brain keeps learning as it plays (as the study's robot did).")] = False,
) -> None:
    """Compare learned bots against one opponent: greedy win rates with 95% Wilson intervals."""
    from dataclasses import replace

    from rich.text import Text

    from brains.base import BrainFileError
    from brains.baselines import BASELINES, baseline_brain
    from brains.specs import load_brain, spec_name, trained_pilot
    from brains.train import evaluate
    from envs.macro import FireRule
    from tournaments.stats import wilson_interval

    if rounds < 1:
        fail(f"--rounds must be at least 1, not {rounds}")
    if power is not None and gun is None:
        fail("--power changes the gun: give --gun too")
    _check_opponent(opponent)
    try:
        brains = [(spec_name(spec), spec, load_brain(spec)) for spec in specs]
        override = FireRule(aim=gun, fixed_power=power) if gun is not None else None
    except (ValueError, BrainFileError) as exc:
        fail(str(exc))
    if report is not None:
        _need("compare --report", "matplotlib")
    if any(spec.strip().lower().startswith("nn:") for spec in specs):
        _need("compare nn:...", "torch")
        import torch

        torch.set_num_threads(1)
    pilots = {label: trained_pilot(brain) for label, _, brain in brains}
    if override is not None:
        pilots = {label: replace(pilot, fire=override) for label, pilot in pilots.items()}
    if baselines:
        reference = next(iter(pilots.values()), None)
        if reference is None:
            from brains.pilot import PilotSettings

            reference = PilotSettings.preset("winning", fire=override or FireRule())
        for name in BASELINES:
            brains.append((name, "(baseline)", baseline_brain(name, seed)))
            pilots[name] = reference
    if not brains:
        fail("name at least one learned bot (lut:table.npz, nn:model.pt), or keep the baselines")
    from brains.report import ComparisonRow

    rows = []
    cells = []
    for number, (label, spec, brain) in enumerate(brains, 1):
        pilot = pilots[label]
        typer.echo(f"compare: {number}/{len(brains)} {label} ({rounds} rounds)", err=True)
        evaluation = evaluate(brain, opponent, rounds, seed, name=label, pilot=pilot, keep_learning=keep_learning)
        low, high = wilson_interval(evaluation.wins, evaluation.rounds)
        rows.append(ComparisonRow(label, spec, rounds, evaluation.wins, (low, high), evaluation.mean_reward,
                                  evaluation.mean_turns, rounds / evaluation.seconds, pilot.fire.describe()))
        cells.append([label, f"{evaluation.wins}/{rounds}", f"{evaluation.win_rate:.1%}",
                      f"{low:.1%}-{high:.1%}", f"{evaluation.mean_reward:+.1f}", pilot.fire.describe()])
    headers = ["Bot", "Won", "Win rate", "95% CI", "Mean reward", "Gun"]
    guns = {row[-1] for row in cells}
    if len(guns) == 1:  # one gun for all: said once, under the table
        table = aligned_table(headers[:-1], [row[:-1] for row in cells])
        echo_rich(table, Text(f"gun: {guns.pop()} (every bot)"))
    else:
        echo_rich(aligned_table(headers, cells, text_columns=(0, 5)))
    if report is not None:
        path = _write_report(report, rows, brains, opponent, rounds, seed, keep_learning)
        typer.echo(f"report: {path}", err=True)


def _write_report(directory: Path, rows: list, brains: list, opponent: str, rounds: int, seed: int,
                  keep_learning: bool) -> Path:
    from brains.report import LearnerHistory, read_metrics, write_report

    histories = []
    seen_cv: list[dict] = []
    for label, spec, brain in brains:
        if spec == "(baseline)":
            continue
        metrics_path = brain.training.get("metrics")
        path = Path(metrics_path) if metrics_path else Path(spec.partition(":")[2]).with_suffix(".csv")
        pretraining = getattr(brain, "pretraining", {}) or {}
        if pretraining in seen_cv:  # a pretrained and a refined network share one cross-validation
            pretraining = {}
        seen_cv.append(pretraining)
        histories.append(LearnerHistory(label, read_metrics(path), pretraining.get("rows", []),
                                        pretraining.get("chosen")))
    command = "tankarena " + " ".join(shlex.quote(arg) for arg in sys.argv[1:])
    mode = "still learning from every transition" if keep_learning else "no learning"
    notes = [f"Greedy policies (no exploration, {mode}), {rounds} rounds each against {opponent}, "
             f"one battle seeded {seed} per learner. A win is the learner's WinEvent; intervals are 95% "
             "Wilson score intervals. The baselines fly the first learner's robot (its gun, rewards and held "
             "turns); the gun column says which gun each bot played with.",
             "Each learner's training is in its metrics file (a row per round); the plots come from them."]
    return write_report(directory, f"Learning bots against {opponent}", rows, histories, command, notes)


SCALES = {"seed": {}, "quick": {"lut_rounds": 10_000, "nn_rounds": 10_000, "checkpoint_every": 2_500,
                                "seed_reward_rounds": 10_000}}
"""Study sizes: ``seed`` is the seed study's (LUT 100,000 rounds, NN 150,000, per seed); ``quick`` a tenth or less."""


def study(
    out: Annotated[Path, typer.Option(help="Folder of the study's tables, models, metrics and results.")] = Path(
        "study"),
    report: Annotated[Path | None, typer.Option(
        help="Write report.md and its plots here [default: OUT/report]", show_default=False)] = None,
    scale: Annotated[str, typer.Option(help="seed (the seed study's rounds) or quick.")] = "seed",
    seeds: Annotated[int, typer.Option(help="Training seeds per learner (1, 2, ...).")] = 5,
    lut_rounds: Annotated[int | None, typer.Option(help="LUT training rounds per seed [default: by --scale]",
                                                   show_default=False)] = None,
    nn_rounds: Annotated[int | None, typer.Option(help="NN refinement rounds per seed [default: by --scale]",
                                                  show_default=False)] = None,
    checkpoint_every: Annotated[int | None, typer.Option(
        help="Rounds between greedy validation checkpoints [default: by --scale]", show_default=False)] = None,
    final_rounds: Annotated[int, typer.Option(help="Greedy test rounds per learner against the opponent.")] = 1000,
    general_rounds: Annotated[int, typer.Option(help="Greedy test rounds per learner against every sample bot.")
                              ] = 200,
    opponent: Opponent = "SmoothSpinBot",
    gun: Annotated[str, typer.Option(help="head-on, linear or circular.")] = "head-on",
    power: Annotated[float | None, typer.Option(help="A fixed bullet power [default: 3 up to 300 px, else 2]",
                                                show_default=False)] = None,
    rewards: Annotated[str, typer.Option(help="winning or seed (README).")] = "winning",
    lut_learning_rate: Annotated[float | None, typer.Option(
        help="alpha: the LUT's step on a cell's first update [default: the study's]", show_default=False)] = None,
    lut_step_exponent: Annotated[float | None, typer.Option(
        help="omega of the LUT's step size alpha / n**omega [default: the study's]", show_default=False)] = None,
    seed_reward_seeds: Annotated[int, typer.Option(
        help="Extra LUTs trained with the seed's own rewards, to show what they teach (0: none).")] = 2,
    seed_reward_rounds: Annotated[int | None, typer.Option(
        help="Training rounds of each of those LUTs [default: by --scale]", show_default=False)] = None,
    nn_learning_rate: Annotated[float | None, typer.Option(
        help="The network's online step size [default: the study's]", show_default=False)] = None,
    replay: Annotated[int | None, typer.Option(
        help="The network's replay buffer, in transitions [default: the study's]", show_default=False)] = None,
    target_sync: Annotated[int | None, typer.Option(
        help="Updates between target-network syncs [default: the study's]", show_default=False)] = None,
    anchor: Annotated[float | None, typer.Option(
        help="Pull towards the pretrained weights while refining (L2-SP; 0: none) [default: the study's]",
        show_default=False)] = None,
    tables_from: Annotated[Path | None, typer.Option(
        help="Take the finished tables, their tests and the baselines from this study folder (same settings "
             "but the network's) instead of training them again: to compare refinement methods on the same "
             "tables.", show_default=False)] = None,
    workers: Annotated[int, typer.Option(help="Jobs side by side [default: the machine's cores]",
                                         show_default=False)] = 0,
) -> None:
    """The whole LUT vs NN study: LUT and NN per seed, baselines, curves and the report, on every core."""
    _need("study", "torch", "matplotlib")
    from brains.study import StudyConfig, default_workers, run_study
    from brains.study_report import write_study_report

    if scale not in SCALES:
        fail(f"--scale is {' or '.join(SCALES)}, not {scale!r}")
    _check_opponent(opponent)
    if seeds < 1:
        fail(f"--seeds must be at least 1, not {seeds}")
    given = {"lut_rounds": lut_rounds, "nn_rounds": nn_rounds, "checkpoint_every": checkpoint_every,
             "seed_reward_rounds": seed_reward_rounds, "lut_step_exponent": lut_step_exponent,
             "learning_rate": lut_learning_rate, "refine_learning_rate": nn_learning_rate, "replay": replay,
             "target_sync": target_sync, "anchor": anchor}
    chosen = {**SCALES[scale], **{k: v for k, v in given.items() if v is not None}}
    try:
        config = StudyConfig(opponent=opponent, seeds=tuple(range(1, seeds + 1)), final_rounds=final_rounds,
                             general_rounds=general_rounds, gun=gun, fixed_power=power, rewards=rewards,
                             seed_reward_seeds=tuple(range(1, seed_reward_seeds + 1)),
                             **chosen)  # type: ignore[arg-type]
    except ValueError as exc:
        fail(str(exc))
    workers = workers or default_workers()
    if tables_from is not None:
        from brains.study import copy_tables

        try:
            copied = copy_tables(tables_from, out, config)
        except ValueError as exc:
            fail(str(exc))
        typer.echo(f"took {copied} finished table and baseline jobs from {tables_from}", err=True)
    started = time.perf_counter()
    try:
        with _study_progress() as on_progress:
            run = run_study(config, out, workers, on_progress,
                            lambda job, why: typer.echo(f"failed: {job}: {why} (the other jobs go on)", err=True))
    except ValueError as exc:
        fail(str(exc))
    except KeyboardInterrupt:
        typer.echo(f"\ninterrupted: run the same command again to resume the study in {out}", err=True)
        raise typer.Exit(130) from None
    seconds = time.perf_counter() - started
    command = "tankarena " + " ".join(shlex.quote(arg) for arg in sys.argv[1:])
    path = write_study_report(report or out / "report", out, command)
    typer.echo(path.read_text().split("\n## ", 2)[1].split("\n", 1)[1].strip())  # the headline section
    typer.echo(f"\nstudy: {seconds / 60:.1f} min wall with {workers} workers; report {path}", err=True)
    if run.failures:
        for name, why in run.failures.items():
            typer.echo(f"failed: {name}: {why}", err=True)
        raise typer.Exit(1)


@contextmanager
def _study_progress() -> Iterator[Callable[[int, int], None]]:
    """A progress bar of rounds played on a terminal; a line every 5% otherwise."""
    if sys.stderr.isatty():
        from rich.progress import (
            BarColumn,
            MofNCompleteColumn,
            Progress,
            TextColumn,
            TimeElapsedColumn,
            TimeRemainingColumn,
        )

        with Progress(TextColumn("study"), BarColumn(), MofNCompleteColumn(), TextColumn("rounds"),
                      TimeElapsedColumn(), TimeRemainingColumn(), transient=True) as progress:
            task = progress.add_task("study", total=None)

            def advance(done: int, total: int) -> None:
                progress.update(task, completed=done, total=total)

            yield advance
        return
    shown = [-1]
    started = time.perf_counter()

    def report(done: int, total: int) -> None:
        step = int(20 * done / total) if total else 20
        if step > shown[0]:
            shown[0] = step
            typer.echo(f"study: {done}/{total} rounds ({done / total:.0%}), {time.perf_counter() - started:.0f} s",
                       err=True)

    yield report
