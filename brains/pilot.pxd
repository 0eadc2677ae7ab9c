# Cython declarations for the compiled build of pilot.py (setup.py); the .py stays the only source.
# The study's robot thinks every turn of every training and evaluation round: the pilot and its controller
# become extension types with C fields, the per-turn parts C methods, and the macro actions C calls.

cimport cython

from arena.controller cimport Commands
from envs cimport macro
from envs.rewards cimport event_reward
from brains.lut cimport LookupTableBrain

cdef class Pilot:
    cdef public object brain, tracked_pair, visited, stats, enemy, action, state, last_status
    cdef public bint learn, explore, finished
    cdef public double pending_reward, energy_gap, _width, _height
    cdef public int turns_held
    cdef readonly object _settings
    cdef readonly macro.Gun _gun
    cdef readonly int _turns_per_action

    cdef _reset(self)
    cpdef turn(self, status, events)
    cpdef finish_round(self, events)
    cdef _observe(self, status, enemy)
    cdef _take_events(self, status, events)
    cdef _pay_energy(self, double own, double enemy)
    @cython.locals(table=LookupTableBrain)
    cdef _decide(self, state)
    cdef _end(self)
    cdef _learn(self, transition)
    cdef _record(self, object error, object action, object state)

cdef class BrainController:
    cdef public Pilot pilot
    cdef public object name, failure
    cdef public Commands _commands

    cdef _write(self, orders)
