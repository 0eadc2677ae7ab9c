"""The results directory: appended lines, a torn last line, retried matches, refusing to mix tournaments."""

from __future__ import annotations

from pathlib import Path

import pytest

from tournaments import TournamentConfig
from tournaments.record import MatchRecord
from tournaments.runner import open_store
from tournaments.store import ResultStore, StoreError

CONFIG = TournamentConfig(("A", "B"), rounds=3, rounds_per_match=1)


def _record(index: int, status: str = "ok") -> MatchRecord:
    return MatchRecord(index, ("A", "B"), 1, index, 1, status, None if status == "ok" else "worker died")  # type: ignore[arg-type]


def test_records_come_back_in_match_order_latest_line_winning(tmp_path: Path) -> None:
    store = ResultStore.create(tmp_path, CONFIG)
    for record in (_record(2), _record(0, "failed"), _record(1), _record(0)):
        store.append(record)
    assert [(r.match, r.status) for r in store.records()] == [(0, "ok"), (1, "ok"), (2, "ok")]
    assert ResultStore.open(tmp_path).config == CONFIG


def test_a_torn_last_line_is_skipped_then_cut_off(tmp_path: Path) -> None:
    store = ResultStore.create(tmp_path, CONFIG)
    store.append(_record(0))
    with open(store.matches_path, "ab") as handle:
        handle.write(b'{"match": 1, "bots": ["A", "B"], "se')        # killed mid-write
    assert list(store.index()) == [0]
    assert store.repair() > 0
    store.append(_record(1))
    assert [r.match for r in store.records()] == [0, 1]
    assert store.repair() == 0


def test_a_directory_holds_one_tournament(tmp_path: Path) -> None:
    ResultStore.create(tmp_path, CONFIG)
    with pytest.raises(StoreError, match="--resume"):
        open_store(tmp_path, CONFIG, resume=False)
    with pytest.raises(StoreError, match="rounds: 4 here, 3 there"):
        open_store(tmp_path, TournamentConfig(("A", "B"), rounds=4, rounds_per_match=1), resume=True)
    assert open_store(tmp_path, None, resume=True).config == CONFIG
    with pytest.raises(StoreError, match="holds no tournament"):
        open_store(tmp_path / "elsewhere", None, resume=True)


def test_only_one_writer_at_a_time(tmp_path: Path) -> None:
    store = ResultStore.create(tmp_path, CONFIG)
    second = ResultStore.open(tmp_path)
    with store.lock(), pytest.raises(StoreError, match="another tournament"), second.lock():
        pass


def test_links_planted_in_the_results_folder_never_reach_their_targets(tmp_path: Path) -> None:
    from tournaments.store import LOCK_FILE, write_atomically

    victim = tmp_path / "precious.txt"
    victim.write_text("keep me")
    out = tmp_path / "out"
    store = ResultStore.create(out, CONFIG)
    (out / LOCK_FILE).symlink_to(victim)
    with pytest.raises(StoreError, match="cannot use .* as the tournament's lock"), store.lock():
        pass
    (out / ".summary.json.tmp").symlink_to(victim)  # where an older version wrote its temporary file
    write_atomically(out / "summary.json", "{}")
    assert victim.read_text() == "keep me" and (out / "summary.json").read_text() == "{}"
    assert not [p for p in out.iterdir() if p.name.startswith(".summary.json.") and not p.is_symlink()]


def test_an_out_that_is_a_file_is_refused(tmp_path: Path) -> None:
    (tmp_path / "file").write_text("x")
    with pytest.raises(StoreError, match="is a file, not a folder"):
        ResultStore.create(tmp_path / "file", CONFIG)
