"""What every ``tankarena`` command shares: one-line errors, output-path checks and terminal tables.

The command modules import this one and never each other; ``tankarena.cli`` joins them into one app.
"""

from __future__ import annotations

import sys
from collections.abc import Collection, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, NoReturn

import typer

if TYPE_CHECKING:
    from rich.console import RenderableType
    from rich.table import Table

TERMINAL_WIDTH = 80
"""The width every terminal table is made to fit when the terminal is no wider (or output is not a terminal)."""


def fail(message: str, code: int = 2) -> NoReturn:
    """Print a one-line error for people and exit non-zero."""
    typer.echo(f"error: {message}", err=True)
    raise typer.Exit(code)


def check_output_path(option: str, path: Path, force: bool | None = None) -> None:
    """Refuse, before any work, an output file whose folder does not exist, that names a folder or a symbolic
    link, or (unless ``force`` is True; None: the command has its own rule) that exists already."""
    if not path.parent.is_dir():
        fail(f"{option} {path}: the folder {path.parent} does not exist")
    if path.is_symlink():
        fail(f"{option} {path} is a symbolic link; outputs are never written through links: name a plain file")
    if path.is_dir():
        fail(f"{option} {path} is a folder; name a file")
    if force is False and path.exists():
        fail(f"{option} {path} exists; add --force to overwrite it, or name another file")


def stdout_is_terminal() -> bool:
    """Whether stdout is a terminal (a person reading) rather than a file or a pipe."""
    return sys.stdout.isatty()


def terminal_width() -> int:
    """The terminal's width on a terminal, else 80 columns."""
    import shutil

    return shutil.get_terminal_size().columns if stdout_is_terminal() else TERMINAL_WIDTH


def echo_rich(*renderables: RenderableType) -> None:
    """Print rich tables, markdown or text on stdout: at the terminal's width and in colour on a terminal, in 80
    plain columns otherwise. Written through ``typer.echo``, so that a reader that goes away (``| head``) ends the
    command as any other output does."""
    import io

    from rich.console import Console

    tty = stdout_is_terminal()
    console = Console(file=io.StringIO(), width=terminal_width(), force_terminal=tty, no_color=not tty, highlight=False,
                      emoji=False)
    for renderable in renderables:
        console.print(renderable)
    typer.echo(console.file.getvalue(), nl=False)


def echo_markdown(text: str) -> None:
    """Markdown drawn for a terminal when stdout is one (headings styled, tables aligned with their cells
    wrapped, never cut short); as it is otherwise, for a file or a pipe."""
    if not stdout_is_terminal():
        typer.echo(text, nl=not text.endswith("\n"))
        return
    from rich.markdown import Markdown
    from rich.text import Text

    blocks: list[RenderableType] = []
    lines = text.splitlines()
    while lines:
        is_table = lines[0].lstrip().startswith("|")
        count = next((i for i, line in enumerate(lines) if line.lstrip().startswith("|") != is_table), len(lines))
        block, lines = lines[:count], lines[count:]
        blocks += [_markdown_table(block, terminal_width()), Text("")] if is_table else [Markdown("\n".join(block))]
    echo_rich(*blocks)


def _markdown_table(lines: list[str], width: int) -> Table:
    """A markdown table as a terminal table, its cells wrapped at spaces (rich's Markdown cuts them short)."""
    cells = [[cell.strip() for cell in line.strip().strip("|").split("|")] for line in lines
             if not set(line.strip()) <= set("|-: ")]
    count = len(cells[0])
    cells = [(row + [""] * count)[:count] for row in cells]
    return aligned_table(cells[0], cells[1:], text_columns=range(count), width=width)


def _folded_header(header: str, widest_cell: int, max_lines: int = 3) -> tuple[str, int]:
    """A header in the narrowest column that holds its values and the header in at most ``max_lines`` lines,
    broken at spaces; returns the header text and that width."""
    import textwrap

    header = header.strip()
    width = max(widest_cell, max((len(word) for word in header.split()), default=0))
    while len(textwrap.wrap(header, width)) > max_lines:
        width += 1
    return "\n".join(textwrap.wrap(header, width)) or header, width


def aligned_table(headers: Sequence[str], rows: Sequence[Sequence[str]], text_columns: Collection[int] = (0,),
                  width: int | None = None) -> Table:
    """Rows under their headers, aligned in ``width`` columns (the terminal's): the ``text_columns`` (names)
    left-aligned and wrapped at spaces when the line is too long, the others (figures) right-aligned and never
    broken, their headers broken over up to three lines to stay narrow. Any number of columns: the cells are the
    ones a file format writes, so a new column shows here without a change."""
    from rich import box
    from rich.table import Table
    from rich.text import Text

    width = width or terminal_width()
    widths, shortest, longest = [], {}, {}
    folded = {}
    for index, header in enumerate(headers):
        column = [header.strip(), *(row[index] for row in rows)]
        if index in text_columns:
            shortest[index] = min(max(len(word) for cell in column for word in cell.split() or [""]) or 1, 30)
            longest[index] = max(len(cell) for cell in column) or 1
            widths.append(shortest[index])
        else:
            folded[index], column_width = _folded_header(header, max((len(cell) for cell in column[1:]), default=0))
            widths.append(column_width)
    room = width - (len(headers) - 1) - sum(widths)
    while room > 0 and any(widths[i] < longest[i] for i in longest):  # widen the text column that wraps the most
        widest_need = max(longest, key=lambda i: longest[i] - widths[i])
        widths[widest_need] += 1
        room -= 1
    table = Table(box=box.SIMPLE_HEAD, show_edge=False, pad_edge=False, padding=0)
    for index, header in enumerate(headers):
        if index in text_columns:
            table.add_column(Text(header.strip()), justify="left", overflow="fold", width=widths[index])
        else:
            table.add_column(Text(folded[index]), justify="right", no_wrap=True, width=widths[index])
    for row in rows:
        table.add_row(*(Text(cell) for cell in row))
    return table
