"""Turn a bot spec ("SpinBot", "path/to/file.py:Class", "package.module:Class") into a bot class."""

from __future__ import annotations

import hashlib
import importlib
import importlib.abc
import importlib.util
import inspect
import sys
from pathlib import Path
from types import ModuleType

from arena.watchdog import BotTimeout, Watchdog
from bots.samples import SAMPLE_BOTS

__all__ = ["BotLoadError", "is_code_spec", "load_bot_class", "split_code_spec"]

# Modules loaded from files live under this prefix, one name per resolved path.
FILE_MODULE_PREFIX = "tankarena_bot_files"


class BotLoadError(ValueError):
    """A bot spec that names no loadable bot class; the message says what was wrong and what exists."""


SPEC_PREFIXES: dict[str, str] = {
    "lut": "brains.specs:load_brain_bot",
    "nn": "brains.specs:load_brain_bot",
    "java": "bots.java:load_java_bot",
}
"""Spec prefixes served by other loaders (``lut:table.npz``, ``nn:model.pt``, ``java:pkg.Bot``): prefix ->
``module:function``.

The loader looks the function up by name only when such a spec is given, so ``bots`` never imports the learners
(the dependencies still point one way: arena <- bots <- brains)."""


LOAD_TIME_LIMIT = 20.0
"""Seconds of CPU time a bot's module may take to load (its module body runs under the hang watchdog; the
wall-clock backstop is 3 times as long)."""


def load_bot_class(spec: str, time_limit: float = LOAD_TIME_LIMIT) -> type:
    """Load the bot class named by `spec`: a built-in name, `file.py[:Class]` or `package.module:Class`.

    A file or a ``package.module`` is executed afresh at each call (a new module object, so a bot's module-level
    state starts over), within ``time_limit`` seconds of CPU time.
    """
    watchdog = Watchdog(time_limit, 3 * time_limit)
    with watchdog:
        return _load(spec, watchdog)


def _load(spec: str, watchdog: Watchdog) -> type:
    text = spec.strip()
    if not text:
        raise BotLoadError(f"empty bot spec; built-in bots: {_builtin_list()}")
    prefix, colon, rest = text.partition(":")
    if colon and prefix.strip().casefold() in SPEC_PREFIXES:
        return _load_prefixed(prefix.strip().casefold(), rest, spec)
    file_part, colon, class_name = text.rpartition(":")
    if colon and file_part.endswith(".py"):
        return _load_from_file(Path(file_part), class_name.strip() or None, spec, watchdog)
    if text.endswith(".py"):
        return _load_from_file(Path(text), None, spec, watchdog)
    if colon:
        return _load_from_module(file_part.strip(), class_name.strip(), spec, watchdog)
    return _load_builtin(text)


def split_code_spec(spec: str) -> tuple[str, str]:
    """What a spec names: ('file', path), ('module', package.module), ('builtin', name) or ('data', spec).

    'data' is a learned bot (``lut:``, ``nn:``): a table or weights played by the project's own code; or a
    compiled Java robot (``java:``), which runs in the JVM, not in a sandbox.
    """
    text = spec.strip()
    prefix, colon, _ = text.partition(":")
    if colon and prefix.strip().casefold() in SPEC_PREFIXES:
        return "data", text
    file_part, colon, _ = text.rpartition(":")
    if colon and file_part.endswith(".py"):
        return "file", file_part
    if text.endswith(".py"):
        return "file", text
    if colon:
        return "module", file_part.strip()
    return "builtin", text


def is_code_spec(spec: str) -> bool:
    """Whether ``spec`` names code from outside the project (a file or module): the bots a sandbox is for."""
    return split_code_spec(spec)[0] in ("file", "module")


def _load_prefixed(prefix: str, rest: str, spec: str) -> type:
    """A bot served by another package's loader function (a learned brain, for ``lut:`` and ``nn:``)."""
    module_name, _, function_name = SPEC_PREFIXES[prefix].partition(":")
    try:
        loader = getattr(importlib.import_module(module_name), function_name)
    except ImportError as exc:
        raise BotLoadError(f"{spec!r} needs {module_name}, which cannot be imported: {exc}") from None
    try:
        return loader(spec)
    except (ValueError, OSError) as exc:
        raise BotLoadError(_one_line(f"cannot load {spec!r}: {exc}")) from None


def _one_line(message: str) -> str:
    """Collapse a message onto one line."""
    return " ".join(message.split())


def _builtin_list() -> str:
    """The built-in bot names, comma-separated."""
    return ", ".join(SAMPLE_BOTS)


def _normalise(name: str) -> str:
    """Built-in lookup key: case-insensitive, Robocode's "sample." prefix and underscores dropped."""
    key = name.strip().casefold()
    key = key.removeprefix("sample.")
    return key.replace("_", "").replace("-", "")


def _load_builtin(name: str) -> type:
    """Load a built-in sample bot by name ("SpinBot", "spinbot", "sample.SpinBot")."""
    by_key = {_normalise(n): n for n in SAMPLE_BOTS}
    found = by_key.get(_normalise(name))
    if found is None:
        raise BotLoadError(
            f"unknown bot {name!r}: not a built-in bot ({_builtin_list()}); "
            "for your own bot use path/to/file.py[:Class] or package.module:Class"
        )
    module_name, _, class_name = SAMPLE_BOTS[found].partition(":")
    return _load_from_module(module_name, class_name, name)


def _load_from_module(module_name: str, class_name: str, spec: str, watchdog: Watchdog | None = None) -> type:
    """Import `module_name` and return its bot class `class_name`; with a watchdog, a fresh copy of the module."""
    if not module_name or not class_name:
        raise BotLoadError(f"bad bot spec {spec!r}: expected package.module:ClassName")
    try:
        module = importlib.import_module(module_name) if watchdog is None else _fresh_module(module_name, watchdog)
    except SyntaxError as e:
        raise BotLoadError(_one_line(f"syntax error in module {module_name!r}: {_syntax_detail(e)}")) from e
    except BotLoadError:
        raise
    except (Exception, SystemExit) as e:  # a bot's sys.exit() at import is a broken bot, not an exit
        raise BotLoadError(
            _one_line(f"cannot import module {module_name!r} for bot {spec!r}: {type(e).__name__}: {e}")
        ) from e
    return _pick_class(module, class_name, f"module {module_name!r}")


def _fresh_module(module_name: str, watchdog: Watchdog) -> ModuleType:
    """A new copy of `module_name`, executed now (its package and the modules it imports are the usual ones)."""
    found = importlib.util.find_spec(module_name)
    if found is None or found.loader is None:
        raise ModuleNotFoundError(f"No module named {module_name!r}")
    module = importlib.util.module_from_spec(found)
    previous = sys.modules.get(module_name)
    sys.modules[module_name] = module  # while it runs, as for an import (dataclasses look their module up)
    try:
        _run_module_body(found.loader, module, f"module {module_name!r}", watchdog)
    finally:
        if previous is None:
            sys.modules.pop(module_name, None)
        else:
            sys.modules[module_name] = previous
    return module


def _run_module_body(loader: importlib.abc.Loader, module: ModuleType, where: str, watchdog: Watchdog) -> None:
    """Execute a bot's module body under the watchdog: one that never ends is a BotLoadError, not a hang."""
    watchdog.start(where)
    try:
        try:
            loader.exec_module(module)
        except BotTimeout:
            if watchdog.tripped is None:
                raise
        finally:
            watchdog.stop()
    except BotTimeout:  # raised as the module body ended, before the watchdog was told
        watchdog.stop()
    if watchdog.tripped is not None:
        raise BotLoadError(f"{where} did not finish loading: its module body {watchdog.tripped} (an endless loop at "
                           f"module level?)")


def _load_from_file(path: Path, class_name: str | None, spec: str, watchdog: Watchdog) -> type:
    """Execute the Python file `path` as a fresh module and return its bot class."""
    if not path.is_file():
        where = "a directory, not a file" if path.is_dir() else "no such file"
        raise BotLoadError(f"cannot load bot {spec!r}: {str(path)!r} is {where}")
    resolved = path.resolve()
    digest = hashlib.sha1(str(resolved).encode()).hexdigest()[:12]
    stem = "".join(c if c.isalnum() else "_" for c in resolved.stem)
    module_name = f"{FILE_MODULE_PREFIX}.{stem}_{digest}"
    module_spec = importlib.util.spec_from_file_location(module_name, resolved)
    if module_spec is None or module_spec.loader is None:
        raise BotLoadError(f"cannot load bot {spec!r}: {str(path)!r} is not a Python file")
    module = importlib.util.module_from_spec(module_spec)
    _ensure_file_package()
    sys.modules[module_name] = module
    folder = str(resolved.parent)
    added = folder not in sys.path
    if added:
        sys.path.insert(0, folder)  # so a bot can import the modules that sit next to it, as on Robocode's path
    try:
        _run_module_body(module_spec.loader, module, repr(str(path)), watchdog)
    except BotLoadError:
        del sys.modules[module_name]
        raise
    except SyntaxError as e:
        del sys.modules[module_name]
        raise BotLoadError(_one_line(f"syntax error in {str(path)!r}: {_syntax_detail(e)}")) from e
    except (Exception, SystemExit) as e:  # a bot's sys.exit() at import is a broken bot, not an exit
        del sys.modules[module_name]
        raise BotLoadError(_one_line(f"error while loading {str(path)!r}: {type(e).__name__}: {e}")) from e
    finally:
        if added:
            sys.path.remove(folder)
    return _pick_class(module, class_name, repr(str(path)))


def _ensure_file_package() -> None:
    """Register the namespace package that holds modules loaded from files."""
    if FILE_MODULE_PREFIX not in sys.modules:
        package = ModuleType(FILE_MODULE_PREFIX, "Bot modules loaded from files by bots.loader.")
        package.__path__ = []
        sys.modules[FILE_MODULE_PREFIX] = package


def _syntax_detail(e: SyntaxError) -> str:
    """`line N: message` for a SyntaxError."""
    return f"line {e.lineno}: {e.msg}" if e.lineno is not None else str(e.msg)


def _bot_classes(module: ModuleType) -> list[type]:
    """The bot classes defined in `module` (not the ones it imports)."""
    from bots.robot import Robot

    return [
        obj
        for obj in vars(module).values()
        if inspect.isclass(obj)
        and issubclass(obj, Robot)
        and obj is not Robot
        and obj.__module__ == module.__name__
    ]


def _pick_class(module: ModuleType, class_name: str | None, where: str) -> type:
    """Return the bot class `class_name` from `module`, or its only bot class when no name is given."""
    from bots.robot import Robot

    found = _bot_classes(module)
    names = ", ".join(c.__name__ for c in found) or "none"
    if class_name is None:
        if len(found) == 1:
            return found[0]
        if not found:
            raise BotLoadError(f"no bot class in {where} (a bot subclasses bots.Robot or AdvancedRobot)")
        raise BotLoadError(f"{where} holds several bot classes ({names}); name one as file.py:ClassName")
    obj = getattr(module, class_name, None)
    if obj is None:
        raise BotLoadError(f"no class {class_name!r} in {where}; bot classes there: {names}")
    if not (inspect.isclass(obj) and issubclass(obj, Robot)):
        raise BotLoadError(
            f"{class_name!r} in {where} is not a bot (not a subclass of bots.Robot); "
            f"bot classes there: {names}"
        )
    return obj
