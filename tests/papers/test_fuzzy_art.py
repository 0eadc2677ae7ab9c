"""Fuzzy ART on small inputs whose clustering is known by hand."""

from __future__ import annotations

import numpy as np
import pytest

from brains.fuzzy_art import FuzzyART, FuzzyArtSettings


def art(vigilance: float, coding: str = "complement", beta: float = 1.0) -> FuzzyART:
    return FuzzyART(2, FuzzyArtSettings(vigilance=vigilance, learning_rate=beta, coding=coding))  # type: ignore[arg-type]


def test_it_starts_empty_and_commits_a_category_per_new_situation() -> None:
    net = art(0.8)
    assert net.n_categories == 0 and net.classify(np.array([0.5, 0.5])) is None
    assert net.learn(np.array([0.1, 0.1])) == 0
    assert net.weights[0].tolist() == pytest.approx([0.1, 0.1, 0.9, 0.9])  # fast commit: w = I = (a, 1 - a)
    # [0.9, 0.9] matches category 0 by |I ^ w| / |I| = 0.4 / 2 = 0.2 < 0.8: a new category
    assert net.learn(np.array([0.9, 0.9])) == 1
    # [0.15, 0.1] matches it by (0.1 + 0.1 + 0.85 + 0.9) / 2 = 0.975: resonance, and the box grows
    assert net.learn(np.array([0.15, 0.1])) == 0
    assert net.weights[0].tolist() == pytest.approx([0.1, 0.1, 0.85, 0.9])
    assert net.n_categories == 2 and net.created_at == [1, 2]


def test_higher_vigilance_makes_finer_categories() -> None:
    points = np.array([[0.1, 0.1], [0.15, 0.1], [0.12, 0.14], [0.9, 0.9], [0.85, 0.88], [0.5, 0.5]])
    counts = []
    for vigilance in (0.5, 0.8, 0.99):
        net = art(vigilance)
        labels = [net.learn(p) for p in points]
        counts.append(net.n_categories)
        if vigilance == 0.8:
            assert labels == [0, 0, 0, 1, 1, 2]  # the two clusters and the lone point
    assert counts[0] < counts[1] < counts[2]
    assert counts[2] == len(points)


def test_the_slow_learning_rate_moves_weights_a_little() -> None:
    net = art(0.5, beta=0.0025)
    net.learn(np.array([0.2, 0.2]))
    net.learn(np.array([0.4, 0.2]))
    # w <- 0.0025 (I ^ w) + 0.9975 w; only the complement of the first input shrinks: 0.8 -> 0.8 - 0.0025 * 0.2
    assert net.weights[0].tolist() == pytest.approx([0.2, 0.2, 0.8 - 0.0025 * 0.2, 0.8])


def test_choice_prefers_the_category_that_fits_best() -> None:
    net = art(0.0)  # everything resonates: the choice function alone decides
    net.learn(np.array([0.1, 0.1]))
    net._commit(net.code(np.array([0.8, 0.8])))  # noqa: SLF001 - a second category, placed by hand
    assert net.learn(np.array([0.75, 0.8])) == 1


def test_complement_coding_keeps_the_amplitude_that_normalising_loses() -> None:
    normalised = art(0.9, coding="normalised")
    assert normalised.learn(np.array([0.1, 0.1])) == normalised.learn(np.array([0.9, 0.9])) == 0
    complement = art(0.9)
    assert complement.learn(np.array([0.1, 0.1])) != complement.learn(np.array([0.9, 0.9]))
    assert complement.code(np.array([0.3, 0.6])).sum() == pytest.approx(2.0)  # |I| = M


def test_nearest_answers_without_learning_and_the_cap_holds() -> None:
    net = FuzzyART(1, FuzzyArtSettings(vigilance=0.95, learning_rate=1.0, max_categories=2))
    net.learn(np.array([0.0]))
    net.learn(np.array([1.0]))
    assert net.learn(np.array([0.4])) == 0 and net.n_categories == 2  # capped: the best-choice category
    before = net.weights.copy()
    assert net.nearest(np.array([0.9])) == 1
    assert np.array_equal(net.weights, before)


def test_wrong_inputs_say_what_is_expected() -> None:
    with pytest.raises(ValueError, match="takes 2 inputs"):
        art(0.5).learn(np.array([0.1, 0.2, 0.3]))
    with pytest.raises(ValueError, match="vigilance"):
        FuzzyArtSettings(vigilance=1.5)
