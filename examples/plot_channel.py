#!/usr/bin/env python3
"""Plot channel edges written by examples/channel_edges (or any CSV of
x1_m,y1_m,x2_m,y2_m segments) as a PNG: east to the right, north up.

usage: plot_channel.py edges.csv out.png [title]
Needs matplotlib (Debian: apt-get install python3-matplotlib).
"""
import csv
import sys


def main():
    if len(sys.argv) < 3:
        print(__doc__)
        return 2
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        from matplotlib.collections import LineCollection
    except ImportError:
        print("matplotlib is not installed: apt-get install python3-matplotlib", file=sys.stderr)
        return 1
    with open(sys.argv[1], newline="") as f:
        segs = [[(float(r["y1_m"]), float(r["x1_m"])), (float(r["y2_m"]), float(r["x2_m"]))]
                for r in csv.DictReader(f)]
    if not segs:
        print("no segments", file=sys.stderr)
        return 1
    fig, ax = plt.subplots(figsize=(5.5, 5.5))
    ax.add_collection(LineCollection(segs, colors="#1f4e9c", linewidths=0.5))
    xs = [p[0] for s in segs for p in s]
    ys = [p[1] for s in segs for p in s]
    ax.set_xlim(min(xs) - 10, max(xs) + 10)
    ax.set_ylim(min(ys) - 10, max(ys) + 10)
    ax.set_aspect("equal")
    ax.set_xlabel("y0, east (m)")
    ax.set_ylabel("x0, north (m)")
    ax.set_title(sys.argv[3] if len(sys.argv) > 3 else "ice edge")
    ax.grid(True, alpha=0.3)
    fig.tight_layout()
    fig.savefig(sys.argv[2], dpi=80)
    print("wrote", sys.argv[2])
    return 0


if __name__ == "__main__":
    sys.exit(main())
