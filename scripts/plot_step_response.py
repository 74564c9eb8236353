#!/usr/bin/env python3
"""Draws the knee step responses of bench/step_response (its --csv) as an SVG line chart.

Usage: plot_step_response.py CSV SVG
Standard library only: one polyline per column, the time on x (ms), the angle on y (degrees).
"""
import csv
import sys

COLOURS = ["#1f77b4", "#6baed6", "#d62728", "#ff9896", "#2ca02c", "#98df8a"]


def main():
    if len(sys.argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    with open(sys.argv[1], newline="") as f:
        rows = list(csv.reader(f))
    names, data = rows[0][1:], [[float(v) for v in r] for r in rows[1:]]
    t = [r[0] * 1000.0 for r in data]
    ymax = max(max(r[1:]) for r in data)
    w, h, left, bottom, top, right = 720, 400, 60, 50, 20, 230
    pw, ph = w - left - right, h - top - bottom
    sx = lambda x: left + pw * x / t[-1]
    sy = lambda y: top + ph * (1.0 - y / (1.1 * ymax))
    out = ['<svg xmlns="http://www.w3.org/2000/svg" width="%d" height="%d" font-family="sans-serif" '
           'font-size="12">' % (w, h), '<rect width="100%" height="100%" fill="white"/>']
    out.append('<line x1="%d" y1="%d" x2="%d" y2="%d" stroke="black"/>' % (left, top + ph, left + pw, top + ph))
    out.append('<line x1="%d" y1="%d" x2="%d" y2="%d" stroke="black"/>' % (left, top, left, top + ph))
    for ms in range(0, int(t[-1]) + 1, 50):
        out.append('<text x="%.1f" y="%d" text-anchor="middle">%d</text>' % (sx(ms), top + ph + 16, ms))
    for deg in range(0, int(1.1 * ymax) + 1):
        out.append('<text x="%d" y="%.1f" text-anchor="end">%d</text>' % (left - 6, sy(deg) + 4, deg))
        out.append('<line x1="%d" y1="%.1f" x2="%d" y2="%.1f" stroke="#eee"/>' % (left, sy(deg), left + pw, sy(deg)))
    out.append('<text x="%d" y="%d" text-anchor="middle">time after the command (ms)</text>' % (left + pw / 2, h - 10))
    out.append('<text x="14" y="%d" transform="rotate(-90 14 %d)" text-anchor="middle">knee angle change (°)</text>'
               % (top + ph / 2, top + ph / 2))
    for k, name in enumerate(names):
        pts = " ".join("%.1f,%.1f" % (sx(t[i]), sy(data[i][k + 1])) for i in range(len(t)))
        out.append('<polyline fill="none" stroke="%s" stroke-width="1.5" points="%s"/>' % (COLOURS[k % 6], pts))
        y = top + 16 + 18 * k
        out.append('<line x1="%d" y1="%d" x2="%d" y2="%d" stroke="%s" stroke-width="2"/>'
                   % (left + pw + 12, y - 4, left + pw + 32, y - 4, COLOURS[k % 6]))
        out.append('<text x="%d" y="%d">%s</text>' % (left + pw + 38, y, name))
    out.append("</svg>")
    with open(sys.argv[2], "w") as f:
        f.write("\n".join(out) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
