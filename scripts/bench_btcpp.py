#!/usr/bin/env python3
"""BehaviorTree.CPP (through PyPI's behaviortreepy) and hoist side by side, in one run, on the
engine benchmark trees: ticks and load + validate + build.

    pip install behaviortreepy==0.1.4
    cargo build --release --bin hoist
    python3 scripts/bench_btcpp.py [--hoist target/release/hoist] [--rounds 5] [--markdown]

For each tree in engine/benches/trees/ the two engines are measured in alternation, `--rounds`
times; each figure is the best round (the machine is shared: the minimum is the least disturbed
measurement). BT.CPP ticks with `tickOnce` from Python (the call costs well under a microsecond,
measured on a one-node tree and reported as `python_call_ns`; it is not subtracted) and loads
with `create_tree_from_text`; hoist with `hoist bench tick` and `hoist bench load`, which time
`Tree::tick_once` and `TreeFiles::from_text` + `TreeBuilder::build` in-process. Prints JSON (or
a Markdown table with `--markdown`) with the date and the machine.
"""

import argparse
import datetime
import json
import os
import pathlib
import platform
import subprocess
import time

import behaviortreepy as bt

ROOT = pathlib.Path(__file__).resolve().parent.parent
TREES = ROOT / "engine" / "benches" / "trees"
ONE_NODE = '<root BTCPP_format="4"><BehaviorTree ID="T"><AlwaysSuccess/></BehaviorTree></root>'


def btcpp_ns_per_tick(tree, ticks):
    for _ in range(min(ticks, 500)):
        tree.tick_once()
    t0 = time.perf_counter_ns()
    for _ in range(ticks):
        tree.tick_once()
    return (time.perf_counter_ns() - t0) / ticks


def btcpp_ms_per_load(xml, reps):
    bt.BehaviorTreeFactory().create_tree_from_text(xml)
    t0 = time.perf_counter_ns()
    for _ in range(reps):
        bt.BehaviorTreeFactory().create_tree_from_text(xml)
    return (time.perf_counter_ns() - t0) / reps / 1e6


def hoist_json(hoist, *args):
    res = subprocess.run([hoist, "bench", *map(str, args)], check=True, capture_output=True,
                         text=True)
    return json.loads(res.stdout)


def machine():
    model = ""
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                model = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return {
        "cpu": model or platform.processor(),
        "cores": os.cpu_count(),
        "load_average": os.getloadavg()[0] if hasattr(os, "getloadavg") else None,
    }


def measure(hoist, rounds):
    out = {
        "date": datetime.date.today().isoformat(),
        "machine": machine(),
        "behaviortreepy": bt.__version__,
        "python_call_ns": btcpp_ns_per_tick(
            bt.BehaviorTreeFactory().create_tree_from_text(ONE_NODE), 100_000),
        "trees": {},
    }
    for path in sorted(TREES.glob("*.xml")):
        xml = path.read_text()
        tree = bt.BehaviorTreeFactory().create_tree_from_text(xml)
        bt_tick, bt_load, h_tick, h_load, nodes = [], [], [], [], 0
        for _ in range(rounds):
            bt_tick.append(btcpp_ns_per_tick(tree, 2_000))
            h = hoist_json(hoist, "tick", path, "--ticks", 20_000)
            h_tick.append(h["ns_per_tick"])
            nodes = h["nodes"]
            bt_load.append(btcpp_ms_per_load(xml, 10))
            h_load.append(hoist_json(hoist, "load", path, "--reps", 50)["ms_per_load"])
        out["trees"][path.stem] = {
            "nodes": nodes,
            "btcpp_tick_us": min(bt_tick) / 1e3,
            "hoist_tick_us": min(h_tick) / 1e3,
            "tick_ratio": min(bt_tick) / min(h_tick),
            "btcpp_load_ms": min(bt_load),
            "hoist_load_ms": min(h_load),
            "load_ratio": min(bt_load) / min(h_load),
        }
    return out


def markdown(r):
    m = r["machine"]
    lines = [
        f"Measured {r['date']} on {m['cpu']} ({m['cores']} cores, load average "
        f"{m['load_average']:.1f}), behaviortreepy {r['behaviortreepy']}, best of the rounds.",
        "",
        "| tree | nodes | BT.CPP tick | hoist tick | ratio | BT.CPP load + build | "
        "hoist load + validate + build | ratio |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for name, t in r["trees"].items():
        lines.append(
            f"| `{name}.xml` | {t['nodes']} | {t['btcpp_tick_us']:.0f} µs | "
            f"{t['hoist_tick_us']:.1f} µs | {t['tick_ratio']:.1f}× | {t['btcpp_load_ms']:.2f} ms | "
            f"{t['hoist_load_ms']:.2f} ms | {t['load_ratio']:.1f}× |")
    return "\n".join(lines)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--hoist", default=str(ROOT / "target" / "release" / "hoist"),
                    help="a release build of hoist (default: target/release/hoist)")
    ap.add_argument("--rounds", type=int, default=5)
    ap.add_argument("--markdown", action="store_true", help="print a Markdown table")
    args = ap.parse_args()
    r = measure(args.hoist, args.rounds)
    print(markdown(r) if args.markdown else json.dumps(r, indent=2))


if __name__ == "__main__":
    main()
