"""Animation of a run in ice, like OSIS-IHI's AVI output: the ship's outline, the channel edges
as they grow, the ice force as an arrow, and heading, speed and time beside it. MP4 through
ffmpeg when it is installed, else an animated GIF (Pillow).

    import ihi, ihi.animate
    ship = ihi.Ship.preset("healy", initial__u=2.0)
    ice = ihi.IceField(1.0, 500e3, 1.28e6, extent="half_plane",
                       edge_x=ship.hull.particulars["x_fwd"] + 0.5)
    frames = ihi.animate.record(ship, ice, "turning", dt=0.02, max_time=900.0,
                                frame_every=5.0, rudder_angle=ihi.deg(35))
    ihi.animate.save(frames, ship.hull, "turn.mp4")
"""
import math
import shutil

import numpy as np

from ._core import _MANOEUVRES, ffi, lib, _check, _out, _set_fields, _to_dict

__all__ = ["record", "save"]


def record(ship, ice, manoeuvre="straight", dt=0.02, max_time=600.0, frame_every=5.0,
           view=None, **fields):
    """Run the manoeuvre (as Ship.run) and keep a frame every frame_every seconds: the state,
    the ice forces (N, N m: total, breaking, buoyancy, clearing) and the channel polylines
    within view metres of the ship (default 3 ship lengths). Returns the list of frames
    (dicts)."""
    if manoeuvre not in _MANOEUVRES:
        raise ValueError("manoeuvre must be one of %s, got %r" % (sorted(_MANOEUVRES), manoeuvre))
    if not (frame_every > 0.0):
        raise ValueError("frame_every must be > 0 s, got %r" % (frame_every,))
    L = ship.hull.particulars["lpp"]
    half = (view or 3.0 * L) / 2.0
    frames, next_t, err = [], [None], []

    def observe(ship_p, state_p, user):
        try:
            st = _to_dict(state_p[0])
            # (a frame is due within a thousandth of frame_every: t sums steps and rounds)
            if next_t[0] is not None and st["t"] < next_t[0] - 1e-3 * frame_every:
                return 0
            next_t[0] = st["t"] + frame_every
            f = _out("ihi_forces")
            ice_f = {"ice": [0.0] * 3}
            if lib.ihi_ship_get_last_forces(ship_p, f) == lib.IHI_OK:
                ice_f = {k: list(getattr(f, k)) for k in
                         ("ice", "ice_breaking", "ice_buoyancy", "ice_clearing")}
            x, y = st["x0"], st["y0"]
            lines = ice.polylines(x - half, y - half, x + half, y + half)
            frames.append({"state": st, "forces": ice_f, "polylines": lines,
                           "view": (x - half, y - half, x + half, y + half)})
            return 0
        except Exception as e:  # reported after the run; stop it
            err.append(e)
            return -1

    cb = ffi.callback("ihi_observer_fn", observe)
    d = ffi.new("ihi_run_def *")
    lib.ihi_run_def_init(d, getattr(lib, _MANOEUVRES[manoeuvre]))
    d.dt, d.max_time = dt, max_time
    keep = _set_fields(d, fields, "ihi_run_def")  # noqa: F841 (alive for the run)
    d.observer = cb
    d.ice = ice._p()
    r = _out("ihi_run_result")
    st = lib.ihi_ship_run(ship._p(), d, r)
    if err:
        raise err[0]
    _check(st, ship._err)
    return frames


def _outline(hull):
    w = hull.waterline
    return np.column_stack([w["x"], w["y"]])


def save(frames, hull, path, fps=10, dpi=100):
    """Render the frames to path: .mp4 through ffmpeg (when on PATH; else the file is written
    as a GIF beside it, path with .gif), or .gif through Pillow. Returns the path written."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib import animation

    if not frames:
        raise ValueError("no frames to render")
    if path.endswith(".mp4") and not shutil.which("ffmpeg"):
        path = path[:-4] + ".gif"
    body = _outline(hull)
    fig, ax = plt.subplots(figsize=(6.4, 6.4))
    fmax = max(math.hypot(fr["forces"]["ice"][0], fr["forces"]["ice"][1]) for fr in frames)
    L = hull.particulars["lpp"]

    def draw(k):
        fr = frames[k]
        s = fr["state"]
        ax.clear()
        x0, y0, x1, y1 = fr["view"]
        for pts, closed in fr["polylines"]:
            if closed:
                pts = np.vstack([pts, pts[:1]])
            ax.plot(pts[:, 1], pts[:, 0], color="tab:blue", lw=0.8)  # east right, north up
        c, sn = math.cos(s["psi"]), math.sin(s["psi"])
        ex = s["x0"] + body[:, 0] * c - body[:, 1] * sn
        ey = s["y0"] + body[:, 0] * sn + body[:, 1] * c
        ax.fill(ey, ex, color="0.3")
        fx, fy = fr["forces"]["ice"][0], fr["forces"]["ice"][1]
        if fmax > 0.0:  # the ice force, in earth axes, 0.5 L for the largest
            k_ = 0.5 * L / fmax
            gx, gy = (fx * c - fy * sn) * k_, (fx * sn + fy * c) * k_
            ax.annotate("", xy=(s["y0"] + gy, s["x0"] + gx), xytext=(s["y0"], s["x0"]),
                        arrowprops=dict(arrowstyle="->", color="tab:red", lw=1.5))
        ax.set_xlim(y0, y1)
        ax.set_ylim(x0, x1)
        ax.set_aspect("equal")
        ax.set_xlabel("y0 (east), m")
        ax.set_ylabel("x0 (north), m")
        ax.set_title("t %.0f s   heading %.1f deg   speed %.2f m/s   ice X %.0f kN"
                     % (s["t"], math.degrees(s["psi"]), math.hypot(s["u"], s["v"]), fx / 1e3),
                     fontsize=9)

    anim = animation.FuncAnimation(fig, draw, frames=len(frames))
    if path.endswith(".mp4"):
        anim.save(path, writer=animation.FFMpegWriter(fps=fps), dpi=dpi)
    else:
        anim.save(path, writer=animation.PillowWriter(fps=fps), dpi=dpi)
    plt.close(fig)
    return path
