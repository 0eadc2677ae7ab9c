"""Statics per battle: class attributes and module globals last one battle, as in a fresh Robocode JVM per battle."""

from __future__ import annotations

from pathlib import Path

from arena import BattleSettings
from bots import AdvancedRobot, create_battle

STATIC_BOT = """
from bots import AdvancedRobot

seen = []


class StaticBot(AdvancedRobot):
    hits = [0]        # a Java static array
    count = 0         # a Java static int, written by the class's name
    table = {"rounds": 0}

    def run(self):
        self.out.print(f"count {StaticBot.count} hits {self.hits[0]} table {StaticBot.table['rounds']} "
                       f"seen {len(seen)}")
        StaticBot.count += 1
        self.hits[0] += 1
        StaticBot.table["rounds"] += 1
        seen.append(self.get_round_num())
        while True:
            self.set_turn_radar_right(45)
            self.execute()
"""
FIRST_BATTLE = ["count 0 hits 0 table 0 seen 0", "count 1 hits 1 table 1 seen 1"]


def lines(battle) -> list[str]:
    battle.run()
    return [line.split("] ", 1)[1] for line in battle.robots[0].controller.output]


def two_battles(spec) -> list[list[str]]:
    settings = BattleSettings(num_rounds=2, max_turns_per_round=20, turn_time_limit=None)
    return [lines(create_battle([spec, "SittingDuck"], settings, seed=seed)) for seed in (1, 2)]


def test_a_file_bots_statics_written_by_name_last_one_battle(tmp_path: Path):
    path = tmp_path / "static_bot.py"
    path.write_text(STATIC_BOT)
    assert two_battles(str(path)) == [FIRST_BATTLE, FIRST_BATTLE]


def test_a_module_bots_statics_written_by_name_last_one_battle(tmp_path: Path, monkeypatch):
    (tmp_path / "static_bot_module.py").write_text(STATIC_BOT)
    monkeypatch.syspath_prepend(str(tmp_path))
    assert two_battles("static_bot_module:StaticBot") == [FIRST_BATTLE, FIRST_BATTLE]


def test_one_controller_playing_two_battles_reloads_the_bots_file(tmp_path: Path):
    path = tmp_path / "static_bot.py"
    path.write_text(STATIC_BOT)
    settings = BattleSettings(num_rounds=2, max_turns_per_round=20, turn_time_limit=None)
    first = create_battle([str(path), "SittingDuck"], settings, seed=1)
    controller = first.robots[0].controller
    first.run()
    from arena import Battle

    Battle(settings, [controller, first.robots[1].controller], seed=2).run()
    assert [line.split("] ", 1)[1] for line in controller.output] == FIRST_BATTLE + FIRST_BATTLE


class Base(AdvancedRobot):
    shared = [0]  # inherited by the bot class: copied per battle too


class DirectBot(Base):
    hits = [0]
    count = 0
    log: list[str] = []

    def run(self):
        self.out.print(f"hits {self.hits[0]} shared {self.shared[0]} count {type(self).count}")
        self.hits[0] += 1
        self.shared[0] += 1
        type(self).count += 1
        while True:
            self.set_turn_radar_right(45)
            self.execute()


def test_a_class_passed_directly_gets_its_mutable_class_attributes_fresh_each_battle():
    expected = ["hits 0 shared 0 count 0", "hits 1 shared 1 count 1"]
    assert two_battles(DirectBot) == [expected, expected]
    assert (DirectBot.hits, Base.shared, DirectBot.count) == ([0], [0], 0)  # the class itself is left alone


def test_the_api_classes_own_attributes_are_not_copied():
    from bots.robot import battle_class

    cls = battle_class(DirectBot)
    assert set(vars(cls)) >= {"hits", "shared", "log"} and "KIND" not in vars(cls)
    assert cls.hits is not DirectBot.hits and cls.run is DirectBot.run

