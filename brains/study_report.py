"""The study's report: ``report.md`` and its plots from a study folder (:mod:`brains.study`).

Every figure in it is computed from the folder's files: the settings (``study.json``), each job's results
(``results/*.json``), the training metrics (``*.csv``, a row per round) and the networks' cross-validation. Win
rates come with 95% Wilson intervals; differences of two win rates with Newcombe's interval (built from the two
Wilson intervals); curves across training seeds with a 95% t-interval of the seeds' mean.
"""

from __future__ import annotations

import json
import math
import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from brains.baselines import BASELINES
from brains.report import read_metrics
from brains.stats import wilson_interval
from brains.study import StudyConfig, load_results, sample_opponents, study_seconds

LEARNERS = {"lut": "LUT (last)", "lut_best": "LUT (best checkpoint)", "nn_pretrained": "NN pretrained",
            "nn_refined": "NN refined (last)", "nn_best": "NN refined (best checkpoint)"}
"""The learners of a study, by their key in an ``eval-S`` result."""

_T975 = {1: 12.706, 2: 4.303, 3: 3.182, 4: 2.776, 5: 2.571, 6: 2.447, 7: 2.365, 8: 2.306, 9: 2.262, 10: 2.228}

SEED_STUDY = {"best_nn_win_rate": 0.91, "hidden": 19, "train_rms": 0.3733, "validation_rms": 0.6536,
              "lut_rounds": 100_000, "nn_rounds": 150_000, "q_range": (-19.34, -0.12)}
"""What the seed study reports, for the side-by-side table."""


@dataclass(frozen=True)
class Rate:
    """Wins out of rounds, with the 95% Wilson interval."""

    wins: int
    rounds: int

    @property
    def value(self) -> float:
        return self.wins / self.rounds if self.rounds else math.nan

    @property
    def interval(self) -> tuple[float, float]:
        return wilson_interval(self.wins, self.rounds)

    def text(self) -> str:
        low, high = self.interval
        return f"{self.value:.1%} [{low:.1%}, {high:.1%}]"

    def short(self) -> str:
        low, high = self.interval
        return f"{100 * self.value:.0f} ({100 * low:.0f}-{100 * high:.0f})"


def difference(a: Rate, b: Rate) -> tuple[float, float, float]:
    """a - b and Newcombe's 95% interval for it (method 10: from the two Wilson intervals)."""
    (la, ua), (lb, ub) = a.interval, b.interval
    d = a.value - b.value
    return d, d - math.hypot(a.value - la, ub - b.value), d + math.hypot(ua - a.value, b.value - lb)


def _pool(rows: list[dict]) -> Rate:
    return Rate(sum(r["wins"] for r in rows), sum(r["rounds"] for r in rows))


def _band(values: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Mean over axis 0 and its 95% t-interval (no band with one seed)."""
    mean = values.mean(axis=0)
    n = values.shape[0]
    if n < 2:
        return mean, mean, mean
    half = _T975.get(n - 1, 1.96) * values.std(axis=0, ddof=1) / math.sqrt(n)
    return mean, mean - half, mean + half


def _rate_band(values: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """:func:`_band` of win rates, the band clipped to [0, 1]."""
    mean, low, high = _band(values)
    return mean, np.clip(low, 0.0, 1.0), np.clip(high, 0.0, 1.0)


def _fmt_gap(d: tuple[float, float, float]) -> str:
    return f"{100 * d[0]:+.1f} points [{100 * d[1]:+.1f}, {100 * d[2]:+.1f}]"


def _timing(out: Path) -> str:
    """How long the study took: the wall time its runs logged, and, when an earlier run left results but no log,
    the span from its settings file to its last result."""
    files = sorted((Path(out) / "results").glob("*.json"), key=lambda p: p.stat().st_mtime)
    if not files:
        return "no finished job yet"
    span = (files[-1].stat().st_mtime - (Path(out) / "study.json").stat().st_mtime) / 60
    logged = study_seconds(out)
    if logged is None:
        return f"{span:.1f} min wall (from the times of its settings file and its last result)"
    seconds, runs, jobs = logged
    text = f"{seconds / 60:.1f} min wall" + (f" over {runs} runs (resumed)" if runs > 1 else "")
    if jobs < len(files):
        text += (f"; {len(files) - jobs} of its jobs ran in an earlier run that kept no log: {span:.1f} min from "
                 "its settings file to its last result, pauses included")
    return text


def write_study_report(directory: Path, out: Path, command: str) -> Path:
    """Write ``report.md`` and its figures for the study in ``out``; returns the report's path."""
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    config = StudyConfig.from_dict(json.loads((Path(out) / "study.json").read_text()))
    results = load_results(Path(out))
    seeds = [s for s in config.seeds if f"eval-{s}" in results]
    learners = {key: [results[f"eval-{s}"][key] for s in seeds if key in results[f"eval-{s}"]] for key in LEARNERS}
    learners = {k: v for k, v in learners.items() if v}
    baselines = {name: results[f"baseline-{name}"] for name in BASELINES if f"baseline-{name}" in results}
    base_rates = {name: Rate(r["main"]["wins"], r["main"]["rounds"]) for name, r in baselines.items()}
    best_name = max(base_rates, key=lambda n: base_rates[n].value) if base_rates else None

    lines = [f"# LUT vs NN against {config.opponent}", "",
             f"Made by `{command}` in {_timing(out)} on a machine with {os.cpu_count()} cores.", ""]
    scale = (f"{len(config.seeds)} training seeds; per seed the LUT trains {config.lut_rounds:,} rounds and the "
             f"NN refines {config.nn_rounds:,} rounds")
    if (config.lut_rounds, config.nn_rounds) != (SEED_STUDY["lut_rounds"], SEED_STUDY["nn_rounds"]):
        scale += (f" (**not the seed study's scale**: it trained the LUT {SEED_STUDY['lut_rounds']:,} rounds and "
                  f"refined the NN about {SEED_STUDY['nn_rounds']:,})")
    lines += [f"Scale: {scale}. Gun: {config.pilot().fire.describe()}. Rewards: `{config.rewards}`. "
              f"Every win rate is greedy play (no exploration, no learning) on test battles no learner trained "
              f"or was selected on: {config.final_rounds:,} rounds per trained seed against {config.opponent}, "
              f"pooled over the seeds, with its 95% Wilson interval.", ""]
    if len(seeds) < len(config.seeds):
        lines += [f"Only {len(seeds)} of {len(config.seeds)} seeds have finished; the figures cover those.", ""]

    # --- headline ------------------------------------------------------------------------------------------
    lines += ["## Headline", ""]
    if best_name is not None:
        lines += [f"Best baseline: **{best_name}**, {base_rates[best_name].text()}.", ""]
    lines += ["| learner | greedy win rate [95% CI] | per seed | gap to the best baseline [95% CI] | mean reward |",
              "|---|---|---|---|---:|"]
    pooled = {}
    for key, rows in learners.items():
        rate = pooled[key] = _pool(rows)
        per_seed = ", ".join(f"{r['wins'] / r['rounds']:.0%}" for r in rows)
        gap = _fmt_gap(difference(rate, base_rates[best_name])) if best_name else "-"
        reward = np.mean([r["reward"] for r in rows])
        lines.append(f"| {LEARNERS[key]} | {rate.text()} | {per_seed} | {gap} | {reward:+.1f} |")
    lines.append("")
    verdicts = []
    if best_name is not None:
        for key, rate in pooled.items():
            d = difference(rate, base_rates[best_name])
            word = "beats" if d[1] > 0 else "loses to" if d[2] < 0 else "does not separate from"
            verdicts.append(f"- {LEARNERS[key]} {word} the best baseline ({best_name}): {_fmt_gap(d)}.")
    for nn_key, lut_key in (("nn_refined", "lut"), ("nn_best", "lut_best")):
        if nn_key in pooled and lut_key in pooled:
            d = difference(pooled[nn_key], pooled[lut_key])
            word = "beats" if d[1] > 0 else "loses to" if d[2] < 0 else "does not separate from"
            verdicts.append(f"- {LEARNERS[nn_key]} {word} {LEARNERS[lut_key]}: {_fmt_gap(d)}.")
    if "nn_pretrained" in pooled and "nn_refined" in pooled:
        d = difference(pooled["nn_refined"], pooled["nn_pretrained"])
        verdicts.append(f"- Online refinement, last network against the pretrained one: {_fmt_gap(d)}.")
    if "nn_pretrained" in learners and "nn_best" in learners:
        pairs = list(zip(learners["nn_pretrained"], learners["nn_best"], strict=True))
        kept = sum(best["wins"] >= pre["wins"] for pre, best in pairs)
        verdicts.append(f"- The best checkpoint (chosen on validation rounds; the pretrained network is checkpoint 0) "
                        f"wins at least as many test rounds as the pretrained network in {kept} of {len(pairs)} "
                        "seeds.")
    lines += verdicts + [""]

    # --- baselines -----------------------------------------------------------------------------------------
    lines += ["## Baselines", "",
              "Policies that learned nothing, flown by the same robot (gun, radar, held turns) on the same test "
              "battles.", "",
              f"| baseline | greedy win rate [95% CI] | mean reward (`{config.rewards}`) | mean reward (`seed`) |",
              "|---|---|---:|---:|"]
    for name, r in baselines.items():
        seed_reward = r.get("seed-rewards", {}).get("reward")
        lines.append(f"| {name} | {base_rates[name].text()} | {r['main']['reward']:+.1f} | "
                     + (f"{seed_reward:+.1f} |" if seed_reward is not None else "- |"))
    lines.append("")

    # --- what the seed's rewards teach ---------------------------------------------------------------------
    seed_arm = [results[f"eval-seed-rewards-{s}"]["lut"] for s in config.seed_reward_seeds
                if f"eval-seed-rewards-{s}" in results]  # the last table: the reward-optimal policy it learned
    if seed_arm:
        rate = _pool(seed_arm)
        reward = float(np.mean([r["reward"] for r in seed_arm]))
        lines += ["## What the seed's rewards teach", "",
                  f"{len(seed_arm)} LUTs trained {config.seed_reward_rounds:,} rounds each with the seed's rewards "
                  "(+3 bullet hit, -3 hit by a bullet, -2 hit by a robot, -2 hit a wall, +-10 at the end) win "
                  f"{rate.text()} and earn {reward:+.1f} per round under those rewards.", ""]
        for name, r in baselines.items():
            other = base_rates[name]
            seed_reward = r.get("seed-rewards", {}).get("reward")
            if seed_reward is None or other.value <= rate.value:
                continue
            d = difference(other, rate)
            lines.append(f"- Always `{name}` wins {other.text()} ({_fmt_gap(d)} more) but earns {seed_reward:+.1f}"
                         + (" per round: less reward for more wins, so a learner maximising the seed's rewards "
                            "is pushed away from it." if seed_reward < reward else " per round."))
        lines += ["", f"The main arm's `{config.rewards}` option pays what wins instead (see the settings).", ""]

    # --- settings ------------------------------------------------------------------------------------------
    lines += ["## Settings", "", *settings_table(config), ""]

    # --- curves --------------------------------------------------------------------------------------------
    figures = _plots(directory, out, config, results, base_rates, best_name)
    if figures:
        lines += ["## Learning curves", ""]
        for title, name, note in figures:
            lines += [f"### {title}", "", note, "", f"![{title}]({name})", ""]

    # --- generalisation ------------------------------------------------------------------------------------
    columns = [(LEARNERS[k], [r["general"] for r in rows]) for k, rows in learners.items()]
    columns += [(name, [r["main"]["general"]]) for name, r in baselines.items()]
    bots = [b for b in sample_opponents() if any(b in g for _, gs in columns for g in gs)]
    if bots:
        lines += ["## Against every sample bot", "",
                  f"Trained against {config.opponent} only; {config.general_rounds} greedy rounds per bot per trained "
                  "seed (pooled), each baseline the same rounds once. Win rate in %, 95% Wilson interval in "
                  "brackets.", "",
                  "| bot | " + " | ".join(name for name, _ in columns) + " |",
                  "|---|" + "---|" * len(columns)]
        for bot in bots:
            cells = [_pool([g[bot] for g in gs if bot in g]).short() for _, gs in columns]
            lines.append(f"| {bot} | " + " | ".join(cells) + " |")
        lines.append("")

    # --- the seed's figures beside ours --------------------------------------------------------------------
    lines += ["## The seed study's figures beside ours", "", *seed_table(config, results, out, pooled), ""]
    path = directory / "report.md"
    path.write_text("\n".join(lines))
    return path


def settings_table(config: StudyConfig) -> list[str]:
    """Every setting of the study robot and its learners, with the seed study's value where it gives one."""
    pilot = config.pilot()
    r = pilot.rewards
    events = (f"+{r.bullet_hit:g} bullet hit, {r.hit_by_bullet:g} hit by a bullet, {r.hit_robot:g} hit by a "
              f"robot, {r.hit_wall:g} hit a wall")
    rewards = {"winning": f"{pilot.energy_reward:g} per point of energy gained on the enemy (`winning`)",
               "seed": f"{events} (`seed`)"}.get(config.rewards, events)
    lut_eps, nn_eps = config.lut_exploration, config.nn_exploration
    rows = [
        ("opponent", config.opponent, "SpinBot with wall smoothing"),
        ("state", "x 8 levels, y 6, distance 4 (0-1000 px), absolute bearing 4: 768 states", "the same"),
        ("actions", "circle clockwise, circle anticlockwise, towards, away", "the same"),
        ("turns per action", str(config.turns_per_action), "not given"),
        ("radar", "locked on the enemy (twice the offset every turn)", "not given"),
        ("gun", pilot.fire.describe(), "not given (SpinBot's: fire on scan)"),
        ("rewards", rewards, "+3 bullet hit, -3 hit by a bullet, -2 hit by a robot, -2 hit a wall"),
        ("terminal reward", f"{r.win:+g} win, {r.death:+g} death", "none given"),
        ("LUT learning", f"Q-learning, {_lut_step(config)}, gamma {config.discount:g}",
         "Q-learning; alpha and gamma not given"),
        ("LUT exploration", f"epsilon {lut_eps[0]:g} -> {lut_eps[1]:g} linearly over the first {lut_eps[2]:.0%} "
                            "of the rounds", "90% exploration"),
        ("LUT rounds per seed", f"{config.lut_rounds:,}", "100,000"),
        ("NN", "one hidden layer, bipolar sigmoid, one-hot action inputs, hidden size, step and momentum by "
               "2-fold cross-validation on the table", "the same, with the action as one input 1..4; 19 hidden, "
                                                       "step 0.00001, momentum 0.9"),
        ("NN refinement", f"Q-learning, step {config.refine_learning_rate:g}, replay {config.replay:,}, batch 32, "
                          f"target network synced every {config.target_sync} updates, gamma {config.discount:g}"
                          + (f", pulled towards the pretrained weights (L2-SP, {config.anchor:g})" if config.anchor
                             else ""),
         "online Q-learning, one update per transition"),
        ("NN exploration", f"epsilon {nn_eps[0]:g} -> {nn_eps[1]:g} over the first {nn_eps[2]:.0%}", "not given"),
        ("NN rounds per seed", f"{config.nn_rounds:,}", "about 150,000 (where it converged)"),
        ("training rounds", f"no victory lap; cut off after {config.max_turns:,} turns", "not given"),
        ("checkpoints", f"every {config.checkpoint_every:,} rounds, {config.checkpoint_rounds} greedy validation "
                        "rounds", "win rate per 50 or 100 training rounds"),
        ("training seeds", ", ".join(str(s) for s in config.seeds), "one run"),
    ]
    return ["| setting | tankarena | seed study |", "|---|---|---|", *(f"| {a} | {b} | {c} |" for a, b, c in rows)]


def _lut_step(config: StudyConfig) -> str:
    """The LUT's step-size rule in words."""
    if not config.lut_step_exponent:
        return f"alpha {config.learning_rate:g} (1/n for a cell's first updates)"
    return (f"step {config.learning_rate:g} / n^{config.lut_step_exponent:g} on a cell's n-th update "
            "(at least 1/n)")


def seed_table(config: StudyConfig, results: dict, out: Path, pooled: dict) -> list[str]:
    """The seed's reported figures next to ours."""
    nn = [results[f"nn-{s}"] for s in config.seeds if f"nn-{s}" in results]
    chosen = [r["pretraining"].get("chosen", {}) for r in nn if r.get("pretraining")]
    rows = [("LUT training rounds", "100,000 at 90% exploration", f"{config.lut_rounds:,} per seed, "
             f"epsilon {config.lut_exploration[0]:g} -> {config.lut_exploration[1]:g}")]
    if chosen:
        rows += [("hidden neurons chosen by cross-validation", "19",
                  ", ".join(str(c.get("hidden")) for c in chosen)),
                 ("training / validation RMS", "0.3733 / 0.6536",
                  ", ".join(f"{c['train_rms']:.2f} / {c['validation_rms']:.2f}" for c in chosen))]
    table = Path(out) / f"lut-{config.seeds[0]}.npz"
    if table.is_file():
        from brains.lut import LookupTableBrain

        lut = LookupTableBrain.load(table)
        q = lut.q[lut.visits > 0]
        if q.size:
            rows.append(("LUT Q-values (visited cells)", "-19.34 to -0.12", f"{q.min():.2f} to {q.max():.2f}"))
    best = pooled.get("nn_best") or pooled.get("nn_refined")
    if best is not None:
        rows.append(("best NN win rate against the opponent", "91%", f"{best.text()} (test rounds)"))
    rows.append(("NN refinement rounds", "about 150,000", f"{config.nn_rounds:,} per seed"))
    return ["| | seed study | tankarena |", "|---|---|---|", *(f"| {a} | {b} | {c} |" for a, b, c in rows)]


def _plots(directory: Path, out: Path, config: StudyConfig, results: dict, base_rates: dict,
           best_name: str | None) -> list[tuple[str, str, str]]:
    """Draw the figures; (title, file, caption) of each."""
    import matplotlib

    matplotlib.use("Agg")
    from matplotlib import pyplot as plt

    figures: list[tuple[str, str, str]] = []
    out = Path(out)

    def save(fig, name: str, title: str, note: str) -> None:  # noqa: ANN001 - matplotlib Figure
        fig.tight_layout()
        fig.savefig(directory / name, dpi=110)
        plt.close(fig)
        figures.append((title, name, note))

    # greedy validation win rate at checkpoints, mean over seeds with a 95% t-band
    panels = [("LUT", "lut"), ("NN (round 0: pretrained)", "nn")] if config.nn_rounds else [("LUT", "lut")]
    fig, axes = plt.subplots(1, len(panels), figsize=(6 * len(panels), 4), squeeze=False)
    drawn = False
    for ax, (label, kind) in zip(axes[0], panels, strict=True):
        runs = [results[f"{kind}-{s}"]["checkpoints"] for s in config.seeds if f"{kind}-{s}" in results]
        rounds = sorted({row["round"] for run in runs for row in run})
        complete = [run for run in runs if {row["round"] for row in run} >= set(rounds)]
        if not complete:
            continue
        table = np.array([[next(r["wins"] / r["rounds"] for r in run if r["round"] == x) for x in rounds]
                          for run in complete])
        mean, low, high = _rate_band(table)
        ax.plot(rounds, mean, marker=".", label=f"{label}, mean of {len(complete)} seeds")
        ax.fill_between(rounds, low, high, alpha=0.25, label="95% interval of the mean")
        for name, style in ((best_name, "--"), ("zero", ":")):
            if name in base_rates:
                ax.axhline(base_rates[name].value, linestyle=style, color="grey", label=f"baseline: {name}")
        ax.set_xlabel("training rounds")
        ax.set_ylabel("greedy win rate")
        ax.set_ylim(0, 1.02)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
        ax.set_title(label)
        drawn = True
    if drawn:
        save(fig, "win_rate.png", "Greedy win rate during training",
             f"Each point: {config.checkpoint_rounds} greedy validation rounds per seed against {config.opponent} "
             "(no exploration, no learning); the band is the 95% t-interval of the seeds' mean; the baselines' "
             "lines are their test win rates.")
    else:
        plt.close(fig)

    metrics = {kind: [read_metrics(out / f"{kind}-{s}.csv") for s in config.seeds]
               for kind in (("lut", "nn") if config.nn_rounds else ("lut",))}
    metrics = {k: [m for m in v if m] for k, v in metrics.items()}
    if any(metrics.values()):
        fig, ax = plt.subplots(figsize=(7, 4))
        for kind, runs in metrics.items():
            if runs:
                n = min(len(m["reward"]) for m in runs)
                cumulative = np.array([np.cumsum(m["reward"][:n]) for m in runs])
                mean, low, high = _band(cumulative)
                x = np.arange(1, n + 1)
                ax.plot(x, mean, label=f"{kind.upper()}, mean of {len(runs)} seeds")
                ax.fill_between(x, low, high, alpha=0.25)
        ax.set_xlabel("training round")
        ax.set_ylabel("cumulative reward")
        ax.grid(alpha=0.3)
        ax.legend()
        save(fig, "cumulative_reward.png", "Cumulative reward while training",
             "The seed's plot: reward summed over the training rounds (exploring and learning), mean of the seeds "
             "with the 95% t-interval.")

        fig, ax = plt.subplots(figsize=(7, 4))
        block = 100
        for kind, runs in metrics.items():
            if runs:
                n = min(len(m["won"]) for m in runs) // block * block
                if n:
                    rates = np.array([m["won"][:n].reshape(-1, block).mean(axis=1) for m in runs])
                    mean, low, high = _rate_band(rates)
                    x = np.arange(1, n // block + 1) * block
                    ax.plot(x, mean, label=f"{kind.upper()}, mean of {len(runs)} seeds")
                    ax.fill_between(x, low, high, alpha=0.25)
        ax.set_xlabel("training round")
        ax.set_ylabel(f"win rate per {block} rounds")
        ax.set_ylim(0, 1.02)
        ax.grid(alpha=0.3)
        ax.legend()
        save(fig, "training_win_rate.png", f"Win rate per {block} training rounds",
             "The seed's win-rate plot: measured while exploring and learning, so it lags the greedy curves.")

        from brains.train import DEFAULT_PAIR

        fig, ax = plt.subplots(figsize=(7, 4))
        counts = []
        for kind, runs in metrics.items():
            if runs:
                pair = runs[0]["pair_td"]
                seen = ~np.isnan(pair)
                counts.append(f"{kind.upper()}: updated in {int(seen.sum()):,} of {len(pair):,} rounds")
                ax.plot(np.flatnonzero(seen), pair[seen], linestyle="none", marker=".", markersize=2, alpha=0.3,
                        label=f"{kind.upper()} (seed {config.seeds[0]}), mean per round")
                if seen.sum() > 50:
                    window = max(int(seen.sum()) // 50, 5)
                    smooth = np.convolve(pair[seen], np.ones(window) / window, mode="valid")
                    ax.plot(np.flatnonzero(seen)[window - 1:], smooth, linewidth=1.5,
                            label=f"{kind.upper()}, running mean of {window}")
        ax.axhline(0.0, color="black", linewidth=0.8)
        ax.set_xlabel("training round")
        ax.set_ylabel("e(s) = target - Q(s, a)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
        state, action = DEFAULT_PAIR
        save(fig, "td_error.png", "TD error e(s) of one often-visited state-action pair",
             f"The pair: table row {state} (mid-field, the enemy within 250 px to the south-west), action "
             f"{action} (circle anticlockwise); {'; '.join(counts)}.")

    nn = results.get(f"nn-{config.seeds[0]}", {}).get("pretraining", {})
    if nn.get("rows") and nn.get("chosen"):
        chosen = nn["chosen"]
        fig, ax = plt.subplots(figsize=(7, 4))
        same = sorted((r for r in nn["rows"] if r["learning_rate"] == chosen["learning_rate"]
                       and r["momentum"] == chosen["momentum"]), key=lambda r: r["hidden"])
        ax.plot([r["hidden"] for r in same], [r["train_rms"] for r in same], marker="o", label="training RMS")
        ax.plot([r["hidden"] for r in same], [r["validation_rms"] for r in same], marker="s", label="validation RMS")
        ax.axvline(chosen["hidden"], color="black", linewidth=0.8)
        ax.set_xlabel("hidden neurons")
        ax.set_ylabel("RMS error")
        ax.grid(alpha=0.3)
        ax.legend()
        save(fig, "cv_rms.png", "Cross-validation: RMS against hidden neurons",
             f"Seed {config.seeds[0]}'s table, 2 folds, step {chosen['learning_rate']:g} and momentum "
             f"{chosen['momentum']:g} (the chosen ones); the line marks the chosen {chosen['hidden']} neurons.")
    return figures
