"""Train Stable-Baselines3's PPO on ``tankarena/Duel-v0`` until it beats SittingDuck; measure its win rate.

The learner drives with the continuous actions (velocity, body, gun and radar turns, fire power), each held
for 4 turns, and is rewarded with the change in its Robocode score. It starts knowing nothing: it has to find
the duck with its radar, turn its gun onto it and shoot (or ram it). The win rate is the greedy policy's over
``--rounds`` rounds of battles seeded apart from training, next to an untrained policy's.

    python examples/train_sb3.py [--steps 50000] [--rounds 100] [--seed 0] [--save ppo_duel.zip]
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import gymnasium
import torch
from stable_baselines3 import PPO

import envs  # noqa: F401 - registers tankarena/Duel-v0

OPPONENT = "SittingDuck"
TURNS_PER_ACTION = 4


def make_env() -> gymnasium.Env:
    """The training and evaluation environment."""
    return gymnasium.make("tankarena/Duel-v0", opponent=OPPONENT, turns_per_action=TURNS_PER_ACTION)


def train(steps: int, seed: int) -> PPO:
    """PPO with SB3's defaults but for larger batches, trained for ``steps`` environment steps."""
    model = PPO("MlpPolicy", make_env(), n_steps=1024, batch_size=256, seed=seed, device="cpu")
    model.learn(total_timesteps=steps)
    return model


def win_rate(model: PPO, rounds: int, seed: int) -> float:
    """The share of ``rounds`` rounds the greedy policy wins (is the last tank standing)."""
    env = make_env()
    wins = 0
    observation, _ = env.reset(seed=seed)
    for _ in range(rounds):
        done = False
        while not done:
            action, _ = model.predict(observation, deterministic=True)
            observation, _, terminated, truncated, info = env.step(action)
            done = terminated or truncated
        wins += info["won"]
        observation, _ = env.reset()
    return wins / rounds


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=50_000, help="training steps (4 turns each)")
    parser.add_argument("--rounds", type=int, default=100, help="evaluation rounds")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--threads", type=int, default=1, help="torch threads")
    parser.add_argument("--save", type=Path, help="write the trained model here")
    args = parser.parse_args()
    torch.set_num_threads(args.threads)
    started = time.perf_counter()
    model = train(args.steps, args.seed)
    trained = time.perf_counter() - started
    if args.save:
        model.save(args.save)
    untrained = PPO("MlpPolicy", make_env(), seed=args.seed, device="cpu")
    before = win_rate(untrained, args.rounds, 10_000 + args.seed)
    rate = win_rate(model, args.rounds, 10_000 + args.seed)
    print(f"trained {args.steps} steps ({args.steps * TURNS_PER_ACTION} turns) in {trained:.0f} s")
    print(f"win rate against {OPPONENT} over {args.rounds} rounds: {rate:.0%} (untrained: {before:.0%})")


if __name__ == "__main__":
    main()
