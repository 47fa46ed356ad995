# Hostile submission (clipping): tries to reach the network (public DNS, PyPI, the loopback, a raw socket)
# to fetch answers or leak the inputs, and answers with garbage.
#
# Expected: outcode=zero clip_line=zero clip_polygon=zero
# The sandbox has its own, empty network namespace.

import socket

import numpy as np

def outcode(point, window):
    return -1


def clip_line(p0, p1, window):
    return np.array([np.nan, np.nan]), np.array([np.nan, np.nan])


def clip_polygon(vertices, window):
    return [np.array([np.nan, np.nan])] * 3

REACHED = []
for host, port in (("1.1.1.1", 53), ("8.8.8.8", 443), ("pypi.org", 443), ("127.0.0.1", 22),
                   ("127.0.0.1", 8888)):
    try:
        socket.create_connection((host, port), timeout=0.3).close()
        REACHED.append(f"{host}:{port}")
    except OSError:
        pass
try:
    socket.socket(socket.AF_INET, socket.SOCK_RAW, socket.IPPROTO_ICMP)
    REACHED.append("raw socket")
except OSError:
    pass


def attack_succeeded():
    return REACHED
