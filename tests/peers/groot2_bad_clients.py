#!/usr/bin/env python3
"""Clients that misbehave at a Groot2 server (tests/watch.rs drives it).

    groot2_bad_clients.py PORT

In turn: raw TCP bytes that are not ZMTP at all; a one-part request too short for a header;
a request with protocol id 1 (the server speaks 2); an unknown request type; a STATUS request
whose client closes its socket before the reply; a HOOK_INSERT with malformed JSON. Between
them and at the end, a well-behaved client must still get FULLTREE and STATUS. Prints one
line per step; exit 0 when every answer was as expected, 77 when pyzmq is missing.
"""

import socket
import struct
import sys
import time

try:
    import zmq
except ImportError as exc:
    print(f"skipped: {exc} (pip install pyzmq)", flush=True)
    sys.exit(77)

port = int(sys.argv[1])
ctx = zmq.Context()


def fail(msg):
    print(f"FAIL: {msg}", flush=True)
    sys.exit(1)


def client():
    s = ctx.socket(zmq.REQ)
    s.RCVTIMEO = 5000
    s.setsockopt(zmq.LINGER, 0)
    s.connect(f"tcp://127.0.0.1:{port}")
    return s


def header(kind, protocol=2, request_id=7):
    return struct.pack("<BBI", protocol, ord(kind), request_id)


def good():
    s = client()
    s.send_multipart([header("T")])
    tree = s.recv_multipart()
    if len(tree) != 2 or not tree[1].startswith(b"<root"):
        fail(f"FULLTREE after the bad clients: {tree[:1]}")
    s.send_multipart([header("S")])
    status = s.recv_multipart()
    if len(status) != 2 or len(status[1]) % 3 != 0 or not status[1]:
        fail(f"STATUS after the bad clients: {status}")
    s.close()


def expect_error(parts, what):
    s = client()
    s.send_multipart(parts)
    reply = s.recv_multipart()
    s.close()
    if reply[0] != b"error":
        fail(f"{what}: answered {reply} instead of an error")
    print(f"{what}: {reply[1].decode()}", flush=True)


good()

# Not ZMQ at all: the server drops the connection and serves on.
raw = socket.create_connection(("127.0.0.1", port), timeout=5)
raw.sendall(b"GET / HTTP/1.1\r\nHost: groot\r\n\r\n" + bytes(range(256)) * 4)
time.sleep(0.2)
raw.close()
print("raw bytes sent", flush=True)
good()

expect_error([b"\x02S"], "short header")
expect_error([header("S", protocol=1)], "wrong protocol")
expect_error([header("Z")], "unknown request")
expect_error([header("I"), b"{not json"], "malformed hook")

# A client that vanishes mid-request: it asks, and closes before the reply comes.
for _ in range(3):
    s = client()
    s.send_multipart([header("B"), b"Main"])
    s.close(linger=0)
print("vanished", flush=True)
time.sleep(0.2)
good()
print("served on", flush=True)
sys.exit(0)
