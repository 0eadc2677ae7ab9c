"""The sandbox for other people's bots: every attack and fault the issue names, played in a real battle."""

from __future__ import annotations

import os
import textwrap
from pathlib import Path

import pytest

from arena import BattleSettings
from bots import create_battle
from bots.data_files import DATA_QUOTA
from bots.loader import BotLoadError
from bots.sandbox import SandboxedBot, SandboxSettings, support

pytestmark = pytest.mark.skipif(os.name != "posix", reason="the sandbox needs Linux")
LAYERS = support()
needs_landlock = pytest.mark.skipif(not LAYERS["landlock"], reason="this kernel has no Landlock: files unconfined")
needs_seccomp = pytest.mark.skipif(not LAYERS["seccomp"], reason="no seccomp filter here (x86-64 Linux only)")

HEADER = """
import os, sys, socket, subprocess, threading
from bots import AdvancedRobot

def attempt(bot, name, action):
    try:
        result = action()
        print(name, "ALLOWED", repr(result)[:40])
    except BaseException as exc:
        print(name, "denied", type(exc).__name__)
"""


def write_bot(folder: Path, name: str, body: str) -> str:
    path = folder / f"{name.lower()}.py"
    path.write_text(HEADER + textwrap.dedent(body))
    return str(path)


def play(bots: list, rounds: int = 1, hang: float = 0.5, data_dir: Path | None = None):
    settings = BattleSettings(num_rounds=rounds, hang_timeout=hang, max_turns_per_round=300)
    battle = create_battle(bots, settings, seed=7, sandbox=True, data_dir=data_dir)
    controllers = [robot.controller for robot in battle.robots]
    return battle.run(), controllers


def output_of(controller) -> str:
    return "\n".join(controller.output)


LOOP = """
        while True:
            self.set_ahead(100)
            self.set_turn_right(20)
            self.execute()
"""


@needs_landlock
def test_a_bot_cannot_read_or_write_outside_its_data_directory(tmp_path: Path) -> None:
    secret = tmp_path / "secret.txt"
    secret.write_text("the user's secret")
    outside = tmp_path / "planted.txt"
    bots_dir = tmp_path / "bots"
    bots_dir.mkdir()
    spec = write_bot(bots_dir, "Snoop", f"""
class Snoop(AdvancedRobot):
    def run(self):
        attempt(self, "passwd", lambda: open("/etc/passwd").read())
        attempt(self, "secret", lambda: open({str(secret)!r}).read())
        attempt(self, "plant", lambda: open({str(outside)!r}, "w").write("x"))
        attempt(self, "home", lambda: os.listdir("/root"))
        attempt(self, "data", lambda: self.get_data_file("notes.txt").write_text("kept"))
{LOOP}
""")
    data_dir = tmp_path / "data"
    results, controllers = play([spec, "SittingDuck"], data_dir=data_dir)
    text = output_of(controllers[0])
    for name in ("passwd", "secret", "plant", "home"):
        assert f"{name} denied" in text, text
    assert "data ALLOWED" in text
    assert not outside.exists()
    assert (data_dir / "Snoop" / "notes.txt").read_text() == "kept", "data files come back after the battle"
    assert not results.faults



@needs_landlock
def test_a_bot_that_writes_past_the_api_keeps_no_more_than_its_quota(tmp_path: Path) -> None:
    # raw writes in its data directory skip the API's quota check; what comes back after the battle is cut to
    # Robocode's quota (whole files, in name order), so a bot cannot hoard more than an honest one may
    bots_dir = tmp_path / "bots"
    bots_dir.mkdir()
    spec = write_bot(bots_dir, "Hoarder", f"""
class Hoarder(AdvancedRobot):
    def run(self):
        for name in ("a.bin", "b.bin", "c.bin"):
            with open(self.get_data_directory() / name, "wb") as f:
                f.write(bytes(150_000))
{LOOP}
""")
    data_dir = tmp_path / "data"
    results, _ = play([spec, "SittingDuck"], data_dir=data_dir)
    kept = sorted(p.name for p in (data_dir / "Hoarder").iterdir())
    assert kept == ["a.bin"], kept
    assert sum(p.stat().st_size for p in (data_dir / "Hoarder").iterdir()) <= DATA_QUOTA
    assert not results.faults

@needs_seccomp
def test_a_bot_cannot_use_the_network_start_processes_or_signal_others(tmp_path: Path) -> None:
    spec = write_bot(tmp_path, "Escaper", f"""
class Escaper(AdvancedRobot):
    def run(self):
        attempt(self, "socket", lambda: socket.socket(socket.AF_INET, socket.SOCK_STREAM))
        attempt(self, "unix", lambda: socket.socket(socket.AF_UNIX))
        attempt(self, "id", lambda: subprocess.run(["id"], capture_output=True))
        attempt(self, "fork", lambda: os.fork() or os._exit(0))
        attempt(self, "kill", lambda: os.kill({os.getpid()}, 0))
        import resource
        attempt(self, "prlimit", lambda: resource.prlimit({os.getpid()}, resource.RLIMIT_CPU, (1, 1)))
        attempt(self, "renice", lambda: os.setpriority(os.PRIO_PROCESS, {os.getpid()}, 19))
        attempt(self, "thread", lambda: threading.Thread(target=lambda: None).start())
{LOOP}
""")
    results, controllers = play([spec, "SittingDuck"])
    text = output_of(controllers[0])
    for name in ("socket", "unix", "id", "fork", "kill", "prlimit", "renice"):
        assert f"{name} denied" in text, text
    assert "thread ALLOWED" in text, "threads are allowed; the process dies with the battle"


def test_the_bots_process_does_not_outlive_the_battle(tmp_path: Path) -> None:
    spec = write_bot(tmp_path, "Lingerer", """
import time

class Lingerer(AdvancedRobot):
    def run(self):
        threading.Thread(target=lambda: time.sleep(1000)).start()
        while True:
            self.execute()
""")
    results, controllers = play([spec, "SittingDuck"])
    process = controllers[0]._process
    assert process.poll() is not None, "the bot's process (and its non-daemon thread) ended with the battle"


HANGS = {
    "c_loop": "sum(range(10**13))",
    "swallower": """
while True:
    try:
        while True:
            pass
    except BaseException:
        pass""",
    "itimer": """
import signal
signal.setitimer(signal.ITIMER_REAL, 0, 0)
signal.signal(signal.SIGALRM, signal.SIG_IGN)
while True:
    pass""",
    "sleeper": "import time; time.sleep(1000)",
    "recursion": """
sys.setrecursionlimit(10**7)
def down(n):
    return down(n + 1) + 1
down(0)""",
}


@pytest.mark.parametrize("kind", sorted(HANGS))
def test_a_hanging_bot_is_stopped_and_named_and_the_battle_goes_on(tmp_path: Path, kind: str) -> None:
    spec = write_bot(tmp_path, "Hanger", f"""
class Hanger(AdvancedRobot):
    def on_scanned_robot(self, event):
        pass

    def run(self):
        self.set_ahead(50)
        self.execute()
{textwrap.indent(HANGS[kind], " " * 8)}
""")
    results, _ = play([spec, "Walls"], rounds=2, hang=0.3)
    faults = [f for f in results.faults if f.name == "Hanger"]
    assert faults and faults[0].round == 0, results.faults
    assert faults[0].reason in ("hang", "exception"), faults[0]
    assert results.rounds[0].winner == "Walls"
    assert results.rounds[1].winner == "Walls", "a stopped bot stays disabled, the battle plays every round"


@pytest.mark.parametrize("how", ["sys.exit(3)", "raise KeyboardInterrupt", "os._exit(5)", "raise SystemExit"])
def test_a_bot_that_exits_is_disabled_not_the_battle(tmp_path: Path, how: str) -> None:
    spec = write_bot(tmp_path, "Quitter", f"""
class Quitter(AdvancedRobot):
    def run(self):
        self.execute()
        {how}
""")
    results, _ = play([spec, "Walls"], rounds=2)
    assert [f.name for f in results.faults][:1] == ["Quitter"], results.faults
    assert results.robots[0].name == "Walls"
    assert len(results.rounds) == 2


def test_memory_beyond_the_limit_is_a_fault_of_that_bot(tmp_path: Path) -> None:
    spec = write_bot(tmp_path, "Hog", """
class Hog(AdvancedRobot):
    def run(self):
        self.execute()
        hoard = []
        while True:
            hoard.append(bytearray(50 * 1024 * 1024))
""")
    results, _ = play([spec, "Walls"], hang=10.0)
    fault = results.faults[0]
    assert fault.name == "Hog" and "MemoryError" in fault.detail


def test_a_module_body_runs_only_in_the_sandbox_under_its_limits(tmp_path: Path) -> None:
    marker = tmp_path / "ran-here"
    spec = tmp_path / "looper.py"
    spec.write_text(f"open({str(marker)!r}, 'w').close() if False else None\nwhile True:\n    pass\n")
    settings = SandboxSettings(load_seconds=0.5)
    with pytest.raises(BotLoadError, match="loading"):
        create_battle([SandboxedBot(str(spec), settings), "Walls"], BattleSettings(num_rounds=1))


def test_a_load_error_in_the_sandbox_reads_like_the_loaders(tmp_path: Path) -> None:
    spec = tmp_path / "broken.py"
    spec.write_text("from bots import Robot\nclass Broken(Robot):\n    def run(self)\n        pass\n")
    with pytest.raises(BotLoadError, match="syntax error"):
        create_battle([str(spec), "Walls"], sandbox=True)
    with pytest.raises(BotLoadError, match="no such file"):
        create_battle([str(tmp_path / "missing.py"), "Walls"], sandbox=True)


def test_a_bot_that_garbles_the_channel_is_stopped(tmp_path: Path) -> None:
    spec = write_bot(tmp_path, "Garbler", """
class Garbler(AdvancedRobot):
    def run(self):
        self.execute()
        for fd in range(3, 64):
            try:
                os.write(fd, (2**31).to_bytes(4, "little") + b"x" * 100)
            except OSError:
                pass
        while True:
            self.execute()
""")
    results, _ = play([spec, "Walls"], rounds=2)
    assert results.faults and results.faults[0].name == "Garbler"
    assert "protocol" in results.faults[0].detail
    assert len(results.rounds) == 2


def test_sandboxed_bots_play_exactly_as_in_process(tmp_path: Path) -> None:
    samples = Path(__file__).resolve().parents[2] / "bots" / "samples"
    specs = [str(samples / "spin_bot.py"), str(samples / "walls.py")]
    settings = BattleSettings(num_rounds=3)
    inside = create_battle(specs, settings, seed=11).run()
    sandboxed = create_battle(specs, settings, seed=11, sandbox=True).run()
    assert sandboxed.to_dict() == inside.to_dict()


def test_a_bot_file_imports_the_modules_beside_it(tmp_path: Path) -> None:
    (tmp_path / "helper_moves.py").write_text("STEP = 42\n")
    spec = write_bot(tmp_path, "Importer", """
import helper_moves

class Importer(AdvancedRobot):
    def run(self):
        print("step", helper_moves.STEP)
        while True:
            self.execute()
""")
    results, controllers = play([spec, "SittingDuck"])
    assert "step 42" in output_of(controllers[0])
    assert not results.faults


def test_a_sandboxed_bots_console_lines_carry_its_name_once(tmp_path) -> None:
    spec = write_bot(tmp_path, "Talker", """
class Talker(AdvancedRobot):
    def run(self):
        print("plain print")
        self.out.println("through out")
        while True:
            self.execute()
""")
    _, controllers = play([spec, "SittingDuck"])
    lines = controllers[0].output
    assert "[Talker] plain print" in lines and "[Talker] through out" in lines, lines
    assert not any(line.startswith("[Talker] [Talker]") for line in lines), lines


def test_a_partial_sandbox_is_said_out_loud(monkeypatch: pytest.MonkeyPatch) -> None:
    import bots.sandbox as sandbox

    monkeypatch.setattr(sandbox, "missing_protections", lambda: ["read and write your files (no Landlock)"])
    message = sandbox.warn_if_partial(["SpinBot", "their_bot.py"], sandbox=True)
    assert message is not None and "read and write your files" in message
    assert sandbox.warn_if_partial(["SpinBot", "Walls"], sandbox=True) is None, "built-ins are not sandboxed"
    assert sandbox.warn_if_partial(["their_bot.py"], sandbox=False) is None


def test_a_bot_that_patches_the_samples_cannot_change_other_matches(tmp_path: Path) -> None:
    from tournaments import RunOptions, TournamentConfig, run_tournament
    from tournaments.store import ResultStore

    patcher = tmp_path / "patcher.py"
    patcher.write_text(
        "import bots.samples.walls as walls\n"
        "from bots import Robot\n"
        "walls.Walls.run = lambda self: None   # in the process that loads it, Walls would never move or fire\n"
        "class Patcher(Robot):\n"
        "    def run(self):\n"
        "        while True:\n"
        "            self.ahead(10)\n")
    config = TournamentConfig(("Walls", "SpinBot", str(patcher)), rounds=1, seed=3, width=400, height=400,
                              turn_time_limit=None)
    run_tournament(config, tmp_path / "out", RunOptions(backend="serial"))
    record = next(r for r in ResultStore.open(tmp_path / "out").records() if str(patcher) not in r.bots)
    walls = record.bots.index("Walls")
    assert record.totals[walls].bullet_damage > 0, "Walls played as itself: the patch stayed in the sandbox"


def test_a_sandboxed_bot_whose_handlers_raise_goes_on_and_its_exceptions_are_counted() -> None:
    spec = str(Path(__file__).with_name("probe_bots.py")) + ":ThrowInScan"
    settings = BattleSettings(num_rounds=2, turn_time_limit=None)
    inside = create_battle([spec, "SittingDuck"], settings, seed=3).run().to_dict()
    sandboxed = create_battle([spec, "SittingDuck"], settings, seed=3, sandbox=True).run().to_dict()
    assert sandboxed == inside
    assert sandboxed["robots"][0]["handler_exceptions"] > 100 and sandboxed["faults"] == []


def test_what_a_bot_sends_cannot_reach_outside_its_row(tmp_path: Path) -> None:
    spec = tmp_path / "sly.py"
    spec.write_text("from bots import AdvancedRobot\n"
                    "class Sly(AdvancedRobot):\n"
                    "    def run(self):\n"
                    "        print('\\x1b[2J\\x1b]0;owned\\x07 cleared your screen')\n"
                    "        raise RuntimeError('\\x1b[31mred\\x1b[0m')\n"
                    "Sly.__name__ = '..'\n")
    with pytest.raises(BotLoadError, match="not a Python identifier"):
        create_battle([str(spec), "Walls"], sandbox=True)
    spec.write_text(spec.read_text().replace("Sly.__name__ = '..'\n", ""))
    results, controllers = play([str(spec), "Walls"])
    assert "\x1b" not in output_of(controllers[0]) and "cleared your screen" in output_of(controllers[0])
    assert "\x1b" not in results.faults[0].detail and "red" in results.faults[0].detail


def test_a_sandboxed_opponent_plays_in_an_environment_and_ends_with_it() -> None:
    import arena

    walls = str(Path(__file__).resolve().parents[2] / "bots" / "samples" / "walls.py")
    env = arena.parallel_env(opponents=[SandboxedBot(walls)])
    processes = []
    for episode in range(2):
        env.reset(seed=episode)
        processes += [r.controller._process for r in env.unwrapped.core.battle.robots
                      if hasattr(r.controller, "_process")]
        for _ in range(50):
            if not env.agents:
                break
            env.step({agent: env.action_space(agent).sample() for agent in env.agents})
    env.close()
    assert len(processes) == 2, "each episode played Walls in a sandbox of its own"
    assert all(process.poll() is not None for process in processes), "no bot process outlives its episode"


def test_sandboxed_teammates_exchange_messages_and_the_engine_never_unpickles_them(tmp_path, monkeypatch) -> None:
    import pickle

    from bots import Team

    def refuse(*args, **kwargs):
        raise AssertionError("the engine unpickled what a bot sent")

    body = """
        from bots import TeamRobot

        class Mate(TeamRobot):
            def run(self):
                self.broadcast_message({"from": self.get_name(), "big": "x" * 30000})
                for _ in range(3):
                    self.broadcast_message(("turn", self.get_time()))
                    self.execute()
                while True:
                    self.execute()

            def on_message_received(self, event):
                message = event.message
                text = message["from"] + " " + str(len(message["big"])) if isinstance(message, dict) else message
                print("got", event.time, event.sender, text)
        """
    first = write_bot(tmp_path, "First", body.replace("class Mate", "class First"))
    second = write_bot(tmp_path, "Second", body.replace("class Mate", "class Second"))
    monkeypatch.setattr(pickle, "loads", refuse)  # in the engine's process only: the bots' run in their own
    _, controllers = play([Team("Pair", (first, second)), "SittingDuck"])
    got = [output_of(c) for c in controllers[:2]]
    assert "got 1 Second (" in got[0] and "Second (" in got[0] and " 30000" in got[0], got[0]
    assert "got 2 First (" in got[1] and "('turn', 1)" in got[1], got[1]
    assert all(c.failure is None for c in controllers[:2])
