# C helpers of the compiled build (setup.py) that make the turn's small immutable objects without a Python call
# each: a declarations-only file (no module), its functions inlined where they are cimported. The .py callers
# keep their pure-Python way for the pure-Python build.

from cpython.object cimport Py_TYPE, PyObject, PyTypeObject
from cpython.ref cimport Py_INCREF
from cpython.tuple cimport PyTuple_SET_ITEM


cdef extern from "Python.h":
    ctypedef struct PyMemberDef:
        int type
        Py_ssize_t offset
    ctypedef struct PyMemberDescrObject:
        PyMemberDef *d_member
    PyTypeObject PyMemberDescr_Type
    ctypedef object (*allocfunc)(PyTypeObject *, Py_ssize_t)
    ctypedef struct _Allocating "PyTypeObject":
        allocfunc tp_alloc
cdef extern from "structmember.h":
    int T_OBJECT_EX  # the member type of a __slots__ slot


cdef inline Py_ssize_t slot_offset(object descriptor) noexcept:
    """Where the ``__slots__`` slot of the member ``descriptor`` lies in its objects; -1 for anything else."""
    if Py_TYPE(descriptor) != &PyMemberDescr_Type:
        return -1
    cdef PyMemberDef *member = (<PyMemberDescrObject *> descriptor).d_member
    return member.offset if member.type == T_OBJECT_EX else -1


cdef inline object filled_slots(type cls, tuple offsets, tuple values):
    """``object.__new__(cls)`` with ``values`` in its slots at ``offsets`` (from :func:`slot_offset`): what each
    slot's ``__set__`` does to a new object, whose slots are all empty, without a call per slot."""
    cdef tuple no_args = ()
    cdef object made = (<PyTypeObject *> cls).tp_new(cls, <PyObject *> no_args, NULL)
    cdef char *base = <char *> <PyObject *> made
    cdef Py_ssize_t i
    cdef object value
    for i in range(len(offsets)):
        value = values[i]
        Py_INCREF(value)
        (<PyObject **> (base + <Py_ssize_t> offsets[i]))[0] = <PyObject *> value
    return made


cdef inline object filled_tuple(type cls, tuple values):
    """``tuple.__new__(cls, values)`` for ``cls`` a subclass of tuple (a named tuple): the same object, allocated
    and filled as ``tuple.__new__`` does it, without the call and the copy it first makes of ``values``."""
    cdef Py_ssize_t i, n = len(values)
    cdef object made = (<_Allocating *> cls).tp_alloc(<PyTypeObject *> cls, n)
    cdef object value
    for i in range(n):
        value = values[i]
        Py_INCREF(value)  # PyTuple_SET_ITEM takes over this reference
        PyTuple_SET_ITEM(made, i, value)
    return made
