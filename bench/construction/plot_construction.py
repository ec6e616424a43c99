#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Fig. 6.6 of the dissertation from the JSON lines of tsep_bench_construction --out.

One panel per shape (default: boxes on top, triangles below; shapes missing from the file are
left out). Per order (CH, CF, RH): the mean number of constraints per k with error bars of one
empirical standard deviation, and the least-squares fit a k^2 + b k + c of the means (fitted
here to the plotted points, the same fit the bench prints). The upper bound k(k-1)/2 (the
complete D-node) is drawn too and clipped at the top of the panel. --dissertation adds the fits
of the dissertation's Table 6.6 (dashed) for boxes and triangles.

Standard library only; writes a plain SVG.

  plot_construction.py IN.jsonl OUT.svg [--shapes box,triangle] [--orders CH,CF,RH]
      [--dissertation] [--ymax Y] [--title TEXT]
"""

import argparse
import json
import math
import sys

COLOURS = {"CH": "#1f5fa8", "CF": "#d0501a", "RH": "#2e8b3a", "FG": "#7a3d9a"}
MARKERS = {"CH": "circle", "CF": "square", "RH": "triangle", "FG": "diamond"}
SHAPE_TITLES = {"box": "Boxes", "triangle": "Triangles", "octagon": "Octagons"}
# Table 6.6 of the dissertation: (a, b, c) of a k^2 + b k + c.
DISSERTATION_FITS = {
    ("box", "CH"): (3.3e-3, 2.8, -6.9),
    ("box", "CF"): (4.1e-2, 3.3, -9.3),
    ("box", "RH"): (8.8e-2, 4.2, -14.0),
    ("triangle", "CH"): (3.9e-3, 3.3, -8.5),
    ("triangle", "CF"): (6.5e-2, 3.8, -12.0),
    ("triangle", "RH"): (1.1e-1, 4.4, -16.0),
}

WIDTH = 800
PANEL_H = 380
MARGIN_L, MARGIN_R, MARGIN_T, MARGIN_B = 70, 205, 40, 50
HEADER_H = 30


def read_points(path):
    """(shape, order) -> {k: (mean, sd)}, and the first data line (for the caption)."""
    points, first = {}, None
    with open(path, encoding="utf-8") as f:
        for n, line in enumerate(f, 1):
            line = line.strip()
            if not line:
                continue
            j = json.loads(line)
            if j.get("bench") != "construction" or "fit" in j:
                continue
            if first is None:
                first = j
            floorgraph = j.get("mode") == "floorgraph"
            mean = j["pairs_mean"] if floorgraph else j["rows_mean"]
            sd = j["pairs_sd"] if floorgraph else j["rows_sd"]
            cell = points.setdefault((j["shape"], j["order"]), {})
            if j["k"] in cell:
                sys.exit(f"{path}:{n}: {j['shape']} {j['order']} k = {j['k']} appears twice "
                         "(one run per file)")
            cell[j["k"]] = (mean, sd)
    if first is None:
        sys.exit(f"{path}: no construction data lines")
    return points, first


def fit_quadratic(ks, ys):
    """Least squares a k^2 + b k + c: the 3 x 3 normal equations, Gaussian elimination."""
    m = [[0.0] * 4 for _ in range(3)]
    for k, y in zip(ks, ys):
        f = (k * k, k, 1.0)
        for r in range(3):
            for c in range(3):
                m[r][c] += f[r] * f[c]
            m[r][3] += f[r] * y
    for p in range(3):
        best = max(range(p, 3), key=lambda r: abs(m[r][p]))
        m[p], m[best] = m[best], m[p]
        if m[p][p] == 0.0:
            return None
        for r in range(3):
            if r != p:
                g = m[r][p] / m[p][p]
                m[r] = [m[r][c] - g * m[p][c] for c in range(4)]
    return tuple(m[i][3] / m[i][i] for i in range(3))


def nice_step(span, target=6):
    """A tick step of 1, 2 or 5 times a power of ten giving about `target` ticks."""
    raw = span / target
    p = 10 ** math.floor(math.log10(raw))
    for m in (1, 2, 5, 10):
        if m * p >= raw:
            return m * p
    return 10 * p


def fmt(v):
    return f"{v:g}" if abs(v - round(v)) > 1e-9 else str(int(round(v)))


def esc(s):
    return s.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")


def marker(kind, x, y, colour, r=3.6):
    if kind == "circle":
        return f'<circle cx="{x:.2f}" cy="{y:.2f}" r="{r}" fill="{colour}"/>'
    if kind == "square":
        return (f'<rect x="{x - r:.2f}" y="{y - r:.2f}" width="{2 * r}" height="{2 * r}" '
                f'fill="{colour}"/>')
    if kind == "triangle":
        pts = [(x, y - 1.2 * r), (x - 1.1 * r, y + 0.8 * r), (x + 1.1 * r, y + 0.8 * r)]
    else:  # diamond
        pts = [(x, y - 1.3 * r), (x - r, y), (x, y + 1.3 * r), (x + r, y)]
    return ('<polygon points="' + " ".join(f"{a:.2f},{b:.2f}" for a, b in pts) +
            f'" fill="{colour}"/>')


def curve(f, k0, k1, sx, sy, n=120):
    pts = []
    for i in range(n + 1):
        k = k0 + (k1 - k0) * i / n
        pts.append(f"{sx(k):.2f},{sy(f(k)):.2f}")
    return " ".join(pts)


def panel(out, top, shape, orders, points, args, panel_index):
    series = [(o, points[(shape, o)]) for o in orders if (shape, o) in points]
    ks_all = sorted({k for _, s in series for k in s})
    kmin = 0
    kstep = nice_step(max(ks_all), 10)
    # A little room right of the last k for its markers and error bars.
    kmax = max(ks_all) + 0.05 * max(ks_all)
    ytop = args.ymax
    if ytop is None:
        ytop = max(m + sd for _, s in series for m, sd in s.values()) * 1.08
    ystep = nice_step(ytop, 6)
    ytop = math.ceil(ytop / ystep) * ystep

    x0, x1 = MARGIN_L, WIDTH - MARGIN_R
    y0, y1 = top + MARGIN_T, top + PANEL_H - MARGIN_B  # y0: top of the plot area

    def sx(k):
        return x0 + (k - kmin) / (kmax - kmin) * (x1 - x0)

    def sy(v):
        return y1 - v / ytop * (y1 - y0)

    clip = f"clip{panel_index}"
    out.append(f'<clipPath id="{clip}"><rect x="{x0}" y="{y0}" width="{x1 - x0}" '
               f'height="{y1 - y0}"/></clipPath>')
    out.append(f'<text x="{(x0 + x1) / 2:.1f}" y="{y0 - 14}" text-anchor="middle" '
               f'font-size="15" font-weight="bold">{esc(SHAPE_TITLES.get(shape, shape))}</text>')
    # Grid, ticks and labels.
    v = 0.0
    while v <= ytop + 1e-9:
        y = sy(v)
        out.append(f'<line x1="{x0}" y1="{y:.2f}" x2="{x1}" y2="{y:.2f}" stroke="#e4e4e4"/>')
        out.append(f'<line x1="{x0 - 5}" y1="{y:.2f}" x2="{x0}" y2="{y:.2f}" stroke="black"/>')
        out.append(f'<text x="{x0 - 8}" y="{y + 4:.2f}" text-anchor="end" font-size="12">'
                   f"{fmt(v)}</text>")
        v += ystep
    k = kmin
    while k <= kmax + 1e-9:
        x = sx(k)
        out.append(f'<line x1="{x:.2f}" y1="{y1}" x2="{x:.2f}" y2="{y1 + 5}" stroke="black"/>')
        out.append(f'<text x="{x:.2f}" y="{y1 + 19}" text-anchor="middle" font-size="12">'
                   f"{fmt(k)}</text>")
        k += kstep
    out.append(f'<rect x="{x0}" y="{y0}" width="{x1 - x0}" height="{y1 - y0}" fill="none" '
               'stroke="black"/>')
    out.append(f'<text x="{(x0 + x1) / 2:.1f}" y="{y1 + 38}" text-anchor="middle" '
               'font-size="13">k (number of parts)</text>')
    out.append(f'<text transform="translate({x0 - 50},{(y0 + y1) / 2:.1f}) rotate(-90)" '
               'text-anchor="middle" font-size="13">constraints in the cell</text>')

    legend = []
    kfirst, klast = min(ks_all), max(ks_all)
    # Upper bound k(k-1)/2, clipped at the top.
    out.append(f'<polyline clip-path="url(#{clip})" fill="none" stroke="black" '
               'stroke-width="1.4" stroke-dasharray="2,3" points="' +
               curve(lambda q: q * (q - 1) / 2, kfirst, klast, sx, sy) + '"/>')
    legend.append(("line", "black", "2,3", "k(k-1)/2"))
    if args.dissertation:
        for o, _ in series:
            f = DISSERTATION_FITS.get((shape, o))
            if f is None:
                continue
            a, b, c = f
            out.append(f'<polyline clip-path="url(#{clip})" fill="none" stroke="{COLOURS[o]}" '
                       'stroke-width="1.2" stroke-dasharray="7,4" opacity="0.8" points="' +
                       curve(lambda q: a * q * q + b * q + c, kfirst, klast, sx, sy) + '"/>')
    # Per order: fitted curve, error bars, means. Small x offsets keep the bars apart.
    offsets = {o: (i - (len(series) - 1) / 2) * 0.35 for i, (o, _) in enumerate(series)}
    for o, s in series:
        colour = COLOURS.get(o, "black")
        ks = sorted(s)
        f = fit_quadratic(ks, [s[q][0] for q in ks]) if len(ks) >= 3 else None
        if f is not None:
            a, b, c = f
            out.append(f'<polyline clip-path="url(#{clip})" fill="none" stroke="{colour}" '
                       'stroke-width="1.6" points="' +
                       curve(lambda q: a * q * q + b * q + c, kfirst, klast, sx, sy) + '"/>')
            label = (f"{o}: {a:.1e} k² {'+' if b >= 0 else '−'} {abs(b):.2f} k "
                     f"{'+' if c >= 0 else '−'} {abs(c):.1f}")
        else:
            label = o
        for q in ks:
            m, sd = s[q]
            x = sx(q + offsets[o])
            if sd > 0:
                ya, yb = sy(m - sd), sy(m + sd)
                out.append(f'<g stroke="{colour}" stroke-width="1.1" clip-path="url(#{clip})">'
                           f'<line x1="{x:.2f}" y1="{ya:.2f}" x2="{x:.2f}" y2="{yb:.2f}"/>'
                           f'<line x1="{x - 3:.2f}" y1="{ya:.2f}" x2="{x + 3:.2f}" y2="{ya:.2f}"/>'
                           f'<line x1="{x - 3:.2f}" y1="{yb:.2f}" x2="{x + 3:.2f}" y2="{yb:.2f}"/>'
                           "</g>")
            out.append(marker(MARKERS.get(o, "circle"), x, sy(m), colour))
        legend.append(("order", colour, MARKERS.get(o, "circle"), label))
    if args.dissertation and any((shape, o) in DISSERTATION_FITS for o, _ in series):
        legend.append(("line", "#666666", "7,4", "dissertation, Tab. 6.6"))
    # Legend to the right of the plot area.
    lx, ly = x1 + 14, y0 + 8
    for kind, colour, style, label in legend:
        if kind == "line":
            out.append(f'<line x1="{lx}" y1="{ly}" x2="{lx + 24}" y2="{ly}" stroke="{colour}" '
                       f'stroke-width="1.4" stroke-dasharray="{style}"/>')
        else:
            out.append(f'<line x1="{lx}" y1="{ly}" x2="{lx + 24}" y2="{ly}" stroke="{colour}" '
                       'stroke-width="1.6"/>')
            out.append(marker(style, lx + 12, ly, colour))
        words = label.split(": ", 1)
        out.append(f'<text x="{lx + 30}" y="{ly + 4}" font-size="11">{esc(words[0])}</text>')
        if len(words) == 2:
            out.append(f'<text x="{lx + 30}" y="{ly + 17}" font-size="9.5" fill="#333333">'
                       f"{esc(words[1])}</text>")
            ly += 13
        ly += 22


def caption(first, args):
    if args.title:
        return args.title
    n = first["placements"]
    parts = [f"{n} placement" + ("" if n == 1 else "s")]
    if first.get("layout") == "regular":
        parts.append(f"regular square, clearance {first['clearance']:g}, "
                     f"jitter {first['jitter']:g}")
    else:
        parts.append(f"random, density {first['density']:g}")
    parts.append(f"seed {first['seed']}")
    parts.append("exact" if first.get("exact", True) else "float verdicts")
    return "Cell description sizes (mean, ± 1 sd) — " + ", ".join(parts)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("input", help="JSON lines from tsep_bench_construction --out")
    ap.add_argument("output", help="SVG file to write")
    ap.add_argument("--shapes", default="box,triangle")
    ap.add_argument("--orders", default="CH,CF,RH")
    ap.add_argument("--dissertation", action="store_true",
                    help="add the fits of the dissertation's Table 6.6 (dashed)")
    ap.add_argument("--ymax", type=float, help="top of the y axis (default: from the data)")
    ap.add_argument("--title")
    args = ap.parse_args()
    points, first = read_points(args.input)
    orders = [o for o in args.orders.split(",") if o]
    shapes = [s for s in args.shapes.split(",")
              if any((s, o) in points for o in orders)]
    if not shapes:
        sys.exit(f"{args.input}: none of the shapes {args.shapes} with orders {args.orders}")
    height = HEADER_H + PANEL_H * len(shapes)
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{WIDTH}" height="{height}" '
           f'viewBox="0 0 {WIDTH} {height}" font-family="DejaVu Sans, Arial, sans-serif">',
           f'<rect width="{WIDTH}" height="{height}" fill="white"/>',
           f'<text x="{WIDTH / 2}" y="20" text-anchor="middle" font-size="13">'
           f"{esc(caption(first, args))}</text>"]
    for i, shape in enumerate(shapes):
        panel(out, HEADER_H + i * PANEL_H, shape, orders, points, args, i)
    out.append("</svg>")
    with open(args.output, "w", encoding="utf-8") as f:
        f.write("\n".join(out) + "\n")


if __name__ == "__main__":
    main()
