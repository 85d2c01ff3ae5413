#!/usr/bin/env bash
# Installs the dependencies, builds everything and runs the whole test suite with ctest.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/scripts/install_dependencies.sh"
"$root/scripts/build.sh"
cd "${TSF_BUILD_DIR:-$root/build}"
ctest --output-on-failure -j "${TSF_JOBS:-$(nproc)}"
