"""Limits that hold. --max-memory: a limit below what the process holds already ends every
kind of query undecided, reason memory_limit, exit 2 (the 2D search, the 2D one-shot proof of
the fewest hands, the 3D pieces of a STEP file, a voxel puzzle's disassembly); a generous one
changes nothing. --time-limit on 1,000 parts: undecided soon after it.

    limits_test.py TSEP SOURCE_DIR
"""
import json
import os
import subprocess
import sys

CASES = [("examples/2d/partition_22266.json", ["--query", "sequence"]),
         ("examples/2d/fig2_2_three_hands.json", ["--query", "oneshot", "--min-hands"]),
         ("tests/data/puzzles/CubeInCage.xmpuzzle", ["--query", "disassemble"]),
         ("examples/3d/desk2.json", ["--query", "disassemble"])]
CAD = ("tests/data/cad/as1-tu-203.stp", ["--query", "expand"])


def run(tsep, path, args):
    p = subprocess.run([tsep, "check", path, "--json", *args], capture_output=True, text=True)
    return p.returncode, (json.loads(p.stdout) if p.stdout.strip() else None), p.stderr


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


def main():
    tsep, src = sys.argv[1], sys.argv[2]
    cases = list(CASES)
    if run(tsep, os.path.join(src, CAD[0]), ["--query", "single"])[0] in (0, 1, 2):
        cases.append(CAD)
    for rel, args in cases:
        path = os.path.join(src, rel)
        rc, doc, err = run(tsep, path, args + ["--max-memory", "1"])
        if rc != 2 or doc["verdict"] != "undecided" or doc["reason"] != "memory_limit":
            fail(f"{rel}: exit {rc}, {doc and (doc['verdict'], doc['reason'])}: {err}")
        if doc["plan"] and doc["plan"]["steps"]:
            fail(f"{rel}: a plan without a verdict")
        print(f"ok {rel}: undecided, memory_limit")
    # 64 GB: the same answer as without a limit.
    for rel, args in cases[:2]:
        path = os.path.join(src, rel)
        a = run(tsep, path, args + ["--max-memory", "65536", "--max-cells", "2000"])
        b = run(tsep, path, args + ["--max-cells", "2000"])
        for d in (a[1], b[1]):
            d["stats"].pop("seconds")
        if (a[0], a[1]) != (b[0], b[1]):
            fail(f"{rel}: a generous memory limit changed the answer")
    # 1,000 parts (500,000 pairs, whose pair spaces alone take longer than the limit): the
    # time limit holds while they are built, for the root and in the disassembly's groups.
    import tempfile
    import time
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "k1000.json")
        parts = [{"name": f"p{i}", "boxes": [[2.0 * i, 0.0, 2.0 * i + 1, 1.0]]}
                 for i in range(1000)]
        with open(path, "w") as f:
            json.dump({"format": "tsep-assembly", "version": 1, "dimension": 2,
                       "parts": parts}, f)
        for query in ("single", "disassemble"):
            start = time.monotonic()
            rc, doc, err = run(tsep, path, ["--query", query, "--time-limit", "2"])
            wall = time.monotonic() - start
            if rc != 2 or doc["reason"] != "time_limit" or len(doc["parts"]) != 1000:
                fail(f"1,000 parts, {query}: exit {rc}: {err}")
            if wall > 10:
                fail(f"1,000 parts, {query}: stopped after {wall:.1f} s for a 2 s limit")
            print(f"ok 1,000 parts, {query}: undecided after {wall:.1f} s")
    # A negative or non-numeric limit is a usage error.
    p = subprocess.run([tsep, "check", os.path.join(src, CASES[0][0]), "--max-memory", "-1"],
                       capture_output=True, text=True)
    if p.returncode != 64:
        fail(f"--max-memory -1: exit {p.returncode}")
    print("ok")


main()
