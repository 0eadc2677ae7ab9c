# Cython declarations for the compiled build of observation.py (setup.py); the .py stays the only source.

cimport cython

@cython.locals(x=double, y=double, heading=double, gun=double, radar=double, diagonal=double, dx=double,
               dy=double, bearing=double, values=list, k=Py_ssize_t, view=float[:], i=Py_ssize_t)
cpdef observation_vector(status, memory, double width, double height, bint alive)
