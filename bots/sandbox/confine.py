"""Confine the current process with what Linux gives: resource limits, no capabilities, Landlock and seccomp.

Called by the sandbox child (``bots.sandbox.child``) after its imports and before it loads the bot, so the bot's
module body already runs confined. Each layer is applied when the kernel has it; :func:`confine` returns the
names of the layers in force, and :func:`support` says which this kernel offers without applying any.

- **Resource limits** (``setrlimit``): address space, CPU seconds, open files, the size of a written file, no
  core dumps.
- **No root rights**: every capability dropped (bounding, ambient, effective, permitted) and ``no_new_privs``.
  The process keeps its user id, so it can still read the interpreter it runs on, but as root it cannot
  override file permissions, kill or trace other processes, or change the system.
- **Landlock** (Linux 5.13+): the file system is read-only and only below the given read paths (the Python
  installation, the bot's own files); writable only in the bot's data directory; no symlinks, device nodes or
  sockets made there; with ABI 4+ no TCP bind or connect; with ABI 6+ no signals to processes outside the
  sandbox.
- **seccomp** (x86-64): no sockets, no new processes (``fork``, ``clone`` without ``CLONE_THREAD``,
  ``execve``), no tracing, mounting, namespaces, kernel modules, BPF, io_uring, keyrings, System V or POSIX IPC,
  no changing another process's limits, priority or scheduling, and no signals but to itself.
"""

from __future__ import annotations

import ctypes
import errno
import os
import platform
import resource
import signal
import struct
import sys
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path

LINUX = sys.platform.startswith("linux")
"""The sandbox is built on Linux's own mechanisms; elsewhere it is not available."""
_libc = ctypes.CDLL(None, use_errno=True)
if LINUX:
    _libc.syscall.restype = ctypes.c_long
    _libc.prctl.argtypes = [ctypes.c_int, ctypes.c_ulong, ctypes.c_ulong, ctypes.c_ulong, ctypes.c_ulong]

# prctl options (linux/prctl.h)
_PR_SET_PDEATHSIG = 1
_PR_SET_DUMPABLE = 4
_PR_SET_SECCOMP = 22
_PR_CAPBSET_DROP = 24
_PR_SET_NO_NEW_PRIVS = 38
_PR_CAP_AMBIENT = 47
_PR_CAP_AMBIENT_CLEAR_ALL = 4
_SECCOMP_MODE_FILTER = 2
_LAST_CAP = 63

# Landlock (linux/landlock.h); the three syscalls have the same numbers on every architecture
_SYS_LANDLOCK_CREATE_RULESET = 444
_SYS_LANDLOCK_ADD_RULE = 445
_SYS_LANDLOCK_RESTRICT_SELF = 446
_LANDLOCK_CREATE_RULESET_VERSION = 1
_LANDLOCK_RULE_PATH_BENEATH = 1
_FS_EXECUTE = 1 << 0
_FS_WRITE_FILE = 1 << 1
_FS_READ_FILE = 1 << 2
_FS_READ_DIR = 1 << 3
_FS_REMOVE_DIR = 1 << 4
_FS_REMOVE_FILE = 1 << 5
_FS_MAKE_CHAR = 1 << 6
_FS_MAKE_DIR = 1 << 7
_FS_MAKE_REG = 1 << 8
_FS_MAKE_SOCK = 1 << 9
_FS_MAKE_FIFO = 1 << 10
_FS_MAKE_BLOCK = 1 << 11
_FS_MAKE_SYM = 1 << 12
_FS_REFER = 1 << 13  # ABI 2
_FS_TRUNCATE = 1 << 14  # ABI 3
_FS_IOCTL_DEV = 1 << 15  # ABI 5
_NET_BIND_TCP = 1 << 0  # ABI 4
_NET_CONNECT_TCP = 1 << 1
_SCOPE_ABSTRACT_UNIX_SOCKET = 1 << 0  # ABI 6
_SCOPE_SIGNAL = 1 << 1
_FILE_RIGHTS = _FS_EXECUTE | _FS_WRITE_FILE | _FS_READ_FILE | _FS_TRUNCATE | _FS_IOCTL_DEV
_READ = _FS_READ_FILE | _FS_READ_DIR
_WRITE = (_READ | _FS_WRITE_FILE | _FS_REMOVE_DIR | _FS_REMOVE_FILE | _FS_MAKE_DIR | _FS_MAKE_REG
          | _FS_TRUNCATE)

# seccomp BPF (linux/filter.h, linux/seccomp.h, linux/audit.h)
_BPF_LD_W_ABS = 0x20
_BPF_JEQ_K = 0x15
_BPF_JGE_K = 0x35
_BPF_JSET_K = 0x45
_BPF_RET_K = 0x06
_RET_ALLOW = 0x7FFF0000
_RET_KILL_PROCESS = 0x80000000
_RET_ERRNO = 0x00050000
_AUDIT_ARCH_X86_64 = 0xC000003E
_X32_SYSCALL_BIT = 0x40000000
_CLONE_THREAD = 0x00010000
_OFFSET_NR, _OFFSET_ARCH, _OFFSET_ARG0 = 0, 4, 16

_X86_64_DENIED = {
    # network
    "socket": 41, "connect": 42, "accept": 43, "bind": 49, "listen": 50, "socketpair": 53, "accept4": 288,
    # new processes and programs
    "fork": 57, "vfork": 58, "execve": 59, "execveat": 322,
    # other processes' memory, tracing
    "ptrace": 101, "process_vm_readv": 310, "process_vm_writev": 311, "kcmp": 312, "pidfd_open": 434,
    "pidfd_send_signal": 424, "pidfd_getfd": 438,
    # the system
    "mount": 165, "umount2": 166, "pivot_root": 155, "chroot": 161, "unshare": 272, "setns": 308,
    "reboot": 169, "swapon": 167, "swapoff": 168, "init_module": 175, "finit_module": 313,
    "delete_module": 176, "kexec_load": 246, "kexec_file_load": 320, "bpf": 321, "perf_event_open": 298,
    "keyctl": 250, "add_key": 248, "request_key": 249, "userfaultfd": 323, "io_uring_setup": 425,
    "io_uring_enter": 426, "io_uring_register": 427, "open_by_handle_at": 304, "name_to_handle_at": 303,
    "personality": 135, "acct": 163, "settimeofday": 164, "clock_settime": 227, "adjtimex": 159,
    "clock_adjtime": 305, "sethostname": 170, "setdomainname": 171, "iopl": 172, "ioperm": 173,
    "quotactl": 179, "mknod": 133, "mknodat": 259, "syslog": 103, "vhangup": 153, "fanotify_init": 300,
    "open_tree": 428, "move_mount": 429, "fsopen": 430, "fsconfig": 431, "fsmount": 432, "fspick": 433,
    "mount_setattr": 442,
    # other processes' scheduling and memory (as the same user, these reach the engine and its other children)
    "setpriority": 141, "sched_setparam": 142, "sched_setscheduler": 144, "sched_setaffinity": 203,
    "sched_setattr": 314, "ioprio_set": 251, "migrate_pages": 256, "move_pages": 279, "get_robust_list": 274,
    "process_madvise": 440, "process_mrelease": 448,
    # System V and POSIX message queues, semaphores, shared memory: shared with every process of the same user
    "shmget": 29, "shmat": 30, "shmctl": 31, "shmdt": 67, "semget": 64, "semop": 65, "semctl": 66,
    "semtimedop": 220, "msgget": 68, "msgsnd": 69, "msgrcv": 70, "msgctl": 71, "mq_open": 240, "mq_unlink": 241,
    "mq_timedsend": 242, "mq_timedreceive": 243, "mq_notify": 244, "mq_getsetattr": 245,
}
_X86_64_PRLIMIT = 302
"""``prlimit64``: allowed on this process (pid 0 or its own) only; on another it could change the engine's limits."""
_X86_64_CLONE, _X86_64_CLONE3 = 56, 435
_X86_64_SIGNALS = {"kill": 62, "tkill": 200, "tgkill": 234, "rt_sigqueueinfo": 129, "rt_tgsigqueueinfo": 297}


@dataclass(frozen=True, slots=True)
class Limits:
    """The resource limits of a confined process."""

    memory_mb: int = 1024
    """Address space (``RLIMIT_AS``); allocating past it raises ``MemoryError``."""
    cpu_seconds: int = 3600
    """CPU seconds over the process's life (``RLIMIT_CPU``); past it the kernel ends the process."""
    open_files: int = 64
    """Open file descriptors (``RLIMIT_NOFILE``)."""
    file_size_kb: int = 1024
    """Largest file it may write (``RLIMIT_FSIZE``)."""

    def __post_init__(self) -> None:
        for name in ("memory_mb", "cpu_seconds", "open_files", "file_size_kb"):
            value = getattr(self, name)
            if not (isinstance(value, int) and value > 0):
                raise ValueError(f"the sandbox's {name} limit must be a whole number above 0, not {value!r}")


def landlock_abi() -> int:
    """The kernel's Landlock ABI version, 0 when it has none (or it is disabled)."""
    if not LINUX:
        return 0
    version = _libc.syscall(_SYS_LANDLOCK_CREATE_RULESET, None, ctypes.c_size_t(0),
                            ctypes.c_uint32(_LANDLOCK_CREATE_RULESET_VERSION))
    return max(int(version), 0)


def seccomp_usable() -> bool:
    """Whether the seccomp filter can be installed here (x86-64 Linux with seccomp filters)."""
    if not LINUX or platform.machine() not in ("x86_64", "AMD64"):
        return False
    try:
        with open("/proc/self/status", encoding="ascii") as status:
            return any(line.startswith("Seccomp:") for line in status)
    except OSError:
        return False


def support() -> dict[str, bool]:
    """Which layers this machine can apply: {'rlimits', 'capabilities', 'landlock', 'seccomp'} -> available."""
    return {"rlimits": LINUX, "capabilities": LINUX, "landlock": landlock_abi() > 0, "seccomp": seccomp_usable()}


def missing_protections() -> list[str]:
    """What a sandboxed bot could still do on this machine, one phrase per missing layer (empty: nothing)."""
    if not LINUX:
        return ["everything: the sandbox needs Linux"]
    layers = support()
    missing = []
    if not layers["landlock"]:
        missing.append("read and write your files (this kernel has no Landlock)")
    if not layers["seccomp"]:
        missing.append("use the network and start programs (no seccomp filter off x86-64)")
    return missing


def confine(read_paths: Iterable[Path], read_dirs_only: Iterable[Path], write_dir: Path | None,
            limits: Limits) -> list[str]:
    """Apply every available layer to this process, irreversibly; returns the layers now in force.

    ``read_paths`` may be read (files, or directories with everything below them); of ``read_dirs_only``
    only the listing may be read (to import a module that sits in it); ``write_dir`` may be read and written.
    """
    applied = []
    use_seccomp = seccomp_usable()  # asked before Landlock hides /proc
    _set_limits(limits)
    applied.append("rlimits")
    _prctl(_PR_SET_NO_NEW_PRIVS, 1)
    _prctl(_PR_SET_DUMPABLE, 0)
    _drop_capabilities()
    applied.append("capabilities")
    abi = landlock_abi()
    if abi > 0:
        _landlock(abi, read_paths, read_dirs_only, write_dir)
        applied.append(f"landlock-abi{abi}")
    if use_seccomp:
        _seccomp_x86_64(os.getpid())
        applied.append("seccomp")
    _prctl(_PR_SET_PDEATHSIG, 9)  # SIGKILL if the engine goes away; after the capability change, which clears it
    return applied


def die_with_parent(signum: int = signal.SIGKILL) -> None:
    """Have the kernel send ``signum`` (SIGKILL) to this process when its parent dies; nothing off Linux.

    For worker processes: a pool's parent killed outright leaves no worker running on. SIGKILL, because it is the
    one signal a stopped worker (a paused job's) acts on without being continued; a worker keeps nothing that needs
    cleaning up, since its results are written whole or not at all.
    """
    if LINUX:
        _prctl(_PR_SET_PDEATHSIG, signum)
        if os.getppid() == 1:  # the parent died before the call
            os.kill(os.getpid(), signum)


def _prctl(option: int, arg: int = 0, arg3: int = 0) -> int:
    result = _libc.prctl(option, arg, arg3, 0, 0)
    if result < 0:
        code = ctypes.get_errno()
        raise OSError(code, f"prctl({option}) failed: {os.strerror(code)}")
    return result


def _set_limits(limits: Limits) -> None:
    def cap(which: int, value: int) -> None:
        soft, hard = resource.getrlimit(which)
        value = value if hard == resource.RLIM_INFINITY else min(value, hard)
        resource.setrlimit(which, (value, value))

    cap(resource.RLIMIT_AS, limits.memory_mb * 1024 * 1024)
    cap(resource.RLIMIT_CPU, limits.cpu_seconds)
    cap(resource.RLIMIT_NOFILE, limits.open_files)
    cap(resource.RLIMIT_FSIZE, limits.file_size_kb * 1024)
    cap(resource.RLIMIT_CORE, 0)


class _CapHeader(ctypes.Structure):
    _fields_ = [("version", ctypes.c_uint32), ("pid", ctypes.c_int)]


class _CapData(ctypes.Structure):
    _fields_ = [("effective", ctypes.c_uint32), ("permitted", ctypes.c_uint32), ("inheritable", ctypes.c_uint32)]


def _drop_capabilities() -> None:
    """Empty the bounding, ambient, effective, permitted and inheritable sets (a no-op for an ordinary user)."""
    for capability in range(_LAST_CAP + 1):
        if _libc.prctl(_PR_CAPBSET_DROP, capability, 0, 0, 0) < 0 and ctypes.get_errno() not in (errno.EINVAL,
                                                                                                 errno.EPERM):
            raise OSError(ctypes.get_errno(), "cannot drop a capability from the bounding set")
    _libc.prctl(_PR_CAP_AMBIENT, _PR_CAP_AMBIENT_CLEAR_ALL, 0, 0, 0)
    header = _CapHeader(0x20080522, 0)  # _LINUX_CAPABILITY_VERSION_3
    data = (_CapData * 2)()
    if _libc.capset(ctypes.byref(header), data) < 0:
        code = ctypes.get_errno()
        raise OSError(code, f"capset failed: {os.strerror(code)}")


def _landlock(abi: int, read_paths: Iterable[Path], read_dirs_only: Iterable[Path],
              write_dir: Path | None) -> None:
    handled_fs = (1 << 13) - 1
    if abi >= 2:
        handled_fs |= _FS_REFER
    if abi >= 3:
        handled_fs |= _FS_TRUNCATE
    if abi >= 5:
        handled_fs |= _FS_IOCTL_DEV
    handled_net = _NET_BIND_TCP | _NET_CONNECT_TCP if abi >= 4 else 0
    scoped = _SCOPE_ABSTRACT_UNIX_SOCKET | _SCOPE_SIGNAL if abi >= 6 else 0
    attr = struct.pack("=QQQ", handled_fs, handled_net, scoped)
    size = 24 if abi >= 6 else 16 if abi >= 4 else 8
    buffer = ctypes.create_string_buffer(attr[:size], size)
    ruleset = _libc.syscall(_SYS_LANDLOCK_CREATE_RULESET, buffer, ctypes.c_size_t(size), ctypes.c_uint32(0))
    if ruleset < 0:
        code = ctypes.get_errno()
        raise OSError(code, f"landlock_create_ruleset failed: {os.strerror(code)}")
    try:
        for path in read_paths:
            _allow(ruleset, path, _READ & handled_fs)
        for path in read_dirs_only:
            _allow(ruleset, path, _FS_READ_DIR)
        _allow(ruleset, Path("/dev/null"), (_FS_READ_FILE | _FS_WRITE_FILE) & handled_fs)
        if write_dir is not None:
            _allow(ruleset, write_dir, _WRITE & handled_fs)
        if _libc.syscall(_SYS_LANDLOCK_RESTRICT_SELF, ctypes.c_int(ruleset), ctypes.c_uint32(0)) < 0:
            code = ctypes.get_errno()
            raise OSError(code, f"landlock_restrict_self failed: {os.strerror(code)}")
    finally:
        os.close(ruleset)


def _allow(ruleset: int, path: Path, access: int) -> None:
    """Add a path-beneath rule; a path that does not exist is skipped (it cannot be read anyway)."""
    try:
        fd = os.open(path, os.O_PATH | os.O_CLOEXEC)
    except OSError:
        return
    try:
        if not os.path.isdir(path):
            access &= _FILE_RIGHTS
        rule = ctypes.create_string_buffer(struct.pack("=Qi", access, fd), 12)
        if _libc.syscall(_SYS_LANDLOCK_ADD_RULE, ctypes.c_int(ruleset), ctypes.c_int(_LANDLOCK_RULE_PATH_BENEATH),
                         rule, ctypes.c_uint32(0)) < 0:
            code = ctypes.get_errno()
            raise OSError(code, f"landlock_add_rule({path}) failed: {os.strerror(code)}")
    finally:
        os.close(fd)


def _seccomp_x86_64(own_pid: int) -> None:
    """Install the filter: denied calls fail with EPERM (``clone3`` with ENOSYS, so threads fall back to clone)."""
    eperm = _RET_ERRNO | errno.EPERM
    program: list[tuple[int, int, int, int]] = [
        (_BPF_LD_W_ABS, 0, 0, _OFFSET_ARCH),
        (_BPF_JEQ_K, 1, 0, _AUDIT_ARCH_X86_64),
        (_BPF_RET_K, 0, 0, _RET_KILL_PROCESS),
        (_BPF_LD_W_ABS, 0, 0, _OFFSET_NR),
        (_BPF_JGE_K, 0, 1, _X32_SYSCALL_BIT),
        (_BPF_RET_K, 0, 0, eperm),
    ]
    for number in sorted(_X86_64_DENIED.values()):
        program += [(_BPF_JEQ_K, 0, 1, number), (_BPF_RET_K, 0, 0, eperm)]
    program += [(_BPF_JEQ_K, 0, 1, _X86_64_CLONE3), (_BPF_RET_K, 0, 0, _RET_ERRNO | errno.ENOSYS)]
    # clone: allowed only for a thread; the signal calls and prlimit64: only aimed at this process
    signals = sorted(_X86_64_SIGNALS.values())
    dispatch = len(program)
    tail_start = dispatch + 2 + len(signals) + 1  # the clone, prlimit64 and signal checks, then "allow"
    clone_block, prlimit_block = tail_start, tail_start + 4
    signal_block = prlimit_block + 5
    program.append((_BPF_JEQ_K, clone_block - dispatch - 1, 0, _X86_64_CLONE))
    program.append((_BPF_JEQ_K, prlimit_block - dispatch - 2, 0, _X86_64_PRLIMIT))
    for number in signals:
        program.append((_BPF_JEQ_K, signal_block - len(program) - 1, 0, number))
    program.append((_BPF_RET_K, 0, 0, _RET_ALLOW))
    assert len(program) == clone_block
    program += [
        (_BPF_LD_W_ABS, 0, 0, _OFFSET_ARG0),
        (_BPF_JSET_K, 0, 1, _CLONE_THREAD),
        (_BPF_RET_K, 0, 0, _RET_ALLOW),
        (_BPF_RET_K, 0, 0, eperm),
    ]
    assert len(program) == prlimit_block
    program += [
        (_BPF_LD_W_ABS, 0, 0, _OFFSET_ARG0),
        (_BPF_JEQ_K, 2, 0, 0),
        (_BPF_JEQ_K, 1, 0, own_pid),
        (_BPF_RET_K, 0, 0, eperm),
        (_BPF_RET_K, 0, 0, _RET_ALLOW),
    ]
    assert len(program) == signal_block
    program += [
        (_BPF_LD_W_ABS, 0, 0, _OFFSET_ARG0),
        (_BPF_JEQ_K, 0, 1, own_pid),
        (_BPF_RET_K, 0, 0, _RET_ALLOW),
        (_BPF_RET_K, 0, 0, eperm),
    ]
    raw = b"".join(struct.pack("=HBBI", code, jt, jf, k) for code, jt, jf, k in program)
    filters = ctypes.create_string_buffer(raw, len(raw))

    class _Program(ctypes.Structure):
        _fields_ = [("len", ctypes.c_ushort), ("filter", ctypes.c_void_p)]

    fprog = _Program(len(program), ctypes.cast(filters, ctypes.c_void_p))
    if _libc.prctl(_PR_SET_SECCOMP, _SECCOMP_MODE_FILTER, ctypes.addressof(fprog), 0, 0) < 0:
        code = ctypes.get_errno()
        raise OSError(code, f"installing the seccomp filter failed: {os.strerror(code)}")
