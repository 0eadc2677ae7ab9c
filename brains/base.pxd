# Cython declarations for the compiled build of base.py (setup.py); the .py stays the only source.
# StateLayout.index runs several times per decision of the study's table: its memo becomes an extension type
# and the row arithmetic a C function on C doubles.

cimport cython

cdef class LastTwo:
    cdef tuple _entry

    cpdef object get(self, object key)
    cpdef keep(self, object key, object value)

# ``level`` stays a Python int: int() of a C double would be a bare C cast, without int()'s errors for NaN and
# infinity (and its exact value for huge ones)
@cython.locals(low=cython.double, levels=cython.long, span=cython.double, value=cython.double)
cpdef object _row(tuple bins, LastTwo rows, object state)
