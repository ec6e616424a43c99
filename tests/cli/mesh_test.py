#!/usr/bin/env python3
"""STL and OBJ input through the tsep command (docs/assembly-format.md, "Mesh files").

Usage: mesh_test.py MODE TSEP [ARGS...]

The meshes are written here, in a temporary directory: a U channel (not convex: decomposed)
with a block lying in it, as an ASCII STL of two named solids and as an OBJ of two objects; a
binary STL of one mesh of two solids; bad files. Each mode checks what a user relies on: the
parts and their names, the verdict, the plan's moves as the geometry dictates them (the plan
is re-verified exactly inside tsep: "verified"), and the one-line errors.
"""
import json
import os
import struct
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


def run(argv):
    p = subprocess.run(argv, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    return p.returncode, p.stdout, p.stderr


def extrude(section, y0, y1):
    """Triangles (outward) of a prism: `section` is a list of triangles in (x, z), counterclockwise,
    its boundary loop given by `loop`; extruded from y0 to y1."""
    tris, loop = section
    out = []
    for a, b, c in tris:
        out.append([(a[0], y0, a[1]), (b[0], y0, b[1]), (c[0], y0, c[1])])  # faces -y
        out.append([(a[0], y1, a[1]), (c[0], y1, c[1]), (b[0], y1, b[1])])  # faces +y
    for k in range(len(loop)):
        p, q = loop[k], loop[(k + 1) % len(loop)]
        out.append([(q[0], y0, q[1]), (p[0], y0, p[1]), (p[0], y1, p[1])])
        out.append([(q[0], y0, q[1]), (p[0], y1, p[1]), (q[0], y1, q[1])])
    return out


# The channel's section: 3 wide, 2 high, a slot 1 wide and 1 deep at the top.
CHANNEL = ([((0, 0), (3, 0), (2, 1)), ((3, 0), (3, 2), (2, 2)), ((3, 0), (2, 2), (2, 1)),
            ((0, 0), (2, 1), (1, 1)), ((0, 0), (1, 1), (1, 2)), ((0, 0), (1, 2), (0, 2))],
           [(0, 0), (3, 0), (3, 2), (2, 2), (2, 1), (1, 1), (1, 2), (0, 2)])


def box(x0, z0, x1, z1):
    return ([((x0, z0), (x1, z0), (x1, z1)), ((x0, z0), (x1, z1), (x0, z1))],
            [(x0, z0), (x1, z0), (x1, z1), (x0, z1)])


def ascii_stl(solids):
    lines = []
    for name, tris in solids:
        lines.append("solid " + name)
        for t in tris:
            lines += ["  facet normal 0 0 0", "    outer loop"]
            lines += ["      vertex %r %r %r" % v for v in t]
            lines += ["    endloop", "  endfacet"]
        lines.append("endsolid " + name)
    return "\n".join(lines) + "\n"


def obj(objects):
    lines, count = ["# two objects"], 0
    for name, tris in objects:
        lines.append("o " + name)
        for t in tris:
            lines += ["v %r %r %r" % v for v in t]
            lines.append("f %d %d %d" % (count + 1, count + 2, count + 3))
            count += 3
    return "\n".join(lines) + "\n"


def binary_stl(tris):
    out = b"solid but binary".ljust(80, b" ") + struct.pack("<I", len(tris))
    for t in tris:
        out += struct.pack("<3f", 0, 0, 0)
        for v in t:
            out += struct.pack("<3f", *v)
        out += b"\0\0"
    return out


def check_json(tsep, path, exit_code, *args):
    rc, out, err = run([tsep, "check", path, "--json", *args])
    expect(rc == exit_code, f"exit {rc}, expected {exit_code}; stderr: {err}")
    doc = json.loads(out)
    expect(doc["dimension"] == 3, f"dimension {doc['dimension']}")
    if doc["verdict"] == "separable":
        expect(doc["verified"] is True, "the plan is not marked verified")
    return doc


def channel_parts():
    return [("channel", extrude(CHANNEL, 0, 3)), ("block", extrude(box(1, 1, 2, 2), 0, 3))]


def expect_block_slides_out(doc):
    # The channel is held still (first part); the block leaves along the slot (+-y) or upwards.
    expect(doc["parts"] == ["channel", "block"], f"parts {doc['parts']}")
    expect(doc["verdict"] == "separable", doc["verdict"])
    moves = [m for s in doc["plan"]["steps"] for m in s["moves"]]
    expect(len(moves) == 1 and moves[0]["part"] == "block", f"moves {moves}")
    t = moves[0]["translation"]
    expect(t[0] == 0 and ((t[1] != 0 and t[2] == 0) or (t[1] == 0 and t[2] > 0)),
           f"the block moves by {t}")


def mode_stl(tsep, tmp):
    path = os.path.join(tmp, "channel.stl")
    with open(path, "w") as f:
        f.write(ascii_stl(channel_parts()))
    expect_block_slides_out(check_json(tsep, path, 0, "--query", "single"))
    doc = check_json(tsep, path, 0)
    expect(doc["verdict"] == "separable", "disassemble: " + doc["verdict"])


def mode_obj(tsep, tmp):
    path = os.path.join(tmp, "channel.obj")
    with open(path, "w") as f:
        f.write(obj(channel_parts()))
    expect_block_slides_out(check_json(tsep, path, 0, "--query", "single"))


def mode_binary(tsep, tmp):
    # One mesh of two solids: the parts are its solids, named after the file.
    tris = extrude(box(0, 0, 1, 1), 0, 1) + extrude(box(1.5, 0, 2.5, 1), 0, 1)
    path = os.path.join(tmp, "pair.stl")
    with open(path, "wb") as f:
        f.write(binary_stl(tris))
    doc = check_json(tsep, path, 0, "--query", "single")
    expect(doc["parts"] == ["pair#1", "pair#2"], f"parts {doc['parts']}")
    # Overlapping by 0.5: bad input naming the pair.
    tris = extrude(box(0, 0, 1, 1), 0, 1) + extrude(box(0.5, 0, 1.5, 1), 0, 1)
    with open(path, "wb") as f:
        f.write(binary_stl(tris))
    rc, _, err = run([tsep, "check", path, "--json"])
    expect(rc == 65, f"overlap: exit {rc}: {err}")
    expect("pair#1" in err and "pair#2" in err, err)


def mode_bad(tsep, tmp):
    path = os.path.join(tmp, "bad.obj")
    with open(path, "w") as f:
        f.write("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n")
    rc, _, err = run([tsep, "check", path])
    expect(rc == 65, f"exit {rc}: {err}")
    expect("bad.obj: OBJ line 4: vertex 4 is not defined (3 vertices so far)" in err, err)
    expect(len(err.strip().splitlines()) == 1, "more than one line: " + err)


def mode_asap_limit(tsep, tmp, beam):
    # The five OBJ beams of examples/asap_beam, placed by beam.json: read and checked, and the
    # time limit holds while their thousands of triangles are decomposed.
    start = time.monotonic()
    doc = check_json(tsep, beam, 2, "--query", "single", "--time-limit", "3")
    wall = time.monotonic() - start
    expect(doc["verdict"] == "undecided" and doc["reason"] == "time_limit",
           f"{doc['verdict']} {doc['reason']}")
    expect(doc["parts"] == ["beam 0", "beam 1", "beam 2", "beam 3", "beam 6"], doc["parts"])
    # Reading and checking the meshes come before the limit counts; the decomposition stops.
    expect(wall < 30, f"stopped after {wall:.1f} s")


def main(argv):
    if len(argv) < 3:
        fail(__doc__)
    mode, tsep = argv[1], argv[2]
    modes = {"stl": mode_stl, "obj": mode_obj, "binary": mode_binary, "bad": mode_bad}
    with tempfile.TemporaryDirectory() as tmp:
        if mode == "asap_limit":
            mode_asap_limit(tsep, tmp, argv[3])
        elif mode in modes:
            modes[mode](tsep, tmp)
        else:
            fail("unknown mode " + mode)
    print("ok")


if __name__ == "__main__":
    main(sys.argv)
