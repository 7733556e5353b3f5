#!/usr/bin/env bash
# Seed corpora of the fuzz targets, from the files the project ships: make_seeds.sh OUT_DIR makes
# OUT_DIR/<target>/ for each target of fuzz/CMakeLists.txt (fuzz/README.md).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
out="$1"
assimp_models="${MVSKEL_ASSIMP_MODELS_DIR:-/usr/share/assimp/models}"
rm -rf "$out"
mkdir -p "$out"/{scene,rig_file,calibration,jsonl,bvh}

cp "$root"/scenes/*.yaml "$root"/tests/fixtures/scenes/*.yaml "$out/scene/"
cp "$root"/fuzz/seeds/rig_file/* "$out/rig_file/"
# calibration: a selector byte (0 colour, 1 ir, 2 pose, 3 depth; calibration_fuzz.cpp), then the file.
unit="$root/tests/fixtures/iai_kinect2/001530565347"
i=0
for f in calib_color calib_ir calib_pose calib_depth; do
  { printf "\\x0$i"; cat "$unit/$f.yaml"; } > "$out/calibration/$f"
  i=$((i + 1))
done
# jsonl: a selector byte (0 detections, 1 tracks; jsonl_fuzz.cpp), then the lines.
{ printf '\x00'; cat "$root/fuzz/seeds/jsonl/detections.jsonl"; } > "$out/jsonl/detections"
{ printf '\x01'; cat "$root/fuzz/seeds/jsonl/tracks.jsonl"; } > "$out/jsonl/tracks"
# bvh: the shipped clips are 2-3 MB (thousands of frames); their hierarchy and first 4 frames keep
# every construct of the format at a size the fuzzer can mutate quickly.
for f in "$assimp_models"/BVH/*.bvh; do
  awk '/^Frames:/ { print "Frames: 4"; next } /^Frame Time:/ { print; frames = 1; next }
       frames { if (frames++ > 4) exit } { print }' "$f" > "$out/bvh/$(basename "$f")"
done
