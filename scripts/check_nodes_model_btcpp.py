#!/usr/bin/env python3
"""Check `hoist nodes` against BehaviorTree.CPP itself (the library inside the PyPI package
`behaviortreepy`), with plugins loaded.

    cargo build && cargo test --test tests plugins      # builds hoist and the plugins
    python3 scripts/check_nodes_model_btcpp.py \
        --plugin target/plugin-tests/debug/libhoist_example_skills.so

1. `--format groot`: the <TreeNodesModel> is written the way BT.CPP's writeTreeNodesModelXML
   writes one (element per kind with an ID; input_port/output_port/inout_port with name, type,
   default and the description as text; <MetadataFields> with one <Metadata key="value"/> per
   entry), and it says the same as `--format json` for every node.
2. BT.CPP loads it: a document made of that <TreeNodesModel> and a <BehaviorTree> that uses
   every node ID BT.CPP does not know (the skills and plugin nodes; decorators with a child)
   is refused by a bare BT.CPP factory ("Node not recognized" — the check has teeth), and
   accepted by `registerBehaviorTreeFromText` once those IDs are registered with their kinds
   (Python stand-ins); the tree is then created and ticked to SUCCESS.
3. `--format yaml-schema`: every shipped YAML tree, and every XML tree in trees/ (and the
   example plugin's, when it is loaded) converted with `hoist convert`, validates against the
   schema (python `jsonschema`, PyYAML), and trees with an unknown attribute, a missing
   required port, children under a leaf or an unknown node ID do not.

Exit 0 when everything holds; otherwise the first failure and exit 1.
"""

import argparse
import json
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import behaviortreepy as bt

REPO = Path(__file__).resolve().parent.parent
KINDS = {"Action", "Condition", "Control", "Decorator", "SubTree"}
PORT_TAGS = {"input_port": "in", "output_port": "out", "inout_port": "inout"}


class CheckError(Exception):
    pass


def hoist_nodes(hoist, plugins, fmt):
    cmd = [hoist, "nodes", "--format", fmt]
    for p in plugins:
        cmd += ["--plugin", p]
    out = subprocess.run(cmd, cwd=REPO, capture_output=True, text=True)
    if out.returncode != 0:
        raise CheckError(f"{' '.join(cmd)} exited {out.returncode}: {out.stderr}")
    return out.stdout


def groot_models(xml_text):
    """The <TreeNodesModel> as {id: node}, checking its shape on the way."""
    root = ET.fromstring(xml_text)
    if root.tag != "root" or root.get("BTCPP_format") != "4":
        raise CheckError('the document is not <root BTCPP_format="4">')
    models = root.findall("TreeNodesModel")
    if len(models) != 1 or len(root) != 1:
        raise CheckError("expected exactly one <TreeNodesModel> under <root>")
    nodes = {}
    for el in models[0]:
        if el.tag not in KINDS:
            raise CheckError(f"<{el.tag}> is not a node kind BT.CPP writes")
        nid = el.get("ID")
        if not nid or set(el.attrib) != {"ID"}:
            raise CheckError(f"<{el.tag}> needs exactly the attribute ID, has {el.attrib}")
        node = {"kind": el.tag, "ports": [], "metadata": {}}
        for child in el:
            if child.tag in PORT_TAGS:
                if not set(child.attrib) <= {"name", "type", "default"} or "name" not in child.attrib:
                    raise CheckError(f"{nid}: port attributes {child.attrib}")
                node["ports"].append({
                    "name": child.get("name"),
                    "direction": PORT_TAGS[child.tag],
                    "type": child.get("type"),
                    "default": child.get("default"),
                    "description": child.text or "",
                })
            elif child.tag == "MetadataFields":
                for md in child:
                    if md.tag != "Metadata" or len(md.attrib) != 1:
                        raise CheckError(f"{nid}: <MetadataFields> holds one attribute per <Metadata>")
                    node["metadata"].update(md.attrib)
            else:
                raise CheckError(f"{nid}: unexpected <{child.tag}>")
        nodes[nid] = node
    return nodes


def check_groot_matches_json(groot, models):
    ids = [n["id"] for n in models["nodes"]]
    if sorted(groot) != sorted(ids):
        raise CheckError(f"groot and json list different nodes: {sorted(set(groot) ^ set(ids))}")
    for n in models["nodes"]:
        g = groot[n["id"]]
        if g["kind"] != n["kind"]:
            raise CheckError(f"{n['id']}: kind {g['kind']} vs {n['kind']}")
        want = [{k: p[k] for k in ("name", "direction", "type", "default", "description")}
                for p in n["ports"]]
        if g["ports"] != want:
            raise CheckError(f"{n['id']}: ports differ:\n{g['ports']}\n{want}")
        if g["metadata"].get("description", "") != n["description"]:
            raise CheckError(f"{n['id']}: description differs")
        if g["metadata"].get("long_running") != str(n["long_running"]).lower():
            raise CheckError(f"{n['id']}: long_running differs")


def tree_using(models, xml_text):
    """Our TreeNodesModel plus a tree that uses every node that is not an engine built-in."""
    foreign = [n for n in models["nodes"] if n["source"] != "built-in"]
    if not foreign:
        raise CheckError("no skill or plugin nodes registered: pass --plugin")
    body = []
    for n in foreign:
        if n["kind"] == "Decorator":
            body.append(f'<{n["id"]}><AlwaysSuccess/></{n["id"]}>')
        elif n["kind"] in ("Action", "Condition"):
            body.append(f'<{n["id"]}/>')
        else:
            raise CheckError(f"{n['id']}: no Python stand-in for a {n['kind']} node")
    model = xml_text[xml_text.index("<TreeNodesModel>"):xml_text.index("</root>")]
    doc = ('<root BTCPP_format="4" main_tree_to_execute="UsesPluginNodes">\n'
           f'<BehaviorTree ID="UsesPluginNodes"><Sequence>{"".join(body)}</Sequence>'
           f'</BehaviorTree>\n{model}</root>\n')
    return foreign, doc


def check_btcpp_loads(models, xml_text):
    foreign, doc = tree_using(models, xml_text)
    bare = bt.BehaviorTreeFactory()
    try:
        bare.register_behavior_tree_from_text(doc)
    except Exception as e:  # noqa: BLE001 (BT.CPP raises RuntimeError subclasses)
        if "Node not recognized" not in str(e):
            raise CheckError(f"a bare factory refused the document for another reason: {e}")
    else:
        raise CheckError("a factory without the plugin nodes accepted a tree using them")

    factory = bt.BehaviorTreeFactory()
    ok = bt.NodeStatus.SUCCESS
    for n in foreign:
        if n["kind"] == "Decorator":
            factory.register_simple_decorator(n["id"], lambda status, node: status)
        elif n["kind"] == "Condition":
            factory.register_simple_condition(n["id"], lambda node: ok)
        elif n["long_running"]:
            factory.register_simple_stateful_action(n["id"], lambda node: ok, lambda node: ok)
        else:
            factory.register_simple_action(n["id"], lambda node: ok)
    factory.register_behavior_tree_from_text(doc)
    tree = factory.create_tree("UsesPluginNodes")
    status = tree.tick_while_running() if hasattr(tree, "tick_while_running") else tree.tick_once()
    if status != ok:
        raise CheckError(f"the tree of stand-ins returned {status}")
    return [n["id"] for n in foreign]


def check_yaml_schema(hoist, plugins, schema):
    import jsonschema  # noqa: PLC0415 (only this part needs it)
    import yaml  # noqa: PLC0415

    jsonschema.Draft202012Validator.check_schema(schema)
    validator = jsonschema.Draft202012Validator(schema)
    trees = {}
    for f in sorted((REPO / "trees").glob("*.yaml")):
        trees[str(f.relative_to(REPO))] = f.read_text()
    # XML trees too, through `hoist convert`; the example plugin's when it is loaded (they use
    # its nodes).
    xml_trees = sorted((REPO / "trees").glob("*.xml"))
    if any("hoist_example_skills" in Path(p).name for p in plugins):
        xml_trees += sorted(REPO.glob("skills/examples/example_skills/trees/*.xml"))
    for f in xml_trees:
        out = subprocess.run([hoist, "convert", str(f), "--to", "yaml"], cwd=REPO,
                             capture_output=True, text=True)
        if out.returncode != 0:
            raise CheckError(f"hoist convert {f}: {out.stderr}")
        trees[f"{f.relative_to(REPO)} (converted)"] = out.stdout
    if not trees:
        raise CheckError("no trees to check")
    for name, text in trees.items():
        # hoist reads scalars as written; PyYAML's types are what an editor sees too.
        errors = list(validator.iter_errors(yaml.safe_load(text)))
        if errors:
            raise CheckError(f"{name}: {errors[0].message}")
    bad = {
        "an unknown attribute": {"trees": {"T": {"Sleep": {"msec": 10, "sec": 1}}}},
        "a missing required port": {"trees": {"T": {"Sleep": {"name": "nap"}}}},
        "a bare node with a required port": {"trees": {"T": "Sleep"}},
        "children under a leaf": {"trees": {"T": {"AlwaysSuccess": ["AlwaysFailure"]}}},
        "an unknown node ID": {"trees": {"T": {"Sequense": ["AlwaysSuccess"]}}},
        "a list for a bool port": {"trees": {"T": {"SubTree": {"ID": "X", "_autoremap": []}}}},
    }
    for what, tree in bad.items():
        if validator.is_valid(tree):
            raise CheckError(f"the schema accepts {what}")
    return list(trees)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--hoist", default=str(REPO / "target/debug/hoist"))
    ap.add_argument("--plugin", action="append", default=[],
                    help="plugin library to load (repeatable)")
    args = ap.parse_args()
    try:
        xml_text = hoist_nodes(args.hoist, args.plugin, "groot")
        models = json.loads(hoist_nodes(args.hoist, args.plugin, "json"))
        groot = groot_models(xml_text)
        check_groot_matches_json(groot, models)
        print(f"groot: {len(groot)} node models in BT.CPP's layout, same content as --format json")
        ids = check_btcpp_loads(models, xml_text)
        print(f"BT.CPP (behaviortreepy {bt.__version__}): refused without them, loaded and ticked "
              f"a tree using {', '.join(ids)} with the model")
        schema = json.loads(hoist_nodes(args.hoist, args.plugin, "yaml-schema"))
        files = check_yaml_schema(args.hoist, args.plugin, schema)
        print(f"yaml-schema: {', '.join(files)} valid; six kinds of bad trees rejected")
    except CheckError as e:
        print(f"FAILED: {e}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
