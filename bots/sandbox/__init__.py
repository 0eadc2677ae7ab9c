"""Bots you did not write, played in a confined child process per bot (see "Trust" in the README).

>>> from bots.sandbox import SandboxedBot                                          # doctest: +SKIP
>>> create_battle([SandboxedBot("their_bot.py"), "SpinBot"]).run()                # doctest: +SKIP

The child confines itself with Linux's own mechanisms before the bot's code is loaded
(``bots.sandbox.confine``): resource limits, no capabilities, Landlock and seccomp. The engine exchanges each
turn's status, events and commands with it (``bots.sandbox.protocol``) and stops it when a turn runs too long.
"""

from bots.sandbox.confine import Limits, support
from bots.sandbox.host import SandboxController, SandboxedBot, SandboxSettings, check_bot

__all__ = ["Limits", "SandboxController", "SandboxSettings", "SandboxedBot", "check_bot", "support"]
