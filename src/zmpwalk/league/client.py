"""A TCP connection to the league server speaking length-prefixed messages."""

from __future__ import annotations

import socket
import time

from zmpwalk.errors import ZmpWalkError
from zmpwalk.league.sexp import ProtocolError, frame, frame_length


class ServerUnreachable(ZmpWalkError):
    """No league server answers at the address."""


class Connection:
    """A blocking, length-prefixed message stream (``with`` closes it)."""

    def __init__(self, host: str, port: int, *, timeout: float = 10.0,
                 connect_wait: float = 0.0) -> None:
        """Connect to ``host:port``, retrying for up to ``connect_wait`` seconds (a server that is
        still starting); ``timeout`` bounds every later receive [s]."""
        deadline = time.monotonic() + connect_wait
        while True:
            try:
                self.sock = socket.create_connection((host, port), timeout=min(timeout, 5.0))
                break
            except OSError as exc:
                if time.monotonic() >= deadline:
                    raise ServerUnreachable(
                        f"no league server at {host}:{port} ({exc.strerror or exc}); start one "
                        "with `zmpwalk league server`") from None
                time.sleep(0.2)
        self.sock.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
        self.sock.settimeout(timeout)
        self.address = f"{host}:{port}"

    def send(self, payload: bytes) -> None:
        try:
            self.sock.sendall(frame(payload))
        except OSError as exc:
            raise ProtocolError(f"server {self.address} closed the connection ({exc})") from None

    def _recv_exact(self, n: int) -> bytes:
        buf = bytearray()
        while len(buf) < n:
            try:
                chunk = self.sock.recv(n - len(buf))
            except TimeoutError:
                raise ProtocolError(f"server {self.address} sent nothing for "
                                    f"{self.sock.gettimeout():g} s") from None
            except OSError as exc:
                raise ProtocolError(f"server {self.address}: {exc}") from None
            if not chunk:
                raise ProtocolError(f"server {self.address} closed the connection (did it "
                                    "refuse the robot or the player number?)")
            buf += chunk
        return bytes(buf)

    def receive(self) -> bytes:
        return self._recv_exact(frame_length(self._recv_exact(4)))

    def close(self) -> None:
        try:
            self.sock.close()
        except OSError:
            pass

    def __enter__(self) -> Connection:
        return self

    def __exit__(self, *exc) -> None:
        self.close()


def check_reachable(host: str, port: int, timeout: float = 5.0) -> None:
    """Raise :class:`ServerUnreachable` unless something accepts TCP connections at the address
    (the league server drops a connection that closes before its init message)."""
    Connection(host, port, timeout=timeout).close()
