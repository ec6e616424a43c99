"""Clearance required per pair (docs/overlap.md) on families whose answer is known by
construction, each plan checked by the independent exact checkers of tests/tools with the
clearance:

- the necks of examples/2d/clearance_neck.json and examples/3d/clearance_neck_3d.json: the peg
  has 1/4 on each side in the neck, so it leaves with every clearance up to 1/4 (single,
  sequence, disassemble; the plan keeps the clearance, and fails the checker with a little
  more), and not with 1/4 + 2^-20; with 1 the start keeps it and the peg is stuck, with 1.5 the
  file is bad input (exit 65, the pair named). The file's rule and --clearance give the same;
- a block in a slanted slot (faces on x + y = 4 and 5, block on x + y = 4.25..4.75, convex
  pieces: the lazy obstacles' facet tests on grown pieces): the cube of clearance c widens the
  block by 2c along x + y, so 1/8 is separable and 1/8 + 2^-20 is bad input at the start;
- the overlap query never relaxes a clearance pair: not separable after one search;
- usage: --clearance malformed, not > 0, with --pair-tolerance for the same pair; a file rule
  with a clearance and a tolerance.

    clearance_test.py TSEP SOURCE_DIR
"""
import json
import os
import subprocess
import sys
import tempfile
from fractions import Fraction

SRC = sys.argv[2]
sys.path.insert(0, os.path.join(SRC, "tests", "tools"))
sys.path.insert(0, os.path.join(SRC, "examples", "2d"))
import gen_clearance  # noqa: E402
import plan_check_2d  # noqa: E402
import plan_check_3d  # noqa: E402

sys.path.insert(0, os.path.join(SRC, "tests", "cli"))
import schema_check  # noqa: E402

with open(os.path.join(SRC, "docs", "schema", "tsep-result.schema.json")) as _f:
    SCHEMA = json.load(_f)

TINY = 2.0 ** -20


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


def run(tsep, path, *args):
    p = subprocess.run([tsep, "check", path, "--json", *args], capture_output=True, text=True)
    doc = json.loads(p.stdout) if p.stdout.strip() else None
    if doc is not None:
        errors = schema_check.validate(doc, SCHEMA)
        if errors:
            fail(f"{path} {args}: not a valid tsep-result: {errors[:3]}")
    return p.returncode, doc, p.stderr


def without_rules(doc):
    out = dict(doc)
    out.pop("pairs", None)
    return out


def check_neck(tsep, path, checker, name):
    with open(path) as f:
        doc = json.load(f)
    bare = without_rules(doc)
    tmp = tempfile.mkdtemp()
    bare_path = os.path.join(tmp, os.path.basename(path))
    with open(bare_path, "w") as f:
        json.dump(bare, f)
    pair = ("frame", "P")
    for query in ("single", "sequence", "disassemble"):
        # The file's rule (1/4) and the same from the command line.
        for where, args in ((path, ()), (bare_path, ("--clearance", "frame:P=0.25"))):
            rc, res, err = run(tsep, where, "--query", query, *args)
            if rc != 0 or res["verdict"] != "separable" or not res["verified"]:
                fail(f"{name} {query} {args}: exit {rc}, {err}")
            e = checker.check_plan(bare, res, clearances={pair: Fraction(1, 4)})
            if e is not None:
                fail(f"{name} {query} {args}: the plan does not keep the clearance: {e}")
            if checker.check_plan(bare, res, clearances={pair: Fraction(1, 4) + TINY}) is None:
                fail(f"{name} {query}: the plan keeps more than the clearance 1/4, impossible")
        # Just above the neck's gap: stuck. A clearance of 1: kept at the start, stuck.
        for c in (0.25 + TINY, 1.0):
            rc, res, err = run(tsep, bare_path, "--query", query, "--clearance", f"frame:P={c!r}")
            if rc != 1 or res["verdict"] != "not_separable" or res["plan"] is not None:
                fail(f"{name} {query} clearance {c}: exit {rc}, {err}")
        # Smaller clearances: separable, the plan keeps them.
        rc, res, err = run(tsep, bare_path, "--query", query, "--clearance", "frame:P=0.125")
        if rc != 0 or checker.check_plan(bare, res, clearances={pair: Fraction(1, 8)}):
            fail(f"{name} {query} clearance 1/8: exit {rc}, {err}")
    # Closer than the clearance at the start.
    p = subprocess.run([tsep, "check", bare_path, "--clearance", "frame:P=1.5"],
                       capture_output=True, text=True)
    want = 'parts closer than their clearance: "frame" and "P" (clearance 1.5 mm)'
    if p.returncode != 65 or want not in p.stderr or p.stdout:
        fail(f"{name} clearance 1.5: exit {p.returncode}, {p.stderr!r}")
    # The overlap query keeps a clearance pair apart: the first search is the proof.
    rc, res, err = run(tsep, bare_path, "--query", "overlap", "--clearance", f"frame:P={0.25 + TINY!r}")
    o = res["overlap"] if res else None
    if rc != 1 or o is None or o["total"] is not None or o["searches"] != 1 or \
            o["lower"] != o["bound"]:
        fail(f"{name} overlap: exit {rc}, {o}, {err}")
    print(f"ok {name}")


SLOT = {
    "format": "tsep-assembly", "version": 1, "dimension": 3,
    "parts": [
        {"name": "base", "fixed": True, "convex_pieces": [
            {"vertices": [[-10, -10, -1], [10, -10, -1], [-10, 10, -1], [10, 10, -1],
                          [-10, -10, 0], [10, -10, 0], [-10, 10, 0], [10, 10, 0]]},
            {"vertices": [[0, 0, 0], [4, 0, 0], [0, 4, 0], [0, 0, 2], [4, 0, 2], [0, 4, 2]]},
            {"vertices": [[5, 0, 0], [9, 0, 0], [0, 9, 0], [0, 5, 0], [5, 0, 2], [9, 0, 2],
                          [0, 9, 2], [0, 5, 2]]},
            {"vertices": [[-1, -1, 2], [10, -1, 2], [-1, 10, 2], [10, 10, 2], [-1, -1, 3],
                          [10, -1, 3], [-1, 10, 3], [10, 10, 3]]}]},
        {"name": "block", "convex_pieces": [
            {"vertices": [[2.25, 2, 0.5], [3.25, 1, 0.5], [3.75, 1, 0.5], [2.75, 2, 0.5],
                          [2.25, 2, 1.5], [3.25, 1, 1.5], [3.75, 1, 1.5], [2.75, 2, 1.5]]}]}]}


def check_slot(tsep):
    tmp = tempfile.mkdtemp()
    path = os.path.join(tmp, "slot.json")
    with open(path, "w") as f:
        json.dump(SLOT, f)
    pair = ("base", "block")
    for c in (Fraction(1, 16), Fraction(1, 8)):
        for query in ("single", "sequence"):
            rc, res, err = run(tsep, path, "--query", query, "--clearance",
                               f"base:block={float(c)!r}")
            if rc != 0:
                fail(f"slot {query} clearance {c}: exit {rc}, {err}")
            e = plan_check_3d.check_plan(SLOT, res, clearances={pair: c})
            if e is not None:
                fail(f"slot {query} clearance {c}: the plan does not keep it: {e}")
    # In the slot the block grown by 1/8 + 2^-20 is wider than the slot already.
    p = subprocess.run([tsep, "check", path, "--clearance", f"base:block={0.125 + TINY!r}"],
                       capture_output=True, text=True)
    if p.returncode != 65 or "closer than their clearance" not in p.stderr:
        fail(f"slot 1/8 + 2^-20: exit {p.returncode}, {p.stderr!r}")
    print("ok slanted slot")


def check_usage(tsep):
    neck = os.path.join(SRC, "examples", "2d", "clearance_neck.json")
    for args, text in [(["--clearance", "frame:P"], "A:B=C"),
                       (["--clearance", "frame:P=0"], "> 0"),
                       (["--clearance", "frame:P=-1"], "> 0"),
                       (["--clearance", "frame:P=inf"], "A:B=C"),
                       (["--clearance", "frame:Q=1"], "two part names"),
                       (["--clearance", "frame:P=0.1", "--pair-tolerance", "P:frame=0.1"],
                        "allows no contact")]:
        p = subprocess.run([tsep, "check", neck, *args], capture_output=True, text=True)
        if p.returncode != 64 or text not in p.stderr or p.stdout:
            fail(f"{args}: exit {p.returncode}, {p.stderr!r}")
    tmp = tempfile.mkdtemp()
    path = os.path.join(tmp, "both.json")
    doc = gen_clearance.neck()
    doc["pairs"][0]["tolerance"] = 0.1
    with open(path, "w") as f:
        json.dump(doc, f)
    p = subprocess.run([tsep, "check", path], capture_output=True, text=True)
    if p.returncode != 65 or 'pair rule 0: a pair with a "clearance" takes no "tolerance"' \
            not in p.stderr:
        fail(f"clearance and tolerance in a file: exit {p.returncode}, {p.stderr!r}")
    print("ok usage errors")


def main():
    tsep = sys.argv[1]
    check_neck(tsep, os.path.join(SRC, "examples", "2d", "clearance_neck.json"), plan_check_2d,
               "2D neck")
    check_neck(tsep, os.path.join(SRC, "examples", "3d", "clearance_neck_3d.json"), plan_check_3d,
               "3D neck")
    check_slot(tsep)
    check_usage(tsep)


if __name__ == "__main__":
    main()
