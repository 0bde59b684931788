#!/usr/bin/env bash
# ABI guard: build the shared library with debug info (gcc, -g), check that
# the debug info is there, and compare its public ABI with the committed
# baseline using libabigail. Any difference fails (abidiff --no-added-syms:
# added functions are allowed, any other change is not).
#   usage: tests/abi/check_abi.sh            check
#          tests/abi/check_abi.sh --update   regenerate the baseline (see docs/api.md, "ABI")
set -euo pipefail
src=$(cd "$(dirname "$0")/../.." && pwd)
base="$src/tests/abi/libihi.abi.xml"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake -S "$src" -B "$work/b" -DCMAKE_C_COMPILER=gcc -DCMAKE_BUILD_TYPE=Debug \
      -DIHI_BUILD_TESTS=OFF -DIHI_BUILD_EXAMPLES=OFF -DIHI_BUILD_BENCH=OFF \
      -DIHI_BUILD_STATIC=OFF > /dev/null
cmake --build "$work/b" -j2 > /dev/null
lib=$(ls "$work"/b/libihi.so.*.*.* | head -n 1)
readelf -S "$lib" > "$work/sections" # to a file: grep -q in a pipe would SIGPIPE readelf
if ! grep -q '\.debug_info' "$work/sections"; then
    echo "ABI check: $lib has no debug info; the comparison would be meaningless" >&2
    exit 1
fi
hdrs=(--headers-dir "$src/include/ihi" --headers-dir "$work/b/include/ihi")
if [ "${1:-}" = "--update" ]; then
    abidw "${hdrs[@]}" --no-corpus-path "$lib" > "$base"
    echo "ABI baseline regenerated: $base"
    exit 0
fi
set +e
abidiff --no-added-syms --headers-dir1 "$src/include/ihi" --headers-dir2 "$src/include/ihi" \
        --headers-dir2 "$work/b/include/ihi" "$base" "$lib"
rc=$?
set -e
if [ $rc -ne 0 ]; then
    echo "ABI check failed (abidiff exit $rc): the public ABI differs from tests/abi/libihi.abi.xml." >&2
    echo "If the change is intended, follow docs/api.md, 'ABI': regenerate the baseline in its own" >&2
    echo "commit, and bump IHI_SOVERSION in CMakeLists.txt if the change breaks the ABI." >&2
    exit 1
fi
echo "ABI check: $(basename "$lib") matches the baseline (debug info present; abidiff exit 0)"
