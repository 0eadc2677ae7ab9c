"""Bots you did not write, played in a confined child process per bot (see "Trust" in the README).

>>> from bots.sandbox import SandboxedBot                                          # doctest: +SKIP
>>> create_battle([SandboxedBot("their_bot.py"), "SpinBot"]).run()                # doctest: +SKIP

The child confines itself with Linux's own mechanisms before the bot's code is loaded
(``bots.sandbox.confine``): resource limits, no capabilities, Landlock and seccomp. The engine exchanges each
turn's status, events and commands with it (``bots.sandbox.protocol``) and stops it when a turn runs too long.
"""

from bots.sandbox.confine import Limits, missing_protections, support
from bots.sandbox.host import SandboxController, SandboxedBot, SandboxSettings, check_bot

__all__ = ["Limits", "SandboxController", "SandboxSettings", "SandboxedBot", "check_bot", "missing_protections",
           "support"]


def warn_if_partial(specs: list[str], sandbox: bool) -> str | None:
    """A one-line warning when bots will be sandboxed on a machine that lacks a protection; else None."""
    from bots.loader import is_code_spec

    if not sandbox or not any(is_code_spec(spec) for spec in specs):
        return None
    missing = missing_protections()
    if not missing:
        return None
    return "the sandbox here is partial: a sandboxed bot can still " + "; ".join(missing)
