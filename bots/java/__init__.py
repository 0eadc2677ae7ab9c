"""Compiled Robocode robots (Java) playing in tankarena's engine: the ``java:`` bot spec.

``java:sample.Walls`` is a robot class in the installed Robocode's robots folder (or ``$TANKARENA_ROBOTS_PATH``);
``java:path/to/robot.jar:pkg.Bot`` and ``java:path/to/classes:pkg.Bot`` name a jar or a folder of classes; a Robocode
team (a ``.team`` file beside its robots' classes) is ``team:java:sampleteam.MyFirstTeam`` or
``team:java:path/to/robots.jar:pkg.MyTeam`` (see :func:`parse_java_team`). The robot
runs unchanged on the real robot API (``robocode.jar``) in a JVM started in this process through JPype (the
``java`` extra); :mod:`bots.java.host` is the peer it talks to. Nothing here imports JPype until such a spec is
loaded.

A Java robot runs in this process with your rights: Robocode's security manager is not applied, and the bots
sandbox (``bots.sandbox``) is for Python bot files only.
"""

from __future__ import annotations

import zipfile
from pathlib import Path
from typing import TYPE_CHECKING, ClassVar

from arena.controller import RobotKind

if TYPE_CHECKING:
    from bots.java.host import JavaController, JavaRobotClass

__all__ = ["JavaBot", "load_java_bot", "parse_java_spec", "parse_java_team", "unavailable_reason"]

SPEC_PREFIX = "java"


def unavailable_reason() -> str | None:
    """Why Java robots cannot play here (JPype, a JVM or robocode.jar missing), in one line; None if they can."""
    from bots.java.jvm import unavailable_reason as reason

    return reason()


def parse_java_spec(spec: str) -> tuple[Path, str]:
    """``java:[path:]pkg.Class`` -> (the folder or jar holding the class, the class's full name)."""
    from bots.java.jvm import default_robots_path

    prefix, colon, rest = spec.strip().partition(":")
    if not colon or prefix.strip().casefold() != SPEC_PREFIX or not rest.strip():
        raise ValueError(f"a Java robot is java:pkg.Bot or java:path/to/robot.jar:pkg.Bot, not {spec!r}")
    location, colon, class_name = rest.strip().rpartition(":")
    class_name = class_name.strip()
    if not class_name or "/" in class_name or class_name.endswith((".jar", ".class")):
        raise ValueError(f"{spec!r} names no robot class: write java:path/to/robot.jar:pkg.Bot")
    path = Path(location) if colon else default_robots_path()
    if not path.exists():
        where = "robots folder" if not colon else "jar or folder"
        raise ValueError(f"{spec!r}: the {where} {str(path)!r} does not exist")
    return path, class_name


def parse_java_team(spec: str) -> tuple[str, tuple[str, ...]]:
    """``java:[path:]pkg.Team`` -> (the team's name, its members' ``java:`` specs, the leader first).

    The team is Robocode's ``pkg/Team.team`` file in the robots folder (or the folder or jar the path names), its
    ``team.members`` line the robots' class names, as Robocode reads it; a member's version (``pkg.Bot 1.0``) is
    ignored.
    """
    location, class_name = parse_java_spec(spec)
    entry = class_name.replace(".", "/") + ".team"
    try:
        if location.is_dir():
            text = (location / entry).read_text(encoding="utf-8", errors="replace")
        else:
            with zipfile.ZipFile(location) as jar:
                text = jar.read(entry).decode("utf-8", errors="replace")
    except (OSError, KeyError, zipfile.BadZipFile):
        raise ValueError(f"no Robocode team {class_name} in {spec!r}: no {entry} in {str(location)!r}") from None
    members = None
    for line in text.splitlines():
        key, sep, value = line.partition("=")
        if sep and key.strip() == "team.members":
            members = [m.strip().split()[0] for m in value.split(",") if m.strip()]
    if not members:
        raise ValueError(f"the team file {entry} in {str(location)!r} has no 'team.members=...' line")
    named_location = ":" in spec.strip().partition(":")[2]
    where = f"{location}:" if named_location else ""
    return class_name, tuple(f"{SPEC_PREFIX}:{where}{member}" for member in members)


class JavaBot:
    """A loaded Java robot class, as the loader returns bot classes: the battle asks it for a controller.

    Subclassed per spec by :func:`load_java_bot`; :meth:`controller` makes a fresh class loader (fresh static
    fields) for every battle after the first, like a fresh Robocode JVM per battle.
    """

    SPEC: ClassVar[str] = ""
    KIND: ClassVar[RobotKind] = RobotKind.ROBOT
    robot_class: ClassVar[JavaRobotClass | None] = None

    @classmethod
    def controller(cls, entropy: int | None = None, hang_timeout: float = 1.0) -> JavaController:
        """A controller for one battle (``entropy`` is unused: a Java robot draws from Java's own Random)."""
        from bots.java.host import JavaController, JavaRobotClass

        robot_class = cls.robot_class
        if robot_class is None:
            robot_class = JavaRobotClass(cls.SPEC, *parse_java_spec(cls.SPEC))
        cls.robot_class = None  # the one made while loading serves the first battle only
        return JavaController(robot_class, hang_timeout)


def load_java_bot(spec: str) -> type[JavaBot]:
    """The Java robot ``spec`` names, loaded; a wrong spec or class, or no JVM here, raises ValueError."""
    from bots.java.host import JavaRobotClass
    from bots.java.jvm import JavaUnavailable

    location, class_name = parse_java_spec(spec)
    try:
        robot_class = JavaRobotClass(spec, location, class_name)
    except JavaUnavailable as exc:
        raise ValueError(str(exc)) from None
    simple = class_name.rpartition(".")[2]
    return type(simple, (JavaBot,), {"SPEC": spec, "KIND": robot_class.kind, "robot_class": robot_class,
                                     "__qualname__": class_name, "__doc__": f"The Java robot {class_name}."})
