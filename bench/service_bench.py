#!/usr/bin/python3
"""aoplan serve (docs/SERVICE.md) against the CLI, on this machine, in one run (docs/PERFORMANCE.md).

1. Replan after `seized` on examples/sparse40.json (part p30, the bolt of the plan's second
   disassembly task), over loopback with the journal on, against `aoplan replan --best --json` as
   a process on the same state: p50 and p99, from Python (aoplan.Client) and, when built, from
   C++ (bench/service_load's latency mode), which measures the service rather than the client.
2. Throughput: 8 clients sending `done` events (each walking 30 repairs of its own, one request
   at a time on one kept-alive connection), with the journal on and off, each on a fresh server:
   8 Python processes (aoplan.Client), then 8 C++ threads (bench/service_load, when built), so
   that what the clients cost shows apart; events per second, the CPU time of the server and of
   the clients per event, events per commit; and what an fdatasync costs on the journal's disk.
3. Soak (--soak N): N events over many repairs (each removed when complete), journal on; the
   errors, and the server's resident memory before, every 10,000 events and after.

Usage: bench/service_bench.py BUILD_DIR [--soak 100000] [--no-journal (for 1)] [--no-throughput]"""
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
from client import Client, ServiceError  # noqa: E402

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


def cpp_latency(build, url, runs=200):
    """The same seizures from bench/service_load's latency mode (C++, one connection), or None
    when it is not built: each seizure's seconds."""
    load = build / "bench" / "service_load"
    if not load.exists():
        return None
    out = subprocess.run([str(load), url.rsplit(":", 1)[1], SPARSE40, "latency", str(runs)],
                         check=True, stdout=subprocess.PIPE, text=True).stdout
    result = json.loads(out)
    assert result["errors"] == 0 and result["runs"] == runs, result
    return result["seconds"]


def cpu_seconds(pid):
    """User and system time of a process so far."""
    fields = open(f"/proc/{pid}/stat").read().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


def journal_counts(url):
    """(writes, commits) of the server's journal so far, or None without one."""
    journal = Client(url).health().get("journal")
    return (journal["writes"], journal["commits"]) if journal else None


def done_worker(url, repairs, barrier, queue):
    c = Client(url)
    mid = c.add_model(SPARSE40)
    parts = ["p30", "p0", "p5", "p39", "p10"]
    live = [c.start_repair(mid, [parts[k % len(parts)]]) for k in range(repairs)]
    barrier.wait()
    events, cpu, t = 0, time.process_time(), time.perf_counter()
    while live:
        r = live.pop()
        if r["complete"] or not r["next"]:
            continue
        live.insert(0, c.done(r["id"], r["next"][0]))
        events += 1
    queue.put((events, time.perf_counter() - t, time.process_time() - cpu))


def python_clients(url, clients, repairs, on_start):
    """8 Python processes, each with one kept-alive connection: (events, seconds, client CPU s)."""
    barrier = multiprocessing.Barrier(clients + 1)
    queue = multiprocessing.Queue()
    procs = [multiprocessing.Process(target=done_worker, args=(url, repairs, barrier, queue)) for _ in range(clients)]
    for p in procs:
        p.start()
    barrier.wait()
    on_start()
    t = time.perf_counter()
    results = [queue.get() for _ in procs]
    wall = time.perf_counter() - t
    for p in procs:
        p.join()
    return sum(e for e, _, _ in results), wall, sum(c for _, _, c in results)


def cpp_clients(build, url, clients, repairs, on_start):
    """bench/service_load: the same walk from C++ threads, one kept-alive connection each."""
    p = subprocess.Popen([str(build / "bench" / "service_load"), url.rsplit(":", 1)[1], SPARSE40, str(clients), str(repairs)],
                         stdout=subprocess.PIPE, text=True)
    assert p.stdout.readline().strip() == "started"
    on_start()
    result = json.loads(p.stdout.readline())
    assert p.wait() == 0 and result["errors"] == 0, result
    return result["events"], result["seconds"], result["client_cpu_seconds"]


def throughput(build, state_dir, clients=8, repairs=30):
    """`done` events from `clients` clients, each walking `repairs` repairs of its own (started
    before the clock starts), one request at a time: a line for the Python clients and one for
    the C++ clients, each on a fresh server, with the journal in `state_dir` (or none)."""
    lines = []
    kinds = [("Python", python_clients)]
    if (build / "bench" / "service_load").exists():
        kinds.append(("C++", lambda url, c, r, on_start: cpp_clients(build, url, c, r, on_start)))
    for name, run in kinds:
        with tempfile.TemporaryDirectory(dir=state_dir) as d:
            server, url = start(build, d if state_dir else None)
            try:
                before = {}

                def on_start():
                    before["cpu"] = cpu_seconds(server.pid)
                    before["journal"] = journal_counts(url)

                events, wall, client_cpu = run(url, clients, repairs, on_start)
                server_cpu = cpu_seconds(server.pid) - before["cpu"]
                after = journal_counts(url)
            finally:
                server.terminate()
                server.wait()
        batch = ""
        if after:
            writes, commits = after[0] - before["journal"][0], after[1] - before["journal"][1]
            batch = f"; {writes / commits:.1f} events a commit ({commits} commits)"
        lines.append(f"{clients} {name} clients sending done events, journal {'on' if state_dir else 'off'}: {events} events in "
                     f"{wall:.2f} s = {events / wall:.0f} events/s; server CPU {server_cpu / events * 1e6:.0f} us/event, "
                     f"clients' CPU {client_cpu / events * 1e6:.0f} us/event{batch}")
    return lines


def fdatasync_ms(directory, n=300):
    """What one small append and fdatasync take in `directory` (the journal's disk)."""
    path = os.path.join(directory, "fdatasync-probe")
    fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o644)
    try:
        t = time.perf_counter()
        for _ in range(n):
            os.write(fd, b"x" * 512)
            os.fdatasync(fd)
        return (time.perf_counter() - t) / n * 1e3
    finally:
        os.close(fd)
        os.unlink(path)


def soak(build, state_dir, total):
    """`total` done events over many repairs from one client (each repair removed when
    complete), journal on: (repairs, errors, server RSS KiB before, every 10,000 events, after)."""
    server, url = start(build, state_dir)
    try:
        c = Client(url)
        mid = c.add_model(SPARSE40)
        parts = ["p30", "p0", "p5", "p39", "p10"]
        before = rss_kib(server.pid)
        events, made, errors = 0, 0, 0
        samples = []
        while events < total:
            try:
                r = c.start_repair(mid, [parts[made % len(parts)]])
                made += 1
                while not r["complete"] and r["next"] and events < total:
                    r = c.done(r["id"], r["next"][0])
                    events += 1
                    if events % 10000 == 0:
                        samples.append(rss_kib(server.pid))
                c.remove_repair(r["id"])
            except ServiceError:
                errors += 1
        health = c.health()
        return made, errors, before, samples, rss_kib(server.pid), health["repairs"]
    finally:
        server.terminate()
        server.wait()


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
            cpp = cpp_latency(build, url)
            if cpp:
                print(f"the same seizures from C++ (bench/service_load latency): service p50 {percentile(cpp, .5) * 1e3:.2f} ms, "
                      f"p99 {percentile(cpp, .99) * 1e3:.2f} ms ({len(cpp)} events); "
                      f"ratio at the median {percentile(cli, .5) / percentile(cpp, .5):.1f}x")
        finally:
            server.terminate()
            server.wait()
        if "--no-throughput" not in sys.argv:
            print(f"fdatasync of a small append in {d}: {fdatasync_ms(d):.2f} ms; load average {os.getloadavg()[0]:.1f}")
            for state_dir in (d, None):
                for line in throughput(build, state_dir):
                    print(line)
            print(f"load average {os.getloadavg()[0]:.1f}")
        if soak_events:
            with tempfile.TemporaryDirectory(dir=d) as soak_dir:
                t = time.perf_counter()
                made, errors, before, samples, after, left = soak(build, soak_dir, soak_events)
                print(f"soak, journal on: {soak_events} events over {made} repairs in {time.perf_counter() - t:.0f} s, "
                      f"{errors} errors, {left} repairs left; server RSS {before} KiB before, {after} KiB after; "
                      f"every 10,000 events: {samples}")


if __name__ == "__main__":
    main()
