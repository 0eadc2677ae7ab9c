"""Recordings give back the battle exactly, stay small, and refuse broken files with a clear error."""

from __future__ import annotations

import dataclasses
import json
import math
import zipfile
from pathlib import Path

import numpy as np
import pytest

from arena.recording import FORMAT, VERSION, Recording, RecordingError, open_recording
from tests.render.helpers import Duel, robocode_xml


def test_replaying_a_recording_gives_back_every_snapshot_exactly(duel: Duel) -> None:
    recording = Recording.load(duel.path)
    assert list(recording.snapshots()) == duel.snapshots
    assert recording.round_numbers == [0, 1]
    assert [s.time for s in recording.snapshots(1)] == [s.time for s in duel.snapshots if s.round == 1]
    assert recording.results == duel.results.to_dict()
    assert recording.seed == 3 and recording.settings.num_rounds == 2
    assert recording.names == ("Turret", "Plain")


def test_deaths_are_recorded_as_events(duel: Duel) -> None:
    recording = Recording.load(duel.path)
    for round_num in (0, 1):
        snaps = [s for s in duel.snapshots if s.round == round_num]
        expected = {}
        for before, after in zip(snaps, snaps[1:], strict=False):
            for i, (b, a) in enumerate(zip(before.robots, after.robots, strict=True)):
                if b.alive and not a.alive:
                    expected[i] = after.time
        assert recording.deaths(round_num) == expected
        assert list(expected) == [1]  # the duck dies in each round


def test_a_recording_is_compressed(duel: Duel) -> None:
    recording = Recording.load(duel.path)
    arrays = ("rounds", "times", "robots", "colors", "bullet_offsets", "bullets", "bullet_codes")
    in_memory = sum(getattr(recording, name).nbytes for name in arrays)
    assert duel.path.stat().st_size < in_memory / 3


def _rewrite_header(source: Path, target: Path, **changes: object) -> None:
    with zipfile.ZipFile(source) as old, zipfile.ZipFile(target, "w") as new:
        for item in old.infolist():
            data = old.read(item.filename)
            if item.filename == "header.json":
                data = json.dumps({**json.loads(data), **changes}).encode()
            new.writestr(item, data)


@pytest.mark.parametrize("damage", ["truncated", "garbage", "empty", "flipped"])
def test_a_damaged_recording_raises_recording_error(duel: Duel, tmp_path: Path, damage: str) -> None:
    data = duel.path.read_bytes()
    broken = tmp_path / "broken.tankrec"
    if damage == "truncated":
        broken.write_bytes(data[: len(data) // 2])
    elif damage == "garbage":
        broken.write_bytes(b"PK\x03\x04" + bytes(range(256)) * 10)
    elif damage == "empty":
        broken.write_bytes(b"")
    else:  # a flipped byte inside the robots' compressed data
        with zipfile.ZipFile(duel.path) as archive:
            info = archive.getinfo("robots.npy")
        at = info.header_offset + 30 + len(info.filename) + info.compress_size // 2
        broken.write_bytes(data[:at] + bytes([data[at] ^ 0xFF]) + data[at + 1:])
    with pytest.raises(RecordingError):
        open_recording(broken)


def test_an_unknown_version_or_format_is_refused(duel: Duel, tmp_path: Path) -> None:
    newer = tmp_path / "newer.tankrec"
    _rewrite_header(duel.path, newer, version=VERSION + 1)
    with pytest.raises(RecordingError, match=f"version {VERSION + 1}"):
        Recording.load(newer)
    other = tmp_path / "other.tankrec"
    _rewrite_header(duel.path, other, format="something-else")
    with pytest.raises(RecordingError, match="not a tankarena recording"):
        Recording.load(other)
    assert issubclass(RecordingError, ValueError) and FORMAT == "tankarena-recording"


def test_a_missing_file_raises_recording_error(tmp_path: Path) -> None:
    with pytest.raises(RecordingError, match="cannot read"):
        open_recording(tmp_path / "nothing.tankrec")


def test_a_robocode_xml_trace_imports_as_a_recording(tmp_path: Path) -> None:
    trace = tmp_path / "trace.xml"
    trace.write_text(robocode_xml())
    recording = open_recording(trace)
    assert recording.source == "robocode-xml"
    assert recording.names == ("SpinBot", "Walls")
    assert recording.num_frames == 3 and (recording.settings.width, recording.settings.height) == (800, 600)
    turn1 = recording.snapshot(1)
    spin = turn1.robots[0]
    assert (spin.x, spin.y, spin.alive) == (101.0, 200.0, True)
    assert math.isclose(spin.scan_start, 0.5) and math.isclose(spin.scan_sweep, 0.3)
    assert (spin.body_color, spin.gun_color, spin.radar_color, spin.scan_color) == \
        ((0, 0, 255), (0, 255, 0), (0, 0, 0), (255, 255, 0))
    assert [(b.owner, b.state, b.heading) for b in turn1.bullets] == [(1, "moving", 1.0)]
    last = recording.snapshot(2)
    assert [(b.state, b.victim) for b in last.bullets] == [("hit_victim", 0)]  # the explosion is a death
    assert recording.deaths(0) == {0: 2}
    assert recording.results["robots"][0]["name"] == "Walls"
    saved = tmp_path / "trace.tankrec"
    recording.save(saved)
    assert list(Recording.load(saved).snapshots()) == list(recording.snapshots())


def test_a_truncated_robocode_trace_raises_recording_error(tmp_path: Path) -> None:
    trace = tmp_path / "trace.xml"
    text = robocode_xml(turns=6)
    trace.write_text(text[: len(text) * 2 // 3])
    with pytest.raises(RecordingError, match="truncated"):
        open_recording(trace)


def test_packed_floats_survive_special_values(tmp_path: Path, duel: Duel) -> None:
    recording = Recording.load(duel.path)
    odd = recording.robots.copy()
    odd[0, 0, :4] = [np.nan, np.inf, -0.0, 5e-324]
    changed = dataclasses.replace(recording, robots=odd)
    path = tmp_path / "odd.tankrec"
    changed.save(path)
    back = Recording.load(path).robots
    assert back.tobytes() == odd.tobytes()


def test_a_recording_taken_mid_battle_is_the_battle_so_far(duel: Duel) -> None:
    from types import SimpleNamespace

    from arena.recording import Recorder

    final = Recording.load(duel.path)
    recorder = Recorder(SimpleNamespace(settings=final.settings, seed=final.seed))  # type: ignore[arg-type]
    for i, snapshot in enumerate(duel.snapshots):
        recorder(snapshot)
        if i % 97 == 0:
            assert recorder.recording().num_frames == i + 1
    so_far = recorder.recording()
    assert list(so_far.snapshots()) == duel.snapshots
    assert so_far.deaths(0) == final.deaths(0) and so_far.deaths(1) == final.deaths(1)
