# Cython declarations for the compiled build of lut.py (setup.py); the .py stays the only source.
# The study's robot asks its table for an action and an update at every decision of every training round: the
# table becomes an extension type (its attributes C fields, its steps C methods the pilot calls directly) and the
# update's arithmetic C doubles. The step's ``visits**step_exponent`` stays Python's pow (the exponent is not
# typed), as in the source.

cimport cython

cdef class LookupTableBrain:
    cdef public object layout, n_actions, settings, rng, q, visits, rounds_trained, training
    cdef public double epsilon

    cpdef long act(self, object state, bint explore=*)
    cpdef long act_row(self, object row, bint explore=*)
    cpdef double learn(self, object transition)

    @cython.locals(target=cython.double, value=cython.double, error=cython.double, step=cython.double,
                   visits=cython.longlong)
    cpdef double learn_rows(self, object row, object action, object reward, object next_row=*,
                            object next_action=*)
