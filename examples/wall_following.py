"""Train SARSA(lambda) to follow the room's walls, then save a GIF of the greedy tank with its laser.

    python examples/wall_following.py --gif docs/wall-following.gif

Prints the learning time (simulated, 0.1 s a turn) and how long the greedy policy then ran without a failure.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from brains.grid import STUDY_320
from brains.papers import EXPLORATION, SARSA_002, clock
from brains.robot import Agent, GridBuilder, LearnedCriterion, WallInputs, train
from brains.tabular import TabularLearner
from envs.tasks import WallFollowing, WallFollowingEnv


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--gif", type=Path, default=None, help="write the greedy run as an animated GIF")
    parser.add_argument("--turns", type=int, default=2000, help="turns of the greedy run")
    args = parser.parse_args()

    env = WallFollowingEnv(WallFollowing(max_turns=500))
    agent = Agent(WallInputs(), GridBuilder(STUDY_320), TabularLearner(len(env.settings.actions), SARSA_002),
                  EXPLORATION)
    run = train(env, agent, LearnedCriterion(2000, budget=200_000), seed=args.seed)
    print(f"learned: {run.learned} after {run.turns} turns ({clock(run.seconds)} simulated), {run.episodes} episodes")

    show = WallFollowingEnv(render_mode="rgb_array" if args.gif else None)
    show.reset(seed=args.seed + 100)
    frames = []
    info: dict = {"failure": None}
    while show.turns < args.turns:
        action = agent.learner.greedy(agent.observe(show))
        _, _, terminated, _, info = show.step(action)
        if args.gif and show.turns % 20 == 0:
            frames.append(show.render())
        if terminated:
            break
    print(f"greedy run: {show.turns} turns, failure: {info['failure']}")
    if args.gif and frames:
        from PIL import Image

        images = [Image.fromarray(np.asarray(f)).resize((300, 200)) for f in frames]
        images[0].save(args.gif, save_all=True, append_images=images[1:], duration=80, loop=0, optimize=True)
        print(f"wrote {args.gif} ({len(images)} frames)")


if __name__ == "__main__":
    main()
