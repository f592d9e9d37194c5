# aoplan serve against the CLI (DESIGN §13): every answer is what `aoplan replace`/`replan --best
# --json` prints for the same state; durability under SIGKILL; bad input and hostile clients;
# tokens; concurrent repairs. The server is the build's, started on a free loopback port.
import copy
import json
import random
import socket
import sqlite3
import threading
import time

import pytest

from conftest import ROOT, cli_replan, run_cli, valid_repair
from client import ServiceError

SATELLITE = str(ROOT / "examples" / "satellite.json")
SPARSE40 = str(ROOT / "examples" / "sparse40.json")
BEST_KEYS = ["part", "criterion", "proven_optimal", "cost", "breakdown", "plan"]


def tasks_of(plan):
    return plan["disassembly"] + plan["reassembly"]


def attachment_to_seize(answer):
    """An attachment that a task of the plan after the next one releases."""
    for step in answer["plan"]["disassembly"][1:]:
        if step.get("releases"):
            return step["releases"][0]
    return None


def walk(client, tmp_path, model_path, repair, criterion="time", modules=False, seize_at=None, fail_at=None):
    """Carries the repair out, task by task of "next", checking every answer against the CLI.
    Returns the answers."""
    answers = [repair]
    for step in range(60):
        valid_repair(repair)
        rc, cli = cli_replan(tmp_path, model_path, repair["state"], criterion, modules)
        if repair["plan"] is None:
            assert rc == 1 and cli == repair["reason"]
            break
        assert rc == 0, cli
        assert repair["cost"] == cli["cost"] and repair["proven_optimal"] == cli["proven_optimal"]
        if repair["replanned"]:
            assert {k: repair[k] for k in BEST_KEYS} == {k: cli[k] for k in BEST_KEYS}
        if repair["complete"]:
            assert tasks_of(repair["plan"]) == []
            break
        assert repair["next"], "a plan with tasks left has a task that can start now"
        seized = attachment_to_seize(repair) if step == seize_at else None
        if seized:
            new = client.event(repair["id"], seized=[seized])
            assert new["replanned"] and new["state"]["seized"] == repair["state"]["seized"] + [seized]
        elif step == fail_at and "moving" in repair["next"][0]:
            task = repair["next"][0]
            new = client.event(repair["id"], failed=task)
            assert new["replanned"] and len(new["state"]["failed"]) == len(repair["state"]["failed"]) + 1
        else:
            task = repair["next"][0]
            new = client.done(repair["id"], task)
            if not new["replanned"]:
                # The plan kept: what it was, less the task done.
                before = tasks_of(repair["plan"])
                if "moving" in task:
                    before.remove(task)
                assert tasks_of(new["plan"]) == before
        assert new["events"] == repair["events"] + 1
        repair = new
        answers.append(repair)
    else:
        pytest.fail("the repair did not end")
    return answers


def test_first_answer_is_what_replace_prints(servers):
    c = servers().client()
    for model, part, options in [(SATELLITE, "M", {}), (SATELLITE, "A", {"modules": True}), (SPARSE40, "p30", {}),
                                 (SATELLITE, "M", {"criterion": "makespan"}), (SATELLITE, "B", {"criterion": "changes"})]:
        mid = c.add_model(model)
        answer = c.start_repair(mid, [part], **options)
        args = ["replace", model, "--part", part, "--best", "--json", "--criterion", options.get("criterion", "time")]
        if options.get("modules"):
            args.append("--modules")
        rc, out, err = run_cli(*args)
        assert rc == 0, err
        cli = json.loads(out)
        assert {k: answer[k] for k in BEST_KEYS} == {k: cli[k] for k in BEST_KEYS}
        assert answer["aoplan_version"] == cli["aoplan_version"]
        assert answer["events"] == 0 and answer["next"]


@pytest.mark.parametrize("model,part,criterion,modules,seize_at,fail_at", [
    (SATELLITE, "M", "time", False, None, None),
    (SATELLITE, "M", "time", True, 1, None),      # the worked example: two tasks... then seized
    (SATELLITE, "M", "tasks", True, 0, 2),
    (SATELLITE, "M", "makespan", False, None, 1),
    (SPARSE40, "p30", "time", False, 3, 6),
    (SPARSE40, "p39", "makespan", False, 2, None),
])
def test_every_answer_is_what_replan_prints(servers, tmp_path, model, part, criterion, modules, seize_at, fail_at):
    c = servers().client()
    repair = c.start_repair(c.add_model(model), [part], criterion=criterion, modules=modules)
    answers = walk(c, tmp_path, model, repair, criterion, modules, seize_at, fail_at)
    assert len(answers) >= 2
    assert c.repair(repair["id"]) == answers[-1]


def test_the_worked_example_of_the_readme(servers, tmp_path):
    """Satellite, M faulty, modules allowed: two tasks done, bolts-M found seized, a new plan."""
    c = servers().client()
    r = c.start_repair(c.add_model(SATELLITE), ["M"], modules=True)
    for _ in range(2):
        r = c.done(r["id"], r["next"][0])
    bench_before = r["state"]["bench"]
    r = c.event(r["id"], seized=["bolts-M"])
    rc, cli = cli_replan(tmp_path, SATELLITE, r["state"], modules=True)
    assert r["state"]["bench"] == bench_before and r["state"]["seized"] == ["bolts-M"]
    if r["plan"] is None:
        assert rc == 1 and cli == r["reason"]
    else:
        assert {k: r[k] for k in BEST_KEYS} == {k: cli[k] for k in BEST_KEYS}
        assert all("bolts-M" not in s.get("releases", []) for s in r["plan"]["disassembly"])


def message_of(text):
    """A message without its file name: "FILE: PLACE: WHAT" -> "PLACE: WHAT"."""
    return text.split(": ", 1)[1]


def test_bad_requests_get_the_clis_messages(servers, tmp_path):
    s = servers()
    c = s.client()
    mid = c.add_model(SATELLITE)

    def cli_state_error(text):
        path = tmp_path / "bad-state.json"
        path.write_text(text)
        rc, out, err = run_cli("replan", SATELLITE, "--state", path, "--best")
        assert rc == 2
        return message_of(err.strip().removeprefix("error: "))

    # An unknown part, a malformed document: the state file's messages, for the request body.
    status, doc = c.request("POST", "/v1/repairs", {"model": mid, "faulty": ["Q"]})
    assert status == 400 and doc["error"].startswith("request body: ")
    assert message_of(doc["error"]) == cli_state_error('{"faulty": ["Q"]}')
    status, doc = c.request("POST", "/v1/repairs", '{"faulty": ["M"],}')
    assert status == 400 and message_of(doc["error"]) == cli_state_error('{"faulty": ["M"],}')
    status, doc = c.request("POST", "/v1/repairs", {"model": mid, "faulty": ["M"], "modules": "yes"})
    assert status == 400 and "/modules" in doc["error"]
    status, doc = c.request("POST", "/v1/repairs", {"model": "m-0", "faulty": ["M"]})
    assert status == 404 and 'unknown model "m-0"' in doc["error"]
    status, doc = c.request("POST", "/v1/models", '{"parts": [{"id": "a"}], "contacts": [{"parts": ["a", "b"]}]}')
    assert status == 400 and doc["error"].startswith("request body: /contacts/0/parts/1")
    # No file is read for a request: a path is just bad JSON.
    status, doc = c.request("POST", "/v1/models", SATELLITE)
    assert status == 400 and "JSON syntax error" in doc["error"]

    r = c.start_repair(mid, ["M"])
    status, doc = c.request("POST", f"/v1/repairs/{r['id']}/events", {"seized": ["bolts-X"]})
    assert status == 400 and message_of(doc["error"]) == cli_state_error('{"faulty": ["M"], "seized": ["bolts-X"]}')
    # Events that make no sense now: 409, and the repair as it was.
    inner = {"moving": ["M"], "fixed": ["F"], "mode": "disassembly"}
    status, doc = c.request("POST", f"/v1/repairs/{r['id']}/events", {"done": inner})
    assert status == 409 and "is not a piece on the bench" in doc["error"]
    status, doc = c.request("POST", f"/v1/repairs/{r['id']}/events", {"done": {"replacements": [{"piece": ["M"]}]}})
    assert status == 409 and "disassembly tasks of the plan remain" in doc["error"]
    status, doc = c.request("POST", f"/v1/repairs/{r['id']}/events", {"lost_tools": ["hammer"]})
    assert status == 409 and 'tool "hammer" is not at hand' in doc["error"]
    assert c.repair(r["id"]) == r
    status, doc = c.request("POST", "/v1/repairs/r-999/events", {"seized": ["bolts-M"]})
    assert status == 404
    status, doc = c.request("GET", "/v1/nowhere")
    assert status == 404 and "no such endpoint" in doc["error"]

    # No plan: the CLI's reason.
    weak = json.loads((ROOT / "examples" / "satellite-weak-robot.json").read_text())
    r = c.start_repair(mid, ["M"], resources=weak)
    rc, out, err = run_cli("replace", SATELLITE, "--part", "M", "--best", "--resources", ROOT / "examples" / "satellite-weak-robot.json")
    assert rc == 1 and r["plan"] is None and r["reason"] == err.strip()
    assert c.health()["status"] == "ok"


def test_oversized_bodies_and_slow_clients_do_not_stop_the_others(servers):
    s = servers("--max-body", 1)
    c = s.client()
    text = (ROOT / "examples" / "satellite.json").read_text()
    assert len(text) > 1024
    status, doc = c.request("POST", "/v1/models", text)
    assert status == 413 and "too large" in doc["error"]
    c.close()
    # A client that sends half a request and waits holds one connection, not the server.
    slow = [socket.create_connection(("127.0.0.1", s.port)) for _ in range(3)]
    for sock in slow:
        sock.sendall(b"POST /v1/models HTTP/1.1\r\nHost: x\r\nContent-Length: 500\r\n\r\n{")
    start = time.monotonic()
    assert s.client().health()["status"] == "ok"
    assert time.monotonic() - start < 2
    for sock in slow:
        sock.close()
    # Clients that keep their connections open (each holds a worker while it is open) do not
    # lock out the next one: 20 kept-alive connections, then another client, answered at once.
    kept = [s.client() for _ in range(20)]
    for k in kept:
        assert k.health()["status"] == "ok"
    start = time.monotonic()
    assert s.client().health()["status"] == "ok"
    assert time.monotonic() - start < 1
    for k in kept:
        k.close()


def test_tokens(servers, tmp_path):
    tokens = tmp_path / "tokens"
    tokens.write_text("# robot cell 3\nfirst-token\n\nsecond-token\n")
    s = servers("--token-file", tokens)
    status, doc = s.client().request("GET", "/v1/health")
    assert status == 401 and "Bearer" in doc["error"]
    for wrong in ["second-toke", "second-tokenx", "", "first-token second-token"]:
        assert s.client(token=wrong).request("GET", "/v1/health")[0] == 401
    assert s.client(token="second-token").health()["status"] == "ok"
    assert s.client(token="first-token").request("POST", "/v1/models", "{}")[0] == 400
    empty = tmp_path / "empty"
    empty.write_text("# nothing\n")
    bad = servers("--token-file", empty, check=False)
    assert bad.process.returncode == 2 and "no token" in bad.error


def test_listens_on_loopback_by_default():
    rc, out, err = run_cli("serve", "--help")
    assert rc == 0 and "127.0.0.1:8080" in out


def test_repair_ids_are_never_given_twice(servers, tmp_path):
    # The newest repair deleted, then a restart: its id must not come back for another repair,
    # or a controller still holding it would drive someone else's repair.
    state = tmp_path / "state"
    s = servers("--state-dir", state)
    c = s.client()
    mid = c.add_model(SATELLITE)
    first = c.start_repair(mid, ["M"])["id"]
    newest = c.start_repair(mid, ["A"])["id"]
    c.remove_repair(newest)
    s.stop()
    s = servers("--state-dir", state)
    c = s.client()
    again = c.start_repair(mid, ["B"])["id"]
    assert again not in (first, newest)
    with pytest.raises(ServiceError) as gone:
        c.repair(newest)
    assert gone.value.status == 404


def test_damaged_and_foreign_state_files_are_reported(servers, tmp_path):
    damaged = tmp_path / "damaged"
    damaged.mkdir()
    (damaged / "aoplan-serve.sqlite").write_bytes(random.Random(1).randbytes(9000))
    s = servers("--state-dir", damaged, check=False)
    assert s.process.returncode == 2
    assert str(damaged / "aoplan-serve.sqlite") in s.error and "damaged or not an aoplan-serve file" in s.error

    foreign = tmp_path / "foreign"
    foreign.mkdir()
    db = sqlite3.connect(foreign / "aoplan-serve.sqlite")
    db.execute("CREATE TABLE orders(id INTEGER)")
    db.commit()
    db.close()
    s = servers("--state-dir", foreign, check=False)
    assert s.process.returncode == 2 and "not an aoplan-serve state file" in s.error

    shared = tmp_path / "shared"
    first = servers("--state-dir", shared)
    second = servers("--state-dir", shared, check=False)
    assert second.process.returncode == 2 and "another aoplan serve uses this state directory" in second.error
    first.stop()

    # A stored event that no longer applies (the file edited by hand) is named, not skipped.
    s = servers("--state-dir", shared)
    c = s.client()
    r = c.start_repair(c.add_model(SATELLITE), ["M"])
    c.done(r["id"], r["next"][0])
    s.stop()
    db = sqlite3.connect(shared / "aoplan-serve.sqlite")
    db.execute("UPDATE events SET body = ? WHERE n = 1", (json.dumps({"done": {"moving": ["M"], "fixed": ["F"], "mode": "disassembly"}}),))
    db.commit()
    db.close()
    s = servers("--state-dir", shared, check=False)
    assert s.process.returncode == 2 and f"(repair {r['id']}, event 1)" in s.error and "not a piece on the bench" in s.error


def reference_stream(client, plan):
    """Creates the repairs of `plan` and walks them interleaved: (repair ids, [(repair, event)],
    {repair: [answer after 0, 1, ... events]})."""
    mids = {m: client.add_model(m) for m, _, _ in plan}
    repairs = [client.start_repair(mids[m], [part], **options) for m, part, options in plan]
    answers = {r["id"]: [r] for r in repairs}
    stream = []
    live = [r["id"] for r in repairs]
    step = 0
    while live:
        rid = live[step % len(live)]
        last = answers[rid][-1]
        if last["complete"] or not last["next"]:
            live.remove(rid)
            continue
        event = {"seized": [attachment_to_seize(last)]} if step == 5 and attachment_to_seize(last) else {"done": last["next"][0]}
        answers[rid].append(valid_repair(client.event(rid, **event)))
        stream.append((rid, event))
        step += 1
    return [r["id"] for r in repairs], stream, answers


@pytest.mark.parametrize("senders", ["one", "per repair"])
def test_nothing_acknowledged_is_lost_when_killed(servers, tmp_path, senders):
    # With a sender per repair, events of several repairs reach the journal at once and are
    # committed together (group commit, service/store.hpp): the kill then lands amid batches.
    plan = [(SATELLITE, "M", {"modules": True}), (SPARSE40, "p30", {}), (SPARSE40, "p39", {"criterion": "makespan"})]
    ids, stream, reference = reference_stream(servers().client(), plan)
    assert len(stream) > 25
    streams = {"all": stream} if senders == "one" else {rid: [e for e in stream if e[0] == rid] for rid in ids}
    rng = random.Random(20261216)
    cut_short = 0
    for trial in range(12):
        state_dir = tmp_path / f"trial{trial}"
        s = servers("--state-dir", state_dir)
        c = s.client()
        assert ids == [r["id"] for r in reference_stream_setup(c, plan)]
        acknowledged = {rid: 0 for rid in ids}

        def send(events):
            sender = s.client()
            try:
                for rid, event in events:
                    sender.event(rid, **event)
                    acknowledged[rid] += 1
            except (ServiceError, OSError, Exception):
                pass

        threads = [threading.Thread(target=send, args=(events,)) for events in streams.values()]
        for t in threads:
            t.start()
        # The kill comes after a random number of acknowledged events, then a random fraction of
        # a request later: amid the stream whatever the machine's speed.
        target = rng.randrange(len(stream))
        while sum(acknowledged.values()) < target and any(t.is_alive() for t in threads):
            time.sleep(0.0005)
        time.sleep(rng.uniform(0, 0.002))
        s.kill()
        for t in threads:
            t.join()
        cut_short += sum(acknowledged.values()) < len(stream)
        s = servers("--state-dir", state_dir)
        assert s.resumed == len(ids)
        c = s.client()
        applied = {}
        for rid in ids:
            now = c.repair(rid)
            applied[rid] = now["events"]
            # The stored repair is exactly the reference after that many events: none half-applied.
            assert now == reference[rid][now["events"]]
            # Every acknowledged event is there; at most the one in flight beyond them.
            if senders == "per repair":
                assert acknowledged[rid] <= applied[rid] <= acknowledged[rid] + 1
        if senders == "one":
            total = sum(applied.values())
            assert sum(acknowledged.values()) <= total <= sum(acknowledged.values()) + 1
            rest = stream[total:]
        else:
            rest = [e for e in stream if e[0] in ids]
            seen = {rid: 0 for rid in ids}
            pending = []
            for rid, event in rest:
                seen[rid] += 1
                if seen[rid] > applied[rid]:
                    pending.append((rid, event))
            rest = pending
        # And it goes on from there to the same end.
        for rid, event in rest:
            c.event(rid, **event)
        for rid in ids:
            assert c.repair(rid) == reference[rid][-1]
        s.stop()
    assert cut_short >= 9, "most kills must come in the middle of the stream"


def reference_stream_setup(client, plan):
    mids = {m: client.add_model(m) for m, _, _ in plan}
    return [client.start_repair(mids[m], [part], **options) for m, part, options in plan]


def test_concurrent_repairs_from_several_clients(servers, tmp_path):
    plan = [(SATELLITE, "M", {"modules": True}), (SPARSE40, "p30", {}), (SPARSE40, "p10", {}), (SPARSE40, "p39", {}),
            (SPARSE40, "p5", {"criterion": "makespan"}), (SATELLITE, "A", {"modules": True})]
    ids, stream, reference = reference_stream(servers().client(), plan)
    s = servers("--state-dir", tmp_path / "state")
    assert ids == [r["id"] for r in reference_stream_setup(s.client(), plan)]
    errors = []

    def one_repair(rid):
        c = s.client()
        try:
            for r, event in stream:
                if r == rid:
                    c.event(rid, **event)
        except Exception as e:  # reported below
            errors.append(repr(e))

    threads = [threading.Thread(target=one_repair, args=(rid,)) for rid in ids]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert errors == []
    c = s.client()
    for rid in ids:
        assert c.repair(rid) == reference[rid][-1]
    s.stop()
    s = servers("--state-dir", tmp_path / "state")
    for rid in ids:
        assert s.client().repair(rid) == reference[rid][-1]


def test_models_are_removed_only_when_no_repair_uses_them(servers, tmp_path):
    s = servers("--state-dir", tmp_path / "state")
    c = s.client()
    mid = c.add_model(SATELLITE)
    r = c.start_repair(mid, ["M"])
    with pytest.raises(ServiceError) as used:
        c.remove_model(mid)
    assert used.value.status == 409 and r["id"] in used.value.message
    assert c.model(mid)["id"] == mid
    c.remove_repair(r["id"])
    assert c.remove_model(mid) == {"id": mid, "removed": True}
    for call in (lambda: c.model(mid), lambda: c.remove_model(mid), lambda: c.start_repair(mid, ["M"])):
        with pytest.raises(ServiceError) as gone:
            call()
        assert gone.value.status == 404
    kept = c.add_model(SPARSE40)
    s.stop()
    db = sqlite3.connect(tmp_path / "state" / "aoplan-serve.sqlite")
    assert [row[0] for row in db.execute("SELECT id FROM models")] == [kept]
    db.close()
    s = servers("--state-dir", tmp_path / "state")
    c = s.client()
    assert c.health()["models"] == 1
    # Posted again, it is made again (201), with the same id.
    status, doc = c.request("POST", "/v1/models", (ROOT / "examples" / "satellite.json").read_text())
    assert status == 201 and doc["id"] == mid


def test_replans_have_the_commands_memory_limit(servers, tmp_path):
    rc, out, err = run_cli("serve", "--help")
    assert "--max-memory" in out and "4/5 of the machine's" in out
    rc, out, err = run_cli("replace", SPARSE40, "--part", "p30", "--best", "--json", "--max-memory", "1")
    assert rc == 3
    cli = err.removeprefix("error: ").split(" in ")[0]
    assert cli.startswith("the memory limit (1 MB) was reached after")
    s = servers("--max-memory", 1)
    c = s.client()
    mid = c.add_model(SPARSE40)
    r = valid_repair(c.start_repair(mid, ["p30"]))
    assert r["plan"] is None and r["reason"].split(" in ")[0] == cli
    # The default leaves room: the same repair has its plan.
    s = servers()
    c = s.client()
    assert c.start_repair(c.add_model(SPARSE40), ["p30"])["plan"] is not None
