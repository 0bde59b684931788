#!/usr/bin/env python3
"""Plot a libihi example's CSV time series: heading and rudder against time
(like the seed paper's Figures 6 and 7) and the trajectory.

usage: plot_run.py run.csv [out_prefix]
writes out_prefix_heading.png and out_prefix_track.png (prefix: the CSV's name)
Needs matplotlib (Debian: apt-get install python3-matplotlib).
"""
import csv
import os
import sys


def main():
    if len(sys.argv) < 2:
        print(__doc__)
        return 2
    path = sys.argv[1]
    prefix = sys.argv[2] if len(sys.argv) > 2 else os.path.splitext(path)[0]
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib is not installed: apt-get install python3-matplotlib", file=sys.stderr)
        return 1
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        print("no rows in", path, file=sys.stderr)
        return 1
    col = lambda k: [float(r[k]) for r in rows]
    t = col("t_s")
    title = os.path.basename(prefix)

    fig, ax = plt.subplots(figsize=(8, 4))
    ax.plot(t, col("psi_deg"), label="heading (deg)")
    ax.plot(t, col("rudder_deg"), label="rudder (deg)")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("deg")
    ax.grid(True, alpha=0.3)
    ax.legend()
    ax.set_title(title)
    fig.tight_layout()
    fig.savefig(prefix + "_heading.png", dpi=110)

    fig, ax = plt.subplots(figsize=(6, 6))
    ax.plot(col("y0_m"), col("x0_m"))  # east to the right, north up
    ax.set_xlabel("y0, east (m)")
    ax.set_ylabel("x0, north (m)")
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(True, alpha=0.3)
    ax.set_title(title + ": track")
    fig.tight_layout()
    fig.savefig(prefix + "_track.png", dpi=110)
    print("wrote", prefix + "_heading.png", "and", prefix + "_track.png")
    return 0


if __name__ == "__main__":
    sys.exit(main())
