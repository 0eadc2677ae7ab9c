# Cython declarations for the compiled build of watchdog.py (setup.py); the .py stays the only source.

cdef class Watchdog:
    cdef public double timeout, period
    cdef public object started_at, _previous
    cdef public bint _active
    cdef public int _depth

    cpdef double start(self) except? -1
    cpdef stop(self)
