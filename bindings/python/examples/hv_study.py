"""h-v curves of two preset icebreakers with uncertainty bands, on Dask.

For each preset and thickness, a Monte Carlo sample of the ice (flexural strength 400-700 kPa,
friction 0.05-0.15, the seed of the breaking) gives the steady speed at full power; the plot
shows the mean and the 5-95 % band, and the last stdout line is JSON.

    .venv/bin/python bindings/python/examples/hv_study.py [out.png] [samples] [scheduler]

(samples per point, default 8; scheduler: a Dask address, default a local cluster of 2.)
"""
import json
import sys

import numpy as np

from ihi import study


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else "hv_study.png"
    n = int(sys.argv[2]) if len(sys.argv) > 2 else 8
    scheduler = sys.argv[3] if len(sys.argv) > 3 else None
    presets = ["healy", "terry_fox"]
    thicknesses = [0.4, 0.7, 1.0, 1.3, 1.6]
    ice = study.monte_carlo(n, rng_seed=2026, flexural_strength=(400e3, 700e3),
                            friction=(0.05, 0.15),
                            seed=lambda rng: int(rng.integers(1, 1_000_000)))
    cases = [dict(c, preset=p, thickness=h, max_time=1200.0)
             for p in presets for h in thicknesses for c in ice]
    df = study.run(study.steady_speed, cases, scheduler=scheduler)
    g = df.groupby(["preset", "thickness"]).steady_speed
    table = g.agg(["mean", lambda s: np.percentile(s, 5), lambda s: np.percentile(s, 95)])
    table.columns = ["mean", "p5", "p95"]
    print(table.to_string())

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6.4, 4.5))
    for p in presets:
        t = table.loc[p]
        ax.plot(t.index, t["mean"] / 0.514444, marker="o", label=p)
        ax.fill_between(t.index, t["p5"] / 0.514444, t["p95"] / 0.514444, alpha=0.25)
    ax.set_xlabel("level ice thickness h, m")
    ax.set_ylabel("steady speed at full power, kn")
    ax.set_title("h-v curves: mean and 5-95 %% over %d ice samples a point" % n)
    ax.axhline(3.0, color="0.6", lw=0.8, ls="--")
    ax.legend()
    fig.savefig(out, dpi=100)
    print(json.dumps({p: {str(h): [round(float(v), 3) for v in table.loc[(p, h)]]
                          for h in thicknesses} for p in presets}))


if __name__ == "__main__":
    main()
