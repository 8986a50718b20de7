#!/usr/bin/env bash
# What a 2D TF costs a frame (issue 16): bench-render at 512 x 512 on the real scans with a 1D TF,
# with the same TF as a separable 2D TF (value x gradient magnitude, gradient opacity 1: the same
# picture, so the difference is the 2D table's classification and the gradient texture), and with
# three 2D widgets. Post-classified (a 2D table is), unshaded and shaded; ratios in the same run.
# Then the histogram benchmark (tfd_bench_tf2d).
# Usage: bench/tf2d.sh BUILD_DIR
set -euo pipefail
build=${1:-build/release}
cli="$build/bin/tfdesigner-cli"
here=$(cd "$(dirname "$0")" && pwd)
real=$here/../tests/data/real
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
ms() { /usr/bin/python3 -c "import json,sys; print(round(json.loads(sys.argv[1])['msPerFrame'], 1))" "$1"; }
echo "| volume | shading | 1D ms/frame | separable 2D | ratio | 3 widgets 2D | ratio |"
echo "|---|---|---|---|---|---|---|"
for v in /usr/share/mricron/templates/ch2.nii.gz "$real/ct-philips-head-5mm"; do
  [[ -e "$v" ]] || { echo "| $v: not here | | | | | | |"; continue; }
  info=$("$cli" info "$v" --json 2>/dev/null)
  # The TFs, placed by the volume's range: a ramp over the upper 60% in 1D; in 2D the same as a
  # separable TF, and a triangle, a rectangle and a Gaussian.
  /usr/bin/python3 - "$info" "$work" <<'PY'
import json, sys
lo, hi = json.loads(sys.argv[1])["series"][0]["fields"][0]["range"]
s = hi - lo
one = {"kind": "tf1d", "range": [lo, hi], "tableSize": 1024,
       "points": [[lo + 0.4 * s, 1, 0.6, 0.4, 0], [lo + 0.6 * s, 1, 0.8, 0.6, 0.05], [hi, 1, 1, 0.9, 0.3]]}
json.dump(one, open(sys.argv[2] + "/one.json", "w"))
json.dump({"kind": "tf2d", "attributes": ["value", "gradient-magnitude"], "widgets": [],
           "separable": {"value": one, "secondOpacity": [[0, 1]]}}, open(sys.argv[2] + "/separable.json", "w"))
json.dump({"kind": "tf2d", "attributes": ["value", "gradient-magnitude"], "widgets": [
    {"shape": "triangle", "value": lo + 0.7 * s, "halfWidth": 0.25 * s, "gradient": [0, 0.5 * s], "color": [1, 0.9, 0.7], "opacity": 0.5, "falloff": 0.5},
    {"shape": "rectangle", "value": [lo + 0.35 * s, lo + 0.55 * s], "gradient": [0, 0.05 * s], "color": [0.9, 0.3, 0.2], "opacity": 0.1},
    {"shape": "gaussian", "centre": [lo + 0.5 * s, 0.1 * s], "sigma": [0.08 * s, 0.05 * s], "angle": 30, "color": [0.3, 0.6, 1], "opacity": 0.4}]},
    open(sys.argv[2] + "/widgets.json", "w"))
PY
  for shading in "" "--shading"; do
    run() { xvfb-run -a -s "-screen 0 1280x1024x24" "$cli" bench-render --volume "$v" --tf "$1" --size 512 --frames 20 \
              --preintegration post $shading --json 2>/dev/null; }
    a=$(ms "$(run "$work/one.json")"); b=$(ms "$(run "$work/separable.json")"); c=$(ms "$(run "$work/widgets.json")")
    label=unshaded; [[ -n "$shading" ]] && label=shaded
    echo "| $(basename "$v") | $label | $a | $b | $(/usr/bin/python3 -c "print(round($b / $a, 2))") |" \
         "$c | $(/usr/bin/python3 -c "print(round($c / $a, 2))") |"
  done
done
"$build/bin/tfd_bench_tf2d"
