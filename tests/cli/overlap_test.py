"""The overlap query (docs/overlap.md) on families whose needed overlap is known by
construction, each plan checked by the independent exact checkers of tests/tools:

- the peg and cover of gen_overlap.py, the peg too long by D for D = 1/4, 1/8, 3/8, 1/16:
  every contact within D / 2 and no less (proven to the resolution), total D, the pairs P with
  the frame and P with the cover; the plan is valid with the tolerance D / 2 and invalid with a
  little less;
- the 2D lock whose notch is 1/4 too narrow, the 3D lock whose groove is: total 1/4 on the pair
  lock / bolt alone, whose features are faces of those two parts;
- Fig. 6.4 d (the peg 1 longer than in 6.4 c): total 1 on the container and P, as the
  extension; Fig. 6.4 c: separable, no overlap, the sequence query's plan;
- a bound too small: not separable, no plan, proven up to the bound;
- pair rules: "overlap": false (or --no-overlap) on the frame and P leaves the cover to give
  way alone (total 1/4 there); a pair tolerance of 1/4 on the cover and P makes the assembly
  separable outright (sequence, exit 0), and the overlap query then needs none;
- usage: --max-overlap without --query overlap, a negative one, --pair-tolerance malformed.

    overlap_test.py TSEP SOURCE_DIR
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
import gen_overlap  # noqa: E402
import plan_check_2d  # noqa: E402
import plan_check_3d  # noqa: E402

sys.path.insert(0, os.path.join(SRC, "tests", "cli"))
import schema_check  # noqa: E402

with open(os.path.join(SRC, "docs", "schema", "tsep-result.schema.json")) as _f:
    SCHEMA = json.load(_f)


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


def checked(doc, res, checker, name):
    """The plan is valid with every contact relaxed by contact_max, not with a little less."""
    o = res["overlap"]
    claim = dict(res, verdict="separable")
    depth = Fraction(o["contact_max"])
    err = checker.check_plan(doc, claim, tolerance=depth)
    if err is not None:
        fail(f"{name}: the plan is not valid with tolerance {o['contact_max']}: {err}")
    if checker.check_plan(doc, claim, tolerance=depth * Fraction(99, 100)) is None:
        fail(f"{name}: the plan is valid with less than its deepest contact")
    if checker.check_plan(doc, claim, tolerance=0) is None:
        fail(f"{name}: the plan needs no overlap at all")


def expect_overlap(res, name, total, least, pairs):
    if res["verdict"] != "not_separable" or res["query"] != "overlap":
        fail(f"{name}: verdict {res['verdict']}")
    o = res["overlap"]
    if not o["minimal"] or o["least_contact_max"] != least:
        fail(f"{name}: least contact depth {o['least_contact_max']} (minimal {o['minimal']}), "
             f"expected {least}")
    if not o["lower"] < least or least - o["lower"] > 2 * o["resolution"]:
        fail(f"{name}: lower bound {o['lower']} for {least}")
    if o["total"] != total:
        fail(f"{name}: total {o['total']}, expected {total}")
    got = sorted(tuple(p["parts"]) for p in o["pairs"])
    if got != sorted(pairs):
        fail(f"{name}: pairs {got}, expected {sorted(pairs)}")
    amounts = sum(p["amount"] for p in o["pairs"])
    if amounts != o["total"] or max(p["amount"] for p in o["pairs"]) != o["max"]:
        fail(f"{name}: the total and max are not those of the pairs")
    for p in o["pairs"]:
        depth = sum(c["depth"] for c in p["contacts"])
        if depth != p["amount"] or not p["features"]:
            fail(f"{name}: pair {p['parts']}: contacts {p['contacts']}, features {p['features']}")
        if any(f["part"] not in p["parts"] for f in p["features"]):
            fail(f"{name}: pair {p['parts']}: a feature of another part")
    print(f"ok {name}: total {total}, every contact within {least}")


def main():
    tsep = sys.argv[1]
    tmp = tempfile.mkdtemp()
    # The peg and cover family.
    for d in (0.25, 0.125, 0.375, 0.0625):
        doc = gen_overlap.peg_cover(d)
        path = os.path.join(tmp, f"peg_{d}.json")
        with open(path, "w") as f:
            json.dump(doc, f)
        rc, res, err = run(tsep, path, "--query", "overlap")
        if rc != 1:
            fail(f"peg {d}: exit {rc}: {err}")
        expect_overlap(res, f"peg {d}", d, d / 2, [("frame", "P"), ("cover", "P")])
        checked(doc, res, plan_check_2d, f"peg {d}")
    # The locks, 2D and 3D: one wall, one pair.
    for rel, checker, args in [("examples/2d/lock_bolt_narrow.json", plan_check_2d, []),
                               ("examples/3d/lock_bolt_3d_narrow.json", plan_check_3d,
                                ["--max-overlap", "0.5"])]:
        path = os.path.join(SRC, rel)
        with open(path) as f:
            doc = json.load(f)
        rc, res, err = run(tsep, path, "--query", "overlap", *args)
        if rc != 1:
            fail(f"{rel}: exit {rc}: {err}")
        expect_overlap(res, rel, 0.25, 0.125, [("lock", "bolt")])
        checked(doc, res, checker, rel)
    # Fig. 6.4 d: the extension; 6.4 c: none.
    path = os.path.join(SRC, "examples/2d/fig6_4d.json")
    with open(path) as f:
        doc = json.load(f)
    rc, res, err = run(tsep, path, "--query", "overlap", "--max-overlap", "2")
    if rc != 1:
        fail(f"fig6_4d: exit {rc}: {err}")
    expect_overlap(res, "fig6_4d", 1.0, 0.5, [("container", "P")])
    checked(doc, res, plan_check_2d, "fig6_4d")
    path = os.path.join(SRC, "examples/2d/fig6_4c.json")
    rc, res, err = run(tsep, path, "--query", "overlap")
    seq = run(tsep, path, "--query", "sequence")[1]
    with open(path) as f:
        doc = json.load(f)
    o = res["overlap"]
    if (rc, res["verdict"], o["total"], o["pairs"], o["minimal"]) != (0, "separable", 0, [], True):
        fail(f"fig6_4c: exit {rc}, {res['verdict']}, {o}")
    if res["plan"] != seq["plan"] or plan_check_2d.check_plan(doc, res) is not None:
        fail("fig6_4c: not the sequence query's plan, or not valid")
    print("ok fig6_4c: separable without overlap")
    # Too small a bound: proven, no plan.
    peg = os.path.join(tmp, "peg_0.25.json")
    rc, res, err = run(tsep, peg, "--query", "overlap", "--max-overlap", "0.1")
    o = res["overlap"]
    if (rc, res["verdict"], res["plan"], o["total"], o["bound"]) != (1, "not_separable", None,
                                                                      None, 0.1):
        fail(f"bound 0.1: exit {rc}, {res['verdict']}, {o}")
    if not 0.0999 < o["lower"] <= 0.1:
        fail(f"bound 0.1: lower {o['lower']}")
    print("ok bound 0.1: none within it")
    # Pair rules, from the command line and from the file.
    rc, res, err = run(tsep, peg, "--query", "overlap", "--no-overlap", "frame:P")
    if rc != 1:
        fail(f"--no-overlap: exit {rc}: {err}")
    expect_overlap(res, "--no-overlap frame:P", 0.25, 0.25, [("cover", "P")])
    doc = gen_overlap.peg_cover(0.25)
    doc["pairs"] = [{"parts": ["P", "frame"], "overlap": False}]
    ruled = os.path.join(tmp, "peg_rule.json")
    with open(ruled, "w") as f:
        json.dump(doc, f)
    rc, res2, err = run(tsep, ruled, "--query", "overlap")
    if rc != 1 or res2["overlap"] != res["overlap"] or res2["plan"] != res["plan"]:
        fail(f"\"overlap\": false in the file: exit {rc}, not as --no-overlap: {err}")
    print("ok \"overlap\": false in the file, as --no-overlap")
    rc, res, err = run(tsep, peg, "--query", "sequence", "--pair-tolerance", "cover:P=0.25")
    if rc != 0 or res["verdict"] != "separable":
        fail(f"--pair-tolerance: exit {rc}: {err}")
    if plan_check_2d.check_plan(gen_overlap.peg_cover(0.25), res, tolerance=Fraction(1, 4)):
        fail("--pair-tolerance: the plan is not valid with that tolerance")
    # The same press fit from the file's pair rule: the same plan.
    doc = gen_overlap.peg_cover(0.25)
    doc["pairs"] = [{"parts": ["cover", "P"], "tolerance": 0.25}]
    fit = os.path.join(tmp, "peg_fit.json")
    with open(fit, "w") as f:
        json.dump(doc, f)
    rc, res2, err = run(tsep, fit, "--query", "sequence")
    if rc != 0 or res2["plan"] != res["plan"]:
        fail(f"\"tolerance\" in the file: exit {rc}, not the plan of --pair-tolerance: {err}")
    rc, res, err = run(tsep, peg, "--query", "sequence")
    if rc != 1:
        fail(f"without --pair-tolerance: exit {rc}")
    rc, res, err = run(tsep, peg, "--query", "overlap", "--pair-tolerance", "cover:P=0.25")
    if rc != 0 or res["overlap"]["total"] != 0:
        fail(f"--pair-tolerance then overlap: exit {rc}, {res and res['overlap']}")
    print("ok --pair-tolerance")
    # Tolerances that are not dyadic (as a STEP file's always are): the 3D sequence search
    # crosses off-grid doors in two steps; each plan checked with its tolerance.
    path = os.path.join(SRC, "examples/3d/lock_bolt_3d_narrow.json")
    with open(path) as f:
        doc = json.load(f)
    for t in ("0.15", "0.2", "0.3"):
        rc, res, err = run(tsep, path, "--query", "sequence", "--tolerance", t)
        if rc != 0:
            fail(f"--tolerance {t}: exit {rc}: {err}")
        err = plan_check_3d.check_plan(doc, res, tolerance=Fraction(float(t)))
        if err is not None:
            fail(f"--tolerance {t}: the plan is not valid: {err}")
    print("ok non-dyadic tolerances in 3D: plans checked")
    # Usage.
    for args, text in [(["--max-overlap", "0.1"], "--max-overlap applies"),
                       (["--query", "overlap", "--max-overlap", "-1"], "--max-overlap"),
                       (["--pair-tolerance", "cover:P"], "A:B=T"),
                       (["--pair-tolerance", "cover:nothing=1"], "two part names"),
                       (["--no-overlap", "cover:cover"], "same part")]:
        p = subprocess.run([tsep, "check", peg, *args], capture_output=True, text=True)
        if p.returncode != 64 or text not in p.stderr or p.stdout:
            fail(f"{args}: exit {p.returncode}, {p.stderr!r}")
    print("ok usage errors")


if __name__ == "__main__":
    main()
