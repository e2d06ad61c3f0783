#!/bin/sh
# Prints the engine's speed figures. Usage: bench/engine/run.sh [BUILD_DIR] (default build/release).
# CPU-s is this thread's CPU time, wall-s the elapsed time; the load average says how busy the machine was.
set -eu
build="${1:-build/release}"
cmake --build "$build" --target bench_engine -j2 >/dev/null
echo "load:$(uptime | sed 's/.*load average://')"
"$build/bin/bench_engine"
"$build/bin/bench_engine" campaigns/paper-hs175.json
