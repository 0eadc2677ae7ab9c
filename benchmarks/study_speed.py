"""Rounds per CPU-second of the study's three kinds of work, and the whole study's time projected from them.

    python benchmarks/study_speed.py [--lut-rounds 1000] [--nn-rounds 600] [--eval-rounds 600] [--general-rounds 20]

Plays, in this process and with the study's settings (``brains.study.StudyConfig``: head-on gun, ``winning``
rewards, 10 turns per action, no victory lap, SmoothSpinBot):

- **LUT training**: a new table trained ``--lut-rounds`` rounds, its epsilon falling 0.9 -> 0.05 over them (the
  whole schedule of a 100,000-round run, compressed);
- **NN refinement**: a network pretrained on that table (one cross-validated setting) refined online
  ``--nn-rounds`` rounds with the study's replay, target network and step size;
- **greedy evaluation**: that table playing ``--eval-rounds`` greedy rounds against SmoothSpinBot (validation
  checkpoints and test rounds), and ``--general-rounds`` against every sample bot (the generalisation table).

Each is timed by the CPU time of this process (``time.process_time``), not wall time: on a shared machine the
wall time measures the neighbours. It prints rounds and turns per CPU-second, a fingerprint of what each job
produced (the same seed must give the same fingerprint, however fast), and the full study's CPU time and its
wall time on 2 idle cores, scheduled as ``brains.study.run_study`` schedules its jobs.
"""

from __future__ import annotations

import argparse
import hashlib
import heapq
import tempfile
import time
from pathlib import Path

import numpy as np


def _digest(*arrays: np.ndarray) -> str:
    h = hashlib.sha256()
    for a in arrays:
        h.update(np.ascontiguousarray(a).tobytes())
    return h.hexdigest()[:16]


def _timed(work):  # noqa: ANN001, ANN202 - a thunk and what it returns
    started = time.process_time()
    result = work()
    return result, time.process_time() - started


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--lut-rounds", type=int, default=1000)
    parser.add_argument("--nn-rounds", type=int, default=600)
    parser.add_argument("--eval-rounds", type=int, default=600)
    parser.add_argument("--general-rounds", type=int, default=20)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--workers", type=int, default=2)
    args = parser.parse_args()

    import torch

    from arena import _compiled
    from brains.nn import NetSettings
    from brains.pretrain import PretrainSettings, cross_validate
    from brains.study import StudyConfig, sample_opponents
    from brains.train import Exploration, TrainSettings, evaluate, train_lut, train_online

    torch.set_num_threads(1)  # as the study's workers
    config = StudyConfig()
    pilot = config.pilot()
    print(f"compiled modules: {', '.join(_compiled.compiled_modules()) or 'none (pure Python)'}")
    rates: dict[str, float] = {}
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp)
        rounds: list[dict] = []
        settings = TrainSettings(config.opponent, args.lut_rounds, args.seed, Exploration(*config.lut_exploration),
                                 pilot, config.max_turns, checkpoint_every=args.lut_rounds)
        table, cpu = _timed(lambda: train_lut(settings, out / "lut.npz", config.tabular(),
                                              on_round=rounds.append))
        turns = sum(r["turns"] for r in rounds)
        rows.append(("LUT training", args.lut_rounds, turns, cpu, _digest(table.q, table.visits)))

        net = NetSettings(discount=config.discount, replay_size=config.replay, target_sync=config.target_sync)
        small_grid = PretrainSettings(hidden_sizes=(19,), learning_rates=(0.03,), momenta=(0.9,), epochs=60)
        brain, _ = cross_validate(table, net, small_grid)
        brain.optimizer.param_groups[0]["lr"] = config.refine_learning_rate
        from dataclasses import replace

        brain.settings = replace(brain.settings, learning_rate=config.refine_learning_rate)
        brain.training = {"pilot": pilot.to_dict()}
        rounds.clear()
        settings = TrainSettings(config.opponent, args.nn_rounds, args.seed, Exploration(*config.nn_exploration),
                                 pilot, config.max_turns, checkpoint_every=args.nn_rounds)
        brain, cpu = _timed(lambda: train_online(brain, settings, out / "nn.pt", on_round=rounds.append))
        turns = sum(r["turns"] for r in rounds)
        rows.append(("NN refinement", args.nn_rounds, turns, cpu, _digest(*brain.twin.weights, *brain.twin.biases)))

        result, cpu = _timed(lambda: evaluate(table, config.opponent, args.eval_rounds, 7_000_001, pilot=pilot))
        rows.append(("greedy evaluation", args.eval_rounds, round(result.mean_turns * args.eval_rounds), cpu,
                     f"{result.wins} wins, reward {result.mean_reward:.6f}"))

        results = []
        started = time.process_time()
        for i, bot in enumerate(sample_opponents()):
            results.append(evaluate(table, bot, args.general_rounds, 9_000_002 + i, pilot=pilot))
        cpu = time.process_time() - started
        general_rounds = args.general_rounds * len(results)
        general_turns = round(sum(r.mean_turns * r.rounds for r in results))
        fingerprint = hashlib.sha256(repr([(r.wins, round(r.mean_reward, 9), r.mean_turns)
                                           for r in results]).encode()).hexdigest()[:16]
        rows.append(("evaluation vs every sample bot", general_rounds, general_turns, cpu, fingerprint))

    print(f"\n{'job':32} {'rounds':>7} {'turns/round':>11} {'rounds/CPU-s':>12} {'turns/CPU-s':>11}  fingerprint")
    for name, n, turns, cpu, fingerprint in rows:
        rates[name] = n / cpu
        print(f"{name:32} {n:7d} {turns / n:11.1f} {n / cpu:12.1f} {turns / cpu:11.0f}  {fingerprint}")
    project(config, rates, args.workers)


def project(config, rates: dict[str, float], workers: int) -> None:  # noqa: ANN001 - StudyConfig
    """The full study's CPU and wall time from the measured rates (pretraining and plotting not counted)."""
    from brains.study import plan, sample_opponents

    general = len(sample_opponents()) * config.general_rounds
    greedy, spread = rates["greedy evaluation"], rates["evaluation vs every sample bot"]
    seconds: dict[str, float] = {}
    for job in plan(config):
        checks = lambda n: (n // config.checkpoint_every + 1) * config.checkpoint_rounds  # noqa: E731
        if job.kind == "lut":
            n = config.lut_rounds if job.arm == "main" else config.seed_reward_rounds
            seconds[job.name] = n / rates["LUT training"] + checks(n) / greedy
        elif job.kind == "nn":
            seconds[job.name] = config.nn_rounds / rates["NN refinement"] + checks(config.nn_rounds) / greedy
        else:
            opponent_rounds = job.rounds - (job.rounds // (config.final_rounds + general)) * general
            seconds[job.name] = opponent_rounds / greedy + (job.rounds - opponent_rounds) / spread
    wall = _schedule(plan(config), seconds, workers)
    total = sum(seconds.values())
    print(f"\nfull study ({sum(j.rounds for j in plan(config)):,} rounds): {total / 60:.1f} CPU-min; "
          f"{wall / 60:.1f} min wall on {workers} idle cores as run_study schedules it (target: under 30)")


def _schedule(jobs, seconds: dict[str, float], workers: int) -> float:  # noqa: ANN001 - list[Job]
    """Finish time of ``jobs`` on ``workers`` cores, started as ``run_study`` starts them."""
    done: set[str] = set()
    waiting = list(jobs)
    running: list[tuple[float, str]] = []
    now = 0.0
    while waiting or running:
        ready = sorted((j for j in waiting if all(d in done for d in j.after)), key=lambda j: -j.priority)
        for job in ready[:workers - len(running)]:
            heapq.heappush(running, (now + seconds[job.name], job.name))
            waiting.remove(job)
        now, name = heapq.heappop(running)
        done.add(name)
    return now


if __name__ == "__main__":
    main()
