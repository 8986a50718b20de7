#!/usr/bin/env bash
# The renderer benchmark (issues 4 and 17): tfdesigner-cli bench-render against VTK 9.1's GPU and
# CPU ray-cast mappers (bench/vtk_render.py) on the same volume, TF, 512 x 512 image, 0.5-voxel step
# and turning camera, in one run, under Xvfb with Mesa llvmpipe: the 256^3 phantom, and mricron's
# ch2 MRI with bench/render_ch2.pv.json. Prints Markdown tables.
# Usage: bench/render_vs_vtk.sh BUILD_DIR [FRAMES]
set -euo pipefail
build=${1:?usage: render_vs_vtk.sh BUILD_DIR [FRAMES]}
frames=${2:-15}
here=$(cd "$(dirname "$0")" && pwd)
cli="$build/bin/tfdesigner-cli"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
volume="$work/phantom256.mha"
tf="$here/render_scene.pv.json"
"$cli" convert sample:256 -o "$volume" >/dev/null 2>&1
run() { xvfb-run -a -s "-screen 0 1280x1024x24" "$@" 2>/dev/null | tail -1; }
field() { /usr/bin/python3 -c "import json,sys; print(round(json.loads(sys.argv[1])['$1'], 1))" "$2"; }

echo "machine: $(nproc) cores, $(lscpu | sed -n 's/^Model name: *//p'), $(free -g | awk '/Mem:/ {print $2}') GB"
echo
# One scene against both VTK mappers: VOLUME TF LABEL CONFIGS...
scene() {
  local volume=$1 tf=$2 label=$3; shift 3
  local configs=("$@")
  for shading in "" "--shading"; do
    gpu=$(run /usr/bin/python3 "$here/vtk_render.py" --volume "$volume" --tf "$tf" --frames "$frames" --mapper gpu $shading)
    cpu=$(run /usr/bin/python3 "$here/vtk_render.py" --volume "$volume" --tf "$tf" --frames "$frames" --mapper cpu $shading)
    g=$(field msPerFrame "$gpu"); c=$(field msPerFrame "$cpu")
    for config in "${configs[@]}"; do
      set -- $config
      ours=$(run "$cli" bench-render --volume "$volume" --tf "$tf" --size 512 --step 0.5 --backend "$1" --preintegration "$2" --frames "$frames" --json $shading)
      o=$(field msPerFrame "$ours")
      local light=unshaded; [[ -n $shading ]] && light=shaded
      echo "| $label, $light | $g | $c | $1, $2 | $o | $(/usr/bin/python3 -c "print(f'{$g/$o:.2f}x')") | $(/usr/bin/python3 -c "print(f'{$c/$o:.2f}x')") |"
    done
  done
}

echo "| Scene (512 x 512, step 0.5) | VTK GPU ms | VTK CPU ms | TF Designer | ms | vs VTK GPU | vs VTK CPU |"
echo "|---|---|---|---|---|---|---|"
scene "$volume" "$tf" "phantom 256^3" "raycast post" "raycast full" "slicer post" "slicer full"
# mricron's ch2 MRI (181 x 217 x 181, 8-bit) with an MR ramp, where it is installed.
ch2=/usr/share/mricron/templates/ch2.nii.gz
if [[ -f $ch2 ]]; then
  "$cli" convert "$ch2" -o "$work/ch2.mha" >/dev/null 2>&1
  scene "$work/ch2.mha" "$here/render_ch2.pv.json" "ch2 MRI" "raycast post" "raycast full"
fi
echo
echo "| While rotating (--interactive: samples and pixels adapted to 20 fps) | ms/frame | fps |"
echo "|---|---|---|"
for config in "raycast" "raycast --shading" "slicer" "slicer --shading"; do
  ours=$(run "$cli" bench-render --volume "$volume" --tf "$tf" --size 512 --step 0.5 --backend $config --frames "$frames" --interactive --json)
  echo "| $config | $(field msPerFrame "$ours") | $(field fps "$ours") |"
done
echo
ours=$(run "$cli" bench-render --volume "$volume" --tf "$tf" --size 512 --step 0.5 --frames "$frames" --json)
echo "TF edit to updated frame (ray caster, full pre-integration): $(field editToFrameMs "$ours") ms; one frame $(field msPerFrame "$ours") ms; full table $(field fullTableMs "$ours") ms"
echo "36 thumbnails at 128 x 128 (GL service, simplified pre-integration): $(field thumbnails36Ms "$ours") ms; CPU reference $(field thumbnails36CpuMs "$ours") ms"
