"""The module answers as the tool does: for each command, the same JSON document as its --json,
on the examples and on random models. Where the tool ends with status 1 (no plan), the module's
document is the tool's plus "reason", which is what the tool said on standard error; for best and
top, where the tool prints no document, "plan" is None and "plans" empty."""

import json
import os

import pytest

import aoplan
from conftest import EXAMPLES, cli_lines, complete_product, example_models, run_cli, run_cli_input, validate

RANDOM_SEEDS = range(24)


def same_answer(module_doc, cli_args):
    status, cli_doc, err = run_cli(*cli_args)
    assert status in (0, 1), err
    doc = dict(module_doc)
    if status == 1:
        assert doc.pop("reason") == err
        if cli_doc is None:  # best/top: the tool prints nothing
            assert doc.get("plan", "absent") is None or doc.get("plans") == []
            return status
    else:
        assert "reason" not in doc
    assert doc == cli_doc
    return status


def part_ids(model_path):
    with open(model_path) as f:
        return [p["id"] for p in json.load(f)["parts"]]


def models_to_compare(tmp_path_factory):
    paths = example_models()
    folder = tmp_path_factory.mktemp("random")
    for seed in RANDOM_SEEDS:
        path = folder / f"random-{seed}.json"
        path.write_text(json.dumps(validate.random_model(seed)))
        if run_cli_input(["check", path], "")[0] == 0:  # the loader refuses some
            paths.append(str(path))
    return paths


@pytest.fixture(scope="module")
def models(tmp_path_factory):
    found = models_to_compare(tmp_path_factory)
    assert len(found) >= len(example_models()) + 12
    return found


def test_check_count_graph_and_full_plans(models):
    for path in models:
        assert aoplan.check(path) == run_cli("check", path, "--json")[1]
        for mode in ("assembly", "disassembly"):
            same_answer(aoplan.count(path, mode=mode), ["count", path, "--mode", mode, "--json"])
            same_answer(aoplan.plan(path, mode=mode, limit=20), ["plan", path, "--mode", mode, "--limit", 20, "--json"])
        assert aoplan.graph(path) == run_cli("graph", path, "--format", "json")[1]
        for criterion in ("tasks", "time", "makespan", "changes"):
            same_answer(aoplan.plan(path, best=True, criterion=criterion),
                        ["plan", path, "--best", "--criterion", criterion, "--json"])
        same_answer(aoplan.plan(path, top=3), ["plan", path, "--top", 3, "--json"])


def test_repairs_of_every_part(models):
    for path in models:
        parts = part_ids(path)
        for part in parts[:4] if len(parts) <= 12 else parts[:1]:  # sparse40: one part, whose count takes seconds
            same_answer(aoplan.replace(path, part, count=True), ["replace", path, "--part", part, "--count", "--json"])
            same_answer(aoplan.replace(path, [part], limit=10), ["replace", path, "--part", part, "--limit", 10, "--json"])
            same_answer(aoplan.replace(path, part, modules=True, best=True, criterion="changes"),
                        ["replace", path, "--part", part, "--modules", "--best", "--criterion", "changes", "--json"])
            same_answer(aoplan.replace(path, part, top=2), ["replace", path, "--part", part, "--top", 2, "--json"])


def test_plans_is_the_jsonl_stream(models):
    for path in models[:12]:
        assert list(aoplan.plans(path, limit=300)) == cli_lines("plan", path, "--jsonl", "--limit", 300)
        part = part_ids(path)[-1]
        assert list(aoplan.plans(path, parts=part, limit=300)) == cli_lines("replace", path, "--part", part, "--jsonl",
                                                                             "--limit", 300)


def test_plans_is_lazy():
    # 13.7 billion plans: only a lazy iterator can give the first ones at once.
    big = complete_product(12)
    stream = aoplan.plans(big)
    first = [next(stream) for _ in range(5)]
    assert first == cli_lines("plan", "-", "--jsonl", "--limit", 5, text=json.dumps(big))


def test_models_as_path_text_and_dict():
    path = os.path.join(EXAMPLES, "satellite.json")
    with open(path) as f:
        text = f.read()
    expected = run_cli("replace", path, "--part", "M", "--best", "--json")[1]
    assert aoplan.replace(path, "M", best=True) == expected
    assert aoplan.replace(text, "M", best=True) == expected
    assert aoplan.replace(json.loads(text), "M", best=True) == expected
    import pathlib
    assert aoplan.replace(pathlib.Path(path), "M", best=True) == expected


def test_resources_and_replan(tmp_path):
    model = os.path.join(EXAMPLES, "satellite.json")
    weak = os.path.join(EXAMPLES, "satellite-weak-robot.json")
    same_answer(aoplan.replace(model, "M", resources=weak, count=True),
                ["replace", model, "--part", "M", "--resources", weak, "--count", "--json"])
    state = {"faulty": ["M"], "bench": [["P", "A"], ["F", "M", "B"]], "replaced": False,
             "failed": [{"split": [["B"], ["F", "M"]], "mode": "disassembly"}]}
    state_file = tmp_path / "state.json"
    state_file.write_text(json.dumps(state))
    for args, kwargs in ((["--json"], {}), (["--count", "--json"], {"count": True}),
                         (["--best", "--criterion", "changes", "--json"], {"best": True, "criterion": "changes"})):
        expected = ["replan", model, "--state", state_file, *args]
        same_answer(aoplan.replan(model, str(state_file), **kwargs), expected)
        same_answer(aoplan.replan(model, state, **kwargs), expected)
    assert list(aoplan.plans(model, state=state)) == aoplan.replan(model, state)["plans"]


def test_counts_pass_two_to_the_64():
    big = complete_product(16)
    doc = aoplan.count(big)
    assert doc["sequences"] > 2 ** 64
    assert doc == json.loads(run_cli_input(["count", "-", "--json"], json.dumps(big))[1])
