#!/usr/bin/env bash
# The memory budget (issue 24): peak resident size of the app and of `tfdesigner-cli bench-render`
# on the 1 mm head CT (bench/make_clinical_ct.py: the Philips CT resampled to 512 x 512 x 136
# int16, 71 MB of data), against VTK's GPU and CPU ray-cast mappers (bench/vtk_render.py) on the
# same volume, in one run, under Xvfb with Mesa llvmpipe. The marginal cost per voxel is the GL
# stage's peak on the CT less the same on a 32^3 sample, over the CT's voxels. With --tiled, the
# same for the 512 x 512 x 1500 CT (393 M voxels). Prints Markdown tables.
# Usage: bench/memory.sh BUILD_DIR [--tiled]
set -euo pipefail
build=${1:?usage: memory.sh BUILD_DIR [--tiled]}
here=$(cd "$(dirname "$0")" && pwd)
cli="$build/bin/tfdesigner-cli"
app="$build/bin/tfdesigner"
data="$build/bench-data"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mapfile -t volumes < <(/usr/bin/python3 "$here/make_clinical_ct.py" "$data" ${2:+--tiled 1500})
run() { xvfb-run -a -s "-screen 0 1600x1000x24" /usr/bin/time -f "%M" -o "$work/rss" "$@" 2>/dev/null | tail -1; }
rss() { echo $(($(cat "$work/rss") / 1024)); }
json() { /usr/bin/python3 -c "import json,sys; j=json.loads(sys.argv[1]); print($1)" "$2"; }

echo "machine: $(nproc) cores, $(lscpu | sed -n 's/^Model name: *//p'), $(free -g | awk '/Mem:/ {print $2}') GB; $(/usr/bin/python3 -c 'import vtk; print("VTK", vtk.vtkVersion.GetVTKVersion())')"
echo
base=$(run "$cli" bench-render --volume sample:32 --frames 3 --json)
base_gl=$(json "j['peakResidentBytesGl']" "$base")
echo "| Volume | What | Peak RSS MiB | Accounted MiB (textures) | ms/frame | B/voxel above a 32^3 sample |"
echo "|---|---|---|---|---|---|"
for v in "${volumes[@]}"; do
  name=$(basename "$v" .raw)
  voxels=$(/usr/bin/python3 -c "import re,sys; d=[int(x) for x in re.search(r'(\d+)x(\d+)x(\d+)-int16', sys.argv[1]).groups()]; print(d[0]*d[1]*d[2])" "$name")
  for shading in "" "--shading"; do
    r=$(run "$cli" bench-render --volume "$v" --tf "$here/render_ct.pv.json" --frames 5 --json $shading)
    echo "| $name | bench-render ${shading:---unshaded}, GL stage | $(json "round(j['peakResidentBytesGl']/2**20)" "$r") (whole run $(rss)) | $(json "round(j['memory']['totalBytes']/2**20)" "$r") ($(json "round(j['memory']['textureBytes']/2**20)" "$r")) | $(json "round(j['msPerFrame'],1)" "$r") | $(json "round((j['peakResidentBytesGl']-$base_gl)/$voxels,2)" "$r") |"
  done
  TFD_NO_CLOSE_PROMPT=1 run "$app" --screenshot "$work/app.png" --memory-report "$work/app.json" "$v" >/dev/null || true
  a=$(cat "$work/app.json")
  echo "| $name | the app, default layout (gallery, boundary analysis) | $(rss) | $(json "round(j['totalBytes']/2**20)" "$a") ($(json "round(j['textureBytes']/2**20)" "$a")) | | |"
  "$cli" convert "$v" -o "$work/ct.mha" >/dev/null 2>&1
  for mapper in gpu cpu; do
    for shading in "" "--shading"; do
      r=$(run /usr/bin/python3 "$here/vtk_render.py" --volume "$work/ct.mha" --tf "$here/render_ct.pv.json" --frames 5 --mapper $mapper $shading)
      echo "| $name | VTK $mapper mapper ${shading:---unshaded} (whole process) | $(rss) | | $(json "round(j['msPerFrame'],1)" "$r") | |"
    done
  done
  rm -f "$work/ct.mha"
done
