#!/usr/bin/env bash
# Ambient occlusion and shadows (issue 25 item 5): frames of tfdesigner-cli bench-render (the GL
# ray caster, 512 x 512, step 0.5, shaded with the Studio kit, 15 frames on a turning camera, the
# kit following it, so the shadows are swept again every frame) plain, with each term and with
# both at full strength; VTK's GPU mapper in the same run, plain shaded and with its volumetric
# shadows (GlobalIlluminationReach 0.5, VolumetricScatteringBlending 1) under a key light where
# the Studio kit has it; and the view's level of detail with both terms on (--interactive: frames
# as the 3D view draws them while the user turns it). Under Xvfb with Mesa llvmpipe: mricron's
# ch2 MRI (bench/render_ch2.pv.json) and the 1 mm head CT (bench/make_clinical_ct.py,
# bench/render_ct.pv.json). Targets: both terms at most 2.5x the plain shaded frame, at most 1.5x
# VTK's shadowed frame, and 20 frames per second with the level of detail. Prints Markdown tables.
# Usage: bench/illumination.sh BUILD_DIR [FRAMES]
set -euo pipefail
build=${1:?usage: illumination.sh BUILD_DIR [FRAMES]}
frames=${2:-15}
# shellcheck source=bench/lib.sh
source "$(dirname "$0")/lib.sh"
bench_scans
echo "machine: $(nproc) cores, $(lscpu | sed -n 's/^Model name: *//p')"
echo
echo "| Volume | Frame | ms per frame | vs plain shaded | VTK GPU ms | ours vs VTK |"
echo "|---|---|---|---|---|---|"
lod=()
for scene in "ch2.mha render_ch2 ch2 MRI" "ct.mha render_ct 1 mm head CT"; do
  set -- $scene
  volume=$work/$1 tf=$here/$2.pv.json; shift 2
  common=(bench-render --volume "$volume" --tf "$tf" --size 512 --step 0.5 --backend raycast --shading --lights studio --frames "$frames" --json)
  vtkPlain=$(field msPerFrame "$(run /usr/bin/python3 "$here/vtk_render.py" --volume "$volume" --tf "$tf" --size 512 --step 0.5 --shading --key-light --frames "$frames")")
  vtkShadows=$(field msPerFrame "$(run /usr/bin/python3 "$here/vtk_render.py" --volume "$volume" --tf "$tf" --size 512 --step 0.5 --shading --key-light --gi-reach 0.5 --scattering 1 --frames "$frames")")
  base=""
  for frame in "plain shaded|" "ambient occlusion|--ao 1" "shadows|--shadows 1" "occlusion and shadows|--ao 1 --shadows 1"; do
    name=${frame%%|*} args=${frame#*|}
    # shellcheck disable=SC2086
    o=$(field msPerFrame "$(run "$cli" "${common[@]}" $args)")
    [[ -z "$base" ]] && base=$o
    case $name in
      "plain shaded") peer=$vtkPlain ;;
      "occlusion and shadows") peer=$vtkShadows ;;
      *) peer="" ;;
    esac
    if [[ -n "$peer" ]]; then
      echo "| $* | $name | $o | $(ratio "$o" "$base") | $peer | $(ratio "$o" "$peer") |"
    else
      echo "| $* | $name | $o | $(ratio "$o" "$base") | | |"
    fi
  done
  inter=$(run "$cli" "${common[@]}" --ao 1 --shadows 1 --interactive --frames 40)
  lod+=("| $* | $(field fps "$inter") | $(field lodResolution "$inter") | $(field lodStepFactor "$inter") |")
done
echo
echo "Level of detail with occlusion and shadows on (the view's interactive frames, target 20 fps):"
echo
echo "| Volume | fps | resolution scale | step factor |"
echo "|---|---|---|---|"
printf '%s\n' "${lod[@]}"
