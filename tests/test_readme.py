"""Every ``tankarena`` command the README shows, as a user would copy it, is one the CLI accepts: its command
exists and its options and values parse (the commands are not run: some play 100,000 rounds)."""

from __future__ import annotations

import re
import shlex
from pathlib import Path
from typing import Any

import pytest
import typer.main

from tankarena.cli import app

README = Path(__file__).resolve().parents[1] / "README.md"


def readme_commands() -> list[str]:
    """The ``tankarena ...`` lines of the README's code blocks, continuation lines joined."""
    commands = []
    for block in re.findall(r"^ *```[^\n]*\n(.*?)^ *```", README.read_text(), flags=re.S | re.M):
        for line in block.replace("\\\n", " ").splitlines():
            if line.strip().startswith("tankarena "):
                commands.append(line.strip())
    return commands


def parse(args: list[str]) -> Any:  # noqa: ANN401 - a click context (typer's own copy of click)
    """Parse a command line down to its last subcommand, as running it would, without running it: an unknown
    command or option, or a value of the wrong type, raises click's usage error."""
    command = typer.main.get_command(app)
    context = command.make_context("tankarena", list(args))
    while hasattr(command, "resolve_command"):  # a group: on to the subcommand
        pending = [*getattr(context, "_protected_args", getattr(context, "protected_args", [])), *context.args]
        name, command, rest = command.resolve_command(context, pending)
        context = command.make_context(name, rest, parent=context)
    return context


def test_the_readme_shows_the_main_commands() -> None:
    names = {shlex.split(c, comments=True)[1] for c in readme_commands()}
    assert {"battle", "bots", "tournament", "report", "replay", "train", "compare", "experiment", "study"} <= names


@pytest.mark.parametrize("command", readme_commands())
def test_each_readme_command_parses(command: str) -> None:
    args = shlex.split(command, comments=True)[1:]
    context = parse(args)
    assert context.command.name == (args[1] if args[0] == "train" else args[0])
