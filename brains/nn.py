"""The network learner: an MLP Q-function in PyTorch.

By default it is the study's: one hidden layer, the bipolar sigmoid, SGD with momentum, one update per
transition. The study's own ideas for doing better are options: deeper nets, other activations, Adam,
experience replay, a target network, one output per action or one net per action.

Online, the network plays and learns dozens of times per round, one tiny batch at a time, where torch's fixed
cost per call dwarfs the arithmetic of a 17-unit net. For one hidden layer (the study's) :class:`KernelTwin`
does those steps in :mod:`brains.qkernel`'s loops, C in the compiled build; for deeper nets
:class:`NumpyTwin` does them in numpy on the same float32 weights (a replay update measured 188 us against
torch's 1,102 us, on a loaded machine): forward, the
gradient of the same loss, and ``torch.optim.SGD``'s momentum rule, step for step (a test holds the two paths to
each other). The torch module stays the model: pretraining fits it, files hold its ``state_dict``, and the
twin's weights are written back before every save. Adam and the ``net-per-action`` head run on torch.

Importing this module imports torch; ``import brains`` does not. Models are saved with ``torch.save`` as a
dict of tensors and plain values and loaded with ``weights_only=True``: loading never unpickles objects.
"""

from __future__ import annotations

import copy
import json
import zipfile
from array import array
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Literal

import numpy as np
import torch
from torch import nn

from brains.base import BrainFileError, LastTwo, StateLayout, Transition, check_layout, wrong_kind

FORMAT = "tankarena-nn-1"
"""The format tag written into every model file."""

Activation = Literal["bipolar-sigmoid", "tanh", "sigmoid", "relu"]
Head = Literal["action-input", "action-outputs", "net-per-action"]


@dataclass(frozen=True, slots=True)
class NetSettings:
    """Shape and training rule of the Q-network."""

    hidden: tuple[int, ...] = (19,)
    """Units per hidden layer; the study used one layer of 19 (pretraining's cross-validation picks it)."""
    activation: Activation = "bipolar-sigmoid"
    """Hidden-layer activation; the bipolar sigmoid is 2 / (1 + e^-x) - 1 (tanh(x / 2))."""
    head: Head = "action-input"
    """``action-input``: state and action in, one value out (the study's); ``action-outputs``: state in, one
    value per action out; ``net-per-action``: a separate net per action."""
    action_encoding: Literal["scalar", "one-hot"] = "one-hot"
    """How ``action-input`` feeds the action: one input per action, or the study's single number 1..4 (a
    network pretrained that way barely tells the actions apart: see the README's study section)."""
    optimizer: Literal["sgd", "adam"] = "sgd"
    """SGD with momentum (the study's) or Adam."""
    learning_rate: float = 0.01
    """Step size of every update."""
    momentum: float = 0.9
    """SGD momentum (ignored by Adam)."""
    discount: float = 0.9
    """Discount gamma per decision."""
    replay_size: int = 0
    """Transitions kept for experience replay; 0 learns from each transition once, as it comes (the study)."""
    batch_size: int = 32
    """Transitions per update with replay (the newest one always included)."""
    target_sync: int = 0
    """Copy the network to a target network every this many updates; 0 bootstraps from the network itself."""
    quantised_inputs: bool = False
    """Feed the centres of the table's bins instead of the continuous state (to mimic the table exactly)."""
    anchor: float = 0.0
    """L2-SP: every update also pulls each weight towards the value it had when online refinement began (the
    network pretraining made), the loss gaining ``0.5 * anchor * sum((w - w0)^2)``; 0: no pull."""

    def __post_init__(self) -> None:
        if not self.hidden or any(h < 1 for h in self.hidden):
            raise ValueError(f"hidden layers need at least one unit each, not {self.hidden}")
        choices = {"activation": ("bipolar-sigmoid", "tanh", "sigmoid", "relu"),
                   "head": ("action-input", "action-outputs", "net-per-action"),
                   "action_encoding": ("scalar", "one-hot"), "optimizer": ("sgd", "adam")}
        for name, allowed in choices.items():
            if getattr(self, name) not in allowed:
                raise ValueError(f"{name} must be one of {', '.join(allowed)}, not {getattr(self, name)!r}")
        if not self.learning_rate > 0:
            raise ValueError(f"the learning rate must be positive, not {self.learning_rate}")
        if self.replay_size < 0 or self.target_sync < 0 or self.batch_size < 1:
            raise ValueError("replay_size and target_sync must be >= 0 and batch_size >= 1")
        if not self.anchor >= 0:
            raise ValueError(f"the anchor must be 0 or more, not {self.anchor}")


class BipolarSigmoid(nn.Module):
    """2 / (1 + e^-x) - 1: the study's activation, a sigmoid stretched to (-1, 1)."""

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return 2.0 * torch.sigmoid(x) - 1.0


ACTIVATIONS: dict[str, type[nn.Module]] = {"bipolar-sigmoid": BipolarSigmoid, "tanh": nn.Tanh,
                                           "sigmoid": nn.Sigmoid, "relu": nn.ReLU}
"""The hidden-layer activations by name."""


def mlp(inputs: int, hidden: tuple[int, ...], outputs: int, activation: str) -> nn.Sequential:
    """Linear layers with ``activation`` after every hidden one and a linear output."""
    layers: list[nn.Module] = []
    width = inputs
    for units in hidden:
        layers += [nn.Linear(width, units), ACTIVATIONS[activation]()]
        width = units
    layers.append(nn.Linear(width, outputs))
    return nn.Sequential(*layers)


class QNetwork(nn.Module):
    """Q(s, .) for a batch of encoded states, whatever the head: ``forward`` gives ``(batch, n_actions)``."""

    def __init__(self, state_inputs: int, n_actions: int, settings: NetSettings) -> None:
        super().__init__()
        self.n_actions = n_actions
        self.head = settings.head
        self.one_hot = settings.action_encoding == "one-hot"
        if settings.head == "action-input":
            action_inputs = n_actions if self.one_hot else 1
            self.nets = nn.ModuleList([mlp(state_inputs + action_inputs, settings.hidden, 1,
                                           settings.activation)])
            codes = torch.eye(n_actions) if self.one_hot else torch.arange(1, n_actions + 1.0).unsqueeze(1)
            self.register_buffer("action_codes", codes)
        elif settings.head == "action-outputs":
            self.nets = nn.ModuleList([mlp(state_inputs, settings.hidden, n_actions, settings.activation)])
        else:
            self.nets = nn.ModuleList([mlp(state_inputs, settings.hidden, 1, settings.activation)
                                       for _ in range(n_actions)])

    def forward(self, states: torch.Tensor) -> torch.Tensor:
        if self.head == "action-input":
            batch = states.shape[0]
            codes = self.action_codes.repeat(batch, 1)
            inputs = torch.cat([states.repeat_interleave(self.n_actions, dim=0), codes], dim=1)
            return self.nets[0](inputs).view(batch, self.n_actions)
        if self.head == "action-outputs":
            return self.nets[0](states)
        return torch.cat([net(states) for net in self.nets], dim=1)


def init_weights(net: nn.Module, generator: torch.Generator) -> None:
    """PyTorch's default ``Linear`` initialisation, U(-1/sqrt(fan_in), 1/sqrt(fan_in)), from ``generator``."""
    for layer in net.modules():
        if isinstance(layer, nn.Linear):
            bound = 1.0 / layer.in_features ** 0.5
            nn.init.uniform_(layer.weight, -bound, bound, generator=generator)
            nn.init.uniform_(layer.bias, -bound, bound, generator=generator)


class ReplayBuffer:
    """A ring buffer of transitions (encoded states), sampled uniformly.

    :attr:`ring` (a :class:`brains.qkernel.Ring`) holds ``size`` and ``position`` and views the same arrays, so that
    :class:`KernelTwin` stores and samples transitions in compiled code (:meth:`KernelTwin.learn_transition`)."""

    def __init__(self, capacity: int, state_inputs: int) -> None:
        from brains.qkernel import Ring

        self.states = np.zeros((capacity, state_inputs), dtype=np.float32)
        self.next_states = np.zeros((capacity, state_inputs), dtype=np.float32)
        self.actions = np.zeros(capacity, dtype=np.int64)
        self.rewards = np.zeros(capacity, dtype=np.float32)
        self.dones = np.zeros(capacity, dtype=np.float32)
        self.ring = Ring(self.states, self.next_states, self.actions, self.rewards, self.dones)

    @property
    def size(self) -> int:
        """Transitions held."""
        return self.ring.size

    @size.setter
    def size(self, value: int) -> None:
        self.ring.size = value

    @property
    def position(self) -> int:
        """The slot the next transition goes to."""
        return self.ring.position

    @position.setter
    def position(self, value: int) -> None:
        self.ring.position = value

    def __getstate__(self) -> dict:
        return {"arrays": (self.states, self.next_states, self.actions, self.rewards, self.dones),
                "size": self.size, "position": self.position}

    def __setstate__(self, state: dict) -> None:
        """A pickled or copied buffer: its arrays, and a ring (compiled code's view of them) made anew."""
        from brains.qkernel import Ring

        self.states, self.next_states, self.actions, self.rewards, self.dones = state["arrays"]
        self.ring = Ring(self.states, self.next_states, self.actions, self.rewards, self.dones)
        self.size, self.position = state["size"], state["position"]

    def add(self, state: np.ndarray, action: int, reward: float, next_state: np.ndarray, done: bool) -> int:
        """Store one transition; returns its slot."""
        slot = self.position
        self.states[slot], self.actions[slot], self.rewards[slot] = state, action, reward
        self.next_states[slot], self.dones[slot] = next_state, float(done)
        self.position = (slot + 1) % len(self.actions)
        self.size = min(self.size + 1, len(self.actions))
        return slot

    def sample(self, rng: np.random.Generator, count: int, newest: int) -> np.ndarray:
        """Slots of a uniform sample of ``count - 1`` transitions plus the ``newest`` one."""
        drawn = rng.integers(self.size, size=min(count, self.size) - 1)
        slots = np.empty(len(drawn) + 1, dtype=drawn.dtype)
        slots[:-1] = drawn
        slots[-1] = newest
        return slots


def _bipolar(x: np.ndarray) -> np.ndarray:
    return np.tanh(0.5 * x)  # 2 / (1 + e^-x) - 1


_NUMPY_ACTIVATIONS = {
    # f(z) and f'(z) from f's output y (relu's from the output's sign, the same thing)
    "bipolar-sigmoid": (_bipolar, lambda y: 0.5 * (1.0 - y * y)),
    "tanh": (np.tanh, lambda y: 1.0 - y * y),
    "sigmoid": (lambda x: 1.0 / (1.0 + np.exp(-x)), lambda y: y * (1.0 - y)),
    "relu": (lambda x: np.maximum(x, 0.0), lambda y: (y > 0).astype(y.dtype)),
}


_ALIGN = 16
"""Floats per 64 bytes: where each tensor's view into :attr:`NumpyTwin.parameters` starts."""
_FLOAT64 = np.dtype(np.float64)
"""The raw states' dtype: :meth:`QNetworkBrain._encode_state` keeps the encodings of such states only."""


class NumpyTwin:
    """A numpy copy of a :class:`QNetwork` (``action-input`` or ``action-outputs`` head) that plays and learns
    as torch would: the same float32 weights, the same loss, ``torch.optim.SGD``'s momentum rule.

    :meth:`pull` copies the torch weights in (after pretraining or loading), :meth:`push` writes them back.
    """

    def __init__(self, net: QNetwork, activation: str) -> None:
        self.head = net.head
        self.n_actions = net.n_actions
        self.activate, self.slope = _NUMPY_ACTIVATIONS[activation]
        self.codes = net.action_codes.numpy().copy() if net.head == "action-input" else None
        self.weights: list[np.ndarray] = []
        self.biases: list[np.ndarray] = []
        self.target: tuple[list[np.ndarray], list[np.ndarray]] | None = None
        self.parameters = self.gradients = np.zeros(0, dtype=np.float32)
        """Every weight and bias, and their gradients, in one flat buffer each (:attr:`weights` are views)."""
        self._weight_gradients: list[np.ndarray] = []
        self._bias_gradients: list[np.ndarray] = []
        self.velocity: np.ndarray | None = None
        """SGD's momentum buffer, laid out as :attr:`parameters`."""
        self._target_actions: np.ndarray | None = None
        """The target network's first layer on every action's code, plus its bias: fixed until the next sync."""
        self.anchor: np.ndarray | None = None
        """The weights the anchor pulls towards, laid out as :attr:`parameters` (None: not set)."""
        self.pull(net)

    @staticmethod
    def supports(settings: NetSettings) -> bool:
        """Whether the twin can stand in for torch with these settings."""
        return settings.head in ("action-input", "action-outputs") and settings.optimizer == "sgd"

    def _linears(self, net: QNetwork) -> list[nn.Linear]:
        return [m for m in net.nets[0] if isinstance(m, nn.Linear)]

    def _tensors(self, net: QNetwork) -> list[np.ndarray]:
        """Every weight and bias of ``net``, layer by layer, as numpy views."""
        return [t.detach().numpy() for layer in self._linears(net) for t in (layer.weight, layer.bias)]

    def pull(self, net: QNetwork) -> None:
        """Take the torch network's weights (and forget the momentum, as a new optimizer would)."""
        tensors = self._tensors(net)
        # every weight and bias is a view into one flat buffer (each view 64-byte aligned, as numpy allocates):
        # a step updates the momentum and the parameters in three operations instead of three per tensor
        offsets = np.cumsum([0] + [-(-t.size // _ALIGN) * _ALIGN for t in tensors])
        self._offsets = [int(o) for o in offsets[:-1]]
        self.parameters = np.zeros(offsets[-1], dtype=np.float32)
        self.gradients = np.zeros_like(self.parameters)
        views = []
        for tensor, start in zip(tensors, offsets[:-1], strict=True):
            view = self.parameters[start:start + tensor.size].reshape(tensor.shape)
            view[...] = tensor
            views.append(view)
        self.weights, self.biases = views[0::2], views[1::2]
        self._weight_gradients = [self.gradients[a:a + t.size].reshape(t.shape)
                                  for t, a in zip(tensors[0::2], offsets[0:-1:2], strict=True)]
        self._bias_gradients = [self.gradients[a:a + t.size].reshape(t.shape)
                                for t, a in zip(tensors[1::2], offsets[1::2], strict=True)]
        self.velocity = None
        self.sync_target()

    def push(self, net: QNetwork, target: bool = False) -> None:
        """Write the weights (or the target network's) into a torch network."""
        weights, biases = self.target if target and self.target is not None else (self.weights, self.biases)
        with torch.no_grad():
            for layer, weight, bias in zip(self._linears(net), weights, biases, strict=True):
                layer.weight.copy_(torch.from_numpy(weight))
                layer.bias.copy_(torch.from_numpy(bias))

    def sync_target(self) -> None:
        """The target network becomes a copy of the network."""
        self.target = ([w.copy() for w in self.weights], [b.copy() for b in self.biases])
        self._target_actions = None

    def set_anchor(self, net: QNetwork | None = None) -> None:
        """Anchor to the twin's weights now, or to ``net``'s (which has the same shape)."""
        if net is None:
            self.anchor = self.parameters.copy()
            return
        self.anchor = np.zeros_like(self.parameters)
        for tensor, start in zip(self._tensors(net), self._offsets, strict=True):
            self.anchor[start:start + tensor.size] = tensor.ravel()

    def learning_state(self) -> dict:
        """What learning goes on from besides the weights (which :meth:`pull` takes from torch): the momentum,
        the target network and the anchor, as copies."""
        return {"velocity": None if self.velocity is None else self.velocity.copy(),
                "target": None if self.target is None else tuple([a.copy() for a in part] for part in self.target),
                "anchor": None if self.anchor is None else self.anchor.copy()}

    def restore_learning(self, state: dict) -> None:
        """Take back a :meth:`learning_state` (its arrays, which become this twin's) of a twin of the same network,
        pulled since from its weights."""
        self.velocity, self.target, self.anchor = state["velocity"], state["target"], state["anchor"]
        self._target_actions = None  # recomputed from the target's weights: the same values

    def _inputs(self, states: np.ndarray, actions: np.ndarray | None = None) -> np.ndarray:
        """Network inputs: the states (with every action's code, or the given actions' codes)."""
        if self.codes is None:
            return states
        if actions is None:
            n = len(states)
            return np.concatenate([np.repeat(states, self.n_actions, axis=0), np.tile(self.codes, (n, 1))], axis=1)
        return np.concatenate([states, self.codes[actions]], axis=1)

    def _forward(self, x: np.ndarray, weights: list[np.ndarray], biases: list[np.ndarray]
                 ) -> tuple[np.ndarray, list[np.ndarray]]:
        """The output and every layer's input."""
        seen = [x]
        for weight, bias in zip(weights[:-1], biases[:-1], strict=True):
            x = self.activate(x @ weight.T + bias)
            seen.append(x)
        return x @ weights[-1].T + biases[-1], seen

    def values(self, states: np.ndarray, target: bool = False) -> np.ndarray:
        """Q(s, .) of encoded states, ``(n, n_actions)``, by the network or its target."""
        use_target = target and self.target is not None
        weights, biases = self.target if use_target else (self.weights, self.biases)  # type: ignore[misc]
        if self.codes is None:
            return self._forward(states, weights, biases)[0]
        # the first layer of every (state, action) pair: the state's part once, plus each action's part (the
        # target's is the same until its next sync: computed once)
        first, columns = weights[0], states.shape[1]
        actions = self._target_actions if use_target else None
        if actions is None:
            actions = self.codes @ first[:, columns:].T + biases[0]
            if use_target:
                self._target_actions = actions
        x = self.activate((states @ first[:, :columns].T)[:, None, :] + actions)
        for weight, bias in zip(weights[1:-1], biases[1:-1], strict=True):
            x = self.activate(x @ weight.T + bias)
        return (x @ weights[-1].T + biases[-1])[..., 0]

    def step(self, states: np.ndarray, actions: np.ndarray, targets: np.ndarray, learning_rate: float,
             momentum: float, anchor: float = 0.0) -> float:
        """One SGD step on the loss 0.5 mean (target - Q(s, a))^2 (plus the anchor's pull, once set); the last
        pair's error target - Q."""
        n = len(states)
        out, seen = self._forward(self._inputs(states, actions), self.weights, self.biases)
        values = out[np.arange(n), actions] if self.codes is None else out[:, 0]
        error = targets - values
        grad_out = np.zeros_like(out)
        if self.codes is None:
            grad_out[np.arange(n), actions] = -error / n
        else:
            grad_out[:, 0] = -error / n
        delta = grad_out
        for layer in range(len(self.weights) - 1, -1, -1):
            np.matmul(delta.T, seen[layer], out=self._weight_gradients[layer])
            np.sum(delta, axis=0, out=self._bias_gradients[layer])
            if layer:
                delta = (delta @ self.weights[layer]) * self.slope(seen[layer])
        if anchor and self.anchor is not None:
            self.gradients += np.float32(anchor) * (self.parameters - self.anchor)
        # torch.optim.SGD on every tensor at once (element for element the same float32 operations)
        if self.velocity is None:  # torch's first step: the buffer is the gradient itself
            self.velocity = self.gradients.copy()
        else:
            self.velocity *= momentum
            self.velocity += self.gradients
        self.parameters -= learning_rate * self.velocity
        return float(error[-1])

    def best(self, states: np.ndarray) -> int:
        """The greedy action of one encoded state ``(1, features)``."""
        return int(self.values(states)[0].argmax())

    def learn(self, states: np.ndarray, next_states: np.ndarray, actions: np.ndarray, rewards: np.ndarray,
              dones: np.ndarray, slots: np.ndarray, target: bool, discount: float, learning_rate: float,
              momentum: float, anchor: float = 0.0) -> float:
        """A Q-learning :meth:`step` on the transitions at ``slots`` of the float32 arrays (a replay buffer's),
        bootstrapping from the target network (``target``) or the network; the last one's error."""
        states, next_states, actions = states[slots], next_states[slots], actions[slots]
        rewards, dones = rewards[slots], dones[slots]
        next_values = self.values(next_states, target=target).max(axis=1)
        targets = rewards + np.float32(discount) * (1.0 - dones) * next_values
        return self.step(states, actions, targets.astype(np.float32), learning_rate, momentum, anchor)


class KernelTwin(NumpyTwin):
    """The twin of a one-hidden-layer network that plays and learns through :mod:`brains.qkernel`'s loops
    (C in the compiled build): the same layout, loss and SGD rule as :class:`NumpyTwin`, computed in doubles
    and stored in float32, so the compiled and the pure-Python builds agree to the last bit.

    Its weights live in ``array('f')`` buffers that numpy views share (:attr:`parameters`, :attr:`weights`), so
    torch, the fingerprints and the kernel all see the same floats. A :class:`brains.qkernel.Online` holds them with
    every scratch buffer, so that a decision's update (:meth:`learn_transition`) and action (:meth:`best_state`) are
    one call each into compiled code; ``scales`` (``(low, width)`` per feature, as
    :meth:`QNetworkBrain.encode`'s) encode raw states there.
    """

    def __init__(self, net: QNetwork, activation: str, scales: tuple[tuple[float, float], ...] = ()) -> None:
        from brains import qkernel

        self._kernel = qkernel
        self._pure = not getattr(qkernel, "__file__", "").endswith((".so", ".pyd"))
        """Pure-Python build: the kernel reads Python lists (indexing numpy arrays element by element is slow)."""
        self.kind = qkernel.ACTIVATION_KINDS[activation]
        self._scales = scales
        super().__init__(net, activation)

    @staticmethod
    def supports(settings: NetSettings) -> bool:
        return NumpyTwin.supports(settings) and len(settings.hidden) == 1

    def pull(self, net: QNetwork) -> None:
        self._params = None  # NumpyTwin.pull's own sync_target must not copy the old buffer
        super().pull(net)
        self.code_width = 0 if self.codes is None else self.codes.shape[1]
        self._codes = array("d", [] if self.codes is None else self.codes.astype(np.float64).ravel().tolist())
        # the same layout in array('f') buffers, numpy views on them (pull may change the network's size)
        self._params = array("f", bytes(4 * self.parameters.size))
        flat = np.frombuffer(self._params, dtype=np.float32)
        flat[...] = self.parameters
        self.parameters = flat
        self.weights, self.biases = self._views(flat)
        self._velocity = array("f", bytes(4 * flat.size))
        self._velocity_view = np.frombuffer(self._velocity, dtype=np.float32)
        self._gradient = array("d", bytes(8 * flat.size))
        self.hidden_units = self.weights[0].shape[0]
        self.features = self.weights[0].shape[1] - (0 if self.codes is None else self.codes.shape[1])
        self._head = 0 if self.codes is not None else 1
        self._hidden = array("d", bytes(8 * (2 + self.n_actions) * self.hidden_units))
        """:meth:`values`' scratch."""
        self._one = array("d", bytes(8 * self.n_actions))
        """One state's action values: :meth:`best`'s scratch."""
        o = self._offsets
        scales = self._scales if len(self._scales) == self.features else ((0.0, 1.0),) * self.features
        self._online = self._kernel.Online(
            self._params, self._velocity, self._gradient, self._codes, o[0], o[1], o[2], o[3], self.features,
            self.hidden_units, self.n_actions, self.code_width, self._head, self.kind, [low for low, _ in scales],
            [width for _, width in scales])
        """The weights, momentum and scratch as compiled code holds them; :meth:`learn` and the rest call it."""
        self.sync_target()
        if self.anchor is not None:
            self._online.set_anchor(self._anchor)

    def sync_target(self) -> None:
        if getattr(self, "_params", None) is None:  # NumpyTwin.pull's own call, before the buffers exist
            super().sync_target()
            return
        self._take_target(array("f", self._params))

    def _take_target(self, weights: array) -> None:
        """``weights`` (laid out as :attr:`parameters`) become the target network's."""
        self._target = weights
        self.target = self._views(np.frombuffer(self._target, dtype=np.float32))
        self._online.set_target(self._target)  # which forgets its cache of the target's values

    def learning_state(self) -> dict:
        return {"velocity": self._velocity_view.copy(), "first": self._online.first,
                "target": np.frombuffer(self._target, dtype=np.float32).copy(),
                "anchor": None if self.anchor is None else self.anchor.copy()}

    def restore_learning(self, state: dict) -> None:
        self._velocity_view[...] = state["velocity"]  # the buffer compiled code holds, written in place
        self._online.first = state["first"]  # no step yet: the first makes the momentum the gradient itself
        self.velocity = None if state["first"] else self._velocity_view
        self._take_target(array("f", state["target"].tobytes()))
        if state["anchor"] is not None:
            self.anchor = state["anchor"]
            self._take_anchor()

    def _views(self, flat: np.ndarray) -> tuple[list[np.ndarray], list[np.ndarray]]:
        """Every weight and bias as a view into ``flat``, a buffer laid out as :attr:`parameters`."""
        weights = [flat[o:o + w.size].reshape(w.shape) for o, w in zip(self._offsets[0::2], self.weights, strict=True)]
        biases = [flat[o:o + b.size].reshape(b.shape) for o, b in zip(self._offsets[1::2], self.biases, strict=True)]
        return weights, biases

    def set_anchor(self, net: QNetwork | None = None) -> None:
        super().set_anchor(net)
        self._take_anchor()

    def _take_anchor(self) -> None:
        """:attr:`anchor` becomes what compiled code pulls towards."""
        self._anchor = array("f", self.anchor.tobytes())
        self._online.set_anchor(self._anchor)

    def _rows(self, states: np.ndarray) -> tuple[object, int]:
        rows = np.ascontiguousarray(states, dtype=np.float64).reshape(len(states), -1)
        return (rows.ravel().tolist() if self._pure else rows.ravel()), len(rows)

    def values(self, states: np.ndarray, target: bool = False) -> np.ndarray:
        rows, n = self._rows(states)
        params = self._target if target else self._params
        actions = self.n_actions
        out = np.empty(n * actions, dtype=np.float64)
        hidden = self._hidden
        o = self._offsets
        self._kernel.values(params, o[0], o[1], o[2], o[3], rows, n, self.features, self.hidden_units, actions,
                            self._codes, self.code_width, self._head, self.kind, hidden, out)
        return out.reshape(n, actions)

    def best(self, states: np.ndarray) -> int:
        rows, _ = self._rows(states)
        o = self._offsets
        return self._kernel.best(self._params, o[0], o[1], o[2], o[3], rows, self.features, self.hidden_units,
                                 self.n_actions, self._codes, self.code_width, self._head, self.kind, self._hidden,
                                 self._one)

    def best_state(self, state: np.ndarray) -> int:
        """:meth:`best` of one raw state (float64, one value per feature), encoded with ``scales``."""
        return self._online.best_state(state)

    def learn(self, states: np.ndarray, next_states: np.ndarray, actions: np.ndarray, rewards: np.ndarray,
              dones: np.ndarray, slots: np.ndarray, target: bool, discount: float, learning_rate: float,
              momentum: float, anchor: float = 0.0) -> float:
        # one kernel call reads the batch from the buffers, bootstraps the targets and steps (memoryviews: Python
        # floats in the pure-Python build, C buffers in the compiled one)
        error = self._online.learn_slots(
            memoryview(states.reshape(-1)), memoryview(next_states.reshape(-1)), memoryview(actions),
            memoryview(rewards), memoryview(dones), memoryview(slots), len(slots), len(actions), target,
            float(discount), float(learning_rate), float(momentum), self._strength(anchor))
        self.velocity = self._velocity_view
        return error

    def learn_transition(self, ring: object, transition: Transition, rng: np.random.Generator | None, count: int,
                         target: bool, discount: float, learning_rate: float, momentum: float,
                         anchor: float = 0.0) -> float:
        """:meth:`learn` of one transition of raw states (float64, one value per feature, encoded with
        ``scales``): stored in ``ring`` (a :class:`brains.qkernel.Ring`, a :class:`ReplayBuffer`'s), then a step on
        it and ``count - 1`` slots drawn by ``rng`` as :meth:`ReplayBuffer.sample` draws them (no ``rng``: on it
        alone). The same numbers as :meth:`ReplayBuffer.add`, :meth:`ReplayBuffer.sample` and :meth:`learn`."""
        error = self._online.learn_ring(ring, transition.state, transition.action, transition.reward,
                                        transition.next_state, transition.done, rng, count, target, discount,
                                        learning_rate, momentum, self._strength(anchor))
        self.velocity = self._velocity_view
        return error

    def _strength(self, anchor: float) -> float:
        """The anchor's pull for this step: 0 until an anchor is set."""
        return float(anchor) if anchor and self.anchor is not None else 0.0


class QNetworkBrain:
    """Q-learning with an MLP over the scaled state (the study's non-quantised inputs)."""

    kind = "nn"

    def __init__(self, layout: StateLayout, n_actions: int, settings: NetSettings | None = None,
                 seed: int = 0, rng: np.random.Generator | None = None) -> None:
        self.layout = layout
        self.n_actions = n_actions
        self.settings = settings or NetSettings()
        self.rng = rng if rng is not None else np.random.default_rng(seed)
        self.net = QNetwork(len(layout.features), n_actions, self.settings)
        init_weights(self.net, torch.Generator().manual_seed(seed))
        self.target = copy.deepcopy(self.net) if self.settings.target_sync else None
        self.optimizer = self._make_optimizer()
        self.replay = (ReplayBuffer(self.settings.replay_size, len(layout.features))
                       if self.settings.replay_size else None)
        self.epsilon = 0.0
        self.rounds_trained = 0
        """Rounds of online training behind this model."""
        self.training: dict = {}
        """How it was trained (opponent, seed, the pilot's settings), kept in the file."""
        self.updates = 0
        """Gradient steps taken online."""
        self.pretraining: dict = {}
        """What pretraining reported (cross-validation table, chosen setting), kept in the file."""
        self._centres = layout.centres()
        self._low = np.array([f.low for f in layout.features])
        self._width = np.array([f.width for f in layout.features])
        """:meth:`StateLayout.scaled`'s offsets and bin widths, kept: the network encodes states every decision."""
        self._scales = tuple((f.low, f.width) for f in layout.features)
        """The same as Python floats, for :meth:`encode` of one state (the same float64 arithmetic)."""
        self._encoded = LastTwo()
        """The encodings of the last two states :meth:`_encode_state` encoded, by their bytes."""
        self._state_shape = (len(layout.features),)
        """The shape of one raw state, as :class:`KernelTwin` encodes it itself (:meth:`_raw`)."""
        self._ring = ReplayBuffer(1, len(layout.features)).ring
        """Without replay, where :meth:`learn` stores the one transition it learns from (:class:`KernelTwin`)."""
        self.twin = self._make_twin()
        """The twin that plays and learns online: :class:`KernelTwin` for one hidden layer, :class:`NumpyTwin` for
        more (None: torch does, for Adam and ``net-per-action``)."""
        self.anchor_weights: list[torch.Tensor] | None = None
        """What ``settings.anchor`` pulls towards (:meth:`set_anchor`); None: nothing yet, no pull."""

    def __getstate__(self) -> dict:
        """What a pickle or a deep copy holds: the torch networks and optimizer, the replay buffer, the generator,
        the counters, and the twin's momentum, target and anchor. The twin itself is made anew from the weights, so
        that a copy plays and learns on exactly as the original would (:meth:`save` keeps the weights only)."""
        self.sync_torch()
        state = {k: v for k, v in self.__dict__.items() if k not in ("twin", "_ring", "_encoded")}
        state["twin"] = None if self.twin is None else self.twin.learning_state()
        return state

    def __setstate__(self, state: dict) -> None:
        twin = state.pop("twin")
        self.__dict__.update(state)
        self._encoded = LastTwo()
        self._ring = ReplayBuffer(1, len(self.layout.features)).ring
        self.twin = self._make_twin()
        if self.twin is not None and twin is not None:
            self.twin.restore_learning(twin)

    def _make_twin(self) -> NumpyTwin | None:
        if KernelTwin.supports(self.settings):
            return KernelTwin(self.net, self.settings.activation, self._scales)
        return NumpyTwin(self.net, self.settings.activation) if NumpyTwin.supports(self.settings) else None

    def _make_optimizer(self) -> torch.optim.Optimizer:
        s = self.settings
        if s.optimizer == "adam":
            return torch.optim.Adam(self.net.parameters(), lr=s.learning_rate)
        return torch.optim.SGD(self.net.parameters(), lr=s.learning_rate, momentum=s.momentum)

    # --- inputs --------------------------------------------------------------------------------------------
    def encode(self, states: np.ndarray) -> np.ndarray:
        """Raw states (``(n, features)`` or one state) to the network's inputs, float32 ``(n, features)``."""
        if (type(states) is np.ndarray and states.ndim == 1 and states.dtype == np.float64
                and len(states) == len(self._scales) and not self.settings.quantised_inputs):
            # one state, every decision: Python float64 arithmetic is numpy's, element for element, at a third
            # of the cost of numpy's per-call overhead on four numbers
            row = [(value - low) / width for value, (low, width) in zip(states.tolist(), self._scales, strict=True)]
            return np.array([row], dtype=np.float32)
        states = np.atleast_2d(np.asarray(states, dtype=np.float64))
        if self.settings.quantised_inputs:
            states = self._centres[[self.layout.index(s) for s in states]]
        return ((states - self._low) / self._width).astype(np.float32)  # StateLayout.scaled, its arrays kept

    def _encode_state(self, state: np.ndarray) -> np.ndarray:
        """:meth:`encode` of one raw state, for callers that only read the result: a decision encodes its new
        state in :meth:`act` and again in :meth:`learn` with the one before, so the last two are kept, keyed by
        their bytes (never by identity: a caller may change an array in place)."""
        if type(state) is not np.ndarray or state.ndim != 1 or state.dtype is not _FLOAT64:
            return self.encode(state)
        key = state.tobytes()
        encoded = self._encoded.get(key)
        if encoded is None:
            encoded = self.encode(state)
            self._encoded.keep(key, encoded)
        return encoded

    # --- playing and learning ------------------------------------------------------------------------------
    def q_values(self, state: np.ndarray) -> np.ndarray:
        """The network's action values for one raw state."""
        if self.twin is not None:
            return self.twin.values(self.encode(state))[0].astype(np.float64)
        with torch.no_grad():
            return self.net(torch.from_numpy(self.encode(state)))[0].numpy().astype(np.float64)

    def act(self, state: np.ndarray, explore: bool = False) -> int:
        """Greedy action, or epsilon-greedy when ``explore``."""
        if explore and self.rng.random() < self.epsilon:
            return int(self.rng.integers(self.n_actions))
        twin = self.twin
        if type(twin) is KernelTwin and self._raw(state):  # encoded and played in one compiled call
            return twin.best_state(state)
        if twin is not None:  # q_values without its float64 copy: the same argmax
            return twin.best(self._encode_state(state))
        return int(np.argmax(self.q_values(state)))

    def _raw(self, state: object) -> bool:
        """Whether :class:`KernelTwin` can encode ``state`` itself: one float64 value per feature, the inputs not
        quantised (the states :meth:`encode` encodes with Python floats, to the same float32 values)."""
        return (type(state) is np.ndarray and state.dtype is _FLOAT64 and state.shape == self._state_shape
                and not self.settings.quantised_inputs)

    def learn(self, transition: Transition) -> float:
        """One Q-learning gradient step (on a replay batch if enabled); the TD error of ``transition``."""
        s = self.settings
        twin = self.twin
        if type(twin) is KernelTwin and self._raw(transition.state) and self._raw(transition.next_state):
            # stored, sampled (the same draw from the same generator) and learnt in one compiled call
            replay = self.replay
            error = twin.learn_transition(replay.ring if replay is not None else self._ring, transition,
                                          self.rng if replay is not None else None, s.batch_size,
                                          self.target is not None, s.discount, s.learning_rate, s.momentum, s.anchor)
            self.updates += 1
            if self.target is not None and self.updates % s.target_sync == 0:
                twin.sync_target()
            return error
        state, next_state = self._encode_state(transition.state)[0], self._encode_state(transition.next_state)[0]
        if self.replay is not None:
            replay = self.replay
            newest = replay.add(state, transition.action, transition.reward, next_state, transition.done)
            slots = replay.sample(self.rng, s.batch_size, newest)
            buffers = replay.states, replay.next_states, replay.actions, replay.rewards, replay.dones
        else:
            slots = np.zeros(1, dtype=np.int64)
            buffers = (state[None], next_state[None], np.array([transition.action], dtype=np.int64),
                       np.array([transition.reward], dtype=np.float32),
                       np.array([float(transition.done)], dtype=np.float32))
        if twin is not None:
            error = twin.learn(*buffers, slots, self.target is not None, s.discount, s.learning_rate, s.momentum,
                               s.anchor)
            self.updates += 1
            if self.target is not None and self.updates % s.target_sync == 0:
                twin.sync_target()
            return error
        states, next_states, actions, rewards, dones = (b[slots] for b in buffers)
        bootstrap = self.target if self.target is not None else self.net
        with torch.no_grad():
            next_values = bootstrap(torch.from_numpy(next_states)).max(dim=1).values
            targets = torch.from_numpy(rewards) + s.discount * (1.0 - torch.from_numpy(dones)) * next_values
        chosen = torch.from_numpy(actions).unsqueeze(1)
        values = self.net(torch.from_numpy(states)).gather(1, chosen).squeeze(1)
        error = float(targets[-1] - values[-1].detach())
        loss = 0.5 * ((targets - values) ** 2).mean()
        if s.anchor and self.anchor_weights is not None:
            loss = loss + 0.5 * s.anchor * sum(((p - a) ** 2).sum()
                                               for p, a in zip(self.net.parameters(), self.anchor_weights, strict=True))
        self.optimizer.zero_grad()
        loss.backward()
        self.optimizer.step()
        self.updates += 1
        if self.target is not None and self.updates % s.target_sync == 0:
            self.target.load_state_dict(self.net.state_dict())
        return error

    def fit_batch(self, states: np.ndarray, targets: np.ndarray, mask: np.ndarray) -> float:
        """One regression step towards ``targets`` ``(n, n_actions)`` where ``mask`` is set; the loss."""
        values = self.net(torch.from_numpy(self.encode(states)))
        weights = torch.from_numpy(mask.astype(np.float32))
        errors = values - torch.from_numpy(targets.astype(np.float32))
        loss = 0.5 * (weights * errors**2).sum() / weights.sum()
        self.optimizer.zero_grad()
        loss.backward()
        self.optimizer.step()
        if self.twin is not None:
            self.twin.pull(self.net)
        return float(loss)

    def sync_target(self) -> None:
        """Make the target network (if any) equal to the network, e.g. after pretraining; the numpy twin takes
        the torch weights."""
        if self.twin is not None:
            self.twin.pull(self.net)
        if self.target is not None:
            self.target.load_state_dict(self.net.state_dict())

    def set_anchor(self, start: QNetworkBrain | None = None) -> None:
        """Make the weights now (or ``start``'s, a network of the same shape) what ``settings.anchor`` pulls
        towards: refinement calls it on the pretrained network."""
        source = self if start is None else start
        source.sync_torch()
        self.anchor_weights = [p.detach().clone() for p in source.net.parameters()]
        if self.twin is not None:
            self.twin.set_anchor(source.net)

    def sync_torch(self) -> None:
        """Write the numpy twin's weights into the torch network (and its target), as before a save."""
        if self.twin is not None:
            self.twin.push(self.net)
            if self.target is not None:
                self.twin.push(self.target, target=True)

    # --- files ---------------------------------------------------------------------------------------------
    def save(self, path: Path) -> None:
        """Write the model with ``torch.save`` (tensors and plain values only; atomically)."""
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        meta = {"format": FORMAT, "kind": self.kind, "layout": self.layout.to_dict(),
                "settings": _settings_to_dict(self.settings), "n_actions": self.n_actions,
                "rounds_trained": self.rounds_trained, "training": self.training, "updates": self.updates,
                "epsilon": self.epsilon, "pretraining": self.pretraining}
        tmp = path.with_name(path.name + ".tmp")
        self.sync_torch()
        torch.save({"meta": json.dumps(meta), "state_dict": self.net.state_dict()}, tmp)
        tmp.replace(path)

    @classmethod
    def load(cls, path: Path, layout: StateLayout | None = None, rng: np.random.Generator | None = None
             ) -> QNetworkBrain:
        """Read a model saved by :meth:`save` (``weights_only=True``); refuse one made for another layout."""
        path = Path(path)
        if not path.is_file():
            raise BrainFileError(f"no model file at {path}")
        wrong = wrong_kind(path, "nn")
        if wrong is not None:
            raise wrong
        if not zipfile.is_zipfile(path):  # every torch.save since torch 1.6 writes a zip archive
            raise BrainFileError(f"{path} is not a tankarena model (.pt): it is not a torch file")
        try:
            data = torch.load(path, map_location="cpu", weights_only=True)
        except Exception as exc:  # noqa: BLE001 - torch raises many kinds for a file that is not a model
            first = str(exc).strip().splitlines()[0] if str(exc).strip() else type(exc).__name__
            raise BrainFileError(f"{path} is not a tankarena model (.pt) that loads safely: {first}"
                                 ) from None
        if not isinstance(data, dict) or "meta" not in data or "state_dict" not in data:
            raise BrainFileError(f"{path} is a torch file but not a tankarena model (no meta and state_dict)")
        try:
            meta = json.loads(data["meta"])
            found = StateLayout.from_dict(meta["layout"])
            settings = _settings_from_dict(meta["settings"])
            n_actions = int(meta["n_actions"])
        except (ValueError, KeyError, TypeError) as exc:
            raise BrainFileError(f"{path} has an unreadable model description: {exc}") from None
        if meta.get("format") != FORMAT:
            raise BrainFileError(f"{path} has model format {meta.get('format')!r}; this version reads "
                                 f"{FORMAT!r}")
        if layout is not None:
            check_layout(layout, found, path)
        brain = cls(found, n_actions, settings, rng=rng)
        try:
            brain.net.load_state_dict(data["state_dict"])
        except RuntimeError as exc:
            raise BrainFileError(f"{path}: the weights do not fit the network its settings describe: "
                                 f"{str(exc).splitlines()[0]}") from None
        brain.sync_target()
        brain.rounds_trained = int(meta.get("rounds_trained", 0))
        brain.training = dict(meta.get("training", {}))
        brain.updates = int(meta.get("updates", 0))
        brain.epsilon = float(meta.get("epsilon", 0.0))
        brain.pretraining = dict(meta.get("pretraining", {}))
        return brain


def _settings_to_dict(settings: NetSettings) -> dict:
    data = asdict(settings)
    data["hidden"] = list(settings.hidden)
    return data


def _settings_from_dict(data: dict) -> NetSettings:
    return NetSettings(**{**data, "hidden": tuple(int(h) for h in data["hidden"])})
