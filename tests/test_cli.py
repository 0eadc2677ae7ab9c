"""The tankarena command as a user runs it."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

from typer.testing import CliRunner

from tankarena.cli import app

runner = CliRunner()
ROOT = Path(__file__).resolve().parents[1]
UNRULY_BOTS = """
import sys
import threading
import time

from bots import Robot


class Exiter(Robot):
    def run(self):
        self.ahead(20)
        sys.exit(3)


class Threader(Robot):
    def run(self):
        threading.Thread(target=time.sleep, args=(3600,), name="sleeper").start()
        while True:
            self.ahead(20)
"""


def tankarena(*args: str, **kwargs) -> subprocess.CompletedProcess:
    """The command in a process of its own, as a shell runs it."""
    return subprocess.run([sys.executable, "-m", "tankarena", *args], cwd=ROOT, timeout=120, **kwargs)


def right_edges(line: str) -> set[int]:
    """The columns where the words of a line end."""
    return {i + 1 for i, char in enumerate(line) if char != " " and (i + 1 == len(line) or line[i + 1] == " ")}


def results_rows(output: str) -> tuple[list[str], list[str]]:
    """The header lines and the robot rows of the results table printed for a terminal."""
    lines = output.splitlines()
    rule = next(i for i, line in enumerate(lines) if line.startswith("───"))
    rows = [line for line in lines[rule + 1:] if line[:1].isdigit()]
    return lines[1:rule], rows


def test_battle_prints_the_results_aligned_under_their_headers_and_the_file_keeps_robocodes_tabs(tmp_path):
    out = tmp_path / "results.txt"
    result = runner.invoke(app, ["battle", "SpinBot", "SittingDuck", "--rounds", "2", "--seed", "1",
                                 "--results", str(out)])
    assert result.exit_code == 0, result.output
    assert result.stdout.splitlines()[0] == "Results for 2 rounds"
    headers, rows = results_rows(result.stdout)
    assert rows[0].split()[:4] == ["1st:", "SpinBot", "360", "(100%)"] and "\t" not in result.stdout
    name_width = max(len(" ".join(row.split()[:2])) for row in rows)
    value_columns = set.intersection(*(right_edges(row) for row in rows)) - set(range(name_width + 1))
    assert len(value_columns) == 10  # total, the six score parts, 1sts, 2nds, 3rds: each under one edge
    assert value_columns <= right_edges(headers[-1])  # and that edge is where its header ends
    file_lines = out.read_text().splitlines()
    assert file_lines[1].startswith("Robot Name\t    Total Score    \tSurvival\t")
    assert file_lines[2].startswith("1st: SpinBot\t360 (100%)\t100\t20\t200\t40\t")


def test_a_melee_table_fits_80_columns_with_every_column():
    result = runner.invoke(app, ["battle", "SpinBot", "Walls", "Crazy", "Tracker", "RamFire", "Fire", "Corners",
                                 "SittingDuck", "--rounds", "1", "--seed", "2"])
    assert result.exit_code == 0, result.output
    headers, rows = results_rows(result.stdout)
    assert len(rows) == 8 and all(len(line) <= 80 for line in result.stdout.splitlines())
    assert "3rds" in headers[-1] and all(len(row.split()) == 13 for row in rows)  # rank, name, 11 values


def test_one_round_is_worded_as_robocode_words_it(tmp_path):
    out = tmp_path / "results.txt"
    result = runner.invoke(app, ["battle", "SpinBot", "Walls", "--rounds", "1", "--seed", "1", "--results",
                                 str(out)])
    assert result.stdout.startswith("Results for 1 round\n") and out.read_text().startswith("Results for 1 round\n")


def test_a_draw_credits_each_robot_with_a_1st_as_robocode_does_and_says_so(tmp_path):
    # two SittingDucks are zapped for inactivity in the same turns and die together (real Robocode 1.9.3.9:
    # '2nd: sample.SittingDuck (2)\t0\t0\t0\t0\t0\t0\t0\t2\t0\t0' for both, over 2 rounds)
    out = tmp_path / "results.txt"
    result = runner.invoke(app, ["battle", "SittingDuck", "SittingDuck", "--rounds", "2", "--seed", "1",
                                 "--results", str(out)])
    assert result.exit_code == 0, result.output
    for line in out.read_text().splitlines()[2:]:
        assert line.split("\t")[1:] == ["0", "0", "0", "0", "0", "0", "0", "2", "0", "0", ""]
        assert line.startswith("2nd: SittingDuck")
    assert "2 rounds were draws (1, 2): the last robots died in the same turn" in result.stdout
    assert "each of them gets a 1st" in result.stdout and "share the lower place" in result.stdout


def test_a_one_robot_battle_plays_as_in_robocode_and_says_what_it_scored(tmp_path):
    # real Robocode 1.9.3.9 with only sample.SpinBot, 3 rounds: '1st: sample.SpinBot\t0\t...\t3\t0\t0', and
    # each round lasts 151 turns, the victory lap, as here
    out = tmp_path / "results.txt"
    result = runner.invoke(app, ["battle", "SpinBot", "--rounds", "3", "--seed", "1", "--results", str(out)])
    assert result.exit_code == 0, result.output
    assert out.read_text().splitlines()[2] == "1st: SpinBot\t0\t0\t0\t0\t0\t0\t0\t3\t0\t0\t"
    assert "One robot: as in Robocode, it wins each round from its first turn" in result.stdout


def test_battle_json_and_results_file(tmp_path):
    out = tmp_path / "results.txt"
    result = runner.invoke(app, ["battle", "Walls", "Fire", "--rounds", "2", "--seed", "3", "--json",
                                 "--results", str(out)])
    assert result.exit_code == 0, result.output
    data = json.loads(result.stdout)
    assert [r["name"] for r in data["robots"]] == [line.split("\t")[0].split(": ")[1]
                                                  for line in out.read_text().splitlines()[2:]]
    assert len(data["rounds"]) == 2 and all(r["turns"] > 0 for r in data["rounds"])
    assert {"survival", "last_survivor_bonus", "bullet_damage", "bullet_kill_bonus", "ram_damage",
            "ram_kill_bonus", "firsts", "seconds", "thirds"} <= set(data["robots"][0])


def test_same_seed_same_output():
    args = ["battle", "Crazy", "Tracker", "--rounds", "2", "--seed", "9", "--json"]
    assert runner.invoke(app, args).stdout == runner.invoke(app, args).stdout


def test_positions_fix_the_start():
    result = runner.invoke(app, ["battle", "SittingDuck", "SittingDuck", "--rounds", "1", "--positions",
                                 "(100,100,0),(700,500,90)", "--json"])
    assert result.exit_code == 0, result.output


def test_bad_input_gets_a_message_and_a_non_zero_exit():
    cases = {
        ("battle", "SpinBot", "NoSuchBot"): "NoSuchBot",
        ("battle", "SpinBot", "Walls", "--rounds", "0"): "at least one round",
        ("battle", "SpinBot", "Walls", "--width", "300"): "width must be between 400 and 5000",
        ("battle", "SpinBot", "Walls", "--positions", "(1,2)"): "a position is (x,y,heading)",
        ("battle", "SpinBot", "Walls", "--positions", "(nan,100,0),(?,?,?)"): "is not a finite number",
        ("battle", "SpinBot", "Walls", "--positions", "(100,100,0)"): "1 position(s) for 2 bot(s)",
        ("battle", "SpinBot", "Walls", "--positions", "(100,100,0),(?,?,?),(?,?,?)"): "3 position(s) for 2",
        ("battle", "SpinBot", "Walls", "--positions", "(900,100,0),(?,?,?)"): "x = 900 puts the tank off",
        ("battle", "SpinBot", "Walls", "--positions", "(100,5,0),(?,?,?)"): "y runs from 18 to 582",
        ("battle", "SpinBot", "Walls", "--results", "/no/such/folder/r.txt"): "the folder /no/such/folder does not",
        ("train", "lut", "--out", "/no/such/folder/t.npz"): "the folder /no/such/folder does not exist",
    }
    for args, message in cases.items():
        result = runner.invoke(app, list(args))
        assert result.exit_code != 0, args
        assert message in result.output, (args, result.output)
        assert "Traceback" not in result.output
    assert runner.invoke(app, ["battle"]).exit_code != 0


def test_bots_lists_the_samples():
    result = runner.invoke(app, ["bots"])
    assert result.exit_code == 0
    names = [line.split()[0] for line in result.stdout.splitlines()]
    for bot in ("SpinBot", "SmoothSpinBot", "Walls", "Tracker", "TrackFire", "Crazy", "Fire", "RamFire", "Corners",
                "SittingDuck", "MyFirstRobot", "VelociRobot", "Target"):
        assert bot in names


def test_importing_arena_loads_neither_pygame_nor_torch():
    code = "import sys, arena, bots; print('pygame' in sys.modules, 'torch' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.split() == ["False", "False"]


def test_a_bot_calling_sys_exit_is_stopped_and_the_battle_prints_its_results(tmp_path):
    bot = tmp_path / "unruly.py"
    bot.write_text(UNRULY_BOTS)
    result = runner.invoke(app, ["battle", f"{bot}:Exiter", "SpinBot", "--rounds", "2", "--seed", "1"])
    assert result.exit_code == 0, result.output
    assert results_rows(result.stdout)[1][0].startswith("1st: SpinBot")
    assert "warning: Exiter was stopped in round 1" in result.stderr and "SystemExit: 3" in result.stderr


def test_a_reader_that_goes_away_ends_the_battle_quietly_with_its_files_written(tmp_path):
    out = tmp_path / "results.txt"
    read_end, write_end = os.pipe()
    os.close(read_end)  # like '| head -1' once head has exited: every write to stdout fails
    try:
        done = tankarena("battle", "SpinBot", "Walls", "--rounds", "1", "--seed", "1", "--results", str(out),
                         stdout=write_end, stderr=subprocess.PIPE, text=True)
    finally:
        os.close(write_end)
    assert done.returncode == 141
    assert "Traceback" not in done.stderr and "Exception ignored" not in done.stderr
    assert out.read_text().startswith("Results for 1 round\n")


def test_a_thread_a_bot_left_running_does_not_keep_the_command_alive(tmp_path):
    bot = tmp_path / "unruly.py"
    bot.write_text(UNRULY_BOTS)
    done = tankarena("battle", f"{bot}:Threader", "SpinBot", "--rounds", "2", "--seed", "1", capture_output=True,
                     text=True)
    assert done.returncode == 0 and done.stdout.startswith("Results for 2 rounds")  # sandboxed: it died with it
    done = tankarena("battle", f"{bot}:Threader", "SpinBot", "--rounds", "2", "--seed", "1", "--no-sandbox",
                     capture_output=True, text=True)
    assert done.returncode == 0
    assert done.stdout.startswith("Results for 2 rounds")
    assert "a bot left 2 thread(s) running (sleeper, sleeper)" in done.stderr
    done = tankarena("tournament", "SpinBot", f"{bot}:Threader", "--rounds", "1", "--seed", "1", "--backend",
                     "serial", "--no-sandbox", "--out", str(tmp_path / "tournament"), capture_output=True,
                     text=True)
    assert done.returncode == 0
    assert (tmp_path / "tournament" / "summary.json").exists()
    assert "a bot left 1 thread(s) running" in done.stderr


def test_existing_outputs_are_kept_unless_forced_and_links_are_never_followed(tmp_path):
    results = tmp_path / "results.txt"
    results.write_text("an earlier battle\n")
    args = ["battle", "SpinBot", "Walls", "--rounds", "1", "--seed", "1", "--results", str(results)]
    refused = runner.invoke(app, args)
    assert refused.exit_code == 2 and "exists; add --force" in refused.output
    assert results.read_text() == "an earlier battle\n"
    forced = runner.invoke(app, [*args, "--force"])
    assert forced.exit_code == 0, forced.output
    assert results.read_text().startswith("Results for")
    target = tmp_path / "precious.txt"
    target.write_text("keep me\n")
    link = tmp_path / "link.txt"
    link.symlink_to(target)
    for option in ("--results", "--record"):
        linked = runner.invoke(app, ["battle", "SpinBot", "Walls", "--rounds", "1", option, str(link), "--force"])
        assert linked.exit_code == 2 and "symbolic link" in linked.output
    assert target.read_text() == "keep me\n"


def test_battle_plays_teams_with_one_results_row_per_team() -> None:
    result = runner.invoke(app, ["battle", "team:MyFirstTeam", "team:Duo=Walls,SpinBot", "--rounds", "1",
                                 "--seed", "1", "--json"])
    assert result.exit_code == 0, result.output
    data = json.loads(result.output)
    assert {r["name"] for r in data["robots"]} == {"MyFirstTeam (1)", "Duo (2)"}
    assert data["teams"]["Duo (2)"] == ["Walls", "SpinBot"]


def test_battle_refuses_an_unknown_team() -> None:
    result = runner.invoke(app, ["battle", "team:Nobody", "Walls"])
    assert result.exit_code != 0
    assert "team:Name=botA,botB" in result.output
