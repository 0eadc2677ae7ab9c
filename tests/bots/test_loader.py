"""Tests for bots.loader: built-in names, files and modules, and every way a spec can be wrong."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

from bots.loader import BotLoadError, load_bot_class
from bots.robot import Robot
from bots.samples import SAMPLE_BOTS, SAMPLE_DESCRIPTIONS, describe

BOT_FILE = """\
from bots import AdvancedRobot, Robot


class {name}(AdvancedRobot):
    tag = {tag!r}

    def run(self) -> None:
        while True:
            self.ahead(100)
"""

TWO_BOTS = """\
from bots import AdvancedRobot, Robot


class Alpha(Robot):
    pass


class Beta(AdvancedRobot):
    pass


class Helper:
    pass


def make_bot():
    return Alpha
"""


def write(tmp_path: Path, name: str, text: str) -> Path:
    """Write `text` to tmp_path/name and return the path."""
    path = tmp_path / name
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text)
    return path


# --- registry -----------------------------------------------------------------------------------------------


def test_registry_lists_every_sample_with_a_description() -> None:
    expected = {
        "SpinBot", "Walls", "Tracker", "TrackFire", "Crazy", "Fire", "RamFire", "Corners",
        "SittingDuck", "MyFirstRobot", "VelociRobot", "Target", "SmoothSpinBot", "MyFirstJuniorRobot", "BorderGuard",
        "MyFirstLeader", "MyFirstDroid",
    }  # fmt: skip
    assert set(SAMPLE_BOTS) == expected
    assert set(SAMPLE_DESCRIPTIONS) == expected
    assert all(d and "\n" not in d for d in SAMPLE_DESCRIPTIONS.values())
    assert describe("SpinBot") == SAMPLE_DESCRIPTIONS["SpinBot"]


@pytest.mark.parametrize("name", list(SAMPLE_BOTS))
def test_every_builtin_loads_as_its_class(name: str) -> None:
    cls = load_bot_class(name)
    assert cls.__name__ == name
    assert issubclass(cls, Robot)
    assert f"{cls.__module__}:{cls.__qualname__}" == SAMPLE_BOTS[name]


# --- built-in names -----------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "spec", ["SpinBot", "spinbot", "SPINBOT", "sample.SpinBot", "Sample.spinbot", " SpinBot "]
)
def test_builtin_names_are_case_insensitive_and_accept_robocode_prefix(spec: str) -> None:
    assert load_bot_class(spec) is load_bot_class("SpinBot")


def test_builtin_kinds() -> None:
    from bots import AdvancedRobot, RateControlRobot

    assert issubclass(load_bot_class("VelociRobot"), RateControlRobot)
    assert issubclass(load_bot_class("SpinBot"), AdvancedRobot)
    assert not issubclass(load_bot_class("Walls"), AdvancedRobot)


@pytest.mark.parametrize("spec", ["NoSuchBot", "sample.Nope", "Spin Bot"])
def test_unknown_builtin_lists_the_builtins(spec: str) -> None:
    with pytest.raises(BotLoadError) as info:
        load_bot_class(spec)
    message = str(info.value)
    assert "\n" not in message
    assert repr(spec) in message
    assert "SpinBot" in message and "Walls" in message and "Target" in message


def test_empty_spec() -> None:
    with pytest.raises(BotLoadError, match="empty"):
        load_bot_class("   ")


def test_bot_load_error_is_a_value_error() -> None:
    with pytest.raises(ValueError):
        load_bot_class("NoSuchBot")


# --- files --------------------------------------------------------------------------------------------------


def test_file_with_class(tmp_path: Path) -> None:
    path = write(tmp_path, "mybot.py", BOT_FILE.format(name="MyBot", tag="a"))
    cls = load_bot_class(f"{path}:MyBot")
    assert cls.__name__ == "MyBot"
    assert issubclass(cls, Robot)
    assert cls.tag == "a"


def test_file_alone_with_one_bot_class(tmp_path: Path) -> None:
    path = write(tmp_path, "mybot.py", BOT_FILE.format(name="MyBot", tag="a"))
    assert load_bot_class(str(path)).__name__ == "MyBot"


def test_relative_file_path(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    write(tmp_path, "sub/rel_bot.py", BOT_FILE.format(name="RelBot", tag="r"))
    monkeypatch.chdir(tmp_path)
    assert load_bot_class("sub/rel_bot.py:RelBot").__name__ == "RelBot"
    assert load_bot_class("sub/rel_bot.py").__name__ == "RelBot"


def test_two_files_with_the_same_stem_do_not_clash(tmp_path: Path) -> None:
    first = write(tmp_path, "a/bot.py", BOT_FILE.format(name="Bot", tag="first"))
    second = write(tmp_path, "b/bot.py", BOT_FILE.format(name="Bot", tag="second"))
    cls1 = load_bot_class(f"{first}:Bot")
    cls2 = load_bot_class(f"{second}:Bot")
    assert (cls1.tag, cls2.tag) == ("first", "second")
    assert cls1.__module__ != cls2.__module__
    assert sys.modules[cls1.__module__].__file__ == str(first.resolve())
    assert sys.modules[cls2.__module__].__file__ == str(second.resolve())


def test_file_that_shares_a_name_with_a_real_module(tmp_path: Path) -> None:
    path = write(tmp_path, "json.py", BOT_FILE.format(name="JsonBot", tag="j"))
    assert load_bot_class(str(path)).__name__ == "JsonBot"
    import json

    assert hasattr(json, "dumps")


def test_file_with_several_bot_classes_needs_a_name(tmp_path: Path) -> None:
    path = write(tmp_path, "two.py", TWO_BOTS)
    with pytest.raises(BotLoadError) as info:
        load_bot_class(str(path))
    message = str(info.value)
    assert "(Alpha, Beta)" in message  # the imported base classes are not listed
    assert load_bot_class(f"{path}:Beta").__name__ == "Beta"


def test_file_without_bot_classes(tmp_path: Path) -> None:
    path = write(tmp_path, "nobot.py", "class Helper:\n    pass\n")
    with pytest.raises(BotLoadError, match="no bot class"):
        load_bot_class(str(path))


def test_missing_file(tmp_path: Path) -> None:
    missing = tmp_path / "missing.py"
    for spec in (str(missing), f"{missing}:Bot"):
        with pytest.raises(BotLoadError, match="no such file"):
            load_bot_class(spec)


def test_directory_named_like_a_file(tmp_path: Path) -> None:
    (tmp_path / "dir.py").mkdir()
    with pytest.raises(BotLoadError, match="directory"):
        load_bot_class(str(tmp_path / "dir.py"))


def test_missing_class_in_file_lists_the_bot_classes(tmp_path: Path) -> None:
    path = write(tmp_path, "two.py", TWO_BOTS)
    with pytest.raises(BotLoadError) as info:
        load_bot_class(f"{path}:Gamma")
    message = str(info.value)
    assert "'Gamma'" in message and "Alpha, Beta" in message


@pytest.mark.parametrize("name", ["Helper", "make_bot"])
def test_class_that_is_not_a_bot(tmp_path: Path, name: str) -> None:
    path = write(tmp_path, "two.py", TWO_BOTS)
    with pytest.raises(BotLoadError) as info:
        load_bot_class(f"{path}:{name}")
    message = str(info.value)
    assert "not a bot" in message and "Alpha, Beta" in message


def test_syntax_error_in_file(tmp_path: Path) -> None:
    path = write(tmp_path, "broken.py", "from bots import Robot\n\nclass Broken(Robot)\n    pass\n")
    with pytest.raises(BotLoadError) as info:
        load_bot_class(f"{path}:Broken")
    message = str(info.value)
    assert "syntax error" in message and "line 3" in message and "\n" not in message


def test_exception_while_loading_file(tmp_path: Path) -> None:
    path = write(tmp_path, "boom.py", "raise RuntimeError('boom\\nsecond line')\n")
    with pytest.raises(BotLoadError) as info:
        load_bot_class(str(path))
    message = str(info.value)
    assert "RuntimeError" in message and "boom" in message and "\n" not in message
    assert not [n for n in sys.modules if n.startswith("tankarena_bot_files.boom_")]


def test_file_with_missing_import(tmp_path: Path) -> None:
    path = write(tmp_path, "needs.py", "import no_such_module_xyz\n")
    with pytest.raises(BotLoadError, match="ModuleNotFoundError"):
        load_bot_class(str(path))


def test_reloading_a_file_gives_a_fresh_class(tmp_path: Path) -> None:
    path = write(tmp_path, "mybot.py", BOT_FILE.format(name="MyBot", tag="old"))
    old = load_bot_class(str(path))
    path.write_text(BOT_FILE.format(name="MyBot", tag="new"))
    new = load_bot_class(str(path))
    assert (old.tag, new.tag) == ("old", "new")


# --- modules ------------------------------------------------------------------------------------------------


def test_package_module_class() -> None:
    cls = load_bot_class("bots.samples.walls:Walls")
    assert cls.__name__ == "Walls" and cls.__module__ == "bots.samples.walls"
    assert load_bot_class("Walls") is load_bot_class("Walls")  # built-in samples keep no module state
    assert cls is not load_bot_class("bots.samples.walls:Walls")  # executed afresh: statics per battle


def test_a_module_spec_is_executed_afresh_each_time(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """A bot's module-level state starts over with each load (each tournament match loads its bots anew)."""
    write(tmp_path, "statepkg/__init__.py", "")
    write(tmp_path, "statepkg/keeper.py", "from bots import Robot\nSEEN = []\n\n\nclass Keeper(Robot):\n"
                                           "    def run(self):\n        SEEN.append(1)\n")
    monkeypatch.syspath_prepend(str(tmp_path))
    first = load_bot_class("statepkg.keeper:Keeper")
    first.run.__globals__["SEEN"].append("from an earlier match")
    assert load_bot_class("statepkg.keeper:Keeper").run.__globals__["SEEN"] == []


def test_a_module_body_that_never_ends_is_a_load_error(tmp_path: Path) -> None:
    path = write(tmp_path, "forever.py", "from bots import Robot\n\nwhile True:\n    pass\n")
    # 0.2 s of CPU, or (on a machine too busy to give it that) the 0.6-s wall-clock backstop, whichever comes first
    with pytest.raises(BotLoadError, match=r"'.*forever\.py' did not finish loading: its module body (used more "
                                           r"than 0\.2 s of CPU time|ran for more than 0\.6 s of wall-clock)"):
        load_bot_class(str(path), time_limit=0.2)


def test_a_module_body_that_sleeps_for_ever_is_a_load_error(tmp_path: Path) -> None:
    path = write(tmp_path, "sleepy.py", "import time\n\ntime.sleep(1000)\n")
    with pytest.raises(BotLoadError, match="sleepy.py' did not finish loading: .* wall-clock"):
        load_bot_class(str(path), time_limit=0.1)


def test_module_on_sys_path(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    write(tmp_path, "mypkg/__init__.py", "")
    write(tmp_path, "mypkg/strong.py", BOT_FILE.format(name="Strong", tag="s"))
    monkeypatch.syspath_prepend(str(tmp_path))
    assert load_bot_class("mypkg.strong:Strong").tag == "s"


def test_missing_module() -> None:
    with pytest.raises(BotLoadError) as info:
        load_bot_class("no_such_pkg.mod:Bot")
    assert "no_such_pkg.mod" in str(info.value)


def test_missing_class_in_module() -> None:
    with pytest.raises(BotLoadError) as info:
        load_bot_class("bots.samples.walls:Wallz")
    message = str(info.value)
    assert "'Wallz'" in message and "Walls" in message


def test_module_attribute_that_is_not_a_bot() -> None:
    with pytest.raises(BotLoadError, match="not a bot"):
        load_bot_class("bots.samples.smooth_spin_bot:steer")


def test_syntax_error_in_module(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    write(tmp_path, "badpkg/__init__.py", "")
    write(tmp_path, "badpkg/bad.py", "def (:\n")
    monkeypatch.syspath_prepend(str(tmp_path))
    with pytest.raises(BotLoadError, match="syntax error.*line 1"):
        load_bot_class("badpkg.bad:Bot")


@pytest.mark.parametrize("spec", ["bots.samples.walls:", ":Walls"])
def test_incomplete_module_spec(spec: str) -> None:
    with pytest.raises(BotLoadError):
        load_bot_class(spec)


def test_learned_brain_specs_go_to_the_brains_loader(tmp_path) -> None:
    with pytest.raises(BotLoadError, match="no table file"):
        load_bot_class(f"lut:{tmp_path / 'missing.npz'}")
    bad = tmp_path / "model.pt"
    bad.write_bytes(b"not a model")
    with pytest.raises(BotLoadError, match="cannot load 'nn:"):
        load_bot_class(f"nn:{bad}")


def test_a_bot_file_can_import_its_neighbours(tmp_path) -> None:
    (tmp_path / "aiming_helpers_xyz.py").write_text("POWER = 2.5\n")
    (tmp_path / "helped_bot.py").write_text(
        "from aiming_helpers_xyz import POWER\nfrom bots import Robot\n\n\nclass Helped(Robot):\n    power = POWER\n")
    cls = load_bot_class(f"{tmp_path / 'helped_bot.py'}:Helped")
    assert cls.power == 2.5
    assert str(tmp_path) not in sys.path


def test_a_bot_file_that_calls_sys_exit_is_a_load_error(tmp_path: Path) -> None:
    path = write(tmp_path, "quitter.py", "import sys\nsys.exit(3)\n")
    with pytest.raises(BotLoadError, match="SystemExit: 3"):
        load_bot_class(f"{path}:Quitter")
