#!/usr/bin/env python3
"""STEP and BREP input through the tsep command (docs/step.md).

Usage: step_test.py MODE TSEP FIXTURE_TOOL [ARGS...]

The CAD files are made at test time by FIXTURE_TOOL (tests/occt/make_cad_fixture.cpp, written
with OpenCASCADE itself) in a temporary directory; the real files come from tests/data/cad.
Each mode runs the command and checks what a user relies on: the verdict, and the plan's moves
as the geometry dictates them (the plan itself is re-verified exactly inside tsep: "verified").
"""
import json
import math
import os
import subprocess
import sys
import tempfile
import time


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


def expect(condition, message):
    if not condition:
        fail(message)


def run(argv, env=None):
    p = subprocess.run(argv, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                       env=env)
    return p.returncode, p.stdout, p.stderr


def fixture(tool, name, directory, suffix=".step"):
    path = os.path.join(directory, name + suffix)
    rc, _, err = run([tool, name, path])
    expect(rc == 0, f"fixture {name}: exit {rc}: {err}")
    return path


def check_json(tsep, path, exit_code, *args):
    rc, out, err = run([tsep, "check", path, "--json", *args])
    expect(rc == exit_code, f"exit {rc}, expected {exit_code}; stderr: {err}")
    doc = json.loads(out)
    expect(doc["dimension"] == 3, f"dimension {doc['dimension']}")
    if doc["verdict"] == "separable":
        expect(doc["verified"] is True, "the plan is not marked verified")
    return doc


def moves(doc):
    return [m for s in doc["plan"]["steps"] for m in s["moves"]]


def mode_peg_through_plate(tsep, tool, tmp):
    # The peg fits the hole with zero clearance (tessellated chords absorbed by the derived
    # tolerance); only the axis frees it, the plate held still.
    path = fixture(tool, "peg_through_plate", tmp)
    doc = check_json(tsep, path, 0, "--query", "single")
    expect(doc["parts"] == ["plate", "peg"], f"parts {doc['parts']}")
    expect(doc["verdict"] == "separable", f"verdict {doc['verdict']}")
    ms = moves(doc)
    expect(len(ms) == 1 and ms[0]["part"] == "peg", f"moves {ms}")
    t = ms[0]["translation"]
    expect(t[0] == 0 and t[1] == 0 and t[2] != 0, f"the peg leaves off the axis: {t}")
    # The human report says what was read.
    rc, out, err = run([tsep, "check", path, "--query", "single"])
    expect(rc == 0, f"exit {rc}: {err}")
    expect(out.startswith("STEP file: 2 parts\n"), f"report head: {out[:80]!r}")
    expect("contact tolerance" in out.splitlines()[1], f"no tolerance line: {out!r}")


def mode_slanted(tsep, tool, tmp):
    # The peg through the plate turned by 35 degrees about (1, 1, 0): it leaves along its turned
    # axis, a direction no axis test finds (the pieces' most frequent facet normals do).
    path = fixture(tool, "slanted_peg_through_plate", tmp)
    axis = (math.sin(math.radians(35)) / math.sqrt(2), -math.sin(math.radians(35)) / math.sqrt(2),
            math.cos(math.radians(35)))
    for query in ("single", "disassemble"):
        doc = check_json(tsep, path, 0, "--query", query)
        expect(doc["verdict"] == "separable", f"{query}: verdict {doc['verdict']}")
        expect(doc["verified"] is True, f"{query}: not verified")
        ms = moves(doc)
        expect(len(ms) == 1 and ms[0]["part"] == "peg", f"{query}: moves {ms}")
        t = ms[0]["translation"]
        n = math.sqrt(sum(c * c for c in t))
        cos = abs(sum(a * b for a, b in zip(t, axis))) / n
        expect(cos > 0.9999, f"{query}: the peg leaves along {t}, not its axis {axis}")


def mode_rivet(tsep, tool, tmp):
    # A rivet whose two heads touch the plate: no single translation frees either part.
    path = fixture(tool, "rivet_in_plate", tmp)
    doc = check_json(tsep, path, 1, "--query", "single")
    expect(doc["verdict"] == "not_separable", f"verdict {doc['verdict']}")
    expect(doc["plan"] is None or not doc["plan"]["steps"], "a plan for a stuck rivet")


def mode_overlap(tsep, tool, tmp):
    path = fixture(tool, "overlapping_pair", tmp)
    rc, out, err = run([tsep, "check", path, "--query", "single"])
    expect(rc == 65, f"exit {rc}, expected 65; {err}")
    expect(out == "", f"stdout not empty: {out!r}")
    expect('"left" and "right" by 200' in err, f"message: {err}")


def mode_inches(tsep, tool, tmp):
    # Nested sub-assemblies with repeated instances, in inches: the names of the CAD tree, made
    # unique by the instance path; the report names the unit.
    path = fixture(tool, "nested_rack_in_inches", tmp)
    rc, out, err = run([tsep, "check", path, "--query", "single", "--time-limit", "60"])
    expect(rc in (0, 1, 2), f"exit {rc}: {err}")
    expect("file units inch (converted to mm)" in out.splitlines()[0], f"head: {out[:120]!r}")
    doc = check_json(tsep, path, rc, "--query", "single", "--time-limit", "60")
    parts = doc["parts"]
    expect(len(parts) == 11, f"{len(parts)} parts: {parts}")
    expect(len(set(parts)) == 11, f"names repeat: {parts}")
    expect("base" in parts, f"no base: {parts}")
    expect(sum(1 for p in parts if p.endswith("/Bolt#2") or "Bolt#2" in p) == 2,
           f"the second bolt of each shelf is not named by its path: {parts}")


def mode_explode(tsep, tool, tmp):
    # The one-step plan of single: the exploded view reads back with the same parts.
    path = fixture(tool, "peg_through_plate", tmp)
    out_path = os.path.join(tmp, "exploded.step")
    doc = check_json(tsep, path, 0, "--query", "single", "--explode", out_path)
    expect(doc["verdict"] == "separable", f"verdict {doc['verdict']}")
    expect(os.path.getsize(out_path) > 0, "no exploded file")
    again = check_json(tsep, out_path, 0, "--query", "single")
    expect(again["parts"] == ["plate", "peg"], f"parts {again['parts']}")
    # The disassembly tree of two touching boxes, BREP in and STEP out: it reads back with the
    # same names (the moved positions are checked by the adapter's tests, tests/occt).
    brep = fixture(tool, "brep_pair", tmp, ".brep")
    out2 = os.path.join(tmp, "exploded_pair.step")
    doc = check_json(tsep, brep, 0, "--explode", out2)
    expect(doc["verdict"] == "separable", f"verdict {doc['verdict']}")
    again = check_json(tsep, out2, 0, "--query", "oneshot")
    expect(again["parts"] == ["solid1", "solid2"], f"parts {again['parts']}")
    # --explode on a JSON assembly is a usage error.
    data = os.path.join(os.path.dirname(os.path.abspath(__file__)), "data", "peg_too_wide_3d.json")
    rc, _, err = run([tsep, "check", data, "--explode", out_path])
    expect(rc == 64 and "apply to STEP and BREP files only" in err, f"exit {rc}: {err}")


def mode_brep(tsep, tool, tmp):
    path = fixture(tool, "brep_pair", tmp, ".brep")
    doc = check_json(tsep, path, 0, "--query", "single")
    expect(doc["parts"] == ["solid1", "solid2"], f"parts {doc['parts']}")


def mode_motor(tsep, tool, tmp, data_dir):
    # Two overlapping solid pairs in a real file: bad input naming both, never analysed.
    rc, out, err = run([tsep, "check", os.path.join(data_dir, "Motor-c.brep")])
    expect(rc == 65, f"exit {rc}, expected 65: {err}")
    expect('"solid5" and "solid14"' in err and '"solid8" and "solid15"' in err, err)


def mode_as1_limit(tsep, tool, tmp, data_dir):
    # AS1 (18 solids, tessellated cylinders): expand needs the complete pair spaces, which take
    # far longer than the limit, so the limit ends their building too, with no verdict (never a
    # guessed one).
    path = os.path.join(data_dir, "as1-tu-203.stp")
    doc = check_json(tsep, path, 2, "--query", "expand", "--time-limit", "1")
    expect(doc["verdict"] == "undecided", f"verdict {doc['verdict']}")
    expect(doc["reason"] == "time_limit", f"reason {doc['reason']}")
    expect(not doc["plan"] or not doc["plan"]["steps"], "a plan without a verdict")
    expect(len(doc["parts"]) == 18, f"{len(doc['parts'])} parts")


def mode_bearing_limit(tsep, tool, tmp, data_dir):
    # Axis_of_bearing: the convex pieces of its 17 tessellated solids take seconds, the pair
    # spaces of the shaft and the housing far longer. The limit holds for the whole check, the
    # decomposition and the initial overlap test included: undecided soon after it, never a
    # verdict guessed.
    path = os.path.join(data_dir, "Axis_of_bearing.brep")
    limit = 2.0
    start = time.monotonic()
    doc = check_json(tsep, path, 2, "--time-limit", str(limit))
    wall = time.monotonic() - start
    expect(doc["verdict"] == "undecided" and doc["reason"] == "time_limit",
           f"{doc['verdict']} {doc['reason']}")
    expect(len(doc["parts"]) == 17, f"{len(doc['parts'])} parts")
    # The query's seconds count the decomposition too; reading and tessellating come before.
    expect(doc["stats"]["seconds"] < limit + 1.0, f"query time {doc['stats']['seconds']}")
    expect(wall < limit + 6.0, f"stopped after {wall:.1f} s")


def tree_moves(node, out):
    """The moves of a disassembly tree in the order they happen, with the group they move in:
    a node's plan, then its children's (each group goes on from where its parent's plan left
    it)."""
    for step in (node.get("plan") or {}).get("steps", []):
        out.append((node["parts"], step["moves"]))
    for child in node.get("children", []):
        tree_moves(child, out)
    return out


# The part names of AS1 as its two exporters write them.
AS1_NAMES = {
    "as1-tu-203.stp": {"nuts": ("NUT::1", "NUT::2"), "rod": "ROD",
                       "bracket": "as1/L-BRACKET-ASSEMBLY::{b}/L-BRACKET",
                       "bolt": "as1/L-BRACKET-ASSEMBLY::{b}/NUT-BOLT-ASSEMBLY::{n}/BOLT",
                       "nut": "as1/L-BRACKET-ASSEMBLY::{b}/NUT-BOLT-ASSEMBLY::{n}/NUT::3"},
    "as1-oc-214.stp": {"nuts": ("nut_1", "nut_2"), "rod": "rod_1",
                       "bracket": "as1/l-bracket-assembly_{b}/l-bracket_1",
                       "bolt": "as1/l-bracket-assembly_{b}/nut-bolt-assembly_{n}/bolt_1",
                       "nut": "as1/l-bracket-assembly_{b}/nut-bolt-assembly_{n}/nut_3"},
}


def mode_as1_disassemble(tsep, tool, tmp, data_dir, file_name="as1-tu-203.stp"):
    # AS1 taken apart completely, in the order the data README gives: the rod's nuts along x,
    # the bolts' nuts down, the bolts up, the rod along x; each bracket only after its bolts and
    # the rod. Every step moves one part along one axis.
    names = AS1_NAMES[file_name]
    path = os.path.join(data_dir, file_name)
    doc = check_json(tsep, path, 0)
    expect(doc["verdict"] == "separable", f"verdict {doc['verdict']}")
    expect(doc["verified"] is True, "the plans are not marked verified")
    steps = tree_moves(doc["disassembly"], [])
    expect(len(steps) == 17, f"{len(steps)} steps, expected 17")
    order, direction = {}, {}
    for n, (group, moves) in enumerate(steps):
        if len(moves) > 1:
            # The group's first part is held still (CONTRACT.md): a part leaving it is the rest
            # of the group moving the other way, all by the same translation.
            t = moves[0]["translation"]
            expect(all(m["translation"] == t for m in moves), f"step {n}: several motions")
            rest = [p for p in group if p not in {m["part"] for m in moves}]
            expect(len(rest) == 1 and rest[0] == group[0], f"step {n} moves {len(moves)} parts")
            moves = [{"part": rest[0], "translation": [-c for c in t]}]
        part, t = moves[0]["part"], moves[0]["translation"]
        expect(part not in order, f"{part} moves twice")
        expect(sum(1 for c in t if c != 0) == 1, f"{part} moves along {t}, not along an axis")
        order[part], direction[part] = n, t
        if len(group) == 2:  # the last two come apart from each other: both are off
            other = group[1] if group[0] == part else group[0]
            order[other], direction[other] = n, [-c for c in t]
    expect(len(order) == 18, f"{len(order)} parts come off")
    rod = names["rod"]
    for nut in names["nuts"]:
        expect(order[nut] < order[rod], f"{nut} after the rod")
        expect(direction[nut][0] != 0, f"{nut} leaves along {direction[nut]}")
    expect(direction[rod][0] != 0, f"the rod leaves along {direction[rod]}")
    for b in (1, 2):
        bracket = names["bracket"].format(b=b)
        expect(order[rod] < order[bracket], f"bracket {b} before the rod")
        for n in (1, 2, 3):
            bolt, nut = names["bolt"].format(b=b, n=n), names["nut"].format(b=b, n=n)
            expect(order[nut] < order[bolt], f"{bolt} before its nut")
            expect(order[bolt] < order[bracket], f"bracket {b} before {bolt}")
            expect(direction[nut][2] < 0, f"{nut} leaves along {direction[nut]}")
            expect(direction[bolt][2] > 0, f"{bolt} leaves along {direction[bolt]}")


def mode_joystick(tsep, tool, tmp, data_dir):
    # A real file whose lid pinches (a non-manifold vertex of its mesh, which is fine) and whose
    # tessellation crosses itself there: refused (exit 65) with the solid, a pair of triangles
    # that meet and the deflection named, after the cheap mesh checks, before the B-rep overlap
    # check and the convex pieces of the other solids.
    path = os.path.join(data_dir, "0051_flipping_joystick_assembly.stp")
    rc, out, err = run([tsep, "check", path])
    expect(rc == 65, f"exit {rc}, expected 65: {err}")
    expect(out == "", f"stdout: {out!r}")
    expect('part "Joystick Lid:1"' in err and "the mesh intersects itself (triangles " in err, err)
    expect("the tessellation of the solid, deflection" in err, err)


def mode_no_adapter(tsep, tool, tmp):
    path = fixture(tool, "peg_through_plate", tmp)
    env = dict(os.environ, TSEP_OCCT_LIBRARY=os.path.join(tmp, "missing", "libtsep_occt.so.1"))
    rc, out, err = run([tsep, "check", path], env=env)
    expect(rc == 64, f"exit {rc}, expected 64: {err}")
    expect("needs the OpenCASCADE adapter libtsep_occt" in err, err)


def mode_boss(tsep, tool, tmp):
    # The overlap query on a STEP file (docs/overlap.md): the lid's boss is 1/4 too long for the
    # gap under the cover. With --tolerance 0 (box faces are tessellated exactly): every contact
    # within 1/8 and no less, total 1/4, the plate / lid and lid / cover pairs, with features
    # that name B-rep faces. With the derived contact tolerance, the plate / lid contact takes up
    # to it without counting: only lid / cover is named, for the rest of the 1/4.
    path = fixture(tool, "boss_under_cover", tmp)
    held = ["--fixed", "plate", "--fixed", "cover"]
    doc = check_json(tsep, path, 1, "--query", "sequence", *held)
    expect(doc["verdict"] == "not_separable", f"sequence: {doc['verdict']}")
    doc = check_json(tsep, path, 1, "--query", "overlap", "--tolerance", "0", *held)
    o = doc["overlap"]
    expect(o["minimal"] and o["least_contact_max"] == 0.125 and o["total"] == 0.25,
           f"overlap: {o}")
    pairs = sorted(tuple(p["parts"]) for p in o["pairs"])
    expect(pairs == [("lid", "cover"), ("plate", "lid")], f"pairs {pairs}")
    for p in o["pairs"]:
        faces = {f["face"] for f in p["features"]}
        expect(p["features"] and None not in faces and min(faces) >= 1,
               f"{p['parts']}: features without B-rep faces: {p['features'][:2]}")
        expect(all(f["kind"] == "triangle" for f in p["features"]), "not triangles")
    doc = check_json(tsep, path, 1, "--query", "overlap", *held)
    o = doc["overlap"]
    expect([p["parts"] for p in o["pairs"]] == [["lid", "cover"]], f"pairs {o['pairs']}")
    rc, out, err = run([tsep, "check", path, "--query", "single"])
    tol = float(out.splitlines()[1].split("contact tolerance ")[1].split()[0])
    expect(abs(o["total"] + tol - 0.25) < 1e-3, f"total {o['total']} with tolerance {tol}")


def main(argv):
    if len(argv) < 4:
        fail(__doc__)
    mode, tsep, tool = argv[1], argv[2], argv[3]
    modes = {
        "peg_through_plate": mode_peg_through_plate,
        "rivet": mode_rivet,
        "slanted": mode_slanted,
        "overlap": mode_overlap,
        "inches": mode_inches,
        "explode": mode_explode,
        "brep": mode_brep,
        "no_adapter": mode_no_adapter,
        "boss": mode_boss,
    }
    with tempfile.TemporaryDirectory() as tmp:
        if mode == "motor":
            mode_motor(tsep, tool, tmp, argv[4])
        elif mode == "as1_limit":
            mode_as1_limit(tsep, tool, tmp, argv[4])
        elif mode == "bearing_limit":
            mode_bearing_limit(tsep, tool, tmp, argv[4])
        elif mode == "as1_disassemble":
            mode_as1_disassemble(tsep, tool, tmp, argv[4])
        elif mode == "as1_oc_disassemble":
            mode_as1_disassemble(tsep, tool, tmp, argv[4], "as1-oc-214.stp")
        elif mode == "joystick":
            mode_joystick(tsep, tool, tmp, argv[4])
        elif mode in modes:
            modes[mode](tsep, tool, tmp)
        else:
            fail("unknown mode " + mode)
    print("ok")


if __name__ == "__main__":
    main(sys.argv)
