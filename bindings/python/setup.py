"""Build of the ihi package: the cffi extension ihi._native, compiled at install time
against libihi (found or built as ihi_build.py says)."""
import glob
import os
import shutil

from setuptools import setup

HERE = os.path.dirname(os.path.abspath(__file__))

# An earlier build's extension would be taken as up to date (its generated C file has not
# changed) although libihi, linked into it, may have: compile and link it afresh every time.
# (build/libihi, CMake's incremental build of the library, stays.)
for d in glob.glob(os.path.join(HERE, "build", "lib.*")) + \
        glob.glob(os.path.join(HERE, "build", "temp.*")) + \
        glob.glob(os.path.join(HERE, "build", "bdist.*")):
    shutil.rmtree(d, ignore_errors=True)

setup(cffi_modules=["ihi_build.py:ffibuilder"])
