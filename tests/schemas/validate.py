#!/usr/bin/python3
"""The JSON Schemas of schemas/ hold what the code reads and writes (docs/DECISIONS.md, "JSON
outputs and schemas").

    validate.py schemas  SCHEMAS_DIR SOURCE_DIR
    validate.py inputs   SCHEMAS_DIR AOPLAN EXAMPLES_DIR SHARED_MODELS_DIR SCRATCH_DIR
    validate.py outputs  SCHEMAS_DIR AOPLAN EXAMPLES_DIR SCRATCH_DIR

- schemas: every schema is a valid draft 2020-12 schema; there is one file per kind, named
  KIND.schema.json with $id urn:aoplan:KIND:1; every schema id the code writes (json_writer.hpp)
  has its file.
- inputs: every example model, and every model of ../shared/data/models that loads, validates
  against the model schema, as do random models that load; documents that the loader refuses
  (unknown keys, wrong types, ...) are refused by the schemas too.
- outputs: every command and --json/--jsonl output option, on every example and on random
  models: every document and every line validates against the schema it names (or, for lines,
  the schema of the command's lines), and the lines of --jsonl are the "plans" of --json.

Run by ctest with Debian's python3-jsonschema (4.10 or later).
"""

import json
import os
import random
import re
import shutil
import subprocess
import sys

try:
    import jsonschema
    from jsonschema import Draft202012Validator, RefResolver
except ImportError:
    sys.exit("this test needs Debian's python3-jsonschema (scripts/install-deps installs it) for " + sys.executable)

KINDS = {
    # inputs
    "model", "resources", "state",
    # --json documents
    "count", "repair-count", "plans", "repair-plans", "best", "top", "graph", "check",
    # aoplan serve (tests/service validates its answers)
    "repair",
    # --jsonl lines
    "assembly-plan", "repair-plan",
    # shared definitions
    "defs",
}
FAILURES = []


def fail(message):
    FAILURES.append(message)
    print("FAIL:", message, file=sys.stderr)


def schema_id(kind):
    return f"urn:aoplan:{kind}:1"


class Schemas:
    def __init__(self, folder):
        self.by_id = {}
        self.files = {}
        for name in sorted(os.listdir(folder)):
            if not name.endswith(".schema.json"):
                continue
            with open(os.path.join(folder, name), encoding="utf-8") as f:
                schema = json.load(f)
            self.by_id[schema["$id"]] = schema
            self.files[name] = schema
        self.validators = {}

    def validator(self, sid):
        if sid not in self.validators:
            schema = self.by_id[sid]
            resolver = RefResolver.from_schema(schema, store=self.by_id)
            self.validators[sid] = Draft202012Validator(schema, resolver=resolver)
        return self.validators[sid]

    def errors(self, sid, doc):
        return [f"{'/'.join(map(str, e.absolute_path)) or '(root)'}: {e.message[:300]}"
                for e in self.validator(sid).iter_errors(doc)]

    def check(self, sid, doc, where):
        errors = self.errors(sid, doc)
        if errors:
            fail(f"{where}: does not validate against {sid}: " + "; ".join(errors[:3]))
        return not errors


# --- random models -----------------------------------------------------------------------------

AXES = ["+x", "-x", "+y", "-y", "+z", "-z"]


def random_model(seed):
    """A small product with what the loader knows: contacts with and without free directions,
    blocking, attachments (permanent, single-use, covered, with requirements and times), task
    annotations, types, stock, consumables, spare modules, gravity and fixture, resources, costs.
    The loader decides whether it is valid; most are."""
    rng = random.Random(seed)
    n = rng.randint(3, 6)
    ids = [f"p{i}" for i in range(n)]
    parts = []
    for i, pid in enumerate(ids):
        p = {"id": pid}
        if rng.random() < 0.5:
            p["name"] = f"part {i}"
        if rng.random() < 0.3:
            p["type"] = rng.choice(["cell", "leg"])
        if rng.random() < 0.15:
            p["consumable"] = True
        parts.append(p)
    model = {"name": f"random {seed}", "parts": parts}
    pairs = [(ids[i], ids[rng.randrange(i)]) for i in range(1, n)]  # a spanning tree: connected
    for i in range(n):
        for j in range(i + 1, n):
            if rng.random() < 0.25 and (ids[j], ids[i]) not in pairs and (ids[i], ids[j]) not in pairs:
                pairs.append((ids[i], ids[j]))
    contacts = []
    for a, b in pairs:
        c = {"parts": [a, b]}
        if rng.random() < 0.5:
            c["free"] = rng.sample(AXES, rng.randint(1, 4))
        contacts.append(c)
    model["contacts"] = contacts
    touching = {frozenset(p) for p in pairs}
    blocking = []
    for _ in range(rng.randint(0, 3)):
        a, b = rng.sample(ids, 2)
        if frozenset((a, b)) in touching:  # would risk contradicting a contact's free list
            continue
        blocking.append({"part": a, "by": b, "directions": rng.sample(AXES, rng.randint(1, 2))})
    if blocking:
        model["blocking"] = blocking
    attachments = []
    for k in range(rng.randint(0, 3)):
        a, b = rng.choice(pairs)
        att = {"id": f"screws-{k}", "parts": [a, b]}
        if rng.random() < 0.5:
            att["type"] = rng.choice(["screw", "rivet"])
        if rng.random() < 0.1:
            att["permanent"] = True
        if rng.random() < 0.3:
            att["single_use"] = True
        if rng.random() < 0.5:
            att["requires"] = {"disassembly": {"torque": round(rng.uniform(0, 5), 2), "tools": ["hex-4"]},
                               "assembly": {"tools": rng.sample(["hex-4", "PH1", "spudger"], rng.randint(1, 2))}}
        if rng.random() < 0.5:
            att["time"] = {"disassembly": rng.randint(1, 30), "assembly": round(rng.uniform(1, 30), 1)}
        others = [p for p in ids if p not in (a, b)]
        if others and rng.random() < 0.3:
            att["covered_by"] = [rng.choice(others)]
        attachments.append(att)
    if attachments:
        model["attachments"] = attachments
    if rng.random() < 0.5:
        shuffled = ids[:]
        rng.shuffle(shuffled)
        cut = rng.randint(1, n - 1)
        task = {"split": [shuffled[:cut], shuffled[cut:]]}
        if rng.random() < 0.5:
            task["feasible"] = rng.random() < 0.5
        if rng.random() < 0.5:
            task["requires"] = {"disassembly": {"gripper_opening": rng.randint(100, 400)}}
        if rng.random() < 0.5:
            task["time"] = {"assembly": 12}
        model["tasks"] = [task]
    if n >= 4 and rng.random() < 0.3:
        model["unstable"] = [rng.sample(ids, 2)]
    if rng.random() < 0.4:
        model["gravity"] = "-z"
    if rng.random() < 0.4:
        model["fixture"] = rng.choice(ids)
    spares = rng.sample(ids, rng.randint(0, 2))
    if spares:
        model["spares"] = spares
        if rng.random() < 0.4:
            model["stock"] = {s: rng.randint(0, 2) for s in spares}
    if n >= 4 and rng.random() < 0.3:
        model["spare_modules"] = [list(pairs[0])]
    if rng.random() < 0.5:
        model["resources"] = {"torque": 4, "gripper_opening": 300, "tools": ["hex-4", "PH1"]}
    if rng.random() < 0.5:
        model["costs"] = {"task": {"disassembly": 2, "assembly": 3}, "replace": 5, "tool_change": 4,
                          "direction_change": 1.5}
    return model


# --- running the command line ----------------------------------------------------------------

class Cli:
    def __init__(self, path, scratch):
        self.path = path
        self.scratch = scratch
        self.runs = 0

    def run(self, args, expect=(0, 1)):
        self.runs += 1
        r = subprocess.run([self.path] + args, capture_output=True, text=True, timeout=300)
        if r.returncode not in expect:
            fail(f"aoplan {' '.join(args)}: exit {r.returncode}, expected {expect}: {r.stderr.strip()[:400]}")
            return None
        return r

    def write(self, name, doc):
        path = os.path.join(self.scratch, name)
        with open(path, "w", encoding="utf-8") as f:
            json.dump(doc, f)
        return path


def loads(cli, path):
    r = subprocess.run([cli.path, "check", path], capture_output=True, text=True, timeout=60)
    return r.returncode == 0


# --- schemas ---------------------------------------------------------------------------------

def test_schemas(schemas_dir, source_dir):
    schemas = Schemas(schemas_dir)
    for name, schema in schemas.files.items():
        try:
            Draft202012Validator.check_schema(schema)
        except jsonschema.exceptions.SchemaError as e:
            fail(f"{name}: not a valid draft 2020-12 schema: {e.message}")
        if schema.get("$schema") != "https://json-schema.org/draft/2020-12/schema":
            fail(f"{name}: $schema is not draft 2020-12")
        kind = name[: -len(".schema.json")]
        if kind not in KINDS:
            fail(f"{name}: a schema of no kind the test knows: add it to KINDS and to the outputs it checks")
        if schema["$id"] != schema_id(kind):
            fail(f"{name}: $id {schema['$id']} is not {schema_id(kind)}")
    for kind in sorted(KINDS):
        if f"{kind}.schema.json" not in schemas.files:
            fail(f"no schemas/{kind}.schema.json")
    # Every schema id the code writes names a schema.
    with open(os.path.join(source_dir, "include/aoplan/io/json_writer.hpp"), encoding="utf-8") as f:
        written = re.findall(r'inline constexpr const char\* \w+ = "(urn:aoplan:[^"]+)"', f.read())
    if len(written) < 8:
        fail(f"found only {len(written)} schema ids in json_writer.hpp")
    for sid in written:
        if sid not in schemas.by_id:
            fail(f"json_writer.hpp writes \"schema\": \"{sid}\", which no file of schemas/ has as $id")
    # Every $ref resolves.
    for name, schema in schemas.files.items():
        resolver = RefResolver.from_schema(schema, store=schemas.by_id)

        def refs(node):
            if isinstance(node, dict):
                for k, v in node.items():
                    if k == "$ref":
                        yield v
                    else:
                        yield from refs(v)
            elif isinstance(node, list):
                for v in node:
                    yield from refs(v)
        for ref in refs(schema):
            if ref.startswith("#"):
                # Relative to a urn: base, a fragment does not resolve in Python's jsonschema
                # (urljoin knows no urn:), nor in other validators that use the same rules.
                fail(f"{name}: $ref {ref} is relative: write urn:aoplan:KIND:1#...")
            try:
                resolver.resolve(ref)
            except jsonschema.exceptions.RefResolutionError as e:
                fail(f"{name}: $ref {ref} does not resolve: {e}")
    print(f"{len(schemas.files)} schemas, {len(written)} schema ids written by the code")


# --- inputs ----------------------------------------------------------------------------------

# Documents that the loaders refuse, each for one reason a schema can see; the schema must refuse
# them too (so that a schema that accepts everything fails here).
BASE = {"parts": [{"id": "A"}, {"id": "B"}], "contacts": [{"parts": ["A", "B"]}]}
BAD_MODELS = [
    ("unknown top-level key", {**BASE, "contact": []}),
    ("unknown part key", {"parts": [{"id": "A", "colour": "red"}]}),
    ("parts not an array", {"parts": "A"}),
    ("no parts", {"parts": []}),
    ("missing parts", {"name": "x"}),
    ("part without id", {"parts": [{"name": "a"}]}),
    ("empty part id", {"parts": [{"id": ""}]}),
    ("id not a string", {"parts": [{"id": 1}]}),
    ("contact of three parts", {"parts": [{"id": "A"}, {"id": "B"}, {"id": "C"}], "contacts": [{"parts": ["A", "B", "C"]}]}),
    ("contact of a part with itself", {**BASE, "contacts": [{"parts": ["A", "A"]}]}),
    ("unknown contact key", {**BASE, "contacts": [{"parts": ["A", "B"], "fre": ["+x"]}]}),
    ("blocking without directions", {**BASE, "blocking": [{"part": "A", "by": "B"}]}),
    ("negative quantity", {**BASE, "resources": {"torque": -1}}),
    ("quantity not a number", {**BASE, "resources": {"torque": "high"}}),
    ("tools not strings", {**BASE, "resources": {"tools": [4]}}),
    ("tool twice", {**BASE, "resources": {"tools": ["a", "a"]}}),
    ("requires of an unknown mode", {**BASE, "attachments": [{"parts": ["A", "B"], "requires": {"repair": {}}}]}),
    ("attachment of one part", {**BASE, "attachments": [{"parts": ["A"]}]}),
    ("permanent not a boolean", {**BASE, "attachments": [{"parts": ["A", "B"], "permanent": "yes"}]}),
    ("negative time", {**BASE, "attachments": [{"parts": ["A", "B"], "time": {"assembly": -2}}]}),
    ("split of one side", {**BASE, "tasks": [{"split": [["A"]]}]}),
    ("unknown cost", {**BASE, "costs": {"setup": 3}}),
    ("stock not whole", {**BASE, "spares": ["A"], "stock": {"A": 1.5}}),
    ("negative stock", {**BASE, "spares": ["A"], "stock": {"A": -1}}),
    ("direction not a vector", {**BASE, "directions": {"+x": [1, 0]}}),
    ("no directions", {**BASE, "directions": {}}),
    ("spares twice", {**BASE, "spares": ["A", "A"]}),
    ("spare module of one part", {**BASE, "spare_modules": [["A"]]}),
]
BAD_STATES = [
    ("missing faulty", {"bench": [["A", "B"]]}),
    ("unknown key", {"faulty": ["A"], "benches": []}),
    ("faulty not a list", {"faulty": "A"}),
    ("no faulty part", {"faulty": []}),
    ("replaced not a boolean", {"faulty": ["A"], "replaced": 1}),
    ("failed of an unknown mode", {"faulty": ["A"], "failed": [{"split": [["A"], ["B"]], "mode": "repair"}]}),
    ("empty piece on the bench", {"faulty": ["A"], "bench": [["A", "B"], []]}),
]
BAD_RESOURCES = [
    ("not an object", ["hex-4"]),
    ("negative quantity", {"torque": -3}),
    ("tools not a list", {"tools": "hex-4"}),
]


def test_inputs(schemas_dir, aoplan, examples_dir, shared_dir, scratch):
    schemas = Schemas(schemas_dir)
    cli = Cli(aoplan, scratch)
    checked = 0
    for folder, must_load in ((examples_dir, True), (shared_dir, False)):
        if not os.path.isdir(folder):
            if must_load:
                fail(f"no folder {folder}")
            continue
        for name in sorted(os.listdir(folder)):
            if not name.endswith(".json"):
                continue
            path = os.path.join(folder, name)
            with open(path, encoding="utf-8") as f:
                doc = json.load(f)
            if name.endswith("-robot.json"):  # a resources file (satellite-weak-robot.json)
                schemas.check(schema_id("resources"), doc, path)
                checked += 1
                continue
            if not loads(cli, path):
                if must_load:
                    fail(f"{path} does not load")
                continue
            schemas.check(schema_id("model"), doc, path)
            checked += 1
    # The JSON shown in the docs: models and state files are what the schemas say.
    root = os.path.dirname(os.path.abspath(examples_dir))
    pages = [os.path.join(root, "README.md"), os.path.join(examples_dir, "README.md")]
    pages += [os.path.join(root, "docs", n) for n in sorted(os.listdir(os.path.join(root, "docs"))) if n.endswith(".md")]
    shown = 0
    for page in pages:
        with open(page, encoding="utf-8") as f:
            text = f.read()
        for block in re.findall(r"(?:^|\n)```json\n(.*?)```", text, re.S):
            try:
                doc = json.loads(block)
            except json.JSONDecodeError:
                continue  # a fragment ("gravity": "-z", ...), not a file
            kind = "state" if isinstance(doc, dict) and "faulty" in doc else "model" if isinstance(doc, dict) and "parts" in doc else None
            if kind:
                schemas.check(schema_id(kind), doc, f"{os.path.basename(page)}: a {kind} shown")
                shown += 1
    if shown == 0:
        fail("no model or state file shown in the docs was found")
    random_loaded = 0
    for seed in range(150):
        model = random_model(seed)
        path = cli.write(f"random-{seed}.json", model)
        if loads(cli, path):
            random_loaded += 1
            schemas.check(schema_id("model"), model, f"random model {seed}")
    if random_loaded < 100:
        fail(f"only {random_loaded} of 150 random models load: the generator makes too many invalid ones")
    # Negative cases: the loader refuses each (so the case is honest), and so does the schema.
    state_model = cli.write("two.json", BASE)
    for kind, cases in (("model", BAD_MODELS), ("state", BAD_STATES), ("resources", BAD_RESOURCES)):
        for what, doc in cases:
            path = cli.write("bad.json", doc)
            if kind == "model":
                args = ["check", path]
            elif kind == "state":
                args = ["replan", state_model, "--state", path, "--count"]
            else:
                args = ["count", state_model, "--resources", path]
            r = subprocess.run([aoplan] + args, capture_output=True, text=True, timeout=60)
            if r.returncode != 2:
                fail(f"{kind} ({what}): the loader accepts {json.dumps(doc)} (exit {r.returncode}): not a negative case")
            if not schemas.errors(schema_id(kind), doc):
                fail(f"{kind} ({what}): the schema accepts {json.dumps(doc)}, which the loader refuses")
    # Output documents with a fault are refused too.
    good = {"aoplan_version": "0.1.0", "schema": schema_id("count"), "mode": "assembly", "nodes": 1, "hyperarcs": 0,
            "trees": 1, "sequences": 1}
    if schemas.errors(schema_id("count"), good):
        fail("a good count document does not validate")
    for what, doc in (("a count as text", {**good, "trees": "1"}), ("no schema", {k: v for k, v in good.items() if k != "schema"}),
                      ("another schema", {**good, "schema": schema_id("plans")}), ("an unknown key", {**good, "plans": 1}),
                      ("a negative count", {**good, "nodes": -1})):
        if not schemas.errors(schema_id("count"), doc):
            fail(f"the count schema accepts {what}")
    print(f"{checked} model and resources files, {shown} shown in the docs, {random_loaded} random models, "
          f"{len(BAD_MODELS) + len(BAD_STATES) + len(BAD_RESOURCES)} refused inputs")


# --- outputs ---------------------------------------------------------------------------------

class Outputs:
    def __init__(self, schemas, cli):
        self.schemas = schemas
        self.cli = cli
        self.documents = 0
        self.lines = 0
        self.kinds = set()
        version = subprocess.run([cli.path, "--version"], capture_output=True, text=True).stdout.split()
        self.version = version[-1] if version else None  # "aoplan 0.1.0"

    def document(self, args, kind):
        """Runs a --json command; validates its document against the schema it names, which must
        be the one of `kind`. Returns the document, or None when nothing was printed."""
        r = self.cli.run(args)
        if r is None:
            return None
        where = "aoplan " + " ".join(args)
        if not r.stdout:
            if r.returncode == 0:
                fail(f"{where}: exit 0 and no document")
            return None
        if r.stdout.count("\n") != 1 or not r.stdout.endswith("\n"):
            fail(f"{where}: not one line of JSON")
        try:
            doc = json.loads(r.stdout)
        except json.JSONDecodeError as e:
            fail(f"{where}: not JSON: {e}")
            return None
        if r.stdout.rstrip("\n") != json.dumps(doc, separators=(",", ":"), ensure_ascii=False):
            # Compact throughout (Python keeps the key order it read).
            fail(f"{where}: not compact JSON")
        sid = doc.get("schema") if isinstance(doc, dict) else None
        if sid != schema_id(kind):
            fail(f"{where}: \"schema\" is {sid!r}, expected {schema_id(kind)}")
        elif sid not in self.schemas.by_id:
            fail(f"{where}: \"schema\" {sid} names no schema")
        else:
            self.schemas.check(sid, doc, where)
        if doc.get("aoplan_version") != self.version:
            fail(f"{where}: aoplan_version {doc.get('aoplan_version')!r}, not {self.version!r} (aoplan --version)")
        self.documents += 1
        self.kinds.add(kind)
        return doc

    def lines_of(self, args, kind, doc_args):
        """Runs a --jsonl command; validates each line against the schema of `kind`, and holds the
        lines to the "plans" of the --json document that doc_args prints."""
        r = self.cli.run(args)
        if r is None:
            return
        where = "aoplan " + " ".join(args)
        lines = r.stdout.splitlines()
        parsed = []
        for k, line in enumerate(lines):
            try:
                plan = json.loads(line)
            except json.JSONDecodeError as e:
                fail(f"{where}: line {k + 1} is not JSON: {e}")
                return
            if "schema" in plan or "aoplan_version" in plan:
                fail(f"{where}: line {k + 1} carries the document's keys")
            self.schemas.check(schema_id(kind), plan, f"{where}: line {k + 1}")
            parsed.append(plan)
        self.lines += len(parsed)
        self.kinds.add(kind)
        doc = self.document(doc_args, "plans" if kind == "assembly-plan" else "repair-plans")
        if doc is not None and doc.get("plans") != parsed:
            fail(f"{where}: the lines are not the plans of aoplan {' '.join(doc_args)}")

    def model(self, path, model):
        """The matrix of commands and output options on one model."""
        self.document(["check", path, "--json"], "check")
        for mode in ("assembly", "disassembly"):
            m = ["--mode", mode]
            self.document(["count", path, "--json"] + m, "count")
            self.lines_of(["plan", path, "--jsonl", "--limit", "12"] + m, "assembly-plan",
                          ["plan", path, "--json", "--limit", "12"] + m)
            self.document(["graph", path, "--format", "json"] + m, "graph")
        for criterion in ("tasks", "time", "makespan", "changes"):
            self.document(["plan", path, "--best", "--json", "--criterion", criterion], "best")
        self.document(["plan", path, "--top", "3", "--json", "--mode", "disassembly"], "top")
        self.document(["plan", path, "--top", "2", "--json", "--criterion", "changes"], "top")
        ids = [p["id"] for p in model["parts"]]
        faulty_sets = [[ids[0]], [ids[-1]]] + ([[ids[1], ids[2]]] if len(ids) > 3 else [])
        for faulty in faulty_sets:
            part = ["--part", ",".join(faulty)]
            self.document(["replace", path, "--count", "--json"] + part, "repair-count")
            self.lines_of(["replace", path, "--jsonl", "--limit", "10"] + part, "repair-plan",
                          ["replace", path, "--json", "--limit", "10"] + part)
            self.lines_of(["replace", path, "--jsonl", "--limit", "5", "--modules"] + part, "repair-plan",
                          ["replace", path, "--json", "--limit", "5", "--modules"] + part)
            # With --draw the lines are written from whole plans, another way through the writer.
            drawing = ["--draw", os.path.join(self.cli.scratch, "plan.dot")]
            self.lines_of(["replace", path, "--jsonl", "--limit", "5"] + part + drawing, "repair-plan",
                          ["replace", path, "--json", "--limit", "5"] + part)
            for criterion in ("tasks", "time", "makespan", "changes"):
                self.document(["replace", path, "--best", "--json", "--criterion", criterion] + part, "best")
            self.document(["replace", path, "--top", "3", "--json"] + part, "top")
            doc = self.document(["replace", path, "--json", "--limit", "1"] + part, "repair-plans")
            if doc and doc["plans"]:
                self.replan(path, ids, faulty, doc["plans"][0])

    def replan(self, path, ids, faulty, plan):
        """A repair under way: the first disassembly task done, then replanned from the bench."""
        bench = [ids]
        if plan["disassembly"]:
            first = plan["disassembly"][0]
            bench = [first["moving"], first["fixed"]]
        state = {"faulty": faulty, "bench": bench}
        self.schemas.check(schema_id("state"), state, "state file")
        spath = self.cli.write("state.json", state)
        s = ["--state", spath]
        self.document(["replan", path, "--count", "--json"] + s, "repair-count")
        self.lines_of(["replan", path, "--jsonl", "--limit", "5"] + s, "repair-plan",
                      ["replan", path, "--json", "--limit", "5"] + s)
        self.document(["replan", path, "--best", "--json", "--criterion", "changes"] + s, "best")
        self.document(["replan", path, "--top", "2", "--json"] + s, "top")


def box_obj(lo, hi):
    """A box as Wavefront OBJ: 8 vertices, 12 triangles."""
    (x0, y0, z0), (x1, y1, z1) = lo, hi
    v = [(x, y, z) for x in (x0, x1) for y in (y0, y1) for z in (z0, z1)]
    faces = [(1, 3, 7), (1, 7, 5), (2, 6, 8), (2, 8, 4), (1, 5, 6), (1, 6, 2),
             (3, 4, 8), (3, 8, 7), (1, 2, 4), (1, 4, 3), (5, 7, 8), (5, 8, 6)]
    return "".join(f"v {x} {y} {z}\n" for x, y, z in v) + "".join(f"f {a} {b} {c}\n" for a, b, c in faces)


def test_outputs(schemas_dir, aoplan, examples_dir, scratch):
    schemas = Schemas(schemas_dir)
    cli = Cli(aoplan, scratch)
    out = Outputs(schemas, cli)
    models = []
    for name in sorted(os.listdir(examples_dir)):
        path = os.path.join(examples_dir, name)
        if name.endswith(".json") and not name.endswith("-robot.json"):
            with open(path, encoding="utf-8") as f:
                models.append((path, json.load(f)))
    random_models = 0
    for seed in range(1000, 1100):
        if random_models == 12:
            break
        model = random_model(seed)
        path = cli.write(f"random-{seed}.json", model)
        if loads(cli, path):
            models.append((path, model))
            random_models += 1
    for path, model in models:
        if len(model["parts"]) > 12:
            # sparse40: 40 parts, a graph too large to list whole; counted, checked and repaired.
            out.document(["check", path, "--json"], "check")
            out.document(["count", path, "--json"], "count")
            part = ["--part", model["parts"][0]["id"]]
            out.document(["replace", path, "--count", "--json"] + part, "repair-count")
            out.lines_of(["replace", path, "--jsonl", "--limit", "3"] + part, "repair-plan",
                         ["replace", path, "--json", "--limit", "3"] + part)
            out.document(["replace", path, "--best", "--json"] + part, "best")
            continue
        out.model(path, model)
    # The models the import commands write are models.
    csv = os.path.join(scratch, "l.csv")
    with open(csv, "w") as f:
        f.write(",A,B,C\nA,0,1,0\nB,1,0,1\nC,0,1,0\n")
    zcsv = os.path.join(scratch, "z.csv")
    with open(zcsv, "w") as f:
        f.write(",A,B,C\nA,0,0,0\nB,1,0,0\nC,1,1,0\n")
    meshes = os.path.join(scratch, "meshes")
    os.makedirs(meshes, exist_ok=True)
    with open(os.path.join(meshes, "base.obj"), "w") as f:
        f.write(box_obj((0, 0, 0), (1, 1, 1)))
    with open(os.path.join(meshes, "top.obj"), "w") as f:
        f.write(box_obj((0, 0, 1), (1, 1, 1.5)))
    for args in (["import-matrices", "--liaisons", csv, "--z", zcsv, "--convention", "blocked"],
                 ["import-meshes", meshes, "--gravity", "-z", "--fixture", "base"],
                 ["import-meshes", meshes, "--directions", "26"]):
        target = os.path.join(scratch, "imported.json")
        if cli.run(args + ["-o", target], expect=(0,)) is None:
            continue
        with open(target, encoding="utf-8") as f:
            imported = json.load(f)
        schemas.check(schema_id("model"), imported, "aoplan " + " ".join(args))
        out.model(target, imported)
    missing = {"count", "repair-count", "plans", "repair-plans", "best", "top", "graph", "check",
               "assembly-plan", "repair-plan"} - out.kinds
    if missing:
        fail(f"no output of kind {', '.join(sorted(missing))} was checked")
    print(f"{len(models)} models ({random_models} random) and 3 imported: {out.documents} documents and "
          f"{out.lines} JSONL lines validated, {cli.runs} runs")


def main(argv):
    what = argv[1]
    if what == "schemas":
        test_schemas(*argv[2:4])
    elif what == "inputs":
        scratch = argv[6]
        shutil.rmtree(scratch, ignore_errors=True)
        os.makedirs(scratch)
        test_inputs(*argv[2:7])
    elif what == "outputs":
        scratch = argv[5]
        shutil.rmtree(scratch, ignore_errors=True)
        os.makedirs(scratch)
        test_outputs(*argv[2:6])
    else:
        print(__doc__, file=sys.stderr)
        return 2
    if FAILURES:
        print(f"{len(FAILURES)} failures", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
