"""Teams: TeamRobot messages and teammates, droids, leaders, team scoring and team specs, as in Robocode 1.9.3.9
(``RobotPeer``, ``Battle.handleDeadRobots``/``shutdownTurn``, ``TeamStatistics``, ``TeamRobotProxy``).

The sample team's win shares against the real engine are in ``test_sample_team_against_robocode``.
"""

from __future__ import annotations

import json
import math
import statistics
from pathlib import Path

import pytest

from arena import BattleSettings
from arena.events import MessageEvent, ScannedRobotEvent
from bots import AdvancedRobot, Droid, Team, TeamRobot, create_battle
from bots.team import MAX_MESSAGE_SIZE, parse_team_spec

SHARES = json.loads((Path(__file__).resolve().parents[1] / "fixtures" / "win_shares" / "teams.json").read_text())


class Sitter(AdvancedRobot):
    def run(self) -> None:
        while True:
            self.execute()


class Talker(TeamRobot):
    """Sends a list at turn 1, mutates it after sending, and logs what it receives and scans."""

    def run(self) -> None:
        self.log = type(self).log = []
        self.log.append(("mates", self.get_teammates(), self.is_teammate(self.get_name())))
        payload = [self.get_name(), 1]
        self.broadcast_message(payload)
        self.send_message("Listener", ("direct", self.get_time()))
        payload.append("changed after sending")
        while True:
            self.set_turn_radar_right(45)
            self.execute()

    def on_message_received(self, event: MessageEvent) -> None:
        self.log.append(("message", event.time, event.sender, event.message))

    def on_scanned_robot(self, event: ScannedRobotEvent) -> None:
        self.log.append(("scan", event.name, self.is_teammate(event.name)))


class Listener(Talker):
    pass


class Soldier(TeamRobot, Droid):
    def run(self) -> None:
        type(self).scans = 0
        while True:
            self.set_turn_radar_right(45)
            self.execute()

    def on_scanned_robot(self, event: ScannedRobotEvent) -> None:
        type(self).scans += 1


def play(bots: list, positions: list | None = None, turns: int = 30, rounds: int = 1, **settings: object):
    battle = create_battle(bots, BattleSettings(num_rounds=rounds, turn_time_limit=None,
                                                max_turns_per_round=turns, **settings), seed=3, positions=positions)
    return battle, battle.run()


def log_of(battle, index: int) -> list:
    return battle.robots[index].controller.robot.log


def test_messages_arrive_next_turn_as_copies_for_teammates_only() -> None:
    battle, _ = play([Team("Pair", (Talker, Listener)), Talker], [(100, 100, 0), (300, 100, 0), (500, 100, 0)])
    talker, listener, enemy = (log_of(battle, i) for i in range(3))
    assert talker[0] == ("mates", ("Listener (1)",), True)  # Robocode 1.9.3.9's names: see the next test
    assert enemy[0] == ("mates", None, True)  # a TeamRobot in no team
    received = [entry for entry in listener if entry[0] == "message"]
    # sent with the commands of turn 0, both arrive at turn 1; the mutation after sending is not seen
    assert ("message", 1, "Talker (1)", ["Talker (1)", 1]) in received
    assert ("message", 1, "Talker (1)", ("direct", 0)) in received
    # the listener's own 'Listener' message reaches itself (a name's prefix), its broadcast only the talker
    assert ("message", 1, "Listener", ("direct", 0)) in received
    assert ("message", 1, "Listener", ["Listener", 1]) in talker
    assert not [entry for entry in enemy if entry[0] == "message"]


def test_teammates_are_scanned_as_in_robocode_and_keep_their_names_when_enemy_names_are_hidden() -> None:
    battle, _ = play([Team("Pair", (Talker, Listener)), Talker], [(100, 100, 0), (300, 100, 0), (500, 100, 0)],
                     turns=20, hide_enemy_names=True)
    scans = {entry for entry in log_of(battle, 0) if entry[0] == "scan"}
    assert ("scan", "Listener", False) in scans  # its name kept; not a teammate by Robocode 1.9.3.9's list
    assert ("scan", "#3", False) in scans


def test_teammates_are_named_as_robocode_1_9_3_9_names_them() -> None:
    """``getTeammates`` numbers each class's copies in battle order ('Listener (1)', 'Listener (2)'), while the
    robots are named by battle index ('Listener (2)', 'Listener (3)'), so ``isTeammate`` misses teammates: the
    bug Robocode fixed after 1.9.3.9 (commit c75acc24e), which makes the sample leader set its team on its last
    droid."""
    battle, _ = play([Team("Trio", (Talker, Listener, Listener)), Sitter], turns=3)
    talker, first, second = (log_of(battle, i) for i in range(3))
    assert [r.name for r in battle.robots[:3]] == ["Talker", "Listener (2)", "Listener (3)"]
    assert talker[0] == ("mates", ("Talker (1)", "Listener (1)", "Listener (2)"), True)
    assert first[0] == ("mates", ("Talker (1)", "Listener (1)"), True)
    assert second[0] == ("mates", ("Talker (1)", "Listener (1)", "Listener (2)"), True)
    robot = battle.robots[0].controller.robot
    assert robot.is_teammate("Listener (2)") and not robot.is_teammate("Listener (3)")


def test_a_team_s_kill_bonus_is_on_the_damage_the_whole_team_dealt() -> None:
    """``RobotStatistics.scoreBulletKill``: a team robot's kill bonus is 20% of every teammate's damage to the
    victim (30% for a ram kill), its own included."""
    from arena.scoring import RobotStatistics

    killer, mate, solo = (RobotStatistics(name, 3) for name in ("Killer", "Mate", "Solo"))
    killer.score_bullet_damage("Victim", 4.0)
    mate.score_bullet_damage("Victim", 96.0)
    assert killer.score_bullet_kill("Victim", [killer, mate]) == pytest.approx(20.0)
    solo.score_bullet_damage("Victim", 4.0)
    assert solo.score_bullet_kill("Victim") == pytest.approx(0.8)
    assert mate.score_ram_kill("Victim", [killer, mate]) == pytest.approx(30.0)


def test_droids_start_with_120_energy_and_never_scan_leaders_with_200() -> None:
    battle = create_battle([Team("Squad", (Sitter, Soldier)), Sitter], BattleSettings(num_rounds=1), seed=1,
                           positions=[(100, 100, 0), (200, 100, 0), (300, 100, 0)])
    battle.start_round()
    assert [r.energy for r in battle.robots] == [200.0, 120.0, 100.0]
    for _ in range(20):
        battle.step()
    assert battle.robots[1].controller.robot.scans == 0


def test_big_messages_are_refused() -> None:
    class Shouter(TeamRobot):
        def run(self) -> None:
            try:
                self.broadcast_message(bytes(MAX_MESSAGE_SIZE + 1))
            except ValueError as exc:
                type(self).refused = str(exc)

    battle, _ = play([Team("Solo", (Shouter,)), Sitter], turns=3)
    assert battle.robots[0].controller.robot.refused.startswith("Message too big.")


class Shooter(AdvancedRobot):
    """Fires power 3 east every time its gun is cool."""

    def run(self) -> None:
        while True:
            self.set_fire(3)
            self.execute()


def test_team_fire_scores_nothing_and_team_rows_sum_their_members() -> None:
    # the leader shoots its teammate dead: the damage is done, nothing is scored for it
    battle, results = play([Team("Duo", (Shooter, Sitter)), Sitter], [(100, 300, 90), (300, 300, 0),
                                                                     (700, 550, 0)], turns=300)
    solo = battle.robots[2]
    assert results.teams == {"Duo (1)": ["Shooter", "Sitter (2)"]}
    assert not battle.robots[1].alive
    assert battle.robots[0].stats.totals["bullet_damage"] == 0.0
    assert battle.robots[0].stats.totals["bullet_kill_bonus"] == 0.0
    team_row = next(r for r in results.robots if r.name == "Duo (1)")
    members = {r.name: r for r in results.members}
    assert team_row.total_score == pytest.approx(sum(members[n].total_score for n in results.teams["Duo (1)"]))
    assert {r.name for r in results.robots} == {"Duo (1)", solo.name}


def test_team_scoring_follows_robocode() -> None:
    """Three Sitters against a team of three Shooters in a row: the team wins; one first per round, held by the
    leader; survival 50 per enemy death per living member; last-survivor bonus 10 per enemy per member."""
    team = Team("Guns", (Shooter, Shooter, Shooter))
    battle, results = play([team, Sitter], [(100, 100, 90), (100, 300, 90), (100, 500, 90), (700, 100, 0)],
                           turns=3000)
    leader, second, third, sitter = battle.robots
    assert results.rounds[0].winner == "Guns (1)"
    assert (leader.stats.firsts, second.stats.firsts, third.stats.firsts) == (1, 0, 0)
    for member in (leader, second, third):
        assert member.stats.totals["survival"] == 50.0
        assert member.stats.totals["last_survivor_bonus"] == 10.0
    assert sitter.stats.seconds == 1
    assert [r.name for r in results.robots] == ["Guns (1)", "Sitter"]
    assert results.robots[0].firsts == 1 and results.robots[1].seconds == 1
    assert "1st: Guns (1)" in results.table()


def test_a_leader_s_death_costs_each_living_teammate_30_energy() -> None:
    battle = create_battle([Team("Squad", (Sitter, Sitter)), Shooter], BattleSettings(num_rounds=1), seed=1,
                           positions=[(400, 300, 0), (100, 500, 0), (100, 300, 90)])
    battle.start_round()
    while battle.robots[0].alive:
        battle.step()
    assert battle.robots[1].energy == 70.0


def test_team_specs() -> None:
    assert parse_team_spec("team:Duo=SpinBot, Walls") == Team("Duo", ("SpinBot", "Walls"))
    assert parse_team_spec("team:MyFirstTeam").members == ("MyFirstLeader",) + ("MyFirstDroid",) * 4
    with pytest.raises(ValueError, match="team:Name=botA,botB"):
        parse_team_spec("team:Nobody")
    with pytest.raises(ValueError, match="no team file"):
        parse_team_spec("missing.team")


def test_robocode_team_files(tmp_path: Path) -> None:
    (tmp_path / "my_bot.py").write_text("from bots import AdvancedRobot\n\nclass MyBot(AdvancedRobot):\n"
                                        "    def run(self):\n        self.ahead(10)\n")
    team_file = tmp_path / "Pair.team"
    team_file.write_text("#Robocode robot team\nteam.members=my_bot.py,SpinBot\nteam.author.name=me\n")
    team = parse_team_spec(str(team_file))
    assert team == Team("Pair", (str(tmp_path / "my_bot.py"), "SpinBot"))
    results = create_battle([str(team_file), "Walls"], BattleSettings(num_rounds=1), seed=2).run()
    assert {r.name for r in results.robots} == {"Pair (1)", "Walls"}


def test_no_team_battles_have_no_team_fields() -> None:
    results = create_battle(["SpinBot", "Walls"], BattleSettings(num_rounds=1), seed=2).run()
    assert results.teams == {} and results.members == [] and "teams" not in results.to_dict()


def assert_shares_as_robocode_s(team_spec: str, opponent_spec: str, team_name: str, opponent: str) -> None:
    """The team's share of 1sts and of the score against ``opponent`` in a seeded battle of the fixture's
    ``rounds_here`` rounds, within sampling noise (3 sigma) of the real engine's battles in the fixture."""
    batches = SHARES["battles"][opponent]["robocode"]
    batch_rounds = SHARES["rounds"]
    rounds = SHARES["rounds_here"]
    results = create_battle([team_spec, opponent_spec], BattleSettings(num_rounds=rounds, turn_time_limit=None),
                            seed=14).run()
    team = next(r for r in results.robots if r.name == team_name)
    other = next(r for r in results.robots if r.name != team_name)
    share = sum(b["team"]["firsts"] for b in batches) / (batch_rounds * len(batches))
    sigma = math.sqrt(max(share * (1 - share), 0.01) * (1 / rounds + 1 / (batch_rounds * len(batches))))
    assert abs(team.firsts / rounds - share) <= 3 * sigma, (team.firsts, rounds, share)
    shares = [b["team"]["score"] / (b["team"]["score"] + b["opponent"]["score"]) for b in batches]
    spread = statistics.stdev(shares)  # of one battle of batch_rounds rounds
    sigma = spread * math.sqrt(batch_rounds / rounds + 1 / len(batches))
    ours = team.total_score / (team.total_score + other.total_score)
    assert abs(ours - statistics.fmean(shares)) <= 3 * max(sigma, 0.005), (ours, statistics.fmean(shares), sigma)


@pytest.mark.parametrize("opponent", sorted(SHARES["battles"]))
def test_sample_team_against_robocode(opponent: str) -> None:
    """MyFirstTeam's share of 1sts and of the score against a sample, within sampling noise of the real engine's
    (``benchmarks/team_reference.py``: its battles' rows in the fixture)."""
    assert_shares_as_robocode_s("team:MyFirstTeam", opponent, "MyFirstTeam (1)", opponent)
