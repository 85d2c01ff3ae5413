#!/usr/bin/env bash
# Configures and builds the package (tests, examples, benchmarks) in ./build.
# Usage: scripts/build.sh [cmake --build arguments, e.g. --target tspline_fit]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build_dir="${TSF_BUILD_DIR:-$root/build}"
jobs="${TSF_JOBS:-$(nproc)}"

mkdir -p "$build_dir"
log="$build_dir/configure.log"
cmake -S "$root" -B "$build_dir" -DCMAKE_BUILD_TYPE="${TSF_BUILD_TYPE:-Release}" >"$log" 2>&1 || { cat "$log"; exit 1; }
# Show what was found (the package summary lines) without the rest of the configure noise.
grep -E "^-- (CGAL T_spline|  )" "$log" || true
cmake --build "$build_dir" -j "$jobs" "$@"
