"""Cost of watching battles: ms per drawn frame, the recorder's cost, a recording's size and load time.

`python benchmarks/render_bench.py` records SpinBot vs Walls for 10 rounds (seed 1), then draws a sample of
its turns at two scales. Times are CPU times of this process (the machine is shared). Options: --rounds,
--frames (turns drawn per scale), --bots, --seed.
"""

from __future__ import annotations

import argparse
import os
import tempfile
import time
from pathlib import Path

os.environ.setdefault("SDL_VIDEODRIVER", "dummy")

from arena import BattleSettings  # noqa: E402
from arena.recording import Recorder, Recording  # noqa: E402
from bots import create_battle  # noqa: E402


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=10)
    parser.add_argument("--frames", type=int, default=400, help="turns drawn per scale")
    parser.add_argument("--bots", nargs="+", default=["SpinBot", "Walls"])
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args()
    settings = BattleSettings(num_rounds=args.rounds, turn_time_limit=None)

    battle = create_battle(args.bots, settings, seed=args.seed)
    snapshots: list = []
    battle.add_observer(snapshots.append)
    start = time.process_time()
    results = battle.run()
    played = time.process_time() - start
    start = time.process_time()
    recorder = Recorder(battle)
    for snapshot in snapshots:
        recorder(snapshot)
    recording = recorder.recording(results)
    packed = time.process_time() - start
    assert list(recording.snapshots()) == snapshots, "the recording differs from the battle"

    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "battle.tankrec"
        start = time.perf_counter()
        recording.save(path)
        saved = time.perf_counter() - start
        size = path.stat().st_size
        start = time.perf_counter()
        recording = Recording.load(path)
        loaded = time.perf_counter() - start
    turns = recording.num_frames
    start = time.perf_counter()
    for i in range(turns):
        recording.snapshot(i)
    rebuilt = time.perf_counter() - start

    print(f"{' vs '.join(args.bots)}, {args.rounds} rounds, seed {args.seed}: {turns} recorded turns")
    print(f"battle: {played / turns * 1e6:.0f} us CPU per turn (with snapshots); recording it: "
          f"{packed / turns * 1e6:.1f} us per turn ({packed / played:.1%} of the battle)")
    print(f"recording: {size / 1e3:.0f} kB ({size / turns:.0f} bytes per turn), saved in {saved * 1e3:.0f} "
          f"ms, loaded in {loaded * 1e3:.0f} ms, snapshots at {rebuilt / turns * 1e6:.0f} us per turn")

    from arena.render import Renderer

    step = max(1, turns // args.frames)
    sample = snapshots[::step][: args.frames]
    for scale in (1.0, 0.5):
        renderer = Renderer(settings.width, settings.height, scale, settings.num_rounds)
        renderer.draw(sample[0])
        start = time.process_time()
        for snapshot in sample:
            renderer.draw(snapshot, recording.deaths(snapshot.round))
        per_frame = (time.process_time() - start) / len(sample)
        width, height = renderer.size
        print(f"render at scale {scale:g} ({width}x{height}): {per_frame * 1e3:.2f} ms per frame "
              f"({1 / per_frame:.0f} frames/s) over {len(sample)} turns")


if __name__ == "__main__":
    main()
