"""examples/fleet.py on a 2-worker LocalCluster, over the examples, random models and a file the
loader refuses: each row holds what the tool answers for that model and part."""

import csv
import json
import os
import shutil
import subprocess
import sys

from conftest import CLI, EXAMPLES, SOURCE_DIR, run_cli, validate

FLEET = os.path.join(SOURCE_DIR, "examples", "fleet.py")


def test_fleet_rows_are_the_tools_answers(tmp_path):
    folder = tmp_path / "models"
    folder.mkdir()
    for name in os.listdir(EXAMPLES):
        if name.endswith(".json") and name != "sparse40.json":  # 40 parts: many repairs, little more to check
            shutil.copy(os.path.join(EXAMPLES, name), folder / name)
    for seed in range(100, 106):
        (folder / f"random-{seed}.json").write_text(json.dumps(validate.random_model(seed)))
    out = tmp_path / "fleet.csv"
    done = subprocess.run([sys.executable, FLEET, str(folder), "--workers", "2", "-o", str(out), "--criterion", "time"],
                          capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr
    with open(out, newline="") as f:
        rows = list(csv.DictReader(f))

    expected_rows = 0
    for name in sorted(os.listdir(folder)):
        path = folder / name
        status, summary, err = run_cli("check", path, "--json")
        mine = [r for r in rows if r["model"] == name]
        if status != 0:  # refused: one row saying why
            assert len(mine) == 1 and mine[0]["part"] == "" and mine[0]["problem"] in err
            expected_rows += 1
            continue
        assert [r["part"] for r in mine] == sorted(summary["parts"])
        expected_rows += len(mine)
        for row in mine:
            part = row["part"]
            status, counted, err = run_cli("replace", path, "--part", part, "--count", "--json")
            assert int(row["repair_plans"]) == counted["plans"]
            status, best, err = run_cli("replace", path, "--part", part, "--best", "--json")
            if status == 1:
                assert row["best_plan"] == "" and row["problem"] == err.strip()
            else:
                assert status == 0, err
                assert float(row["best_cost"]) == best["cost"]
                assert json.loads(row["best_plan"]) == best["plan"]
                assert row["problem"] == ""
    assert len(rows) == expected_rows
    assert any(r["best_plan"] for r in rows) and any(r["problem"] for r in rows)
