"""Shared helpers of the gen_*.py generators of examples/3d/ (geometry designed for tsep).

- solid_minus(outer, holes): an axis-parallel solid (a union of boxes) minus cavities (boxes),
  as a short list of disjoint boxes (grid cells merged greedily);
- document() / write_json(): a tsep-assembly document (CONTRACT.md section 1, dimension 3,
  `boxes` parts) and its file, one part per line;
- result(): a tsep-result document with a plan (CONTRACT.md section 4), for the hand-written
  plans in plans/;
- verify(): every box has positive volume, the initial placement is overlap-free, the plan is
  valid, and each "claim" (a plan that must be invalid, with the reason) is rejected, all by
  the independent exact checker tests/tools/plan_check_3d.py.

Coordinates are integers (or dyadic rationals), so the JSON doubles are exact.
Python 3 standard library only; GPL-3.0-or-later, like the rest of tsep.
"""
import json
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "tests", "tools"))
import plan_check_3d  # noqa: E402


def _inside(cell, b):
    return all(b[c] <= cell[c] and cell[c + 3] <= b[c + 3] for c in range(3))


def solid_minus(outer, holes=()):
    """The union of the boxes `outer` minus the union of the boxes `holes` ([x0, y0, z0, x1,
    y1, z1] each), as disjoint boxes: the grid of all coordinates, its cells in the solid,
    merged greedily along x, then y, then z."""
    coords = [sorted({b[c] for b in list(outer) + list(holes)} | {b[c + 3] for b in
                                                                    list(outer) + list(holes)})
              for c in range(3)]
    nx, ny, nz = (len(coords[c]) - 1 for c in range(3))

    def cell(i, j, k):
        return (coords[0][i], coords[1][j], coords[2][k],
                coords[0][i + 1], coords[1][j + 1], coords[2][k + 1])

    solid = {}
    for i in range(nx):
        for j in range(ny):
            for k in range(nz):
                c = cell(i, j, k)
                solid[(i, j, k)] = any(_inside(c, b) for b in outer) and \
                    not any(_inside(c, h) for h in holes)
    used = set()
    out = []
    for k in range(nz):
        for j in range(ny):
            for i in range(nx):
                if not solid[(i, j, k)] or (i, j, k) in used:
                    continue

                def free(a, b, c):
                    return solid.get((a, b, c)) and (a, b, c) not in used
                i1 = i
                while i1 + 1 < nx and free(i1 + 1, j, k):
                    i1 += 1
                j1 = j
                while j1 + 1 < ny and all(free(a, j1 + 1, k) for a in range(i, i1 + 1)):
                    j1 += 1
                k1 = k
                while k1 + 1 < nz and all(free(a, b, k1 + 1) for a in range(i, i1 + 1)
                                          for b in range(j, j1 + 1)):
                    k1 += 1
                for a in range(i, i1 + 1):
                    for b in range(j, j1 + 1):
                        for c in range(k, k1 + 1):
                            used.add((a, b, c))
                out.append([coords[0][i], coords[1][j], coords[2][k],
                            coords[0][i1 + 1], coords[1][j1 + 1], coords[2][k1 + 1]])
    return [[num(v) for v in b] for b in out]


def num(v):
    """An integer-valued number as an int (cleaner JSON), others as they are."""
    return int(v) if float(v).is_integer() else v


def part(name, boxes, fixed=False, **extra):
    p = {"name": name}
    if fixed:
        p["fixed"] = True
    p.update(extra)
    p["boxes"] = [[num(v) for v in b] for b in boxes]
    return p


def document(comment, parts, units="mm"):
    return {"format": "tsep-assembly", "version": 1, "dimension": 3, "units": units,
            "tolerance": 0.0, "comment": comment, "parts": parts}


def _dump_doc(doc):
    head = {k: v for k, v in doc.items() if k != "parts"}
    lines = ["{"]
    for k, v in head.items():
        lines.append(f"  {json.dumps(k)}: {json.dumps(v)},")
    lines.append('  "parts": [')
    for n, p in enumerate(doc["parts"]):
        lines.append("    " + json.dumps(p) + ("," if n + 1 < len(doc["parts"]) else ""))
    lines.append("  ]")
    lines.append("}")
    return "\n".join(lines) + "\n"


def _dump_result(res):
    lines = ["{"]
    keys = list(res)
    for n, k in enumerate(keys):
        end = "," if n + 1 < len(keys) else ""
        if k == "plan":
            steps = res["plan"]["steps"]
            lines.append('  "plan": {"steps": [')
            for m, step in enumerate(steps):
                lines.append("    " + json.dumps(step) + ("," if m + 1 < len(steps) else ""))
            lines.append("  ]}" + end)
        else:
            lines.append(f"  {json.dumps(k)}: {json.dumps(res[k])}{end}")
    lines.append("}")
    return "\n".join(lines) + "\n"


def write_json(path, doc):
    with open(path, "w", encoding="utf-8") as f:
        if doc.get("format") == "tsep-assembly":
            f.write(_dump_doc(doc))
        else:
            f.write(_dump_result(doc))


def result(doc, groups, steps, comment=None, query="sequence"):
    """A tsep-result document whose plan has the given steps ({part: [x, y, z]} each)."""
    res = {"schema": "tsep-result", "schema_version": 1, "tool_version": None,
           "query": query, "dimension": 3, "parts": [p["name"] for p in doc["parts"]],
           "verdict": "separable", "reason": None, "groups": groups,
           "plan": {"steps": [{"moves": [{"part": k, "translation": [num(c) for c in v]}
                                         for k, v in s.items()]} for s in steps]},
           "velocities": None, "hands": None, "disassembly": None,
           "verified": True}
    if comment:
        res = {"comment": comment, **res}
    return res


def singletons(doc):
    return [[p["name"]] for p in doc["parts"]]


def verify(doc, plan=None, claims=()):
    """Check the construction with plan_check_3d.py: boxes, placement, the plan, and that each
    claim (groups, steps, expected words of the error) is an invalid plan. Raises on failure."""
    for p in doc["parts"]:
        for b in p.get("boxes", []):
            if not all(b[c] < b[c + 3] for c in range(3)):
                raise SystemExit(f"{p['name']}: empty box {b}")
    err = plan_check_3d.initial_overlaps(doc)
    if err:
        raise SystemExit(f"invalid placement: {err}")
    if plan is not None:
        err = plan_check_3d.check_plan(doc, plan)
        if err:
            raise SystemExit(f"the hand-written plan is invalid: {err}")
    for groups, steps, words in claims:
        err = plan_check_3d.check_plan(doc, result(doc, groups, steps))
        if err is None or any(w not in err for w in words):
            raise SystemExit(f"claim failed: the plan {steps} should be invalid ({words}); "
                             f"checker says {err!r}")


def emit(name, doc, plan=None, claims=()):
    """Verify, then write NAME.json (and plans/NAME.plan.json when there is a plan)."""
    verify(doc, plan, claims)
    write_json(os.path.join(HERE, name + ".json"), doc)
    if plan is not None:
        os.makedirs(os.path.join(HERE, "plans"), exist_ok=True)
        write_json(os.path.join(HERE, "plans", name + ".plan.json"), plan)
    nboxes = sum(len(p["boxes"]) for p in doc["parts"])
    print(f"{name}.json: {len(doc['parts'])} parts, {nboxes} boxes, placement ok" +
          (f", plan of {len(plan['plan']['steps'])} steps ok" if plan else "") +
          (f", {len(claims)} claims ok" if claims else ""))
