#!/usr/bin/env bash
# Install the ihi Python package into a fresh venv (with the system's numpy and cffi, no
# network) and run its pytest suite: the docs/python.md quick start, as a test.
#   usage: run_package_tests.sh SOURCE_DIR WORK_DIR [EXAMPLES_DIR]
# (EXAMPLES_DIR: the built C examples, whose JSON a test compares with the same run in Python)
set -euo pipefail
src=$1 work=$2
rm -rf "$work/pyvenv"
/usr/bin/python3 -m venv --system-site-packages "$work/pyvenv"
"$work/pyvenv/bin/pip" install -q --no-build-isolation --no-index "$src/bindings/python"
# from outside the source tree, so that the installed package is the one imported
cd "$work"
IHI_EXAMPLES_DIR="${3:-}" "$work/pyvenv/bin/python" -m pytest -q -p no:cacheprovider "$src/bindings/python/tests"
