#!/usr/bin/env bash
# The main job: installs the dependencies, builds tspline_fit and converts the shipped example mesh
# into demo_output/ (the demo's own folder: a second run replaces its files).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/scripts/install_dependencies.sh"
"$root/scripts/build.sh" --target tspline_fit
mesh="$root/examples/T_spline_fitting/data/kitten.off"
out="$root/demo_output"
mkdir -p "$out"
echo
echo "== build/bin/tspline_fit $(basename "$mesh") --output demo_output/kitten"
status=0
"${TSF_BUILD_DIR:-$root/build}/bin/tspline_fit" "$mesh" --output "$out/kitten" --force || status=$?
# Exit 3: the tolerances were not met, the best surface was still written (the report says so).
if [ "$status" -ne 0 ] && [ "$status" -ne 3 ]; then
  exit "$status"
fi
echo
echo "Open demo_output/kitten.step or .iges in FreeCAD (File > Open) or any STEP/IGES viewer;"
echo "demo_output/kitten.error.ply shows the input coloured by its distance to the surface,"
echo "demo_output/kitten.normal_error.ply by its normal error (red: the normal tolerance);"
echo "demo_output/kitten.report.json has the figures."
