# Cython declarations for the compiled build of lut.py (setup.py); the .py stays the only source.
# The study's robot asks its table for an action and an update at every decision of every training round: the
# table becomes an extension type (its attributes C fields) and the update's arithmetic C doubles. The step's
# ``visits**step_exponent`` stays Python's pow (the exponent is not typed), as in the source.

cimport cython

cdef class LookupTableBrain:
    cdef public object layout, n_actions, settings, rng, q, visits, rounds_trained, training
    cdef public double epsilon

    cpdef long act(self, object state, bint explore=*)

    @cython.locals(target=cython.double, value=cython.double, error=cython.double, step=cython.double,
                   visits=cython.longlong)
    cpdef double learn(self, object transition)
