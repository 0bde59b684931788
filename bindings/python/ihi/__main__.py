"""python -m ihi: run a scenario file.

    python -m ihi run scenario.toml        run it; print a summary; write what [output] asks
    python -m ihi presets                  list the presets

A scenario (TOML, read with tomllib; SI units, angles in degrees where the key says _deg):

    [ship]
    preset = "healy"          # a preset (python -m ihi presets)
    u = 2.0                   # initial surge, m/s
    power_fraction = 1.0      # of the preset's full power (icebreakers)
    ice_coupling = "stage_commits"  # the default; or "stages", "linear"

    [ice]                     # omit for open water
    thickness = 1.0           # m
    flexural_strength = 500e3 # Pa
    crushing_strength = 1.28e6
    friction = 0.1
    seed = 1
    extent = "half_plane"     # or "everywhere"
    edge_ahead = 0.5          # half plane: its edge this far ahead of the stem, m

    [manoeuvre]
    kind = "zigzag"           # straight, turning, zigzag, pullout, steady, ...
    dt = 0.02
    max_time = 1200.0
    rudder_angle_deg = 20.0
    heading_change_deg = 20.0

    [output]                  # each optional, paths relative to the scenario file
    csv = "track.csv"         # the trajectory
    hdf5 = "track.h5"         # the same, with h5py
    plot = "track.png"        # heading, rudder and speed against time, and the track
    animation = "run.mp4"     # MP4 through ffmpeg, else GIF; frame_every s apart
    frame_every = 10.0
"""
import argparse
import json
import math
import os
import sys
import tomllib

import numpy as np

import ihi

_SHIP_KEYS = {"preset", "u", "power_fraction", "ice_coupling"}
_ICE_KEYS = {"thickness", "flexural_strength", "crushing_strength", "friction", "seed",
             "extent", "edge_ahead", "cell_size"}
_OUT_KEYS = {"csv", "hdf5", "plot", "animation", "frame_every"}


class ScenarioError(ValueError):
    """The scenario file is not one this tool can run (the message says where)."""


def _unknown(section, keys, allowed):
    bad = sorted(set(keys) - allowed)
    if bad:
        raise ScenarioError("[%s]: unknown keys %s (allowed: %s)" % (section, bad, sorted(allowed)))


def load(path):
    """Read and check a scenario file; returns the dict."""
    with open(path, "rb") as f:
        sc = tomllib.load(f)
    for s in sc:
        if s not in ("ship", "ice", "manoeuvre", "output"):
            raise ScenarioError("unknown section [%s]" % s)
    if "ship" not in sc or "preset" not in sc["ship"]:
        raise ScenarioError("[ship] preset = \"...\" is required (python -m ihi presets)")
    _unknown("ship", sc["ship"], _SHIP_KEYS)
    _unknown("ice", sc.get("ice", {}), _ICE_KEYS)
    _unknown("output", sc.get("output", {}), _OUT_KEYS)
    if "manoeuvre" not in sc:
        raise ScenarioError("[manoeuvre] is required (kind = \"straight\", ...)")
    return sc


def build(sc):
    """The ship and ice field (or None) of a scenario."""
    s = sc["ship"]
    coupling = {"stage_commits": ihi._core.lib.IHI_ICE_COUPLING_STAGE_COMMITS,
                "stages": ihi._core.lib.IHI_ICE_COUPLING_STAGES,
                "linear": ihi._core.lib.IHI_ICE_COUPLING_LINEAR}
    cp = s.get("ice_coupling", "stage_commits")
    if cp not in coupling:
        raise ScenarioError("[ship] ice_coupling must be \"stage_commits\", \"stages\" or "
                            "\"linear\", got %r" % cp)
    ship = ihi.Ship.preset(s["preset"], initial__u=float(s.get("u", 0.0)),
                           ice_coupling=coupling[cp])
    if "power_fraction" in s:
        if ship.full_power is None:
            raise ScenarioError("[ship] power_fraction: preset %r has no published power"
                                % s["preset"])
        ship.set_propulsion("power", float(s["power_fraction"]) * ship.full_power)
    ice = None
    if "ice" in sc:
        i = dict(sc["ice"])
        for k in ("thickness", "flexural_strength", "crushing_strength"):
            if k not in i:
                raise ScenarioError("[ice] %s is required" % k)
        kw = {k: i[k] for k in ("friction", "seed", "extent", "cell_size") if k in i}
        if i.get("extent") == "half_plane":
            kw["edge_x"] = ship.hull.particulars["x_fwd"] + float(i.get("edge_ahead", 0.5))
        ice = ihi.IceField(float(i["thickness"]), float(i["flexural_strength"]),
                           float(i["crushing_strength"]), **kw)
    return ship, ice


def _run_fields(m):
    out = {}
    for k, v in m.items():
        if k in ("kind", "dt", "max_time"):
            continue
        if k.endswith("_deg"):
            out[k[:-4]] = math.radians(v) if not isinstance(v, list) else \
                [math.radians(x) for x in v]
        else:
            out[k] = v
    return out


def _bar(t, total, stream):
    width = 30
    k = min(width, int(width * t / total)) if total > 0 else width
    stream.write("\r[%s%s] t = %.0f of %.0f s" % ("#" * k, "." * (width - k), t, total))
    stream.flush()


def run(path, stream=sys.stderr, progress=True):
    """Run a scenario file; returns (summary dict, trajectory). Writes what [output] asks."""
    sc = load(path)
    base = os.path.dirname(os.path.abspath(path))
    m = sc["manoeuvre"]
    kind, dt, T = m.get("kind", "straight"), float(m.get("dt", 0.02)), float(m.get("max_time", 600.0))
    ship, ice = build(sc)
    try:
        fields = _run_fields(m)
        tick = max(T / 50.0, dt)
        shown = [-tick]

        def observer(ship_p, state_p, user):
            t = state_p.t
            if progress and t - shown[0] >= tick:
                shown[0] = t
                _bar(t, T, stream)
            return 0

        cb = ihi._core.ffi.callback("ihi_observer_fn", observer)
        res, traj = ship.run(kind, dt=dt, max_time=T, ice=ice, observer=cb, **fields)
        if progress:
            _bar(T if res["completed"] == 0 else traj["t"][-1], T, stream)
            stream.write("\n")
        summary = {"preset": sc["ship"]["preset"], "manoeuvre": kind, "steps": res["steps"],
                   "completed": res["completed"], "end_time_s": float(traj["t"][-1]),
                   "mean_speed_mps": float(np.mean(np.hypot(traj["u"], traj["v"])))}
        for k in ("advance", "transfer", "tactical_diameter", "steady_speed", "overshoot1",
                  "overshoot2", "time_to_90", "time_to_180"):
            if res.get(k):
                summary[k] = res[k]
        if ice is not None:
            summary["breaks"] = ice.stats["breaks"]
        out = sc.get("output", {})
        if "csv" in out:
            np.savetxt(os.path.join(base, out["csv"]),
                       np.column_stack([traj[n] for n in traj.dtype.names]),
                       delimiter=",", header=",".join(traj.dtype.names), comments="")
        if "hdf5" in out:
            import h5py
            with h5py.File(os.path.join(base, out["hdf5"]), "w") as h:
                h.create_dataset("trajectory", data=traj)
                h.attrs["scenario"] = json.dumps(sc)
        if "plot" in out:
            _plot(traj, os.path.join(base, out["plot"]), summary)
        if "animation" in out:
            from . import animate
            ship2, ice2 = build(sc)
            try:
                frames = animate.record(ship2, ice2, kind, dt=dt, max_time=T,
                                        frame_every=float(out.get("frame_every", 10.0)), **fields)
                summary["animation"] = animate.save(frames, ship2.hull,
                                                    os.path.join(base, out["animation"]))
            finally:
                ship2.close()
                if ice2 is not None:
                    ice2.close()
        return summary, traj
    finally:
        ship.close()
        if ice is not None:
            ice.close()


def _plot(traj, path, summary):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.5))
    ax[0].plot(traj["t"], np.degrees(traj["psi"]), label="heading, deg")
    ax[0].plot(traj["t"], np.degrees(traj["rudder"]), label="rudder, deg")
    ax[0].plot(traj["t"], np.hypot(traj["u"], traj["v"]) * 10.0, label="speed x 10, m/s")
    ax[0].set_xlabel("t, s")
    ax[0].legend()
    ax[1].plot(traj["y0"], traj["x0"])
    ax[1].set_aspect("equal")
    ax[1].set_xlabel("y0 (east), m")
    ax[1].set_ylabel("x0 (north), m")
    fig.suptitle("%s, %s" % (summary["preset"], summary["manoeuvre"]))
    fig.savefig(path, dpi=100)
    plt.close(fig)


def main(argv=None):
    p = argparse.ArgumentParser(prog="python -m ihi", description=__doc__.split("\n")[0])
    sub = p.add_subparsers(dest="cmd", required=True)
    r = sub.add_parser("run", help="run a scenario file (TOML)")
    r.add_argument("scenario")
    r.add_argument("--quiet", action="store_true", help="no progress bar")
    sub.add_parser("presets", help="list the presets")
    a = p.parse_args(argv)
    if a.cmd == "presets":
        for name in ihi.presets():
            print(name)
        return 0
    try:
        summary, _ = run(a.scenario, progress=not a.quiet)
    except (ScenarioError, ihi.IhiError, OSError, tomllib.TOMLDecodeError) as e:
        print("python -m ihi: %s: %s" % (a.scenario, e), file=sys.stderr)
        return 2
    for k, v in summary.items():
        print("%-20s %s" % (k, "%.6g" % v if isinstance(v, float) else v))
    print(json.dumps(summary))
    return 0


if __name__ == "__main__":
    sys.exit(main())
