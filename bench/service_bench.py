#!/usr/bin/python3
"""aoplan serve (docs/SERVICE.md) against the CLI, on this machine, in one run (docs/PERFORMANCE.md).

1. Replan after `seized` on examples/sparse40.json (part p30, the bolt of the plan's second
   disassembly task), over loopback with the journal on, against `aoplan replan --best --json` as
   a process on the same state: p50 and p99.
2. Throughput: 8 client processes sending `done` events (each walking repairs of its own), with
   the journal on: events per second.
3. Soak (--soak N): N events over many repairs (each removed when complete); the server's
   resident memory before and after.

Usage: bench/service_bench.py BUILD_DIR [--soak 100000] [--no-journal]"""
import json
import multiprocessing
import os
import pathlib
import re
import subprocess
import sys
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parents[1]
# aoplan.Client, from its file: it needs nothing of the package (no compiled module).
sys.path.insert(0, str(ROOT / "python" / "aoplan"))
from client import Client  # noqa: E402

SPARSE40 = str(ROOT / "examples" / "sparse40.json")


def start(build, state_dir):
    journal = ["--state-dir", state_dir] if state_dir else []
    p = subprocess.Popen([str(build / "aoplan"), "serve", "--listen", "127.0.0.1:0", *journal],
                         stdout=subprocess.PIPE, text=True)
    port = re.search(r":(\d+)/v1/", p.stdout.readline()).group(1)
    return p, f"http://127.0.0.1:{port}"


def rss_kib(pid):
    for line in open(f"/proc/{pid}/status"):
        if line.startswith("VmRSS:"):
            return int(line.split()[1])


def percentile(values, q):
    v = sorted(values)
    return v[min(len(v) - 1, int(q * len(v)))]


def latency(build, url, runs=200, cli_runs=30):
    c = Client(url)
    mid = c.add_model(SPARSE40)
    service, states = [], []
    for _ in range(runs):
        r = c.start_repair(mid, ["p30"])
        r = c.done(r["id"], r["next"][0])
        bolt = next(s["releases"][0] for s in r["plan"]["disassembly"] if s.get("releases"))
        t = time.perf_counter()
        after = c.event(r["id"], seized=[bolt])
        service.append(time.perf_counter() - t)
        assert after["replanned"]
        states.append(after["state"])
        c.remove_repair(r["id"])
    cli = []
    with tempfile.TemporaryDirectory() as d:
        path = pathlib.Path(d) / "state.json"
        path.write_text(json.dumps(states[0]))
        for _ in range(cli_runs):
            t = time.perf_counter()
            subprocess.run([str(build / "aoplan"), "replan", SPARSE40, "--state", str(path), "--best", "--json"],
                           check=True, stdout=subprocess.DEVNULL)
            cli.append(time.perf_counter() - t)
    return service, cli


def done_worker(url, repairs, queue):
    c = Client(url)
    mid = c.add_model(SPARSE40)
    parts = ["p30", "p0", "p5", "p39", "p10"]
    live = [c.start_repair(mid, [parts[k % len(parts)]]) for k in range(repairs)]
    events = 0
    t = time.perf_counter()
    while live:
        r = live.pop()
        if r["complete"] or not r["next"]:
            continue
        live.insert(0, c.done(r["id"], r["next"][0]))
        events += 1
    queue.put((events, time.perf_counter() - t))


def throughput(url, clients=8, repairs=12):
    queue = multiprocessing.Queue()
    procs = [multiprocessing.Process(target=done_worker, args=(url, repairs, queue)) for _ in range(clients)]
    t = time.perf_counter()
    for p in procs:
        p.start()
    results = [queue.get() for _ in procs]
    for p in procs:
        p.join()
    wall = time.perf_counter() - t
    events = sum(e for e, _ in results)
    return events, max(s for _, s in results), wall


def soak(url, pid, total):
    c = Client(url)
    mid = c.add_model(SPARSE40)
    parts = ["p30", "p0", "p5", "p39", "p10"]
    before = rss_kib(pid)
    events, made, errors = 0, 0, 0
    samples = []
    while events < total:
        r = c.start_repair(mid, [parts[made % len(parts)]])
        made += 1
        while not r["complete"] and r["next"] and events < total:
            r = c.done(r["id"], r["next"][0])
            events += 1
            if events % 10000 == 0:
                samples.append(rss_kib(pid))
        c.remove_repair(r["id"])
    return before, samples, rss_kib(pid), made, errors


def main():
    build = pathlib.Path(sys.argv[1])
    soak_events = int(sys.argv[sys.argv.index("--soak") + 1]) if "--soak" in sys.argv else 0
    with tempfile.TemporaryDirectory() as d:
        server, url = start(build, None if "--no-journal" in sys.argv else d)
        try:
            service, cli = latency(build, url)
            print(f"replan after seized, sparse40 p30: service p50 {percentile(service, .5) * 1e3:.2f} ms, "
                  f"p99 {percentile(service, .99) * 1e3:.2f} ms ({len(service)} events); "
                  f"aoplan replan as a process p50 {percentile(cli, .5) * 1e3:.2f} ms, p99 {percentile(cli, .99) * 1e3:.2f} ms "
                  f"({len(cli)} runs); ratio at the median {percentile(cli, .5) / percentile(service, .5):.1f}x")
            events, slowest, wall = throughput(url)
            journal = "off" if "--no-journal" in sys.argv else "on"
            print(f"8 clients sending done events, journal {journal}: {events} events in {slowest:.2f} s "
                  f"(slowest client) = {events / slowest:.0f} events/s")
            if soak_events:
                before, samples, after, made, errors = soak(url, server.pid, soak_events)
                print(f"soak: {soak_events} events over {made} repairs; server RSS {before} KiB before, {after} KiB after; "
                      f"every 10,000 events: {samples}")
        finally:
            server.terminate()
            server.wait()


if __name__ == "__main__":
    main()
