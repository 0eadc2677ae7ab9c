"""A robot's data files and their quota, as Robocode 1.9.3.9 applies them (``RobotFileSystemManager``).

Each robot has a data directory that persists between battles, and may keep up to ``DATA_QUOTA`` bytes there.
The count starts, when the battle starts, at the size of the files already there; every byte written adds to it,
and opening an existing file for writing (not appending) takes its length off. A write that would pass the quota
writes nothing: it raises ``OSError("You have reached your filesystem quota of: 200000 bytes.")`` and closes its
file, and the robot's console gets that message once per battle with ``SYSTEM: `` before it. Deleting a file gives
nothing back until the next battle. A robot may have 5 files open for writing at a time.

The files of :meth:`DataFiles.data_file` (``AdvancedRobot.get_data_file``) apply the quota when they are opened
for writing (``open``, ``write_text``, ``write_bytes``); the Java host applies the same rules to Java robots'
``RobocodeFileOutputStream`` (``bots/java/classes/tankarena/RobotFileSystem.java``).
"""

from __future__ import annotations

import io
import os
import tempfile
from collections.abc import Callable
from pathlib import Path
from typing import IO, Any, ClassVar

from arena.controller import RobotStatics

DATA_QUOTA = 200_000
"""Bytes a robot may keep in its data directory (Robocode's ``robocode.robot.filesystem.quota``, by default)."""
MAX_OPEN_STREAMS = 5
"""Files a robot may have open for writing at once (Robocode's ``RobotFileSystemManager.addStream``)."""


def data_directory(statics: RobotStatics, name: str) -> Path:
    """Where a robot's data files are: its folder in the battle's data directory, else a shared one per robot."""
    if statics.data_dir is not None:
        return statics.data_dir
    return Path(tempfile.gettempdir()) / "tankarena-data" / name.replace("/", "_")


class DataFiles:
    """One robot's data directory and quota for one battle."""

    def __init__(self, directory: Path, console: Callable[[str], None], max_quota: int = DATA_QUOTA) -> None:
        self.directory = directory
        self.max_quota = max_quota
        self._console = console
        self.quota_used = sum(_length(entry) for entry in _entries(directory))
        """Bytes counted against the quota (Robocode's ``quotaUsed``)."""
        self._quota_message_printed = False
        self._open: set[int] = set()
        self._path_class: type[DataFile] = type("DataFile", (DataFile,), {"files": self})

    @property
    def available(self) -> int:
        """Bytes the robot may still write (Robocode's ``getDataQuotaAvailable()``)."""
        return self.max_quota - self.quota_used

    def data_file(self, filename: str) -> DataFile:
        """A file in the data directory (created if needed), by its name; a path's folders are dropped."""
        self.directory.mkdir(parents=True, exist_ok=True)
        return self._path_class(self.directory / Path(filename.replace("*", "")).name)

    def check_quota(self, size: int) -> None:
        """Count ``size`` more bytes, or raise OSError if they would pass the quota (counting nothing)."""
        if self.quota_used + size <= self.max_quota:
            self.quota_used += size
            return
        message = f"You have reached your filesystem quota of: {self.max_quota} bytes."
        if not self._quota_message_printed:
            self._console(f"SYSTEM: {message}")
            self._quota_message_printed = True
        raise OSError(message)

    def open_for_writing(self, path: Path, mode: str) -> _QuotaFile:
        """A raw file opened for writing and counted, as Robocode's ``ThreadManager.createRobotFileStream``."""
        if path.resolve().parent != self.directory.resolve():
            raise PermissionError(f"Preventing access to {path}. You may only write files in your own data "
                                  f"directory: {self.directory}")
        if not self.directory.exists():
            self._console("SYSTEM: Creating a data directory for you.")
            self.directory.mkdir(parents=True, exist_ok=True)
        if len(self._open) >= MAX_OPEN_STREAMS:
            raise RuntimeError("You may only have 5 streams open at a time.\n Make sure you call close() on your "
                               "streams when you are finished with them.")
        if path.exists():
            length = _length(path)
        else:
            self.check_quota(0)
            length = 0
        if "w" in mode:
            self.quota_used -= length
        return _QuotaFile(path, mode.replace("b", "").replace("t", ""), self)


class DataFile(type(Path())):  # type: ignore[misc] - the concrete Path class of this platform
    """A path in a robot's data directory whose ``open`` for writing counts against the robot's quota."""

    files: ClassVar[DataFiles]

    def open(self, mode: str = "r", buffering: int = -1, encoding: str | None = None, errors: str | None = None,
             newline: str | None = None) -> IO[Any]:
        """As ``Path.open``; a mode that writes (``w``, ``a``, ``x``, ``+``) goes through the quota."""
        if not set(mode) & set("wax+"):
            return super().open(mode, buffering, encoding, errors, newline)
        raw = self.files.open_for_writing(self, mode)
        if buffering == 0:
            if "b" not in mode:
                raw.close()
                raise ValueError("can't have unbuffered text I/O")
            return raw
        buffer_size = io.DEFAULT_BUFFER_SIZE if buffering in (-1, 1) else buffering
        buffered = (io.BufferedRandom if "+" in mode else io.BufferedWriter)(raw, buffer_size)
        if "b" in mode:
            return buffered
        text = io.TextIOWrapper(buffered, io.text_encoding(encoding), errors, newline, line_buffering=buffering == 1)
        text.mode = mode
        return text


class _QuotaFile(io.FileIO):
    """A raw file whose every write is checked against the quota first (Robocode's ``RobotFileOutputStream``)."""

    def __init__(self, path: Path, mode: str, files: DataFiles) -> None:
        super().__init__(path, mode)
        self._files = files
        files._open.add(id(self))

    def write(self, data: Any) -> int:
        """Write all of ``data``, or nothing if it would pass the quota (then the file is closed)."""
        size = memoryview(data).nbytes
        try:
            self._files.check_quota(size)
        except OSError:
            self.close()
            raise
        return super().write(data)

    def close(self) -> None:
        self._files._open.discard(id(self))
        super().close()


def _entries(directory: Path) -> list[Path]:
    """The files (and folders) directly in ``directory``, none if it does not exist."""
    try:
        return [Path(entry.path) for entry in os.scandir(directory)]
    except (FileNotFoundError, NotADirectoryError):
        return []


def _length(path: Path) -> int:
    """Java's ``File.length()``: the size in bytes (a folder's own size too), 0 if there is nothing."""
    try:
        return os.stat(path).st_size
    except OSError:
        return 0
