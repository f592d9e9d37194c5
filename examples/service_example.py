#!/usr/bin/python3
"""The worked example of docs/SERVICE.md: a robot cell's controller and `aoplan serve`.

Starts the server (the aoplan given, default build/aoplan) on a free loopback port, starts a
repair of the satellite's momentum wheel M (spare modules allowed), reports two tasks done (the
plan's first, then one the robot chose instead of the plan's second), then that the bolts of M
are seized, and prints what the service answers each time. Run from the repository root:

    /usr/bin/python3 examples/service_example.py build/aoplan
"""
import pathlib
import re
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parents[1]
try:
    from aoplan import Client, ServiceError  # the package (pip install .)
except ImportError:  # in the repository, the module not built: the client's file works alone
    sys.path.insert(0, str(ROOT / "python" / "aoplan"))
    from client import Client, ServiceError  # noqa: E402


def braced(parts):
    return "{" + " ".join(parts) + "}"


def show(repair):
    if repair["plan"] is None:
        print("  no plan:", repair["reason"])
        return
    plan = repair["plan"]
    print(f"  plan: cost {repair['cost']:g} s, {len(plan['disassembly'])} disassembly tasks, "
          f"{len(plan['replacements'])} replacement, {len(plan['reassembly'])} reassembly tasks")
    for task in repair["next"]:
        if "replacements" in task:
            print("  next: the replacements", ", ".join(f"{braced(r['piece'])} ({r['kind']})" for r in task["replacements"]))
        else:
            print(f"  next: {braced(task['moving'])} from {braced(task['fixed'])}, releasing {', '.join(task.get('releases', [])) or 'nothing'}")


def main():
    aoplan = sys.argv[1] if len(sys.argv) > 1 else str(ROOT / "build" / "aoplan")
    server = subprocess.Popen([aoplan, "serve", "--listen", "127.0.0.1:0"], stdout=subprocess.PIPE, text=True)
    try:
        port = re.search(r":(\d+)/v1/", server.stdout.readline()).group(1)
        robot = Client(f"http://127.0.0.1:{port}")

        model = robot.add_model(str(ROOT / "examples" / "satellite.json"))
        repair = robot.start_repair(model, faulty=["M"], modules=True)
        print(f"repair {repair['id']} of M started")
        show(repair)
        # The plan's first task, then the panel B, which the plan would have left on.
        for task in [repair["next"][0], {"moving": ["B"], "fixed": ["F", "M"], "mode": "disassembly"}]:
            repair = robot.done(repair["id"], task)
            print(f"done: {braced(task['moving'])} from {braced(task['fixed'])} (replanned: {repair['replanned']})")
            show(repair)
        repair = robot.event(repair["id"], seized=["bolts-M"])
        print(f"seized: bolts-M (replanned: {repair['replanned']}); the bench: "
              + " ".join(braced(p) for p in repair["state"]["bench"]))
        show(repair)
        try:  # an event that makes no sense now is refused, and the repair stays as it was
            robot.done(repair["id"], {"moving": ["M"], "fixed": ["F"], "mode": "disassembly"})
        except ServiceError as e:
            print(f"refused (HTTP {e.status}): {e.message}")
    finally:
        server.terminate()
        server.wait()


if __name__ == "__main__":
    main()
