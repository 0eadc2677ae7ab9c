"""What users of the environments notice: cycles, held actions, rewards, episode ends, observations."""

from __future__ import annotations

import math
import re
import subprocess
import sys

import numpy as np
import pytest

from arena import BattleSettings, rules
from envs import ArenaParallelEnv, DuelEnv, RewardWeights, env, parallel_env
from envs.observation import OPPONENT_FEATURES, OWN_FEATURES, observation_bounds

NO_LIMIT = BattleSettings(num_rounds=10, turn_time_limit=None)


def zero_action() -> np.ndarray:
    return np.zeros(5, dtype=np.float32)


def action(velocity: float = 0.0, body: float = 0.0, gun: float = 0.0, radar: float = 0.0,
           fire: float = -1.0) -> np.ndarray:
    return np.array([velocity, body, gun, radar, fire], dtype=np.float32)


def test_the_battle_advances_once_per_cycle_after_every_agent_acted() -> None:
    aec = env(n_agents=3, opponents=["SittingDuck"])
    aec.reset(seed=1)
    battle = aec.unwrapped.core.battle
    for expected_agent in ("agent_0", "agent_1"):
        assert aec.agent_selection == expected_agent
        aec.step(zero_action())
        assert battle.time == 0
    aec.step(zero_action())
    assert battle.time == 1 and aec.agent_selection == "agent_0"


def test_turns_per_action_holds_the_action() -> None:
    par = parallel_env(n_agents=2, opponents=["SittingDuck"], turns_per_action=4,
                       positions=[(100, 100, 0), (700, 500, 0), (400, 300, 0)])
    par.reset(seed=1)
    observations, *_ = par.step({"agent_0": action(velocity=1.0), "agent_1": action(body=1.0)})
    assert par.core.battle.time == 4
    assert observations["agent_0"][8] == pytest.approx(4 / rules.MAX_VELOCITY)  # 1 px/turn faster per turn
    heading = math.atan2(observations["agent_1"][2], observations["agent_1"][3])
    assert heading == pytest.approx(math.radians(40))  # 10 deg/turn standing still


def test_continuous_fire_uses_the_power_asked_for() -> None:
    par = parallel_env(opponents=["SittingDuck"], positions=[(100, 100, 0), (700, 500, 0)])
    par.reset(seed=1)
    for _ in range(30):  # the gun cools from 3 to 0
        observations, *_ = par.step({"agent_0": action(fire=1.0)})
    energy_before = par.core.battle.snapshot().robots[0].energy
    observations, *_ = par.step({"agent_0": action(fire=1.0)})
    assert par.core.battle.snapshot().robots[0].energy == pytest.approx(energy_before - 3.0)
    assert observations["agent_0"][10] == pytest.approx((rules.gun_heat(3.0) - 0.1) / 3, abs=1e-6)


@pytest.mark.parametrize(("opponent", "exact"), [("SpinBot", True), ("RamFire", False)])
def test_score_reward_adds_up_to_the_robocode_round_score(opponent: str, exact: bool) -> None:
    par = parallel_env(opponents=[opponent], action_mode="discrete", settings=NO_LIMIT)
    space = par.action_space("agent_0")
    space.seed(0)
    par.reset(seed=0)
    for _ in range(4):
        total = 0.0
        while par.agents:
            _, rewards, _, _, infos = par.step({"agent_0": space.sample()})
            total += rewards["agent_0"]
        assert total == pytest.approx(infos["agent_0"]["score"])
        battle = par.core.battle
        par.reset()  # plays out the round, so its result is in
        engine_score = battle.round_results[-1].scores["agent_0"]
        # a killing bullet's damage is capped at the victim's energy, which the tank knows from its last scan
        assert abs(total - engine_score) <= (1e-9 if exact else 1.2 * rules.bullet_damage(3.0))


def test_event_rewards_of_the_seed_study() -> None:
    par = parallel_env(opponents=["SittingDuck"], reward="events", positions=[(100, 300, 270), (600, 300, 0)])
    par.reset(seed=1)
    rewards = []
    for _ in range(20):  # backwards (east) is free, forwards (west) reaches the wall after 82 px
        _, reward, *_ = par.step({"agent_0": action(velocity=1.0)})
        rewards.append(reward["agent_0"])
    assert rewards[rewards.index(-2.0) - 1] == 0.0 and set(rewards) <= {0.0, -2.0}
    hunter = parallel_env(opponents=["SittingDuck"], action_mode="discrete",
                          reward=RewardWeights(score=0.0, bullet_hit=3.0, win=10.0))
    hunter.reset(seed=1)
    total, hits = 0.0, 0
    while hunter.agents:
        _, reward, terminated, _, infos = hunter.step({"agent_0": 2})
        total += reward["agent_0"]
        hits += sum(b.owner == 0 and b.state == "hit_victim" and b.frame == 0
                    for b in hunter.core.battle.snapshot().bullets)
    assert infos["agent_0"]["won"] and terminated["agent_0"] and hits >= 5
    assert total == 3.0 * hits + 10.0


def test_an_agent_that_dies_is_terminated_and_leaves() -> None:
    par = parallel_env(n_agents=2, opponents=["SpinBot"], action_mode="discrete", max_cycles=None)
    par.reset(seed=2)
    done: dict[str, np.ndarray] = {}
    while par.agents:
        observations, _, terminated, truncated, infos = par.step({a: 0 for a in par.agents})
        for agent in terminated:
            assert not truncated[agent]
            if terminated[agent]:
                done[agent] = observations[agent]
                assert agent not in par.agents
    assert set(done) == {"agent_0", "agent_1"}
    assert sum(observations[9] == 0.0 for observations in done.values()) >= 1  # a dead tank's energy reads 0


def test_truncation_at_max_cycles() -> None:
    par = parallel_env(opponents=["SittingDuck"], max_cycles=5)
    par.reset(seed=1)
    for step in range(5):
        _, _, terminated, truncated, _ = par.step({"agent_0": zero_action()})
        assert truncated["agent_0"] == (step == 4) and not terminated["agent_0"]
    assert par.agents == []


def test_resets_play_the_battles_rounds_then_a_new_battle() -> None:
    par = parallel_env(opponents=["SittingDuck"], action_mode="discrete",
                       settings=BattleSettings(num_rounds=2, turn_time_limit=None))
    _, infos = par.reset(seed=5)
    first = par.core.battle
    assert infos["agent_0"]["round"] == 0
    while par.agents:
        par.step({"agent_0": 2})
    _, infos = par.reset()
    assert infos["agent_0"]["round"] == 1 and par.core.battle is first
    _, infos = par.reset()
    assert infos["agent_0"]["round"] == 0 and par.core.battle is not first


def test_observations_are_in_the_documented_ranges() -> None:
    row = re.compile(r"^\s*\| ([0-9, +k]+?)\s*\| (.+?)\s*\| \[(-?\d), (\d)\]", re.MULTILINE)
    rows = row.findall(ArenaParallelEnv.__doc__ or "")
    low, high = observation_bounds(2)
    documented = 0
    for index_text, _, row_low, row_high in rows:
        first, repeated = index_text.split("+")[0], "9k" in index_text
        for index in (int(i) for i in first.split(",")):
            for k in range(2 if repeated else 1):
                position = index + 9 * k
                assert (low[position], high[position]) == (float(row_low), float(row_high)), position
                documented += 1
    assert documented == len(low) == len(OWN_FEATURES) + 2 * len(OPPONENT_FEATURES)


def test_radar_observation_matches_the_battle() -> None:
    par = parallel_env(opponents=["SittingDuck"], action_mode="discrete",
                       positions=[(100, 100, 0), (500, 400, 0)])
    observations, _ = par.reset(seed=1)
    assert observations["agent_0"][19] == 1.0  # not seen yet
    for _ in range(10):
        observations, *_ = par.step({"agent_0": 0})
    seen = observations["agent_0"]
    me, duck = par.core.battle.snapshot().robots
    assert seen[19] <= 0.01 and seen[11] == 1.0
    distance = math.hypot(duck.x - me.x, duck.y - me.y)
    assert seen[14] * math.hypot(800, 600) == pytest.approx(distance, rel=1e-5)
    bearing = math.atan2(duck.x - me.x, duck.y - me.y) - me.heading
    assert (seen[12], seen[13]) == pytest.approx((math.sin(bearing), math.cos(bearing)), abs=1e-5)
    assert seen[18] == pytest.approx(duck.energy / 100)


def test_discrete_agent_beats_sitting_duck() -> None:
    duel = DuelEnv(opponent="SittingDuck", action_mode="discrete")
    duel.reset(seed=1)
    terminated = False
    while not terminated:
        _, _, terminated, _, info = duel.step(2)
    assert info["won"]


def test_bad_options_say_what_is_allowed() -> None:
    with pytest.raises(ValueError, match="action_mode must be"):
        parallel_env(opponents=["SittingDuck"], action_mode="joystick")
    with pytest.raises(ValueError, match="reward must be one of"):
        parallel_env(opponents=["SittingDuck"], reward="points")
    with pytest.raises(ValueError, match="at least two tanks"):
        parallel_env(opponents=())  # parallel_env() alone plays SpinBot
    with pytest.raises(TypeError, match="n_agents= is not an option"):
        DuelEnv(n_agents=2)
    par = parallel_env(opponents=["SittingDuck"], action_mode="discrete")
    par.reset(seed=1)
    with pytest.raises(ValueError, match="a discrete action is 0..3"):
        par.step({"agent_0": 7})


def test_obstacles_stop_the_tank_like_a_wall() -> None:
    wall = [(300.0, 100.0), (320.0, 100.0), (320.0, 500.0), (300.0, 500.0)]
    par = parallel_env(opponents=["SittingDuck"], reward="events", obstacles=[wall],
                       positions=[(200, 300, 90), (600, 300, 0)])
    par.reset(seed=1)
    rewards = [par.step({"agent_0": action(velocity=1.0)})[1]["agent_0"] for _ in range(20)]
    assert -2.0 in rewards and par.core.battle.snapshot().robots[0].x < 300 - rules.ROBOT_HALF_SIZE + 1


def test_importing_envs_loads_no_bots_until_a_battle_is_built() -> None:
    code = "import sys, envs; assert 'bots' not in sys.modules, 'envs imported bots'"
    subprocess.run([sys.executable, "-c", code], check=True)
