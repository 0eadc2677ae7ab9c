# Cython declarations for the compiled build of geometry.py (setup.py); the .py stays the only source.
# The per-turn geometric tests become C functions on C doubles.

cimport cython
# ``math.sin`` and the like in the .py are C's libm functions here (what Python's math calls, without boxing
# every float); ``hypot`` stays Python's own algorithm.
from libc cimport math

from arena cimport rules

cdef double _HALF_DIAGONAL, _SIZE, _HALF, _TWO_PI, _EXACT_BAND

cdef class ArenaSpace:
    cdef public double width, height
    cdef public object space, walls, tank_bodies, tank_shapes, obstacles
    cdef public dict _pending

    cpdef move_tank(self, Py_ssize_t index, double x, double y)
    @cython.locals(half=double, band=double)
    cpdef bint segment_hits_tank(self, Py_ssize_t index, double x0, double y0, double x1, double y1, double cx,
                                 double cy) except -1

cpdef bint boxes_overlap(double x0, double y0, double x1, double y1)
cpdef bint segment_box_bounds_overlap(double x0, double y0, double x1, double y1, double cx, double cy)
@cython.locals(t0=double, t1=double, dx=double, dy=double, p=double, q=double, t=double, edge=int)
cpdef bint segment_intersects_box(double x0, double y0, double x1, double y1,
                                  double left, double bottom, double right, double top)
@cython.locals(dx13=double, dx21=double, dx43=double, dy13=double, dy21=double, dy43=double, dn=double, ua=double,
               ub=double)
cpdef bint segments_intersect(double ax0, double ay0, double ax1, double ay1,
                              double bx0, double by0, double bx1, double by1)
cpdef bint _angle_in_sweep(double angle, double start, double sweep)
@cython.locals(half=double, dx=double, dy=double, distance=double, bearing=double, spread=double, lo=double,
               hi=double, offset=double, left=double, bottom=double, right=double, top=double, start_x=double,
               start_y=double, end_x=double, end_y=double, px=double, py=double, ddx=double, ddy=double, corner=int)
cpdef bint sector_intersects_box(double cx, double cy, double radius, double start, double sweep,
                                 double tx, double ty)
cpdef bint _arc_crosses_box(double cx, double cy, double radius, double start, double sweep,
                            double left, double bottom, double right, double top)
