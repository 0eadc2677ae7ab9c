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
