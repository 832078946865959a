#!/usr/bin/env python3
"""PSNR against time per pixel, as an SVG scatter plot (standard library only).

    plot_psnr_time.py RESULTS.tsv OUT.svg

RESULTS.tsv: a header line, then "scene<TAB>filter<TAB>psnr<TAB>ns" lines
(ns: time per pixel in nanoseconds, "-" when not measured; such rows are
left out). One panel per scene, time on a log axis.
"""
import math
import sys
from collections import OrderedDict

COLOURS = {"texkit": "#1f77b4", "llvmpipe": "#d62728", "oiio": "#2ca02c"}


def engine(name):
    return name.split()[0]


def main(src, dst):
    scenes = OrderedDict()
    with open(src) as f:
        next(f)
        for line in f:
            scene, filt, psnr, ns = line.rstrip("\n").split("\t")
            if ns == "-" or psnr == "-":
                continue
            scenes.setdefault(scene, []).append((filt, float(psnr), float(ns)))
    pw, ph, ml, mb, mt = 420, 300, 60, 45, 30
    width = pw * len(scenes) + 20
    height = ph + 40
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" '
           f'font-family="sans-serif" font-size="11">',
           f'<rect width="{width}" height="{height}" fill="white"/>']
    for k, (scene, rows) in enumerate(scenes.items()):
        x0 = 10 + k * pw
        t_lo = min(r[2] for r in rows) / 1.5
        t_hi = max(r[2] for r in rows) * 1.5
        p_lo = math.floor(min(r[1] for r in rows) / 5) * 5
        p_hi = math.ceil(max(r[1] for r in rows) / 5) * 5 + 1
        iw, ih = pw - ml - 20, ph - mt - mb

        def X(t):
            return x0 + ml + iw * (math.log(t) - math.log(t_lo)) / (math.log(t_hi) - math.log(t_lo))

        def Y(p):
            return mt + ih * (1 - (p - p_lo) / (p_hi - p_lo))

        out.append(f'<text x="{x0 + ml + iw / 2}" y="18" text-anchor="middle" font-size="13">{scene}</text>')
        out.append(f'<rect x="{x0 + ml}" y="{mt}" width="{iw}" height="{ih}" fill="none" stroke="#888"/>')
        p = p_lo
        while p <= p_hi:
            out.append(f'<line x1="{x0 + ml}" x2="{x0 + ml + iw}" y1="{Y(p):.1f}" y2="{Y(p):.1f}" stroke="#eee"/>')
            out.append(f'<text x="{x0 + ml - 4}" y="{Y(p) + 4:.1f}" text-anchor="end">{p}</text>')
            p += 5
        decade = 10 ** math.floor(math.log10(t_lo))
        while decade <= t_hi:
            for m in (1, 2, 5):
                t = decade * m
                if t_lo <= t <= t_hi:
                    out.append(f'<line x1="{X(t):.1f}" x2="{X(t):.1f}" y1="{mt}" y2="{mt + ih}" stroke="#eee"/>')
                    out.append(f'<text x="{X(t):.1f}" y="{mt + ih + 14}" text-anchor="middle">{t:g}</text>')
            decade *= 10
        out.append(f'<text x="{x0 + ml + iw / 2}" y="{mt + ih + 32}" text-anchor="middle">'
                   'time per pixel (ns, log)</text>')
        out.append(f'<text x="{x0 + 14}" y="{mt + ih / 2}" text-anchor="middle" '
                   f'transform="rotate(-90 {x0 + 14} {mt + ih / 2})">PSNR from the truth (dB)</text>')
        for filt, psnr, ns in rows:
            c = COLOURS.get(engine(filt), "#555")
            out.append(f'<circle cx="{X(ns):.1f}" cy="{Y(psnr):.1f}" r="4" fill="{c}"/>')
            out.append(f'<text x="{X(ns) + 6:.1f}" y="{Y(psnr) - 5:.1f}" fill="{c}">{filt}</text>')
    out.append("</svg>")
    with open(dst, "w") as f:
        f.write("\n".join(out) + "\n")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
