# Cython declarations for the compiled build of core.py (setup.py); the .py stays the only source.
# The per-step state of the environment's tanks and core as C fields.

from arena.controller cimport Commands

cdef class LearnerController:
    cdef public object name, failure, config, status, opponent_names, opponent_indices, memory, read_score
    cdef public object events, _rates
    cdef public Commands commands
    cdef public bint discrete, alive, won, round_ended, finished
    cdef public double score, gained, _width, _height
    cdef public int _macro

cdef class ArenaCore:
    cdef public object config, agent_names, learners, battle, _weights
    cdef public bint _event_weights
    cdef public long long cycles
