#!/usr/bin/python3
"""The shape of a product's AND/OR graph, as it bears on counting it on two threads
(docs/PERFORMANCE.md, "Threads: the graph's shape and a division by a part").

Reads the graph that `aoplan graph MODEL --format json` writes and prints:
1. its nodes and hyperarcs by the size of the node;
2. its longest chain: the nodes from the whole product down to a single part, each counted only
   once its children are, that no division of the work among threads can shorten. Measured in
   nodes and in work (a node's hyperarcs plus one), against the work of the whole graph;
3. for the parts whose nodes hold about half of the hyperarcs, a division of the work by that
   part: the nodes that hold it for one thread, the others (whose children lack it too) for the
   other, and how many of the second thread's nodes the first one needs.

Usage: bench/graph_shape.py GRAPH.json [--parts K (the divisions shown, 5)]"""
import argparse
import collections
import json


def main():
    args = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    args.add_argument("graph")
    args.add_argument("--parts", type=int, default=5)
    a = args.parse_args()
    with open(a.graph, encoding="utf-8") as f:
        g = json.load(f)
    parts = {n["id"]: frozenset(n["parts"]) for n in g["nodes"]}
    arcs = g["hyperarcs"]
    tasks = collections.defaultdict(list)  # parent -> [children]
    for arc in arcs:
        tasks[arc["parent"]].append(arc["children"])

    by_size = collections.Counter(len(p) for p in parts.values())
    arcs_by_size = collections.Counter(len(parts[arc["parent"]]) for arc in arcs)
    print(f"{len(parts)} nodes, {len(arcs)} hyperarcs ({len(arcs) / len(parts):.1f} a node)")
    print("size  nodes  hyperarcs")
    for size in sorted(by_size):
        print(f"{size:4}  {by_size[size]:5}  {arcs_by_size[size]:9}")

    # Children are strictly smaller than their parents, so by increasing size is bottom-up.
    depth, work = {}, {}
    for node in sorted(parts, key=lambda n: len(parts[n])):
        children = [c for pair in tasks[node] for c in pair]
        depth[node] = 1 + max((depth[c] for c in children), default=0)
        work[node] = 1 + len(tasks[node]) + max((work[c] for c in children), default=0)
    root = max(parts, key=lambda n: len(parts[n]))
    total = len(parts) + len(arcs)
    print(f"longest chain: {depth[root]} nodes, {work[root]} of {total} units of work "
          f"({100 * work[root] / total:.1f} %)")

    rows = []
    for part in parts[root]:
        holding = [n for n in parts if part in parts[n]]
        share = sum(len(tasks[n]) for n in holding) / len(arcs)
        needed = {c for n in holding for pair in tasks[n] for c in pair
                  if part not in parts[c] and len(parts[c]) > 1}
        rows.append((abs(share - 0.5), part, len(holding), share, len(needed)))
    print("division by a part: the nodes holding it (their share of the hyperarcs), "
          "and the other thread's nodes (of more than one part) they need")
    for _, part, holding, share, needed in sorted(rows)[:a.parts]:
        print(f"  {part}: {holding} nodes ({100 * share:.0f} % of the hyperarcs), "
              f"{needed} of the other's nodes needed ({100 * needed / len(parts):.1f} % of all)")


if __name__ == "__main__":
    main()
