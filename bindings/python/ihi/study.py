"""Parameter studies on Dask: map a run over a grid or a Monte Carlo sample of cases (thickness,
strength, friction, seed, speed, ship, ...), on a local cluster by default or on any Dask
scheduler, with the results as a pandas DataFrame.

    from ihi import study
    cases = study.grid(preset=["healy", "terry_fox"], thickness=[0.5, 1.0, 1.5], seed=[1, 2, 3])
    df = study.run(study.steady_speed, cases)              # local cluster, 2 workers
    df = study.run(study.steady_speed, cases, scheduler="tcp://10.0.0.5:8786")

A case is a dict of keyword arguments of the function; the function returns a dict of
results (numbers), and must be importable by the workers (a module-level function). Each case
runs in one worker process, so every ship and ice field lives and dies on one worker.
"""
import itertools
import sys
import time

import numpy as np

__all__ = ["grid", "monte_carlo", "run", "steady_speed"]


def grid(**axes):
    """Every combination of the given values: grid(thickness=[0.5, 1.0], seed=[1, 2]) gives four
    cases, in order (the last axis fastest)."""
    names = list(axes)
    for n in names:
        if isinstance(axes[n], (str, bytes)) or not hasattr(axes[n], "__iter__"):
            raise TypeError("grid(%s=...) must be a list of values" % n)
    return [dict(zip(names, values)) for values in itertools.product(*(axes[n] for n in names))]


def monte_carlo(n, rng_seed=0, **dists):
    """n cases drawn at random, reproducibly from rng_seed: each keyword is a (low, high) tuple
    (uniform), a list (a uniform choice), a callable rng -> value, or a constant.
    monte_carlo(50, flexural_strength=(400e3, 700e3), friction=(0.05, 0.15),
    seed=lambda rng: int(rng.integers(1, 10**6))) (a "seed" axis is the ice's;
    the generator's own is rng_seed)."""
    if n < 1:
        raise ValueError("n must be >= 1, got %r" % (n,))
    rng = np.random.default_rng(rng_seed)
    cases = []
    for _ in range(n):
        c = {}
        for k, d in dists.items():
            if callable(d):
                c[k] = d(rng)
            elif isinstance(d, tuple) and len(d) == 2:
                c[k] = float(rng.uniform(d[0], d[1]))
            elif isinstance(d, list):
                c[k] = d[int(rng.integers(0, len(d)))]
            else:
                c[k] = d
        cases.append(c)
    return cases


def _call(function, case):
    out = function(**case)
    if not isinstance(out, dict):
        raise TypeError("%s returned %r, not a dict of results" % (function.__name__, type(out)))
    return out


def _bar(done, total, t0, stream):
    width = 30
    k = int(width * done / total)
    stream.write("\r[%s%s] %d/%d cases, %.0f s" % ("#" * k, "." * (width - k), done, total,
                                                  time.time() - t0))
    stream.flush()


def run(function, cases, scheduler=None, n_workers=2, progress=True, stream=None):
    """Run function(**case) for every case on Dask and return a pandas DataFrame: one row per
    case, in the cases' order, its parameters then the function's results. scheduler: None for
    a local cluster of n_workers processes (one thread each), an address ("tcp://host:8786")
    for an existing scheduler, or a distributed.Client. progress prints a bar to stream
    (stderr by default). A failing case raises its exception (the others are cancelled)."""
    import pandas as pd
    from distributed import Client, LocalCluster, as_completed

    cases = list(cases)
    if not cases:
        raise ValueError("no cases to run")
    stream = stream or sys.stderr
    own_cluster = own_client = None
    if isinstance(scheduler, Client):
        client = scheduler
    elif scheduler is None:
        own_cluster = LocalCluster(n_workers=n_workers, threads_per_worker=1, processes=True,
                                   dashboard_address=None)
        client = own_client = Client(own_cluster)
    else:
        client = own_client = Client(scheduler)
    try:
        futures = [client.submit(_call, function, c, pure=False) for c in cases]
        index = {f.key: i for i, f in enumerate(futures)}
        results = [None] * len(cases)
        t0 = time.time()
        if progress:
            _bar(0, len(cases), t0, stream)
        for done, f in enumerate(as_completed(futures), 1):
            results[index[f.key]] = f.result()
            if progress:
                _bar(done, len(cases), t0, stream)
        if progress:
            stream.write("\n")
    finally:
        if own_client is not None:
            own_client.close()
        if own_cluster is not None:
            own_cluster.close()
    rows = [dict(c, **r) for c, r in zip(cases, results)]
    return pd.DataFrame(rows)


def steady_speed(preset, thickness, flexural_strength=500e3, crushing_strength=1.28e6,
                 friction=0.1, seed=1, power_fraction=1.0, dt=0.02, max_time=1500.0,
                 steady_window=200.0):
    """One point of an h-v curve: the preset at power_fraction of its full power, started at
    2 m/s just short of the edge of level ice of this thickness (m) and strengths (Pa), run
    straight until its speed settles (IHI_MANOEUVRE_STEADY: two windows' means within 1 %, or
    a stall below 0.05 m/s) or max_time. Returns steady_speed (m/s: the settled speed, or the
    mean over the last window when it did not settle in max_time), settled (1 or 0), stalled
    (1 when the speed fell below 0.05 m/s) and the ice field's breaks."""
    import ihi

    with ihi.Ship.preset(preset, initial__u=2.0) as ship:
        if ship.full_power is None:
            raise ValueError("preset %r has no published power" % preset)
        ship.set_propulsion("power", power_fraction * ship.full_power)
        x_fwd = ship.hull.particulars["x_fwd"]
        with ihi.IceField(thickness, flexural_strength, crushing_strength, friction=friction,
                          seed=seed, extent="half_plane", edge_x=x_fwd + 0.5) as ice:
            r, tr = ship.run("steady", dt=dt, max_time=max_time, ice=ice,
                             steady_window=steady_window, stride=10)
            last = tr[tr["t"] >= tr["t"][-1] - steady_window]
            mean = float(np.mean(np.hypot(last["u"], last["v"])))
            stalled = int(r["completed"] == 1 and mean < 0.05 or tr["u"][-1] < 0.05)
            v = r["steady_speed"] if r["completed"] and not stalled else (0.0 if stalled else mean)
            return {"steady_speed": v, "settled": int(r["completed"]), "stalled": stalled,
                    "breaks": ice.stats["breaks"]}
