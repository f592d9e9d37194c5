"""aoplan.Client (python/aoplan/client.py) against the package's own functions: a repair started
through `aoplan serve` has the plan that aoplan.replace(best=True) gives, and after a task done
and a seizure, the plan aoplan.replan(best=True) gives on the service's state."""

import os
import re
import subprocess

import pytest

import aoplan
from conftest import CLI, EXAMPLES

KEYS = ["part", "criterion", "proven_optimal", "cost", "breakdown", "plan"]


@pytest.fixture
def server():
    p = subprocess.Popen([CLI, "serve", "--listen", "127.0.0.1:0"], stdout=subprocess.PIPE, text=True)
    port = re.search(r":(\d+)/v1/", p.stdout.readline()).group(1)
    yield f"http://127.0.0.1:{port}"
    p.terminate()
    p.wait(timeout=10)


def test_client_of_the_package_gives_the_functions_plans(server):
    model = os.path.join(EXAMPLES, "sparse40.json")
    c = aoplan.Client(server)
    mid = c.add_model(model)
    r = c.start_repair(mid, ["p30"])
    assert {k: r[k] for k in KEYS} == {k: v for k, v in aoplan.replace(model, "p30", best=True).items() if k in KEYS}
    r = c.done(r["id"], r["next"][0])
    bolt = next(s["releases"][0] for s in r["plan"]["disassembly"] if s.get("releases"))
    r = c.event(r["id"], seized=[bolt])
    assert r["replanned"]
    assert {k: r[k] for k in KEYS} == {k: v for k, v in aoplan.replan(model, r["state"], best=True).items() if k in KEYS}
    with pytest.raises(aoplan.ServiceError) as unknown:
        c.repair("r-999")
    assert unknown.value.status == 404 and "unknown repair" in unknown.value.message
