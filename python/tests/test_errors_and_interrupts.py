"""Bad input raises InputError with the tool's message, limits raise LimitExceeded, and Ctrl-C
(SIGINT to this process) raises KeyboardInterrupt within a second, even inside a count."""

import json
import os
import re
import signal
import threading
import time

import pytest

import aoplan
from conftest import EXAMPLES, complete_product, run_cli, run_cli_input

SATELLITE = os.path.join(EXAMPLES, "satellite.json")


@pytest.mark.parametrize("text", [
    '{"parts": [{"id": "a"}, {"id": "b"}], "contacts": [{"parts": ["a", "c"]}]}',  # unknown part
    '{"parts": [{"id": "a"}], "colour": "red"}',                                 # unknown key
    '{"parts": [{"id": "a"}, {"id": "a"}]}',                                     # repeated id
    '{"parts": [{"id": "a"}',                                                    # syntax
])
def test_bad_models_raise_the_tools_message(tmp_path, text):
    path = tmp_path / "bad.json"
    path.write_text(text)
    status, _, err = run_cli("count", path, "--json")
    assert status == 2
    with pytest.raises(aoplan.InputError) as raised:
        aoplan.count(str(path))
    e = raised.value
    assert err == f"error: {e.message}\n"
    assert e.file == str(path) and e.place and e.place in e.message
    # The same model as text: the same place, the input named "model".
    with pytest.raises(aoplan.InputError) as raised:
        aoplan.count(text)
    assert raised.value.file == "model" and raised.value.place == e.place


def test_bad_arguments_name_the_argument():
    with pytest.raises(aoplan.InputError) as raised:
        aoplan.replace(SATELLITE, "antena")
    e = raised.value
    assert (e.file, e.place) == ("arguments", "parts")
    # The tool's hint, for the same name.
    assert e.message.split(": ", 2)[2] in run_cli("replace", SATELLITE, "--part", "antena", "--json")[2]
    for call, place in ((lambda: aoplan.count(SATELLITE, mode="sideways"), "mode"),
                        (lambda: aoplan.plan(SATELLITE, best=True, criterion="cheapest"), "criterion"),
                        (lambda: aoplan.plan(SATELLITE, criterion="time"), "criterion"),
                        (lambda: aoplan.count(SATELLITE, generator="quick"), "generator"),
                        (lambda: aoplan.replace(SATELLITE, "M", count=True, limit=3), "count"),
                        (lambda: aoplan.replace(SATELLITE, [], count=True), "parts")):
        with pytest.raises(aoplan.InputError) as raised:
            call()
        assert raised.value.place == place


def test_limits_raise_limit_exceeded():
    big = complete_product(20)
    # One thread: with several, how many hyperarcs were built by the limit varies.
    status, _, err = run_cli_input(["count", "-", "--max-nodes", 50, "--threads", 1, "--json"], json.dumps(big))
    assert status == 3
    with pytest.raises(aoplan.LimitExceeded) as raised:
        aoplan.count(big, max_nodes=50, threads=1)
    e = raised.value
    assert (e.kind, e.place, e.nodes) == ("nodes", "max_nodes", 50)
    seconds = re.compile(r" in [0-9.]+ s")
    assert seconds.sub("", e.message) in seconds.sub("", err)
    start = time.monotonic()
    with pytest.raises(aoplan.LimitExceeded) as raised:
        aoplan.count(big, time_limit=0.5, threads=1)
    assert raised.value.kind == "time" and raised.value.place == "time_limit"
    assert time.monotonic() - start < 0.5 + 1.0


def interrupted_within(call, after=0.3):
    """Seconds from a SIGINT sent `after` seconds into `call` to the KeyboardInterrupt."""
    sent = []

    def interrupt():
        sent.append(time.monotonic())
        os.kill(os.getpid(), signal.SIGINT)

    timer = threading.Timer(after, interrupt)
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            call()
        return time.monotonic() - sent[0]
    finally:
        timer.cancel()


def test_ctrl_c_stops_a_count():
    # About a minute of counting on one thread, without the interruption.
    big = complete_product(20)
    assert interrupted_within(lambda: aoplan.count(big, threads=1)) < 1.0
    assert interrupted_within(lambda: aoplan.count(big, threads=2)) < 1.0
    # The module still works after it.
    assert aoplan.count(SATELLITE)["trees"] == run_cli("count", SATELLITE, "--json")[1]["trees"]


def test_ctrl_c_stops_a_repair_count_and_a_list():
    big = complete_product(20)
    assert interrupted_within(lambda: aoplan.replace(big, "p3", count=True)) < 1.0
    assert interrupted_within(lambda: sum(1 for _ in aoplan.plans(complete_product(14)))) < 1.0


def test_long_calls_let_other_threads_run():
    # A count of several seconds on one thread: a thread beside it must keep running meanwhile,
    # which it cannot while the count holds the GIL. 20 parts: the dense pass counts 18 in
    # well under a second.
    big = complete_product(20)
    ticks = []
    done = threading.Event()

    def tick():
        while not done.is_set():
            ticks.append(time.monotonic())
            time.sleep(0.01)

    ticker = threading.Thread(target=tick)
    start = time.monotonic()
    ticker.start()
    try:
        aoplan.count(big, threads=1, time_limit=1.5)
    except aoplan.LimitExceeded:
        pass
    finally:
        end = time.monotonic()
        done.set()
        ticker.join()
    assert end - start > 1.0
    during = [t for t in ticks if start + 0.2 < t < end - 0.2]
    assert len(during) > 10
