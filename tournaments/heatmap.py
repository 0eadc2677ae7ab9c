"""The pairing matrix as a heatmap PNG (matplotlib, from the ``report`` extra, loaded only here)."""

from __future__ import annotations

import io
from pathlib import Path

from tournaments.store import write_atomically
from tournaments.summary import Summary

HEATMAP_FILE = "pairings.png"


def draw_heatmap(summary: Summary, path: Path) -> Path | None:
    """Draw the row bot's score share against each column bot; None when matplotlib is not installed."""
    try:
        from matplotlib.figure import Figure
    except ImportError:
        return None
    import numpy as np

    order = [row.bot for row in summary.rows]
    values = np.full((len(order), len(order)), np.nan)
    for i, bot in enumerate(order):
        for j, opponent in enumerate(order):
            cell = summary.cell(bot, opponent)
            if cell is not None:
                values[i, j] = cell.percent
    size = max(4.0, 0.6 * len(order) + 2.5)
    figure = Figure(figsize=(size + 1.5, size))
    axes = figure.subplots()
    image = axes.imshow(values, cmap="RdYlGn", vmin=0, vmax=100)
    names = summary.config.labels
    labels = [f"{i + 1}. {names[bot]}" for i, bot in enumerate(order)]
    axes.set_xticks(range(len(order)), [str(i + 1) for i in range(len(order))])
    axes.set_yticks(range(len(order)), labels)
    axes.set_xlabel("opponent")
    for i in range(len(order)):
        for j in range(len(order)):
            if not np.isnan(values[i, j]):
                axes.text(j, i, f"{values[i, j]:.0f}", ha="center", va="center", fontsize=8)
    figure.colorbar(image, ax=axes, label="score share (%)")
    axes.set_title(f"{summary.config.mode}: row bot's score share against column bot")
    figure.tight_layout()
    png = io.BytesIO()
    figure.savefig(png, format="png", dpi=100)
    write_atomically(path, png.getvalue())
    return path

