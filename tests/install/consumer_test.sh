#!/usr/bin/env bash
# install.consumer: cmake --install to a prefix, configure + build + run tests/install/consumer against it.
set -eu
build=$1 work=$2 consumer=$3 cmake=$4
rm -rf "$work" && mkdir -p "$work"
"$cmake" --install "$build" --prefix "$work/prefix" > "$work/install.log"
test -x "$work/prefix/bin/gouge"
test -f "$work/prefix/lib/cmake/gouge/gougeConfig.cmake"
test -f "$work/prefix/include/gouge/slider/solve.hpp"
test ! -e "$work/prefix/include/gouge/slider/events.hpp"  # detail headers stay private
"$work/prefix/bin/gouge" --version
cp -r "$consumer" "$work/src"
"$cmake" -S "$work/src" -B "$work/build" -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release > "$work/configure.log"
"$cmake" --build "$work/build" -j2 > "$work/build.log"
"$work/build/consumer"
