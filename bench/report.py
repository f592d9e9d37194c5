#!/usr/bin/env python3
"""Writes the "Graphs and counting" section of docs/PERFORMANCE.md from graph_bench's JSON.

usage: report.py GRAPH_BENCH_JSON CLI_TIMES PERFORMANCE_MD [--before OLD.json... --after NEW.json...]

Only the text between the section's markers is replaced; other sections (mesh import, best
plans) are kept as they are. Ratios compare generators measured in the same process. With
--before and --after (bench/run with BEFORE=DIR), a "Before and after" table compares the runs of
an older build with the new one's, benchmark by benchmark (best of each side's runs);
$BEFORE_LABEL names the older build.
"""
import json
import math
import os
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
    r = a / b
    return "{:,.0f}×".format(r) if r >= 100 else "{:.1f}×".format(r)


def median(xs):
    xs = sorted(xs)
    if not xs:
        return None
    k = len(xs) // 2
    return xs[k] if len(xs) % 2 else (xs[k - 1] + xs[k]) / 2


def fmt_big(x):
    """A count: in full up to a billion, else as a power of ten."""
    if x is None:
        return ""
    if x < 1e9:
        return fmt_int(x)
    e = len(str(int(x))) - 1
    return "{:.1f}·10^{}".format(x / 10 ** e, e)


def repair_parts(runs):
    """{product: [part, ...]} of the RepairPart/product/pK/query runs, in run order."""
    out = OrderedDict()
    for n in runs:
        if n.startswith("RepairPart/"):
            _, product, part, _ = n.split("/")
            parts = out.setdefault(product, [])
            if part not in parts:
                parts.append(part)
    return out


def query_cells(runs, get, product, parts, query, key="ms"):
    """median and max over the parts, and how many parts were not measured (errors)."""
    values, skipped = [], 0
    for part in parts:
        r = runs.get("RepairPart/{}/{}/{}".format(product, part, query))
        if r is None:
            continue
        if r.get("error_occurred"):
            skipped += 1
        elif r.get(key) is not None:
            values.append(r[key])
    return median(values), (max(values) if values else None), skipped, len(values)


def med_max(runs, get, product, parts, query):
    med, top, skipped, measured = query_cells(runs, get, product, parts, query)
    if measured == 0:
        return "not measured" if skipped else ""
    cell = fmt_ms(med) if measured == 1 else "{} / {}".format(fmt_ms(med), fmt_ms(top))
    if skipped:
        cell += " ({} of {} not measured)".format(skipped, skipped + measured)
    return cell


def counter_range(runs, product, parts, query, key):
    xs = [runs["RepairPart/{}/{}/{}".format(product, p, query)].get(key) for p in parts
          if "RepairPart/{}/{}/{}".format(product, p, query) in runs]
    xs = [x for x in xs if x is not None]
    if not xs:
        return ""
    lo, hi = min(xs), max(xs)
    return fmt_big(lo) if lo == hi else "{} – {}".format(fmt_big(lo), fmt_big(hi))


def repair_row(runs, get, product, parts, label=None):
    plans = median([runs["RepairPart/{}/{}/stream".format(product, p)].get("plans_per_s") or 0 for p in parts
                    if "RepairPart/{}/{}/stream".format(product, p) in runs])
    cells = [label or product, " ".join(parts), counter_range(runs, product, parts, "disassembly", "disassembly_trees"),
             med_max(runs, get, product, parts, "disassembly"), med_max(runs, get, product, parts, "count"),
             med_max(runs, get, product, parts, "first"), med_max(runs, get, product, parts, "best"),
             fmt_int(plans) if plans else ""]
    return "| " + " | ".join(cells) + " |"


REPAIR_HEADER = ["| {} | faulty parts | disassembly trees | counting them | repair count | first plan | best plan "
                 "| plans per second |", "|---|---|---:|---:|---:|---:|---:|---:|"]


def repair_part_section(runs, get, products, ikea):
    by_product = repair_parts(runs)
    rows = [p for p in by_product if not p.startswith("ikea-")]
    if not rows:
        return []
    out = ["### Repair queries, several faulty parts (`RepairPart`)", ""]
    out.append("Each faulty part repaired from scratch (a new `ReplacePart` each time): *counting them* counts the "
               "disassembly trees alone (one `TreeCounter` pass), *repair count* is `ReplacePart::count` (exact "
               "counts of plans and sequences), *first plan* `next_plan`, *best plan* the first plan of "
               "`RepairRanker` under the time criterion, *plans per second* `next_plan` streaming the first 5,000 "
               "(median over the parts). The parts are chosen deterministically: up to five (three for chains and "
               "stars) parts that have a repair plan, from p0, p1 and the parts a quarter, half and three quarters "
               "along and the last, then the others in index order (most parts of the sparse products cannot be "
               "freed at all). Times are median / max over the parts, wall-clock. `ReplacePart::count` follows the "
               "disassembly one task at a time, merging the disassemblies that reach the same state, and counts "
               "the reassembly of each distinct bench once (the counting pass over its pieces, the benches shared out "
               "over 2 threads); a count still "
               "running after 30 s is stopped (*not measured*). It is not run on the long chains: their benches are "
               "every way of cutting each side of the faulty part into runs (2^98 for an end of the 100-part chain).")
    out.append("")
    out += [REPAIR_HEADER[0].format("product"), REPAIR_HEADER[1]]
    for p in rows:
        out.append(repair_row(runs, get, p, by_product[p]))
    out.append("")
    if "random40" in by_product:
        parts = by_product["random40"]
        best = query_cells(runs, get, "random40", parts, "best")
        best_cpu = query_cells(runs, get, "random40", parts, "best", "cpu_ms")
        count = query_cells(runs, get, "random40", parts, "count")
        dis = query_cells(runs, get, "random40", parts, "disassembly")
        dis_cpu = query_cells(runs, get, "random40", parts, "disassembly", "cpu_ms")
        count_cpu = query_cells(runs, get, "random40", parts, "count", "cpu_ms")
        # Judged on CPU time: the machine may be shared, which stretches wall-clock times.
        met_best = best_cpu[1] is not None and best_cpu[1] < 10
        met_count = count_cpu[1] is not None and count[2] == 0 and count_cpu[1] < 10
        text = ["Target of the issue, random sparse products of 40 parts: a repair count and a best plan in under "
                "10 ms each."]
        if best[3]:
            text.append("Best plan: median {} wall-clock ({} CPU), max {} ({} CPU) over {} faulty parts: {}.".format(
                fmt_ms(best[0]), fmt_ms(best_cpu[0]), fmt_ms(best[1]), fmt_ms(best_cpu[1]), best[3],
                "met" if met_best else "not met"))
        if count[2]:
            text.append("Repair count: over 30 s for {} of {} parts, whose disassembly trees number {} (counting "
                        "those trees alone takes median {} wall-clock, {} CPU); not met.".format(
                            count[2], count[2] + count[3], counter_range(runs, "random40", parts, "disassembly",
                                                                        "disassembly_trees"),
                            fmt_ms(dis[0]), fmt_ms(dis_cpu[0])))
        if count[3]:
            text.append("Repair count: median {} wall-clock ({} CPU), max {} ({} CPU): {}.".format(
                fmt_ms(count[0]), fmt_ms(count_cpu[0]), fmt_ms(count[1]), fmt_ms(count_cpu[1]),
                "met" if met_count else "not met"))
        text.append("(Met or not is judged on the CPU time of the slowest part.)")
        out.append(" ".join(text))
        out.append("")
    return out


def ikea_section(runs, get, ikea):
    if not ikea:
        return []
    by_product = repair_parts(runs)
    out = ["### IKEA pieces", ""]
    out.append("Pieces of `../shared/data/ikea` (or `$AOPLAN_IKEA_DIR`) with a full disassembly along the axes, imported "
               "when the benchmark starts as `aoplan import-meshes DIR` imports them (default tolerance, six "
               "directions), then counted, built and repaired like the generated products (assembly mode; the trees "
               "equal the disassembly counts of [IMPORT.md](IMPORT.md)). Without the data the rows are left out.")
    out.append("")
    out.append("| piece | parts | nodes | hyperarcs | trees | count | per hyperarc | naive | ratio | build |")
    out.append("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for p in ikea:
        f = "Count/{}/fast".format(p)
        if f not in runs or get(f) is None:
            continue
        arcs = get(f, "hyperarcs")
        per = get(f) * 1e6 / arcs if arcs else None
        n = "Count/{}/naive".format(p)
        out.append("| " + " | ".join([p[len("ikea-"):].replace("-", "/", 1), fmt_int(get(f, "parts")), fmt_int(get(f, "nodes")),
                                      fmt_int(arcs), fmt_big(get(f, "trees")), fmt_ms(get(f)),
                                      "{:.0f} ns".format(per) if per else "", fmt_ms(get(n)), ratio(get(n), get(f)),
                                      fmt_ms(get("Build/{}/fast".format(p)))]) + " |")
    out.append("")
    rows = [p for p in ikea if p in by_product]
    if rows:
        out.append("Repairs (as in the table above: median / max over the faulty parts):")
        out.append("")
        out += [REPAIR_HEADER[0].format("piece"), REPAIR_HEADER[1]]
        for p in rows:
            out.append(repair_row(runs, get, p, by_product[p], p[len("ikea-"):].replace("-", "/", 1)))
        out.append("")
    return out


def paper_section(runs, get):
    products = OrderedDict()
    for n in runs:
        if n.startswith("Paper/"):
            products.setdefault(n.split("/")[1], None)
    if not products:
        return []
    out = ["### Against the paper's SOLVE-ASSEMBLY, transcribed literally", ""]
    out.append("`bench/paper_solve_assembly.cpp` transcribes figures 4 and 5 of the paper: SOLVE-ASSEMBLY returns the list "
               "of every solution tree of a node, with no memoisation (a subassembly is solved again each time it is "
               "reached), the tasks of a node found by the plain subset loop and judged by `Feasibility`, lists "
               "joined by UNION and combined by MULTIPLY (`tests/paper_solve_assembly_test.cpp` checks it against "
               "DESIGN §8 and tree for tree against `TreeEnumerator`). Each run checks that it finds exactly the "
               "engine's number of trees (the benchmark stops otherwise). Against it, in the same process: "
               "`count_full_graph` (what `aoplan count` does), the whole graph built and counted (`AndOrGraph`, "
               "`TreeCounter`), and every tree enumerated by `TreeEnumerator` (the engine's SOLVE-ASSEMBLY, lazy). "
               "Times here are CPU times (the machine may be shared; wall-clock stretches with its load), and the "
               "ratios are the paper's CPU time over the engine's. The random products are `random_sparse` with the "
               "first seed from n whose product has 100 to 100,000 trees (`randomNsS`: n parts, seed S). The "
               "paper's lists grow with the trees of every subassembly solved: the complete 9-part product "
               "(2,027,025 trees, 7 million calls) took 27 s wall-clock (16 s CPU) and 3.8 GB in a trial run on this machine (2026-12-12), so it is left "
               "out.")
    out.append("")
    out.append("| product | trees | SOLVE-ASSEMBLY calls | paper | count | ratio | build + count | ratio "
               "| enumerate | ratio |")
    out.append("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for p in products:
        paper = "Paper/{}/paper".format(p)
        if get(paper) is None:
            continue
        c, b, e = ("Paper/{}/{}".format(p, k) for k in ("count", "build", "enumerate"))
        t = lambda name: get(name, "cpu_ms")  # noqa: E731
        out.append("| " + " | ".join([p, fmt_int(get(paper, "trees")), fmt_int(get(paper, "calls")), fmt_ms(t(paper)),
                                      fmt_ms(t(c)), ratio(t(paper), t(c)), fmt_ms(t(b)), ratio(t(paper), t(b)),
                                      fmt_ms(t(e)), ratio(t(paper), t(e))]) + " |")
    out.append("")
    return out


def threads_section(runs, get):
    rows = OrderedDict()
    for n in runs:
        parts = n.split("/")
        if parts[0] == "Threads":
            rows.setdefault((parts[1], parts[2].split("-")[0]), None)
    if not rows:
        return []
    out = ["### Threads (`--threads`; the same counts for any number)", ""]
    out.append("Counting the whole graph (`count_full_graph`) on 1 and 2 threads, in the same process. CPU is "
               "the process's CPU time (all threads); the speed-up is wall clock, 1 thread over 2, and can only "
               "show when both cores are free. Building a stored graph stays on one thread (docs/ARCHITECTURE.md, "
               "Threads: a team of threads that found the tasks while one thread stored them ran at 0.8-1.1x).")
    out.append("")
    out.append("| product | work | nodes | hyperarcs | 1 thread | CPU | 2 threads | CPU | speed-up |")
    out.append("|---|---|---:|---:|---:|---:|---:|---:|---:|")
    for (product, work) in rows:
        one = "Threads/{}/{}-1".format(product, work)
        two = "Threads/{}/{}-2".format(product, work)
        out.append("| " + " | ".join([product, work, fmt_int(get(one, "nodes")), fmt_int(get(one, "hyperarcs")),
                                       fmt_ms(get(one)), fmt_ms(get(one, "cpu_ms")), fmt_ms(get(two)),
                                       fmt_ms(get(two, "cpu_ms")), ratio(get(one), get(two))]) + " |")
    out.append("")
    return out


def setup_section(runs, get):
    products = OrderedDict()
    for n in runs:
        parts = n.split("/")
        if parts[0] == "Setup":
            products.setdefault(parts[1], None)
    if not products:
        return []
    out = ["### Gravity and a fixture (DESIGN §11: what stability costs)", ""]
    out.append("Each product as it is and with `\"gravity\": \"-z\", \"fixture\": \"p0\"` added, measured in the "
               "same process (`Setup/...`). Stability is tested on words for every split that passes the other "
               "rules, so the ratio is the extra cost per split plus the effect of the graph it prunes "
               "(the nodes columns). Below 1× the pruned graph is cheaper than the test. The `-glued` products have every "
               "contact also an attachment, so that every connected set stands and the graph stays whole: their "
               "ratio is the test's own cost, the worst case.")
    out.append("")
    out.append("| product | nodes | nodes with gravity | count | with gravity | ratio | build | with gravity | ratio |")
    out.append("|---|---:|---:|---:|---:|---:|---:|---:|---:|")
    for product in products:
        c0, c1 = "Setup/{}/count-plain".format(product), "Setup/{}/count-gravity".format(product)
        b0, b1 = "Setup/{}/build-plain".format(product), "Setup/{}/build-gravity".format(product)
        out.append("| " + " | ".join([product, fmt_int(get(c0, "nodes")), fmt_int(get(c1, "nodes")), fmt_ms(get(c0)),
                                       fmt_ms(get(c1)), ratio(get(c1), get(c0)), fmt_ms(get(b0)), fmt_ms(get(b1)),
                                       ratio(get(b1), get(b0))]) + " |")
    out.append("")
    return out


def read_runs(path):
    """{benchmark name: its record, with ms and cpu_ms (None for a run that failed)}."""
    runs = {}
    for b in json.load(open(path))["benchmarks"]:
        name = b["name"].replace("/process_time", "").replace("/real_time", "")
        scale = {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}[b.get("time_unit", "ns")]
        if b.get("error_occurred"):
            runs[name] = dict(b, ms=None, cpu_ms=None)
        else:
            runs[name] = dict(b, ms=b["real_time"] * scale, cpu_ms=b["cpu_time"] * scale)
    return runs


def best_times(paths):
    """{name: the least wall-clock time over the runs in these files}, failed runs left out."""
    best = {}
    for path in paths:
        for name, r in read_runs(path).items():
            if r["ms"] is not None:
                best[name] = min(best.get(name, r["ms"]), r["ms"])
    return best


def comparison_section(before_paths, after_paths, label):
    """Before and after, benchmark by benchmark: the ratio after / before of the best times."""
    before, after = best_times(before_paths), best_times(after_paths)
    common = [n for n in after if n in before]
    if not common:
        return []
    rows = [(n, before[n], after[n], after[n] / before[n]) for n in common if before[n] > 0]
    # One line per kind of benchmark: the family and the query (Count/*/fast, RepairPart/*/*/count...).
    kinds = OrderedDict()
    for row in rows:
        parts = row[0].split("/")
        kinds.setdefault(parts[0] + ("/…/" + parts[-1] if len(parts) > 2 else ""), []).append(row)
    out = ["### Before and after (`BEFORE=DIR bench/run`)", ""]
    out.append("The benchmarks that both builds have, run by each build's own `graph_bench` in the same `bench/run`: "
               "the new build once, then the old and the new build taking turns, so that a burst of load falls on "
               "both alike; each time is the best of its build's runs (the old build's two, the new build's two). "
               "*before* is {}; the ratio is after over before, so below 1× is faster now. The geometric mean is "
               "over the benchmarks of a kind.".format(label))
    out.append("")
    out.append("| kind | benchmarks | geometric mean | fastest now | slowest now |")
    out.append("|---|---:|---:|---|---|")
    for kind, members in kinds.items():
        mean = math.exp(sum(math.log(r[3]) for r in members) / len(members))
        lo, hi = min(members, key=lambda r: r[3]), max(members, key=lambda r: r[3])
        out.append("| {} | {} | {} | {} | {} |".format(
            kind, len(members), "{:.2f}×".format(mean), "{} {:.2f}×".format(lo[0], lo[3]),
            "{} {:.2f}×".format(hi[0], hi[3])))
    out.append("")
    slower = [r for r in rows if r[3] > 1.1]
    out.append("Benchmarks more than 10 % slower than before: {}.".format(
        "none" if not slower else "{} of {}".format(len(slower), len(rows))))
    out.append("")
    if slower:
        out.append("| benchmark | before | after | ratio |")
        out.append("|---|---:|---:|---:|")
        for n, b, a, r in sorted(slower, key=lambda r: -r[3]):
            out.append("| {} | {} | {} | {:.2f}× |".format(n, fmt_ms(b), fmt_ms(a), r))
        out.append("")
    out.append("<details><summary>Every benchmark</summary>")
    out.append("")
    out.append("| benchmark | before | after | ratio |")
    out.append("|---|---:|---:|---:|")
    for n, b, a, r in rows:
        out.append("| {} | {} | {} | {:.2f}× |".format(n, fmt_ms(b), fmt_ms(a), r))
    out.append("")
    out.append("</details>")
    out.append("")
    return out


def main():
    args = sys.argv[1:]
    compare = {"--before": [], "--after": []}
    if "--before" in args or "--after" in args:
        first = min(args.index(k) for k in compare if k in args)
        key = None
        for a in args[first:]:
            if a in compare:
                key = a
            else:
                compare[key].append(a)
        args = args[:first]
    data = json.load(open(args[0]))
    cli = [line.split() for line in open(args[1]) if line.strip()]
    target = args[2]
    runs = read_runs(args[0])

    def get(name, key="ms"):
        r = runs.get(name)
        return None if r is None else r.get(key)

    def size_cells(f):  # nodes, hyperarcs, time, time per hyperarc of one run
        arcs = get(f, "hyperarcs")
        per = get(f) * 1e6 / arcs if arcs else None
        return [fmt_int(get(f, "nodes")), fmt_int(arcs), fmt_ms(get(f)), "{:.0f} ns".format(per) if per else ""]

    products = OrderedDict()
    ikea = OrderedDict()
    for name in runs:
        parts = name.split("/")
        if parts[0] in ("Count", "Build"):
            (ikea if parts[1].startswith("ikea-") else products).setdefault(parts[1], None)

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
               "the materialised graph about 110 bytes a node and 12 a hyperarc (measured on the star of 20 parts, "
               "524,307 nodes and 4,980,736 hyperarcs: 117 MB resident for the whole graph, so a million nodes take "
               "about 110 MB before their hyperarcs).")
    out.append("")
    out.append("Notes. The complete product is the connected growth's best case (every connected set holding the "
               "lowest part has a connected complement), so there the two generators tie; chains with the lowest "
               "part in the middle, stars and sparse products are where it pays (`random60`: {}). Products "
               "of 65 to 256 parts use four-word sets (word operations for splits and task tests, but a "
               "general hash table for nodes), larger ones the allocating PartSet, so the time per hyperarc "
               "of long chains grows past 64 parts even though the split generator's own work per split "
               "stays constant. A star of n parts has 2^(n−1) + n − 1 nodes, so stars stop at 20 parts (a 200-part star has about 10^59). The layered products block only along -z, so their graphs equal the "
               "grids'. These tables run on one thread; the threads table below compares 1 and 2.".format(
                   ratio(get("Count/random60/connected"), get("Count/random60/fast")) or "not measured in this run"))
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
    out += threads_section(runs, get)
    out += setup_section(runs, get)
    out += repair_part_section(runs, get, products, ikea)
    out += ikea_section(runs, get, ikea)
    out += paper_section(runs, get)
    if compare["--before"] and compare["--after"]:
        out += comparison_section(compare["--before"], compare["--after"], os.environ.get("BEFORE_LABEL", "the older build"))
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
