# Cython declarations for the compiled build of robot.py (setup.py); the .py stays the only source.
# The API's internal state lives in C fields; bots subclassing Robot are ordinary Python classes (with a __dict__).

cimport cython

from arena.controller cimport Commands

cdef class BotController

cdef class _EventManager:
    cdef public object robot, top_event
    cdef public list queue, custom_events
    cdef public dict interruptible, priorities, handlers
    cdef public long long top_priority
    cdef public bint wants_status, paints

    cpdef priority(self, event)
    cpdef new_turn(self, status, events=*)
    @cython.locals(queue=list)
    cpdef process_events(self, time)

cdef class Robot:
    cdef public object _controller, _statics, _status, _saved, out, _random, _random_seed, _graphics
    cdef public Commands _commands
    cdef public _EventManager _events
    cdef public double _fired_energy, _fired_heat
    cdef public bint _stopped, _testing_condition, _painting

    # what the setters call every turn: C calls (a bot's override of one still runs, as cpdef dispatches to it)
    cpdef get_energy(self)
    cpdef get_gun_heat(self)
    @cython.locals(controller=BotController)
    cpdef execute_turn(self)
    cpdef _set_move(self, distance)
    cpdef _set_turn_body(self, radians)
    @cython.locals(controller=BotController)
    cpdef _set_fire(self, power)

cdef class AdvancedRobot(Robot):
    pass

cdef class RateControlRobot(AdvancedRobot):
    cdef public double _gun_rotation_rate, _radar_rotation_rate, _turn_rate, _velocity_rate

cdef class BotController:
    cdef public object bot_class, reload, name, kind, failure, entropy, engine, robot, _greenlet, _round_class
    cdef public bint is_sentry, is_droid
    cdef public object _last_events, output, handler_errors, paint_ops, data_files
    cdef public bint stopping, painting
    cdef public int bullet_count, _round_num
    cdef public long long handler_exceptions
    cdef object __weakref__  # its robot and greenlet refer to it weakly
