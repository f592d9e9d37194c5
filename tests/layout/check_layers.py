#!/usr/bin/env python3
"""Includes between the library's stage folders run one way (docs/ARCHITECTURE.md, "Layout").

include/aoplan/<stage>/ and src/<stage>/ may include their own stage and the stages above them in
STAGES, never one below; the top-level headers (errors, deadline, version) include no stage. The
umbrella header aoplan/aoplan.hpp includes everything and is the one exception. Every header and
source must sit in a known stage, so that a new folder is placed in the order, not forgotten.
Exit status 1 with the offending includes listed."""
import os
import re
import sys

STAGES = ["", "model", "feasibility", "graph", "search", "plans", "repair", "io", "report", "import"]
UMBRELLA = "include/aoplan/aoplan.hpp"
INCLUDE = re.compile(r'^\s*#\s*include\s*[<"]([A-Za-z0-9_/.]+)[>"]', re.M)


def stage_of(path):
    parts = path.split("/")
    if path.startswith("include/aoplan/"):
        return parts[2] if len(parts) > 3 else ""
    if path.startswith("src/"):
        return parts[1] if len(parts) > 2 else ""
    return None


def included_stage(name):
    if name.startswith("aoplan/"):
        return stage_of("include/" + name)
    head = name.split("/")[0]
    return head if "/" in name and head in STAGES else None  # private headers: "search/numbers.hpp"


def main(root):
    problems = []
    checked = 0
    for top in ("include/aoplan", "src"):
        for folder, _, files in os.walk(os.path.join(root, top)):
            for f in files:
                if not f.endswith((".hpp", ".cpp", ".h")):
                    continue
                rel = os.path.relpath(os.path.join(folder, f), root).replace(os.sep, "/")
                own = stage_of(rel)
                if own not in STAGES:
                    problems.append(f"{rel}: folder \"{own}\" is not a stage of STAGES")
                    continue
                if rel == UMBRELLA:
                    continue
                checked += 1
                with open(os.path.join(root, rel), encoding="utf-8") as fh:
                    for m in INCLUDE.finditer(fh.read()):
                        target = included_stage(m.group(1))
                        if target is not None and STAGES.index(target) > STAGES.index(own):
                            problems.append(f"{rel} ({own or 'top'}) includes {m.group(1)} ({target or 'top'})")
    for p in problems:
        print(p)
    print(f"{checked} files checked, {len(problems)} problems")
    return 1 if problems or checked == 0 else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
