#!/usr/bin/env python3
"""Tick hoist's shipped trees in BehaviorTree.CPP 4 (PyPI `behaviortreepy`), the skills
registered there by name only.

    python3 scripts/tick_trees_btcpp.py --hoist target/debug/hoist [TREE.xml ...]

BT.CPP refuses an attribute that a registered node does not declare, and its Python binding
cannot declare ports, so each skill element keeps only its `name` and its `_`-scripts (the
pre/post conditions run in BT.CPP as written); its stand-in returns SUCCESS and writes each
output port the tree connected (`{key}`) on the node's own blackboard, with a value of the
port's JSON type from `hoist nodes --format json` (true, 0.0, 0, "") — so scripts that read a
skill's output (`reached || idle >= 2`) run in BT.CPP too. Everything else — controls,
decorators, SubTree remapping and _autoremap, scripts, the blackboard — is BT.CPP's own.

A tree passes when it ticks to SUCCESS, no key of the root blackboard starts with `@` (what a
`{@key}` SubTree remapping makes BT.CPP create), and every output of a SubTree that the main
tree remaps to a root key `{key}` reached the root blackboard. Exit 0 when every tree passes,
1 otherwise (the first failure on stderr), 2 on bad arguments.
"""

import argparse
import json
import re
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET
from pathlib import Path

import behaviortreepy as bt

REPO = Path(__file__).resolve().parent.parent
GENERIC = {"Action", "Condition", "Control", "Decorator", "SubTree"}
POINTER = re.compile(r"^\{(@?[A-Za-z_][A-Za-z0-9_]*)\}$")


class TreeFailure(Exception):
    pass


def node_id(el):
    return el.get("ID", "") if el.tag in GENERIC else el.tag


def stand_in_copy(src, dst_dir, skills, outputs, seen):
    """Copy `src` (and what it includes) to dst_dir with the skills' port attributes removed;
    record each skill instance's connected outputs in `outputs[(ID, name)]`."""
    if src.resolve() in seen:
        return
    seen.add(src.resolve())
    tree = ET.parse(src)
    root = tree.getroot()
    for inc in root.findall("include"):
        included = src.parent / inc.get("path")
        stand_in_copy(included, dst_dir, skills, outputs, seen)
        # Absolute: BT.CPP resolves a relative include of a text against its own idea of the
        # working directory.
        inc.set("path", str(dst_dir / included.name))
    for bt_el in root.iter("BehaviorTree"):
        for el in bt_el.iter():
            nid = node_id(el)
            if nid not in skills:
                continue
            model = skills[nid]
            written = []
            for p in model["ports"]:
                m = POINTER.match(el.get(p["name"], ""))
                if p["direction"] != "in" and m:
                    written.append((m.group(1), p["json_type"]))
            outputs[(nid, el.get("name", nid))] = written
            for attr in list(el.attrib):
                if attr != "name" and not attr.startswith("_") and not (
                    el.tag in GENERIC and attr == "ID"
                ):
                    del el.attrib[attr]
    tree.write(dst_dir / src.name, encoding="unicode")


def writer(outputs, nid):
    def write_outputs(node):
        bb = node.config().blackboard
        for key, json_type in outputs.get((nid, node.name()), []):
            if json_type == "boolean":
                bb.set_bool(key, True)
            elif json_type == "integer":
                bb.set_int(key, 0)
            elif json_type == "number":
                bb.set_double(key, 0.0)
            else:
                bb.set_string(key, "")
        return bt.NodeStatus.SUCCESS

    return write_outputs


def main_remapped_outputs(path):
    """(SubTree ID, port, root key) of every SubTree output the main tree remaps to {key}."""
    root = ET.parse(path).getroot()
    docs = [root] + [ET.parse(path.parent / i.get("path")).getroot() for i in root.findall("include")]
    models = {}
    for d in docs:
        for tnm in d.findall("TreeNodesModel"):
            for m in tnm.findall("SubTree"):
                models[m.get("ID")] = {p.get("name") for p in m if p.tag in ("output_port", "inout_port")}
    main = root.get("main_tree_to_execute")
    found = []
    for d in docs:
        for t in d.findall("BehaviorTree"):
            if t.get("ID") != main:
                continue
            for el in t.iter("SubTree"):
                for port in models.get(el.get("ID"), ()):
                    m = POINTER.match(el.get(port, ""))
                    if m and not m.group(1).startswith("@"):
                        found.append((el.get("ID"), port, m.group(1)))
    return found


def tick_in_btcpp(path, models):
    skills = {n["id"]: n for n in models["nodes"] if n["source"] != "built-in"}
    outputs = {}
    with tempfile.TemporaryDirectory() as tmp:
        stand_in_copy(path, Path(tmp), skills, outputs, set())
        factory = bt.BehaviorTreeFactory()
        for nid, n in skills.items():
            w = writer(outputs, nid)
            if n["kind"] == "Condition":
                factory.register_simple_condition(nid, w)
            elif n["kind"] != "Action":
                raise TreeFailure(f"{nid}: no stand-in for a {n['kind']} skill")
            elif n["long_running"]:
                factory.register_simple_stateful_action(nid, w, w)
            else:
                factory.register_simple_action(nid, w)
        main = ET.parse(path).getroot().get("main_tree_to_execute")
        try:
            # From text: the binding cannot pass a path.
            factory.register_behavior_tree_from_text((Path(tmp) / path.name).read_text())
            bb = bt.Blackboard.create()
            # The scenario's planner settings, on the root blackboard as hoist writes them.
            for k, v in (("threshold_deg", 50.0), ("v_max_mm_s", 30.0), ("gamma_deg", 20.0),
                         ("push_force_max_n", 30.0), ("hand_force_max_n", 30.0),
                         ("tilt_step_deg", 5.0)):
                bb.set_double(k, v)
            bb.set_int("goal_samples", 300)
            bb.set_string("weights", "1;1;1")
            tree = factory.create_tree(main, bb)
            status = tree.tick_while_running()
        except Exception as e:  # noqa: BLE001 (BT.CPP raises RuntimeError subclasses)
            raise TreeFailure(f"BT.CPP: {e}") from e
        if status != bt.NodeStatus.SUCCESS:
            raise TreeFailure(f"ticked to {status}, not SUCCESS")
        keys = set(tree.root_blackboard().get_keys())
        at = sorted(k for k in keys if k.startswith("@"))
        if at:
            raise TreeFailure(f"BT.CPP created root keys named {at} (a {{@key}} SubTree remapping)")
        for sub, port, key in main_remapped_outputs(path):
            if key not in keys:
                raise TreeFailure(f"{sub}'s output {port} did not reach the root key {key}")
    return len(outputs)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--hoist", default=str(REPO / "target/debug/hoist"))
    ap.add_argument("trees", nargs="*", type=Path)
    args = ap.parse_args()
    trees = args.trees or sorted((REPO / "trees").glob("*.xml"))
    out = subprocess.run([args.hoist, "nodes", "--format", "json"], capture_output=True, text=True)
    if out.returncode != 0:
        print(f"hoist nodes: {out.stderr}", file=sys.stderr)
        return 2
    models = json.loads(out.stdout)
    for t in trees:
        try:
            n = tick_in_btcpp(t, models)
        except TreeFailure as e:
            print(f"FAILED {t}: {e}", file=sys.stderr)
            return 1
        print(f"ok {t.name}: SUCCESS in BT.CPP (behaviortreepy {bt.__version__}), {n} skill stand-ins")
    return 0


if __name__ == "__main__":
    sys.exit(main())
