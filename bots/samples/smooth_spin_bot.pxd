# Cython declarations for the compiled build of smooth_spin_bot.py (setup.py); the .py stays the only source.
# The study's opponent steers every turn of every training round: its geometry runs on C doubles, and
# ``math.sin`` and the like are C's libm functions (what Python's math calls, without boxing every float).

cimport cython
from libc cimport math

# the geometry's constants as C doubles (so not attributes of the compiled module)
cdef double STICK, SPEED, HALF, SPIN_RATE, RADIUS, FULL_RIGHT, STICK_REACH

cpdef bint stick_inside(double x, double y, double heading, double width, double height)
# C tuples: called from C, they return without building a Python tuple (from Python, they return one)
cpdef (double, double) spin_centre(double x, double y, double move_heading)
@cython.locals(reach=cython.double)
cpdef bint circle_is_open(double cx, double cy, double width, double height)
@cython.locals(move_heading=cython.double, cx=cython.double, cy=cython.double, entering=cython.bint,
               next_heading=cython.double, desired=cython.double, turn=cython.double, back_turn=cython.double,
               poke_ahead=cython.bint, poke_back=cython.bint)
cpdef (double, long, bint) steer(double x, double y, double heading, double velocity, long direction,
                                 bint avoiding, double width, double height)
