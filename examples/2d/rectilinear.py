"""Rectilinear regions (unions of rectangles minus rectangles) as tsep-assembly polygon rings,
and the JSON writer shared by the generators of examples/2d. Python 3 standard library only;
GPL-3.0-or-later, like the rest of tsep."""
import json


def rect_region(solid, empty=()):
    """Region = union(solid rects) minus union(empty rects); rects (x0,y0,x1,y1).
    Returns a list of {"outer": ring, "holes": [rings]} (integer coordinates)."""
    xs = sorted({v for r in list(solid) + list(empty) for v in (r[0], r[2])})
    ys = sorted({v for r in list(solid) + list(empty) for v in (r[1], r[3])})
    def inside(rs, cx, cy):
        return any(r[0] <= cx < r[2] and r[1] <= cy < r[3] for r in rs)
    cell = {}
    for i in range(len(xs) - 1):
        for j in range(len(ys) - 1):
            cx, cy = xs[i], ys[j]
            cell[i, j] = inside(solid, cx, cy) and not inside(empty, cx, cy)
    on = lambda i, j: cell.get((i, j), False)
    # directed boundary edges with the solid on the left (counterclockwise outer rings)
    nxt = {}
    for (i, j), v in cell.items():
        if not v:
            continue
        if not on(i, j - 1): nxt.setdefault((i, j), []).append((i + 1, j))
        if not on(i + 1, j): nxt.setdefault((i + 1, j), []).append((i + 1, j + 1))
        if not on(i, j + 1): nxt.setdefault((i + 1, j + 1), []).append((i, j + 1))
        if not on(i - 1, j): nxt.setdefault((i, j + 1), []).append((i, j))
    for k, v in nxt.items():
        if len(v) != 1:
            raise ValueError("pinched vertex at %r" % ((xs[k[0]], ys[k[1]]),))
    rings, seen = [], set()
    for start in sorted(nxt):
        if start in seen:
            continue
        ring, p = [], start
        while p not in seen:
            seen.add(p); ring.append(p); p = nxt[p][0]
        pts = [(xs[a], ys[b]) for a, b in ring]
        # drop collinear vertices
        out = []
        n = len(pts)
        for k in range(n):
            a, b, c = pts[k - 1], pts[k], pts[(k + 1) % n]
            if (b[0] - a[0]) * (c[1] - b[1]) - (b[1] - a[1]) * (c[0] - b[0]) != 0:
                out.append([b[0], b[1]])
        rings.append(out)
    def area(r):
        return sum(r[k - 1][0] * r[k][1] - r[k][0] * r[k - 1][1] for k in range(len(r))) / 2
    def contains(r, p):
        x, y = p; c = False
        for k in range(len(r)):
            (x0, y0), (x1, y1) = r[k - 1], r[k]
            if (y0 > y) != (y1 > y) and x < x0 + (y - y0) * (x1 - x0) / (y1 - y0):
                c = not c
        return c
    outers = [r for r in rings if area(r) > 0]
    holes = [r for r in rings if area(r) < 0]
    res = [{"outer": o, "holes": []} for o in outers]
    for h in holes:
        p = (h[0][0] + 0.5 * (1 if h[1][0] != h[0][0] else 0), h[0][1])
        # a point just off the hole's first vertex: use the hole's centroid of first edge
        mx = (h[0][0] + h[1][0]) / 2; my = (h[0][1] + h[1][1]) / 2
        cands = [o for o in res if contains(o["outer"], (mx + 1e-3, my + 1e-3)) or contains(o["outer"], (mx - 1e-3, my - 1e-3))]
        cands.sort(key=lambda o: abs(area(o["outer"])))
        cands[0]["holes"].append(h)
    for o in res:
        if not o["holes"]:
            del o["holes"]
    return res


def geom(solid, empty=()):
    """tsep-assembly geometry entry for a rectilinear region."""
    polys = rect_region(solid, empty)
    if len(polys) == 1:
        return {"polygon": polys[0]}
    return {"polygons": polys}


def dumps(doc):
    import json
    head = {key: value for key, value in doc.items() if key != "parts"}
    text = json.dumps(head, indent=2)[:-2] + ',\n  "parts": [\n'
    text += ",\n".join("    " + json.dumps(p, separators=(", ", ": ")) for p in doc["parts"])
    return text + "\n  ]\n}\n"


def document(comment, parts):
    return {"format": "tsep-assembly", "version": 1, "dimension": 2, "units": "mm",
            "comment": comment, "parts": parts}
