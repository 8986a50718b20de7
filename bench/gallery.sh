#!/usr/bin/env bash
# The gallery on real scans (issue 13): mricron's ch2 MRI and the Philips head CT (tests/data/real).
#   - 36 thumbnails at 128 x 128 as the gallery draws them (shaded, simplified pre-integration),
#     through the GL service and through the CPU reference (tfdesigner-cli bench-render);
#   - a whole gallery from boundary emphasis: analysis, structure-only previews of every candidate,
#     selection, final thumbnails (tfdesigner-cli gallery, CPU reference renderer).
# Usage: bench/gallery.sh BUILD_DIR
set -euo pipefail
build=${1:-build/release}
cli="$build/bin/tfdesigner-cli"
here=$(cd "$(dirname "$0")" && pwd)
real=$here/../tests/data/real
field() { /usr/bin/python3 -c "import json,sys; print(round(json.loads(sys.argv[1])['$1'], 1))" "$2"; }
echo "| volume | 36 thumbnails, GL | 36 thumbnails, CPU | analysis | whole gallery (CPU) | tiles | distinct looks |"
echo "|---|---|---|---|---|---|---|"
for v in /usr/share/mricron/templates/ch2.nii.gz "$real/ct-philips-head-5mm"; do
  [[ -e "$v" ]] || { echo "| $v: not here | | | | | | |"; continue; }
  r=$(xvfb-run -a -s "-screen 0 1280x1024x24" "$cli" bench-render --volume "$v" --frames 3 --size 256 --json 2>/dev/null)
  out=$(mktemp --suffix=.png)
  g=$("$cli" gallery "$v" --json -o "$out" 2>/dev/null)
  rm -f "$out"
  echo "| $(basename "$v") | $(field thumbnails36Ms "$r") ms | $(field thumbnails36CpuMs "$r") ms | $(field analysis_milliseconds "$g") ms |" \
       "$(field milliseconds "$g") ms | $(/usr/bin/python3 -c "import json,sys; print(len(json.loads(sys.argv[1])['tiles']))" "$g") |" \
       "$(field distinct_looks "$g") |"
done
