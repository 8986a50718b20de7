#!/usr/bin/env bash
# Visibility (issue 26), on the real scans, each figure against its own reference in the same run
# (no peer measures visibility):
#   1. the GL visibility histogram against the frame it belongs to (bench-render, ch2 and the 1 mm
#      CT, 512 x 512): at the frame's size and at half of it per axis, what the 3D view measures;
#   2. "Make visible" on ch2 (the CLI's visible, CPU evaluations at 128 x 128);
#   3. the occlusion field of the 1 mm head CT (512 x 512 x 136, r = 4 voxels) against its
#      gradient magnitude (tfd_bench_visibility);
#   4. the gallery on ch2 grouped by visibility against by look only (the gallery command);
#   5. "Make visible" on a 2D widget: ch2's brain under the scalp over value x occlusion (tf2d visible).
# Usage: bench/visibility.sh BUILD_DIR
set -euo pipefail
build=${1:-build/release}
source "$(cd "$(dirname "$0")" && pwd)/lib.sh"
bench_scans
ch2=/usr/share/mricron/templates/ch2.nii.gz
out=$(run "$cli" bench-render --volume "$work/ch2.mha" --size 512 --frames 10 --json)
frame=$(field msPerFrame "$out")
full=$(field visibilityMs "$out")
half=$(field visibilityHalfMs "$out")
echo "GL, ch2 at 512 x 512: frame $frame ms; visibility $full ms at 512 x 512 ($(ratio "$full" "$frame") of the frame), $half ms at 256 x 256 ($(ratio "$half" "$frame"))"
# The same on the 1 mm head CT (36 M voxels), what the view measures at a clinical size.
out=$(run "$cli" bench-render --volume "$work/ct.mha" --size 512 --frames 6 --json)
echo "GL, 1 mm CT at 512 x 512: frame $(field msPerFrame "$out") ms; visibility $(field visibilityMs "$out") ms at 512 x 512, $(field visibilityHalfMs "$out") ms at 256 x 256 ($(ratio "$(field visibilityHalfMs "$out")" "$(field msPerFrame "$out")") of the frame)"
# The white matter's range under the scalp's nearly opaque fat (as test_visibility_cli and the README).
/usr/bin/python3 - "$work/ch2-tf.json" <<'PY'
import json, sys
pts = [[70, .8, .8, .9, 0], [90, .9, .85, .8, .04], [125, .9, .85, .8, .04], [130, .8, .8, .9, 0], [135, 1, .9, .7, 0], [160, 1, .9, .7, .9], [255, 1, .9, .7, .9]]
json.dump({"kind": "tf1d", "range": [0, 255], "points": pts}, open(sys.argv[1], "w"))
PY
visible=$("$cli" visible "$ch2" --tf "$work/ch2-tf.json" --range 88,127 -o "$work/visible.json" --json 2>/dev/null | tail -1)
echo "Make visible on ch2 (white matter 88-127): share $(field before "$visible") -> $(field after "$visible"), $(field evaluations "$visible") evaluations, $(field milliseconds "$visible") ms"
"$build/bin/tfd_bench_visibility" "$work/ct.mha" --radius 4
with=$(run "$cli" gallery "$ch2" --json -o "$work/with.png")
without=$(run "$cli" gallery "$ch2" --no-visibility --json -o "$work/without.png")
echo "Gallery on ch2: $(field milliseconds "$with") ms grouped by visibility ($(field distinct_targets "$with") targets), $(field milliseconds "$without") ms by look ($(field distinct_targets "$without") targets): $(ratio "$(field milliseconds "$with")" "$(field milliseconds "$without")")"
# The scalp's fat and the white matter share values; over value x occlusion they part (as test_tf2d_cli).
cat > "$work/ch2.tf2d.json" <<'JSON'
{"kind": "tf2d", "attributes": ["value", "occlusion"],
 "widgets": [{"shape": "rectangle", "value": [60, 255], "gradient": [0, 0.42], "color": [1, 0.85, 0.7], "opacity": 0.8, "falloff": 0.2},
             {"shape": "rectangle", "value": [95, 135], "gradient": [0.42, 1], "color": [0.6, 0.7, 1], "opacity": 0.8, "falloff": 0.2}]}
JSON
widget=$("$cli" tf2d visible "$ch2" --tf "$work/ch2.tf2d.json" --widget 2 -o "$work/ch2-visible.tf2d.json" --json 2>/dev/null | tail -1)
shares=$(/usr/bin/python3 -c "import json,sys; j=json.loads(sys.argv[1]); print('%.1f %% -> %.1f %%' % (100*j['before'], 100*j['after']))" "$widget")
echo "Make visible on a 2D widget, ch2's brain (value x occlusion): share $shares, $(field evaluations "$widget") evaluations, $(field milliseconds "$widget") ms"
