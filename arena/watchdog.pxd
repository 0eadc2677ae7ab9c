# Cython declarations for the compiled build of watchdog.py (setup.py); the .py stays the only source.

cdef class Watchdog:
    cdef public double timeout, wall_timeout, period, _fired_at, _awake, _cpu_start
    cdef public object tripped, name, _thread_id, _clock, _gate, _previous_poke, _saved_trace
    cdef public int _depth, _fired, _recursion_limit
    cdef public long long _generation
    cdef public bint _running, _poke_installed, _traced, _timed

    cpdef double start(self, str name=*, bint timed=*) except? -1
    cpdef double stop(self) except? -1
