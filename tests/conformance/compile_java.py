"""Compile the Java classes tankarena ships, so that no JDK is needed to use or test them (run by hand).

    python tests/conformance/compile_java.py

Compiles, with a JDK's ``javac`` against Robocode's ``robocode.jar`` (``--release 8``, as Robocode's own classes):
``bots/java/classes/tankarena/*.java`` (the robot file streams the Java host installs) and the probe robots of
``tests/fixtures/java/probe/`` and ``tests/fixtures/robocode/probes/probe/``, each class file next to its source.
``java-sources.sha1`` beside each set records the sources they were compiled from; ``tests/bots/test_java_setup.py``
checks that it still matches.
"""

from __future__ import annotations

import hashlib
import shutil
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))

from bots.java.jvm import robocode_jar  # noqa: E402

CLASS_ROOTS = (ROOT / "bots" / "java" / "classes", ROOT / "tests" / "fixtures" / "java",
               ROOT / "tests" / "fixtures" / "robocode" / "probes")
"""Class path roots: every ``*.java`` under them is compiled in place."""
MANIFEST = "java-sources.sha1"


def sources_digest(root: Path) -> str:
    """One line per source under ``root``: its SHA-1 and its path from ``root``."""
    return "".join(f"{hashlib.sha1(path.read_bytes()).hexdigest()}  {path.relative_to(root)}\n"
                   for path in sorted(root.rglob("*.java")))


def compile_root(javac: str, root: Path) -> None:
    """javac every source under ``root`` into ``root`` and record their digest."""
    for stale in root.rglob("*.class"):
        stale.unlink()
    sources = sorted(str(path) for path in root.rglob("*.java"))
    subprocess.run([javac, "--release", "8", "-Xlint:-options", "-nowarn", "-encoding", "UTF-8",
                    "-cp", str(robocode_jar()), "-d", str(root), *sources], check=True)
    (root / MANIFEST).write_text(sources_digest(root))
    print(f"compiled {len(sources)} sources in {root.relative_to(ROOT)}")


def main() -> int:
    javac = shutil.which("javac")
    if javac is None:
        print("javac not found: install a JDK (apt-get install default-jdk-headless)", file=sys.stderr)
        return 2
    for root in CLASS_ROOTS:
        compile_root(javac, root)
    return 0


if __name__ == "__main__":
    sys.exit(main())
