"""Which Host and Origin headers a server takes as meant for it (cogplan.server.hosts), and which options it refuses."""

from __future__ import annotations

import pytest

from cogplan.errors import UsageError
from cogplan.server.hosts import HostPolicy, checked_policy, normal_origin, split_host

LOOPBACK = HostPolicy("127.0.0.1", 8765)


@pytest.mark.parametrize("header", ["127.0.0.1:8765", "127.0.0.1", "localhost:8765", "LocalHost.", "[::1]:8765",
                                    "[::1]", "localhost:9000"])  # another port: an SSH tunnel's
def test_loopback_names_are_answered_with_or_without_a_port(header):
    assert LOOPBACK.accepts_host(header, "127.0.0.1")


@pytest.mark.parametrize("header", ["evil.example:8765", "evil.example", "127.0.0.1.evil.example", "localhost.evil",
                                    "::1", "[::1", "localhost:", "localhost:http", "localhost:70000", "a b", "", None])
def test_other_names_and_malformed_hosts_are_refused(header):
    assert not LOOPBACK.accepts_host(header, "127.0.0.1")


def test_allowed_hosts_the_address_listened_on_and_an_address_arrived_at():
    everywhere = HostPolicy("0.0.0.0", 8765, allowed_hosts=("Robot.Local.",))
    assert everywhere.accepts_host("robot.local:8765", "192.168.1.20")
    assert everywhere.accepts_host("192.168.1.20:8765", "192.168.1.20")  # the address the client connected to
    assert not everywhere.accepts_host("192.168.1.21:8765", "192.168.1.20")
    assert not everywhere.accepts_host("0.0.0.0:8765", "192.168.1.20")
    assert not everywhere.accepts_host("kitchen.local", "192.168.1.20")
    one = HostPolicy("10.0.0.1", 8765)
    assert one.accepts_host("10.0.0.1:8765", None) and not one.accepts_host("robot.local", "10.0.0.1")
    assert HostPolicy("0.0.0.0", 8765, allowed_hosts=("*",)).accepts_host("anything.example", None)


def test_a_page_of_the_server_itself_is_its_own_origin_and_others_are_not():
    assert LOOPBACK.accepts_origin("http://127.0.0.1:8765", "127.0.0.1:8765")
    assert LOOPBACK.accepts_origin("http://localhost:8765", "127.0.0.1:8765")  # another of its names, its port
    assert LOOPBACK.accepts_origin("http://localhost:9000", "localhost:9000")  # the page through a tunnel
    assert not LOOPBACK.accepts_origin("http://evil.example", "127.0.0.1:8765")
    assert not LOOPBACK.accepts_origin("http://localhost:9000", "127.0.0.1:8765")  # another program on this machine
    assert not LOOPBACK.accepts_origin("https://127.0.0.1:8765", "127.0.0.1:8765")  # the scheme counts
    assert not LOOPBACK.accepts_origin("null", "127.0.0.1:8765")  # a sandboxed frame, a file
    tls = HostPolicy("127.0.0.1", 8443, tls=True, allowed_origins=("https://Dashboard.Example:443",))
    assert tls.accepts_origin("https://127.0.0.1:8443", "127.0.0.1:8443")
    assert tls.accepts_origin("https://dashboard.example", "127.0.0.1:8443")
    assert not tls.accepts_origin("http://dashboard.example", "127.0.0.1:8443")
    # behind a proxy doing TLS that passes the Host on and says X-Forwarded-Proto: https
    proxied = HostPolicy("127.0.0.1", 8765, allowed_hosts=("robot.local",))
    assert proxied.accepts_origin("https://robot.local", "robot.local", "https")
    assert proxied.accepts_origin("https://robot.local", "robot.local", "wss")
    assert not proxied.accepts_origin("https://robot.local", "robot.local", "http")


def test_hosts_and_origins_are_read_as_a_browser_writes_them():
    assert split_host("[2001:DB8::1]:80") == ("[2001:db8::1]", 80)
    assert split_host("Robot.Local.:8765") == ("robot.local", 8765)
    assert normal_origin("HTTP://LocalHost:80") == "http://localhost"
    assert normal_origin("https://[::1]:8443") == "https://[::1]:8443"
    assert normal_origin("ftp://example") is None and normal_origin("http://a/b") is None


@pytest.mark.parametrize("hosts, origins, token, wrong", [
    (("*",), (), None, "--token"),
    (("robot.local:8765",), (), None, "without a port"),
    (("robot local",), (), None, "--allowed-host"),
    ((), ("robot.local",), None, "--allowed-origin"),
    ((), ("*",), None, "--allowed-origin"),
])
def test_options_that_cannot_be_honoured_are_refused(hosts, origins, token, wrong):
    with pytest.raises(UsageError, match=wrong):
        checked_policy("127.0.0.1", 8765, False, hosts, origins, token)
    assert checked_policy("0.0.0.0", 8765, False, ("*",), (), "a-long-token").accepts_host("x.example", None)
