"""The whole LUT vs NN study in one run: several training seeds per learner, baselines, curves, both cores.

``tankarena study`` (and ``python benchmarks/learning_study.py``) call :func:`run_study`. A study is a set of jobs:

- ``lut-S``: a look-up table trained for ``lut_rounds`` rounds from seed ``S``; every ``checkpoint_every`` rounds
  its greedy policy plays ``checkpoint_rounds`` validation rounds, and the checkpoint with the most validation
  wins is kept as ``lut-S.best.npz`` (the same selection the network gets).
- ``nn-S`` (after ``lut-S``): a network pretrained on that table (cross-validated) and refined online for
  ``nn_rounds`` rounds, with the same validation checkpoints, the pretrained network being checkpoint 0. The
  checkpoint with the most validation wins is kept as ``nn-S.best.pt`` (the pretrained one if refinement never
  did better), so refinement can never leave a worse network than pretraining did.
- ``eval-S`` (after ``nn-S``): every learner of seed ``S`` plays ``final_rounds`` test rounds against the
  opponent and ``general_rounds`` against every sample bot.
- ``baseline-NAME``: the same test rounds for each baseline (``brains.baselines``).
- arms: the main arm trains LUT and NN with the study's rewards; ``seed_reward_seeds`` extra LUT runs with the
  seed's own rewards show what those rewards teach.

Validation and test battles have seeds of their own (never a training seed), the same for every learner, so
learners are compared on the same rounds. Jobs run in ``workers`` processes, longest chains first; each job's
result is a JSON file in the study's folder, so a stopped study resumes where it stopped (training resumes from
its last checkpoint). Results depend only on the settings and seeds, never on the number of workers.
"""

from __future__ import annotations

import json
import math
import multiprocessing
import os
import queue
import time
from collections.abc import Callable
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from dataclasses import asdict, dataclass, field, replace
from multiprocessing.managers import SyncManager
from pathlib import Path
from typing import TYPE_CHECKING

from bots.sandbox.confine import die_with_parent
from brains.base import Brain
from brains.baselines import BASELINES, RandomBrain, baseline_brain
from brains.pilot import PilotSettings
from envs import macro

if TYPE_CHECKING:
    from brains.lut import TabularSettings

VALIDATION_SEED = 7_000_001
"""Seed of the checkpoint (validation) battles."""
TEST_SEED = 9_000_001
"""Seed of the final (test) battles; generalisation battle ``i`` is seeded ``TEST_SEED + 1 + i``."""


@dataclass(frozen=True)
class StudyConfig:
    """Everything a study run depends on; saved as ``study.json`` in its folder."""

    opponent: str = "SmoothSpinBot"
    """Who the learners train against (the seed's SpinBot with wall smoothing)."""
    seeds: tuple[int, ...] = (1, 2, 3, 4, 5)
    """Training seeds of the main arm: one LUT and one NN per seed."""
    lut_rounds: int = 100_000
    """LUT training rounds per seed (the seed's 100,000)."""
    nn_rounds: int = 150_000
    """NN online refinement rounds per seed (the seed's network converged after about 150,000)."""
    checkpoint_every: int = 5_000
    """Training rounds between validation checkpoints."""
    checkpoint_rounds: int = 200
    """Greedy validation rounds per checkpoint."""
    final_rounds: int = 1_000
    """Greedy test rounds per learner (and baseline) against the opponent."""
    general_rounds: int = 200
    """Greedy test rounds per learner (and baseline) against every sample bot."""
    gun: str = "head-on"
    """The study robot's aim (``envs.macro.AIMS``)."""
    fixed_power: float | None = None
    """A fixed bullet power, or None: 3 up to 300 px, else 2."""
    rewards: str = "winning"
    """The main arm's reward option (``brains.pilot.REWARD_PRESETS``)."""
    seed_reward_seeds: tuple[int, ...] = (1, 2)
    """Seeds of the extra LUT arm trained with the seed's rewards (empty: no such arm)."""
    seed_reward_rounds: int = 20_000
    """Training rounds of each seed-reward LUT."""
    turns_per_action: int = 10
    """Turns each macro action is held."""
    lut_exploration: tuple[float, float, float] = (0.9, 0.05, 0.8)
    """LUT epsilon: start, end, share of the rounds over which it decays linearly."""
    nn_exploration: tuple[float, float, float] = (0.2, 0.05, 0.8)
    """NN refinement epsilon: start, end, decay share."""
    learning_rate: float = 1.0
    """LUT step size alpha (on a cell's n-th update, alpha / n**lut_step_exponent, and at least 1/n)."""
    lut_step_exponent: float = 0.7
    """LUT step-size exponent omega (``brains.lut.TabularSettings.step_exponent``); 0: a constant alpha."""
    discount: float = 0.9
    """Discount gamma per decision (LUT and NN)."""
    refine_learning_rate: float = 1e-5
    """NN online step size."""
    replay: int = 2_000
    """NN replay buffer size."""
    target_sync: int = 100
    """NN target network sync period, in updates."""
    anchor: float = 0.0
    """NN refinement's pull towards the pretrained weights (``brains.nn.NetSettings.anchor``); 0: none."""
    max_turns: int = 2_000
    """Training rounds are cut off after this many turns."""

    def __post_init__(self) -> None:
        counts = {"lut_rounds": self.lut_rounds, "checkpoint_every": self.checkpoint_every,
                  "checkpoint_rounds": self.checkpoint_rounds, "final_rounds": self.final_rounds}
        for name, value in counts.items():
            if value < 1:
                raise ValueError(f"{name} must be at least 1, not {value}")
        if self.nn_rounds < 0 or self.general_rounds < 0 or self.seed_reward_rounds < 1:
            raise ValueError("nn_rounds and general_rounds must be >= 0 and seed_reward_rounds >= 1")
        if not self.seeds:
            raise ValueError("a study needs at least one training seed")
        if len(set(self.seeds)) != len(self.seeds) or len(set(self.seed_reward_seeds)) != len(self.seed_reward_seeds):
            raise ValueError("training seeds must differ from each other")
        self.pilot()  # checks the gun, the power and the rewards
        self.tabular()  # checks the LUT's step size

    def pilot(self, rewards: str | None = None) -> PilotSettings:
        """The study robot with ``rewards`` (the main arm's by default)."""
        fire = macro.FireRule(aim=self.gun, fixed_power=self.fixed_power)
        return PilotSettings.preset(rewards or self.rewards, turns_per_action=self.turns_per_action, fire=fire)

    def tabular(self) -> TabularSettings:
        """The LUT learner's settings."""
        from brains.lut import TabularSettings

        return TabularSettings(learning_rate=self.learning_rate, discount=self.discount,
                               step_exponent=self.lut_step_exponent)

    def to_dict(self) -> dict:
        """A JSON-able form (tuples as lists)."""
        return asdict(self)

    @classmethod
    def from_dict(cls, data: dict) -> StudyConfig:
        """The settings :meth:`to_dict` wrote."""
        tuples = ("seeds", "seed_reward_seeds", "lut_exploration", "nn_exploration")
        return cls(**{k: tuple(v) if k in tuples else v for k, v in data.items()})


@dataclass(frozen=True)
class Job:
    """One unit of a study's work."""

    name: str
    kind: str
    """``lut``, ``nn``, ``eval`` or ``baseline``."""
    seed: int = 0
    arm: str = "main"
    """``main`` or ``seed-rewards`` (LUT only)."""
    baseline: str = ""
    after: tuple[str, ...] = ()
    """Jobs that must finish first."""
    rounds: int = 0
    """Rounds the job plays (for the progress bar)."""
    priority: int = 0
    """Higher starts first among ready jobs: the rounds of the longest chain of jobs this one starts (itself
    and what waits on it), set by :func:`plan`."""


def sample_opponents() -> list[str]:
    """The sample bots the study plays against (``bots.samples.OPPONENTS``), in the order ``tankarena bots`` lists
    them."""
    from bots.samples import OPPONENTS

    return list(OPPONENTS)


def plan(config: StudyConfig) -> list[Job]:
    """The jobs of a study, with their dependencies and sizes."""
    general = len(sample_opponents()) * config.general_rounds
    checks = lambda rounds: (rounds // config.checkpoint_every + 1) * config.checkpoint_rounds  # noqa: E731
    learners = 5 if config.nn_rounds else 2  # LUT (last, best), NN pretrained, NN refined (last, best)
    jobs = []
    for seed in config.seeds:
        jobs.append(Job(f"lut-{seed}", "lut", seed, rounds=config.lut_rounds + checks(config.lut_rounds)))
        last = f"lut-{seed}"
        if config.nn_rounds:
            jobs.append(Job(f"nn-{seed}", "nn", seed, after=(last,),
                            rounds=config.nn_rounds + checks(config.nn_rounds)))
            last = f"nn-{seed}"
        jobs.append(Job(f"eval-{seed}", "eval", seed, after=(last,),
                        rounds=learners * (config.final_rounds + general)))
    for seed in config.seed_reward_seeds:
        jobs.append(Job(f"lut-seed-rewards-{seed}", "lut", seed, "seed-rewards",
                        rounds=config.seed_reward_rounds + checks(config.seed_reward_rounds)))
        jobs.append(Job(f"eval-seed-rewards-{seed}", "eval", seed, "seed-rewards",
                        after=(f"lut-seed-rewards-{seed}",), rounds=config.final_rounds + general))
    extra = config.final_rounds if config.seed_reward_seeds else 0
    for name in BASELINES:
        jobs.append(Job(f"baseline-{name}", "baseline", baseline=name, rounds=config.final_rounds + general + extra))
    return _by_longest_chain(jobs)


def _by_longest_chain(jobs: list[Job]) -> list[Job]:
    """``jobs`` with each one's priority set to the rounds of the longest chain it starts (critical-path list
    scheduling): the five tables go first, in pairs, and the short jobs fill the cores at the end, rather than
    one network refining alone on one core while the other waits."""
    waiting_on: dict[str, list[Job]] = {job.name: [] for job in jobs}
    for job in jobs:
        for name in job.after:
            waiting_on[name].append(job)
    chains: dict[str, int] = {}

    def chain(job: Job) -> int:
        if job.name not in chains:
            chains[job.name] = job.rounds + max((chain(j) for j in waiting_on[job.name]), default=0)
        return chains[job.name]

    return [replace(job, priority=chain(job)) for job in jobs]


# --- the jobs, run in worker processes ------------------------------------------------------------------------
def _paths(out: Path, job: Job) -> dict[str, Path]:
    stem = f"lut-{job.seed}" if job.arm == "main" else f"lut-seed-rewards-{job.seed}"
    return {"lut": out / f"{stem}.npz", "lut_best": out / f"{stem}.best.npz",
            "nn": out / f"nn-{job.seed}.pt", "best": out / f"nn-{job.seed}.best.pt",
            "pretrained": out / f"nn-{job.seed}.pretrained.pt", "lut_checks": out / f"{stem}.checkpoints.json",
            "nn_checks": out / f"nn-{job.seed}.checkpoints.json"}


class _Checkpoints:
    """Validation rounds at each checkpoint, kept in a JSON file so that a resumed run keeps them; the brain with
    the most validation wins so far is saved at ``best_path``."""

    def __init__(self, path: Path, best_path: Path, config: StudyConfig, pilot: PilotSettings, last: int,
                 report: Callable[[int], None]) -> None:
        self.path, self.best_path, self.config, self.pilot = path, best_path, config, pilot
        self.last, self.report = last, report
        self.rows: list[dict] = json.loads(path.read_text()) if path.is_file() else []
        self.best: dict | None = max(self.rows, key=lambda r: (r["wins"], -r["round"]), default=None)

    def __call__(self, brain: Brain) -> None:
        """Validate ``brain`` if it stands at a checkpoint (every ``checkpoint_every`` rounds, round 0 and the
        last round), and save it if it is the best so far."""
        from brains.train import evaluate

        done = brain.rounds_trained
        if done % self.config.checkpoint_every and done != self.last or any(r["round"] == done for r in self.rows):
            return
        result = evaluate(brain, self.config.opponent, self.config.checkpoint_rounds, VALIDATION_SEED,
                          pilot=self.pilot)
        if result.faults:
            raise RuntimeError(f"validation at round {done}: the engine stopped {', '.join(result.faults[:3])}")
        self.report(self.config.checkpoint_rounds)
        row = {"round": done, "wins": result.wins, "rounds": result.rounds, "reward": result.mean_reward}
        self.rows.append(row)
        self.path.write_text(json.dumps(self.rows))
        if self.best is None or row["wins"] > self.best["wins"]:
            self.best = row
            brain.save(self.best_path)


def _train_lut(job: Job, config: StudyConfig, out: Path, report: Callable[[int], None]) -> dict:
    from brains.lut import LookupTableBrain
    from brains.pilot import STUDY_LAYOUT
    from brains.train import Exploration, TrainSettings, train_lut

    paths = _paths(out, job)
    rounds = config.lut_rounds if job.arm == "main" else config.seed_reward_rounds
    pilot = _arm_pilot(job, config)
    checks = _Checkpoints(paths["lut_checks"], paths["lut_best"], config, pilot, rounds, report)
    checks(LookupTableBrain(STUDY_LAYOUT, 4))  # round 0: the all-zero table
    settings = TrainSettings(config.opponent, rounds, job.seed, Exploration(*config.lut_exploration), pilot,
                             config.max_turns, checkpoint_every=_save_every(config))
    started = time.perf_counter()
    table = train_lut(settings, paths["lut"], config.tabular(),
                      metrics=paths["lut"].with_suffix(".csv"), resume=True, on_round=lambda _row: report(1),
                      on_checkpoint=checks)
    return {"checkpoints": checks.rows, "best_round": checks.best["round"] if checks.best else 0,
            "seconds": time.perf_counter() - started, "states_visited": table.states_visited}


def _save_every(config: StudyConfig) -> int:
    """Training saves (and may be resumed) every 1,000 rounds, and at every validation checkpoint."""
    return math.gcd(1_000, config.checkpoint_every)


def _arm_pilot(job: Job, config: StudyConfig) -> PilotSettings:
    return config.pilot(None if job.arm == "main" else "seed")


def _train_nn(job: Job, config: StudyConfig, out: Path, report: Callable[[int], None]) -> dict:
    import torch

    from brains.nn import NetSettings, QNetworkBrain
    from brains.train import Exploration, TrainSettings, train_nn

    torch.set_num_threads(1)  # tiny networks: one thread is fastest, and the other core runs another job
    paths = _paths(out, job)
    checks = _Checkpoints(paths["nn_checks"], paths["best"], config, config.pilot(), config.nn_rounds, report)

    settings = TrainSettings(config.opponent, config.nn_rounds, job.seed, Exploration(*config.nn_exploration),
                             config.pilot(), config.max_turns, checkpoint_every=_save_every(config))
    net = NetSettings(discount=config.discount, replay_size=config.replay, target_sync=config.target_sync,
                      anchor=config.anchor)
    started = time.perf_counter()
    train_nn(settings, paths["lut"], paths["nn"], net, refine_learning_rate=config.refine_learning_rate,
             metrics=paths["nn"].with_suffix(".csv"), cv_table=paths["nn"].with_suffix(".cv.csv"),
             resume=True, on_round=lambda _row: report(1), on_checkpoint=checks)
    return {"checkpoints": checks.rows, "best_round": checks.best["round"] if checks.best else 0,
            "seconds": time.perf_counter() - started,
            "pretraining": QNetworkBrain.load(paths["pretrained"]).pretraining}


def _evaluate_all(brain: Brain, name: str, config: StudyConfig, pilot: PilotSettings,
                  report: Callable[[int], None], general: bool = True) -> dict:
    """Test rounds against the opponent and (``general``) against every sample bot; a random baseline's
    choices are seeded per battle, so that every battle's rounds are the same whatever ran before."""
    import numpy as np

    from brains.train import evaluate

    battles = [(config.opponent, config.final_rounds, TEST_SEED)]
    if general and config.general_rounds:
        battles += [(bot, config.general_rounds, TEST_SEED + 1 + i) for i, bot in enumerate(sample_opponents())]
    results = []
    for bot, rounds, seed in battles:
        if isinstance(brain, RandomBrain):
            brain.rng = np.random.default_rng([seed, 1])
        result = evaluate(brain, bot, rounds, seed, name=name, pilot=pilot)
        if result.faults:  # a stopped bot changes the rounds: the figures would depend on the machine
            raise RuntimeError(f"{name} against {bot}: the engine stopped {', '.join(result.faults[:3])}; "
                               "run the study again (its finished jobs are kept)")
        results.append(result)
        report(rounds)
    main = results[0]
    return {"wins": main.wins, "rounds": main.rounds, "reward": main.mean_reward, "turns": main.mean_turns,
            "general": {bot: {"wins": r.wins, "rounds": r.rounds} for (bot, _, _), r in zip(battles[1:], results[1:],
                                                                                             strict=True)}}


def _eval(job: Job, config: StudyConfig, out: Path, report: Callable[[int], None]) -> dict:
    from brains.lut import LookupTableBrain

    paths = _paths(out, job)
    pilot = _arm_pilot(job, config)
    keys = ("lut", "lut_best") if job.arm == "main" else ("lut",)  # the seed-reward arm: what its rewards taught
    results = {key: _evaluate_all(LookupTableBrain.load(paths[key]), "LUT", config, pilot, report) for key in keys}
    if job.arm == "main" and config.nn_rounds:
        from brains.nn import QNetworkBrain

        for key, path in (("nn_pretrained", paths["pretrained"]), ("nn_refined", paths["nn"]),
                          ("nn_best", paths["best"])):
            results[key] = _evaluate_all(QNetworkBrain.load(path), "NN", config, pilot, report)
    return results


def _baseline(job: Job, config: StudyConfig, out: Path, report: Callable[[int], None]) -> dict:
    brain = baseline_brain(job.baseline)
    results = {"main": _evaluate_all(brain, job.baseline, config, config.pilot(), report)}
    if config.seed_reward_seeds:  # the seed's rewards change only the reward column: the same rounds
        results["seed-rewards"] = _evaluate_all(brain, job.baseline, config, config.pilot("seed"), report,
                                                general=False)
    return results


_RUNNERS = {"lut": _train_lut, "nn": _train_nn, "eval": _eval, "baseline": _baseline}


def run_job(job: Job, config: StudyConfig, out: Path, progress: queue.Queue | None = None) -> dict:
    """Run one job (in a worker process); its result is also written to ``out/results/NAME.json``."""
    pending = [0]

    def report(rounds: int) -> None:
        pending[0] += rounds
        if progress is not None and pending[0] >= 50:
            progress.put(pending[0])
            pending[0] = 0

    result = _RUNNERS[job.kind](job, config, out, report)
    if progress is not None and pending[0]:
        progress.put(pending[0])
    path = out / "results" / f"{job.name}.json"
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(".tmp")
    tmp.write_text(json.dumps(result))
    tmp.replace(path)
    return result


# --- the scheduler ----------------------------------------------------------------------------------------------
@dataclass
class StudyRun:
    """What :func:`run_study` did."""

    config: StudyConfig
    results: dict[str, dict] = field(default_factory=dict)
    failures: dict[str, str] = field(default_factory=dict)
    seconds: float = 0.0
    """Wall time of this run (not of the jobs an earlier run finished)."""


def load_results(out: Path) -> dict[str, dict]:
    """The results of the finished jobs in a study folder."""
    folder = out / "results"
    return {p.stem: json.loads(p.read_text()) for p in sorted(folder.glob("*.json"))} if folder.is_dir() else {}


def _check_config(out: Path, config: StudyConfig) -> None:
    path = out / "study.json"
    if path.is_file():
        try:
            saved = StudyConfig.from_dict(json.loads(path.read_text()))
        except (ValueError, TypeError, KeyError) as exc:
            raise ValueError(f"{path} is not a study's settings ({exc}); use another --out") from None
        if saved != config:
            changed = [k for k, v in config.to_dict().items() if saved.to_dict().get(k) != v]
            raise ValueError(f"{out} holds a study with other settings ({', '.join(changed)}); use another --out "
                             "or the same settings to resume it")
    out.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(config.to_dict(), indent=1))


NETWORK_SETTINGS = frozenset({"nn_rounds", "nn_exploration", "refine_learning_rate", "replay", "target_sync",
                              "anchor"})
"""The settings only the network's jobs (and the tests of its seed) depend on."""


def copy_tables(source: Path, out: Path, config: StudyConfig) -> int:
    """Copy the finished table jobs (both arms) and baselines of the study in ``source`` into ``out``, whose
    study ``config`` differs from it at most in :data:`NETWORK_SETTINGS`; the number of jobs copied.

    The copies are the files training would have made (the same settings and seeds give the same tables), so
    refinement methods can be compared on the same tables without training them again. Files already in ``out``
    are kept.
    """
    import shutil

    source, out = Path(source), Path(out)
    try:
        theirs = StudyConfig.from_dict(json.loads((source / "study.json").read_text()))
    except FileNotFoundError:
        raise ValueError(f"{source} holds no study (no study.json)") from None
    except (ValueError, TypeError, KeyError) as exc:
        raise ValueError(f"{source / 'study.json'} is not a study's settings ({exc})") from None
    differ = sorted(k for k, v in config.to_dict().items()
                    if k not in NETWORK_SETTINGS and theirs.to_dict().get(k) != v)
    if differ:
        raise ValueError(f"{source} trained its tables with other settings ({', '.join(differ)}): its tables are "
                         "not this study's")
    finished = load_results(source)
    jobs = [job for job in plan(config) if job.name in finished and
            (job.kind in ("lut", "baseline") or job.kind == "eval" and job.arm != "main")]
    (out / "results").mkdir(parents=True, exist_ok=True)
    for job in jobs:
        names = [f"results/{job.name}.json"]
        if job.kind == "lut":
            names += [f"{job.name}{suffix}" for suffix in (".npz", ".best.npz", ".checkpoints.json", ".csv")]
        for name in names:
            if (source / name).is_file() and not (out / name).exists():
                shutil.copy2(source / name, out / name)
    return len(jobs)


def run_study(config: StudyConfig, out: Path, workers: int = 2,
              on_progress: Callable[[int, int], None] | None = None,
              on_failure: Callable[[str, str], None] | None = None) -> StudyRun:
    """Run (or resume) every job of ``config`` in ``out``; ``on_progress(done, total)`` as rounds are played,
    ``on_failure(job, reason)`` as soon as a job fails (the others go on)."""
    out = Path(out)
    _check_config(out, config)
    jobs = {job.name: job for job in plan(config)}
    run = StudyRun(config, load_results(out))
    load_results_before = dict(run.results)
    total = sum(job.rounds for job in jobs.values())
    done = sum(jobs[name].rounds for name in run.results if name in jobs)
    started = time.perf_counter()
    if on_progress is not None:
        on_progress(done, total)
    context = multiprocessing.get_context("spawn")
    manager = SyncManager(ctx=context)
    manager.start(die_with_parent)
    with manager, ProcessPoolExecutor(max(1, workers), mp_context=context, initializer=die_with_parent) as pool:
        progress = manager.Queue()
        running: dict[Future, Job] = {}
        waiting = [job for name, job in jobs.items() if name not in run.results]
        while waiting or running:
            ready = sorted((j for j in waiting if all(d in run.results for d in j.after)),
                           key=lambda j: -j.priority)
            blocked = [j for j in waiting if any(d in run.failures for d in j.after)]
            for job in blocked:
                run.failures[job.name] = f"not run: {', '.join(d for d in job.after if d in run.failures)} failed"
                waiting.remove(job)
            for job in ready[:max(1, workers) - len(running)]:
                running[pool.submit(run_job, job, config, out, progress)] = job
                waiting.remove(job)
            if not running:
                break
            finished, _ = wait(running, timeout=0.5, return_when=FIRST_COMPLETED)
            while True:
                try:
                    done += progress.get_nowait()
                except queue.Empty:
                    break
            for future in finished:
                job = running.pop(future)
                try:
                    run.results[job.name] = future.result()
                except Exception as exc:  # noqa: BLE001 - one failed job must not stop the others
                    run.failures[job.name] = f"{type(exc).__name__}: {exc}"
                    if on_failure is not None:
                        on_failure(job.name, run.failures[job.name])
            if on_progress is not None:
                on_progress(min(done, total), total)
    run.seconds = time.perf_counter() - started
    _log_run(out, run, workers, sorted(set(run.results) - set(load_results_before)))
    return run


def _log_run(out: Path, run: StudyRun, workers: int, jobs: list[str]) -> None:
    """Append this run's wall time to ``runs.json``: the report's timing, across resumed runs."""
    path = out / "runs.json"
    runs = json.loads(path.read_text()) if path.is_file() else []
    runs.append({"seconds": round(run.seconds, 1), "workers": workers, "jobs": jobs,
                 "failures": sorted(run.failures), "cpus": os.cpu_count()})
    path.write_text(json.dumps(runs, indent=1))


def study_seconds(out: Path) -> tuple[float, int, int] | None:
    """Wall seconds of every logged run of the study in ``out`` that did work, how many runs, and how many jobs
    they finished (None if no run was logged)."""
    path = Path(out) / "runs.json"
    if not path.is_file():
        return None
    runs = [r for r in json.loads(path.read_text()) if r["jobs"]]
    return sum(r["seconds"] for r in runs), len(runs), sum(len(r["jobs"]) for r in runs)


def default_workers() -> int:
    """Both cores here; every core a machine has, elsewhere."""
    return max(1, len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count() or 1)


