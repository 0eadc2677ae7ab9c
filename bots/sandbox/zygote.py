"""A fork server for sandboxed bots: one clean process that has imported what a bot needs, and forks a child per bot.

Starting a fresh interpreter and importing numpy and the engine for every bot of every battle costs about 0.3 s
of CPU; a fork of a process that has done it once costs a few milliseconds. The fork server is started with the
same clean environment as a bot's process would be, holds nothing of the engine's (no results, no keys, no other
bot), and is confined by nothing: each forked child confines itself before it loads its bot, exactly as a freshly
started one would (``bots.sandbox.child.main``).

The engine talks to it over a Unix socket: ``spawn`` (the child's two pipe ends and its log file go along as
file descriptors) answers the child's pid; ``reap`` waits for an ended child and answers its exit status. The
server dies with the process that started it.
"""

from __future__ import annotations

import contextlib
import ctypes
import os
import select
import signal
import socket
import struct
import subprocess
import sys
import threading
from pathlib import Path

_SPAWN, _REAP = b"S", b"R"
_INT = struct.Struct("<i")


class ForkServer:
    """The engine's handle on its fork server (one per engine process, started on first use)."""

    def __init__(self) -> None:
        import bots

        self._lock = threading.Lock()
        ours, theirs = socket.socketpair(socket.AF_UNIX, socket.SOCK_STREAM)
        root = Path(bots.__file__).resolve().parent.parent
        env = {"PATH": "/usr/bin:/bin", "LANG": "C.UTF-8", "PYTHONPATH": str(root), "PYTHONHASHSEED": "0",
               "PYTHONDONTWRITEBYTECODE": "1", "OPENBLAS_NUM_THREADS": "1", "OMP_NUM_THREADS": "1"}
        try:
            self._process = subprocess.Popen(
                [sys.executable, "-s", "-m", "bots.sandbox.zygote", str(theirs.fileno())],
                pass_fds=(theirs.fileno(),), stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL,
                stderr=subprocess.DEVNULL, cwd="/", env=env, start_new_session=True)
        finally:
            theirs.close()
        self._socket = ours

    def alive(self) -> bool:
        """Whether the server still runs."""
        return self._process.poll() is None

    def spawn(self, read_fd: int, write_fd: int, log_fd: int) -> int:
        """Fork a bot's process that reads ``read_fd`` and writes ``write_fd``; returns its pid."""
        with self._lock:
            socket.send_fds(self._socket, [_SPAWN], [read_fd, write_fd, log_fd])
            (pid,) = _INT.unpack(_recv_exact(self._socket, _INT.size))
        if pid <= 0:
            raise OSError("the fork server could not fork a bot's process")
        return pid

    def reap(self, pid: int) -> int:
        """Wait for the ended process ``pid`` (the caller has seen it end, or killed it); its wait status."""
        with self._lock:
            self._socket.sendall(_REAP + _INT.pack(pid))
            (status,) = _INT.unpack(_recv_exact(self._socket, _INT.size))
        return status


_server: ForkServer | None = None
_server_lock = threading.Lock()


def fork_server() -> ForkServer:
    """This process's fork server, started (or restarted, if it died) on demand."""
    global _server
    with _server_lock:
        if _server is None or not _server.alive() or _server_pid != os.getpid():
            _start()
        assert _server is not None
        return _server


_server_pid = -1


def _start() -> None:
    global _server, _server_pid
    _server = ForkServer()
    _server_pid = os.getpid()


class ForkedProcess:
    """A bot's process forked by the fork server: what the engine needs of ``subprocess.Popen``."""

    def __init__(self, server: ForkServer, pid: int) -> None:
        self.server = server
        self.pid = pid
        self.returncode: int | None = None
        self._pidfd = os.pidfd_open(pid)

    def poll(self) -> int | None:
        """The exit code if the process has ended (negative: killed by that signal), else None."""
        if self.returncode is None and select.select([self._pidfd], [], [], 0)[0]:
            self._reap()
        return self.returncode

    def wait(self, timeout: float | None = None) -> int:
        """Wait for the process to end; raises ``subprocess.TimeoutExpired`` after ``timeout`` seconds."""
        if self.returncode is None:
            if not select.select([self._pidfd], [], [], timeout)[0]:
                raise subprocess.TimeoutExpired(f"sandboxed bot {self.pid}", timeout or 0.0)
            self._reap()
        assert self.returncode is not None
        return self.returncode

    def kill(self) -> None:
        """SIGKILL (the pid stays ours until reaped: no other process can have it)."""
        if self.returncode is None:
            with contextlib.suppress(ProcessLookupError):
                signal.pidfd_send_signal(self._pidfd, signal.SIGKILL)

    def _reap(self) -> None:
        try:
            status = self.server.reap(self.pid)
        except OSError:  # the server is gone, and with it the zombie
            status = signal.SIGKILL
        self.returncode = -os.WTERMSIG(status) if os.WIFSIGNALED(status) else os.WEXITSTATUS(status)
        os.close(self._pidfd)


def _recv_exact(sock: socket.socket, size: int) -> bytes:
    data = b""
    while len(data) < size:
        chunk = sock.recv(size - len(data))
        if not chunk:
            raise OSError("the fork server is gone")
        data += chunk
    return data


def _serve(sock: socket.socket) -> None:
    """The server's loop: fork on ``spawn``, wait on ``reap``; ends when the engine closes the socket."""
    from bots.sandbox import child

    while True:
        try:
            message, fds, _flags, _address = socket.recv_fds(sock, 5, 3)
        except OSError:
            return
        if not message:
            return
        if message[:1] == _SPAWN and len(fds) == 3:
            read_fd, write_fd, log_fd = fds
            pid = os.fork()
            if pid == 0:
                code = 70
                try:
                    sock.close()
                    os.setsid()
                    os.dup2(os.open(os.devnull, os.O_RDONLY), 0)
                    os.dup2(log_fd, 1)
                    os.dup2(log_fd, 2)
                    os.close(log_fd)
                    code = child.main(read_fd, write_fd)
                finally:
                    os._exit(code)
            for fd in fds:
                os.close(fd)
            sock.sendall(_INT.pack(pid))
        elif message[:1] == _REAP:
            rest = message[1:] + _recv_exact(sock, _INT.size - len(message[1:]))
            (pid,) = _INT.unpack(rest[:_INT.size])
            try:
                _, status = os.waitpid(pid, 0)
            except ChildProcessError:
                status = signal.SIGKILL
            sock.sendall(_INT.pack(status))
        else:
            for fd in fds:
                os.close(fd)
            return


if __name__ == "__main__":
    ctypes.CDLL(None).prctl(1, signal.SIGKILL, 0, 0, 0)  # PR_SET_PDEATHSIG: die with the engine
    if os.getppid() == 1:
        sys.exit(0)
    _serve(socket.socket(fileno=int(sys.argv[1])))
