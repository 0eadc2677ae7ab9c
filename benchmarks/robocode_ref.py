"""Run battles in the real Robocode 1.9.3.9 (headless) and read back its results, turn counts and timing.

Importable by other benchmark scripts; `python benchmarks/robocode_ref.py` times SpinBot vs Walls, 100 rounds.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import resource
import shutil
import subprocess
import sys
import tempfile
import time
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

RUN_SCRIPT = Path(os.environ.get("TANKARENA_ROBOCODE_SCRIPT", Path(__file__).with_name("run-robocode.sh")))
"""The launcher of the real Robocode 1.9.3.9 (docs/robocode.md); TANKARENA_ROBOCODE_SCRIPT names another."""

# Column order of Robocode's results file (`-results`), mapped to our keys.
RESULT_COLUMNS = (
    "survival",
    "survival_bonus",
    "bullet_damage",
    "bullet_bonus",
    "ram_damage",
    "ram_bonus",
    "firsts",
    "seconds",
    "thirds",
)
_RANK_RE = re.compile(r"^(\d+)(?:st|nd|rd|th):\s*(.*)$")
_SCORE_RE = re.compile(r"^\s*(-?[\d.]+)\s*(?:\((-?[\d.]+)%\))?\s*$")  # no percent when every score is 0
_TURNS_RE = re.compile(rb'<turns\s+value="(\d+)"')


@dataclass(frozen=True)
class Position:
    """A fixed start for `initialPositions`: centre x, y and heading in degrees (None = random)."""

    x: float | None
    y: float | None
    heading: float | None = None

    def to_battle(self) -> str:
        """Render as Robocode's `(x,y,heading)` triple, with '?' for random parts."""
        parts = ("?" if v is None else f"{v:g}" for v in (self.x, self.y, self.heading))
        return "(" + ",".join(parts) + ")"


@dataclass(frozen=True)
class RobocodeRun:
    """Outcome of a headless battle: the timed run's wall/CPU seconds (JVM start included) and results.

    `recorded_results` are those of the extra -recordXML run that counted the turns (None if not counted).
    """

    wall_seconds: float
    cpu_seconds: float
    total_turns: int | None
    turns_per_round: tuple[int, ...] | None
    results: list[dict[str, Any]]
    recorded_results: list[dict[str, Any]] | None
    warnings: tuple[str, ...]

    @property
    def recorded_results_match(self) -> bool:
        """True if the recording run gave the same results table as the timed run."""
        return self.recorded_results is not None and self.recorded_results == self.results

    @property
    def turns_per_second(self) -> float | None:
        """Total turns divided by wall time, or None if turns were not counted."""
        if self.total_turns is None or self.wall_seconds <= 0:
            return None
        return self.total_turns / self.wall_seconds


def is_robocode_installed() -> bool:
    """True if the Debian `robocode` package, java and the run script are all present."""
    if not RUN_SCRIPT.is_file() or shutil.which("java") is None or shutil.which("dpkg") is None:
        return False
    proc = subprocess.run(["dpkg", "-s", "robocode"], capture_output=True, text=True, check=False)
    return proc.returncode == 0 and "Status: install ok installed" in proc.stdout


def battle_file_text(
    robots: Sequence[str],
    rounds: int,
    *,
    width: int = 800,
    height: int = 600,
    gun_cooling_rate: float = 0.1,
    inactivity_time: int = 450,
    hide_enemy_names: bool = False,
    initial_positions: Sequence[Position] | None = None,
) -> str:
    """The text of a `.battle` properties file for these robots and settings."""
    lines = [
        f"robocode.battleField.width={width}",
        f"robocode.battleField.height={height}",
        f"robocode.battle.numRounds={rounds}",
        f"robocode.battle.gunCoolingRate={gun_cooling_rate}",
        f"robocode.battle.rules.inactivityTime={inactivity_time}",
        f"robocode.battle.hideEnemyNames={'true' if hide_enemy_names else 'false'}",
        f"robocode.battle.selectedRobots={','.join(robots)}",
    ]
    if initial_positions:
        lines.append("robocode.battle.initialPositions=" + ",".join(p.to_battle() for p in initial_positions))
    return "\n".join(lines) + "\n"


def parse_results(text: str) -> list[dict[str, Any]]:
    """Parse Robocode's tab-separated results table into one dict per robot, best first."""
    rows: list[dict[str, Any]] = []
    for line in text.splitlines():
        cells = [c.strip() for c in line.split("\t")]
        if not cells or not (m := _RANK_RE.match(cells[0])):
            continue
        if len(cells) < 2 + len(RESULT_COLUMNS):
            raise ValueError(f"results row has {len(cells)} cells, expected {2 + len(RESULT_COLUMNS)}: {line!r}")
        score = _SCORE_RE.match(cells[1])
        if score is None:
            raise ValueError(f"cannot parse total score cell {cells[1]!r}")
        row: dict[str, Any] = {
            "rank": int(m.group(1)),
            "name": m.group(2),
            "total_score": float(score.group(1)),
            "total_score_percent": float(score.group(2) or 0.0),
        }
        for key, cell in zip(RESULT_COLUMNS, cells[2:], strict=False):
            row[key] = int(cell) if key in ("firsts", "seconds", "thirds") else float(cell)
        rows.append(row)
    if not rows:
        raise ValueError("no result rows found in Robocode results file")
    return rows


def read_turn_counts(xml_path: str | os.PathLike[str]) -> tuple[int, ...]:
    """Round lengths from the `<rounds><turns value=.../>` header of a -recordXML file."""
    with open(xml_path, "rb") as fh:
        head = fh.read(1 << 16)
    end = head.find(b"</rounds>")
    if end < 0:
        raise ValueError(f"{xml_path}: no <rounds> header in the first 64 KiB")
    start = head.find(b"<rounds>")
    return tuple(int(v) for v in _TURNS_RE.findall(head[start:end]))


@dataclass(frozen=True)
class EngineRun:
    """One engine process: wall and CPU seconds (JVM start included), console output, timing warnings."""

    wall_seconds: float
    cpu_seconds: float
    output: str
    warnings: tuple[str, ...]


# Console lines that mean a robot was stalled or killed for timing, i.e. the run is not a clean reference.
_WARNING_MARKERS = ("skipped too many turns", "not performed any actions", "skipped turn")


def run_robocode(
    battle: Path,
    results: Path,
    *,
    seed: int | None = None,
    record_xml: Path | None = None,
    robocode_home: Path | None = None,
    timeout: float | None = 3600.0,
    log: Path | None = None,
) -> EngineRun:
    """Run the engine once on a .battle file. Raises RuntimeError on failure or a robot that is not found."""
    cmd = [str(RUN_SCRIPT), "-battle", str(battle.resolve()), "-nodisplay", "-nosound"]
    cmd += ["-results", str(results)]
    if record_xml is not None:
        cmd += ["-recordXML", str(record_xml)]
    env = dict(os.environ)
    opts = env.get("ROBOCODE_JAVA_OPTS", "")
    if seed is not None:
        opts = f"{opts} -DRANDOMSEED={seed}".strip()
    env["ROBOCODE_JAVA_OPTS"] = opts
    if robocode_home is not None:
        env["ROBOCODE_HOME"] = str(robocode_home)
    cpu0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    proc = subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=timeout, check=False)
    wall = time.perf_counter() - t0
    cpu1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    output = proc.stdout + proc.stderr
    if log is not None:
        log.write_text(proc.stdout + "\n--- stderr ---\n" + proc.stderr)
    if proc.returncode != 0 or not results.is_file():
        raise RuntimeError(f"Robocode failed (exit {proc.returncode}): {' '.join(cmd)}\n{output[-2000:]}")
    missing = [line for line in output.splitlines() if line.startswith("Can't find ")]
    if missing:
        raise RuntimeError(f"Robocode could not load robots: {'; '.join(missing)} ({' '.join(cmd)})")
    warnings = tuple(line.strip() for line in output.splitlines() if any(m in line for m in _WARNING_MARKERS))
    cpu = (cpu1.ru_utime - cpu0.ru_utime) + (cpu1.ru_stime - cpu0.ru_stime)
    return EngineRun(wall_seconds=wall, cpu_seconds=cpu, output=output, warnings=warnings)


def run_battle(
    robots: Sequence[str],
    rounds: int,
    *,
    seed: int | None = None,
    count_turns: bool = True,
    record_xml: str | os.PathLike[str] | None = None,
    width: int = 800,
    height: int = 600,
    gun_cooling_rate: float = 0.1,
    inactivity_time: int = 450,
    hide_enemy_names: bool = False,
    initial_positions: Sequence[Position] | None = None,
    robocode_home: str | os.PathLike[str] | None = None,
    timeout: float | None = 3600.0,
    workdir: str | os.PathLike[str] | None = None,
) -> RobocodeRun:
    """Run a battle headless and return timing, turn counts and the results table.

    Robocode reports turn counts only in -recordXML traces, so with `count_turns` the battle runs twice: once
    recording (to count turns; the XML is kept only if `record_xml` is given) and once without, timed.
    `recorded_results_match` tells whether both runs gave identical results (so the count applies).
    """
    home = Path(robocode_home) if robocode_home is not None else None
    with tempfile.TemporaryDirectory(prefix="robocode_ref_", dir=workdir) as tmp_name:
        tmp = Path(tmp_name)
        battle = tmp / "battle.battle"
        battle.write_text(
            battle_file_text(
                robots,
                rounds,
                width=width,
                height=height,
                gun_cooling_rate=gun_cooling_rate,
                inactivity_time=inactivity_time,
                hide_enemy_names=hide_enemy_names,
                initial_positions=initial_positions,
            )
        )
        turns: tuple[int, ...] | None = None
        recorded_results: list[dict[str, Any]] | None = None
        warnings: tuple[str, ...] = ()
        if count_turns or record_xml is not None:
            xml = Path(record_xml) if record_xml is not None else tmp / "trace.xml"
            res_rec = tmp / "results_recorded.txt"
            rec = run_robocode(battle, res_rec, seed=seed, record_xml=xml, robocode_home=home, timeout=timeout)
            warnings += rec.warnings
            turns = read_turn_counts(xml)
            recorded_results = _checked_results(res_rec, robots)
            if record_xml is None:
                xml.unlink()
        res = tmp / "results.txt"
        timed = run_robocode(battle, res, seed=seed, robocode_home=home, timeout=timeout)
        results = _checked_results(res, robots)
    return RobocodeRun(
        wall_seconds=timed.wall_seconds,
        cpu_seconds=timed.cpu_seconds,
        total_turns=sum(turns) if turns is not None and count_turns else None,
        turns_per_round=turns if count_turns else None,
        results=results,
        recorded_results=recorded_results,
        warnings=warnings + timed.warnings,
    )


def _checked_results(path: Path, robots: Sequence[str]) -> list[dict[str, Any]]:
    """Parse a results file and check it lists every robot."""
    rows = parse_results(path.read_text())
    if len(rows) != len(robots):
        raise RuntimeError(f"results list {len(rows)} robots, the battle had {len(robots)}: {rows}")
    return rows


def shares(results: list[dict[str, Any]], name: str) -> tuple[float, float]:
    """(share of 1sts, share of total score) of the robot called `name` in a results table."""
    firsts = sum(float(r["firsts"]) for r in results)
    score = sum(float(r["total_score"]) for r in results)
    row = next(r for r in results if r["name"] == name)
    f = float(row["firsts"]) / firsts if firsts else 0.0
    s = float(row["total_score"]) / score if score else 0.0
    return f, s


REFERENCE_OPPONENTS = (
    "sample.Walls",
    "sample.Tracker",
    "sample.TrackFire",
    "sample.Crazy",
    "sample.Fire",
    "sample.RamFire",
    "sample.Corners",
    "sample.SittingDuck",
    "sample.MyFirstRobot",
    "sample.VelociRobot",
    "sample.Target",
)


def _short(name: object) -> str:
    """'sample.SpinBot' -> 'SpinBot'."""
    return str(name).removeprefix("sample.")


REFERENCE_NOTES = (
    "A seeded 1v1 repeats exactly only while no robot thread stalls. On a busy machine robots skip turns or "
    "are killed ('has skipped too many turns'), which changes that round and, through the shared random "
    "generator, all later ones; 'repeatable' is false where the runs' results differ. The headline values "
    "come from the most common results table (else the run with the median share of 1sts)."
)


def summarise_runs(runs: Sequence[dict[str, Any]]) -> dict[str, Any]:
    """Headline values of repeated runs: the most common run's shares and scores, plus means and ranges."""
    keys = [json.dumps([r["firsts"], r["total_scores"]], sort_keys=True) for r in runs]
    counts = {k: keys.count(k) for k in keys}
    best = max(counts.values())
    if best > 1:
        pick = keys.index(next(k for k in keys if counts[k] == best))
    else:
        order = sorted(range(len(runs)), key=lambda i: runs[i]["firsts_share"])
        pick = order[(len(order) - 1) // 2]
    rep = runs[pick]
    n = len(runs)
    f_all = [float(r["firsts_share"]) for r in runs]
    s_all = [float(r["score_share"]) for r in runs]
    return {
        "firsts_share": rep["firsts_share"],
        "score_share": rep["score_share"],
        "total_scores": rep["total_scores"],
        "firsts": rep["firsts"],
        "representative_run": pick,
        "firsts_share_mean": round(sum(f_all) / n, 4),
        "firsts_share_range": [min(f_all), max(f_all)],
        "score_share_mean": round(sum(s_all) / n, 4),
    }


def _reference_order(bot: str) -> int:
    """Position of a bot in REFERENCE_OPPONENTS (unknown bots last)."""
    names = [_short(o) for o in REFERENCE_OPPONENTS]
    return names.index(bot) if bot in names else len(names)


def make_reference(
    out: str | os.PathLike[str],
    *,
    rounds: int = 100,
    seed: int = 1,
    repeats: int = 2,
    opponents: Sequence[str] = REFERENCE_OPPONENTS,
    robocode_home: str | os.PathLike[str] | None = None,
    attempts: int = 4,
    merge: bool = False,
) -> dict[str, Any]:
    """Run each opponent vs sample.SpinBot; write {bot: {firsts_share, score_share, ...}} JSON to `out`.

    Each pairing runs `repeats` timed runs plus one recording run (which counts the turns); the shares and
    scores are means over all these runs, and `runs` lists each run, since Robocode is not always repeatable.
    Runs in which a robot skipped turns (CPU-time limit on a busy machine) are retried up to `attempts` times.
    With `merge`, the entries of an existing `out` for other bots are kept.
    """
    import platform

    def clean_run(robots: list[str], count: bool) -> tuple[RobocodeRun, int]:
        """A run without timing warnings (robots skipping turns), retried up to `attempts` times."""
        for attempt in range(attempts):
            run = run_battle(robots, rounds, seed=seed, count_turns=count, robocode_home=robocode_home)
            if not run.warnings or attempt == attempts - 1:
                return run, attempt
            print(f"  retrying {robots}: {run.warnings[:2]}", file=sys.stderr, flush=True)
        raise AssertionError("unreachable")

    bots: dict[str, Any] = {}
    if merge and Path(out).is_file():
        bots = json.loads(Path(out).read_text()).get("bots", {})
    for opp in opponents:
        robots = ["sample.SpinBot", opp]
        first, discarded = clean_run(robots, True)
        assert first.recorded_results is not None
        tables = [("recorded", first.recorded_results, None), ("timed", first.results, first.wall_seconds)]
        warnings = list(first.warnings)
        for _ in range(repeats - 1):
            run, d = clean_run(robots, False)
            discarded += d
            tables.append(("timed", run.results, run.wall_seconds))
            warnings += run.warnings
        runs = []
        for kind, table, wall in tables:
            f, sc = shares(table, opp)
            runs.append(
                {
                    "kind": kind,
                    "firsts_share": round(f, 4),
                    "score_share": round(sc, 4),
                    "firsts": {_short(r["name"]): r["firsts"] for r in table},
                    "total_scores": {_short(r["name"]): r["total_score"] for r in table},
                    "wall_seconds": None if wall is None else round(wall, 2),
                }
            )
        entry = summarise_runs(runs) | {
            "repeatable": all(t == tables[0][1] for _, t, _ in tables),
            "total_turns_recorded_run": first.total_turns,
            "mean_turns_per_round_recorded_run": round((first.total_turns or 0) / rounds, 1),
            "timing_warnings": warnings,
            "runs_discarded_for_timing_warnings": discarded,
            "runs": runs,
        }
        bots[_short(opp)] = entry
        print(
            f"{opp}: 1sts share {entry['firsts_share']:.3f} {[r['firsts_share'] for r in runs]}, "
            f"score share {entry['score_share']:.3f}, turns {first.total_turns}, "
            f"repeatable {entry['repeatable']}, warnings {len(warnings)}",
            flush=True,
        )
    doc: dict[str, Any] = {
        "description": f"Real Robocode 1.9.3.9: each sample bot vs sample.SpinBot, {rounds} rounds, 800x600, "
        f"-DRANDOMSEED={seed}, random starts. Shares are the named bot's share of all 1sts / of the total "
        f"score, from the most common of {repeats + 1} runs (see 'runs' and the means; one run recorded "
        "-recordXML to count turns). Regenerate: benchmarks/robocode_ref.py --reference <this file>",
        "notes": REFERENCE_NOTES,
        "engine": "robocode 1.9.3.9 (Debian package), " + platform.platform(),
        "rounds": rounds,
        "seed": seed,
        "opponent": "sample.SpinBot",
        "bots": dict(sorted(bots.items(), key=lambda kv: _reference_order(kv[0]))),
    }
    Path(out).write_text(json.dumps(doc, indent=1) + "\n")
    return doc


def main(argv: Sequence[str] | None = None) -> int:
    """Time sample.SpinBot vs sample.Walls in the real engine and print turns per second."""
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--rounds", type=int, default=100)
    ap.add_argument("--seed", type=int, default=42)
    ap.add_argument("--robots", default="sample.SpinBot,sample.Walls")
    ap.add_argument("--runs", type=int, default=2, help="timed runs (turns are counted once, in an extra run)")
    ap.add_argument(
        "--reference",
        metavar="OUT.json",
        help="instead: write the SpinBot-vs-samples reference table (seed 1, --runs timed runs each)",
    )
    ap.add_argument("--only", help="with --reference: rerun only these bots (e.g. Tracker,RamFire), keep the rest")
    ap.add_argument("--robocode-home", help="private Robocode working directory (ROBOCODE_HOME)")
    args = ap.parse_args(argv)
    if not is_robocode_installed():
        print("Robocode is not installed (apt-get install robocode)", file=sys.stderr)
        return 2
    if args.reference:
        only = [f"sample.{_short(b)}" for b in args.only.split(",")] if args.only else None
        make_reference(
            args.reference,
            rounds=args.rounds,
            seed=1,
            repeats=args.runs,
            opponents=only or REFERENCE_OPPONENTS,
            robocode_home=args.robocode_home,
            merge=only is not None,
        )
        return 0
    robots = args.robots.split(",")
    first = run_battle(robots, args.rounds, seed=args.seed, count_turns=True, robocode_home=args.robocode_home)
    runs = [first]
    for _ in range(args.runs - 1):
        runs.append(
            run_battle(robots, args.rounds, seed=args.seed, count_turns=False, robocode_home=args.robocode_home)
        )
    turns = first.total_turns or 0
    print(
        f"{' vs '.join(robots)}, {args.rounds} rounds, seed {args.seed}: {turns} turns "
        f"(counted in a separate -recordXML run; same results as timed: {first.recorded_results_match})"
    )
    for i, run in enumerate(runs, 1):
        same = "same results" if run.results == first.results else "DIFFERENT results"
        print(
            f"  run {i}: {run.wall_seconds:.2f} s wall, {run.cpu_seconds:.2f} s CPU (JVM start included)"
            f" -> {turns / run.wall_seconds:,.0f} turns/s ({same}; {len(run.warnings)} timing warnings)"
        )
    for row in first.results:
        print(
            f"  {row['rank']}. {row['name']}: score {row['total_score']:g}"
            f" ({row['total_score_percent']:g}%), 1sts {row['firsts']}"
        )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
