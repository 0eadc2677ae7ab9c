# Cython declarations for the compiled build of geometry.py (setup.py); the .py stays the only source.
# The per-turn geometric tests become C functions on C doubles.

from arena cimport rules

cdef double _HALF_DIAGONAL, _SIZE, _HALF, _TWO_PI

cdef class ArenaSpace:
    cdef public double width, height
    cdef public object space, walls, tank_bodies, tank_shapes, obstacles
    cdef public dict _pending

    cpdef move_tank(self, Py_ssize_t index, double x, double y)

cpdef bint boxes_overlap(double x0, double y0, double x1, double y1)
cpdef bint segment_box_bounds_overlap(double x0, double y0, double x1, double y1, double cx, double cy)
cpdef bint segment_intersects_box(double x0, double y0, double x1, double y1,
                                  double left, double bottom, double right, double top)
cpdef bint segments_intersect(double ax0, double ay0, double ax1, double ay1,
                              double bx0, double by0, double bx1, double by1)
cpdef bint _angle_in_sweep(double angle, double start, double sweep)
cpdef bint sector_intersects_box(double cx, double cy, double radius, double start, double sweep,
                                 double tx, double ty)
cpdef bint _arc_crosses_box(double cx, double cy, double radius, double start, double sweep,
                            double left, double bottom, double right, double top)
