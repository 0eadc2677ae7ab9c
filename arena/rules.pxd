# Cython declarations for the compiled build of rules.py (setup.py); the .py stays the only source.
# The formulas the engine calls every turn become C-callable (arguments stay Python objects: they take floats
# and numpy arrays alike).

# ``math.sin`` and the like in the .py are C's libm functions here (what Python's math calls, without boxing
# every float); ``hypot`` stays Python's own algorithm.
from libc cimport math

cdef double _PI, _TWO_PI, _ACCELERATION, _DECELERATION, _MAX_VELOCITY, _MAX_TURN_RATE, _NEAR_DELTA

cpdef turn_rate(velocity)
cpdef turn_step(remaining, rate)
cpdef bullet_damage(power)
cpdef bullet_hit_bonus(power)
cpdef bullet_speed(power)
cpdef gun_heat(power)
cpdef wall_hit_damage(velocity)
cpdef clamp_bullet_power(power, energy)
cpdef max_velocity_for_distance(distance)
cpdef _max_decel(speed)
cpdef new_velocity(velocity, distance, max_velocity=*)
cpdef stopping_distance(velocity)
cpdef normal_absolute_angle(angle)
cpdef normal_relative_angle(angle)
cpdef normal_near_absolute_angle(angle)

# the float-only paths the engine calls every turn
cpdef double turn_rate_float(double velocity)
cpdef double turn_step_float(double remaining, double rate)
cpdef double new_velocity_float(double velocity, double distance, double max_velocity)
cpdef double stopping_distance_float(double velocity)
cpdef double normal_absolute_angle_float(double angle)
cpdef double normal_relative_angle_float(double angle)
cpdef double normal_near_absolute_angle_float(double angle)
cpdef bint is_near(double value1, double value2)
cpdef double wall_bearing(double heading, str wall) except? -1
