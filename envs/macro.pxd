# Cython declarations for the compiled build of macro.py (setup.py); the .py stays the only source.
# The study robot's per-turn functions (steering, radar, gun) become C-callable with C doubles: every training
# round calls them every turn.

cimport cython
# ``math.sin`` and the like in the .py are C's libm functions here (what Python's math calls, without boxing
# every float); ``hypot`` stays Python's own algorithm.
from libc cimport math

from arena cimport rules

cdef double _HALF_PI, _TWO_PI, _HALF, _SIZE, _PI, _MIN_POWER

cpdef double bearing_to(double x, double y, double target_x, double target_y)
cpdef tuple steer(long action, double x, double y, double heading, double target_x, double target_y)
cpdef double radar_turn(double x, double y, double radar_heading, object enemy, long long time)

@cython.locals(speed=cython.double, px=cython.double, py=cython.double, heading=cython.double,
               velocity=cython.double, turn_rate=cython.double, low_x=cython.double, high_x=cython.double,
               low_y=cython.double, high_y=cython.double, catch_up=cython.longlong, flight=cython.long)
cpdef double aim(double x, double y, object enemy, double power, long long time, double width, double height,
                 str method=*)

@cython.locals(distance=cython.double, allowed=cython.double)
cpdef bint on_target(double x, double y, double gun_heading, double aim_heading, object enemy, double tolerance)

@cython.locals(absolute=cython.double, turn_rate=cython.double)
cpdef track_enemy(object previous, double x, double y, double heading, double bearing, double distance,
                  double enemy_heading, double enemy_velocity, double enemy_energy, long long time)

@cython.locals(body_turn=cython.double, distance=cython.double, power=cython.double, gun_target=cython.double,
               fire=cython.bint)
cpdef orders(long action, double x, double y, double heading, double gun_heading, double radar_heading,
             double gun_heat, double energy, object enemy, long long time, double width, double height,
             object rule=*)
