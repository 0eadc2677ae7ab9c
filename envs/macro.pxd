# Cython declarations for the compiled build of macro.py (setup.py); the .py stays the only source.
# The study robot's per-turn functions (steering, radar, gun) become C-callable with C doubles: every training
# round calls them every turn.

cimport cython
# ``math.sin`` and the like in the .py are C's libm functions here (what Python's math calls, without boxing
# every float); ``hypot`` stays Python's own algorithm.
from libc cimport math

from arena cimport rules
from arena._fastnew cimport filled_tuple

cdef double _HALF_PI, _TWO_PI, _HALF, _SIZE, _PI, _MIN_POWER
cdef bint _COMPILED
cdef object _named(type cls, tuple values)

cpdef double bearing_to(double x, double y, double target_x, double target_y)
# a C tuple: called from C it returns without building a Python tuple (from Python it returns one)
@cython.locals(desired=cython.double, turn=cython.double)
cpdef (double, double) steer(long action, double x, double y, double heading, double target_x, double target_y)
cpdef double radar_turn(double x, double y, double radar_heading, object enemy, long long time)
@cython.locals(offset=cython.double)
cdef double _radar_at(double x, double y, double radar_heading, double enemy_x, double enemy_y,
                      long long scan_time, long long time)

cpdef double aim(double x, double y, object enemy, double power, long long time, double width, double height,
                 str method=*)
cdef double _aim_at(int code, double x, double y, double enemy_x, double enemy_y, double enemy_heading,
                    double enemy_velocity, double turn_rate, long long scan_time, double power, long long time,
                    double width, double height)
@cython.locals(speed=cython.double, low_x=cython.double, high_x=cython.double, low_y=cython.double,
               high_y=cython.double, catch_up=cython.longlong, flight=cython.long)
cdef double _lead(double x, double y, double px, double py, double heading, double velocity, double turn_rate,
                  long long scan_time, double power, long long time, double width, double height)

cpdef bint on_target(double x, double y, double gun_heading, double aim_heading, object enemy, double tolerance)
@cython.locals(allowed=cython.double)
cdef bint _on_target_at(double gun_heading, double aim_heading, double distance, double tolerance)

@cython.locals(absolute=cython.double, turn_rate=cython.double)
cpdef track_enemy(object previous, double x, double y, double heading, double bearing, double distance,
                  double enemy_heading, double enemy_velocity, double enemy_energy, long long time)

cpdef tuple study_state(double x, double y, double enemy_x, double enemy_y, double width, double height)

cpdef orders(long action, double x, double y, double heading, double gun_heading, double radar_heading,
             double gun_heat, double energy, object enemy, long long time, double width, double height,
             object rule=*)

cdef class Gun:
    cdef readonly int aim_code
    cdef readonly bint fixed
    cdef readonly double fixed_power, near_distance, near_power, far_power, reserve_energy, aim_tolerance
    cdef readonly long long max_scan_age

    @cython.locals(power=cython.double)
    cpdef double power(self, double distance, double energy)

    @cython.locals(enemy_x=cython.double, enemy_y=cython.double, enemy_heading=cython.double,
                   enemy_velocity=cython.double, scan_time=cython.longlong,
                   body_turn=cython.double, distance=cython.double, gap=cython.double,
                   power=cython.double, turn_rate=cython.double, gun_target=cython.double, fire=cython.bint)
    cpdef orders(self, long action, double x, double y, double heading, double gun_heading, double radar_heading,
                 double gun_heat, double energy, object enemy, long long time, double width, double height)
