"""Shared by the Python tests: the tool they hold the module against, the examples, and random
models (the schema tests' generator, tests/schemas/validate.py, with fixed seeds).

Run by ctest (python/tests/CMakeLists.txt, through tests/CMakeLists.txt), which sets
AOPLAN_CLI, AOPLAN_SOURCE_DIR and PYTHONPATH (the built package in build/python)."""

import json
import os
import subprocess
import sys

import pytest

SOURCE_DIR = os.environ.get("AOPLAN_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
CLI = os.environ.get("AOPLAN_CLI", os.path.join(SOURCE_DIR, "build", "aoplan"))
EXAMPLES = os.path.join(SOURCE_DIR, "examples")

sys.path.insert(0, os.path.join(SOURCE_DIR, "tests", "schemas"))
import validate  # noqa: E402  (random_model)


def run_cli(*args):
    """(status, the document on standard output or None, standard error) of `aoplan ARGS`."""
    done = subprocess.run([CLI, *map(str, args)], capture_output=True, text=True, timeout=600)
    out = done.stdout.strip()
    return done.returncode, (json.loads(out) if out else None), done.stderr


def example_models():
    """Every example that is a model (satellite-weak-robot.json is a resources file)."""
    names = sorted(n for n in os.listdir(EXAMPLES) if n.endswith(".json") and n != "satellite-weak-robot.json")
    return [os.path.join(EXAMPLES, n) for n in names]


def complete_product(n):
    """n parts, each touching every other: the largest graphs for their size."""
    ids = [f"p{i}" for i in range(n)]
    return {"parts": [{"id": p} for p in ids],
            "contacts": [{"parts": [a, b]} for i, a in enumerate(ids) for b in ids[i + 1:]]}


@pytest.fixture
def scratch(tmp_path):
    return tmp_path


def run_cli_input(args, text):
    """(status, standard output, standard error) of `aoplan ARGS` reading `text` on standard input."""
    done = subprocess.run([CLI, *map(str, args)], input=text, capture_output=True, text=True, timeout=600)
    return done.returncode, done.stdout, done.stderr


def cli_lines(*args, text=None):
    """The --jsonl lines of `aoplan ARGS`, as dicts."""
    return [json.loads(line) for line in run_cli_input(args, text or "")[1].splitlines()]
