"""The same input and options give the same answer on every run: verdict, plan, groups,
velocities, the disassembly tree and every statistic but the seconds, byte for byte in the
command's JSON (2D and 3D examples, a voxel puzzle, a STEP file when the adapter is built).

    determinism_test.py TSEP SOURCE_DIR [RUNS]
"""
import json
import os
import subprocess
import sys

CASES = [
    ("examples/2d/two_hands.json", ["--query", "oneshot", "--min-hands"]),
    ("examples/2d/fig6_4f_9.json", ["--query", "sequence", "--order", "h"]),
    ("examples/2d/boxes_in_slots_4.json", ["--query", "disassemble"]),
    ("examples/2d/fig6_3b_interlocked.json", ["--query", "expand"]),
    ("examples/3d/desk1.json", ["--query", "disassemble"]),
    ("examples/3d/box_in_cage.json", ["--query", "oneshot"]),
    ("examples/2d/lock_bolt_narrow.json", ["--query", "overlap"]),
    ("examples/3d/lock_bolt_3d_narrow.json", ["--query", "overlap", "--max-overlap", "0.5"]),
    ("tests/data/puzzles/CubeInCage.xmpuzzle", ["--query", "disassemble"]),
]
CAD_CASES = [("tests/data/cad/as1-tu-203.stp", ["--query", "single"])]


def answer(tsep, path, args):
    p = subprocess.run([tsep, "check", path, "--json", *args], capture_output=True, text=True)
    if p.returncode not in (0, 1, 2):
        print(f"FAIL: {path}: exit {p.returncode}: {p.stderr}")
        sys.exit(1)
    doc = json.loads(p.stdout)
    doc["stats"].pop("seconds", None)
    return json.dumps(doc, sort_keys=True), p.returncode


def main():
    tsep, src = sys.argv[1], sys.argv[2]
    runs = int(sys.argv[3]) if len(sys.argv) > 3 else 3
    cases = list(CASES)
    probe = subprocess.run([tsep, "check", os.path.join(src, CAD_CASES[0][0]), "--query",
                            "single", "--json"], capture_output=True, text=True)
    if probe.returncode in (0, 1, 2):
        cases += CAD_CASES
    for rel, args in cases:
        path = os.path.join(src, rel)
        first = answer(tsep, path, args)
        for k in range(1, runs):
            again = answer(tsep, path, args)
            if again != first:
                print(f"FAIL: {rel} {' '.join(args)}: run {k + 1} differs from run 1:\n"
                      f"{first}\n{again}")
                sys.exit(1)
        print(f"ok {rel} {' '.join(args)} ({runs} runs, exit {first[1]})")
    print("ok")


main()
