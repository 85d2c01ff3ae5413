#!/usr/bin/env bash
# The main job: installs the dependencies, builds tspline_fit and runs it on the shipped example mesh.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/scripts/install_dependencies.sh"
"$root/scripts/build.sh" --target tspline_fit
mesh="$root/examples/T_spline_fitting/data/kitten.off"
echo
echo "== build/bin/tspline_fit --info $(basename "$mesh")"
"${TSF_BUILD_DIR:-$root/build}/bin/tspline_fit" --info "$mesh"
