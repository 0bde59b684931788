"""ihi: ships manoeuvring in level ice, from Python (a binding of the libihi C library).

    import ihi
    with ihi.Ship.preset("healy", initial__u=2.0) as ship, \\
         ihi.IceField(1.0, 500e3, 1.28e6, extent="half_plane",
                      edge_x=ship.hull.particulars["x_fwd"] + 0.5) as ice:
        result, track = ship.run("straight", dt=0.01, max_time=600.0, ice=ice)
        print(result["steps"], track["u"].mean())

Errors raise a subclass of ihi.IhiError per status (ihi.OutOfRangeError, ...), with the
library's message. Units are SI; angles are radians (ihi.deg converts).
"""
from ._core import *  # noqa: F401,F403
from ._core import __all__  # noqa: F401

__version__ = version()  # noqa: F405
