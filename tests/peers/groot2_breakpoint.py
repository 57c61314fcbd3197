#!/usr/bin/env python3
"""A Groot2 client that stops a tree at a breakpoint (tests/watch.rs drives it).

    groot2_breakpoint.py PORT

Inserts a breakpoint before the node named `stop_here` and a hook that replaces the result of
`fake` with FAILURE, prints "ready" (the test then starts ticking), waits for
BREAKPOINT_REACHED on the PUB socket (PORT+1), checks the tree is held there (STATUS and
BLACKBOARD do not move for 800 ms, the node has not run), then unlocks it. Exit 0 when every
check held; 77 when pyzmq or msgpack is missing.
"""

import json
import struct
import sys
import time

try:
    import msgpack
    import zmq
except ImportError as exc:
    print(f"skipped: {exc} (pip install pyzmq msgpack)", flush=True)
    sys.exit(77)

import xml.etree.ElementTree as ET

port = int(sys.argv[1])
ctx = zmq.Context()
req = ctx.socket(zmq.REQ)
req.RCVTIMEO = 5000
req.setsockopt(zmq.LINGER, 0)
req.connect(f"tcp://127.0.0.1:{port}")
sub = ctx.socket(zmq.SUB)
sub.setsockopt(zmq.SUBSCRIBE, b"")
sub.setsockopt(zmq.LINGER, 0)
sub.connect(f"tcp://127.0.0.1:{port + 1}")
request_id = 0


def ask(kind, *parts):
    global request_id
    request_id += 1
    req.send_multipart([struct.pack("<BBI", 2, ord(kind), request_id), *parts])
    reply = req.recv_multipart()
    if reply[0] == b"error":
        fail(f"{kind}: {reply}")
    return reply[1:]


def fail(msg):
    print(f"FAIL: {msg}", flush=True)
    sys.exit(1)


def status():
    buf = ask("S")[0]
    return dict(struct.unpack_from("<HB", buf, i) for i in range(0, len(buf), 3))


xml = ET.fromstring(ask("T")[0].decode())
uid = {el.get("name"): int(el.get("_uid")) for el in xml.iter() if el.get("_uid")}
stop, fake = uid["stop_here"], uid["fake"]
hooks = [
    {"enabled": True, "uid": stop, "mode": 0, "once": False, "desired_status": "SKIPPED",
     "position": 0},
    {"enabled": True, "uid": fake, "mode": 1, "once": False, "desired_status": "FAILURE",
     "position": 0},
]
ask("I", json.dumps(hooks).encode())
dumped = json.loads(ask("D")[0])
if sorted(h["uid"] for h in dumped) != sorted([stop, fake]):
    fail(f"HOOKS_DUMP gave {dumped}")
time.sleep(0.3)  # the SUB socket's subscription reaches the server
print("ready", flush=True)

deadline = time.time() + 15
reached = None
while time.time() < deadline and reached != stop:
    if sub.poll(100):
        parts = sub.recv_multipart()
        if len(parts[0]) != 6 or parts[0][1:2] != b"N":
            fail(f"PUB sent {parts}")
        reached = int(parts[1])
    else:
        ask("S")  # the heartbeat: keep the hooks enabled
if reached != stop:
    fail("no BREAKPOINT_REACHED for stop_here")

first = status(), msgpack.unpackb(ask("B", b"Main")[0])
if first[0][stop] != 0 or first[0][1] != 1:
    fail(f"at the breakpoint: stop_here {first[0][stop]}, root {first[0][1]}")
bb = first[1]["Main"]
if bb.get("n") != 30 or "done" in bb:
    fail(f"at the breakpoint the blackboard is {bb}")
time.sleep(0.8)
second = status(), msgpack.unpackb(ask("B", b"Main")[0])
if second != first:
    fail(f"the tree moved while held: {first} then {second}")

ask("U", json.dumps({"uid": stop, "desired_status": "SKIPPED", "position": 0,
                     "remove_when_done": True}).encode())
print("unlocked", flush=True)
sys.exit(0)
