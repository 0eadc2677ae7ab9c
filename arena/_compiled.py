"""Which modules run compiled, and a guard against compiled modules that no longer match their sources.

``setup.py`` compiles the turn pipeline's modules with Cython when it can and records, in
``arena/_build_manifest.json``, the SHA-256 of each source it compiled and of its ``.pxd``. A compiled module is used
only while its source still has that digest: after an edit in an editable install, the edited ``.py`` runs (with a
warning that says how to rebuild) instead of the stale build. ``TANKARENA_PURE_PYTHON=1`` in the environment makes
every module run from its source, compiled or not, which is how the tests compare the two builds.
"""

from __future__ import annotations

import hashlib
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


def use_fresh_sources(names: list[str]) -> None:
    """Import each module compiled if its build matches its source, from the source otherwise."""
    manifest: dict[str, dict[str, str | None]] | None = None
    for name in names:
        if name in sys.modules:
            continue
        spec = importlib.util.find_spec(name)
        if not _is_extension(spec):
            continue
        assert spec is not None and spec.origin is not None
        source = Path(spec.origin).parent / (name.rpartition(".")[2] + ".py")
        if not source.is_file():
            continue  # a compiled-only install: nothing to compare against
        if not _FORCE_PURE:
            if manifest is None:
                manifest = _manifest()
            if _matches(manifest.get(name), source):
                continue
            warnings.warn(f"{name}: the compiled module was built from another {source.name}; running the source "
                          f"instead (rebuild with `pip install -e .` to get the compiled speed back)", stacklevel=2)
        source_spec = importlib.util.spec_from_file_location(name, source)
        assert source_spec is not None and source_spec.loader is not None
        module = importlib.util.module_from_spec(source_spec)
        sys.modules[name] = module
        try:
            source_spec.loader.exec_module(module)
        except BaseException:
            del sys.modules[name]
            raise
        parent, _, leaf = name.rpartition(".")
        setattr(sys.modules[parent], leaf, module)  # as the import system does for a submodule


def compiled_modules() -> list[str]:
    """The names of the loaded tankarena modules that run compiled."""
    return sorted(name for name, module in sys.modules.items()
                  if name.split(".")[0] in ("arena", "bots") and _is_extension(getattr(module, "__spec__", None)))
