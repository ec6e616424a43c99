#!/usr/bin/env python3
"""The 3D example assemblies (examples/3d/) through `tsep check --json`, every answer held to
what examples/3d/README.md says by construction, every plan checked by the independent exact
checker plan_check_3d.py.

  examples_3d_test.py TSEP EXAMPLES_3D_DIR [--time-limit SECONDS] [--jobs J] [--only NAME]...
                      [--run-slow]

For every EXAMPLES_3D_DIR/*.json (globbed at run time; a file without an entry in EXPECT below
is a failure, so that a new example gets its expectations) tsep runs with every query of its
entry (single, oneshot, sequence, disassemble; expand on the small ones), each with
--time-limit SECONDS (default 120); sequence and disassemble also with --no-grid-search (the
exact search alone; the grid search over unit axis moves answers most of these files first).
Asserted for each answer:
- the exit code is that of the verdict (0 separable, 1 not separable), the verdict is the
  README's by construction (undecided is a failure: the limit is generous), "parts" are the
  file's names in order;
- separable: verified is true and the plan passes plan_check_3d.check_plan exactly; fixed parts
  (or, when none is, the first part, which tsep holds still) never move; the claims of the
  README about the first step hold (CLAIMS: which parts may move first and how);
- not separable: no plan, no groups, verified false (for disassemble: when the root itself is
  stuck; a root that comes apart keeps its plan, and some group below it is stuck);
- disassemble: the tree of CONTRACT.md section 4 node by node (check_disassembly): a node's
  children partition its parts; a single part is a separable leaf without plan; a stuck group
  a leaf without plan; a group that comes apart has a plan that passes plan_check_3d on the
  sub-assembly of the node's parts alone, each translated (exactly, in doubles) to where the
  plans of the nodes above it left it; the verdict follows from the leaves; the stuck leaves
  are the README's stuck groups exactly; the top-level plan and groups are the root's.
Runs that take longer than the time limit on the reference machine (2 cores) are listed in
SLOW with the measured time and skipped (named in the output) unless --run-slow is given.
A summary line gives every run's time. Exit code 0 when everything holds, 1 with the list of
failures (each with the command that reproduces it), 2 on a usage error.

The helpers (run_tsep, check_answer, check_disassembly, translated_part, finish) are used by
invariance_3d_test.py and voxel_data_test.py too. Part of tsep; GPL-3.0-or-later.
"""

import argparse
import concurrent.futures
import copy
import glob
import json
import os
import shlex
import subprocess
import sys
import time
from fractions import Fraction

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import plan_check_3d  # noqa: E402

EXIT_OF_VERDICT = {"separable": 0, "not_separable": 1, "undecided": 2}
SEP, NOT = "separable", "not_separable"

# ---- the answers by construction (examples/3d/README.md and the generators' docstrings) ------

# file stem -> query -> verdict. disassemble: separable = completely into single parts.
EXPECT = {
    # The housing is fixed; the lock fills the closed channel (it only slides +x, by 0..4), the
    # bolt fills the pocket above and can only move down, onto the lock. The groove of the lock
    # comes under the bolt after +x 4; the bolt drops 2 and leaves along +y through the tunnel.
    # So a sequence separates {housing, lock} from {bolt}; disassemble then finds
    # {housing, lock} stuck (the lock never leaves its closed channel; tunnel and pocket are
    # narrower than the lock). expand: the whole reachable component, the verdict of sequence.
    # single, oneshot: the bolt's only ray (down) ends on the lock, the lock's (+x) in the channel.
    "lock_bolt_3d": {"single": NOT, "oneshot": NOT, "sequence": SEP, "disassemble": NOT,
                     "expand": SEP},
    # No groove: the lock's flat top covers the bolt's x = 8..12 at every shift 0..4, so the
    # bolt never moves, and the lock's placements are a bounded segment in a closed channel.
    "lock_bolt_3d_locked": {"single": NOT, "oneshot": NOT, "sequence": NOT, "disassemble": NOT,
                            "expand": NOT},
    # The groove 1/4 narrower than the bolt: the bolt never drops in, nothing moves but the lock
    # in its channel (the overlap query's example, tests/cli/overlap_test.py).
    "lock_bolt_3d_narrow": {"single": NOT, "oneshot": NOT, "sequence": NOT, "disassemble": NOT,
                            "expand": NOT},
    # The peg leaves through the neck's middle, keeping the file's clearance of 1/4 (the grown
    # peg exactly as wide as the neck): every query separable, complete with two parts.
    "clearance_neck_3d": {"single": SEP, "oneshot": SEP, "sequence": SEP, "disassemble": SEP,
                          "expand": SEP},
    # The box leaves the cage by one translation (e.g. straight up through the open top), so
    # every query is separable, and with two parts disassemble is complete.
    "box_in_cage": {"single": SEP, "oneshot": SEP, "sequence": SEP, "disassemble": SEP,
                    "expand": SEP},
    # Slanted faces (the LP path of the 3D floorgraphs): the block fills a slot between two
    # prisms of the fixed base whose faces lie on x + y = 4 and x + y = 5, under a loose roof; it
    # slides out along (-1, 1, 0) or (1, -1, 0), and the roof lifts: complete.
    # single, oneshot: the roof slides off (or the block along the slot).
    "slanted_slot": {"single": SEP, "oneshot": SEP, "sequence": SEP, "disassemble": SEP,
                     "expand": SEP},
    # The same with both ends of the slot capped and the roof part of the base: the block's
    # placements are a bounded segment of the slot.
    "slanted_slot_locked": {"single": NOT, "oneshot": NOT, "sequence": NOT, "disassemble": NOT,
                            "expand": NOT},
    # Everything slides out along +y (drawers out of their cabinet, then the cabinets out of
    # their bay): complete into 11 single parts.
    "desk1": {"single": SEP, "oneshot": SEP, "sequence": SEP, "disassemble": SEP},
    # The lips in front of the cabinets' bottoms: any drawer slides out over its lip (sequence
    # separable), but each cabinet is enclosed by its bay (back panel, floor, side panels, top
    # plate, lip): {frame, cabinet_L, cabinet_R} is stuck (the cabinets never touch each other).
    "desk2": {"single": SEP, "oneshot": SEP, "sequence": SEP, "disassemble": NOT},
    # The dissertation's Desk2: the drawers slide to their stops and back, never out, never
    # into each other: nothing separates (the decoupling splits the search, 3.5.3).
    "desk_secured": {"single": NOT, "oneshot": NOT, "sequence": NOT, "disassemble": NOT},
    # A shelf lifted by 1 (off its hooks' tips) slides out along +-y; once every shelf is lifted
    # or gone the right panel leaves along +x: completely disassemblable (17 single parts).
    # single, oneshot: relative to the left panel a shelf's only ray (up) ends at the next hook,
    # and the right panel is held by the shelves' pockets, plinth and top board.
    "bookcase_17": {"single": NOT, "oneshot": NOT, "sequence": SEP, "disassemble": SEP},
    # Pin down 1, latch +x 2, lid up, cubes up, latch out, pin up 2 and out: 12 single parts.
    # single, oneshot: along rays the pin only drops by 1, and nothing else moves before it.
    "cube_puzzle_12": {"single": NOT, "oneshot": NOT, "sequence": SEP, "disassemble": SEP},
}

# file stem -> the stuck groups of disassemble (as sets), exactly: every other leaf is a
# single part. lock_bolt_3d: after the bolt has left, the lock is still in its closed channel.
# desk2: the drawers always leave, and a cabinet never leaves its bay; a stuck leaf holding a
# drawer could still lose it, one holding a cabinet but not the frame could come apart (the
# cabinet is free without the frame), and one with the frame holds both cabinets.
STUCK = {
    "lock_bolt_3d": [{"housing", "lock"}],
    "lock_bolt_3d_locked": [{"housing", "lock", "bolt"}],
    "lock_bolt_3d_narrow": [{"housing", "lock", "bolt"}],
    "slanted_slot_locked": [{"base", "block"}],
    "desk2": [{"frame", "cabinet_L", "cabinet_R"}],
    "desk_secured": [{"container"} | {f"drawer_{s}{k}" for s in "LR" for k in range(1, 5)}],
}

# (file stem, query) pairs skipped unless --run-slow: they take longer than --time-limit 120
# on the reference machine (Debian 12, 2 cores, Release build; measured by this test's author).
# Pairs too slow for the test, with their measured time (none since the disassembly tree reuses
# the root's floorgraphs: bookcase_17 disassemble went from 566 s to 17 s).
SLOW = {}


def first_step(res):
    steps = (res.get("plan") or {}).get("steps") or []
    if not steps:
        return None
    return {m["part"]: tuple(Fraction(c) for c in m["translation"]) for m in steps[0]["moves"]
            if any(c != 0 for c in m["translation"])}


def claim_lock_first(res):
    """lock_bolt_3d: the first moving part is the lock; the bolt cannot move before it (its only
    free direction is down, onto the lock's top, until the groove has come under it)."""
    moves = first_step(res)
    if not moves or "bolt" in moves or set(moves) != {"lock"}:
        return f"the first step moves {sorted(moves or {})}, the README says: the lock alone"
    t = moves["lock"]
    if not (t[0] > 0 and t[1] == 0 and t[2] == 0 and t[0] <= 4):
        return f"the lock's first move {t} is not along +x by at most 4 (the closed channel)"
    return None


def claim_pin_first(res):
    """cube_puzzle_12: the first step of every plan moves the pin alone, down by at most 1 (the
    base is held still: nothing is fixed and it is the first part)."""
    moves = first_step(res)
    if not moves or set(moves) != {"pin"}:
        return f"the first step moves {sorted(moves or {})}, the README says: the pin alone"
    t = moves["pin"]
    if not (t[0] == 0 and t[1] == 0 and -1 <= t[2] < 0):
        return f"the pin's first move {tuple(map(str, t))} is not down by at most 1"
    return None


def claim_shelves_rise(res):
    """bookcase_17: the first step lifts shelves (one or more, straight up, by at most 5: the
    next hooks, or 4 under the top board) and moves nothing else."""
    moves = first_step(res)
    if not moves:
        return "no first step"
    for part, t in moves.items():
        if not part.startswith("shelf_"):
            return f"the first step moves {part!r}; the README says: only shelves rise"
        if not (t[0] == 0 and t[1] == 0 and 0 < t[2] <= 5):
            return (f"the first step moves {part} by {tuple(map(str, t))}, not straight up by "
                    f"at most 5")
    return None


def claim_box_only(res):
    """box_in_cage: the cage is fixed, so the box is the only part that moves."""
    moves = first_step(res)
    if not moves or set(moves) != {"box"}:
        return f"the first step moves {sorted(moves or {})}, expected the box alone"
    return None


# (file stem, query) -> claim about the plan of a separable answer (for disassemble: the root's
# plan, which is a sequence plan of the whole assembly).
CLAIMS = {}
for _q in ("single", "oneshot", "sequence", "disassemble", "expand"):
    CLAIMS[("lock_bolt_3d", _q)] = claim_lock_first
    CLAIMS[("cube_puzzle_12", _q)] = claim_pin_first
    CLAIMS[("bookcase_17", _q)] = claim_shelves_rise
    CLAIMS[("box_in_cage", _q)] = claim_box_only

# The queries, each run on the files whose EXPECT entry lists it (expand: the small files).
QUERIES = ("single", "oneshot", "sequence", "disassemble", "expand")
# Queries run a second time with --no-grid-search: the integer boxes of most examples are
# answered by the grid search first, and the exact search must hold the same answers.
EXACT_TOO = ("sequence", "disassemble")


# ---- running tsep ----------------------------------------------------------------------------


class Run:
    def __init__(self, path, query, argv, label=None, variant=""):
        self.path, self.query, self.argv = path, query, list(argv)
        self.variant = variant  # "" or a flag added to argv (shown in the report)
        self.label = label or os.path.splitext(os.path.basename(path))[0]
        self.rc = None
        self.doc = None
        self.err = ""
        self.seconds = None

    @property
    def command(self):
        return " ".join(shlex.quote(a) for a in self.argv)


def tsep_argv(tsep, path, query, time_limit):
    return [tsep, "check", path, "--query", query, "--json", "--time-limit", repr(time_limit)]


def run_tsep(run, timeout):
    """Runs run.argv, filling rc ("timeout" when killed), doc (the JSON answer), err, seconds."""
    start = time.monotonic()
    try:
        p = subprocess.run(run.argv, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                           timeout=timeout)
    except subprocess.TimeoutExpired:
        run.rc, run.err = "timeout", f"no answer within {timeout} s (killed)"
        run.seconds = time.monotonic() - start
        return run
    run.seconds = time.monotonic() - start
    run.rc = p.returncode
    run.err = p.stderr.decode("utf-8", errors="replace").strip()
    if p.returncode in (0, 1, 2):
        try:
            run.doc = json.loads(p.stdout.decode("utf-8"))
        except ValueError as e:
            run.err += f" (stdout is not one JSON document: {e})"
    return run


# ---- checks ----------------------------------------------------------------------------------


class Failure(Exception):
    pass


def expect(cond, message):
    if not cond:
        raise Failure(message)


def held_parts(assembly, parts, extra_fixed=()):
    """The parts tsep holds still among `parts`: their fixed ones, else the first one."""
    fixed = {p["name"] for p in assembly["parts"] if p.get("fixed") is True} | set(extra_fixed)
    held = [n for n in parts if n in fixed]
    return set(held) if held else {parts[0]}


def check_sequence_plan(parts, held, plan, groups, where):
    """A sequence plan's form: steps of non-zero moves of the node's parts, each at most once a
    step, held parts never move; the groups partition the parts into at least two."""
    expect(isinstance(plan, dict) and isinstance(plan.get("steps"), list) and plan["steps"],
           f"{where}: a separable answer without plan steps")
    for k, step in enumerate(plan["steps"]):
        seen = set()
        expect(step.get("moves"), f"{where}: step {k} moves nothing")
        for m in step["moves"]:
            part, t = m.get("part"), m.get("translation")
            expect(part in parts and part not in seen,
                   f"{where}: step {k}: a bad or repeated move of {part!r}")
            expect(isinstance(t, list) and len(t) == 3 and any(c != 0 for c in t),
                   f"{where}: step {k}: {part} has a bad translation {t!r}")
            expect(part not in held, f"{where}: step {k}: held part {part!r} moves by {t}")
            seen.add(part)
    flat = [n for g in groups for n in g]
    expect(len(groups) >= 2 and sorted(flat) == sorted(parts),
           f"{where}: groups {groups} do not partition {parts} into at least two")


def exact_sum(x, t, where):
    got = float(x) + float(t)
    expect(Fraction(got) == Fraction(float(x)) + Fraction(float(t)),
           f"{where}: {x!r} + {t!r} is not exact in doubles; the node cannot be checked")
    return int(got) if got.is_integer() and abs(got) < 2 ** 53 else got


def translated_part(part, t):
    """A 3D part of a tsep-assembly document translated by t = (tx, ty, tz), exactly."""
    part = copy.deepcopy(part)
    where = f"part {part['name']!r}"
    if all(c == 0 for c in t):
        return part

    def point(p):
        return [exact_sum(p[c], t[c], where) for c in range(3)]

    if "boxes" in part:
        part["boxes"] = [point(b[0:3]) + point(b[3:6]) for b in part["boxes"]]
    if "convex_pieces" in part:
        for piece in part["convex_pieces"]:
            piece["vertices"] = [point(p) for p in piece["vertices"]]
    if "mesh" in part:
        part["mesh"]["vertices"] = [point(p) for p in part["mesh"]["vertices"]]
    return part


def sub_result(parts, groups, plan):
    return {"schema": "tsep-result", "query": "sequence", "dimension": 3, "parts": parts,
            "verdict": "separable", "reason": None, "groups": groups, "plan": plan,
            "velocities": None, "hands": None}


def check_disassembly(assembly, res, extra_fixed=()):
    """The disassemble answer's tree, node by node (see the module docstring). Returns the
    leaves as (verdict, parts) and the number of node plans checked exactly."""
    names = [p["name"] for p in assembly["parts"]]
    by_name = {p["name"]: p for p in assembly["parts"]}
    root = res.get("disassembly")
    expect(isinstance(root, dict), "no disassembly tree")
    expect(root.get("parts") == names, f"the root's parts {root.get('parts')} are not all parts "
                                       f"in file order")
    zero = (Fraction(0),) * 3
    leaves = []
    checked = [0]

    def visit(node, pos, path):
        parts, verdict = node.get("parts"), node.get("verdict")
        plan, children = node.get("plan"), node.get("children")
        expect(isinstance(parts, list) and parts and len(set(parts)) == len(parts) and
               all(n in by_name for n in parts), f"{path}: bad parts {parts!r}")
        expect(isinstance(children, list), f"{path}: children is not a list")
        if verdict != SEP or len(parts) == 1:
            expect(plan is None and children == [],
                   f"{path}: a leaf ({verdict}, {len(parts)} parts) with a plan or children")
            expect(verdict in (SEP, NOT, "undecided"), f"{path}: verdict {verdict!r}")
            expect(verdict == SEP or len(parts) >= 2, f"{path}: a single part is {verdict}")
            leaves.append((verdict, parts))
            return
        expect(len(children) >= 2, f"{path}: a separable group with {len(children)} children")
        groups = [c.get("parts") for c in children]
        check_sequence_plan(parts, held_parts(assembly, parts, extra_fixed), plan, groups,
                            f"{path} {parts}")
        # The node's parts alone, where the plans above left them (fixed flags kept).
        sub_assembly = {"format": "tsep-assembly", "version": 1, "dimension": 3,
                        "tolerance": assembly.get("tolerance", 0),
                        "parts": [translated_part(by_name[n], [float(c) for c in pos[n]])
                                  for n in parts]}
        problem = plan_check_3d.check_plan(sub_assembly, sub_result(parts, groups, plan),
                                           extra_fixed=[n for n in extra_fixed if n in parts])
        checked[0] += 1
        expect(problem is None, f"{path} {parts}: the node's plan fails the exact check "
                                f"(plan_check_3d): {problem}")
        end = dict(pos)
        for step in plan["steps"]:
            for m in step["moves"]:
                t = [Fraction(c) for c in m["translation"]]
                end[m["part"]] = tuple(a + b for a, b in zip(end[m["part"]], t))
        for n in parts:
            expect(all(Fraction(float(c)) == c for c in end[n]),
                   f"{path}: the placement of {n!r} after the plan is not exact in doubles")
        for k, child in enumerate(children):
            visit(child, end, f"{path}.{k}")

    visit(root, {n: zero for n in names}, "root")
    if any(v == NOT for v, _ in leaves):
        want = NOT
    elif all(v == SEP for v, _ in leaves):
        want = SEP
    else:
        want = "undecided"
    expect(res.get("verdict") == want, f"verdict {res.get('verdict')!r}, the tree's leaves say "
                                       f"{want!r}")
    if root.get("verdict") == SEP:
        expect(res.get("groups") == [c["parts"] for c in root["children"]],
               "the top-level groups are not the root's children")
        expect(res.get("plan") == root.get("plan"), "the top-level plan is not the root's")
        expect(res.get("verified") is True, "the root's plan is not verified")
    else:
        expect(res.get("plan") is None and res.get("groups") == [] and
               res.get("verified") is False,
               "a plan or groups though the root does not come apart")
    return leaves, checked[0]


def check_answer(assembly, run, extra_fixed=()):
    """What holds of every answer on its own (exit code, document, plan or tree, each plan
    exactly). Returns (plans checked exactly, the disassembly's leaves or None); raises
    Failure."""
    expect(run.rc not in ("timeout", None) and run.rc in (0, 1, 2),
           f"exit code {run.rc}: {run.err}")
    res = run.doc
    expect(isinstance(res, dict), f"no JSON answer: {run.err}")
    verdict = res.get("verdict")
    expect(EXIT_OF_VERDICT.get(verdict) == run.rc, f"exit code {run.rc} with verdict {verdict!r}")
    expect(res.get("query") == run.query and res.get("dimension") == 3,
           f"query {res.get('query')!r}, dimension {res.get('dimension')!r}")
    names = [p["name"] for p in assembly["parts"]]
    expect(res.get("parts") == names, f"parts {res.get('parts')} are not the file's {names}")
    expect((res.get("reason") is None) == (verdict != "undecided"),
           f"reason {res.get('reason')!r} with verdict {verdict!r}")
    if run.query in ("single", "oneshot") and verdict == SEP:
        # Velocities and hands are checked against the plan by plan_check_3d below.
        expect(isinstance(res.get("velocities"), dict) and isinstance(res.get("hands"), int),
               "a one-shot answer without velocities or hands")
        expect(len((res.get("plan") or {}).get("steps") or []) == 1, "a one-shot plan of "
               "more than one step")
        expect(run.query != "single" or res.get("hands") == 1, "a single-handed answer with "
               f"{res.get('hands')} hands")
    else:
        expect(res.get("velocities") is None and res.get("hands") is None,
               f"velocities or hands in a {verdict} {run.query} answer")
    checked = 0
    if run.query == "disassemble":
        leaves, checked = check_disassembly(assembly, res, extra_fixed)
        return checked, leaves
    expect(res.get("disassembly") is None, "a disassembly tree from another query")
    if verdict == SEP:
        expect(res.get("verified") is True, "a separable answer with verified != true")
        check_sequence_plan(names, held_parts(assembly, names, extra_fixed), res.get("plan"),
                            res.get("groups") or [], "plan")
        problem = plan_check_3d.check_plan(assembly, res, extra_fixed=extra_fixed)
        expect(problem is None, f"the plan fails the exact check (plan_check_3d): {problem}")
        checked += 1
    else:
        expect(res.get("plan") is None and res.get("groups") == [] and
               res.get("verified") is False,
               f"a {verdict} answer with a plan, groups or verified")
    return checked, None


def stuck_groups(leaves):
    return sorted((set(p) for v, p in leaves if v == NOT), key=sorted)


# ---- main ------------------------------------------------------------------------------------


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("tsep")
    ap.add_argument("examples")
    ap.add_argument("--time-limit", type=float, default=120.0,
                    help="--time-limit passed to tsep for each run (default 120 s)")
    ap.add_argument("--jobs", type=int, default=max(1, min(2, os.cpu_count() or 1)))
    ap.add_argument("--only", action="append", default=[],
                    help="only this example (file stem); repeatable")
    ap.add_argument("--run-slow", action="store_true",
                    help="run the SLOW pairs too (and hold them to their expectations)")
    try:
        args = ap.parse_args(argv)
    except SystemExit as e:
        return 2 if e.code else 0
    start = time.monotonic()
    failures, skipped = [], []
    files = sorted(glob.glob(os.path.join(args.examples, "*.json")))
    if not files:
        print(f"no examples in {args.examples}")
        return 1
    assemblies, runs = {}, []
    for path in files:
        stem = os.path.splitext(os.path.basename(path))[0]
        if args.only and stem not in args.only:
            continue
        try:
            with open(path, encoding="utf-8") as f:
                doc = json.load(f)
        except (OSError, ValueError) as e:
            failures.append(f"{stem}: unreadable example: {e}")
            continue
        if doc.get("format") != "tsep-assembly" or doc.get("dimension") != 3:
            failures.append(f"{stem}: not a 3D tsep-assembly")
            continue
        if stem not in EXPECT:
            failures.append(f"{stem}: no expectations in examples_3d_test.py's EXPECT table; add "
                            f"the answers examples/3d/README.md gives by construction")
            continue
        assemblies[stem] = doc
        for query in QUERIES:
            if query not in EXPECT[stem]:
                continue
            if (stem, query) in SLOW and not args.run_slow:
                skipped.append(f"{stem} {query}: SKIPPED, {SLOW[(stem, query)]} "
                               f"(--run-slow runs it)")
                continue
            runs.append(Run(path, query, tsep_argv(args.tsep, path, query, args.time_limit),
                            stem))
            if query in EXACT_TOO:
                # The exact search alone as well (the grid search answers most of these files).
                runs.append(Run(path, query, tsep_argv(args.tsep, path, query, args.time_limit) +
                                ["--no-grid-search"], stem, "--no-grid-search"))
    # Longest first, so that two cores stay busy.
    order = {"bookcase_17": 0, "desk_secured": 1, "desk2": 2, "cube_puzzle_12": 3, "desk1": 4}
    runs.sort(key=lambda r: (order.get(r.label, 9), r.query != "disassemble"))
    with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        list(pool.map(lambda r: run_tsep(r, args.time_limit + 60), runs))
    plans = 0
    for run in sorted(runs, key=lambda r: (r.label, QUERIES.index(r.query), r.variant)):
        assembly = assemblies[run.label]
        where = f"{run.label} {run.query} {run.variant}".rstrip()
        try:
            checked, leaves = check_answer(assembly, run)
            plans += checked
            res = run.doc
            want = EXPECT[run.label][run.query]
            expect(res["verdict"] == want,
                   f"verdict {res['verdict']} ({res.get('reason') or 'decided'}, "
                   f"{run.seconds:.1f} s), but {want} by construction (examples/3d/README.md)")
            if run.query == "disassemble":
                got = stuck_groups(leaves)
                need = sorted(STUCK.get(run.label, []), key=sorted)
                expect(got == need, f"stuck groups {[sorted(g) for g in got]}, by construction "
                                    f"{[sorted(g) for g in need]}")
            claim = CLAIMS.get((run.label, run.query))
            plan_holder = res if run.query != "disassemble" else res.get("disassembly") or {}
            if claim is not None and plan_holder.get("plan") is not None:
                problem = claim(plan_holder)
                expect(problem is None, f"the README's first-step claim fails: {problem}")
        except Failure as e:
            failures.append(f"{where}: {e}\n    command: {run.command}")
    wall = time.monotonic() - start
    ordered = sorted(runs, key=lambda r: (r.label, QUERIES.index(r.query), r.variant))
    times = ", ".join(f"{r.label} {r.query}{' ' + r.variant if r.variant else ''} "
                      f"{r.seconds:.2f} s "
                      f"({r.doc['verdict'] if r.doc else r.rc})" for r in ordered)
    print(f"examples_3d_test: {len(assemblies)} examples, {len(runs)} tsep runs "
          f"(--time-limit {args.time_limit:g}, {args.jobs} jobs), {plans} plans checked exactly, "
          f"{wall:.1f} s wall")
    print("  times: " + times)
    for line in skipped:
        print("  " + line)
    return finish(failures)


def finish(failures):
    """Print the failures (or "ok") and return the exit code."""
    if failures:
        print(f"FAILED: {len(failures)} failure(s)")
        for line in failures:
            print("- " + line)
        return 1
    print("ok")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
