"""What a tournament is: its bots, mode, rounds and battle rules, frozen and stored beside its results."""

from __future__ import annotations

from dataclasses import asdict, dataclass, fields
from typing import Any, Literal

from arena import BattleSettings

Mode = Literal["round-robin", "gauntlet", "melee"]
MODES: tuple[Mode, ...] = ("round-robin", "gauntlet", "melee")

_DEFAULTS = BattleSettings()


@dataclass(frozen=True, slots=True)
class TournamentConfig:
    """Everything that decides a tournament's results (how it is run, workers and backend, is not here)."""

    bots: tuple[str, ...]
    """Bot specs as ``tankarena battle`` takes them; each is one participant, named by its spec."""
    mode: Mode = "round-robin"
    """round-robin: every pair; gauntlet: the first bot against each other; melee: all bots at once."""
    rounds: int = 10
    """Rounds per pairing (per melee in melee mode)."""
    seed: int = 0
    """The tournament seed; each match's seed derives from it and the match's index."""
    rounds_per_match: int = 10
    """Rounds in one match, the unit of work, of seeding and of resuming."""
    width: int = _DEFAULTS.width
    """Battlefield width in pixels."""
    height: int = _DEFAULTS.height
    """Battlefield height in pixels."""
    gun_cooling_rate: float = _DEFAULTS.gun_cooling_rate
    """Gun heat lost per turn."""
    inactivity_time: int = _DEFAULTS.inactivity_time
    """Turns without 10 energy lost before every robot is zapped."""
    hide_enemy_names: bool = _DEFAULTS.hide_enemy_names
    """Robots see anonymous names for their enemies."""
    turn_time_limit: float | None = _DEFAULTS.turn_time_limit
    """Seconds a bot may think per turn before it skips turns; None: results independent of machine load."""

    def __post_init__(self) -> None:
        if self.mode not in MODES:
            raise ValueError(f"unknown mode {self.mode!r}; choose one of {', '.join(MODES)}")
        if len(self.bots) < 2:
            raise ValueError(f"a {self.mode} tournament needs at least 2 bots, not {len(self.bots)}")
        repeated = sorted({b for b in self.bots if self.bots.count(b) > 1})
        if repeated:
            raise ValueError(f"each bot may enter once; repeated: {', '.join(repeated)}")
        if self.seed < 0:
            raise ValueError(f"the seed must be a non-negative integer, not {self.seed}")
        if self.rounds < 1:
            raise ValueError(f"--rounds must be at least 1, not {self.rounds}")
        if self.rounds_per_match < 1:
            raise ValueError(f"--rounds-per-match must be at least 1, not {self.rounds_per_match}")
        self.battle_settings(1)  # validates the battlefield and rules

    def battle_settings(self, num_rounds: int) -> BattleSettings:
        """The engine's settings for a match of ``num_rounds`` rounds."""
        return BattleSettings(width=self.width, height=self.height, num_rounds=num_rounds,
                              gun_cooling_rate=self.gun_cooling_rate, inactivity_time=self.inactivity_time,
                              hide_enemy_names=self.hide_enemy_names, turn_time_limit=self.turn_time_limit)

    @property
    def labels(self) -> dict[str, str]:
        """Short names for tables: the class name of a path or module spec, unless two bots would share it."""
        short = [_label(bot) for bot in self.bots]
        return {bot: label if short.count(label) == 1 else bot
                for bot, label in zip(self.bots, short, strict=True)}

    def to_dict(self) -> dict[str, Any]:
        """The config as plain JSON data."""
        data = asdict(self)
        data["bots"] = list(self.bots)
        return data

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> TournamentConfig:
        """The config stored by :meth:`to_dict`; unknown keys are an error, missing ones take defaults."""
        known = {f.name for f in fields(cls)}
        unknown = sorted(set(data) - known)
        if unknown:
            raise ValueError(f"unknown tournament settings: {', '.join(unknown)}")
        return cls(**{**data, "bots": tuple(data["bots"])})

    def differences(self, other: TournamentConfig) -> list[str]:
        """Human-readable settings in which ``other`` differs from this config."""
        mine, theirs = self.to_dict(), other.to_dict()
        return [f"{key}: {mine[key]!r} here, {theirs[key]!r} there"
                for key in mine if mine[key] != theirs[key]]


def _label(spec: str) -> str:
    """'path/to/file.py:Class' and 'package.module:Class' -> 'Class'; 'path/to/file.py' -> 'file'."""
    if ":" in spec:
        return spec.rsplit(":", 1)[1]
    if spec.endswith(".py"):
        return spec.replace("\\", "/").rsplit("/", 1)[-1].removesuffix(".py")
    return spec
