"""Which modules run compiled, and a guard against compiled modules that no longer match their sources.

``setup.py`` compiles the turn pipeline's modules with Cython when it can and records, in
``arena/_build_manifest.json``, the SHA-256 of each source it compiled and of its ``.pxd``. A compiled module is used
only while its source still has that digest: after an edit in an editable install, the edited ``.py`` runs (with a
warning that says how to rebuild) instead of the stale build. ``TANKARENA_PURE_PYTHON=1`` in the environment makes
every module run from its source, compiled or not, which is how the tests compare the two builds.
"""

from __future__ import annotations

import hashlib
import importlib.abc
import importlib.machinery
import importlib.util
import json
import os
import sys
import warnings
from pathlib import Path

# the manifest can be pointed elsewhere (the tests do, to fake a stale build)
_MANIFEST = Path(os.environ.get("TANKARENA_BUILD_MANIFEST") or Path(__file__).with_name("_build_manifest.json"))
_FORCE_PURE = os.environ.get("TANKARENA_PURE_PYTHON", "") not in ("", "0")


def _manifest() -> dict[str, dict[str, str | None]]:
    try:
        return json.loads(_MANIFEST.read_text())
    except (OSError, ValueError):
        return {}


def _is_extension(spec: importlib.machinery.ModuleSpec | None) -> bool:
    return spec is not None and isinstance(spec.loader, importlib.machinery.ExtensionFileLoader)


def _file_digest(path: Path) -> str | None:
    return hashlib.sha256(path.read_bytes()).hexdigest() if path.is_file() else None


def source_digests(source: Path) -> dict[str, str | None]:
    """SHA-256 of a module's source and of its Cython declarations (``.pxd``, None if it has none)."""
    return {"py": _file_digest(source), "pxd": _file_digest(source.with_suffix(".pxd"))}


def _matches(recorded: dict[str, str | None] | None, source: Path) -> bool:
    """True if ``source`` is what the build compiled; a ``.pxd`` counts only where it is installed next to it."""
    if not isinstance(recorded, dict):
        return False
    now = source_digests(source)
    return recorded.get("py") == now["py"] and (now["pxd"] is None or recorded.get("pxd") == now["pxd"])


class _SourceFinder(importlib.abc.MetaPathFinder):
    """Finds the modules whose builds are stale (or unwanted) in their ``.py`` files, ahead of the extensions."""

    def __init__(self) -> None:
        self.sources: dict[str, Path] = {}

    def find_spec(self, name: str, path: object = None, target: object = None) -> importlib.machinery.ModuleSpec | None:
        source = self.sources.get(name)
        return None if source is None else importlib.util.spec_from_file_location(name, source)


_FINDER = _SourceFinder()


def use_fresh_sources(package: str, directory: str) -> None:
    """Have each compiled module of ``package`` (its extension files in ``directory``) import compiled if its build
    matches the module's source, from the source otherwise. Call it before the package imports its submodules."""
    suffixes = tuple(importlib.machinery.EXTENSION_SUFFIXES)  # the builds this interpreter would import
    manifest: dict[str, dict[str, str | None]] | None = None
    for entry in os.scandir(directory):
        if not entry.name.endswith(suffixes):
            continue
        leaf = entry.name.split(".")[0]
        name = f"{package}.{leaf}"
        source = Path(directory) / f"{leaf}.py"
        if name in sys.modules or not source.is_file():
            continue  # already imported, or a compiled-only install with nothing to compare against
        if not _FORCE_PURE:
            if manifest is None:
                manifest = _manifest()
            if _matches(manifest.get(name), source):
                continue
            warnings.warn(f"{name}: the compiled module was built from another {source.name}; running the source "
                          f"instead (rebuild with `pip install -e .` to get the compiled speed back)", stacklevel=2)
        _FINDER.sources[name] = source
    if _FINDER.sources and _FINDER not in sys.meta_path:
        sys.meta_path.insert(0, _FINDER)


_PACKAGES = ("arena", "bots", "envs", "brains")
"""The packages with modules in setup.py's ``COMPILED``."""


def compiled_modules() -> list[str]:
    """The names of the loaded tankarena modules that run compiled."""
    return sorted(name for name, module in sys.modules.items()
                  if name.split(".")[0] in _PACKAGES and _is_extension(getattr(module, "__spec__", None)))
