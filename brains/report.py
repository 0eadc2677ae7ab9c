"""The study's report: ``report.md`` with the comparison table and the study's plots (matplotlib, lazily).

Plots, from the training metrics files (one row per round, ``brains.train.METRIC_FIELDS``) and the network's
cross-validation rows: cumulative reward per round, win rate and mean reward per 100 rounds, the TD error
e(s) of the tracked state-action pair over training, and the training/validation RMS against hidden units.
"""

from __future__ import annotations

import csv
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

BLOCK = 100
"""Rounds per point of the per-block plots."""


@dataclass(frozen=True, slots=True)
class ComparisonRow:
    """One learner's greedy evaluation, as the report prints it."""

    label: str
    spec: str
    rounds: int
    wins: int
    interval: tuple[float, float]
    """95% Wilson interval of the win rate."""
    mean_reward: float
    mean_turns: float
    rounds_per_second: float
    gun: str = ""
    """The gun it played with (``FireRule.describe()``)."""


@dataclass(frozen=True, slots=True)
class LearnerHistory:
    """What a learner's files say about its training."""

    label: str
    metrics: dict[str, np.ndarray] = field(default_factory=dict)
    """Metrics columns (empty when the file is missing)."""
    cv_rows: list[dict] = field(default_factory=list)
    """Cross-validation rows (networks only)."""
    chosen: dict | None = None
    """The chosen cross-validation setting (networks only)."""


def read_metrics(path: Path) -> dict[str, np.ndarray]:
    """A metrics CSV as float columns (empty cells are NaN); an empty dict if there is no such file."""
    if not path.is_file():
        return {}
    with path.open(newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        return {}
    return {key: np.array([float(r[key]) if r[key] != "" else np.nan for r in rows]) for key in rows[0]}


def _blocks(values: np.ndarray, size: int = BLOCK) -> tuple[np.ndarray, np.ndarray]:
    """Block means (and the round at each block's end) of a per-round series."""
    count = len(values) // size
    if count == 0:
        return np.array([len(values)]), np.array([np.mean(values)]) if len(values) else np.array([])
    means = values[:count * size].reshape(count, size).mean(axis=1)
    return (np.arange(1, count + 1) * size), means


def _plots(histories: Sequence[LearnerHistory], directory: Path) -> list[tuple[str, str]]:
    """Draw the study's figures; (title, file name) of each one drawn."""
    import matplotlib

    matplotlib.use("Agg")
    from matplotlib import pyplot as plt

    drawn: list[tuple[str, str]] = []
    trained = [h for h in histories if h.metrics]

    def figure(name: str, title: str, ylabel: str, draw, xlabel: str = "training round") -> None:  # noqa: ANN001
        fig, ax = plt.subplots(figsize=(7, 4))
        draw(ax)
        ax.set_title(title)
        ax.set_xlabel(xlabel)
        ax.set_ylabel(ylabel)
        ax.grid(alpha=0.3)
        if ax.get_legend_handles_labels()[0]:
            ax.legend()
        fig.tight_layout()
        fig.savefig(directory / name, dpi=110)
        plt.close(fig)
        drawn.append((title, name))

    if trained:
        figure("cumulative_reward.png", "Cumulative reward per round", "cumulative reward",
               lambda ax: [ax.plot(np.arange(1, len(h.metrics["reward"]) + 1), np.cumsum(h.metrics["reward"]),
                                   label=h.label) for h in trained])
        def win_rate(ax) -> None:  # noqa: ANN001 - matplotlib Axes
            from brains.stats import wilson_interval

            for h in trained:
                x, rates = _blocks(h.metrics["won"])
                line = ax.plot(x, rates, marker=".", label=h.label)[0]
                size = min(BLOCK, len(h.metrics["won"]))
                bands = np.array([wilson_interval(round(r * size), size) for r in rates])
                ax.fill_between(x, bands[:, 0], bands[:, 1], color=line.get_color(), alpha=0.2)
            ax.set_ylim(0, 1.02)

        figure("win_rate.png", f"Win rate per {BLOCK} training rounds (exploring and learning; 95% Wilson bands)",
               "win rate", win_rate)
        figure("reward_per_block.png", f"Mean reward per round, per {BLOCK} rounds", "mean reward",
               lambda ax: [ax.plot(*_blocks(h.metrics["reward"]), marker=".", label=h.label)
                           for h in trained])

        def td(ax) -> None:  # noqa: ANN001 - matplotlib Axes
            for h in trained:
                pair = h.metrics.get("pair_td", np.array([]))
                seen = ~np.isnan(pair)
                ax.plot(np.flatnonzero(seen), pair[seen], marker=".", linewidth=0.6, markersize=3,
                        label=h.label)
            ax.axhline(0.0, color="black", linewidth=0.8)

        figure("td_error.png", "TD error e(s) of the tracked state-action pair", "e(s) (mean per round)", td)

    cv = [h for h in histories if h.cv_rows and h.chosen]
    for h in cv:
        chosen = h.chosen
        assert chosen is not None

        def rms(ax, h: LearnerHistory = h, chosen: dict = chosen) -> None:  # noqa: ANN001 - matplotlib Axes
            same = sorted((r for r in h.cv_rows if r["learning_rate"] == chosen["learning_rate"]
                           and r["momentum"] == chosen["momentum"]), key=lambda r: r["hidden"])
            hidden = [r["hidden"] for r in same]
            ax.plot(hidden, [r["train_rms"] for r in same], marker="o", label="training RMS")
            ax.plot(hidden, [r["validation_rms"] for r in same], marker="s", label="validation RMS")
            best = {}
            for r in h.cv_rows:
                best[r["hidden"]] = min(best.get(r["hidden"], np.inf), r["validation_rms"])
            ax.plot(sorted(best), [best[k] for k in sorted(best)], linestyle="--", color="grey",
                    label="best validation RMS over step sizes and momenta")
            ax.axvline(chosen["hidden"], color="black", linewidth=0.8)

        fig_title = (f"{h.label}: RMS vs hidden neurons (step size {chosen['learning_rate']:g}, "
                     f"momentum {chosen['momentum']:g})")
        slug = "".join(c if c.isalnum() else "_" for c in h.label)
        figure(f"cv_rms_{slug}.png", fig_title, "RMS error", rms, xlabel="hidden neurons")
    return drawn


def write_report(directory: Path, title: str, rows: Sequence[ComparisonRow],
                 histories: Sequence[LearnerHistory], command: str, notes: Sequence[str] = ()) -> Path:
    """Write ``report.md`` and its figures into ``directory``; returns the report's path."""
    directory.mkdir(parents=True, exist_ok=True)
    lines = [f"# {title}", "", f"Made by `{command}`.", "", "## Greedy evaluation", "",
             "| bot | spec | gun | rounds | wins | win rate | 95% Wilson interval | mean reward | mean turns |",
             "|---|---|---|---:|---:|---:|---|---:|---:|"]
    for r in rows:
        low, high = r.interval
        lines.append(f"| {r.label} | `{r.spec}` | {r.gun} | {r.rounds} | {r.wins} | {r.wins / r.rounds:.1%} | "
                     f"[{low:.1%}, {high:.1%}] | {r.mean_reward:.1f} | {r.mean_turns:.0f} |")
    lines += ["", *notes, ""] if notes else [""]
    for h in histories:
        if h.chosen:
            c = h.chosen
            lines += [f"Cross-validation of {h.label}: {len(h.cv_rows)} settings; chosen {c['hidden']} "
                      f"hidden neurons, step size {c['learning_rate']:g}, momentum {c['momentum']:g}: "
                      f"training RMS {c['train_rms']:.3f}, validation RMS {c['validation_rms']:.3f}.", ""]
    figures = _plots(histories, directory)
    if figures:
        lines += ["## Training", ""]
        for fig_title, name in figures:
            lines += [f"### {fig_title}", "", f"![{fig_title}]({name})", ""]
    for h in histories:
        if h.cv_rows:
            lines += [f"## Cross-validation of {h.label}", "",
                      "| hidden | step size | momentum | training RMS | validation RMS |",
                      "|---:|---:|---:|---:|---:|"]
            for r in sorted(h.cv_rows, key=lambda r: (r["hidden"], r["learning_rate"], r["momentum"])):
                mark = " **(chosen)**" if r == h.chosen else ""
                lines.append(f"| {r['hidden']}{mark} | {r['learning_rate']:g} | {r['momentum']:g} | "
                             f"{r['train_rms']:.4f} | {r['validation_rms']:.4f} |")
            lines.append("")
    path = directory / "report.md"
    path.write_text("\n".join(lines))
    return path
