#!/bin/bash
# README command (a): install, build, and run the main job on the bundled CIT168 sample.
# Writes ./sample-output/{cit168_surfaces.vtp, cit168_structures.vtm, cit168_check.csv, cit168.png}.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup-debian.sh"
OUT="${OUT:-$SRC_DIR/sample-output}"
display=93
"$SRC_DIR/Testing/Python/xvfb_ctl.sh" start $display "$BUILD_DIR/xvfb-sample.pid"
trap '"$SRC_DIR/Testing/Python/xvfb_ctl.sh" stop '$display' "$BUILD_DIR/xvfb-sample.pid"' EXIT
DISPLAY=:$display pvpython --force-offscreen-rendering "$SRC_DIR/Testing/Python/RunSample.py" \
  "$PLUGIN" "$SRC_DIR/Testing/Data" "$OUT"
echo "Meshes, table and screenshot are in $OUT"
