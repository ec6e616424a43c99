#!/usr/bin/env python3
"""Every converted voxel puzzle of the shared test data (tests/data/puzzles/*.json: BurrTools and
DESIA puzzles, one assembled configuration each, with the converter's ground truth) through
`tsep check --json`, the answers held to that ground truth and every plan checked by the
independent exact checker plan_check_3d.py.

  voxel_data_test.py TSEP PUZZLE_DIR [--time-limit SECONDS] [--jobs J]

Each file becomes a tsep-assembly of boxes (the pieces' voxels merged along x, then y, then z),
the parts named after the pieces in file order, nothing fixed. Asserted, from ground_truth:
- fully_separable true: `disassemble` comes apart into single parts and `sequence` is separable;
- fully_separable false (the pieces of a designer's inseparable group alone): `sequence` is not
  separable;
- fully_separable null with inseparable_groups (CubeInCage: the cage): `disassemble` is not
  complete and its stuck groups are exactly those groups;
- single_translation_removal_possible true: `single` is separable (false proves nothing: the
  converter's oracle only tries axis-parallel moves);
- every separable plan (and every node plan of a disassembly tree) passes plan_check_3d; every
  answer passes examples_3d_test.check_answer (exit code, document).
A summary gives the time of every run. Exit code 0 when everything holds, 1 with the list of
failures (each with the command that reproduces it), 2 on a usage error.
Part of tsep; GPL-3.0-or-later.
"""

import argparse
import concurrent.futures
import glob
import json
import os
import sys
import tempfile
import time

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import examples_3d_test as ex  # noqa: E402

SEP, NOT = ex.SEP, ex.NOT


def merged_boxes(voxels):
    """Unit cells as disjoint boxes: runs along x, then boxes with the same extent in x and z
    merged along y, then with the same extent in x and y merged along z (the union is exactly
    the cells)."""
    boxes = [[x, y, z, x + 1, y + 1, z + 1] for x, y, z in voxels]
    for axis in range(3):
        others = [c for c in range(3) if c != axis]
        boxes.sort(key=lambda b: ([b[c] for c in others] + [b[c + 3] for c in others] + [b[axis]]))
        out = []
        for b in boxes:
            last = out[-1] if out else None
            if last and all(last[c] == b[c] and last[c + 3] == b[c + 3] for c in others) and \
                    last[axis + 3] == b[axis]:
                last[axis + 3] = b[axis + 3]
            else:
                out.append(list(b))
        boxes = out
    return boxes


def assembly_of(converted):
    """The converted puzzle as a tsep-assembly of boxes (merged_boxes), nothing fixed."""
    parts = [{"name": f"piece {k}", "boxes": merged_boxes(piece["voxels"])}
             for k, piece in enumerate(converted["pieces"])]
    return {"format": "tsep-assembly", "version": 1, "dimension": 3, "units": "unit",
            "tolerance": 0.0, "parts": parts}


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("tsep")
    ap.add_argument("puzzles")
    ap.add_argument("--time-limit", type=float, default=120.0)
    ap.add_argument("--jobs", type=int, default=max(1, min(2, os.cpu_count() or 1)))
    args = ap.parse_args(argv)
    start = time.monotonic()
    files = sorted(glob.glob(os.path.join(args.puzzles, "*.json")))
    if not files:
        print(f"no converted puzzles (*.json) in {args.puzzles}")
        return 2
    failures, runs, cases = [], [], []
    with tempfile.TemporaryDirectory() as work:
        for path in files:
            with open(path, encoding="utf-8") as f:
                converted = json.load(f)
            truth = converted.get("ground_truth") or {}
            doc = assembly_of(converted)
            stem = os.path.splitext(os.path.basename(path))[0]
            apath = os.path.join(work, stem + ".json")
            with open(apath, "w", encoding="utf-8") as f:
                json.dump(doc, f)
            expect = {}
            if truth.get("fully_separable") is True:
                expect = {"sequence": SEP, "disassemble": SEP}
            elif truth.get("fully_separable") is False:
                expect = {"sequence": NOT}
            elif converted.get("inseparable_groups"):
                expect = {"disassemble": NOT}
            if truth.get("single_translation_removal_possible") is True:
                expect["single"] = SEP
            stuck = [{f"piece {k}" for k in g} for g in converted.get("inseparable_groups") or []]
            case = {"stem": stem, "doc": doc, "expect": expect, "stuck": stuck, "runs": {}}
            for query in ("single", "sequence", "disassemble"):
                run = ex.Run(apath, query, ex.tsep_argv(args.tsep, apath, query,
                                                        args.time_limit), stem)
                case["runs"][query] = run
                runs.append(run)
            cases.append(case)
        with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
            list(pool.map(lambda r: ex.run_tsep(r, args.time_limit + 60), runs))
        plans = 0
        for case in cases:
            for query, run in case["runs"].items():
                where = f"{case['stem']} {query}"
                try:
                    checked, leaves = ex.check_answer(case["doc"], run)
                    plans += checked
                    verdict = run.doc["verdict"]
                    ex.expect(verdict != "undecided",
                              f"undecided ({run.doc.get('reason')}) within {args.time_limit} s")
                    want = case["expect"].get(query)
                    ex.expect(want is None or verdict == want,
                              f"verdict {verdict}, the ground truth says {want}")
                    if query == "disassemble" and case["stuck"]:
                        got = ex.stuck_groups(leaves)
                        need = sorted(case["stuck"], key=sorted)
                        ex.expect(got == need, f"stuck groups {[sorted(g) for g in got]}, the "
                                               f"designer's {[sorted(g) for g in need]}")
                except ex.Failure as e:
                    failures.append(f"{where}: {e}\n    command: {run.command}")
    wall = time.monotonic() - start
    slowest = sorted(runs, key=lambda r: -(r.seconds or 0))[:5]
    print(f"voxel_data_test: {len(cases)} puzzles, {len(runs)} tsep runs, {plans} plans checked "
          f"exactly, {wall:.1f} s wall; slowest: " +
          ", ".join(f"{r.label} {r.query} {r.seconds:.2f} s" for r in slowest))
    return ex.finish(failures)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
