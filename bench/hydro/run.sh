#!/bin/sh
# Prints the radiation-force speed figures. Usage: bench/hydro/run.sh [BUILD_DIR] (default build/release).
# Reads the WAMIT validation runs in tests/data/wamit (see its README).
set -eu
build="${1:-build/release}"
cmake --build "$build" --target bench_radiation -j2 >/dev/null
"$build/bin/bench_radiation" tests/data/wamit/Sphere/sphere
"$build/bin/bench_radiation" tests/data/wamit/Ellipsoid/ellipsoid
