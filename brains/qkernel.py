"""The Q-network's online arithmetic, one hidden layer: Q-values, the greedy action and a replay update (targets
and one SGD step), in plain loops.

Online refinement asks a 19-unit network for a few dozen tiny batches a round; numpy's fixed cost per call was
about half of a training turn. These loops do the same work element by element: compiled (``setup.py``, with
``qkernel.pxd``) they are C loops over the float32 weights; as pure Python they are the same operations on Python
floats, so both builds give the same numbers to the last bit:

- every weight, momentum and gradient sum is read into a double and all arithmetic is in double;
- each result is rounded to float32 once, where it is stored (weights and the momentum buffer live in
  ``array('f')`` buffers);
- ``math.exp`` is C's libm function in both builds.

Layout of ``params`` (see ``brains.nn.KernelTwin``): the first layer's weights ``W1`` (``H x I``, row-major, at
``o_w1``), its biases ``b1`` (``o_b1``), the output weights ``W2`` (``O x H``, ``o_w2``) and biases ``b2``
(``o_b2``). With the ``action-input`` head (``head`` 0) the input is the state's ``F`` features followed by the
action's ``K`` code values and there is one output; with ``action-outputs`` (``head`` 1) the input is the state and
there are ``A`` outputs. Activations (``kind``): 0 the bipolar sigmoid ``tanh(x / 2)``, 1 tanh, 2 the sigmoid, 3
relu.
"""

from __future__ import annotations

import math
from array import array

_COMPILED = not __file__.endswith(".py")
"""The compiled build: :class:`Online` draws replay batches from the generator's bit generator in C."""

ACTIVATION_KINDS = {"bipolar-sigmoid": 0, "tanh": 1, "sigmoid": 2, "relu": 3}
"""The ``kind`` number of each activation."""


def activate(kind, x):  # noqa: ANN001, ANN201 - C doubles in the compiled build
    """The activation of ``x``: the bipolar sigmoid and tanh by their definitions through ``exp`` (libm's
    ``tanh`` costs three times as much, and this is most of a decision's arithmetic)."""
    if kind == 0:
        if x < -700.0:  # exp(-x) would overflow; the value is -1 to the last bit
            return -1.0
        return 2.0 / (1.0 + math.exp(-x)) - 1.0
    if kind == 1:
        if x < -350.0:
            return -1.0
        return 2.0 / (1.0 + math.exp(-2.0 * x)) - 1.0
    if kind == 2:
        if x < -700.0:
            return 0.0
        return 1.0 / (1.0 + math.exp(-x))
    return x if x > 0.0 else 0.0


def slope(kind, y):  # noqa: ANN001, ANN201
    """The activation's derivative, from its output ``y``."""
    if kind == 0:
        return 0.5 * (1.0 - y * y)
    if kind == 1:
        return 1.0 - y * y
    if kind == 2:
        return y * (1.0 - y)
    return 1.0 if y > 0.0 else 0.0


def _state_part(params, o_w1, o_b1, states, row, inputs, features, hidden_units, part, at
                ):  # noqa: ANN001, ANN202
    """Each hidden unit's input from state ``row``: (sum of weight x feature) + bias, into ``part[at:]``."""
    for h in range(hidden_units):
        acc = 0.0
        base = o_w1 + h * inputs
        for f in range(features):
            w = params[base + f]
            acc += w * states[row * features + f]
        b = params[o_b1 + h]
        part[at + h] = acc + b


def _code_parts(params, o_w1, inputs, features, hidden_units, codes, actions, code_width, parts, at
                ):  # noqa: ANN001, ANN202
    """Each hidden unit's input from each action's code (sum of weight x code value), into
    ``parts[at + action * hidden_units + unit]``."""
    for a in range(actions):
        for h in range(hidden_units):
            acc = 0.0
            base = o_w1 + h * inputs + features
            for k in range(code_width):
                w = params[base + k]
                acc += w * codes[a * code_width + k]
            parts[at + a * hidden_units + h] = acc


def _activations(kind, hidden, state_at, code_at, out_at, hidden_units):  # noqa: ANN001, ANN202
    """The hidden layer: each unit's state part at ``hidden[state_at:]`` plus (``code_at`` >= 0) its action's code
    part at ``hidden[code_at:]``, through the activation, into ``hidden[out_at:]``."""
    for h in range(hidden_units):
        z = hidden[state_at + h]
        if code_at >= 0:
            z = z + hidden[code_at + h]
        hidden[out_at + h] = activate(kind, z)


def _output(params, o_w2, o_b2, hidden, at, hidden_units, unit):  # noqa: ANN001, ANN202
    """Output ``unit`` from the hidden values at ``hidden[at:]``."""
    acc = 0.0
    base = o_w2 + unit * hidden_units
    for h in range(hidden_units):
        w = params[base + h]
        acc += w * hidden[at + h]
    b = params[o_b2 + unit]
    return acc + b


def values(params, o_w1, o_b1, o_w2, o_b2, states, n, features, hidden_units, actions, codes, code_width, head,
           kind, hidden, out):  # noqa: ANN001, ANN201
    """Q(s, a) of ``n`` states (``states``: ``n x features`` doubles) for every action, into ``out``
    (``n x actions``); ``hidden`` is scratch of at least ``(2 + actions) x hidden_units`` doubles.

    A hidden unit's input is the state's part plus, with the ``action-input`` head, the action's code part:
    the same sum :func:`step` makes."""
    inputs = features + code_width if head == 0 else features
    at = 2 * hidden_units  # hidden[0:H] the state's part, [H:2H] the activations, then the codes' parts
    if head == 0:
        _code_parts(params, o_w1, inputs, features, hidden_units, codes, actions, code_width, hidden, at)
    for r in range(n):
        _state_part(params, o_w1, o_b1, states, r, inputs, features, hidden_units, hidden, 0)
        if head == 0:
            for a in range(actions):
                _activations(kind, hidden, 0, at + a * hidden_units, hidden_units, hidden_units)
                out[r * actions + a] = _output(params, o_w2, o_b2, hidden, hidden_units, hidden_units, 0)
        else:
            _activations(kind, hidden, 0, -1, hidden_units, hidden_units)
            for a in range(actions):
                out[r * actions + a] = _output(params, o_w2, o_b2, hidden, hidden_units, hidden_units, a)


def step(params, velocity, gradient, anchor, strength, o_w1, o_b1, o_w2, o_b2, size, states, chosen, targets, n,
         features, hidden_units, actions, codes, code_width, head, kind, learning_rate, momentum, first, hidden
         ):  # noqa: ANN001, ANN201
    """One step of ``torch.optim.SGD`` (momentum, no dampening) on the loss 0.5 mean (target - Q(s, a))^2 over
    ``n`` transitions (``chosen`` their actions), plus ``0.5 strength sum((w - anchor)^2)`` when ``strength`` > 0;
    ``first``: the momentum buffer is the gradient itself, as in torch's first step. ``gradient`` (``size``
    doubles, the length of ``params``) and ``hidden`` (``(n + actions + 1) x hidden_units`` doubles) are scratch.
    Returns the last transition's error target - Q."""
    inputs = features + code_width if head == 0 else features
    for p in range(size):
        gradient[p] = 0.0
    error = 0.0
    parts = n * hidden_units  # hidden[0:nH]: each row's activations; then the codes' parts; then a state's part
    own = parts + actions * hidden_units
    if head == 0:
        _code_parts(params, o_w1, inputs, features, hidden_units, codes, actions, code_width, hidden, parts)
    for r in range(n):
        action = chosen[r]
        at = r * hidden_units
        _state_part(params, o_w1, o_b1, states, r, inputs, features, hidden_units, hidden, own)
        _activations(kind, hidden, own, parts + action * hidden_units if head == 0 else -1, at, hidden_units)
        unit = 0 if head == 0 else action
        error = targets[r] - _output(params, o_w2, o_b2, hidden, at, hidden_units, unit)
        delta = -error / n
        gradient[o_b2 + unit] += delta
        base = o_w2 + unit * hidden_units
        for h in range(hidden_units):
            y = hidden[at + h]
            gradient[base + h] += delta * y
            w = params[base + h]
            back = delta * w * slope(kind, y)
            gradient[o_b1 + h] += back
            row = o_w1 + h * inputs
            for f in range(features):
                gradient[row + f] += back * states[r * features + f]
            if head == 0:
                for k in range(code_width):
                    gradient[row + features + k] += back * codes[action * code_width + k]
    for p in range(size):
        g = gradient[p]
        if strength > 0.0:
            w = params[p]
            a = anchor[p]
            g += strength * (w - a)
        if first:
            velocity[p] = g
        else:
            v = velocity[p]
            velocity[p] = momentum * v + g
        w = params[p]
        v = velocity[p]
        params[p] = w - learning_rate * v
    return error


def best(params, o_w1, o_b1, o_w2, o_b2, states, features, hidden_units, actions, codes, code_width, head, kind,
         hidden, out):  # noqa: ANN001, ANN201
    """The greedy action of one state: :func:`values` into ``out`` (``actions`` doubles), then numpy's argmax (the
    first maximum, or the first NaN)."""
    values(params, o_w1, o_b1, o_w2, o_b2, states, 1, features, hidden_units, actions, codes, code_width, head, kind,
           hidden, out)
    chosen = 0
    for a in range(1, actions):
        top = out[chosen]
        if top != top:
            break
        v = out[a]
        if v > top or v != v:
            chosen = a
    return chosen


def learn(params, bootstrap, velocity, gradient, anchor, strength, o_w1, o_b1, o_w2, o_b2, size, states,
          next_states, actions, rewards, dones, slots, n, features, hidden_units, n_actions, codes, code_width, head,
          kind, discount, learning_rate, momentum, first, rows, next_rows, chosen, goals, rounded, out, hidden, tops,
          misses, cached, cache_rows, cache_tops):  # noqa: ANN001, ANN201
    """A Q-learning :func:`step` on the transitions at ``slots`` of float32 buffers (``states`` and ``next_states``
    ``features`` wide, ``actions``, ``rewards``, ``dones``): each target is reward + discount (1 - done) max Q of the
    next state by ``bootstrap`` (the target network's or the network's weights), in numpy's precisions (float32,
    except the double sum, rounded to float32 through ``rounded``); ``discount`` is already float32.

    With ``cached`` (a flag per slot, its length the buffers'; None: no cache) the max Q of a slot's next state is
    kept in ``cache_tops`` with that state in ``cache_rows``, and reused while the slot holds the same state: the
    caller clears the flags whenever ``bootstrap`` changes (the target network's weights at a sync). ``rows`` and
    ``next_rows`` (``n x features``), ``chosen``, ``goals``, ``tops`` and ``misses`` (``n``), ``out``
    (``n x n_actions``) and ``hidden`` (``(n + n_actions + 2) x hidden_units``) are scratch. Returns the last
    transition's error."""
    m = 0
    for i in range(n):
        s = slots[i]
        for f in range(features):
            x = states[s * features + f]
            rows[i * features + f] = x
        chosen[i] = actions[s]
        hit = cached is not None and cached[s] != 0
        if hit:
            for f in range(features):  # float equality: -0.0 and 0.0 give the same sums, NaN never hits
                if cache_rows[s * features + f] != next_states[s * features + f]:
                    hit = False
                    break
        if hit:
            tops[i] = cache_tops[s]
        else:
            for f in range(features):
                x = next_states[s * features + f]
                next_rows[m * features + f] = x
            misses[m] = i
            m += 1
    values(bootstrap, o_w1, o_b1, o_w2, o_b2, next_rows, m, features, hidden_units, n_actions, codes, code_width,
           head, kind, hidden, out)
    for j in range(m):
        top = out[j * n_actions]
        for a in range(1, n_actions):
            v = out[j * n_actions + a]
            if v > top or v != v:  # numpy's max: a NaN wins
                top = v
        i = misses[j]
        tops[i] = top
        if cached is not None:
            s = slots[i]
            cache_tops[s] = top
            for f in range(features):
                cache_rows[s * features + f] = next_states[s * features + f]
            cached[s] = 1
    for i in range(n):
        s = slots[i]
        d = dones[s]
        rounded[0] = 1.0 - d
        live = rounded[0]
        rounded[0] = discount * live
        gamma = rounded[0]
        r = rewards[s]
        top = tops[i]
        rounded[0] = r + gamma * top
        goals[i] = rounded[0]
    return step(params, velocity, gradient, anchor, strength, o_w1, o_b1, o_w2, o_b2, size, rows, chosen, goals, n,
                features, hidden_units, n_actions, codes, code_width, head, kind, learning_rate, momentum, first,
                hidden)


class Ring:
    """A replay buffer's storage as :class:`Online` reads and writes it: flat views of the arrays of
    ``brains.nn.ReplayBuffer`` (the same memory: ``states`` and ``next_states`` ``capacity x features`` float32,
    ``actions`` int64, ``rewards`` and ``dones`` float32), and the ring's ``size`` and next ``position``."""

    def __init__(self, states, next_states, actions, rewards, dones):  # noqa: ANN001, ANN204 - numpy arrays
        self.capacity = len(actions)
        self.features = states.shape[1]
        self.states = memoryview(states.reshape(-1))
        self.next_states = memoryview(next_states.reshape(-1))
        self.actions = memoryview(actions)
        self.rewards = memoryview(rewards)
        self.dones = memoryview(dones)
        self.size = 0
        self.position = 0


class Online:
    """A :func:`learn` and :func:`best` that hold their buffers: the network's weights (``params``, laid out as the
    module's docstring says), its momentum (``velocity``), the gradient's scratch, the bootstrap and anchor weights
    (:meth:`set_target`, :meth:`set_anchor`), every scratch buffer and the target cache, so that one decision's
    update is one call: :meth:`learn_ring` stores the transition in a :class:`Ring`, draws the batch and steps.

    ``lows`` and ``widths`` encode raw states as the network's inputs: ``(x - low) / width`` per feature, rounded to
    float32 (``brains.nn.QNetworkBrain.encode``)."""

    def __init__(self, params, velocity, gradient, codes, o_w1, o_b1, o_w2, o_b2, features, hidden_units, n_actions,
                 code_width, head, kind, lows, widths):  # noqa: ANN001, ANN204
        self.params = params
        self.target = params
        self.anchor = params
        self.velocity = velocity
        self.gradient = gradient
        self.codes = codes
        self.o_w1, self.o_b1, self.o_w2, self.o_b2 = o_w1, o_b1, o_w2, o_b2
        self.size = len(params)
        self.features, self.hidden_units, self.n_actions = features, hidden_units, n_actions
        self.code_width, self.head, self.kind = code_width, head, kind
        self.lows = array("d", lows)
        self.widths = array("d", widths)
        self.first = True
        self.rounded = array("f", bytes(4))
        self.row = array("d", bytes(8 * features))
        self.one = array("d", bytes(8 * n_actions))
        self.hidden = array("d", bytes(8 * (2 + n_actions) * hidden_units))
        self.batch = 0
        self._grow(1)
        self.set_target(params)
        self.rng = None
        """The generator :meth:`learn_ring` last drew from."""
        self.c_draws = False
        """Whether it draws from that generator's bit generator in C (:func:`c_draws_match`)."""
        self.lock = None
        self.capsule = None

    def _use(self, rng):  # noqa: ANN001, ANN202
        """Draw from ``rng`` from now on: in C if it is a numpy Generator whose bit generator's draws were checked."""
        self.rng = rng
        self.c_draws = False
        if _COMPILED:
            import numpy as np

            if type(rng) is np.random.Generator and c_draws_match(type(rng.bit_generator)):
                self.lock = rng.bit_generator.lock
                self.capsule = rng.bit_generator.capsule
                self.c_draws = True

    def _grow(self, n):  # noqa: ANN001, ANN202
        """Scratch for batches of up to ``n`` (scratch only: every value is written before it is read)."""
        if n <= self.batch:
            return
        self.batch = n
        f, h = self.features, self.hidden_units
        self.rows, self.next_rows = array("d", bytes(8 * n * f)), array("d", bytes(8 * n * f))
        self.chosen, self.goals = array("l", bytes(8 * n)), array("d", bytes(8 * n))
        self.out = array("d", bytes(8 * n * self.n_actions))
        self.batch_hidden = array("d", bytes(8 * (n + self.n_actions + 2) * h))
        self.tops, self.misses = array("d", bytes(8 * n)), array("l", bytes(8 * n))
        self.slots = array("l", bytes(8 * n))

    def set_target(self, target):  # noqa: ANN001, ANN201
        """Bootstrap from ``target`` (weights laid out as ``params``) from now on; forgets the target cache."""
        self.target = target
        self.cached = array("B")
        self.cache_rows = array("f")
        self.cache_tops = array("d")

    def set_anchor(self, anchor):  # noqa: ANN001, ANN201
        """The weights the anchor pulls towards (a ``strength`` > 0 in :meth:`learn_slots`)."""
        self.anchor = anchor

    def best_state(self, state):  # noqa: ANN001, ANN201
        """The greedy action of one raw state (``features`` doubles), encoded here."""
        for f in range(self.features):
            self.rounded[0] = (state[f] - self.lows[f]) / self.widths[f]
            self.row[f] = self.rounded[0]
        return best(self.params, self.o_w1, self.o_b1, self.o_w2, self.o_b2, self.row, self.features,
                    self.hidden_units, self.n_actions, self.codes, self.code_width, self.head, self.kind, self.hidden,
                    self.one)

    def learn_slots(self, states, next_states, actions, rewards, dones, slots, n, length, target, discount,
                    learning_rate, momentum, strength):  # noqa: ANN001, ANN201
        """:func:`learn` on the ``n`` transitions at ``slots`` of the buffers (``length`` transitions long),
        bootstrapping from the target weights (``target``) or the network's; ``discount`` is rounded to float32
        here. The anchor pulls with ``strength`` (0: not at all). Returns the last transition's error."""
        self._grow(n)
        if target and len(self.cached) != length:
            self.cached = array("B", bytes(length))
            self.cache_rows = array("f", bytes(4 * length * self.features))
            self.cache_tops = array("d", bytes(8 * length))
        self.rounded[0] = discount
        discount = self.rounded[0]
        error = learn(self.params, self.target if target else self.params, self.velocity, self.gradient,
                      self.anchor if strength else self.params, strength, self.o_w1, self.o_b1, self.o_w2, self.o_b2,
                      self.size, states, next_states, actions, rewards, dones, slots, n, self.features,
                      self.hidden_units, self.n_actions, self.codes, self.code_width, self.head, self.kind, discount,
                      learning_rate, momentum, self.first, self.rows, self.next_rows, self.chosen, self.goals,
                      self.rounded, self.out, self.batch_hidden, self.tops, self.misses,
                      self.cached if target else None, self.cache_rows, self.cache_tops)
        self.first = False
        return error

    def learn_ring(self, ring, state, action, reward, next_state, done, rng, count, target, discount, learning_rate,
                   momentum, strength):  # noqa: ANN001, ANN201
        """Store one transition (raw ``state`` and ``next_state``, encoded here) at the ring's position, then
        :meth:`learn_slots` on ``count - 1`` slots drawn uniformly by ``rng.integers(size, size=count - 1)`` (fewer
        while the ring holds fewer) and the new one; without ``rng``, on the new one alone."""
        features = self.features
        slot = ring.position
        at = slot * features
        for f in range(features):
            ring.states[at + f] = (state[f] - self.lows[f]) / self.widths[f]
        ring.actions[slot] = action
        ring.rewards[slot] = reward
        for f in range(features):
            ring.next_states[at + f] = (next_state[f] - self.lows[f]) / self.widths[f]
        ring.dones[slot] = done
        ring.position = (slot + 1) % ring.capacity
        ring.size = min(ring.size + 1, ring.capacity)
        k = 0
        if rng is not None:
            k = min(count, ring.size) - 1
            self._grow(k + 1)
            if rng is not self.rng:
                self._use(rng)
            if self.c_draws:  # numpy's own algorithm on the generator's own bit generator: the same numbers
                with self.lock:  # _bounded_fill, _bitgen_of: C functions of qkernel.pxd, the compiled build's only
                    _bounded_fill(_bitgen_of(self.capsule), ring.size - 1, k, self.slots)  # noqa: F821
            else:
                drawn = rng.integers(ring.size, size=k)
                for i in range(k):
                    self.slots[i] = drawn[i]
        self.slots[k] = slot
        return self.learn_slots(ring.states, ring.next_states, ring.actions, ring.rewards, ring.dones, self.slots,
                                k + 1, ring.capacity, target, discount, learning_rate, momentum, strength)


_MATCHES: dict = {}
"""Per bit generator type, whether :func:`c_integers` draws what ``Generator.integers`` draws."""


def c_draws_match(kind):  # noqa: ANN001, ANN201
    """Whether, for generators on bit generators of type ``kind``, the compiled build's draw of ``k`` integers in
    ``[0, high)`` (numpy's ``random_bounded_uint64_fill``: Lemire's method on 32-bit draws) gives what
    ``Generator.integers(high, size=k)`` gives and leaves the generator in the same state: checked once per type, on
    draws of many sizes interleaved with the other calls a brain makes; False in the pure-Python build."""
    found = _MATCHES.get(kind)
    if found is not None:
        return found
    found = False
    if _COMPILED:
        import numpy as np

        try:
            found = True
            for seed in (0, 1, 12345, 2**40 + 17):
                ours, theirs = np.random.Generator(kind(seed)), np.random.Generator(kind(seed))
                for high in (1, 2, 3, 4, 5, 31, 32, 33, 100, 1_999, 2_000, 65_537, 2**20 + 7, 2**31 - 1):
                    for k in (0, 1, 2, 5, 31, 32, 33, 100):
                        if c_integers(ours, high, k) != theirs.integers(high, size=k).tolist():
                            found = False
                        if ours.random() != theirs.random() or ours.integers(4) != theirs.integers(4):
                            found = False
                # the same state after: the same 32-bit, 64-bit and double draws next
                if (ours.integers(2_000, size=3).tolist() != theirs.integers(2_000, size=3).tolist()
                        or ours.integers(2**40, size=3).tolist() != theirs.integers(2**40, size=3).tolist()
                        or ours.random(3).tolist() != theirs.random(3).tolist()):
                    found = False
        except Exception:  # noqa: BLE001 - a bit generator that cannot be made from a seed: use its own calls
            found = False
    _MATCHES[kind] = found
    return found


def c_integers(rng, high, k):  # noqa: ANN001, ANN201
    """The compiled build's draw of ``k`` integers in ``[0, high)`` from ``rng`` (a numpy Generator; ``high`` at most
    2**31 - 1) as a list; :func:`c_draws_match` checks it against ``rng.integers(high, size=k)``."""
    if not _COMPILED:
        raise RuntimeError("c_integers draws in C: the pure-Python build has no such draw (use rng.integers)")
    out = array("l", bytes(8 * k))
    if k:  # _bounded_fill, _bitgen_of: C functions of qkernel.pxd
        _bounded_fill(_bitgen_of(rng.bit_generator.capsule), high - 1, k, out)  # noqa: F821
    return out.tolist()
