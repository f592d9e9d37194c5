# Fixtures of the service tests (tests/service/, run by ctest as service.pytest): the build's
# aoplan, and servers started on a free loopback port and stopped after each test.
import json
import os
import pathlib
import re
import signal
import subprocess
import sys

import pytest
from jsonschema import Draft202012Validator, RefResolver

ROOT = pathlib.Path(__file__).resolve().parents[2]
BUILD = pathlib.Path(os.environ.get("AOPLAN_BUILD_DIR", ROOT / "build"))
AOPLAN = str(BUILD / "aoplan")
# aoplan.Client, from its file: it needs nothing of the package (no compiled module).
sys.path.insert(0, str(ROOT / "python" / "aoplan"))
from client import Client  # noqa: E402


_STORE = {s["$id"]: s for s in (json.loads(p.read_text()) for p in (ROOT / "schemas").glob("*.schema.json"))}
_REPAIR = Draft202012Validator(_STORE["urn:aoplan:repair:1"], resolver=RefResolver.from_schema(_STORE["urn:aoplan:repair:1"], store=_STORE))


def valid_repair(doc):
    """The answer validates against schemas/repair.schema.json (and is returned)."""
    _REPAIR.validate(doc)
    return doc


class Server:
    def __init__(self, *args, check=True):
        self.process = subprocess.Popen([AOPLAN, "serve", "--listen", "127.0.0.1:0", *map(str, args)],
                                        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        line = self.process.stdout.readline()
        match = re.search(r"http://127\.0\.0\.1:(\d+)/v1/ \((\d+) repairs resumed\)", line)
        if not match:
            self.process.wait(timeout=10)
            self.error = self.process.stderr.read()
            self.port = None
            if check:
                raise RuntimeError(f"the server did not start: {line!r} {self.error!r}")
            return
        self.port = int(match.group(1))
        self.resumed = int(match.group(2))
        self.url = f"http://127.0.0.1:{self.port}"

    def client(self, **kw):
        return Client(self.url, **kw)

    def kill(self):
        self.process.send_signal(signal.SIGKILL)
        self.process.wait(timeout=10)

    def stop(self):
        if self.process.poll() is None:
            self.process.send_signal(signal.SIGTERM)
            self.process.wait(timeout=10)
        return self.process.returncode


@pytest.fixture
def servers():
    started = []

    def start(*args, check=True):
        s = Server(*args, check=check)
        started.append(s)
        return s

    yield start
    for s in started:
        if s.process.poll() is None:
            s.process.kill()
            s.process.wait(timeout=10)


def run_cli(*args):
    """(status, stdout, stderr) of the build's aoplan."""
    p = subprocess.run([AOPLAN, *map(str, args)], capture_output=True, text=True, timeout=120)
    return p.returncode, p.stdout, p.stderr


def cli_replan(tmp_path, model, state, criterion="time", modules=False):
    """`aoplan replan MODEL --state S --best --json` on the service's state: (status, doc or stderr)."""
    path = tmp_path / "state.json"
    path.write_text(json.dumps(state))
    args = ["replan", model, "--state", path, "--best", "--json", "--criterion", criterion]
    if modules:
        args.append("--modules")
    rc, out, err = run_cli(*args)
    return rc, (json.loads(out) if rc == 0 else err.strip())
