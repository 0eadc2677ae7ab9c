"""Optional compiled speed-ups: the turn pipeline's modules built with Cython.

Everything else about the package is in pyproject.toml. The modules listed in ``COMPILED`` are plain Python; when
Cython and a C compiler are available, they are also compiled to extension modules that Python imports in place
of the sources (3 to 4 times the turns per second). When they are not, or when ``TANKARENA_PURE_PYTHON=1`` is set at
build time, the package installs as pure Python and works the same, only slower.

At import, ``arena._compiled`` checks each compiled module against the source it was built from and falls back to
the source when they differ, so an edited ``.py`` in an editable install is never shadowed by a stale build.
"""

from __future__ import annotations

import importlib.util
import json
import os
import re
import sys
from pathlib import Path

from setuptools import setup
from setuptools.command.build_ext import build_ext

HERE = Path(__file__).resolve().parent
# The turn pipeline: engine, geometry, rules, the bot API, each with its Cython directives beyond the defaults.
# The bot API's annotations say what bots may pass; they stay Python objects there rather than C types.
COMPILED = {
    "arena/rules.py": {},
    "arena/geometry.py": {"annotation_typing": False},  # geometry.pxd types what needs it
    "arena/controller.py": {},
    "arena/scoring.py": {},
    "arena/watchdog.py": {},
    "arena/battle.py": {},
    "bots/robot.py": {"annotation_typing": False},
    # the RL environments' per-step code: compiled as it is (it takes whatever actions agents send)
    "envs/core.py": {"annotation_typing": False},
    "envs/observation.py": {"annotation_typing": False},
    "envs/pettingzoo_env.py": {"annotation_typing": False},
    # the study's robot, every turn of every training round: the macro actions, the gun and the pilot
    "envs/macro.py": {"annotation_typing": False},
    "brains/pilot.py": {"annotation_typing": False},
    # the study's look-up table (its steps every decision, its state layout's row look-ups several times a
    # decision) and the event rewards the pilot pays every turn with an event
    "brains/base.py": {"annotation_typing": False},
    "brains/lut.py": {"annotation_typing": False},
    "envs/rewards.py": {"annotation_typing": False},
    # the study's opponent, every turn of every training round
    "bots/samples/smooth_spin_bot.py": {"annotation_typing": False},
    # the network's online arithmetic, a few dozen batches a round (the buffers are sized by brains.nn.KernelTwin)
    "brains/qkernel.py": {"annotation_typing": False, "boundscheck": False, "wraparound": False,
                          "initializedcheck": False, "cdivision": True},
}
DIRECTIVES = {"language_level": 3, "binding": True, "embedsignature": True}
MANIFEST = HERE / "arena" / "_build_manifest.json"
CYTHON_BUILD = "build/cython"
"""Where cythonize writes the C files (relative: setup.py runs from its directory)."""


def _guard():
    """arena/_compiled.py, loaded by path (the package's own imports are not installed yet at build time)."""
    spec = importlib.util.spec_from_file_location("_tankarena_compiled", HERE / "arena" / "_compiled.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def _save_manifest(path: Path, digests: dict) -> None:
    path.write_text(json.dumps(digests, indent=1, sort_keys=True) + "\n")


class OptionalBuildExt(build_ext):
    """build_ext that warns and leaves a module pure Python when compiling it fails."""

    def finalize_options(self) -> None:
        super().finalize_options()
        if self.parallel is None:
            self.parallel = os.cpu_count() or 1  # the C files are large: compile them side by side

    def run(self) -> None:
        try:
            super().run()
        except Exception as exc:  # no compiler, no headers: the pure-Python package still works
            _warn(f"compiling the speed-ups failed ({exc}); installing pure Python")
            return

    def build_extension(self, ext) -> None:
        try:
            super().build_extension(ext)
        except Exception as exc:
            _warn(f"compiling {ext.name} failed ({exc}); it stays pure Python")
            _forget(ext.name, [HERE, Path(self.build_lib)])


def _warn(message: str) -> None:
    print(f"tankarena: {message}", file=sys.stderr)


def _write_manifest() -> None:
    """Record the digests arena/_compiled.py checks at import, for every module about to be compiled."""
    guard = _guard()
    _save_manifest(MANIFEST, {path[:-3].replace("/", "."): guard.source_digests(HERE / path) for path in COMPILED})


def _forget(name: str, roots: list[Path]) -> None:
    """Drop a module that failed to compile from the manifests, so that an older build of it is never used."""
    for root in roots:
        manifest = root / "arena" / "_build_manifest.json"
        if manifest.is_file():
            digests = json.loads(manifest.read_text())
            digests.pop(name, None)
            _save_manifest(manifest, digests)


_FROM_CIMPORT = re.compile(r"^[ \t]*from[ \t]+([\w.]+)[ \t]+cimport[ \t]*(\([^)]*\)|[^\n]*)", re.MULTILINE)
_CIMPORT = re.compile(r"^[ \t]*cimport[ \t]+([^\n]*)", re.MULTILINE)


def _cimported(pxd: Path) -> set[Path]:
    """The package's ``.pxd`` files that ``pxd`` cimports, and theirs in turn.

    Cython's own dependency scan (3.3) drops the module of a ``from package cimport module`` line, so that a module
    whose declarations cimport another's kept a C file generated against the other's old declarations after they
    changed (and failed at import with "... size changed"): setup.py finds these dependencies itself."""
    found: set[Path] = set()
    todo = [pxd]
    while todo:
        text = todo.pop().read_text()
        modules = [module for names in _CIMPORT.findall(text) for module in re.findall(r"[\w.]+", names)]
        for package, names in _FROM_CIMPORT.findall(text):
            modules += [package, *(f"{package}.{name}" for name in re.findall(r"\w+", names))]
        for module in modules:  # names that are not the package's modules (libc, cython, classes) find no file
            candidate = HERE.joinpath(*module.split(".")).with_suffix(".pxd")
            if candidate.is_file() and candidate not in found:
                found.add(candidate)
                todo.append(candidate)
    return found


def _drop_stale_c(path: str) -> None:
    """Remove the C file generated from ``path`` if a ``.pxd`` its declarations cimport changed since: cythonize
    then writes it anew (it only compares the C file with the dependencies it finds itself)."""
    generated = HERE / CYTHON_BUILD / Path(path).with_suffix(".c")
    pxd = (HERE / path).with_suffix(".pxd")
    if not generated.is_file() or not pxd.is_file():
        return
    built = generated.stat().st_mtime
    if any(dependency.stat().st_mtime > built for dependency in _cimported(pxd)):
        generated.unlink()


def _extensions() -> list:
    if os.environ.get("TANKARENA_PURE_PYTHON", "") not in ("", "0"):
        _warn("TANKARENA_PURE_PYTHON is set; installing pure Python")
        return []
    try:
        from Cython.Build import cythonize
    except ImportError:
        _warn("Cython is not available; installing pure Python")
        return []
    try:
        groups: dict[tuple, list[str]] = {}  # one cythonize call per set of directives, translating side by side
        for path, directives in COMPILED.items():
            _drop_stale_c(path)
            groups.setdefault(tuple(sorted(directives.items())), []).append(path)
        extensions = [
            extension
            for directives, paths in groups.items()
            for extension in cythonize(paths, build_dir=CYTHON_BUILD, quiet=True, nthreads=os.cpu_count() or 1,
                                       compiler_directives={**DIRECTIVES, **dict(directives)})
        ]
    except Exception as exc:  # a module Cython cannot translate: the package still works as pure Python
        _warn(f"Cython could not translate the speed-ups ({exc}); installing pure Python")
        return []
    _write_manifest()  # before build_py copies the package, so that wheels carry it
    return extensions


setup(ext_modules=_extensions(), cmdclass={"build_ext": OptionalBuildExt})
