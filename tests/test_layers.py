"""The packages depend one way: ``arena`` <- ``bots`` <- ``envs`` <- ``brains`` <- ``tournaments`` <- ``tankarena``.

Checked twice for the three lowest layers: by what importing each of their modules loads (in a fresh interpreter),
and by their import statements, so that an upward import inside a function is caught before anyone calls it.
"""

from __future__ import annotations

import ast
import json
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
LAYERS = ("arena", "bots", "envs", "brains", "tournaments", "tankarena")
"""The project's packages, each allowed to import only those before it."""

NOT_IN_THE_ENGINE = ("torch", "pygame", "pettingzoo", "gymnasium")
"""Libraries ``import arena`` must not load: learning, drawing (imported inside rendering only) and the RL APIs."""

CALL_TIME_IMPORTS = {("arena/__init__.py", "envs")}
"""The one upward import allowed (file, package): inside ``arena.__getattr__``, so that ``arena.env``,
``arena.raw_env`` and ``arena.parallel_env`` find the environments of ``envs`` when first used; the import-time
test below fails if it ever moves to module level."""

# imports every module of a package in turn and prints, for each, the forbidden modules loaded so far
_IMPORT_EACH = """
import importlib, json, sys
forbidden, found = set(sys.argv[2:]), {}
for name in sys.argv[1].split(","):
    importlib.import_module(name)
    loaded = sorted(m for m in sys.modules if m.split(".")[0] in forbidden)
    if loaded:
        found[name] = loaded
        break
print(json.dumps(found))
"""


def above(package: str) -> tuple[str, ...]:
    """The packages ``package`` must not import."""
    return LAYERS[LAYERS.index(package) + 1:]


def source_files(package: str) -> list[Path]:
    return sorted((ROOT / package).rglob("*.py"))


def module_name(path: Path) -> str:
    parts = path.relative_to(ROOT).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def upward_imports(path: Path, package: str) -> list[tuple[str, int, str]]:
    """(file, line, imported package) for every import statement in ``path`` that names a layer above ``package``."""
    relative = path.relative_to(ROOT).as_posix()
    found = []
    for node in ast.walk(ast.parse(path.read_text(), filename=str(path))):
        if isinstance(node, ast.Import):
            names = [alias.name for alias in node.names]
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            names = [node.module]
        else:
            continue
        for name in names:
            top = name.split(".")[0]
            if top in above(package) and (relative, top) not in CALL_TIME_IMPORTS:
                found.append((relative, node.lineno, name))
    return found


@pytest.mark.parametrize("package", ["arena", "bots", "envs", "brains", "tournaments"])
def test_no_module_imports_a_layer_above_its_own(package: str) -> None:
    found = [hit for path in source_files(package) for hit in upward_imports(path, package)]
    assert not found, f"{package} must not import {', '.join(above(package))}: {found}"


@pytest.mark.parametrize(("package", "forbidden"), [
    ("arena", above("arena") + NOT_IN_THE_ENGINE),
    ("bots", above("bots")),
    ("envs", above("envs")),
])
def test_importing_each_module_loads_nothing_from_above(package: str, forbidden: tuple[str, ...]) -> None:
    if package == "envs":
        pytest.importorskip("gymnasium")  # envs.gym_env and envs.tasks are Gymnasium environments
        pytest.importorskip("pettingzoo")
    modules = [module_name(path) for path in source_files(package)]
    run = subprocess.run([sys.executable, "-c", _IMPORT_EACH, ",".join(modules), *forbidden],
                         capture_output=True, text=True, cwd=ROOT, timeout=120)
    assert run.returncode == 0, run.stderr
    assert json.loads(run.stdout) == {}, f"{package} must load none of {', '.join(forbidden)}"


def test_the_arena_entry_points_are_the_environments_functions() -> None:
    code = ("import sys, arena; assert 'envs' not in sys.modules; env = arena.env; import envs;"
            "assert (env, arena.raw_env, arena.parallel_env) == (envs.env, envs.raw_env, envs.parallel_env)")
    pytest.importorskip("pettingzoo")
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT, timeout=120)
    assert run.returncode == 0, run.stderr
