#!/usr/bin/env bash
# install.consumer: cmake --install to a prefix, configure + build + run tests/install/consumer against it,
# then build and run the API examples (examples/api) against the same prefix: they use only installed headers
# and exported targets. $5 = source root.
set -eu
build=$1 work=$2 consumer=$3 cmake=$4 src=${5:-} cli=${6:-cli}  # cli: the gouge executable is installed too
rm -rf "$work" && mkdir -p "$work"
"$cmake" --install "$build" --prefix "$work/prefix" > "$work/install.log"
if [ "$cli" = cli ]; then test -x "$work/prefix/bin/gouge"; else test ! -e "$work/prefix/bin/gouge"; fi
test -f "$work/prefix/lib/cmake/gouge/gougeConfig.cmake"
test -f "$work/prefix/include/gouge/slider/solve.hpp"
test ! -e "$work/prefix/include/gouge/slider/events.hpp"  # detail headers stay private
if find "$work/prefix/include" -type d -name detail | grep -q .; then
  echo "FAIL: a detail/ directory was installed:"; find "$work/prefix/include" -type d -name detail; exit 1
fi
# Every installed header compiles on its own (no dependency on an uninstalled internal header).
for h in $(cd "$work/prefix/include" && find gouge -name '*.hpp' | sort); do
  echo "#include <$h>" > "$work/one.cpp"
  c++ -std=c++20 -fsyntax-only -I"$work/prefix/include" -I/usr/include/eigen3 "$work/one.cpp" \
    || { echo "FAIL: installed header $h does not compile on its own"; exit 1; }
done
# No exported target carries the build's warning or sanitizer flags (gouge_warnings is build-only).
if grep -q -- "-fsanitize\|-Werror\|gouge::warnings" "$work/prefix/lib/cmake/gouge/"gougeTargets*.cmake; then
  echo "FAIL: the exported targets carry build flags:"; grep -- "-fsanitize\|-Werror\|gouge::warnings" "$work/prefix/lib/cmake/gouge/"gougeTargets*.cmake; exit 1
fi
# The installed gouge plots with the installed scripts, not with the build's source tree.
test -f "$work/prefix/share/gouge/examples/plot_work_precision.py"
test -f "$work/prefix/share/gouge/examples/plotting.py"
if [ "$cli" = cli ]; then "$work/prefix/bin/gouge" --version; fi
if [ "$cli" = cli ] && "$work/prefix/bin/gouge" bench slider --help > "$work/bench_help.txt" 2>&1; then
  grep -qF -- "--plot-script TEXT=$work/prefix/share/gouge/examples/plot_work_precision.py" "$work/bench_help.txt" \
    || { echo "FAIL: the installed gouge's --plot-script default is not the installed script:"; grep -- --plot-script "$work/bench_help.txt"; exit 1; }
fi
cp -r "$consumer" "$work/src"
"$cmake" -S "$work/src" -B "$work/build" -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release > "$work/configure.log"
"$cmake" --build "$work/build" -j2 > "$work/build.log"
"$work/build/consumer"
if [ -n "$src" ]; then
  cp -r "$src/examples/api" "$work/examples"
  "$cmake" -S "$work/examples" -B "$work/examples-build" -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release \
    > "$work/examples-configure.log"
  "$cmake" --build "$work/examples-build" -j2 > "$work/examples-build.log"
  "$(dirname "$cmake")/ctest" --test-dir "$work/examples-build" --output-on-failure
fi
