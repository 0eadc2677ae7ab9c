# Cython declarations for the compiled build of battle.py (setup.py); the .py stays the only source.
# The engine's state objects become extension types with C fields and the turn pipeline's private methods C
# functions: same behaviour, far cheaper attribute access and calls.

cimport cython
# ``math.sin`` and the like in the .py are C's libm functions here (what Python's math calls, without boxing
# every float); ``hypot`` stays Python's own algorithm.
from libc cimport math

from arena cimport geometry, rules
from arena.geometry cimport ArenaSpace
from arena.controller cimport Commands
from arena.watchdog cimport Watchdog

cdef double _HALF, _PI, _TWO_PI, _HALF_PI, _NEAR_DELTA, _GUN_TURN_RATE, _RADAR_TURN_RATE, _RADAR_SCAN_RADIUS
cdef double _BULLET_RADIUS, _INACTIVITY_ZAP
cdef int _BULLET_EXPLOSION_TURNS, _MAX_EVENT_QUEUE
cdef tuple _SCANNED_FIELDS
cdef object _SCANNED_OFFSETS
cdef bint _COMPILED

from arena._fastnew cimport filled_slots, filled_tuple, slot_offset

@cython.locals(setters=tuple, i=Py_ssize_t)
cdef _scanned_event(tuple values)
cdef object _named(type cls, tuple values)
@cython.locals(tan_heading=double)
cdef tuple _along_heading(double heading, double fix_x, double fix_y)

cdef class _RobotPeer:
    cdef public int index, skipped_turns, busy_turns
    cdef public Commands commands
    cdef public object name, controller, kind, stats, scan_arc, events, state
    cdef public double x, y, box_x, box_y, heading, gun_heading, radar_heading
    cdef public double last_heading, last_gun_heading, last_radar_heading, velocity, energy, gun_heat
    cdef public bint alive, is_winner, in_collision, is_overdriving, scan, turned_radar_with_gun
    cdef public bint energy_drained, finished, sentry, droid, leader, takes_wall_damage
    cdef public object team, teammates, begin_think

cdef class _BulletPeer:
    cdef public _RobotPeer owner, victim
    cdef public object bullet, state
    cdef public double x, y, last_x, last_y, heading, power, speed, step_x, step_y, victim_dx, victim_dy
    cdef public int frame
    cdef public bint active, exposed

    cdef hit(self, str state)
    cdef sync(self)

cdef class Battle:
    cdef public object settings, seed, rng, positions, data_dir, robots, obstacles, bullets
    cdef public object results, round_results, faults, errors, handler_exceptions, teams
    cdef public int round_num, time, end_timer, inactive_turn_count
    cdef public long long total_turns  # a training run can pass 2**31 turns
    cdef public double inactivity_energy
    cdef public bint round_over
    cdef public object _dead_this_turn, _observers, _turn_time_limit
    cdef double[::1] _uniforms
    cdef public Watchdog _watchdog
    cdef public bint _halting, _painting, _sentries, _hide_names
    cdef public int _uniform_pos, _bullet_ids, _num_rounds, _inactivity_time, _victory_lap_turns, _turn_cap
    cdef public double _width, _height, _gun_cooling_rate
    cdef public ArenaSpace space

    cdef double _uniform(self) except? -1
    @cython.locals(out=list, n=Py_ssize_t, i=Py_ssize_t, j=Py_ssize_t, pos=Py_ssize_t, uniforms=double[::1], u=double)
    cdef list _shuffled(self, list items)
    cdef Py_ssize_t _shuffle_draws(self, Py_ssize_t n) except -1
    cdef _place(self, _RobotPeer robot)
    cdef bint _valid_spot(self, _RobotPeer robot) except -1
    cdef _statics(self, _RobotPeer robot)
    cdef _start_robot(self, _RobotPeer robot)
    cdef _load_commands(self)
    cdef _update_bullets(self)
    cdef _check_bullet_hits_obstacle(self, _BulletPeer bullet)
    cdef _check_bullet_hits_robot(self, _BulletPeer bullet)
    cdef _check_bullet_hits_bullet(self, _BulletPeer bullet)
    cdef bint _bullets_meet(self, _BulletPeer bullet, _BulletPeer other) except -1
    cdef _move_robots(self)
    cdef _perform_move(self, _RobotPeer robot, double zap)
    cdef _update_heading(self, _RobotPeer robot, Commands commands)
    cdef _update_gun_heading(self, _RobotPeer robot, Commands commands)
    cdef _update_radar_heading(self, _RobotPeer robot, Commands commands)
    cdef _update_movement(self, _RobotPeer robot, Commands commands)
    cdef _update_box(self, _RobotPeer robot)
    cdef _check_wall_collision(self, _RobotPeer robot, Commands commands)
    cdef _check_sentry_outside_border(self, _RobotPeer robot, Commands commands)
    cdef bint _in_safe_zone(self, double x, double y) except -1
    cdef _check_obstacle_collision(self, _RobotPeer robot, Commands commands, double last_x, double last_y)
    cdef _check_robot_collision(self, _RobotPeer robot, Commands commands)
    cdef _zap(self, _RobotPeer robot, double amount)
    cdef _scan_robots(self)
    cdef _scan(self, _RobotPeer robot)
    cdef _dispatch_messages(self, _RobotPeer robot)
    cdef int _contestants_alive(self, team) except -1
    cdef int _robots_alive(self) except -1
    cdef _handle_dead_robots(self)
    cdef _shutdown_turn(self)
    cdef _wake_robots(self)
    cdef _disable(self, _RobotPeer robot, str detail)
    cdef _punish(self, _RobotPeer robot, str reason, str detail)
    cdef _stop_robot(self, _RobotPeer robot)
    cdef _take_handler_errors(self, _RobotPeer robot)
    cdef _finish_round(self)
    cdef _update_energy(self, _RobotPeer robot, double delta)
    cdef _set_energy(self, _RobotPeer robot, double energy, bint reset_inactivity)
    cdef _reset_inactive_turn_count(self, double energy_loss)
    cdef _kill(self, _RobotPeer robot)
    cdef _add_event(self, _RobotPeer robot, event)
    cdef _name_for(self, _RobotPeer viewer, _RobotPeer other)
    cdef _notify(self)
    cdef _status(self, _RobotPeer robot, alive)
    cdef _call_controller(self, _RobotPeer robot, call, tuple args, bint first_turn)
