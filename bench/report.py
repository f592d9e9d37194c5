#!/usr/bin/env python3
"""Writes the "Graphs and counting" section of docs/PERFORMANCE.md from graph_bench's JSON.

usage: report.py GRAPH_BENCH_JSON CLI_TIMES PERFORMANCE_MD

Only the text between the section's markers is replaced; other sections (mesh import, best
plans) are kept as they are. Ratios compare generators measured in the same process.
"""
import json
import platform
import re
import sys
from collections import OrderedDict

BEGIN = "<!-- graph-bench:begin (bench/run writes this section) -->"
END = "<!-- graph-bench:end -->"


def machine(context):
    cpu = ""
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return "{} ({} cores at {:.1f} GHz), {}; load average at start {}".format(
        cpu or platform.processor(), context.get("num_cpus"), context.get("mhz_per_cpu", 0) / 1000.0,
        platform.platform(), ", ".join("{:.1f}".format(x) for x in context.get("load_avg", [])))


def fmt_ms(x):
    if x is None:
        return ""
    if x >= 100:
        return "{:,.0f} ms".format(x)
    if x >= 1:
        return "{:.1f} ms".format(x)
    return "{:.3f} ms".format(x)


def fmt_int(x):
    return "{:,}".format(int(round(x))) if x is not None else ""


def ratio(a, b):
    if a is None or b is None or b == 0:
        return ""
    return "{:.1f}×".format(a / b)


def main():
    data = json.load(open(sys.argv[1]))
    cli = [line.split() for line in open(sys.argv[2]) if line.strip()]
    target = sys.argv[3]
    runs = {}
    for b in data["benchmarks"]:
        name = b["name"].replace("/process_time", "").replace("/real_time", "")
        ms = b["real_time"] if b.get("time_unit") == "ms" else b["real_time"] / 1e6
        runs[name] = dict(b, ms=ms)

    def get(name, key="ms"):
        r = runs.get(name)
        return None if r is None else r.get(key)

    def size_cells(f):  # nodes, hyperarcs, time, time per hyperarc of one run
        arcs = get(f, "hyperarcs")
        per = get(f) * 1e6 / arcs if arcs else None
        return [fmt_int(get(f, "nodes")), fmt_int(arcs), fmt_ms(get(f)), "{:.0f} ns".format(per) if per else ""]

    products = OrderedDict()
    for name in runs:
        parts = name.split("/")
        if parts[0] in ("Count", "Build"):
            products.setdefault(parts[1], None)

    out = [BEGIN, "## Graphs and counting", ""]
    out.append("Written by `bench/run` on {} ({}): {}. Release build; wall-clock times (the machine may be "
               "shared, so take them as upper bounds). `fast` is the default split generator, `connected` the "
               "previous one (connected growth, complement tested) and `naive` the plain subset loop, measured "
               "in the same process: the ratios are theirs over `fast`.".format(
                   data["context"].get("date", ""), data["context"].get("host_name", ""), machine(data["context"])))
    out.append("")
    if cli:
        secs = sorted(float(c[0]) for c in cli)
        out.append("`aoplan count` on the complete 16-part product (65,535 nodes, 21,457,825 hyperarcs, counted "
                   "without storing a hyperarc): best of {} runs {:.2f} s wall-clock, peak resident {:.0f} MB "
                   "(the process, model loading and the memory estimate included).".format(
                       len(secs), secs[0], min(float(c[1]) for c in cli) / 1024.0))
        out.append("")
    out.append("### Counting (`aoplan count`: one pass, no hyperarc list)")
    out.append("")
    out.append("| product | nodes | hyperarcs | fast | per hyperarc | connected | ratio | naive | ratio | peak MB |")
    out.append("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for p in products:
        f = "Count/{}/fast".format(p)
        if f not in runs:
            continue
        c, n = "Count/{}/connected".format(p), "Count/{}/naive".format(p)
        cells = [p] + size_cells(f) + [fmt_ms(get(c)), ratio(get(c), get(f)), fmt_ms(get(n)), ratio(get(n), get(f)),
                                       "{:.0f}".format(get(f, "peak_MB") or 0)]
        out.append("| " + " | ".join(cells) + " |")
    out.append("")
    out.append("### Building the whole graph (`AndOrGraph::expand_all`, then `TreeCounter`)")
    out.append("")
    out.append("| product | nodes | hyperarcs | fast | per hyperarc | connected | ratio | vs counting |")
    out.append("|---|---:|---:|---:|---:|---:|---:|---:|")
    for p in products:
        f = "Build/{}/fast".format(p)
        if f not in runs:
            continue
        c = "Build/{}/connected".format(p)
        cells = [p] + size_cells(f) + [fmt_ms(get(c)), ratio(get(c), get(f)), ratio(get(f), get("Count/{}/fast".format(p)))]
        out.append("| " + " | ".join(cells) + " |")
    out.append("")
    out.append("Peak memory is the process's maximum resident set so far (it only grows through the run), so it "
               "is meaningful for the largest product of a family. The counting pass keeps about 64 bytes a node; "
               "the materialised graph about 160 bytes a node and 12 a hyperarc.")
    out.append("")
    out.append("Notes. The complete product is the connected growth's best case (every connected set holding the "
               "lowest part has a connected complement), so there the two generators tie; chains with the lowest "
               "part in the middle, stars and sparse products are where it pays (`random60`: 1,000×). Products "
               "of 65 to 256 parts use four-word sets, larger ones the allocating PartSet. On a long chain each "
               "step of the fast search runs a breadth-first search along the chain, so its cost per hyperarc "
               "grows with the length (`chain100`, `chain200`). The layered products block only along -z, so their graphs equal the "
               "grids'. Counting and graph building run on one thread (`--threads` is not implemented).")
    out.append("")
    stream = [n for n in runs if n.startswith("Stream/")]
    if stream:
        out.append("### Streaming full plans (`TreeEnumerator`, first 20,000 plans)")
        out.append("")
        out.append("| product | time | plans per second |")
        out.append("|---|---:|---:|")
        for n in stream:
            out.append("| {} | {} | {} |".format(n.split("/")[1], fmt_ms(get(n)), fmt_int(get(n, "plans_per_s"))))
        out.append("")
    repair = OrderedDict()
    for n in runs:
        if n.startswith("Repair/"):
            repair.setdefault(n.split("/")[1], None)
    if repair:
        out.append("### Repair queries (replace p1; `ReplacePart`, `RepairRanker` with the time criterion)")
        out.append("")
        out.append("| product | count | first plan | best plan | stream 5,000 plans | plans per second |")
        out.append("|---|---:|---:|---:|---:|---:|")
        for p in repair:
            out.append("| {} | {} | {} | {} | {} | {} |".format(
                p, fmt_ms(get("Repair/{}/count".format(p))), fmt_ms(get("Repair/{}/first".format(p))),
                fmt_ms(get("Repair/{}/best".format(p))), fmt_ms(get("Repair/{}/stream".format(p))),
                fmt_int(get("Repair/{}/stream".format(p), "plans_per_s"))))
        out.append("")
    out.append(END)
    section = "\n".join(out)

    try:
        text = open(target).read()
    except OSError:
        text = "# Performance\n"
    if BEGIN in text and END in text:
        text = re.sub(re.escape(BEGIN) + ".*?" + re.escape(END), lambda _: section, text, flags=re.S)
    else:
        text = text.rstrip("\n") + "\n\n" + section + "\n"
    open(target, "w").write(text)


if __name__ == "__main__":
    main()
