# Cython declarations for the compiled build of controller.py (setup.py); the .py stays the only source.

cdef double _MAX_TURN_RATE, _MAX_VELOCITY

cdef class Commands:
    cdef public double distance_remaining, body_turn_remaining, gun_turn_remaining, radar_turn_remaining
    cdef public double max_velocity, max_turn_rate
    cdef public bint adjust_gun_for_body_turn, adjust_radar_for_body_turn, adjust_radar_for_gun_turn
    cdef public bint adjust_radar_for_body_turn_set, scan
    cdef public object fire_power, fire_assist_angle, fire_bullet, colors

    cpdef validate(self)
