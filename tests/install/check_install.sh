#!/usr/bin/env bash
# Install libihi into a scratch prefix and build a consumer against it,
# once through pkg-config and once through find_package(ihi).
set -euo pipefail
src=$(cd "$(dirname "$0")/../.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake -S "$src" -B "$work/build" -DIHI_BUILD_TESTS=OFF -DIHI_BUILD_EXAMPLES=OFF \
      -DIHI_BUILD_BENCH=OFF -DCMAKE_INSTALL_PREFIX="$work/prefix" >/dev/null
cmake --build "$work/build" -j2 >/dev/null
cmake --install "$work/build" >/dev/null
libdir=$(find "$work/prefix" -name libihi.pc -printf '%h\n' | head -n1)
export PKG_CONFIG_PATH="$libdir"
echo "pkg-config --cflags --libs libihi: $(pkg-config --cflags --libs libihi)"
grep -q "^Libs.private: -lm" "$libdir/libihi.pc"
cc "$src/tests/install/consumer.c" $(pkg-config --cflags --libs libihi) -o "$work/consumer_pc"
LD_LIBRARY_PATH="$libdir/.." "$work/consumer_pc"
echo "pkg-config consumer: ok"
# the same build installed elsewhere at install time (--prefix): the .pc must follow it
cmake --install "$work/build" --prefix "$work/other" >/dev/null
odir=$(find "$work/other" -name libihi.pc -printf '%h\n' | head -n1)
if grep -q "$work/prefix" "$odir/libihi.pc"; then
    echo "libihi.pc installed under --prefix $work/other still names $work/prefix" >&2
    exit 1
fi
echo "pkg-config --libs libihi (--prefix other): $(PKG_CONFIG_PATH="$odir" pkg-config --libs libihi)"
cc "$src/tests/install/consumer.c" $(PKG_CONFIG_PATH="$odir" pkg-config --cflags --libs libihi) \
   -o "$work/consumer_other"
LD_LIBRARY_PATH="$odir/.." "$work/consumer_other"
echo "pkg-config consumer, non-default install prefix: ok"
cmake -S "$src/tests/install" -B "$work/consumer" -DCMAKE_PREFIX_PATH="$work/prefix" >/dev/null
cmake --build "$work/consumer" >/dev/null
"$work/consumer/consumer"
echo "find_package(ihi) consumer: ok"
so=$(find "$work/prefix" -name 'libihi.so.*.*' | head -n1)
echo "installed: $(basename "$so"), SONAME $(objdump -p "$so" | awk '/SONAME/{print $2}')"
