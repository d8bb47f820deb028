#!/bin/bash
# Work-precision benchmark of libbfbchem's cell integrators (issue 6): Rosenbrock (RODAS4)
# against SUNDIALS CVODE, side by side in one run. Writes
#   benchmarks/results/chemistry_work_precision.{csv,txt,png}
# usage: run.sh [path/to/bfbChemWorkPrecision] [--repeats N] [--quick] [--rodas3]
# Without a binary it builds one in $BFB_WP_BUILD (default /tmp/bfb-wp-build), never in
# the source tree's build/ folder. Not a ctest of the default labels (timing, ~1 min).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
bin=""
if [ $# -gt 0 ] && [ -x "$1" ]; then bin=$1; shift; fi
if [ -z "$bin" ]; then
  build=${BFB_WP_BUILD:-/tmp/bfb-wp-build}
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DBFB_BUILD_BUBBLES=OFF -DBFB_BUILD_LIGGGHTS=OFF \
        -DBFB_BUILD_FOAM_TESTS=OFF -DBFB_CHEM_SANITIZE=OFF > "$build.cmake.log" 2>&1 \
    || { echo "configure failed, see $build.cmake.log"; exit 1; }
  cmake --build "$build" --target bfbChemWorkPrecision -j2 > "$build.build.log" 2>&1 \
    || { echo "build failed, see $build.build.log"; exit 1; }
  bin=$build/bin/bfbChemWorkPrecision
fi
out=$root/benchmarks/results
mkdir -p "$out"
PY=${BFB_PYTHON:-/usr/bin/python3}
"$bin" -o "$out/chemistry_work_precision.csv" "$@" 2>&1 | tee "$out/chemistry_work_precision.txt"
"$PY" "$here/plot.py" "$out/chemistry_work_precision.csv" "$out/chemistry_work_precision.png"
echo "wrote $out/chemistry_work_precision.{csv,txt,png}"
