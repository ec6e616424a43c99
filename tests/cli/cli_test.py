#!/usr/bin/env python3
"""ctest driver for the tsep command (CONTRACT.md section 3).

  cli_test.py golden TSEP CELL GOLDEN EXIT METHOD SCHEMA
      `tsep cell CELL --method METHOD --json`: exit code, exactly one JSON document plus a newline
      on stdout and nothing on stderr, the document valid against SCHEMA, its certificate checked
      independently against CELL (exact rationals), and equal to GOLDEN once the timings are
      zeroed. TSEP_UPDATE_GOLDEN=1 rewrites GOLDEN instead of comparing.
  cli_test.py error TSEP EXIT NEEDLE ARGS...
      `tsep ARGS...` fails with EXIT, prints nothing on stdout and one line
      "tsep: error: ..." containing NEEDLE on stderr.
  cli_test.py human TSEP CELL EXIT LINE...
      the report without --json: exit code, and each LINE is a line of stdout.
  cli_test.py version TSEP
  cli_test.py full_stdout TSEP CELL
      stdout that cannot be written (/dev/full) is an internal error (70), not a silent success.
  cli_test.py schema SCHEMA FILE...
      every FILE is valid against SCHEMA, and the validator rejects broken variants of the first.

  cli_test.py check_golden TSEP ASSEMBLY GOLDEN EXIT QUERY SCHEMA
      `tsep check ASSEMBLY --query QUERY --json --plan-out TMP`: exit code, one document on
      stdout and nothing on stderr, valid against SCHEMA, its plan checked independently
      against ASSEMBLY (exact fractions), the --plan-out file equal to stdout, and equal to
      GOLDEN once the timings are zeroed (TSEP_UPDATE_GOLDEN=1 rewrites GOLDEN).
  cli_test.py check_run TSEP EXIT VERDICT ARGS...
      `tsep check ARGS... --json`: exit code, one document with that verdict, plan checked.
  cli_test.py check_run_3d TSEP EXIT VERDICT ARGS...
      as check_run on a 3D assembly (single, oneshot, sequence), and a separable plan also
      checked by the independent 3D plan checker, with the tolerance of --tolerance if given
      (else the file's).
  cli_test.py check_human TSEP EXIT LINES ARGS...
      `tsep check ARGS...` without --json: exit code, nothing on stderr, and every line of
      LINES (separated by "|") is a line of stdout.
  cli_test.py result_schema SCHEMA FILE...
      as schema, for tsep-result documents.
  cli_test.py progress_pty TSEP ASSEMBLY ARGS...
      `tsep check ASSEMBLY ARGS... --json` with stderr on a terminal (a pseudo-terminal): the
      progress line "\r  cells N, door tests D, T s" appears on stderr and is cleared at the end,
      stdout holds only the JSON document.
  cli_test.py check_puzzle TSEP EXIT CONVERTED NAMES ARGS...
      `tsep check ARGS... --json` on a voxel puzzle: exit code, one 3D document whose parts are
      NAMES (separated by "|"), and a separable plan checked by the independent 3D plan checker
      against CONVERTED (the converter's voxels of the same problem and solution,
      tests/data/puzzles/*__p*_s*.json) as unit boxes.
  cli_test.py check_key TSEP CONVERTED PUZ
      A DESIA puzzle (only piece 1, the key, can move, along one axis; every other subset is
      locked: ../shared/data/README.md): `tsep check PUZ --query single --json` is separable by
      one axis translation that moves the key alone or everything but the key (the first part
      rests), its plan checked by the independent 3D plan checker against CONVERTED; with
      `--target "piece 2"` it is not separable.
  cli_test.py check_moves TSEP EXIT ARGS...
      `tsep check ARGS...` with and without --json on a 3D assembly: the report's line
      "moves: S steps; A axis moves (BurrTools counting: ...)" holds the counts computed here
      from the document (docs/cli.md: every step that moves something, and per step the
      non-zero components of each distinct non-zero translation; disassemble: every plan of the
      tree).
  cli_test.py interrupt TSEP EXIT WANT ASSEMBLY ARGS...
      `tsep check ASSEMBLY ARGS...`, SIGINT (Ctrl-C) after 1 s: it exits soon with EXIT, and
      WANT is the reason of the JSON document (with --json) or a line of the report.

For --query disassemble every node's plan is checked on its own: the node's parts alone, each
first translated by the moves of its ancestors' plans (the placement they left it in), with the
independent plan checker; the node's children must be its groups.
"""

import copy
import json
import os
import re
import subprocess
import sys
from fractions import Fraction

import schema_check

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools"))
import plan_check_2d  # noqa: E402  (tests/tools: the independent exact plan checker)
import plan_check_3d  # noqa: E402


class Failure(Exception):
    pass


def expect(condition, message):
    if not condition:
        raise Failure(message)


def run(argv, stdout=subprocess.PIPE):
    proc = subprocess.run(argv, stdout=stdout, stderr=subprocess.PIPE, timeout=120)
    out = proc.stdout.decode("utf-8") if proc.stdout is not None else ""
    return proc.returncode, out, proc.stderr.decode("utf-8", errors="replace")


def normalise(doc):
    """Zeroes the timings (the only fields that change from run to run)."""
    doc = copy.deepcopy(doc)
    for key in list(doc.get("stats", {})):
        if key.startswith("seconds"):
            doc["stats"][key] = 0.0
    return doc


def read_rows(path):
    """The rows of a tsep-cell file as exact rationals: [(a, type, b)], type '>=' or '='."""
    with open(path, encoding="utf-8") as f:
        cell = json.load(f)
    d = cell["dimension"]
    rows = []
    for r in cell["rows"]:
        a = r["a"]
        if isinstance(a, dict):
            dense = [0.0] * d
            for i, v in zip(a["index"], a["value"]):
                dense[i] = v
            a = dense
        a = [Fraction(v) for v in a]
        b = Fraction(r["b"])
        kind = r.get("type", ">=")
        if kind == "<=":
            a, b, kind = [-v for v in a], -b, ">="
        rows.append((a, "=" if kind in ("=", "==") else ">=", b))
    return d, rows


def check_certificate(cell_path, doc):
    """What a user can check alone: the direction is a recession direction of the cell."""
    d, rows = read_rows(cell_path)
    expect(doc["verified"] is True, "verified is not true")
    if doc["verdict"] != "unbounded":
        expect(doc["direction"] is None and doc["direction_exact"] is None,
               "a direction without an unbounded verdict")
        return
    exact = [Fraction(int(s)) for s in doc["direction_exact"]]
    expect(len(exact) == d and len(doc["direction"]) == d, "direction of the wrong length")
    expect(any(v != 0 for v in exact), "zero direction")
    for i, (a, kind, _) in enumerate(rows):
        dot = sum(x * u for x, u in zip(a, exact))
        expect(dot == 0 if kind == "=" else dot >= 0,
               f"row {i}: a.u = {dot} violates the {kind} row homogeneously")
    if doc["direction_is_exact"]:
        expect([Fraction(v) for v in doc["direction"]] == exact,
               "direction_is_exact but the doubles differ from direction_exact")
    else:
        # Scaled so that the largest entry is +-1, then rounded: signs and ratios survive.
        big = max(abs(v) for v in exact)
        for v, u in zip(doc["direction"], exact):
            expect(abs(v - float(u / big)) <= 1e-12, "doubles are not the scaled exact direction")


def cmd_golden(tsep, cell, golden, exit_code, method, schema_path):
    rc, out, err = run([tsep, "cell", cell, "--method", method, "--json"])
    expect(rc == int(exit_code), f"exit code {rc}, expected {exit_code}; stderr: {err}")
    expect(err == "", f"stderr is not empty: {err!r}")
    expect(out.endswith("\n") and out.count("\n") == 1,
           f"stdout is not one document plus a newline: {out!r}")
    doc = json.loads(out)  # raises on anything after the document
    with open(schema_path, encoding="utf-8") as f:
        errors = schema_check.validate(doc, json.load(f))
    expect(not errors, "not valid against the schema: " + "; ".join(errors))
    expect(doc["method"] == method, f"method {doc['method']!r}")
    expect((doc["verdict"] == "unbounded") == (rc == 0), "exit code and verdict disagree")
    check_certificate(cell, doc)
    compare_golden(normalise(doc), golden)


def compare_golden(got, golden):
    """Compares a normalised document with its golden file, or rewrites the file when
    TSEP_UPDATE_GOLDEN=1."""
    if os.environ.get("TSEP_UPDATE_GOLDEN") == "1":
        text = json.dumps(got, indent=2)
        # Arrays of numbers or strings on one line, for golden files a person can read.
        text = re.sub(r"\[\s+([^\[\]{}]*?)\s+\]",
                      lambda m: "[" + re.sub(r",\s+", ", ", m.group(1)) + "]", text)
        with open(golden, "w", encoding="utf-8") as f:
            f.write(text + "\n")
        print(f"updated {golden}")
        return
    with open(golden, encoding="utf-8") as f:
        want = json.load(f)
    if got != want:
        raise Failure("output differs from " + golden + "\n  got:  " + json.dumps(got) +
                      "\n  want: " + json.dumps(want))


def cmd_error(tsep, exit_code, needle, *args):
    rc, out, err = run([tsep, *args])
    expect(rc == int(exit_code), f"exit code {rc}, expected {exit_code}; stderr: {err!r}")
    expect(out == "", f"stdout is not empty: {out!r}")
    lines = err.splitlines()
    expect(len(lines) == 1 and err.endswith("\n"), f"stderr is not one line: {err!r}")
    expect(lines[0].startswith("tsep: error: "), f"stderr: {err!r}")
    expect(needle in lines[0], f"{needle!r} not in {lines[0]!r}")


def cmd_human(tsep, cell, exit_code, *want_lines):
    rc, out, err = run([tsep, "cell", cell])
    expect(rc == int(exit_code), f"exit code {rc}, expected {exit_code}; stderr: {err!r}")
    expect(err == "", f"stderr is not empty: {err!r}")
    lines = out.splitlines()
    for want in want_lines:
        expect(want in lines, f"line {want!r} missing from:\n{out}")
    expect(not out.lstrip().startswith("{"), "the report is JSON")


def cmd_version(tsep):
    rc, out, err = run([tsep, "--version"])
    expect(rc == 0 and err == "", f"exit code {rc}, stderr {err!r}")
    expect(out.startswith("tsep 0.1.0") and "ABI 1" in out and out.count("\n") == 1,
           f"--version printed {out!r}")


def cmd_full_stdout(tsep, cell):
    with open("/dev/full", "wb") as full:
        rc, _, err = run([tsep, "cell", cell, "--json"], stdout=full)
    expect(rc == 70, f"exit code {rc}, expected 70")
    expect(err.startswith("tsep: error: ") and err.count("\n") == 1, f"stderr: {err!r}")


def load_valid_documents(schema_path, files):
    """The schema and the documents of files, each checked to be valid against it."""
    with open(schema_path, encoding="utf-8") as f:
        schema = json.load(f)
    expect(files, "no documents given")
    docs = []
    for path in files:
        with open(path, encoding="utf-8") as f:
            doc = json.load(f)
        errors = schema_check.validate(doc, schema)
        expect(not errors, f"{path}: " + "; ".join(errors))
        docs.append(doc)
    return schema, docs


def cmd_schema(schema_path, *files):
    schema, docs = load_valid_documents(schema_path, files)
    # The validator must see real mistakes, or the check above proves nothing.
    unbounded = next(d for d in docs if d["verdict"] == "unbounded")
    bounded = next(d for d in docs if d["verdict"] != "unbounded")
    broken = []
    for mutate in (
        lambda d: d.update(schema="tsep-result"),
        lambda d: d.update(schema_version=2),
        lambda d: d.update(verdict="separable"),
        lambda d: d.update(method="fast"),
        lambda d: d.pop("direction"),
        lambda d: d.update(direction_exact=["1.5"] * len(d["direction"])),
        lambda d: d["stats"].update(lp_solves=-1),
        lambda d: d["stats"].update(lp_solves="3"),
        lambda d: d["stats"].pop("seconds"),
        lambda d: d.update(verified="yes"),
        lambda d: d.update(direction=None),  # unbounded needs a direction
    ):
        doc = copy.deepcopy(unbounded)
        mutate(doc)
        broken.append(doc)
    doc = copy.deepcopy(bounded)
    doc["direction"] = [1.0]
    broken.append(doc)
    for doc in broken:
        expect(schema_check.validate(doc, schema), "the validator accepted " + json.dumps(doc))
    print(f"{len(files)} documents valid ({schema_check.backend()}); "
          f"{len(broken)} broken ones rejected")


# ---- tsep check ------------------------------------------------------------------------------


def read_assembly(path):
    """Part names and fixed flags of a tsep-assembly file."""
    with open(path, encoding="utf-8") as f:
        doc = json.load(f)
    return [p["name"] for p in doc["parts"]], [bool(p.get("fixed", False)) for p in doc["parts"]]


def option_values(args, name):
    return [args[i + 1] for i, a in enumerate(args[:-1]) if a == name]


def check_plan(assembly_path, doc, extra_fixed=()):
    """What a user can check alone of a single/oneshot answer, in exact fractions: every moving
    part translates by the same positive multiple of its velocity (one straight simultaneous
    motion), parts that rest have velocity zero, fixed parts never move, the groups partition
    the parts, and hands counts the distinct non-zero velocities. Sequence and expand plans:
    check_sequence_plan; disassemble: check_disassembly (every node's plan, exactly)."""
    if doc["query"] == "disassemble":
        check_disassembly(assembly_path, doc, extra_fixed)
        return
    expect(doc["disassembly"] is None, "a disassembly tree from another query")
    names, fixed = read_assembly(assembly_path)
    expect(doc["parts"] == names, f"parts {doc['parts']} differ from the file's {names}")
    held = {n for n, f in zip(names, fixed) if f} | set(extra_fixed)
    if not held:
        held = {names[0]}  # CONTRACT.md section 1: the first part rests when none is fixed
    if doc["verdict"] != "separable":
        expect(doc["plan"] is None and doc["velocities"] is None and doc["groups"] == [],
               "a plan, velocities or groups without a separable verdict")
        expect(doc["verified"] is False, "verified without a plan")
        expect((doc["reason"] is None) == (doc["verdict"] == "not_separable"),
               "reason must be set exactly when undecided")
        return
    expect(doc["verified"] is True, "a separable plan that is not verified")
    expect(doc["reason"] is None, "a reason for a decided verdict")
    steps = doc["plan"]["steps"]
    if doc["query"] in ("sequence", "expand", "overlap"):
        check_sequence_plan(names, held, doc)
        return
    expect(len(steps) == 1, f"{len(steps)} steps, single and oneshot plans have one")
    d = doc["dimension"]
    vel = {n: [Fraction(x) for x in v] for n, v in doc["velocities"].items()}
    expect(set(vel) == set(names), "velocities do not name every part")
    moved = set()
    scale = None
    for move in steps[0]["moves"]:
        part, t = move["part"], [Fraction(x) for x in move["translation"]]
        expect(part in names and part not in moved, f"bad or repeated move of {part!r}")
        expect(part not in held, f"fixed part {part!r} moves")
        moved.add(part)
        v = vel[part]
        expect(len(t) == d and len(v) == d, f"{part}: vectors of the wrong length")
        k = next((i for i in range(d) if v[i] != 0), None)
        expect(k is not None, f"{part} moves with zero velocity")
        s = t[k] / v[k]
        expect(s > 0 and all(t[i] == s * v[i] for i in range(d)),
               f"{part}: translation {move['translation']} is not a positive multiple of "
               f"velocity {doc['velocities'][part]}")
        expect(scale is None or s == scale, f"{part}: moves {s} times its velocity, others {scale}")
        scale = s
    for n in names:
        if n not in moved:
            expect(all(x == 0 for x in vel[n]), f"{n} has a velocity but does not move")
    expect(moved, "a separable plan that moves nothing")
    hands = {tuple(vel[n]) for n in moved}
    expect(doc["hands"] == len(hands), f"hands {doc['hands']}, distinct velocities {len(hands)}")
    flat = [n for g in doc["groups"] for n in g]
    expect(sorted(flat) == sorted(names) and len(doc["groups"]) >= 2,
           f"groups {doc['groups']} do not partition the parts into at least two")
    for g in doc["groups"]:
        expect(len({tuple(vel[n]) for n in g}) == 1, f"group {g} mixes velocities")


def check_sequence_plan(names, held, doc):
    """A sequence plan: steps of moves of named, non-fixed parts (each at most once per step,
    never all zero); no velocities or hands; the groups partition the parts into at least two,
    and within a group every part makes the same last move (they leave together)."""
    expect(doc["velocities"] is None and doc["hands"] is None,
           "velocities or hands in a sequence answer")
    steps = doc["plan"]["steps"]
    expect(len(steps) >= 1, "a separable sequence plan without steps")
    d = doc["dimension"]
    for k, step in enumerate(steps):
        seen = set()
        expect(step["moves"], f"step {k} moves nothing")
        for move in step["moves"]:
            part, t = move["part"], [Fraction(x) for x in move["translation"]]
            expect(part in names and part not in seen, f"step {k}: bad or repeated move of {part!r}")
            expect(part not in held, f"step {k}: fixed part {part!r} moves")
            expect(len(t) == d and any(x != 0 for x in t), f"step {k}: {part} has a bad translation")
            seen.add(part)
    last = {m["part"]: tuple(Fraction(x) for x in m["translation"]) for m in steps[-1]["moves"]}
    zero = tuple([Fraction(0)] * d)
    flat = [n for g in doc["groups"] for n in g]
    expect(sorted(flat) == sorted(names) and len(doc["groups"]) >= 2,
           f"groups {doc['groups']} do not partition the parts into at least two")
    for g in doc["groups"]:
        expect(len({last.get(n, zero) for n in g}) == 1, f"group {g} does not leave together")


def exact_sum(x, t, where):
    """x + t in doubles, which must be the exact sum (the sub-assembly of a disassembly node is
    written with translated coordinates, and the plan checker reads them as doubles)."""
    got = float(x) + float(t)
    expect(Fraction(got) == Fraction(float(x)) + Fraction(float(t)),
           f"{where}: {x!r} + {t!r} is not exact in doubles; the node cannot be checked")
    return got


def translated_part(part, t):
    """A 2D part of a tsep-assembly document translated by t = (tx, ty), exactly."""
    part = copy.deepcopy(part)
    where = f"part {part['name']!r}"

    def ring(r):
        return [[exact_sum(p[0], t[0], where), exact_sum(p[1], t[1], where)] for p in r]

    def region(poly):
        out = {"outer": ring(poly["outer"])}
        if "holes" in poly:
            out["holes"] = [ring(h) for h in poly["holes"]]
        return out

    if "boxes" in part:
        part["boxes"] = [[exact_sum(b[0], t[0], where), exact_sum(b[1], t[1], where),
                          exact_sum(b[2], t[0], where), exact_sum(b[3], t[1], where)]
                         for b in part["boxes"]]
    if "polygon" in part:
        part["polygon"] = region(part["polygon"])
    if "polygons" in part:
        part["polygons"] = [region(p) for p in part["polygons"]]
    return part


def check_disassembly(assembly_path, doc, extra_fixed=()):
    """A disassemble answer: the tree of CONTRACT.md section 4, node by node. Every node's parts
    are split exactly into its children's; a single part is a separable leaf without a plan; a
    stuck or undecided group a leaf without a plan; a separable group of two or more parts has
    at least two children and a plan that passes check_sequence_plan and the independent exact
    checker on the node's parts alone, each translated first by the moves of its ancestors'
    plans. The verdict follows from the leaves; the top-level groups and plan are the root's."""
    with open(assembly_path, encoding="utf-8") as f:
        assembly = json.load(f)
    names, fixed = read_assembly(assembly_path)
    expect(doc["parts"] == names, f"parts {doc['parts']} differ from the file's {names}")
    expect(doc["velocities"] is None and doc["hands"] is None,
           "velocities or hands in a disassemble answer")
    root = doc["disassembly"]
    expect(isinstance(root, dict), "no disassembly tree")
    expect(root["parts"] == names, f"the root's parts {root['parts']} are not all parts")
    user_fixed = {n for n, f in zip(names, fixed) if f} | set(extra_fixed)
    by_name = {p["name"]: p for p in assembly["parts"]}
    zero = (Fraction(0), Fraction(0))
    leaves = []  # (verdict, parts)

    def visit(node, pos, path):
        parts, verdict, plan, children = (node["parts"], node["verdict"], node["plan"],
                                          node["children"])
        expect(parts and len(set(parts)) == len(parts), f"{path}: bad parts {parts}")
        if verdict != "separable" or len(parts) == 1:
            expect(plan is None and children == [],
                   f"{path}: a leaf ({verdict}, {len(parts)} parts) with a plan or children")
            expect(verdict == "separable" or len(parts) >= 2, f"{path}: a single part is stuck")
            leaves.append((verdict, parts))
            return
        expect(len(children) >= 2, f"{path}: a separable group with {len(children)} children")
        groups = [c["parts"] for c in children]
        flat = [n for g in groups for n in g]
        expect(sorted(flat) == sorted(parts), f"{path}: children {groups} do not partition {parts}")
        expect(plan is not None and plan["steps"], f"{path}: a separable group without a plan")
        held = user_fixed & set(parts) or {parts[0]}
        sub_doc = {"schema": "tsep-result", "query": "sequence", "dimension": 2, "parts": parts,
                   "verdict": "separable", "reason": None, "groups": groups, "plan": plan,
                   "velocities": None, "hands": None}
        try:
            check_sequence_plan(parts, held, sub_doc)
        except Failure as e:
            raise Failure(f"{path}: {e}")
        # The node's parts alone, where the ancestors' plans left them.
        sub_assembly = {"format": "tsep-assembly", "version": 1, "dimension": 2,
                        "tolerance": assembly.get("tolerance", 0.0),
                        "parts": [translated_part(by_name[n], [float(c) for c in pos[n]])
                                  for n in parts]}
        problem = plan_check_2d.check_plan(sub_assembly, sub_doc,
                                           extra_fixed=[n for n in extra_fixed if n in parts])
        expect(problem is None, f"{path} {parts}: the independent plan check fails: {problem}")
        end = dict(pos)
        for step in plan["steps"]:
            for m in step["moves"]:
                t = [Fraction(x) for x in m["translation"]]
                end[m["part"]] = (end[m["part"]][0] + t[0], end[m["part"]][1] + t[1])
        for n in parts:
            # Positions are kept as the plans' double sums; they must stay doubles.
            expect(all(Fraction(float(c)) == c for c in end[n]),
                   f"{path}: the placement of {n!r} is not a pair of doubles")
        for k, child in enumerate(children):
            visit(child, end, f"{path}.{k}")

    visit(root, {n: zero for n in names}, "root")
    if any(v == "not_separable" for v, _ in leaves):
        want = "not_separable"
    elif all(v == "separable" for v, _ in leaves):
        want = "separable"
    else:
        want = "undecided"
    expect(doc["verdict"] == want, f"verdict {doc['verdict']!r}, the leaves say {want!r}")
    expect((doc["reason"] is None) == (want != "undecided"),
           "reason must be set exactly when undecided")
    if root["verdict"] == "separable":
        expect(doc["groups"] == [c["parts"] for c in root["children"]],
               "the top-level groups are not the root's children")
        expect(doc["plan"] == root["plan"], "the top-level plan is not the root's")
        expect(doc["verified"] is True, "the root's plan is not verified")
    else:
        expect(doc["plan"] is None and doc["groups"] == [] and doc["verified"] is False,
               "a plan or groups though the root does not come apart")


def one_document(out, err, rc, exit_code):
    expect(rc == int(exit_code), f"exit code {rc}, expected {exit_code}; stderr: {err}")
    expect(err == "", f"stderr is not empty: {err!r}")
    expect(out.endswith("\n") and out.count("\n") == 1,
           f"stdout is not one document plus a newline: {out!r}")
    return json.loads(out)


VERDICT_EXIT = {"separable": 0, "not_separable": 1, "undecided": 2}


def cmd_check_golden(tsep, assembly, golden, exit_code, query, schema_path):
    plan_path = os.path.join(os.environ.get("TMPDIR", "/tmp"),
                             f"tsep_plan_{os.getpid()}_{os.path.basename(golden)}")
    # "min_hands": the oneshot query with --min-hands.
    min_hands = query == "min_hands"
    extra = ["--min-hands"] if min_hands else []
    query = "oneshot" if min_hands else query
    try:
        rc, out, err = run([tsep, "check", assembly, "--query", query, "--json",
                            "--plan-out", plan_path, *extra])
        doc = one_document(out, err, rc, exit_code)
        with open(plan_path, encoding="utf-8") as f:
            expect(f.read() == out, "the --plan-out file differs from stdout")
    finally:
        if os.path.exists(plan_path):
            os.remove(plan_path)
    with open(schema_path, encoding="utf-8") as f:
        errors = schema_check.validate(doc, json.load(f))
    expect(not errors, "not valid against the schema: " + "; ".join(errors))
    expect(doc["query"] == query, f"query {doc['query']!r}")
    expect(VERDICT_EXIT[doc["verdict"]] == rc, "exit code and verdict disagree")
    check_plan(assembly, doc)
    if doc["verdict"] == "separable" and query != "disassemble":
        # The collision check of an independent program (exact fractions, its own convex pieces;
        # for disassemble, check_plan ran it on every node).
        with open(assembly, encoding="utf-8") as f:
            problem = plan_check_2d.check_plan(json.load(f), doc)
        expect(problem is None, f"the independent plan check fails: {problem}")
    if min_hands and doc["verdict"] == "separable":
        expect(doc["hands_minimal"] is True, "the fewest hands are not proven")
    elif not min_hands:
        expect(doc["hands_minimal"] is None, "hands_minimal without --min-hands")
    compare_golden(normalise(doc), golden)


def cmd_check_run(tsep, exit_code, verdict, *args):
    rc, out, err = run([tsep, "check", *args, "--json"])
    doc = one_document(out, err, rc, exit_code)
    expect(doc["verdict"] == verdict, f"verdict {doc['verdict']!r}, expected {verdict!r}")
    query = option_values(list(args), "--query")
    target = option_values(list(args), "--target")
    want_query = query[0] if query else "disassemble"  # CONTRACT.md section 3: the default
    if target and want_query == "disassemble":
        want_query = "sequence"  # docs/cli.md: with a target, the sequence that frees it
    expect(doc["query"] == want_query, f"query {doc['query']!r}, expected {want_query!r}")
    check_plan(args[0], doc, option_values(list(args), "--fixed"))
    bound = option_values(list(args), "--max-groups")
    if bound and verdict == "separable":
        check_group_bound(doc, int(bound[0]))
    if bound and verdict == "undecided" and want_query != "oneshot":
        expect(doc["reason"] == "group_bound", f"reason {doc['reason']!r}, expected group_bound")
    if target and verdict == "separable" and want_query == "single":
        # Kept to what holds under every reading of --target: the target is among the movers.
        moves = doc["plan"]["steps"][0]["moves"]
        expect(any(m["part"] == target[0] for m in moves),
               f"the plan does not move the target {target[0]!r}")
    elif target and verdict == "separable":
        # Sequences: the target ends alone, apart from every other part (the plan was checked).
        expect([target[0]] in doc["groups"],
               f"the target {target[0]!r} is not a group of its own: {doc['groups']}")
    return doc


def cmd_check_run_3d(tsep, exit_code, verdict, *args):
    doc = cmd_check_run(tsep, exit_code, verdict, *args)
    expect(doc["dimension"] == 3, f"dimension {doc['dimension']}")
    if doc["verdict"] != "separable":
        return
    tolerance = option_values(list(args), "--tolerance")
    with open(args[0], encoding="utf-8") as f:
        assembly = json.load(f)
    problem = plan_check_3d.check_plan(assembly, doc,
                                       Fraction(float(tolerance[0])) if tolerance else None,
                                       option_values(list(args), "--fixed"))
    expect(problem is None, f"the independent 3D plan check fails: {problem}")


def check_group_bound(doc, bound):
    """--max-groups N: no step of the plan (or of any disassembly node's plan) moves more than N
    groups, counted as distinct non-zero translations."""
    plans = [doc["plan"]] if doc["plan"] else []
    nodes = [doc["disassembly"]] if doc["disassembly"] else []
    while nodes:
        n = nodes.pop()
        if n.get("plan"):
            plans.append(n["plan"])
        nodes.extend(n.get("children", []))
    expect(plans, "a separable answer without a plan")
    for plan in plans:
        for k, step in enumerate(plan["steps"]):
            groups = {tuple(m["translation"]) for m in step["moves"] if any(m["translation"])}
            expect(len(groups) <= bound, f"step {k} moves {len(groups)} groups, --max-groups {bound}")


def cmd_check_human(tsep, exit_code, lines, *args):
    rc, out, err = run([tsep, "check", *args])
    expect(rc == int(exit_code), f"exit code {rc}, expected {exit_code}; stderr: {err!r}")
    expect(err == "", f"stderr is not empty: {err!r}")
    got = out.splitlines()
    for want in lines.split("|"):
        expect(want in got, f"line {want!r} missing from:\n{out}")
    expect(not out.lstrip().startswith("{"), "the report is JSON")


def cmd_progress_pty(tsep, assembly, *args):
    import pty
    import select
    master, slave = pty.openpty()
    try:
        proc = subprocess.Popen([tsep, "check", assembly, *args, "--json"],
                                stdout=subprocess.PIPE, stderr=slave)
        os.close(slave)
        slave = None
        err = b""
        while True:
            ready, _, _ = select.select([master], [], [], 60)
            expect(ready, "no output on the terminal for 60 s")
            try:
                chunk = os.read(master, 4096)
            except OSError:  # EIO: the child closed its end
                break
            if not chunk:
                break
            err += chunk
        out = proc.stdout.read().decode("utf-8")
        rc = proc.wait(timeout=60)
    finally:
        if slave is not None:
            os.close(slave)
        os.close(master)
    text = err.decode("utf-8", errors="replace")
    expect(re.search(r"\r  cells \d+, door tests \d+, \d+\.\d s", text),
           f"no progress line on the terminal: {text!r}")
    # Cleared at the end: the last thing written is a carriage return after blanks.
    expect(re.search(r"\r +\r$", text), f"the progress line is not cleared: {text!r}")
    expect(out.endswith("\n") and out.count("\n") == 1, f"stdout is not one document: {out!r}")
    doc = json.loads(out)
    expect(VERDICT_EXIT[doc["verdict"]] == rc, f"exit code {rc}, verdict {doc['verdict']}")


def cmd_interrupt(tsep, exit_code, want, assembly, *args):
    import signal
    import time
    proc = subprocess.Popen([tsep, "check", assembly, *args], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE)
    try:
        time.sleep(1.0)
        expect(proc.poll() is None, "the search ended before Ctrl-C; take a longer one")
        proc.send_signal(signal.SIGINT)
        start = time.monotonic()
        out, err = proc.communicate(timeout=30)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    waited = time.monotonic() - start
    out, err = out.decode("utf-8"), err.decode("utf-8", errors="replace")
    expect(proc.returncode == int(exit_code),
           f"exit code {proc.returncode}, expected {exit_code}; stderr: {err!r}")
    expect(err == "", f"stderr is not empty: {err!r}")
    expect(waited < 10, f"it took {waited:.1f} s to stop after Ctrl-C")
    if "--json" in args:
        doc = json.loads(out)
        expect(doc["verdict"] == "undecided" and doc["reason"] == want,
               f"verdict {doc['verdict']!r}, reason {doc['reason']!r}")
        check_plan(assembly, doc)
    else:
        expect(want in out.splitlines(), f"line {want!r} missing from:\n{out}")


def voxel_assembly(converted_path, names):
    """A 3D tsep-assembly document of unit boxes from a converted puzzle (its pieces' voxels in
    order), with the part names tsep gave them; nothing fixed, as the reader makes it."""
    with open(converted_path, encoding="utf-8") as f:
        pieces = json.load(f)["pieces"]
    expect(len(pieces) == len(names), f"{len(names)} parts, the converted file has {len(pieces)}")
    parts = [{"name": n, "boxes": [[x, y, z, x + 1, y + 1, z + 1] for x, y, z in p["voxels"]]}
             for n, p in zip(names, pieces)]
    return {"format": "tsep-assembly", "version": 1, "dimension": 3, "units": "unit",
            "tolerance": 0.0, "parts": parts}


def cmd_check_puzzle(tsep, exit_code, converted, names, *args):
    rc, out, err = run([tsep, "check", *args, "--json"])
    doc = one_document(out, err, rc, exit_code)
    expect(VERDICT_EXIT[doc["verdict"]] == rc, "exit code and verdict disagree")
    expect(doc["dimension"] == 3, f"dimension {doc['dimension']}")
    want = names.split("|")
    expect(doc["parts"] == want, f"parts {doc['parts']}, expected {want}")
    if doc["verdict"] != "separable":
        return
    expect(doc["verified"] is True, "a separable plan that is not verified")
    if doc["query"] in ("sequence", "expand"):
        check_sequence_plan(want, {want[0]}, doc)
    problem = plan_check_3d.check_plan(voxel_assembly(converted, want), doc)
    expect(problem is None, f"the independent 3D plan check fails: {problem}")


def cmd_check_key(tsep, converted, puz):
    rc, out, err = run([tsep, "check", puz, "--query", "single", "--json"])
    doc = one_document(out, err, rc, 0)
    expect(doc["verdict"] == "separable" and doc["verified"] is True, f"verdict {doc['verdict']}")
    names = doc["parts"]
    moves = doc["plan"]["steps"][0]["moves"]
    moving = {m["part"] for m in moves}
    key = {"piece 1"}
    expect(moving == key or moving == set(names) - key,
           f"the moving set {sorted(moving)} is neither the key nor all but the key")
    for m in moves:
        expect(sum(1 for c in m["translation"] if c != 0) == 1,
               f"{m['part']} moves by {m['translation']}, not along one axis")
    problem = plan_check_3d.check_plan(voxel_assembly(converted, names), doc)
    expect(problem is None, f"the independent 3D plan check fails: {problem}")
    rc, out, err = run([tsep, "check", puz, "--query", "single", "--target", "piece 2", "--json"])
    doc = one_document(out, err, rc, 1)
    expect(doc["verdict"] == "not_separable", f"--target 'piece 2': verdict {doc['verdict']}")


def burrtools_moves(doc):
    """(steps, axis moves) of every plan in the document (docs/cli.md)."""
    plans = []

    def visit(node):
        if node["plan"] is not None:
            plans.append(node["plan"])
        for child in node["children"]:
            visit(child)

    if doc["disassembly"] is not None:
        visit(doc["disassembly"])
    elif doc["plan"] is not None:
        plans.append(doc["plan"])
    steps = axis = 0
    for plan in plans:
        for step in plan["steps"]:
            vectors = {tuple(m["translation"]) for m in step["moves"]}
            vectors = {v for v in vectors if any(x != 0 for x in v)}
            if vectors:
                steps += 1
                axis += sum(sum(1 for x in v if x != 0) for v in vectors)
    return steps, axis


def cmd_check_moves(tsep, exit_code, *args):
    rc, out, err = run([tsep, "check", *args, "--json"])
    doc = one_document(out, err, rc, exit_code)
    expect(doc["dimension"] == 3, "the moves line is for 3D plans")
    steps, axis = burrtools_moves(doc)
    expect(steps > 0, "no plan moves anything: take another assembly")
    rc, out, err = run([tsep, "check", *args])
    expect(rc == int(exit_code), f"exit code {rc} without --json; stderr: {err!r}")
    plural = lambda n, what: f"{n} {what}" + ("" if n == 1 else "s")  # noqa: E731
    want = (f"moves: {plural(steps, 'step')}; {plural(axis, 'axis move')} "
            "(BurrTools counting: a group sliding along one axis)")
    expect(want in out.splitlines(), f"line {want!r} missing from:\n{out}")
    expect(re.search(r"^  .*: translation \([^,]+, [^,]+, [^,]+\)$|by \([^,]+, [^,]+, [^,]+\)",
                     out, re.M), f"no translation with three components in:\n{out}")


def cmd_result_schema(schema_path, *files):
    schema, docs = load_valid_documents(schema_path, files)
    separable = next(d for d in docs if d["verdict"] == "separable")
    stuck = next(d for d in docs if d["verdict"] == "not_separable")
    broken = []
    for mutate in (
        lambda d: d.update(schema="tsep-cell-result"),
        lambda d: d.update(schema_version=2),
        lambda d: d.update(verdict="bounded"),
        lambda d: d.update(query="fastest"),
        lambda d: d.update(dimension=4),
        lambda d: d.pop("plan"),
        lambda d: d.update(plan=None),  # separable needs its plan
        lambda d: d.update(reason="time_limit"),  # a reason only when undecided
        lambda d: d["plan"]["steps"][0]["moves"][0].update(translation="up"),
        lambda d: d["plan"]["steps"][0]["moves"][0].pop("part"),
        lambda d: d.update(groups=[[1]]),
        lambda d: d.update(hands=-1),
        lambda d: d.update(verified="yes"),
        lambda d: d["stats"].update(cells=-1),
        lambda d: d["stats"].pop("seconds"),
        lambda d: d["velocities"].update(x="fast"),
    ):
        doc = copy.deepcopy(separable)
        mutate(doc)
        broken.append(doc)
    for mutate in (
        lambda d: d.update(verdict="undecided"),  # undecided needs a reason
        lambda d: d.update(verified=True),  # no plan, nothing verified
    ):
        doc = copy.deepcopy(stuck)
        mutate(doc)
        broken.append(doc)
    for doc in broken:
        expect(schema_check.validate(doc, schema), "the validator accepted " + json.dumps(doc))
    print(f"{len(files)} documents valid ({schema_check.backend()}); "
          f"{len(broken)} broken ones rejected")


def main(argv):
    commands = {"golden": cmd_golden, "error": cmd_error, "human": cmd_human,
                "version": cmd_version, "full_stdout": cmd_full_stdout, "schema": cmd_schema,
                "check_golden": cmd_check_golden, "check_run": cmd_check_run,
                "check_run_3d": cmd_check_run_3d,
                "check_human": cmd_check_human, "result_schema": cmd_result_schema,
                "progress_pty": cmd_progress_pty, "interrupt": cmd_interrupt,
                "check_puzzle": cmd_check_puzzle, "check_moves": cmd_check_moves,
                "check_key": cmd_check_key}
    if len(argv) < 2 or argv[1] not in commands:
        print(__doc__, file=sys.stderr)
        return 2
    try:
        commands[argv[1]](*argv[2:])
    except Failure as e:
        print("FAIL: " + str(e), file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
