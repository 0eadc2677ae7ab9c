"""Robocode's scoring: per-round statistics, battle totals, ranking and the results table."""

from __future__ import annotations

from collections import defaultdict
from dataclasses import asdict, dataclass, field

from arena import rules

SCORE_COLUMNS = ("survival", "last_survivor_bonus", "bullet_damage", "bullet_kill_bonus", "ram_damage",
                 "ram_kill_bonus")
"""The six score components, in the results table's order."""


@dataclass(slots=True)
class RobotStatistics:
    """One robot's score in the current round and over the battle (Robocode's ``RobotStatistics``)."""

    name: str
    robot_count: int
    survival: float = 0.0
    last_survivor_bonus: float = 0.0
    bullet_damage: float = 0.0
    bullet_kill_bonus: float = 0.0
    ram_damage: float = 0.0
    ram_kill_bonus: float = 0.0
    totals: dict[str, float] = field(default_factory=lambda: dict.fromkeys(SCORE_COLUMNS, 0.0))
    firsts: int = 0
    seconds: int = 0
    thirds: int = 0
    damage_dealt: dict[str, float] = field(default_factory=lambda: defaultdict(float))
    is_active: bool = True
    """False once the robot was halted for bad behaviour: it then scores nothing for the round."""
    skipped_turns: int = 0
    """Turns the robot skipped over the battle, for thinking longer than the turn time limit."""
    sentry: bool = False
    """A sentry robot (``BorderSentry``): no survival score, bonus or placings, and a total score of 0."""

    def reset_round(self) -> None:
        """Start a new round's score."""
        for column in SCORE_COLUMNS:
            setattr(self, column, 0.0)
        self.damage_dealt.clear()
        self.is_active = True

    @property
    def round_score(self) -> float:
        """This round's total so far."""
        return sum(getattr(self, column) for column in SCORE_COLUMNS)

    def score_survival(self) -> None:
        """Another robot died while this one lives."""
        if self.is_active and not self.sentry:
            self.survival += rules.SURVIVAL_SCORE

    def score_last_survivor(self, teammates: int = 0) -> None:
        """This robot is the last one standing."""
        if self.is_active and not self.sentry:
            self.last_survivor_bonus += rules.last_survivor_bonus(self.robot_count, teammates)

    def score_bullet_damage(self, victim: str, damage: float) -> None:
        """This robot's bullet did ``damage`` (already capped at the victim's energy)."""
        if self.is_active:
            self.bullet_damage += damage
            self.damage_dealt[victim] += damage

    def score_bullet_kill(self, victim: str, team: list[RobotStatistics] | None = None) -> float:
        """This robot's bullet killed ``victim``; returns the bonus. In a team (``team``: its members' statistics,
        this robot's too) the bonus is on the damage the whole team dealt to the victim, as Robocode's."""
        bonus = 0.0
        if self.is_active:
            for member in team or (self,):
                bonus += rules.bullet_kill_bonus(member.damage_dealt.get(victim, 0.0))
        self.bullet_kill_bonus += bonus
        return bonus

    def score_ram_damage(self, victim: str) -> None:
        """This robot rammed ``victim`` and was at fault."""
        if self.is_active:
            self.ram_damage += rules.ROBOT_HIT_BONUS
            self.damage_dealt[victim] += rules.ROBOT_HIT_DAMAGE

    def score_ram_kill(self, victim: str, team: list[RobotStatistics] | None = None) -> float:
        """This robot's ram killed ``victim``; returns the bonus (in a team, on the whole team's damage to it)."""
        bonus = 0.0
        if self.is_active:
            for member in team or (self,):
                bonus += rules.ram_kill_bonus(member.damage_dealt.get(victim, 0.0))
        self.ram_kill_bonus += bonus
        return bonus

    def score_death(self, enemies_remaining: int, is_winner: bool) -> None:
        """This robot died with ``enemies_remaining`` others alive: count a 1st, 2nd or 3rd place."""
        if self.sentry:
            return
        if enemies_remaining == 0:
            if not is_winner:
                self.firsts += 1
        elif enemies_remaining == 1:
            self.seconds += 1
        elif enemies_remaining == 2:
            self.thirds += 1

    def set_inactive(self) -> None:
        """Halted for bad behaviour: this round's score is zeroed."""
        self.reset_round()
        self.is_active = False

    def finish_round(self) -> None:
        """Add this round's score to the battle totals."""
        for column in SCORE_COLUMNS:
            self.totals[column] += getattr(self, column)


@dataclass(frozen=True, slots=True)
class RobotResult:
    """One row of the battle results."""

    rank: int
    name: str
    total_score: float
    survival: float
    last_survivor_bonus: float
    bullet_damage: float
    bullet_kill_bonus: float
    ram_damage: float
    ram_kill_bonus: float
    firsts: int
    seconds: int
    thirds: int
    skipped_turns: int = 0
    """Turns skipped over the battle for thinking longer than the turn time limit (not one of Robocode's columns)."""

    def to_dict(self) -> dict[str, float | int | str]:
        """The row as a plain dict (for JSON)."""
        return asdict(self)


def rank_results(stats: list[RobotStatistics]) -> list[RobotResult]:
    """Battle results sorted by total score, descending; tied rows share the last place of the tie."""
    rows = sorted(stats, key=lambda s: 0.0 if s.sentry else -sum(s.totals.values()))
    totals = [0.0 if s.sentry else sum(s.totals.values()) for s in rows]
    results = []
    for index, stat in enumerate(rows):
        place = index + 1
        while place < len(rows) and totals[place] == totals[index]:
            place += 1
        results.append(RobotResult(place, stat.name, totals[index], *(stat.totals[c] for c in SCORE_COLUMNS),
                                   stat.firsts, stat.seconds, stat.thirds, stat.skipped_turns))
    return results


def team_statistics(name: str, members: list[RobotStatistics]) -> RobotStatistics:
    """A team's statistics, its members' summed (Robocode's ``TeamStatistics``): totals, placings, skipped turns."""
    team = RobotStatistics(name, members[0].robot_count if members else 0)
    for member in members:
        for column in SCORE_COLUMNS:
            team.totals[column] += member.totals[column]
        team.firsts += member.firsts
        team.seconds += member.seconds
        team.thirds += member.thirds
        team.skipped_turns += member.skipped_turns
    return team


def java_round(value: float) -> int:
    """Robocode's rounding of scores for display: ``(int)(x + 0.5)``."""
    return int(value + 0.5)


def placement(place: int) -> str:
    """1 -> '1st', 2 -> '2nd', 11 -> '11th', 22 -> '22nd'."""
    if 10 <= place % 100 <= 20:
        return f"{place}th"
    return f"{place}{ {1: 'st', 2: 'nd', 3: 'rd'}.get(place % 10, 'th') }"


def percent(share: float) -> str:
    """Java's integer percent format (half-even rounding)."""
    return f"{round(share * 100)}%"


RESULTS_HEADERS = ("Robot Name", "    Total Score    ", "Survival", "Surv Bonus", "Bullet Dmg", "Bullet Bonus",
                   "Ram Dmg * 2", "Ram Bonus", " 1sts ", " 2nds ", " 3rds ")
"""The results table's column headers, as Robocode writes them (padding included)."""


def results_title(num_rounds: int) -> str:
    """Robocode's first line of the results: 'Results for 1 round', 'Results for 10 rounds'."""
    return f"Results for {num_rounds} round{'' if num_rounds == 1 else 's'}"


def results_rows(results: list[RobotResult]) -> list[list[str]]:
    """The results table's cells, one list per robot, as Robocode formats them (no share when all scored 0)."""
    grand_total = sum(r.total_score for r in results)
    rows = []
    for r in results:
        total = str(java_round(r.total_score))
        if grand_total:
            total += f" ({percent(r.total_score / grand_total)})"
        rows.append([f"{placement(r.rank)}: {r.name}", total, *(str(java_round(getattr(r, c))) for c in SCORE_COLUMNS),
                     str(r.firsts), str(r.seconds), str(r.thirds)])
    return rows


def results_table(results: list[RobotResult], num_rounds: int) -> str:
    """Robocode's results-file text (``-results FILE``), tab-separated, each line ending with a tab."""
    lines = [results_title(num_rounds), "\t".join(RESULTS_HEADERS) + "\t"]
    lines += ["\t".join(cells) + "\t" for cells in results_rows(results)]
    return "\n".join(lines) + "\n"


def skipped_turns_line(results: list[RobotResult]) -> str | None:
    """'Skipped turns: Slow 31, Busy 2' for the robots that skipped any (the results file has no such column)."""
    skipped = [f"{r.name} {r.skipped_turns}" for r in results if r.skipped_turns]
    return "Skipped turns: " + ", ".join(skipped) if skipped else None
