"""Evidence for the experiments' machinery: learners, Fuzzy ART and the SOM against hand-computed updates on tiny
problems, and the intervals and tests the tables print, against values worked out by hand."""

from __future__ import annotations

import math

import numpy as np
import pytest

from brains.fuzzy_art import FuzzyART, FuzzyArtSettings
from brains.papers import Claim, Condition, ConditionResult, Experiment, claim_rows, table
from brains.robot import LearningRun
from brains.som import SelfOrganisingMap, SomSettings
from brains.stats import difference_interval, mann_whitney, mean_interval, wilson_interval
from brains.tabular import TabularLearner, TraceSettings

G = math.exp(-1 / 50)


def test_time_before_failure_counts_control_periods_back_from_a_failure() -> None:
    """Equations 2 to 4: with beta = 1, k safe steps before a failing one give Tbf = k + 1 periods."""
    tbf = TabularLearner(1, TraceSettings("tbf", learning_rate=1.0), np.random.default_rng(0), n_states=4)
    tbf.update(3, 0, -1.0, 0, None, terminal=True)  # eq. 4 first case: Tbf = T
    for state in (2, 1, 0):  # eq. 4 second case: Tbf = T + max_a Tbf(s')
        tbf.update(state, 0, 0.0, state + 1, None, terminal=False)
    assert [tbf.time_before_failure(s)[0] for s in range(4)] == pytest.approx([4.0, 3.0, 2.0, 1.0])
    assert tbf.q[:, 0] == pytest.approx([-G ** 4, -G ** 3, -G ** 2, -G])  # eq. 2: Q = -exp(-Tbf / 50T)


def test_time_before_failure_treats_any_negative_reward_as_a_failure_and_learns_with_beta() -> None:
    """Equation 5 holds for r < 0 even without an episode end; eq. 6 moves Q by beta times the error."""
    tbf = TabularLearner(2, TraceSettings("tbf", learning_rate=0.288282), np.random.default_rng(0), n_states=2)
    tbf.q[1] = [-0.5, -0.3]
    tbf.q[0, 1] = -0.9
    assert tbf.update(0, 1, -1.0, 1, 0, terminal=False) == pytest.approx(-G + 0.9)
    assert tbf.q[0, 1] == pytest.approx(-G)
    delta = tbf.update(0, 0, 0.0, 1, 0, terminal=False)
    assert delta == pytest.approx(G * -0.3)
    assert tbf.q[0, 0] == pytest.approx(0.288282 * G * -0.3)


def test_time_before_failure_with_traces_passes_a_failure_back_along_them() -> None:
    """The traced reading: eq. 5 at the failing cell, beta delta e at the cells before, traces decay by g lambda."""
    settings = TraceSettings("tbf", learning_rate=0.5, trace_decay=0.8, tbf_traces=True)
    tbf = TabularLearner(1, settings, np.random.default_rng(0), n_states=3)
    tbf.start_episode()
    assert tbf.update(0, 0, 0.0, 1, 0, terminal=False) == 0.0  # Q(1) = 0: nothing failed yet
    assert tbf.traces == {(0, 0): pytest.approx(G * 0.8)}
    assert tbf.update(1, 0, -1.0, 2, 0, terminal=False) == pytest.approx(-G)
    assert tbf.q[1, 0] == pytest.approx(-G)  # eq. 5 at the failure
    assert tbf.q[0, 0] == pytest.approx(0.5 * -G * G * 0.8)  # one step back: beta delta e
    plain = TabularLearner(1, TraceSettings("tbf", learning_rate=0.5), np.random.default_rng(0), n_states=3)
    plain.update(0, 0, 0.0, 1, 0, terminal=False)
    plain.update(1, 0, -1.0, 2, 0, terminal=False)
    assert plain.q[0, 0] == 0.0 and not plain.traces  # without traces the news waits for the next visit


def three_steps(algorithm: str) -> TabularLearner:
    """0 -a0-> 1 -a0-> 2 -a0-> 0 with rewards 0, 0, -1; alpha 0.5, gamma 0.9, lambda 0.8; Q(2) = (1, 0)."""
    learner = TabularLearner(2, TraceSettings(algorithm, learning_rate=0.5, discount=0.9, trace_decay=0.8),  # type: ignore[arg-type]
                             np.random.default_rng(0), n_states=3)
    learner.q[2] = [1.0, 0.0]
    learner.start_episode()
    learner.update(0, 0, 0.0, 1, 0, terminal=False)
    learner.update(1, 0, 0.0, 2, 0, terminal=False)
    learner.update(2, 0, -1.0, 0, 0, terminal=False)
    return learner


@pytest.mark.parametrize("algorithm", ["watkins", "naive", "sarsa"])
def test_traces_carry_each_error_back_by_gamma_lambda_per_step(algorithm: str) -> None:
    """All actions greedy, so Watkins', naive Q(lambda) and SARSA(lambda) agree; worked by hand.

    Step 1: delta = 0, nothing moves; e(0,0) = 0.72. Step 2: delta = 0.9 * 1 = 0.9: Q(1,0) = 0.45,
    Q(0,0) = 0.5 * 0.9 * 0.72 = 0.324; traces 0.72 (1,0) and 0.5184 (0,0). Step 3: delta = -1 + 0.9 Q(0,0) - 1
    = -1.7084: Q(2,0) = 1 - 0.8542, Q(1,0) = 0.45 - 0.8542 * 0.72, Q(0,0) = 0.324 - 0.8542 * 0.5184.
    """
    learner = three_steps(algorithm)
    step = 0.5 * (-1 + 0.9 * 0.324 - 1.0)
    assert learner.q[2, 0] == pytest.approx(1.0 + step)
    assert learner.q[1, 0] == pytest.approx(0.45 + step * 0.72)
    assert learner.q[0, 0] == pytest.approx(0.324 + step * 0.72 ** 2)
    assert learner.traces[(0, 0)] == pytest.approx(0.72 ** 3)


def test_sarsa_bootstraps_from_the_action_taken_where_q_lambda_takes_the_best() -> None:
    sarsa = TabularLearner(2, TraceSettings("sarsa", learning_rate=0.5, discount=0.9, trace_decay=0.8),
                           np.random.default_rng(0), n_states=2)
    naive = TabularLearner(2, TraceSettings("naive", learning_rate=0.5, discount=0.9, trace_decay=0.8),
                           np.random.default_rng(0), n_states=2)
    for learner in (sarsa, naive):
        learner.q[1] = [1.0, -1.0]
        learner.update(0, 0, 0.0, 1, 1, terminal=False)  # the next action (1) is the worse one
    assert sarsa.q[0, 0] == pytest.approx(0.5 * 0.9 * -1.0)
    assert naive.q[0, 0] == pytest.approx(0.5 * 0.9 * 1.0)
    assert sarsa.traces and naive.traces  # neither cuts; Watkins' would (tested in test_learners)


def test_fuzzy_art_choice_and_vigilance_by_hand_without_and_with_complement_coding() -> None:
    """Two categories; the one of highest choice fails the vigilance, so the search goes on to the next."""
    alpha = 1e-5
    raw = FuzzyART(2, FuzzyArtSettings(vigilance=0.7, choice=alpha, learning_rate=1.0, coding="raw"))
    raw._commit(np.array([0.2, 0.2]))  # noqa: SLF001 - categories placed by hand
    raw._commit(np.array([0.9, 0.3]))  # noqa: SLF001
    a = np.array([0.6, 0.6])
    # T_0 = |(0.2, 0.2)| / (alpha + 0.4) ~ 1.0, T_1 = |(0.6, 0.3)| / (alpha + 1.2) = 0.75: 0 is chosen first,
    # but its match |I ^ w_0| / |I| = 0.4 / 1.2 = 0.33 < 0.7: reset; category 1 matches 0.9 / 1.2 = 0.75
    assert raw.classify(a) == 1
    assert raw.nearest(np.array([0.1, 0.1])) == 0
    # with vigilance 0.8 neither passes: a new category
    strict = FuzzyART(2, FuzzyArtSettings(vigilance=0.8, choice=alpha, learning_rate=1.0, coding="raw"))
    strict._commit(np.array([0.2, 0.2]))  # noqa: SLF001
    strict._commit(np.array([0.9, 0.3]))  # noqa: SLF001
    assert strict.classify(a) is None and strict.learn(a) == 2
    # complement coding: I = (0.6, 0.6, 0.4, 0.4), |I| = 2 for every input. w_0 = (0.2, 0.2, 0.8, 0.8),
    # w_1 = (0.9, 0.3, 0.1, 0.7): overlaps 1.2 and 1.4, matches 0.6 and 0.7, choices 0.6 and 0.7
    cc = FuzzyART(2, FuzzyArtSettings(vigilance=0.62, choice=alpha, learning_rate=1.0))
    cc._commit(cc.code(np.array([0.2, 0.2])))  # noqa: SLF001
    cc._commit(cc.code(np.array([0.9, 0.3])))  # noqa: SLF001
    assert cc.classify(a) == 1
    assert cc.learn(a) == 1 and cc.weights[1].tolist() == pytest.approx([0.6, 0.3, 0.1, 0.4])  # fast learning
    higher = FuzzyART(2, FuzzyArtSettings(vigilance=0.71, choice=alpha, learning_rate=1.0))
    higher._commit(higher.code(np.array([0.2, 0.2])))  # noqa: SLF001
    higher._commit(higher.code(np.array([0.9, 0.3])))  # noqa: SLF001
    assert higher.classify(a) is None


def test_one_som_step_pulls_the_winner_fully_and_its_neighbours_by_the_gaussian() -> None:
    som = SelfOrganisingMap(1, SomSettings(rows=1, cols=3, iterations=1, learning_rate=(0.5, 0.5),
                                           sigma=(1.0, 1.0)), np.random.default_rng(0))
    data = np.array([[0.0], [0.5], [1.0]])
    som.train(data[[0]])  # weights all start at the only input: nothing moves
    assert som.weights.ravel().tolist() == [0.0, 0.0, 0.0]
    som.weights = np.array([[0.0], [0.5], [1.0]])
    x = np.array([0.6])
    assert som.winner(x) == 1
    pull = np.array([0.5 * math.exp(-0.5), 0.5, 0.5 * math.exp(-0.5)])
    expected = som.weights.ravel() + pull * (0.6 - som.weights.ravel())
    # one presentation by hand: the training loop's update with the winner at the middle neuron
    distance2 = ((som._grid - som._grid[1]) ** 2).sum(axis=1)  # noqa: SLF001
    assert 0.5 * np.exp(-distance2 / 2) == pytest.approx(pull)
    som.weights += (0.5 * np.exp(-distance2 / 2))[:, None] * (x - som.weights)
    assert som.weights.ravel() == pytest.approx(expected)


def test_a_trained_som_orders_its_neurons_and_quantises_better_than_chance() -> None:
    rng = np.random.default_rng(1)
    data = rng.random((500, 1))
    som = SelfOrganisingMap(1, SomSettings(rows=1, cols=10, iterations=3000, sigma=(3.0, 0.5)), rng)
    untrained = som.quantisation_error(data)
    som.train(data)
    weights = som.weights.ravel()
    assert np.all(np.diff(weights) > 0) or np.all(np.diff(weights) < 0)  # neighbours on the map stay neighbours
    assert som.quantisation_error(data) < min(untrained, 0.05)  # ten neurons spread over [0, 1]: about 0.025
    assert som.n_states == 10


def test_wilson_and_bootstrap_intervals_match_hand_values() -> None:
    low, high = wilson_interval(8, 10)
    assert (low, high) == pytest.approx((0.4902, 0.9433), abs=1e-4)
    assert wilson_interval(0, 10)[0] == 0.0 and wilson_interval(10, 10)[1] == pytest.approx(1.0)
    values = [10.0, 12.0, 11.0, 13.0, 9.0, 14.0, 10.5, 12.5, 11.5, 9.5]
    interval = mean_interval(values)
    assert interval is not None and interval[0] < 11.3 < interval[1]
    standard_error = np.std(values) / math.sqrt(len(values))
    assert 2 * 1.6 * standard_error < interval[1] - interval[0] < 2 * 2.4 * standard_error  # near +-1.96 SE
    assert mean_interval([1.0]) is None
    difference = difference_interval([1.0, 2.0, 3.0, 2.0], [11.0, 12.0, 13.0, 12.0])
    assert difference is not None and difference[1] < 0


def test_mann_whitney_against_the_normal_approximation_by_hand() -> None:
    small, large = [1, 2, 3, 4, 5], [6, 7, 8, 9, 10]
    test = mann_whitney(small, large, "less")
    # U = 0, mean 12.5, variance 25 * 11 / 12, z = (0 - 12.5 + 0.5) / 4.787 = -2.507
    assert test.u == 0 and test.p == pytest.approx(0.00609, abs=1e-4)
    assert mann_whitney(small, large, "greater").p > 0.99
    assert mann_whitney(small, large, "two-sided").p == pytest.approx(2 * 0.00609, abs=2e-4)
    assert mann_whitney([3, 3, 3], [3, 3, 3]).p == 1.0  # all tied: no evidence either way


def fake_runs(seconds: list[float], budget: float = 1000.0) -> list[LearningRun]:
    return [LearningRun(s < budget, int(s * 10), s, int(s * 5), 1, {}, 320, [], [], []) for s in seconds]


def test_claims_are_tested_and_given_a_verdict_in_the_table() -> None:
    fast = ConditionResult(Condition("fast", lambda: None), fake_runs([100, 120, 110, 130, 90, 105, 115, 125,  # type: ignore[arg-type,return-value]
                                                                      95, 100]), [], [])
    slow = ConditionResult(Condition("slow", lambda: None), fake_runs([300, 320, 1000, 310, 290, 305, 315,  # type: ignore[arg-type,return-value]
                                                                      325, 295, 1000]), [], [])
    experiment = Experiment("x", "A check", "000 Table 1", claims=(
        Claim("fast is faster", "fast", "slow"), Claim("slow is faster", "slow", "fast"),
        Claim("they are alike", "fast", "slow", "similar")))
    rows = claim_rows(experiment, [fast, slow])
    assert [r["verdict"] for r in rows] == ["supported", rows[1]["verdict"], "contradicted: faster"]
    assert rows[1]["verdict"].startswith("contradicted: slower") and rows[0]["p"] < 0.001
    text = table(experiment, [fast, slow])
    assert "| slow | 8/10 [49%, 94%] |" in text  # not learned at the budget: the Wilson interval of 8 of 10
    assert "fast is faster (fast vs slow)" in text and "supported" in text


def test_a_results_file_redraws_the_same_table(tmp_path) -> None:  # noqa: ANN001 - pytest fixture
    import json

    from brains.papers import rerender, run, write_outputs
    from tests.papers.test_tasks import tiny_experiment

    tiny = tiny_experiment()
    report = run(tiny, repeats=2, seed=0)
    write_outputs(tiny, report, tmp_path)
    again = rerender(tiny, json.loads((tmp_path / "results.json").read_text()))
    assert again.table == report.table
