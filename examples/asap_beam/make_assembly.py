#!/usr/bin/env python3
"""Writes beam.json, the tsep-assembly of the ASAP beam (asap_config.json, one OBJ per part).

Each part's assembled pose is its "final_state" [x, y, z, rx, ry, rz] (ASAP's config.json): a
rotation, then a translation. Every final pose here turns about z only, by a multiple of pi/2
stored with six decimals (1.570796); the rotation matrix is written with the exact entries
0 and +-1 of that quarter turn, so that faces which meet in the model stay exactly parallel.
"""
import json
import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))


def main():
    with open(os.path.join(HERE, "asap_config.json")) as f:
        config = json.load(f)
    parts = []
    for name, state in config.items():
        x, y, z, rx, ry, rz = state["final_state"]
        if rx != 0 or ry != 0:
            raise SystemExit(f"part {name}: only turns about z are converted")
        quarter = round(rz / (math.pi / 2))
        if abs(rz - quarter * math.pi / 2) > 1e-5:
            raise SystemExit(f"part {name}: {rz} is not a multiple of pi/2")
        c, s = [(1, 0), (0, 1), (-1, 0), (0, -1)][quarter % 4]
        parts.append({
            "name": f"beam {name}",
            "mesh_file": {"path": f"{name}.obj",
                          "rotation": [[c, -s, 0], [s, c, 0], [0, 0, 1]],
                          "translation": [x, y, z]},
        })
    doc = {"format": "tsep-assembly", "version": 1, "dimension": 3, "units": "mm",
           "comment": "ASAP beam assembly (examples/asap_beam/README.md)", "parts": parts}
    head = json.dumps({k: v for k, v in doc.items() if k != "parts"})[:-1]
    lines = ",\n  ".join(json.dumps(p) for p in parts)
    with open(os.path.join(HERE, "beam.json"), "w") as f:
        f.write(head + ',\n "parts": [\n  ' + lines + "\n ]}\n")


if __name__ == "__main__":
    main()
