#!/usr/bin/env bash
# Builds the fuzz targets (clang, ASan + UBSan + libFuzzer) in $FUZZ_BUILD and runs each for
# FUZZ_SECONDS seconds, one after the other: `make fuzz` (FUZZ_SECONDS=600 for a long run) and, with a
# short fixed time, `make test` (fuzz/README.md). The corpus each run grows is kept in
# $FUZZ_BUILD/fuzz/corpus/<target> and seeds the next. A crash, a hang past 10 s, an input
# using more than 2 GB or a leak fails the run; its input is kept in $FUZZ_BUILD/fuzz/findings/
# and the path printed, to be fixed with a regression test (fuzz/README.md, "A finding").
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${FUZZ_BUILD:-$root/build-fuzz}"
seconds="${FUZZ_SECONDS:-60}"
# libFuzzer's -seed: 0 lets it pick one (a new search each run), any other value repeats a run.
seed="${FUZZ_SEED:-0}"
# At most this many inputs per target (-1: no limit, only the time). With a seed, a cap makes a run
# a fixed list of inputs, whatever the machine's speed.
runs="${FUZZ_RUNS:--1}"
targets="${FUZZ_TARGETS:-scene rig_file calibration jsonl bvh}"

if [ ! -f "$build/build.ninja" ]; then
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 \
    -DMVSKEL_FUZZ=ON -DMVSKEL_BUILD_TESTS=OFF -DMVSKEL_BUILD_BENCHMARKS=OFF
fi
cmake --build "$build" --target mvskel_fuzz_targets -j "${JOBS:-$(nproc)}"
bash "$root/fuzz/make_seeds.sh" "$build/fuzz/seeds"

findings="$build/fuzz/findings"
mkdir -p "$findings"
failed=""
for t in $targets; do
  corpus="$build/fuzz/corpus/$t"
  mkdir -p "$corpus"
  echo "fuzz_$t: ${seconds} s, seed $seed, runs $runs"
  # assimp's BVH importer leaks the nodes it built when it gives up on a malformed file (every
  # frame of the report is inside libassimp); that is not ours to fix, so leaks are not findings there.
  leaks=1
  if [ "$t" = bvh ]; then leaks=0; fi
  if ! ASAN_OPTIONS="detect_leaks=$leaks" "$build/fuzz/fuzz_$t" -max_total_time="$seconds" -seed="$seed" -runs="$runs" -timeout=10 -rss_limit_mb=2048 -detect_leaks=$leaks \
       -artifact_prefix="$findings/$t-" -print_final_stats=1 "$corpus" "$build/fuzz/seeds/$t" \
       > "$build/fuzz/$t.log" 2>&1; then
    tail -n 40 "$build/fuzz/$t.log"
    failed="$failed $t"
  else
    grep -E "^stat::number_of_executed_units|^stat::peak_rss_mb" "$build/fuzz/$t.log" | tr '\n' ' '
    echo
  fi
done
if [ -n "$failed" ]; then
  echo "fuzz: findings in:$failed; inputs kept in $findings:" >&2
  ls -l "$findings" >&2
  exit 1
fi
echo "fuzz: no findings ($targets, ${seconds} s each)"
