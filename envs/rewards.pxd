# Cython declarations for the compiled build of rewards.py (setup.py); the .py stays the only source.
# The study's pilot pays event rewards on every turn with an event other than a scan: a C call from it.

cpdef double event_reward(object weights, object events)
