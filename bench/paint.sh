#!/usr/bin/env bash
# Paint (issue 27): strokes to a classification, on a 256^3 volume (the sample phantom at 256) and
# the 1 mm head CT (512 x 512 x 136; its soft-tissue inserts kept, bone and air hidden), against
# the gradient magnitude of the same volume in the same run (no peer classifies from strokes):
# features, training, classifying, and the update after one more stroke (tfd_bench_paint).
# Usage: bench/paint.sh BUILD_DIR
set -euo pipefail
build=${1:-build/release}
source "$(cd "$(dirname "$0")" && pwd)/lib.sh"
bench_scans
"$cli" convert sample:256 -o "$work/sample256.mha" >/dev/null 2>&1
"$build/bin/tfd_bench_paint" "$work/sample256.mha" --keep 20,60 --hide-above 500 --slices 3
"$build/bin/tfd_bench_paint" "$work/ct.mha" --keep 60,150 --hide-above 600 --slices 2
