"""A tournament's results directory: its config, and one appended JSON line per finished match.

``matches.jsonl`` is only ever appended to, by one process, one whole line per ``write`` followed by
``fsync``: a kill or a power cut can at worst leave a torn last line, which readers skip and
:meth:`ResultStore.repair` cuts off before anything is appended again. ``tournament.json`` and the reports are
written through a temporary file and a rename.
"""

from __future__ import annotations

import contextlib
import fcntl
import json
import os
import tempfile
from collections.abc import Iterator
from pathlib import Path

from tournaments.config import TournamentConfig
from tournaments.record import MatchRecord

CONFIG_FILE = "tournament.json"
MATCHES_FILE = "matches.jsonl"
LOCK_FILE = ".lock"


class StoreError(Exception):
    """A results directory that cannot be used as asked (message for people)."""


class ResultStore:
    """The results of one tournament in ``directory``."""

    def __init__(self, directory: Path, config: TournamentConfig) -> None:
        self.directory = directory
        self.config = config

    @property
    def matches_path(self) -> Path:
        """The append-only match lines."""
        return self.directory / MATCHES_FILE

    @classmethod
    def create(cls, directory: Path, config: TournamentConfig) -> ResultStore:
        """A new results directory for ``config``; refuses one that already holds a tournament."""
        if directory.exists() and not directory.is_dir():
            raise StoreError(f"{directory} is a file, not a folder: choose another --out")
        if (directory / CONFIG_FILE).exists():
            raise StoreError(f"{directory} already holds a tournament: add --resume to finish it, "
                             f"or choose another --out")
        try:
            directory.mkdir(parents=True, exist_ok=True)
        except OSError as exc:
            raise StoreError(f"cannot make the folder {directory}: {exc.strerror}") from None
        write_atomically(directory / CONFIG_FILE, json.dumps(config.to_dict(), indent=2) + "\n")
        return cls(directory, config)

    @classmethod
    def open(cls, directory: Path) -> ResultStore:
        """An existing results directory."""
        path = directory / CONFIG_FILE
        try:
            data = json.loads(path.read_text())
        except FileNotFoundError:
            raise StoreError(f"{directory} holds no tournament (no {CONFIG_FILE})") from None
        except (OSError, json.JSONDecodeError) as exc:
            raise StoreError(f"cannot read {path}: {exc}") from None
        try:
            return cls(directory, TournamentConfig.from_dict(data))
        except (TypeError, ValueError, KeyError) as exc:
            raise StoreError(f"{path} is not a tournament config: {exc}") from None

    @contextlib.contextmanager
    def lock(self) -> Iterator[None]:
        """Hold the directory for writing; a second tournament on the same directory is refused."""
        path = self.directory / LOCK_FILE
        try:  # never through a symbolic link, and never truncating: the lock file holds nothing
            fd = os.open(path, os.O_RDWR | os.O_CREAT | os.O_NOFOLLOW, 0o644)
        except OSError as exc:
            raise StoreError(f"cannot use {path} as the tournament's lock ({exc.strerror}); remove it if it is "
                             "a link") from None
        try:
            try:
                fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
            except BlockingIOError:
                raise StoreError(f"another tournament is writing to {self.directory}") from None
            try:
                yield
            finally:
                fcntl.flock(fd, fcntl.LOCK_UN)
        finally:
            os.close(fd)

    def repair(self) -> int:
        """Cut off a torn last line (from a kill mid-write); returns the bytes dropped."""
        path = self.matches_path
        if not path.exists():
            return 0
        size = path.stat().st_size
        with open(path, "rb+") as handle:
            keep = size
            while keep > 0:
                step = min(4096, keep)
                handle.seek(keep - step)
                chunk = handle.read(step)
                newline = chunk.rfind(b"\n")
                if newline >= 0:
                    keep = keep - step + newline + 1
                    break
                keep -= step
            if keep < size:
                handle.truncate(keep)
                os.fsync(handle.fileno())
        return size - keep

    def append(self, record: MatchRecord) -> None:
        """Add one match's line, durably, before the match counts as done."""
        line = (json.dumps(record.to_json(), separators=(",", ":")) + "\n").encode()
        fd = os.open(self.matches_path, os.O_WRONLY | os.O_APPEND | os.O_CREAT | os.O_NOFOLLOW, 0o644)
        try:
            written = os.write(fd, line)
            while written < len(line):
                written += os.write(fd, line[written:])
            os.fsync(fd)
        finally:
            os.close(fd)

    def index(self) -> dict[int, tuple[int, str]]:
        """Each stored match's latest line: its byte offset and status (a retried match has several lines)."""
        found: dict[int, tuple[int, str]] = {}
        for offset, data in self._lines():
            found[data["match"]] = (offset, data["status"])
        return found

    def records(self) -> Iterator[MatchRecord]:
        """The latest record of every stored match, in match order, read one at a time."""
        index = self.index()
        if not index:
            return
        with open(self.matches_path, "rb") as handle:
            for match in sorted(index):
                handle.seek(index[match][0])
                yield MatchRecord.from_json(json.loads(handle.readline()))

    def _lines(self) -> Iterator[tuple[int, dict]]:
        """(offset, data) of every complete, readable line; a torn or damaged one is skipped (so redone)."""
        if not self.matches_path.exists():
            return
        with open(self.matches_path, "rb") as handle:
            offset = 0
            for raw in handle:
                if raw.endswith(b"\n"):
                    try:
                        data = json.loads(raw)
                    except ValueError:
                        data = None
                    if isinstance(data, dict) and isinstance(data.get("match"), int):
                        yield offset, data
                offset += len(raw)


def write_atomically(path: Path, content: str | bytes) -> None:
    """Write ``content`` so that ``path`` is either its old self, or complete: never half written."""
    # a new file of a random name (O_EXCL): never through a link planted in the folder, never shared by two
    # writers at once
    fd, temporary = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with open(fd, "wb") as handle:
            handle.write(content.encode() if isinstance(content, str) else content)
            handle.flush()
            os.fsync(handle.fileno())
        os.replace(temporary, path)
    except BaseException:
        with contextlib.suppress(OSError):
            os.unlink(temporary)
        raise
    directory = os.open(path.parent, os.O_RDONLY)
    try:
        os.fsync(directory)
    finally:
        os.close(directory)
