"""Load libihi through cffi from the preprocessed public header, create a hull,
read a value back, and get a clean error for a bad def.

usage: test_cffi.py LIBIHI_SO INCLUDE_DIR GENERATED_INCLUDE_DIR CC
"""
import math
import subprocess
import sys

import cffi


def cdef_text(inc, gen_inc, cc):
    """The public header as cffi sees it: preprocessed with IHI_CDEF, which
    leaves out system headers and the export attribute."""
    out = subprocess.run(
        [cc, "-E", "-P", "-DIHI_CDEF", "-I", inc, "-I", gen_inc, inc + "/ihi/ihi.h"],
        check=True, capture_output=True, text=True).stdout
    return out


def main():
    lib_path, inc, gen_inc, cc = sys.argv[1:5]
    ffi = cffi.FFI()
    ffi.cdef(cdef_text(inc, gen_inc, cc))
    lib = ffi.dlopen(lib_path)
    passed = failed = 0

    def check(name, cond, detail=""):
        nonlocal passed, failed
        if cond:
            passed += 1
        else:
            failed += 1
            print("FAIL:", name, detail)

    v = lib.ihi_version_number()
    check("version string", ffi.string(lib.ihi_version_string()).decode()
          == "%d.%d.%d" % (v >> 16, (v >> 8) & 255, v & 255))
    check("status enum", lib.IHI_ERR_OUT_OF_RANGE == -5)

    d = ffi.new("ihi_hull_def *")
    lib.ihi_hull_def_init(d)
    check("struct_size set", d.struct_size == ffi.sizeof("ihi_hull_def"))
    d.lpp, d.beam, d.draft_fore, d.draft_aft, d.cb = 100.0, 20.0, 7.0, 7.0, 0.6
    out = ffi.new("ihi_hull **")
    st = lib.ihi_hull_create(d, out)
    check("create ok", st == lib.IHI_OK, ffi.string(lib.ihi_status_name(st)))
    p = ffi.new("ihi_hull_particulars *")
    p.struct_size = ffi.sizeof("ihi_hull_particulars")
    check("particulars", lib.ihi_hull_get_particulars(out[0], p) == 0)
    check("volume read back", math.isclose(p.displacement_volume, 8400.0, rel_tol=1e-12),
          p.displacement_volume)
    n = lib.ihi_hull_waterline_count(out[0])
    nodes = ffi.new("ihi_waterline_node[]", n)
    cnt = ffi.new("int32_t *")
    check("waterline", lib.ihi_hull_get_waterline(out[0], nodes, n, cnt) == 0 and cnt[0] == n)
    check("waterline normal", abs(math.hypot(nodes[0].nx, nodes[0].ny) - 1.0) < 1e-12)
    lib.ihi_hull_destroy(out[0])

    d.beam = -3.0
    st = lib.ihi_hull_create(d, out)
    check("bad def status", st == lib.IHI_ERR_OUT_OF_RANGE)
    check("bad def out NULL", out[0] == ffi.NULL)
    msg = ffi.new("char[256]")
    lib.ihi_hull_def_check(d, msg, 256)
    text = ffi.string(msg).decode()
    check("bad def message", "beam" in text and "-3" in text, text)
    check("status string", ffi.string(lib.ihi_status_string(st)).decode()
          == "a value is outside its valid range")
    print("%d passed, %d failed" % (passed, failed))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
