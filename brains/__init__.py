"""Learners and the adapters that make a learner play as a bot.

``import brains`` loads neither torch nor matplotlib: the network lives in :mod:`brains.nn`, imported on use.
"""
