"""Learners and the adapters that make a learner play as a bot.

``import brains`` loads neither torch nor matplotlib: the network lives in :mod:`brains.nn`, imported on use.
"""

from arena import _compiled

_compiled.use_fresh_sources(__name__, __path__[0])
