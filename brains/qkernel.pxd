# Cython declarations for the compiled build of qkernel.py (setup.py); the .py stays the only source.
# The weights are float32 buffers, everything else doubles: every float read is held in a double before any
# arithmetic, so the C loops do what the pure-Python loops do on Python floats, operation for operation.

cimport cython
from cpython.pycapsule cimport PyCapsule_GetPointer
from libc cimport math
from libc.stdint cimport uint32_t, uint64_t

cdef double activate(int kind, double x) noexcept
cdef double slope(int kind, double y) noexcept

@cython.locals(h=int, f=int, base=int, acc=cython.double, w=cython.double, b=cython.double)
cdef void _state_part(float[::1] params, int o_w1, int o_b1, double[::1] states, int row, int inputs,
                      int features, int hidden_units, double[::1] part, int at) noexcept

@cython.locals(a=int, h=int, k=int, base=int, acc=cython.double, w=cython.double)
cdef void _code_parts(float[::1] params, int o_w1, int inputs, int features, int hidden_units, double[::1] codes,
                      int actions, int code_width, double[::1] parts, int at) noexcept

@cython.locals(h=int, z=cython.double)
cdef void _activations(int kind, double[::1] hidden, int state_at, int code_at, int out_at, int hidden_units) noexcept

@cython.locals(h=int, base=int, acc=cython.double, w=cython.double, b=cython.double)
cdef double _output(float[::1] params, int o_w2, int o_b2, double[::1] hidden, int at, int hidden_units,
                    int unit) noexcept

@cython.locals(r=int, a=int, inputs=int, at=int)
cpdef values(float[::1] params, int o_w1, int o_b1, int o_w2, int o_b2, double[::1] states, int n, int features,
             int hidden_units, int actions, double[::1] codes, int code_width, int head, int kind,
             double[::1] hidden, double[::1] out)

@cython.locals(inputs=int, p=int, r=int, h=int, f=int, k=int, action=int, at=int, unit=int, base=int, row=int,
               parts=int, own=int, error=cython.double, delta=cython.double, y=cython.double,
               w=cython.double, a=cython.double, back=cython.double, g=cython.double, v=cython.double)
cpdef double step(float[::1] params, float[::1] velocity, double[::1] gradient, float[::1] anchor, double strength,
                  int o_w1, int o_b1, int o_w2, int o_b2, int size, double[::1] states, long[::1] chosen,
                  double[::1] targets, int n, int features, int hidden_units, int actions, double[::1] codes,
                  int code_width, int head, int kind, double learning_rate, double momentum, bint first,
                  double[::1] hidden)

@cython.locals(a=int, chosen=int, top=cython.double, v=cython.double)
cpdef int best(float[::1] params, int o_w1, int o_b1, int o_w2, int o_b2, double[::1] states, int features,
               int hidden_units, int actions, double[::1] codes, int code_width, int head, int kind,
               double[::1] hidden, double[::1] out)

@cython.locals(i=int, j=int, m=int, f=int, a=int, s=long, hit=bint, x=cython.double, top=cython.double,
               v=cython.double, d=cython.double, live=cython.double, gamma=cython.double, r=cython.double)
cpdef double learn(float[::1] params, float[::1] bootstrap, float[::1] velocity, double[::1] gradient,
                   float[::1] anchor, double strength, int o_w1, int o_b1, int o_w2, int o_b2, int size,
                   float[::1] states, float[::1] next_states, long[::1] actions, float[::1] rewards, float[::1] dones,
                   long[::1] slots, int n, int features, int hidden_units, int n_actions, double[::1] codes,
                   int code_width, int head, int kind, double discount, double learning_rate, double momentum,
                   bint first, double[::1] rows, double[::1] next_rows, long[::1] chosen, double[::1] goals,
                   float[::1] rounded, double[::1] out, double[::1] hidden, double[::1] tops, long[::1] misses,
                   unsigned char[::1] cached, float[::1] cache_rows, double[::1] cache_tops)

# numpy's bitgen_t (numpy/random/bitgen.h), the struct behind BitGenerator.capsule
ctypedef struct bitgen_t:
    void *state
    uint64_t (*next_uint64)(void *st) noexcept nogil
    uint32_t (*next_uint32)(void *st) noexcept nogil
    double (*next_double)(void *st) noexcept nogil
    uint64_t (*next_raw)(void *st) noexcept nogil


cdef inline void *_bitgen_of(object capsule) except NULL:
    """The bitgen_t in a numpy BitGenerator's ``capsule`` (alive while the capsule is)."""
    return PyCapsule_GetPointer(capsule, "BitGenerator")


cdef inline void _bounded_fill(void *bitgen, uint64_t rng, Py_ssize_t cnt, long[::1] out) noexcept:
    """numpy's random_bounded_uint64_fill(bitgen, 0, rng, cnt, use_masked=False, out) for rng < 2**32 - 1: each
    value Lemire's method on one 32-bit draw (more when rejected), as Generator.integers(rng + 1, size=cnt)."""
    cdef bitgen_t *g = <bitgen_t *> bitgen
    cdef Py_ssize_t i
    cdef uint32_t rng_excl, threshold, leftover
    cdef uint64_t m
    if rng == 0:
        for i in range(cnt):
            out[i] = 0
        return
    rng_excl = <uint32_t> rng + 1
    for i in range(cnt):
        m = (<uint64_t> g.next_uint32(g.state)) * rng_excl
        leftover = <uint32_t> m
        if leftover < rng_excl:
            threshold = (<uint32_t> 0xFFFFFFFF - <uint32_t> rng) % rng_excl
            while leftover < threshold:
                m = (<uint64_t> g.next_uint32(g.state)) * rng_excl
                leftover = <uint32_t> m
        out[i] = <long> (m >> 32)


cdef class Ring:
    cdef public int capacity, features, size, position
    cdef float[::1] states, next_states, rewards, dones
    cdef long[::1] actions

cdef class Online:
    cdef float[::1] params, target, anchor, velocity, rounded, cache_rows
    cdef double[::1] gradient, codes, lows, widths, row, one, hidden
    cdef double[::1] rows, next_rows, goals, out, batch_hidden, tops, cache_tops
    cdef long[::1] chosen, misses, slots
    cdef unsigned char[::1] cached
    cdef int o_w1, o_b1, o_w2, o_b2, size, features, hidden_units, n_actions, code_width, head, kind, batch
    cdef public bint first
    cdef object rng, lock, capsule
    cdef bint c_draws

    cdef void _grow(self, int n)
    cdef void _use(self, object rng) except *

    @cython.locals(f=int)
    cpdef int best_state(self, double[:] state)

    cpdef double learn_slots(self, float[::1] states, float[::1] next_states, long[::1] actions, float[::1] rewards,
                             float[::1] dones, long[::1] slots, int n, int length, bint target, double discount,
                             double learning_rate, double momentum, double strength)

    @cython.locals(features=int, slot=int, at=int, f=int, k=int, i=int, drawn="long[::1]")
    cpdef double learn_ring(self, Ring ring, double[:] state, long action, double reward, double[:] next_state,
                            double done, object rng, int count, bint target, double discount, double learning_rate,
                            double momentum, double strength)
