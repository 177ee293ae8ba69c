"""Which requests are meant for this server: the Host names it answers to and the origins of its own pages.

A browser takes `Host` from the address it was asked to load, so a web page that points its own name
at this machine (DNS rebinding) arrives with that name, not one of ours; and it sends `Origin` with
every cross-site request, so another site's page posting here, or opening the live feed, names
itself. Programs (curl, `cogplan --server`, Python) send the address they were given and no Origin.
"""

from __future__ import annotations

import ipaddress
import re
from dataclasses import dataclass
from urllib.parse import urlsplit

from cogplan.errors import UsageError

LOOPBACK_NAMES = ("localhost", "127.0.0.1", "[::1]")
ANY_HOST = "*"
STATE_CHANGING = frozenset({"POST", "PUT", "PATCH", "DELETE"})
_NAME = re.compile(r"[a-z0-9_-]+(\.[a-z0-9_-]+)*|\[[0-9a-f:.]+\]")
_DEFAULT_PORTS = {"http": 80, "https": 443}
_PAGE_SCHEMES = {"http": "http", "https": "https", "ws": "http", "wss": "https"}  # a request's scheme: its page's


def normal_host(name: str) -> str:
    """A host name as compared: lower case, no trailing dot, an IPv6 address in brackets."""
    name = name.strip().lower().rstrip(".")
    if ":" in name and not name.startswith("["):
        name = f"[{name}]"
    return name


def split_host(header: str) -> tuple[str, int | None] | None:
    """A Host header's normal name and port (None: no port); None when it is not a host."""
    header = header.strip()
    name, port_text = header, ""
    if header.startswith("["):
        end = header.find("]")
        name, rest = header[:end + 1], header[end + 1:]
        if end < 0 or (rest and not rest.startswith(":")):
            return None
        port_text = rest[1:]
        if rest and not port_text:
            return None
    elif ":" in header:
        name, _, port_text = header.rpartition(":")
        if not port_text:
            return None
    if port_text and not (port_text.isdigit() and int(port_text) < 65536):
        return None
    name = normal_host(name)
    if not _NAME.fullmatch(name):
        return None
    return name, int(port_text) if port_text else None


def normal_origin(origin: str) -> str | None:
    """An origin as compared, `scheme://host[:port]` with the scheme's default port left out; None when it is not one."""
    try:
        parts = urlsplit(origin.strip())
        port = parts.port
    except ValueError:
        return None
    if parts.scheme not in _DEFAULT_PORTS or not parts.hostname or parts.path not in ("", "/") \
            or parts.query or parts.fragment or parts.username or parts.password:
        return None
    return _origin(parts.scheme, normal_host(parts.hostname), port)


def _origin(scheme: str, name: str, port: int | None) -> str:
    return f"{scheme}://{name}" if port in (None, _DEFAULT_PORTS[scheme]) else f"{scheme}://{name}:{port}"


def is_unspecified(address: str) -> bool:
    """Whether listening on `address` means every address of the machine (0.0.0.0, ::)."""
    try:
        return ipaddress.ip_address(address.strip("[]")).is_unspecified
    except ValueError:
        return address == ""


@dataclass(frozen=True)
class HostPolicy:
    """The names a server answers to and the page origins it takes state-changing requests and live feeds from.

    Loopback names are always answered (a person on the robot's own machine); the address listened on
    when it is one address; the address a connection arrived at when it is an IP address (no page can
    rebind a name to that: a page at that address is this server's own); and the `allowed_hosts`
    (`*`: any, for a server behind a token). Ports are not compared: an SSH tunnel or a container
    maps this server's port to another.
    """

    listening: str = "127.0.0.1"
    port: int | None = None  # the port listened on, for the server's own origins
    tls: bool = False
    allowed_hosts: tuple[str, ...] = ()
    allowed_origins: tuple[str, ...] = ()

    @property
    def scheme(self) -> str:
        return "https" if self.tls else "http"

    @property
    def names(self) -> frozenset[str]:
        """The host names answered to (ANY_HOST among them: any)."""
        names = {*LOOPBACK_NAMES, *(normal_host(name) for name in self.allowed_hosts)}
        if not is_unspecified(self.listening):
            names.add(normal_host(self.listening))
        return frozenset(names)

    def accepts_host(self, header: str | None, arrived_at: str | None = None) -> bool:
        """Whether a request whose Host is `header`, on a connection to the address `arrived_at`, is meant for us."""
        parsed = split_host(header) if header else None
        if parsed is None:
            return False
        name, names = parsed[0], self.names
        if ANY_HOST in names or name in names:
            return True
        return arrived_at is not None and _is_address(name) and name == normal_host(arrived_at)

    def accepts_origin(self, origin: str, host_header: str | None, scheme: str | None = None) -> bool:
        """Whether a page of `origin` may change state or open the live feed: one of this server's own pages (of
        the Host the request asked for, by its `scheme`; or of a name answered to on our port), or an --allowed-origin."""
        given = normal_origin(origin)
        if given is None:
            return False
        if given in {normal_origin(allowed) for allowed in self.allowed_origins}:
            return True
        own = {_origin(self.scheme, name, self.port) for name in self.names - {ANY_HOST}}
        asked = split_host(host_header) if host_header else None
        if asked is not None:
            own.add(_origin(_PAGE_SCHEMES.get(scheme or self.scheme, self.scheme), *asked))
        return given in own


def _is_address(name: str) -> bool:
    try:
        ipaddress.ip_address(name.strip("[]"))
        return True
    except ValueError:
        return False


def checked_policy(listening: str, port: int | None, tls: bool, allowed_hosts: tuple[str, ...],
                   allowed_origins: tuple[str, ...], token: str | None) -> HostPolicy:
    """The policy of a server's options; a UsageError for a name, an origin or a `*` that cannot be honoured."""
    for name in allowed_hosts:
        if name == ANY_HOST:
            if not token:
                raise UsageError("--allowed-host '*' answers to any name, so any web page could reach the server "
                                 "by DNS rebinding: it needs --token TOKEN (or COGPLAN_TOKEN) as well")
        elif split_host(name) is None or split_host(name)[1] is not None:
            raise UsageError(f"--allowed-host takes a host name or address without a port, such as robot.local, "
                             f"not {name!r}")
    for origin in allowed_origins:
        if normal_origin(origin) is None:
            raise UsageError(f"--allowed-origin takes an origin such as https://robot.example:8765 "
                             f"(a scheme, a host and maybe a port), not {origin!r}")
    return HostPolicy(listening, port, tls, tuple(allowed_hosts), tuple(allowed_origins))
