"""The ranking table and the pairing matrix in the terminal."""

from __future__ import annotations

from rich import box
from rich.console import Console
from rich.table import Table

from tournaments.summary import Summary

MAX_MATRIX_BOTS = 20
"""Past this many bots the matrix is too wide for a terminal (it is still in report.md and the PNG)."""


def print_summary(summary: Summary, console: Console) -> None:
    """Print the ranking, then the pairing matrix."""
    console.print(ranking_table(summary))
    if len(summary.rows) <= MAX_MATRIX_BOTS:
        label = max(len(name) for name in summary.config.labels.values()) + 4
        console.print(matrix_table(summary, intervals=console.width >= label + 8 * len(summary.rows) + 4))
    if summary.failures:
        console.print(f"[red]{len(summary.failures)} failed match(es)[/red]; see report.md")


def ranking_table(summary: Summary) -> Table:
    """One row per bot, best first."""
    table = Table(title=f"{summary.config.mode}: {summary.played_rounds} of {summary.scheduled_rounds} "
                        f"rounds", title_justify="left", box=box.SIMPLE_HEAD, show_edge=False, pad_edge=False,
                  padding=0)
    names = summary.config.labels
    longest_name = min(max(len(name) for name in names.values()), 24)
    for header in ("#", "Bot", "APS", "PWIN", "Surv", "Rating", "Win% [95% CI]", "Score", "Faults"):
        text = header in ("Bot", "Faults")  # these wrap (at spaces) to fit; the figures never break
        table.add_column(header, justify="left" if text else "right", no_wrap=not text, overflow="fold",
                         min_width={"Bot": longest_name, "Faults": len(header)}.get(header))
    for row in summary.rows:
        problems = [f"{count} {reason}" for reason, count in row.faults.items()]
        if row.skipped_turns:
            problems.append(f"{row.skipped_turns} skipped turns")
        if row.failed_matches:
            problems.append(f"{row.failed_matches} failed matches")
        table.add_row(str(row.rank), names[row.bot], f"{row.aps:.2f}", f"{row.win_share:.1f}%",
                      f"{row.survival:.1f}%",
                      f"{row.rating:.2f}",
                      f"{100 * row.win_rate:.1f}% [{100 * row.win_low:.0f}-{100 * row.win_high:.0f}]",
                      f"{row.score:.0f}", ", ".join(problems))
    return table


def matrix_table(summary: Summary, intervals: bool = True) -> Table:
    """Who beats whom: the row bot's score share against each column bot, and its round-win interval."""
    order = [row.bot for row in summary.rows]
    names = summary.config.labels
    title = "score share (%) of the row bot against the column bot"
    table = Table(title=title + ("; below: its round-win 95% CI" if intervals else ""))
    table.add_column("", no_wrap=True)
    for i in range(len(order)):
        table.add_column(str(i + 1), justify="right", no_wrap=True)
    for i, bot in enumerate(order):
        cells = []
        for opponent in order:
            cell = summary.cell(bot, opponent)
            if cell is None:
                cells.append("")
                continue
            colour = "green" if cell.percent > 50 else "red" if cell.percent < 50 else "white"
            text = f"[{colour}]{cell.percent:.0f}[/{colour}]"
            if intervals:
                text += f"\n[dim]{100 * cell.win_low:.0f}-{100 * cell.win_high:.0f}[/dim]"
            cells.append(text)
        table.add_row(f"{i + 1}. {names[bot]}", *cells)
    return table
