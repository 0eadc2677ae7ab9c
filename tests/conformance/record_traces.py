"""Record reference traces in the real Robocode 1.9.3.9 and extract small JSON fixtures (run by hand).

    /work/venv/bin/python tests/conformance/record_traces.py [--cases SpinBot,Crazy] [--keep-xml DIR]

For each case it writes a .battle file with fixed initialPositions, runs the engine with -recordXML and
-DRANDOMSEED (the primary seed twice, then other seeds), and writes tests/fixtures/robocode/<case>.json with
the first turns of round 1. Comparing the runs tells which turns depend on Robocode's random processing order.
"""

from __future__ import annotations

import argparse
import json
import shutil
import sys
import tempfile
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))

from arena.robocode_xml import BulletState, RobocodeRecording, Turn, read_robocode_xml  # noqa: E402
from benchmarks.robocode_ref import (  # noqa: E402
    Position,
    battle_file_text,
    is_robocode_installed,
    parse_results,
    run_robocode,
)

FIXTURE_DIR = ROOT / "tests" / "fixtures" / "robocode"
WIDTH, HEIGHT = 800, 600
ROBOT_FIELDS = (
    "x",
    "y",
    "heading",
    "gun_heading",
    "radar_heading",
    "velocity",
    "energy",
    "gun_heat",
    "state",
)


@dataclass(frozen=True)
class Case:
    """One reference battle: robots, fixed starts (x, y, heading in degrees) and how many turns to keep."""

    name: str
    robots: tuple[str, ...]
    positions: tuple[Position, ...]
    turns: int
    description: str


CASES: tuple[Case, ...] = (
    Case(
        "MyFirstRobot",
        ("sample.MyFirstRobot", "sample.SittingDuck"),
        (Position(300, 300, 90), Position(600, 300, 0)),
        500,
        "Robot-class blocking calls: ahead(100), turnGunRight(360) (19 turns), back(100); fire(1) with fire "
        "assist when the spinning gun scans the duck; bullets hit.",
    ),
    Case(
        "Crazy",
        ("sample.Crazy", "sample.SittingDuck"),
        (Position(400, 150, 180), Position(600, 450, 0)),
        500,
        "AdvancedRobot arcs at speed 8 (setAhead + setTurnRight, waitFor TurnCompleteCondition); wall hits "
        "and reversals (onHitWall -> setBack) from turn 36; fire(1) hits; it rams the duck at turn 410.",
    ),
    Case(
        "SpinBot",
        ("sample.SpinBot", "sample.SittingDuck"),
        (Position(200, 300, 90), Position(600, 300, 0)),
        500,
        "SpinBot circles at v<=5 turning 10 deg/turn requests; fire(3) on scan; power-3 hits (+9 / -16).",
    ),
    Case(
        "RamFire",
        ("sample.RamFire", "sample.SittingDuck"),
        (Position(200, 300, 90), Position(500, 300, 0)),
        500,
        "RamFire turns 5 deg steps until it scans the duck, drives into it (rams: -0.6 each, bounce back), "
        "fires on onHitRobot and rams again; the duck dies in the extract.",
    ),
    Case(
        "Walls",
        ("sample.Walls", "sample.SittingDuck"),
        (Position(300, 250, 0), Position(550, 350, 0)),
        600,
        "Walls drives north into the wall (hit at speed 8), turns its gun 90, follows the walls clockwise, "
        "firing fire(2) with scan() peeking when it sees the duck.",
    ),
    Case(
        "Fire",
        ("sample.Fire", "sample.SittingDuck"),
        (Position(200, 300, 0), Position(500, 300, 0)),
        400,
        "Fire spins its gun 5 deg/turn; the first shot (turn 31 at the earliest) and hits on the duck; "
        "scan() inside onScannedRobot keeps it firing while the duck stays in the radar arc.",
    ),
    Case(
        "TrackFire",
        ("sample.TrackFire", "sample.SittingDuck"),
        (Position(200, 200, 0), Position(550, 400, 0)),
        400,
        "TrackFire turns its gun 10 deg steps, locks on (|bearing| <= 3 deg) and fires power 3 - |bearing| "
        "when gun heat is 0; hits on the duck.",
    ),
    Case(
        "MyFirstJuniorRobot",
        ("sample.MyFirstJuniorRobot", "sample.SittingDuck"),
        (Position(300, 300, 90), Position(600, 350, 0)),
        500,
        "JuniorRobot blocking calls on whole numbers: ahead(100), turnGunRight(360), back(100); on a scan "
        "turnGunTo(scannedAngle) and fire(1), which fires once the gun is cool and still (onStatus).",
    ),
    Case(
        "MyFirstJuniorRobotVsFire",
        ("sample.MyFirstJuniorRobot", "sample.Fire"),
        (Position(300, 300, 90), Position(600, 350, 0)),
        500,
        "The junior sample under fire: onHitByBullet's turnAheadLeft(100, 90 - hitByBulletBearing), the curve "
        "of JuniorRobotProxy.turnAndMove (max velocity and a turn rate set every turn).",
    ),
    Case(
        "BorderGuard",
        ("samplesentry.BorderGuard", "sample.SittingDuck"),
        (Position(50, 150, 0), Position(70, 420, 0)),
        500,
        "The sentry sample (BorderSentry, 500 energy) guards the west border: it drives along it towards the duck "
        "sitting in the border area, stops at the border's inner edge, and fires power 3 at it (damage counts "
        "in the border area only).",
    ),
    Case(
        "SpinBotVsWalls",
        ("sample.SpinBot", "sample.Walls"),
        (Position(250, 200, 90), Position(550, 400, 0)),
        600,
        "Two active robots (the benchmark pairing): both move and fire, so bullet-bullet hits and the random "
        "processing order can matter; see order_dependent_turns.",
    ),
)


def battle_text(case: Case) -> str:
    """The .battle file for a case: 800x600, one round, default rules."""
    return battle_file_text(case.robots, 1, width=WIDTH, height=HEIGHT, initial_positions=case.positions)


def robot_row(turn: Turn, index: int) -> list[float | str]:
    """One robot's fixture row (radians as in the file)."""
    r = turn.robots[index]
    return [
        r.x,
        r.y,
        r.body_heading,
        r.gun_heading,
        r.radar_heading,
        r.velocity,
        r.energy,
        r.gun_heat,
        r.state,
    ]


def first_difference(a: RobocodeRecording, b: RobocodeRecording) -> tuple[int | None, list[int]]:
    """First turn where any robot field or bullet differs between two traces, and all differing turns."""
    ta, tb = a.rounds[0].turns, b.rounds[0].turns
    differing: list[int] = []
    for x, y in zip(ta, tb, strict=False):
        rows_x = [robot_row(x, i) for i in range(len(x.robots))]
        rows_y = [robot_row(y, i) for i in range(len(y.robots))]
        bx = [(q.id, q.state, q.x, q.y) for q in x.bullets]
        by = [(q.id, q.state, q.x, q.y) for q in y.bullets]
        if rows_x != rows_y or bx != by:
            differing.append(x.turn)
    if len(ta) != len(tb):
        differing.append(min(len(ta), len(tb)))
    return (differing[0] if differing else None), differing


def bullet_records(rec: RobocodeRecording) -> tuple[list[dict[str, object]], list[dict[str, object]]]:
    """Bullet creations (first sighting) and first non-MOVING state of each bullet, explosions excluded."""
    created: list[dict[str, object]] = []
    ended: list[dict[str, object]] = []
    seen: set[str] = set()
    done: set[str] = set()
    turns = rec.rounds[0].turns
    for i, t in enumerate(turns):
        for b in t.bullets:
            if b.is_explosion:
                continue
            if b.id not in seen:
                seen.add(b.id)
                prev = turns[i - 1].robots[b.owner] if i > 0 else None
                created.append(
                    {
                        "turn": t.turn,
                        "id": b.id,
                        "owner": b.owner,
                        "power": b.power,
                        "origin": [prev.x, prev.y] if prev is not None else None,
                        "x": b.x,
                        "y": b.y,
                        "heading": b.heading,
                        "state": b.state,
                    }
                )
            if b.state != BulletState.MOVING and b.id not in done:
                done.add(b.id)
                ended.append({"turn": t.turn, "id": b.id, "state": b.state, "victim": b.victim, "x": b.x, "y": b.y})
    return created, ended


def events_summary(rec: RobocodeRecording) -> list[str]:
    """Short human-readable list of robot state changes (wall hits, rams, deaths) in the extract."""
    out: list[str] = []
    turns = rec.rounds[0].turns
    for t in turns:
        for r in t.robots:
            if r.state != "ACTIVE":
                out.append(f"turn {t.turn}: {r.short_name} {r.state}")
    # collapse runs of DEAD
    seen_dead: set[str] = set()
    result: list[str] = []
    for line in out:
        if line.endswith(" DEAD"):
            who = line.split(": ", 1)[1]
            if who in seen_dead:
                continue
            seen_dead.add(who)
        result.append(line)
    return result


def record(
    case: Case, seed: int, tmp: Path, tag: str, attempts: int = 3
) -> tuple[RobocodeRecording, list[dict[str, object]], int]:
    """Run one case with one seed: (first round cut to case.turns, results table, full round length).

    A run in which a robot skipped a turn within the extract (CPU-time limit, busy machine) is retried.
    """
    battle = tmp / f"{case.name}.battle"
    battle.write_text(battle_text(case))
    xml = tmp / f"{case.name}-{tag}.xml"
    results = tmp / f"{case.name}-{tag}.txt"
    for attempt in range(1, attempts + 1):
        run_robocode(battle, results, seed=seed, record_xml=xml, timeout=600)
        full = read_robocode_xml(xml)  # validates the whole file
        skipped = [
            f"turn {t.turn}: {r.short_name}: {r.output.strip()}"
            for t in full.rounds[0].turns[: case.turns]
            for r in t.robots
            if r.output and "skipped" in r.output.lower()
        ]
        if not skipped:
            break
        print(f"  {case.name} seed {seed} attempt {attempt}: {skipped[:2]}", file=sys.stderr)
    rec = read_robocode_xml(xml, rounds=1, max_turns=case.turns)
    return rec, parse_results(results.read_text()), len(full.rounds[0].turns)


@dataclass(frozen=True)
class Run:
    """One recorded run of a case."""

    seed: int
    rec: RobocodeRecording
    results: list[dict[str, object]]
    round_length: int


def _groups(runs: Sequence[Run]) -> list[list[Run]]:
    """Runs grouped by identical extracts, largest group first (ties: the group of the first run)."""
    groups: list[list[Run]] = []
    for r in runs:
        for g in groups:
            if same(g[0], r):
                g.append(r)
                break
        else:
            groups.append([r])
    return sorted(groups, key=lambda g: -len(g))


def same(a: Run, b: Run) -> bool:
    """True if two runs agree on every robot field and bullet over the extract."""
    return first_difference(a.rec, b.rec)[0] is None


def make_fixture(case: Case, seeds: Sequence[int], keep_xml: Path | None) -> dict[str, object]:
    """Record a case with all seeds and build its fixture dict from the trace most runs agree on.

    The primary seed runs twice, the others once. A run that disagrees with the majority is rerun with its
    seed: if the rerun agrees with the majority the difference was a timing glitch (a robot thread answering
    late on a busy machine), if it reproduces the difference the seed, i.e. the random processing order, matters.
    """
    primary = seeds[0]
    notes: list[str] = []
    order_turns: set[int] = set()
    with tempfile.TemporaryDirectory(prefix=f"trace_{case.name}_") as tmp_name:
        tmp = Path(tmp_name)
        counter = iter(range(10_000))

        def run(seed: int) -> Run:
            rec, results, length = record(case, seed, tmp, f"seed{seed}-{next(counter)}")
            return Run(seed, rec, results, length)

        runs = [run(primary), run(primary)] + [run(s) for s in seeds[1:]]
        for _ in range(3):  # make sure some trace is shared by at least two runs
            groups = _groups(runs)
            if len(groups[0]) >= 2:
                break
            runs.append(run(primary))
        groups = _groups(runs)
        majority = groups[0]
        best = next((r for r in majority if r.seed == primary), majority[0])
        agree = sorted({r.seed for r in majority})
        notes.append(
            f"{len(majority)} of {len(runs)} runs (seeds {', '.join(map(str, agree))}) agree over the extract; "
            "the fixture is that trace."
        )
        for other in [r for r in runs if r not in majority]:
            first, diff = first_difference(best.rec, other.rec)
            again = run(other.seed)
            if same(again, best):
                notes.append(
                    f"A seed-{other.seed} run differed from turn {first} but its rerun matched: a timing glitch "
                    "(a robot thread answering late), not the processing order."
                )
            elif same(again, other):
                order_turns.update(diff)
                notes.append(
                    f"Seed {other.seed} reproducibly differs from the fixture at {len(diff)} turns, first at "
                    f"turn {first}: Robocode's random processing order matters there."
                )
            else:
                notes.append(
                    f"A seed-{other.seed} run differed from turn {first} and its rerun differed again: timing glitches."
                )
        if not order_turns:
            notes.append(
                f"No order-dependent turns found: seeds {', '.join(map(str, seeds))} give the same trace "
                "over the extract."
            )
        if keep_xml is not None:
            keep_xml.mkdir(parents=True, exist_ok=True)
            for xml in tmp.glob("*.xml"):
                shutil.copy(xml, keep_xml / xml.name)
            for battle in tmp.glob("*.battle"):
                shutil.copy(battle, keep_xml / battle.name)
        results, round_length, fixture_seed = best.results, best.round_length, best.seed
    main_rec = best.rec
    turns = main_rec.rounds[0].turns
    t0 = turns[0]
    for i, p in enumerate(case.positions):
        r = t0.robots[i]
        if (r.x, r.y) != (p.x, p.y):
            notes.append(f"Warning: robot {i} started at ({r.x}, {r.y}), not at the requested ({p.x}, {p.y}).")
    created, ended = bullet_records(main_rec)
    s = main_rec.settings
    return {
        "case": case.name,
        "description": case.description,
        "source": "real Robocode 1.9.3.9 (Debian) -recordXML; regenerate: tests/conformance/record_traces.py",
        "seed": fixture_seed,
        "seeds_compared": list(seeds),
        "settings": {
            "width": s.width,
            "height": s.height,
            "num_rounds": s.num_rounds,
            "gun_cooling_rate": s.gun_cooling_rate,
            "inactivity_time": s.inactivity_time,
        },
        "robots": list(main_rec.robot_names),
        "initial_positions": [[p.x, p.y, p.heading] for p in case.positions],
        "units": "x, y in pixels (origin bottom-left, y up); headings in radians (0 = north, clockwise), "
        "as recorded; each row is the end-of-turn state; turn 0 = the start positions",
        "bullet_notes": "bullets_created: first turn a bullet is recorded (it has moved one step from "
        "'origin', the owner's position at the end of the previous turn; heading derived from that step). "
        "bullets_ended: first non-MOVING state; for HIT_VICTIM, x, y is Robocode's paint position (victim's "
        "end-of-turn position + impact offset), not the impact point",
        "round": 0,
        "round_length": round_length,
        "extract_turns": len(turns),
        "robot_fields": list(ROBOT_FIELDS),
        "turns": [{"turn": t.turn, "robots": [robot_row(t, i) for i in range(len(t.robots))]} for t in turns],
        "bullets_created": created,
        "bullets_ended": ended,
        "robot_events": events_summary(main_rec),
        "order_dependent_turns": sorted(order_turns),
        "notes": notes,
        "final_results": results,
    }


def main(argv: Sequence[str] | None = None) -> int:
    """Record the selected cases and write their fixtures."""
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--cases", help="comma-separated case names (default: all)")
    ap.add_argument("--seeds", default="42,1,7", help="primary seed first, then seeds to compare against")
    ap.add_argument("--out", type=Path, default=FIXTURE_DIR)
    ap.add_argument("--keep-xml", type=Path, help="also keep the full XML traces and .battle files here")
    args = ap.parse_args(argv)
    if not is_robocode_installed():
        print("Robocode is not installed (apt-get install robocode)", file=sys.stderr)
        return 2
    wanted = set(args.cases.split(",")) if args.cases else None
    seeds = [int(x) for x in args.seeds.split(",")]
    args.out.mkdir(parents=True, exist_ok=True)
    for case in CASES:
        if wanted is not None and case.name not in wanted:
            continue
        fixture = make_fixture(case, seeds, args.keep_xml)
        path = args.out / f"{case.name}.json"
        path.write_text(json.dumps(fixture, separators=(",", ":")) + "\n")
        size = path.stat().st_size
        print(
            f"{case.name}: {fixture['extract_turns']} turns, {len(fixture['bullets_created'])} bullets, "
            f"{size / 1024:.0f} KiB -> {path.relative_to(ROOT) if path.is_relative_to(ROOT) else path}"
        )
        for note in fixture["notes"]:
            print("   ", note)
        for ev in fixture["robot_events"][:12]:
            print("   ", ev)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
