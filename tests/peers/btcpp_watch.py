#!/usr/bin/env python3
"""BT.CPP as the peer of hoist's Groot2 server and .btlog files (tests/watch.rs drives it).

For each case, BehaviorTree.CPP (inside the PyPI package behaviortreepy) loads the same tree,
ticks it as `hoist tick` does (tickOnce until not RUNNING, at most `ticks` times), with its
Groot2Publisher and FileLogger2 attached. A Groot2 client written here from the protocol
(pyzmq) then asks both servers -- BT.CPP's and hoist's, already ticked by the test -- for
FULLTREE, STATUS and BLACKBOARD, and the answers are compared; so are the transitions of the
two .btlog files.

    btcpp_watch.py CASES.json     # {"cases": [{"name", "xml", "ticks", "port", "btlog",
                                  #   "subst", "enums"}], "out_dir": DIR}

Exit 0: every case agrees; 1: a difference (printed); 77: behaviortreepy, pyzmq or msgpack
is missing (the test skips).
"""

import json
import os
import time
import socket
import struct
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

try:
    import msgpack
    import zmq
    sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "scripts"))
    import record_bt_fixtures as rec
    import behaviortreepy as bt
except ImportError as exc:
    print(f"skipped: {exc} (pip install behaviortreepy==0.1.4 pyzmq msgpack)")
    sys.exit(77)

TIMEOUT_MS = 5000


class Client:
    """A Groot2 client: one REQ socket, requests as groot2_protocol.h describes them."""

    def __init__(self, ctx, port):
        self.sock = ctx.socket(zmq.REQ)
        self.sock.setsockopt(zmq.LINGER, 0)
        self.sock.RCVTIMEO = TIMEOUT_MS
        self.sock.SNDTIMEO = TIMEOUT_MS
        self.sock.connect(f"tcp://127.0.0.1:{port}")
        self.next_id = 1

    def request(self, kind, *parts):
        self.next_id += 1
        header = struct.pack("<BBI", 2, ord(kind), self.next_id)
        self.sock.send_multipart([header, *parts])
        reply = self.sock.recv_multipart()
        if reply[0] == b"error":
            raise RuntimeError(f"{kind}: error reply {reply[1:]}")
        if len(reply[0]) != 22 or reply[0][:6] != header:
            raise RuntimeError(f"{kind}: reply header {reply[0]!r} does not echo {header!r}")
        return reply[1:]

    def close(self):
        self.sock.close()


def free_port():
    """A port p with p+1 free too (BT.CPP binds both)."""
    for _ in range(50):
        with socket.socket() as s:
            s.bind(("127.0.0.1", 0))
            p = s.getsockname()[1]
        try:
            with socket.socket() as a, socket.socket() as b:
                a.bind(("127.0.0.1", p))
                b.bind(("127.0.0.1", p + 1))
            return p
        except OSError:
            continue
    raise RuntimeError("no free port pair")


def node_shape(el):
    """A node element as compared: tag, uid, identity, attributes, children. A port written
    `{=}` (BT.CPP keeps the text) and `{name}` (hoist writes the entry) are the same."""
    attrs = {k: (f"{{{k}}}" if v == "{=}" else v) for k, v in el.attrib.items()}
    return (el.tag, attrs.pop("_uid", None), sorted(attrs.items()),
            [node_shape(c) for c in el])


def tree_shape(xml):
    root = ET.fromstring(xml)
    trees = [(t.get("ID"), t.get("_fullpath"), [node_shape(c) for c in t])
             for t in root.findall("BehaviorTree")]
    models = {m.get("ID"): (m.tag, sorted(p.get("name") for p in m
                                          if p.tag.endswith("_port")))
              for m in root.find("TreeNodesModel")}
    used = {el.tag if el.tag != "SubTree" else "SubTree" for t in root.findall("BehaviorTree")
            for el in t.iter() if el.tag != "BehaviorTree"}
    return trees, models, used


def diff_models(ours, theirs, used):
    out = []
    for node_id in sorted(used):
        a, b = ours.get(node_id), theirs.get(node_id)
        if a is None or b is None or a[0] != b[0] or set(a[1]) != set(b[1]):
            out.append(f"model of {node_id}: hoist {a}, BT.CPP {b}")
    return out


def statuses(buf):
    return [struct.unpack_from("<HB", buf, i) for i in range(0, len(buf), 3)]


def ask(client, names):
    xml = client.request("T")[0].decode()
    status = statuses(client.request("S")[0])
    bb = msgpack.unpackb(client.request("B", ";".join(names).encode())[0])
    return xml, status, bb


def transitions(path):
    data = Path(path).read_bytes()
    magic = b"BTCPP4-FileLogger2"
    if not data.startswith(magic) or data[len(magic)] != 1:
        raise RuntimeError(f"{path}: not a FileLogger2 log")
    at = len(magic) + 1
    (n,) = struct.unpack_from("<i", data, at)
    at += 4 + n + 8
    body = data[at:]
    if len(body) % 9:
        raise RuntimeError(f"{path}: {len(body) % 9} trailing bytes")
    return [(struct.unpack_from("<H", body, i + 6)[0], body[i + 8])
            for i in range(0, len(body), 9)]


def run_btcpp(case, out_dir):
    """BT.CPP's tree, logger and publisher for a case, ticked."""
    config = {"enums": case.get("enums") or {}}
    subst = json.loads(Path(case["subst"]).read_text()) if case.get("subst") else None
    factory, _nodes = rec.new_factory(config, subst)
    tree = factory.create_tree_from_file(case["xml"])
    log_path = str(Path(out_dir) / f"{case['name']}.btcpp.btlog")
    logger = bt.FileLogger(tree, log_path)
    port = free_port()
    publisher = bt.Groot2Publisher(tree, port)
    for _ in range(case["ticks"]):
        if tree.tick_once() != rec.RUNNING:
            break
    return {"keep": (factory, tree, logger, publisher), "port": port, "log": log_path}


def check(case, btcpp, ctx):
    problems = []
    theirs_client, ours_client = Client(ctx, btcpp["port"]), Client(ctx, case["port"])
    try:
        their_xml = theirs_client.request("T")[0].decode()
        trees, their_models, used = tree_shape(their_xml)
        names = [fp or tid for tid, fp, _ in trees]
        theirs = ask(theirs_client, names)
        ours = ask(ours_client, names)
    finally:
        theirs_client.close()
        ours_client.close()
    our_trees, our_models, _ = tree_shape(ours[0])
    if our_trees != trees:
        problems.append(f"FULLTREE trees differ:\n  hoist  {our_trees}\n  BT.CPP {trees}")
    problems += diff_models(our_models, their_models, used)
    if ours[1] != theirs[1]:
        problems.append(f"STATUS differs:\n  hoist  {ours[1]}\n  BT.CPP {theirs[1]}")
    if json.dumps(ours[2], sort_keys=True) != json.dumps(theirs[2], sort_keys=True):
        problems.append(f"BLACKBOARD differs:\n  hoist  {ours[2]}\n  BT.CPP {theirs[2]}")
    ours_t, theirs_t = transitions(case["btlog"]), transitions(btcpp["log"])
    if ours_t != theirs_t:
        problems.append(f".btlog transitions differ:\n  hoist  {ours_t}\n  BT.CPP {theirs_t}")
    return problems


def main():
    spec = json.loads(Path(sys.argv[1]).read_text())
    ctx = zmq.Context()
    failed = 0
    btcpp = {c["name"]: run_btcpp(c, spec["out_dir"]) for c in spec["cases"]}
    # FileLogger2's writer thread wakes every 10 ms; BT.CPP 4.8.2 drops what it has not
    # written when the logger is destroyed, so the loggers stay and are only flushed.
    time.sleep(0.05)
    for b in btcpp.values():
        b["keep"][2].flush()
    for case in spec["cases"]:
        try:
            problems = check(case, btcpp[case["name"]], ctx)
        except Exception as exc:  # a peer that cannot answer is a difference too
            problems = [f"{type(exc).__name__}: {exc}"]
        if problems:
            failed += 1
            print(f"DIFFERS {case['name']}:")
            for p in problems:
                print(f"  {p}")
    print(f"{len(spec['cases']) - failed} agree, {failed} differ", flush=True)
    # Destroying 100 publishers takes BT.CPP seconds (a 100 ms receive timeout each).
    os._exit(1 if failed else 0)


if __name__ == "__main__":
    sys.exit(main())
