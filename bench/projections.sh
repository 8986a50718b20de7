#!/usr/bin/env bash
# Projections (issue 25): MIP, MinIP and average frames of tfdesigner-cli bench-render (the GL ray
# caster, 512 x 512, step 0.5, 15 frames on a turning camera) against VTK's GPU mapper's blend
# modes (bench/vtk_render.py) on the same volume and TF, in one run, under Xvfb with Mesa llvmpipe:
# mricron's ch2 MRI with bench/render_ch2.pv.json and the 1 mm head CT (bench/make_clinical_ct.py)
# with bench/render_ct.pv.json. Prints a Markdown table.
# Usage: bench/projections.sh BUILD_DIR [FRAMES]
set -euo pipefail
build=${1:?usage: projections.sh BUILD_DIR [FRAMES]}
frames=${2:-15}
# shellcheck source=bench/lib.sh
source "$(dirname "$0")/lib.sh"
bench_scans
echo "machine: $(nproc) cores, $(lscpu | sed -n 's/^Model name: *//p'); $(/usr/bin/python3 -c 'import vtk; print("VTK", vtk.vtkVersion.GetVTKVersion())')"
echo
echo "| Volume | Blend | VTK GPU ms | TF Designer ms | vs VTK GPU |"
echo "|---|---|---|---|---|"
for scene in "ch2.mha render_ch2 ch2 MRI" "ct.mha render_ct 1 mm head CT"; do
  set -- $scene
  volume=$work/$1 tf=$here/$2.pv.json; shift 2
  for blend in mip minip average; do
    theirs=$(run /usr/bin/python3 "$here/vtk_render.py" --volume "$volume" --tf "$tf" --frames "$frames" --mapper gpu --blend $blend)
    ours=$(run "$cli" bench-render --volume "$volume" --tf "$tf" --size 512 --step 0.5 --backend raycast --blend $blend --frames "$frames" --json)
    t=$(field msPerFrame "$theirs"); o=$(field msPerFrame "$ours")
    echo "| $* | $blend | $t | $o | $(/usr/bin/python3 -c "print(f'{$t/$o:.2f}x')") |"
  done
done
