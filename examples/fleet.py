#!/usr/bin/python3
"""A fleet of products on Dask: for every model in a folder and every part of it, the best
repair plan and the number of repair plans, as one table (docs/API.md, "A fleet on Dask").

    examples/fleet.py FOLDER [-o fleet.csv] [--scheduler ADDRESS] [--workers N]
                      [--criterion time] [--modules] [--time-limit SECONDS]

Each (model, part) is one task of dask.distributed: on a LocalCluster of this machine by
default, on a running cluster with --scheduler tcp://HOST:8786 (start one with
`dask scheduler` and `dask worker tcp://HOST:8786` on the machines, each with aoplan installed).
The models travel with the tasks, as text, so the workers need no shared folder.

The table has one row per (model, part): model, part, repair_plans (how many, as
`aoplan replace --count` counts them), criterion, best_cost, best_plan (the plan of
`aoplan replace --best --json`, as JSON text) and problem (why there is no answer: no plan, a
limit, or a model the loader refuses; empty otherwise). Written as CSV, or as Parquet for an
output ending in .parquet when pandas and pyarrow are installed (Debian 12 has no pyarrow).
"""

import argparse
import csv
import json
import os
import sys

COLUMNS = ["model", "part", "repair_plans", "criterion", "best_cost", "best_plan", "problem"]


def repair_row(name, model_text, part, criterion, modules, time_limit):
    """The row of one part of one model: runs on a worker."""
    import aoplan

    row = {"model": name, "part": part, "repair_plans": None, "criterion": criterion, "best_cost": None,
           "best_plan": None, "problem": ""}
    try:
        counted = aoplan.replace(model_text, part, modules=modules, count=True, time_limit=time_limit)
        row["repair_plans"] = counted["plans"]
        best = aoplan.replace(model_text, part, modules=modules, best=True, criterion=criterion, time_limit=time_limit)
        if best["plan"] is None:
            row["problem"] = best["reason"].strip()
        else:
            row["best_cost"] = best["cost"]
            row["best_plan"] = json.dumps(best["plan"], separators=(",", ":"))
    except (aoplan.InputError, aoplan.LimitExceeded) as e:
        row["problem"] = e.message
    return row


def parts_of(name, model_text):
    """The part ids of a model, or the loader's message when it refuses the file."""
    import aoplan

    try:
        return aoplan.check(model_text)["parts"], ""
    except aoplan.InputError as e:
        return [], e.message.replace("model: ", name + ": ", 1)


def read_models(folder):
    for name in sorted(os.listdir(folder)):
        if name.endswith(".json"):
            with open(os.path.join(folder, name), encoding="utf-8") as f:
                yield name, f.read()


def write_table(rows, output):
    if output.endswith(".parquet"):
        import pandas  # Parquet needs pandas and pyarrow

        pandas.DataFrame(rows, columns=COLUMNS).to_parquet(output, index=False)
        return
    # Counts are written as digits, however large (a float would round them).
    with open(output, "w", newline="", encoding="utf-8") if output != "-" else sys.stdout as out:
        writer = csv.DictWriter(out, fieldnames=COLUMNS)
        writer.writeheader()
        for row in rows:
            writer.writerow({k: "" if v is None else v for k, v in row.items()})


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("folder", help="a folder of model files (*.json)")
    parser.add_argument("-o", "--output", default="fleet.csv", help="the table: .csv (default fleet.csv), .parquet, or - for standard output")
    parser.add_argument("--scheduler", help="a running Dask scheduler (tcp://HOST:8786); default: a LocalCluster here")
    parser.add_argument("--workers", type=int, default=None, help="LocalCluster workers (default: one per core)")
    parser.add_argument("--criterion", default="time", choices=["tasks", "time", "makespan", "changes"])
    parser.add_argument("--modules", action="store_true", help="stop at spared subassemblies and spare modules")
    parser.add_argument("--time-limit", type=float, default=0, help="seconds per repair (0: none)")
    args = parser.parse_args(argv)

    from dask.distributed import Client, LocalCluster

    models = list(read_models(args.folder))
    if args.scheduler:
        client = Client(args.scheduler)
        cluster = None
    else:
        cluster = LocalCluster(n_workers=args.workers, threads_per_worker=1, processes=True, dashboard_address=None)
        client = Client(cluster)
    try:
        # Each model's parts are found on the workers too: the loader runs where aoplan is.
        found = client.gather(client.map(parts_of, [n for n, _ in models], [t for _, t in models], pure=False))
        rows, tasks = [], []
        for (name, text), (parts, problem) in zip(models, found):
            if problem:
                rows.append({"model": name, "part": "", "repair_plans": None, "criterion": args.criterion,
                             "best_cost": None, "best_plan": None, "problem": problem})
            for part in parts:
                tasks.append(client.submit(repair_row, name, text, part, args.criterion, args.modules, args.time_limit,
                                           pure=False))
        rows.extend(client.gather(tasks))
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    rows.sort(key=lambda r: (r["model"], r["part"]))
    write_table(rows, args.output)
    answered = sum(1 for r in rows if r["best_plan"])
    print(f"{len(rows)} rows ({answered} with a plan) from {len(models)} models, in {args.output}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
