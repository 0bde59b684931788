"""Tests of the ihi package: statuses as exceptions, handles, structs from keywords, trajectories,
and physics through the binding (mirror symmetry, determinism, agreement with a C loop)."""
import gc
import math
import resource

import numpy as np
import pytest

import ihi
from ihi._native import ffi, lib


def test_every_status_has_its_exception_class():
    code, seen = -1, 0
    while ffi.string(lib.ihi_status_name(code)).decode() != "IHI_UNKNOWN":
        symbol = ffi.string(lib.ihi_status_name(code)).decode()
        cls = ihi._core._BY_STATUS[code]
        assert issubclass(cls, ihi.IhiError)
        assert cls.status == code and cls.name == symbol
        assert getattr(ihi, cls.__name__) is cls
        with pytest.raises(cls) as e:
            ihi._core._raise(code, "a message")
        assert str(e.value) == "a message" and e.value.status == code
        code, seen = code - 1, seen + 1
    assert seen >= 17
    assert ihi.OutOfRangeError.name == "IHI_ERR_OUT_OF_RANGE"


def test_bad_input_raises_with_the_librarys_message():
    with pytest.raises(ihi.OutOfRangeError, match="thickness must be in"):
        ihi.IceField(-1.0, 500e3, 1.28e6)
    with pytest.raises(ihi.NotFoundError):
        ihi.Hull("no_such_ship")
    with pytest.raises(ihi.NotFoundError, match="no preset named"):
        ihi.preset_notes("no_such_ship")
    with ihi.Hull("healy") as h:
        with pytest.raises(ihi.OutOfRangeError, match="propeller.diameter"):
            ihi.Ship(h, "healy", propeller__diameter=-1.0)
        with pytest.raises(ihi.InvalidKindError, match="integrator"):
            ihi.Ship(h, "healy", integrator=9)
        with pytest.raises(ihi.InvalidKindError, match="ice_coupling"):
            ihi.Ship(h, "healy", ice_coupling=7)
        with ihi.Ship(h, "healy") as s:
            with pytest.raises(ihi.OutOfRangeError, match="dt"):
                s.step(-0.01)
            with pytest.raises(ihi.NotFiniteError):
                s.set_rudder_order(float("nan"))
            with pytest.raises(ValueError):
                s.set_propulsion("sails", 1.0)
            with pytest.raises(ValueError):
                s.run("pirouette")
    with pytest.raises(ihi.OutOfRangeError):
        ihi.lindqvist_resistance(100.0, 20.0, 7.0, ihi.deg(20), ihi.deg(30), -1.0, 1.0)


def test_unknown_fields_and_closed_handles_are_errors():
    with pytest.raises(AttributeError, match="thicknes"):
        ihi.IceField(1.0, 500e3, 1.28e6, thicknes=2.0)
    with pytest.raises(AttributeError, match="propeller"):
        ihi.Ship(ihi.Hull("healy"), "healy", propeller__diametre=5.0)
    with pytest.raises(AttributeError, match="struct_size"):
        ihi.IceField(1.0, 500e3, 1.28e6, struct_size=3)
    with pytest.raises(ihi.OutOfRangeError, match="kPa"):
        ihi.IceField(1.0, 500.0, 1.28e6)  # kPa given as Pa
    f = ihi.IceField(1.0, 500e3, 1.28e6)
    f.close()
    f.close()  # idempotent
    assert f.closed and "closed" in repr(f)
    with pytest.raises(ValueError, match="closed"):
        f.stats


def test_no_leak_over_ten_thousand_create_destroy_cycles():
    def cycle(n):
        for _ in range(n):
            with ihi.IceField(1.0, 500e3, 1.28e6, seed=3) as f:
                f.stats
            h = ihi.Hull("healy")
            h.close()
        gc.collect()
        return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss  # KiB

    cycle(1000)
    before = cycle(1000)
    after = cycle(10000)
    assert after - before < 2048, (before, after)  # under 2 MiB over 10,000 cycles


def test_reprs_and_dicts_say_what_they_hold():
    with ihi.Ship.preset("healy", initial__u=2.0) as s:
        assert "healy" in repr(s) and "u 2.00 m/s" in repr(s)
        assert "L_pp" in repr(s.hull)
        p = s.hull.particulars
        assert 100.0 < p["lpp"] < 140.0 and p["beam"] > 20.0
        assert s.state["u"] == 2.0
    assert "healy" in ihi.presets() and len(ihi.presets()) >= 6
    assert ihi.__version__ == ffi.string(lib.ihi_version_string()).decode()


def test_trajectory_is_a_structured_array_of_states():
    with ihi.Ship.preset("kvlcc2_l7", initial__u=1.179, initial__rps=10.4) as s:
        s.set_propulsion("rps", 10.4)
        r, tr = s.run("turning", dt=0.05, max_time=60.0, rudder_angle=ihi.deg(35),
                      heading_change=ihi.deg(360))
        assert tr.dtype == ihi.state_dtype
        assert tr.dtype.names[:7] == ("t", "x0", "y0", "psi", "u", "v", "r")
        assert len(tr) == r["samples"] and r["samples"] == r["steps"] + 1
        assert np.all(np.diff(tr["t"]) > 0)
        end = s.state
        assert tr["x0"][-1] == end["x0"] and tr["psi"][-1] == end["psi"]


def test_run_equals_a_loop_of_steps_bit_for_bit():
    """ihi_ship_run's straight run in ice and a Python loop of ihi_ship_step_in_ice give the
    same state to the last bit (determinism through the binding)."""
    ends = []
    for how in ("run", "loop"):
        with ihi.Ship.preset("healy", initial__u=2.0) as s, \
                ihi.IceField(1.0, 500e3, 1.28e6, extent="half_plane", seed=1,
                             edge_x=s.hull.particulars["x_fwd"] + 0.5) as ice:
            if how == "run":
                s.run("straight", dt=0.01, max_time=30.0, ice=ice)
            else:
                for _ in range(3000):
                    s.step(0.01, ice)
            ends.append(s.state)
            assert ice.stats["breaks"] > 0
    assert ends[0] == ends[1]


def test_turning_circles_mirror_port_and_starboard():
    """A twin-screw icebreaker turns alike to either side (the single-screw KVLCC2 does not,
    by its MMG coefficients)."""
    res = []
    for side in (1.0, -1.0):
        with ihi.Ship.preset("healy", initial__u=6.0) as s:
            r, _ = s.run("turning", dt=0.05, max_time=1500.0, rudder_angle=side * ihi.deg(35),
                         heading_change=ihi.deg(180))
            res.append(r)
    a, b = res
    assert a["completed"] == 1 and b["completed"] == 1
    assert 1.0 * 117.8 < a["tactical_diameter"] < 2.5 * 117.8
    assert math.isclose(a["tactical_diameter"], b["tactical_diameter"], rel_tol=1e-9)
    assert math.isclose(a["advance"], b["advance"], rel_tol=1e-9)


def test_regressions_rise_with_thickness():
    args = (117.8, 25.0, 8.9, ihi.deg(20), ihi.deg(30))
    r1 = ihi.lindqvist_resistance(*args, 1.0, 2.0)["total"]
    r2 = ihi.lindqvist_resistance(*args, 1.5, 2.0)["total"]
    assert 0.0 < r1 < r2
    lc = ihi.characteristic_length(5e9, 1.0)
    assert 10.0 < lc < 20.0
