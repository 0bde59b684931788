"""The cffi build of ihi._native, run by setup.py at install time.

Where libihi comes from, in this order:
  1. IHI_PREFIX=<dir>: an installed libihi under <dir> (include/ihi/ihi.h, lib*/libihi.a or
     libihi.so), e.g. the prefix of `cmake --install`;
  2. the repository this package sits in (../../CMakeLists.txt): built with CMake, Release,
     static, in build/libihi beside this file, and linked into the extension, so that the
     package always matches the sources beside it;
  3. pkg-config's libihi (a system install), linked as a shared library.
The public header is run through the C preprocessor (with IHI_CDEF, which leaves out the
system headers and the export attribute) to give cffi its declarations; that needs a C compiler
now, at install time, and never at import time.
"""
import glob
import os
import subprocess
import sys

import cffi

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.abspath(os.path.join(HERE, "..", ".."))


def _log(msg):
    print("ihi_build: " + msg, file=sys.stderr)


def _from_prefix(prefix):
    inc = os.path.join(prefix, "include")
    if not os.path.exists(os.path.join(inc, "ihi", "ihi.h")):
        raise RuntimeError("IHI_PREFIX=%s has no include/ihi/ihi.h" % prefix)
    static = glob.glob(os.path.join(prefix, "lib*", "**", "libihi.a"), recursive=True)
    if static:
        return {"incs": [inc], "objects": [static[0]], "libs": [], "libdirs": []}
    shared = glob.glob(os.path.join(prefix, "lib*", "**", "libihi.so"), recursive=True)
    if not shared:
        raise RuntimeError("IHI_PREFIX=%s has no lib*/libihi.a or libihi.so" % prefix)
    d = os.path.dirname(shared[0])
    return {"incs": [inc], "objects": [], "libs": ["ihi"], "libdirs": [d]}


def _from_repository():
    # beside the package's own build output (build/, ignored by git): CMake rebuilds what
    # changed, and the two evaluations of setup.py that pip makes share it
    build = os.path.join(HERE, "build", "libihi")
    _log("building libihi from %s in %s" % (REPO, build))
    cfg = ["cmake", "-S", REPO, "-B", build, "-DCMAKE_BUILD_TYPE=Release",
           "-DIHI_BUILD_SHARED=OFF", "-DIHI_BUILD_STATIC=ON", "-DIHI_BUILD_TESTS=OFF",
           "-DIHI_BUILD_EXAMPLES=OFF", "-DIHI_BUILD_BENCH=OFF", "-DIHI_WERROR=OFF"]
    subprocess.run(cfg, check=True, stdout=subprocess.DEVNULL)
    subprocess.run(["cmake", "--build", build, "-j2"], check=True, stdout=subprocess.DEVNULL)
    lib = os.path.join(build, "libihi.a")
    return {"incs": [os.path.join(REPO, "include"), os.path.join(build, "include")],
            "objects": [lib], "libs": [], "libdirs": []}


def _from_pkg_config():
    def pc(*args):
        return subprocess.run(["pkg-config"] + list(args) + ["libihi"], check=True,
                              capture_output=True, text=True).stdout.split()
    incs = [a[2:] for a in pc("--cflags-only-I")]
    libdirs = [a[2:] for a in pc("--libs-only-L")]
    return {"incs": incs, "objects": [], "libs": ["ihi"], "libdirs": libdirs}


def locate():
    prefix = os.environ.get("IHI_PREFIX")
    if prefix:
        return _from_prefix(prefix)
    if os.path.exists(os.path.join(REPO, "CMakeLists.txt")) and \
            os.path.exists(os.path.join(REPO, "include", "ihi", "ihi.h")):
        return _from_repository()
    try:
        return _from_pkg_config()
    except (OSError, subprocess.CalledProcessError):
        raise RuntimeError("libihi not found: set IHI_PREFIX to an installed libihi, build from "
                           "the repository, or install it where pkg-config finds libihi")


def cdef_text(incs):
    cc = os.environ.get("CC", "cc")
    header = None
    for d in incs:
        if os.path.exists(os.path.join(d, "ihi", "ihi.h")):
            header = os.path.join(d, "ihi", "ihi.h")
    cmd = [cc, "-E", "-P", "-DIHI_CDEF"] + ["-I" + d for d in incs] + [header]
    return subprocess.run(cmd, check=True, capture_output=True, text=True).stdout


where = locate()
ffibuilder = cffi.FFI()
ffibuilder.cdef(cdef_text(where["incs"]))
ffibuilder.set_source(
    "ihi._native", '#include "ihi/ihi.h"',
    include_dirs=where["incs"], extra_objects=where["objects"],
    libraries=where["libs"] + ["m"], library_dirs=where["libdirs"],
    runtime_library_dirs=where["libdirs"])

if __name__ == "__main__":
    ffibuilder.compile(verbose=True)
