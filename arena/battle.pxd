# Cython declarations for the compiled build of battle.py (setup.py); the .py stays the only source.
# The engine's state objects become extension types with C fields: same behaviour, far cheaper attribute access.

from arena.controller cimport Commands

cdef class _RobotPeer:
    cdef public int index, skipped_turns, busy_turns
    cdef public Commands commands
    cdef public object name, controller, kind, stats, scan_arc, events, state
    cdef public double x, y, box_x, box_y, heading, gun_heading, radar_heading
    cdef public double last_heading, last_gun_heading, last_radar_heading, velocity, energy, gun_heat
    cdef public bint alive, is_winner, in_collision, is_overdriving, scan, turned_radar_with_gun
    cdef public bint energy_drained, finished

cdef class _BulletPeer:
    cdef public _RobotPeer owner, victim
    cdef public object bullet, state, line
    cdef public double x, y, last_x, last_y, heading, power, speed, step_x, step_y
    cdef public int frame
    cdef public bint active

cdef class Battle:
    cdef public object settings, seed, rng, positions, data_dir, robots, space, obstacles, bullets
    cdef public object results, round_results, faults
    cdef public int round_num, time, end_timer, inactive_turn_count
    cdef public long long total_turns  # a training run can pass 2**31 turns
    cdef public double inactivity_energy
    cdef public bint round_over
    cdef public object _dead_this_turn, _uniforms, _watchdog, _observers
    cdef public bint _halting
    cdef public int _uniform_pos, _bullet_ids
