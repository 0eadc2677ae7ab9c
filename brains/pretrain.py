"""Pretraining a Q-network on a saved look-up table, with k-fold cross-validation, as in the study.

The table's visited cells become a regression data set: the centre of each state's bins (scaled as the network
sees states) and the action, with the table's value as the target. Every setting of the grid (hidden units x
step size x momentum) is trained on k-1 folds and scored on the held-out one, reporting the training and
validation RMS error; the setting with the lowest mean validation RMS is trained on every cell and becomes the
network's starting point.

All settings and folds of the grid train at once as one batch of independent one-hidden-layer networks
(:class:`_NetGrid`): the same mini-batch SGD with momentum that ``torch.optim.SGD`` does, network by network,
but in a few tensor operations per step instead of hundreds of small ones.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, replace
from typing import Literal

import numpy as np
import torch

from brains.lut import LookupTableBrain
from brains.nn import ACTIVATIONS, NetSettings, QNetworkBrain


@dataclass(frozen=True, slots=True)
class PretrainSettings:
    """The cross-validation grid and the regression training of each of its settings."""

    folds: int = 2
    """k of the k-fold cross-validation (the study's 2)."""
    hidden_sizes: tuple[int, ...] = tuple(range(4, 26))
    """Hidden units to try (the study's 4 to 25)."""
    learning_rates: tuple[float, ...] = (0.01, 0.03, 0.1)
    """Step sizes to try."""
    momenta: tuple[float, ...] = (0.0, 0.5, 0.9)
    """Momentum values to try."""
    epochs: int = 150
    """Passes over the training folds per setting."""
    batch_size: int = 32
    """Cells per SGD step."""
    min_visits: int = 1
    """Only cells the table updated at least this often are data (unvisited cells hold no knowledge)."""
    weighting: Literal["visits", "uniform"] = "visits"
    """Weigh each cell's squared error by its visit count (a cell's value is an average of that many noisy
    targets, so its noise shrinks with visits), or every cell the same as the study did. RMS errors are
    reported with the same weights."""
    seed: int = 0
    """Seed of the folds, the initial weights and the batch order."""
    standardise: bool = True
    """Fit standardised inputs and targets (zero mean, unit spread), which SGD handles far better than the
    study's raw scales; the scaling is folded into the final weights, so the network still takes the study's
    inputs and gives Q-values, and every RMS is reported in Q units. False: fit the raw scales."""

    def __post_init__(self) -> None:
        if self.folds < 2:
            raise ValueError(f"cross-validation needs at least 2 folds, not {self.folds}")
        if not self.hidden_sizes or min(self.hidden_sizes) < 1:
            raise ValueError(f"hidden sizes must be at least 1, not {self.hidden_sizes}")
        if not self.learning_rates or not self.momenta:
            raise ValueError("give at least one learning rate and one momentum")
        if self.epochs < 1 or self.batch_size < 1:
            raise ValueError("epochs and batch_size must be at least 1")


@dataclass(frozen=True, slots=True)
class CVRow:
    """The cross-validated errors of one setting (means over the folds)."""

    hidden: int
    learning_rate: float
    momentum: float
    train_rms: float
    validation_rms: float


@dataclass(frozen=True, slots=True)
class PretrainResult:
    """Every setting's errors, the chosen one, and the error of the final fit on all cells."""

    rows: tuple[CVRow, ...]
    chosen: CVRow
    final_rms: float
    cells: int
    """Cells of the table used as data."""

    def to_dict(self) -> dict:
        """A JSON-able form (kept in the model file)."""
        return {"rows": [asdict(r) for r in self.rows], "chosen": asdict(self.chosen),
                "final_rms": self.final_rms, "cells": self.cells}


@dataclass(frozen=True, slots=True)
class TableData:
    """A table as regression data: inputs, targets and which targets count."""

    inputs: np.ndarray
    """``(n, n_inputs)`` float32, as the network's first layer sees them."""
    targets: np.ndarray
    """``(n, n_outputs)`` float32."""
    mask: np.ndarray
    """``(n, n_outputs)`` float32: the weight of each target (0 where it is not data)."""


def table_data(table: LookupTableBrain, settings: NetSettings, min_visits: int = 1,
               weighting: str = "visits") -> TableData:
    """The visited cells of ``table`` shaped for ``settings.head``, weighted by visits or uniformly."""
    probe = QNetworkBrain(table.layout, table.n_actions, replace(settings, hidden=(1,)))
    states = probe.encode(table.layout.centres())
    visited = table.visits >= min_visits
    if settings.head == "action-input":
        rows, actions = np.nonzero(visited)
        codes = probe.net.action_codes.numpy()[actions]
        inputs = np.concatenate([states[rows], codes], axis=1)
        targets = table.q[rows, actions][:, None]
        mask = table.visits[rows, actions][:, None].astype(np.float64)
    else:
        rows = np.flatnonzero(visited.any(axis=1))
        inputs = states[rows]
        targets = table.q[rows]
        mask = table.visits[rows] * visited[rows]
    if weighting == "uniform":
        mask = (mask > 0).astype(np.float64)
    elif weighting != "visits":
        raise ValueError(f"weighting is 'visits' or 'uniform', not {weighting!r}")
    return TableData(inputs.astype(np.float32), targets.astype(np.float32), mask.astype(np.float32))


class _NetGrid:
    """G independent one-hidden-layer networks trained together; unit and weight masks give each its shape."""

    def __init__(self, n_inputs: int, n_outputs: int, hidden: list[int], per_output: bool, activation: str,
                 generator: torch.Generator) -> None:
        groups, widest = len(hidden), max(hidden)
        blocks = n_outputs if per_output else 1
        units = widest * blocks
        self.activation = ACTIVATIONS[activation]()
        self.hidden_mask = torch.zeros(groups, units)
        self.out_mask = torch.zeros(groups, units, n_outputs)
        for g, h in enumerate(hidden):
            for b in range(blocks):
                self.hidden_mask[g, b * widest:b * widest + h] = 1.0
                outputs = slice(b, b + 1) if per_output else slice(None)
                self.out_mask[g, b * widest:b * widest + h, outputs] = 1.0
        bound1 = 1.0 / math.sqrt(n_inputs)
        bound2 = (1.0 / torch.tensor(hidden, dtype=torch.float32).sqrt()).view(groups, 1, 1)
        self.w1 = (torch.rand(groups, n_inputs, units, generator=generator) * 2 - 1) * bound1
        self.b1 = (torch.rand(groups, 1, units, generator=generator) * 2 - 1) * bound1
        self.w2 = (torch.rand(groups, units, n_outputs, generator=generator) * 2 - 1) * bound2 * self.out_mask
        self.b2 = (torch.rand(groups, 1, n_outputs, generator=generator) * 2 - 1) * bound2
        self.params = [self.w1, self.b1, self.w2, self.b2]
        for p in self.params:
            p.requires_grad_(True)
        self.velocity = [torch.zeros_like(p) for p in self.params]

    def forward(self, x: torch.Tensor, groups: slice = slice(None)) -> torch.Tensor:
        """``x`` ``(G, n, inputs)`` to ``(G, n, outputs)`` for the networks in ``groups``."""
        pre = torch.baddbmm(self.b1[groups], x, self.w1[groups])
        hidden = self.activation(pre) * self.hidden_mask[groups].unsqueeze(1)
        return torch.baddbmm(self.b2[groups], hidden, self.w2[groups] * self.out_mask[groups])

    def step(self, x: torch.Tensor, y: torch.Tensor, m: torch.Tensor, lr: torch.Tensor,
             momentum: torch.Tensor) -> None:
        """One SGD-with-momentum step of every network on its own batch (loss: half the weighted MSE)."""
        squared = m * (self.forward(x) - y) ** 2
        loss = (0.5 * squared.sum(dim=(1, 2)) / m.sum(dim=(1, 2)).clamp(min=1e-9)).sum()
        grads = torch.autograd.grad(loss, self.params)
        with torch.no_grad():
            shape = (-1, 1, 1)
            for p, v, g in zip(self.params, self.velocity, grads, strict=True):
                v.mul_(momentum.view(shape)).add_(g)
                p.sub_(lr.view(shape) * v)

    def rms(self, x: torch.Tensor, y: torch.Tensor, m: torch.Tensor, chunk: int = 16) -> torch.Tensor:
        """RMS error of every network on all of ``x`` ``(n, inputs)``, weighted by ``m`` ``(G, n, outputs)``.

        NaN or inf for a network that diverged. Networks go ``chunk`` at a time to bound the memory.
        """
        out = []
        with torch.no_grad():
            for start in range(0, len(self.w1), chunk):
                groups = slice(start, start + chunk)
                weights = m[groups]
                squared = weights * (self.forward(x.expand(weights.shape[0], -1, -1), groups) - y) ** 2
                out.append((squared.sum(dim=(1, 2)) / weights.sum(dim=(1, 2)).clamp(min=1e-9)).sqrt())
        return torch.cat(out)


def _train_grid(data: TableData, train_rows: list[np.ndarray], hidden: list[int], lrs: list[float],
                momenta: list[float], settings: NetSettings, pretrain: PretrainSettings,
                generator: torch.Generator, rng: np.random.Generator) -> _NetGrid:
    """Train one network per entry (its hidden size, step size, momentum and training rows)."""
    grid = _NetGrid(data.inputs.shape[1], data.targets.shape[1], hidden, settings.head == "net-per-action",
                    settings.activation, generator)
    x, y, m = (torch.from_numpy(a) for a in (data.inputs, data.targets, data.mask))
    lr, mom = torch.tensor(lrs), torch.tensor(momenta)
    smallest = min(len(rows) for rows in train_rows)
    batch = min(pretrain.batch_size, smallest)
    for _ in range(pretrain.epochs):
        order = np.stack([rng.permutation(rows)[:smallest] for rows in train_rows])
        for start in range(0, smallest - batch + 1, batch):
            idx = torch.from_numpy(order[:, start:start + batch])
            grid.step(x[idx], y[idx], m[idx], lr, mom)
    return grid


def cross_validate(table: LookupTableBrain, settings: NetSettings | None = None,
                   pretrain: PretrainSettings | None = None) -> tuple[QNetworkBrain, PretrainResult]:
    """Cross-validate the grid on ``table``, then fit the best setting on every cell: the pretrained brain.

    Only one-hidden-layer networks trained with SGD are cross-validated (as in the study); the brain gets the
    chosen hidden size, step size and momentum, and every other field of ``settings``.
    """
    settings = settings or NetSettings()
    pretrain = pretrain or PretrainSettings()
    data = table_data(table, settings, pretrain.min_visits, pretrain.weighting)
    n = len(data.inputs)
    if n < 2 * pretrain.folds:
        raise ValueError(f"the table has only {n} visited cells; {pretrain.folds}-fold cross-validation "
                         f"needs at least {2 * pretrain.folds}: train the table for more rounds")
    shift, spread, target_shift, target_spread = _scales(data, pretrain.standardise)
    data = TableData((data.inputs - shift) / spread, (data.targets - target_shift) / target_spread, data.mask)
    rng = np.random.default_rng(pretrain.seed)
    generator = torch.Generator().manual_seed(pretrain.seed)
    folds = np.array_split(rng.permutation(n), pretrain.folds)
    grid_settings = [(h, lr, mom) for h in pretrain.hidden_sizes for lr in pretrain.learning_rates
                     for mom in pretrain.momenta]
    entries = [(h, lr, mom, k) for h, lr, mom in grid_settings for k in range(pretrain.folds)]
    train_rows = [np.concatenate([f for j, f in enumerate(folds) if j != k]) for *_, k in entries]
    grid = _train_grid(data, train_rows, [e[0] for e in entries], [e[1] for e in entries],
                       [e[2] for e in entries], settings, pretrain, generator, rng)

    x, y, m = (torch.from_numpy(a) for a in (data.inputs, data.targets, data.mask))
    in_train = torch.zeros(len(entries), n, 1)
    for g, rows in enumerate(train_rows):
        in_train[g, rows] = 1.0
    train_rms = grid.rms(x, y, m * in_train).numpy() * target_spread
    validation_rms = grid.rms(x, y, m * (1.0 - in_train)).numpy() * target_spread
    rows = []
    for i, (h, lr, mom) in enumerate(grid_settings):
        span = slice(i * pretrain.folds, (i + 1) * pretrain.folds)
        rows.append(CVRow(h, lr, mom, float(np.mean(train_rms[span])), float(np.mean(validation_rms[span]))))
    finite = [r for r in rows if math.isfinite(r.validation_rms)]
    if not finite:
        raise ValueError("every setting of the grid diverged; try smaller learning rates")
    chosen = min(finite, key=lambda r: (r.validation_rms, r.hidden))

    final = _train_grid(data, [np.arange(n)], [chosen.hidden], [chosen.learning_rate], [chosen.momentum],
                        settings, pretrain, generator, rng)
    final_rms = float(final.rms(x, y, m.unsqueeze(0))[0]) * target_spread
    brain = QNetworkBrain(table.layout, table.n_actions,
                          replace(settings, hidden=(chosen.hidden,), learning_rate=chosen.learning_rate,
                                  momentum=chosen.momentum, optimizer="sgd"), seed=pretrain.seed)
    _copy_weights(final, chosen.hidden, brain, shift, spread, target_shift, target_spread)
    result = PretrainResult(tuple(rows), chosen, final_rms, n)
    brain.pretraining = result.to_dict()
    return brain, result


def _scales(data: TableData, standardise: bool) -> tuple[np.ndarray, np.ndarray, float, float]:
    """Input shift and spread per column, target shift and spread (all targets together); identity if not
    ``standardise``."""
    columns = data.inputs.shape[1]
    if not standardise:
        return np.zeros(columns, np.float32), np.ones(columns, np.float32), 0.0, 1.0
    spread = data.inputs.std(axis=0)
    spread[spread == 0] = 1.0
    targets = data.targets[data.mask > 0]
    target_spread = float(targets.std()) or 1.0
    return (data.inputs.mean(axis=0).astype(np.float32), spread.astype(np.float32), float(targets.mean()),
            target_spread)


def _copy_weights(grid: _NetGrid, hidden: int, brain: QNetworkBrain, shift: np.ndarray, spread: np.ndarray,
                  target_shift: float, target_spread: float) -> None:
    """Put the grid's only network into the brain's ``QNetwork`` (any head), folding the scaling in:
    ``((x - shift) / spread) W1 + b1 = x (W1 / spread) + (b1 - (shift / spread) W1)``, and the output times
    ``target_spread`` plus ``target_shift``."""
    widest = grid.hidden_mask.shape[1] // len(brain.net.nets)
    inv = torch.from_numpy(1.0 / spread).unsqueeze(1)
    offset = torch.from_numpy(shift / spread).unsqueeze(0)
    with torch.no_grad():
        for b, net in enumerate(brain.net.nets):
            units = slice(b * widest, b * widest + hidden)
            outputs = slice(b, b + 1) if brain.settings.head == "net-per-action" else slice(None)
            first, last = net[0], net[2]
            w1 = grid.w1[0, :, units]
            first.weight.copy_((w1 * inv).T)
            first.bias.copy_(grid.b1[0, 0, units] - (offset @ w1)[0])
            last.weight.copy_(grid.w2[0, units, outputs].T * target_spread)
            last.bias.copy_(grid.b2[0, 0, outputs] * target_spread + target_shift)
    brain.sync_target()
