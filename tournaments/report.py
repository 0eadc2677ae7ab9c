"""The files a tournament leaves for people: summary.json, summary.csv, report.md and the heatmap PNG."""

from __future__ import annotations

import csv
import io
import json
from dataclasses import asdict, fields
from pathlib import Path

from tournaments.heatmap import HEATMAP_FILE, draw_heatmap
from tournaments.store import write_atomically
from tournaments.summary import BotRow, Summary

SUMMARY_JSON = "summary.json"
SUMMARY_CSV = "summary.csv"
REPORT_MD = "report.md"


def write_reports(out: Path, summary: Summary) -> list[Path]:
    """Write every report file into ``out``; returns their paths."""
    paths = [out / SUMMARY_JSON, out / SUMMARY_CSV]
    write_atomically(paths[0], json.dumps(summary.to_dict(), indent=2) + "\n")
    write_atomically(paths[1], summary_csv(summary))
    heatmap = draw_heatmap(summary, out / HEATMAP_FILE)
    if heatmap is not None:
        paths.append(heatmap)
    paths.append(out / REPORT_MD)
    write_atomically(paths[-1], report_markdown(summary, heatmap is not None))
    return paths


def summary_csv(summary: Summary) -> str:
    """One row per bot, in ranking order; faults as ``reason:count`` pairs."""
    buffer = io.StringIO()
    names = [f.name for f in fields(BotRow)]
    writer = csv.DictWriter(buffer, fieldnames=names, lineterminator="\n")
    writer.writeheader()
    for row in summary.rows:
        data = asdict(row)
        data["faults"] = ";".join(f"{reason}:{count}" for reason, count in row.faults.items())
        writer.writerow({k: round(v, 4) if isinstance(v, float) else v for k, v in data.items()})
    return buffer.getvalue()


def report_markdown(summary: Summary, with_heatmap: bool) -> str:
    """report.md: the settings, the ranking, the pairing matrix and pairings, failures and faults."""
    config = summary.config
    names = config.labels
    lines = [f"# Tournament: {config.mode} of {len(config.bots)} bots", "",
             f"{config.rounds} rounds per {'melee' if config.mode == 'melee' else 'pairing'} in matches of "
             f"{config.rounds_per_match}, seed {config.seed}, battlefield {config.width}x{config.height}, "
             f"gun cooling rate {config.gun_cooling_rate:g}, inactivity time {config.inactivity_time}.  ",
             f"Matches: {summary.played_matches} played, {len(summary.failures)} failed, "
             f"{summary.scheduled_matches - summary.played_matches - len(summary.failures)} missing, "
             f"of {summary.scheduled_matches}; rounds played: {summary.played_rounds} of "
             f"{summary.scheduled_rounds}.", "",
             "## Ranking", "",
             "APS: average percentage score over pairings. Win share: pairings won on score. Survival: "
             "rounds won per pairing, averaged. Rating: openskill ordinal (mu - 3 sigma).", "",
             "| # | Bot | APS | Win share | Survival | Rating | Win rate (95% CI) | Score | Bullet dmg "
             "| Survival pts | 1sts | Faults | Failed matches |",
             "|---:|---|---:|---:|---:|---:|---|---:|---:|---:|---:|---|---:|"]
    for row in summary.rows:
        problems = [f"{count} {reason}" for reason, count in row.faults.items()]
        if row.skipped_turns:
            problems.append(f"{row.skipped_turns} skipped turns")
        faults = ", ".join(problems) or "-"
        lines.append(f"| {row.rank} | {names[row.bot]} | {row.aps:.2f} | {row.win_share:.1f}% | "
                     f"{row.survival:.1f}% | "
                     f"{row.rating:.2f} ({row.rating_mu:.1f} ± {row.rating_sigma:.1f}) | "
                     f"{100 * row.win_rate:.1f}% [{100 * row.win_low:.1f}, {100 * row.win_high:.1f}] | "
                     f"{row.score:.0f} | {row.bullet_damage:.0f} | {row.survival_score:.0f} | {row.firsts} | "
                     f"{faults} | {row.failed_matches} |")
    order = [row.bot for row in summary.rows]
    lines += ["", "## Pairing matrix", ""]
    if with_heatmap:
        lines += [f"![pairing matrix]({HEATMAP_FILE})", ""]
    lines += ["The row bot's percentage of the score against the column bot.", "",
              "| | " + " | ".join(f"{i + 1}" for i in range(len(order))) + " |",
              "|---|" + "---:|" * len(order)]
    for i, bot in enumerate(order):
        cells = []
        for opponent in order:
            cell = summary.cell(bot, opponent)
            cells.append("" if cell is None else f"{cell.percent:.0f}")
        lines.append(f"| {i + 1}. {names[bot]} | " + " | ".join(cells) + " |")
    lines += ["", "## Pairings", "", "| Bot | Opponent | Rounds | Score share | Rounds won | Rounds lost | "
              "Win rate (95% CI) |", "|---|---|---:|---:|---:|---:|---|"]
    for cell in summary.cells:
        if order.index(cell.bot) < order.index(cell.opponent):
            rate = cell.wins / cell.rounds if cell.rounds else 0.0
            lines.append(f"| {names[cell.bot]} | {names[cell.opponent]} | {cell.rounds} | "
                         f"{cell.percent:.1f}% | {cell.wins} | {cell.losses} | {100 * rate:.1f}% "
                         f"[{100 * cell.win_low:.1f}, {100 * cell.win_high:.1f}] |")
    if any(names[bot] != bot for bot in config.bots):
        lines += ["", "## Bots", ""] + [f"- {names[bot]}: `{bot}`" for bot in config.bots]
    if summary.failures:
        lines += ["", "## Failed matches", ""]
        for failure in summary.failures:
            reason = failure.error.strip().splitlines()[0]
            lines.append(f"- match {failure.match} ({' vs '.join(names[b] for b in failure.bots)}): {reason}")
    return "\n".join(lines) + "\n"
