"""Learned bots as bot specs: ``lut:path/to/table.npz`` and ``nn:path/to/model.pt``.

The hook for ``bots.loader``: :data:`SPEC_PREFIXES` names the prefixes this package handles, and
:func:`load_brain_bot` turns such a spec into a bot class (an ``AdvancedRobot`` flown by the study's pilot,
greedy, with the pilot settings saved in the file), so a learned bot enters ``tankarena battle``,
tournaments and environments like any other. The loader consults it lazily::

    prefix, colon, rest = spec.partition(":")
    if colon and prefix.lower() in brains.specs.SPEC_PREFIXES:
        return brains.specs.load_brain_bot(spec)

Importing this module is cheap: the table and network code (and torch) load only when a spec is loaded.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from brains.base import Brain
    from brains.pilot import BrainBot, PilotSettings

SPEC_PREFIXES = ("lut", "nn")
"""Spec prefixes of learned bots: ``lut:`` a look-up table (.npz), ``nn:`` a Q-network (.pt)."""


def is_brain_spec(spec: str) -> bool:
    """Whether ``spec`` names a learned bot (``lut:...`` or ``nn:...``)."""
    prefix, colon, _ = spec.strip().partition(":")
    return bool(colon) and prefix.lower() in SPEC_PREFIXES


def load_brain(spec: str) -> Brain:
    """The brain a ``lut:`` or ``nn:`` spec names; a wrong file raises ``BrainFileError`` with the reason."""
    from brains.pilot import STUDY_LAYOUT

    prefix, colon, rest = spec.strip().partition(":")
    kind = prefix.lower()
    if not colon or kind not in SPEC_PREFIXES or not rest:
        raise ValueError(f"a learned bot is lut:path/to/table.npz or nn:path/to/model.pt, not {spec!r}")
    path = Path(rest)
    if kind == "lut":
        from brains.lut import LookupTableBrain

        return LookupTableBrain.load(path, layout=STUDY_LAYOUT)
    from brains.nn import QNetworkBrain

    return QNetworkBrain.load(path, layout=STUDY_LAYOUT)


def trained_pilot(brain: Brain) -> PilotSettings:
    """The pilot settings a brain was trained with (the defaults if its file does not say)."""
    from brains.pilot import PilotSettings

    saved = brain.training.get("pilot")
    return PilotSettings.from_dict(saved) if saved else PilotSettings()


def spec_name(spec: str) -> str:
    """The battle name of a learned bot: ``lut:table`` for ``lut:runs/table.npz``."""
    prefix, _, rest = spec.strip().partition(":")
    return f"{prefix.lower()}:{Path(rest).stem}"


def load_brain_bot(spec: str) -> type[BrainBot]:
    """A bot class that plays the brain ``spec`` names, greedily, as it was trained."""
    from brains.pilot import brain_bot_class

    brain = load_brain(spec)
    return brain_bot_class(brain, spec_name(spec), trained_pilot(brain))
