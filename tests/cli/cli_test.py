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
"""

import copy
import json
import os
import re
import subprocess
import sys
from fractions import Fraction

import schema_check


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
    got = normalise(doc)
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


def cmd_schema(schema_path, *files):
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


def main(argv):
    commands = {"golden": cmd_golden, "error": cmd_error, "human": cmd_human,
                "version": cmd_version, "full_stdout": cmd_full_stdout, "schema": cmd_schema}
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
