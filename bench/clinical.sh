#!/usr/bin/env bash
# Clinical sizes (issue 24): every step a user takes on a CT of 100-400 M voxels, with its wall time
# and the peak resident size of the process that ran it, beside VTK's GPU and CPU ray-cast mappers
# (bench/vtk_render.py: the same TF, camera, 512 x 512 image and 0.5-voxel step) on the same volume.
#
#   bench/clinical.sh BUILD_DIR                 the 512 x 512 x 1500 CT (393 M voxels): one row per step
#   bench/clinical.sh BUILD_DIR --scaling       the same CT at 50, 100, 200 and 400 M voxels (191, 381,
#                                               763 and 1526 slices): a CSV and docs/clinical-scaling.png
#
# Volumes come from bench/make_clinical_ct.py (the Philips head CT resampled to 0.5 mm and tiled),
# written to BUILD_DIR/bench-data. Under Xvfb with Mesa llvmpipe; prints Markdown.
set -euo pipefail
build=${1:?usage: clinical.sh BUILD_DIR [--scaling]}
mode=${2:-}
# shellcheck source=lib.sh
source "$(dirname "$0")/lib.sh"  # here, cli, work
app="$build/bin/tfdesigner"
data="$build/bench-data"
tf="$here/render_ct.pv.json"

# step NAME COMMAND...: runs it once under Xvfb; sets $secs and $mib (peak RSS) and keeps stdout in $work/out.
step() {
  local name=$1
  shift
  if ! xvfb-run -a -s "-screen 0 1600x1000x24" /usr/bin/time -f "%e %M" -o "$work/time" "$@" >"$work/out" 2>"$work/err"; then
    echo "| $name | failed: $(tail -1 "$work/err") | | |" >&2
    secs=nan mib=nan
    return 0
  fi
  read -r secs kib <"$work/time"
  mib=$((kib / 1024))
}
json() { /usr/bin/python3 -c "import json,sys; j=json.load(open(sys.argv[1])); print($1)" "$work/out"; }

# The steps on one volume, as "name|seconds|MiB|note" lines on stdout.
measure() {
  local v=$1
  step "open (info --memory)" "$cli" info --memory "$v"
  echo "open and account (info --memory)|$secs|$mib|"
  step "boundary" "$cli" boundary "$v" --json
  echo "boundary analysis (Kindlmann-Durkin histogram)|$secs|$mib|"
  step "gallery" "$cli" gallery "$v" --json -o "$work/sheet.png"
  echo "gallery (analysis, 36 candidates, CPU thumbnails)|$secs|$mib|$(json "len(j['tiles'])") tiles"
  step "tf2d" "$cli" tf2d histogram "$v" --json -o "$work/hist.png"
  echo "2D histogram (value x gradient)|$secs|$mib|"
  step "som" "$cli" som train "$v" --map grid:16x16 --steps1 2000 --steps2 4000 -o "$work/map.json"
  echo "SOM training (grid 16x16, value, g, h)|$secs|$mib|"
  step "reduce" "$cli" som reduce "$v" "$work/map.json" -o "$work/coords.nrrd"
  echo "SOM reduction (every voxel to map coordinates)|$secs|$mib|"
  rm -f "$work/coords.nrrd"
  step "full frame" "$cli" bench-render --volume "$v" --tf "$tf" --frames 5 --json
  echo "full frame, GL ray caster, unshaded|$secs|$mib|$(json "round(j['msPerFrame'])") ms/frame"
  local full_ms
  full_ms=$(json "j['msPerFrame']")
  step "shaded frame" "$cli" bench-render --volume "$v" --tf "$tf" --frames 5 --shading --json
  echo "full frame, GL ray caster, shaded|$secs|$mib|$(json "round(j['msPerFrame'])") ms/frame"
  step "interactive" "$cli" bench-render --volume "$v" --tf "$tf" --frames 30 --shading --interactive --json
  echo "rotating (level of detail), shaded|$secs|$mib|$(json "round(1000 / j['msPerFrame'], 1)") fps"
  TFD_NO_CLOSE_PROMPT=1 step "app" "$app" --screenshot "$work/app.png" --memory-report "$work/app.json" "$v"
  echo "the app: open, render, boundary analysis and gallery, default layout|$secs|$mib|"
  step "convert" "$cli" convert "$v" -o "$work/ct.mha"
  for mapper in gpu cpu; do
    step "vtk $mapper" /usr/bin/python3 "$here/vtk_render.py" --volume "$work/ct.mha" --tf "$tf" --frames 5 --mapper $mapper
    echo "VTK 9 $mapper mapper, unshaded (whole process)|$secs|$mib|$(json "round(j['msPerFrame'])") ms/frame, ours $(/usr/bin/python3 -c "print(round($full_ms / $(json "j['msPerFrame']"), 2))")x"
  done
  rm -f "$work/ct.mha"
}

echo "machine: $(nproc) cores, $(lscpu | sed -n 's/^Model name: *//p'), $(free -g | awk '/Mem:/ {print $2}') GB; $(/usr/bin/python3 -c 'import vtk; print("VTK", vtk.vtkVersion.GetVTKVersion())' 2>/dev/null)"
if [[ "$mode" != --scaling ]]; then
  v=$(/usr/bin/python3 "$here/make_clinical_ct.py" "$data" --tiled 1500 | tail -1)
  echo "volume: $(basename "$v")"
  echo
  echo "| step | wall s | peak RSS MiB | |"
  echo "|---|---|---|---|"
  measure "$v" | awk -F'|' '{ printf "| %s | %s | %s | %s |\n", $1, $2, $3, $4 }'
  exit 0
fi

csv="$here/../docs/clinical-scaling.csv"
echo "slices,voxels,step,seconds,mib,note" >"$csv"
for slices in 191 381 763 1526; do
  v=$(/usr/bin/python3 "$here/make_clinical_ct.py" "$data" --tiled "$slices" | tail -1)
  measure "$v" | while IFS='|' read -r name secs mib note; do
    echo "$slices,$((512 * 512 * slices)),\"$name\",$secs,$mib,\"$note\"" >>"$csv"
  done
  rm -f "$v"
done
/usr/bin/python3 "$here/plot_scaling.py" "$csv" "$here/../docs/clinical-scaling.png"
cat "$csv"
