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
        "and reversals (onHitWall -> setBack); fire(1) when scanning the duck.",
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
                ended.append(
                    {"turn": t.turn, "id": b.id, "state": b.state, "victim": b.victim, "x": b.x, "y": b.y}
                )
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
    case: Case, seed: int, tmp: Path, keep_xml: Path | None, tag: str, attempts: int = 3
) -> tuple[RobocodeRecording, list[dict[str, object]], int]:
    """Run one case with one seed: (first round cut to case.turns, results table, full round length).

    A run in which a robot skipped turns (the engine's CPU-time limit, e.g. on a loaded machine) is retried.
    """
    battle = tmp / f"{case.name}.battle"
    battle.write_text(battle_text(case))
    xml = tmp / f"{case.name}-{tag}.xml"
    results = tmp / f"{case.name}-{tag}.txt"
    for attempt in range(1, attempts + 1):
        engine = run_robocode(battle, results, seed=seed, record_xml=xml, timeout=600)
        full = read_robocode_xml(xml)  # validates the whole file
        skipped = [
            f"turn {t.turn}: {r.short_name}: {r.output.strip()}"
            for t in full.rounds[0].turns
            for r in t.robots
            if r.output and "skipped" in r.output.lower()
        ]
        problems = list(engine.warnings) + skipped
        if not problems:
            break
        print(
            f"  {case.name} seed {seed} attempt {attempt}: robots skipped turns: {problems[:3]}",
            file=sys.stderr,
        )
    else:
        raise RuntimeError(f"{case.name} seed {seed}: robots skipped turns in all {attempts} attempts")
    rec = read_robocode_xml(xml, rounds=1, max_turns=case.turns)
    if keep_xml is not None:
        keep_xml.mkdir(parents=True, exist_ok=True)
        shutil.copy(xml, keep_xml / xml.name)
        shutil.copy(battle, keep_xml / battle.name)
    return rec, parse_results(results.read_text()), len(full.rounds[0].turns)


def make_fixture(case: Case, seeds: Sequence[int], keep_xml: Path | None) -> dict[str, object]:
    """Record a case with all seeds and build its fixture dict."""
    primary = seeds[0]
    with tempfile.TemporaryDirectory(prefix=f"trace_{case.name}_") as tmp_name:
        tmp = Path(tmp_name)
        main, results, round_length = record(case, primary, tmp, keep_xml, f"seed{primary}")
        repeat = record(case, primary, tmp, None, f"seed{primary}-repeat")[0]
        others = {s: record(case, s, tmp, None, f"seed{s}")[0] for s in seeds[1:]}
    notes: list[str] = []
    first_rep, _ = first_difference(main, repeat)
    notes.append(
        f"Repeat run with seed {primary}: "
        + (
            "identical over the extract."
            if first_rep is None
            else f"differs from turn {first_rep} (timing?)."
        )
    )
    order_turns: set[int] = set()
    for s, rec in others.items():
        first, diff = first_difference(main, rec)
        if first is None:
            notes.append(
                f"Seed {s}: identical to seed {primary} over the extract (no order-dependent turns)."
            )
        else:
            order_turns.update(diff)
            notes.append(
                f"Seed {s}: differs from seed {primary} at {len(diff)} turns, first at turn {first}: "
                "Robocode's random processing order (bullets, robot moves, scans) matters there."
            )
    turns = main.rounds[0].turns
    t0 = turns[0]
    for i, p in enumerate(case.positions):
        r = t0.robots[i]
        if (r.x, r.y) != (p.x, p.y):
            notes.append(
                f"Warning: robot {i} started at ({r.x}, {r.y}), not at the requested ({p.x}, {p.y})."
            )
    created, ended = bullet_records(main)
    s = main.settings
    return {
        "case": case.name,
        "description": case.description,
        "source": "real Robocode 1.9.3.9 (Debian) -recordXML; regenerate: tests/conformance/record_traces.py",
        "seed": primary,
        "seeds_compared": list(seeds),
        "settings": {
            "width": s.width,
            "height": s.height,
            "num_rounds": s.num_rounds,
            "gun_cooling_rate": s.gun_cooling_rate,
            "inactivity_time": s.inactivity_time,
        },
        "robots": list(main.robot_names),
        "initial_positions": [[p.x, p.y, p.heading] for p in case.positions],
        "units": "x, y in pixels (origin bottom-left, y up); headings in radians (0 = north, clockwise), "
        "as recorded; values are end-of-turn states; turn 0 = the start positions",
        "round": 0,
        "round_length": round_length,
        "extract_turns": len(turns),
        "robot_fields": list(ROBOT_FIELDS),
        "turns": [{"turn": t.turn, "robots": [robot_row(t, i) for i in range(len(t.robots))]} for t in turns],
        "bullets_created": created,
        "bullets_ended": ended,
        "robot_events": events_summary(main),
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
