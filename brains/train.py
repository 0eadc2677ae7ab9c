"""The study's training loops and the greedy evaluation, cleanrl-style: settings, seeding, then the loop.

:func:`train_online` flies a brain against an opponent for a number of rounds, learning from every transition,
with an epsilon schedule, a per-round metrics file and a checkpoint (the brain's own file) every few rounds; a
run that stopped resumes from its last checkpoint. :func:`train_lut` does it for a new table. The network's
loop (pretraining on a table, then the same online refinement) is :func:`train_nn`. :func:`evaluate` plays
greedy rounds with fixed seeds (``tournaments.stats.wilson_interval`` gives the 95% interval of its win rate).

Rounds are played in chunks of ``checkpoint_every``; chunk ``i`` of a run seeded ``s`` plays a battle seeded
from ``(s, i)`` and gives the brain a generator seeded the same way, so a resumed run plays exactly the rounds
the uninterrupted run would have played.
"""

from __future__ import annotations

import csv
import time
from collections.abc import Callable
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from arena import Battle, BattleSettings
from bots.battle import make_controllers
from bots.robot import Robot
from brains.base import Brain, BrainFileError
from brains.lut import LookupTableBrain, TabularSettings
from brains.pilot import STUDY_LAYOUT, BrainController, PilotSettings, RoundStats

if TYPE_CHECKING:
    from brains.nn import NetSettings, QNetworkBrain
    from brains.pretrain import PretrainResult, PretrainSettings

Opponent = str | type[Robot]
"""A bot name or spec understood by ``bots.loader``, or a bot class."""

METRIC_FIELDS = ("round", "reward", "won", "turns", "epsilon", "states_visited", "decisions", "td_rms",
                 "pair_td", "seconds")
"""Columns of a metrics file, a row per round (``pair_td`` is empty if the pair was not updated)."""

DEFAULT_PAIR = (STUDY_LAYOUT.index(np.array([0.45, 0.55, 100.0, 3.5])), 1)
"""The state-action pair whose TD error e(s) is tracked: mid-field, the enemy within 250 px to the south-west,
circling anticlockwise: the most updated pair of a 20,000-round table against SmoothSpinBot (3,141 updates)."""


HANG_TIMEOUT = 30.0
"""Seconds a bot may take over one turn in training and evaluation battles before the watchdog stops it. The
engine's default (1 s) catches a hung bot sooner, but on a machine busy enough to stall a process for a second it
can stop a sound bot, and then the same seed gives another round."""


@dataclass(frozen=True, slots=True)
class Exploration:
    """Epsilon-greedy: linear from ``start`` to ``end`` over the first ``decay_fraction`` of the rounds."""

    start: float = 0.9
    """Epsilon of the first round (the study explored 90% of the time)."""
    end: float = 0.05
    """Epsilon after the decay."""
    decay_fraction: float = 0.8
    """Share of the run's rounds over which epsilon falls from ``start`` to ``end``."""

    def epsilon(self, round_index: int, rounds: int) -> float:
        """Epsilon for round ``round_index`` (0-based) of a run of ``rounds``."""
        span = max(self.decay_fraction * rounds, 1.0)
        return self.end + (self.start - self.end) * max(0.0, 1.0 - round_index / span)


@dataclass(frozen=True, slots=True)
class TrainSettings:
    """One online training run against one opponent."""

    opponent: Opponent = "SmoothSpinBot"
    """Who to train against."""
    rounds: int = 4000
    """Rounds to train for (in total, counting rounds a resumed run already did)."""
    seed: int = 0
    """Seed of the battles and of the brain's exploration."""
    exploration: Exploration = field(default_factory=Exploration)
    """The epsilon schedule."""
    pilot: PilotSettings = field(default_factory=PilotSettings)
    """How the robot plays (held turns, rewards, gun rule)."""
    max_turns_per_round: int | None = 2000
    """Cut a training round off after this many turns (a bootstrapped, not terminal, last transition)."""
    checkpoint_every: int = 250
    """Save the brain (and flush the metrics) every this many rounds."""
    tracked_pair: tuple[int, int] = DEFAULT_PAIR
    """(table row, action) whose TD error is logged as ``pair_td``."""

    def __post_init__(self) -> None:
        if self.rounds < 1 or self.checkpoint_every < 1:
            raise ValueError("rounds and checkpoint_every must be at least 1")


def opponent_name(opponent: Opponent) -> str:
    """A printable name of an opponent."""
    return opponent if isinstance(opponent, str) else opponent.__name__


def _chunk_seed(seed: int, chunk_start: int) -> int:
    return int(np.random.SeedSequence([seed, chunk_start]).generate_state(1)[0])


def _battle(controller: BrainController, opponent: Opponent, rounds: int, seed: int,
            max_turns: int | None) -> Battle:
    # No victory lap: the round is decided when the loser dies, and the 150 turns Robocode plays after that
    # (about half of a round's turns) teach nothing and change no winner.
    # No turn time limit and a generous hang watchdog: a busy machine must not stop a bot and change a round.
    settings = BattleSettings(num_rounds=rounds, turn_time_limit=None, max_turns_per_round=max_turns,
                              victory_lap_turns=0, hang_timeout=HANG_TIMEOUT)
    return Battle(settings, [controller, *make_controllers([opponent], seed=seed)], seed=seed)


def _metrics_writer(path: Path | None, first_round: int) -> tuple[Callable[[dict], None], Callable[[], None]]:
    """A row writer for the metrics CSV, keeping only rows before ``first_round`` of an existing file."""
    if path is None:
        return (lambda row: None), (lambda: None)
    path.parent.mkdir(parents=True, exist_ok=True)
    kept: list[dict] = []
    if first_round > 0 and path.is_file():
        with path.open(newline="") as f:
            kept = [row for row in csv.DictReader(f) if int(row["round"]) < first_round]
    handle = path.open("w", newline="", buffering=1)  # a row per line: a crash loses no finished round
    writer = csv.DictWriter(handle, fieldnames=METRIC_FIELDS)
    writer.writeheader()
    writer.writerows(kept)
    return writer.writerow, handle.close


def _row(round_index: int, stats: RoundStats, turns: int, epsilon: float, states_visited: int,
         seconds: float) -> dict:
    errors = np.asarray(stats.td_errors)
    return {"round": round_index, "reward": round(stats.reward, 3), "won": int(stats.won), "turns": turns,
            "epsilon": round(epsilon, 5), "states_visited": states_visited, "decisions": stats.decisions,
            "td_rms": round(float(np.sqrt(np.mean(errors**2))), 5) if errors.size else "",
            "pair_td": round(float(np.mean(stats.pair_td_errors)), 5) if stats.pair_td_errors else "",
            "seconds": round(seconds, 3)}


def train_online(brain: Brain, settings: TrainSettings, out: Path, metrics: Path | None = None,
                 on_round: Callable[[dict], None] | None = None,
                 on_checkpoint: Callable[[Brain], None] | None = None) -> Brain:
    """Train ``brain`` from round ``brain.rounds_trained`` to ``settings.rounds``; checkpoints in ``out``.

    ``on_checkpoint(brain)`` runs after each checkpoint is saved (``brain.rounds_trained`` says which).
    """
    out = Path(out)
    metrics = None if metrics is None else Path(metrics)
    first = brain.rounds_trained
    pilot = settings.pilot.to_dict()
    if first > 0 and brain.training.get("pilot", pilot) != pilot:
        raise BrainFileError(f"{out} was trained with the pilot settings {brain.training['pilot']}; "
                             f"resume it with the same settings, not {pilot}")
    brain.training.update({"opponent": opponent_name(settings.opponent), "seed": settings.seed,
                           "rounds": settings.rounds, "pilot": pilot,
                           "metrics": None if metrics is None else str(metrics)})
    write_row, close = _metrics_writer(metrics, first)
    controller = BrainController(brain, settings.pilot, learn=True, explore=True,
                                 tracked_pair=settings.tracked_pair)
    started = time.perf_counter()
    try:
        for chunk_start in range(first - first % settings.checkpoint_every, settings.rounds,
                                 settings.checkpoint_every):
            begin = max(chunk_start, first)
            count = min(chunk_start + settings.checkpoint_every, settings.rounds) - begin
            seed = _chunk_seed(settings.seed, begin)
            brain.rng = np.random.default_rng(seed)
            brain.epsilon = settings.exploration.epsilon(begin, settings.rounds)
            battle = _battle(controller, settings.opponent, count, seed, settings.max_turns_per_round)

            def finish_round(result, begin: int = begin) -> None:  # noqa: ANN001 - arena.RoundResult
                index = begin + result.round
                visited = getattr(brain, "states_visited", len(controller.pilot.visited))
                row = _row(index, controller.pilot.stats, result.turns, brain.epsilon, visited,
                           time.perf_counter() - started)
                write_row(row)
                if on_round is not None:
                    on_round(row)
                brain.epsilon = settings.exploration.epsilon(index + 1, settings.rounds)

            battle.run(on_round=finish_round)
            for fault in battle.faults:
                if fault.name == controller.name:
                    raise RuntimeError(f"the learner failed in round {begin + fault.round}: {fault.detail}")
            brain.rounds_trained = begin + count
            brain.save(out)
            if on_checkpoint is not None:
                on_checkpoint(brain)
    finally:
        close()
    return brain


def train_lut(settings: TrainSettings, out: Path, tabular: TabularSettings | None = None,
              metrics: Path | None = None, resume: bool = False,
              on_round: Callable[[dict], None] | None = None,
              on_checkpoint: Callable[[Brain], None] | None = None) -> LookupTableBrain:
    """Train a look-up table from scratch (or, with ``resume``, from the checkpoint at ``out``)."""
    if resume and Path(out).is_file():
        brain = LookupTableBrain.load(out, layout=STUDY_LAYOUT)
        if tabular is not None and brain.settings != tabular:
            raise BrainFileError(f"{out} was trained with {brain.settings}; resume it with the same settings")
    else:
        brain = LookupTableBrain(STUDY_LAYOUT, 4, tabular)
    result = train_online(brain, settings, out, metrics, on_round, on_checkpoint)
    assert isinstance(result, LookupTableBrain)
    return result


def train_nn(settings: TrainSettings, table: Path, out: Path, net: NetSettings | None = None,
             pretrain: PretrainSettings | None = None, refine_learning_rate: float | None = None,
             metrics: Path | None = None, cv_table: Path | None = None, resume: bool = False,
             on_round: Callable[[dict], None] | None = None,
             on_checkpoint: Callable[[Brain], None] | None = None,
             on_pretrained: Callable[[PretrainResult], None] | None = None,
             ) -> tuple[QNetworkBrain, PretrainResult | None]:
    """Pretrain a network on the table at ``table`` (cross-validated), then refine it online.

    ``on_pretrained`` hears the cross-validation's result as pretraining ends, before the first online round.

    ``refine_learning_rate`` replaces the cross-validated step size for the online phase (None keeps it);
    ``cv_table`` gets the cross-validation rows as CSV; the pretrained network is also kept at
    :func:`pretrained_path`, to compare it with the refined one. With ``resume`` and a model at ``out``, pretraining is
    skipped and refinement continues from the model's checkpoint.
    """
    from brains.nn import QNetworkBrain
    from brains.pretrain import cross_validate

    out = Path(out)
    result = None
    if resume and out.is_file():
        brain = QNetworkBrain.load(out, layout=STUDY_LAYOUT)
        if brain.settings.anchor:  # the pull is towards the pretrained network, kept beside the model
            if not pretrained_path(out).is_file():
                raise BrainFileError(f"{out} refines with an anchor to the pretrained network, but "
                                     f"{pretrained_path(out)} is missing: it cannot be resumed")
            brain.set_anchor(QNetworkBrain.load(pretrained_path(out), layout=STUDY_LAYOUT))
    else:
        lut = LookupTableBrain.load(table, layout=STUDY_LAYOUT)
        brain, result = cross_validate(lut, net, pretrain)
        if refine_learning_rate is not None:
            brain.optimizer.param_groups[0]["lr"] = refine_learning_rate
            brain.settings = replace(brain.settings, learning_rate=refine_learning_rate)
        brain.training = {"pretrained_on": str(table), "lut_rounds": lut.rounds_trained,
                          "pilot": settings.pilot.to_dict()}
        if cv_table is not None:
            write_cv_table(result, Path(cv_table))
        brain.save(pretrained_path(out))
        brain.save(out)
        brain.set_anchor()  # only pulls with settings.anchor > 0
    if result is not None and on_pretrained is not None:
        on_pretrained(result)
    if result is not None and on_checkpoint is not None:
        on_checkpoint(brain)  # the pretrained network, before any refinement
    refined = train_online(brain, settings, out, metrics, on_round, on_checkpoint)
    assert isinstance(refined, QNetworkBrain)
    return refined, result


def pretrained_path(out: Path) -> Path:
    """Where :func:`train_nn` keeps the network as pretraining left it: ``model.pt`` -> ``model.pretrained.pt``."""
    return Path(out).with_suffix(".pretrained.pt")


def write_cv_table(result: PretrainResult, path: Path) -> None:
    """The cross-validation rows as CSV: hidden, learning_rate, momentum, train/validation RMS, chosen."""
    path.parent.mkdir(parents=True, exist_ok=True)
    with path.open("w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(["hidden", "learning_rate", "momentum", "train_rms", "validation_rms", "chosen"])
        for row in result.rows:
            writer.writerow([row.hidden, row.learning_rate, row.momentum, f"{row.train_rms:.5f}",
                             f"{row.validation_rms:.5f}", int(row == result.chosen)])


@dataclass(frozen=True, slots=True)
class Evaluation:
    """Greedy rounds of one brain against one opponent."""

    name: str
    rounds: int
    wins: int
    mean_reward: float
    mean_turns: float
    seconds: float
    faults: tuple[str, ...] = ()
    """Bots the engine stopped (an exception or the hang watchdog), as ``name: reason in round R``."""

    @property
    def win_rate(self) -> float:
        """Share of rounds won."""
        return self.wins / self.rounds


def evaluate(brain: Brain, opponent: Opponent, rounds: int, seed: int, name: str | None = None,
             pilot: PilotSettings | None = None, max_turns_per_round: int | None = None,
             keep_learning: bool = False) -> Evaluation:
    """Play ``rounds`` greedy rounds (no exploration) in one battle seeded ``seed``.

    ``pilot`` is how the robot plays (gun, rewards, held turns); by default the one the brain was trained with.

    The brain is frozen unless ``keep_learning``: then it learns from every transition as it plays, as the
    study's robot did (it changes the brain in memory, not its file).
    """
    if pilot is None:
        from brains.specs import trained_pilot

        pilot = trained_pilot(brain)  # as it was trained: its gun, its rewards
    controller = BrainController(brain, pilot, name=name, learn=keep_learning)
    rewards: list[float] = []
    wins = 0

    def finish_round(_result) -> None:  # noqa: ANN001 - arena.RoundResult
        nonlocal wins
        rewards.append(controller.pilot.stats.reward)
        wins += controller.pilot.stats.won

    started = time.perf_counter()
    battle = _battle(controller, opponent, rounds, seed, max_turns_per_round)
    results = battle.run(on_round=finish_round)
    return Evaluation(controller.name, rounds, wins, float(np.mean(rewards)), results.total_turns / rounds,
                      time.perf_counter() - started,
                      tuple(f"{f.name}: {f.reason} in round {f.round + 1}" for f in battle.faults))
