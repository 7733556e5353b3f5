#!/usr/bin/env bash
# The main job on the default scene: render 4 Kinects (OSMesa), detect people with the MoveNet
# CNN (OpenCV DNN) on every colour frame, lift to 3D with the registered depth, fuse with the
# per-joint UKF (and the MAF baselines), score against exact ground truth, write the report.
set -euo pipefail
build=${1:-build}
out=${MVSKEL_DEMO_OUT:-out/demo}
cd "$(dirname "$0")/.."
"$build/bin/mvskel" check scenes/default.yaml
"$build/bin/mvskel" bench scenes/default.yaml --backend cnn -o "$out"
echo
case "$out" in /*) report="$out/report.md" ;; *) report="$(pwd)/$out/report.md" ;; esac
echo "demo report: $report"
if [ -f "${report%.md}.html" ]; then echo "demo report.html: ${report%.md}.html"; fi
