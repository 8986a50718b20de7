#!/usr/bin/env bash
# The view's cuts (issue 25): composite frames of tfdesigner-cli bench-render (the GL ray caster,
# 512 x 512, step 0.5, shaded, 15 frames on a turning camera) uncropped, cropped to a box that
# keeps half the volume and to one that keeps nearly all of it, scooped out, with three clipping
# planes (any removing) and with their wedge (all removing), and with the Studio light kit (four
# lights instead of one), under
# Xvfb with Mesa llvmpipe: mricron's ch2 MRI (bench/render_ch2.pv.json) and the 1 mm head CT
# (bench/make_clinical_ct.py, bench/render_ct.pv.json). The box's target: a cropped frame no slower
# than the uncropped one (the rays cross the box only). Prints a Markdown table.
# Usage: bench/cropping.sh BUILD_DIR [FRAMES]
set -euo pipefail
build=${1:?usage: cropping.sh BUILD_DIR [FRAMES]}
frames=${2:-15}
# shellcheck source=bench/lib.sh
source "$(dirname "$0")/lib.sh"
bench_scans
echo "machine: $(nproc) cores, $(lscpu | sed -n 's/^Model name: *//p')"
echo
echo "| Volume | Cut | ms per frame | vs uncropped |"
echo "|---|---|---|---|"
dims() { "$cli" info "$1" --json 2>/dev/null | /usr/bin/python3 -c "import json,sys; print(*json.load(sys.stdin)['series'][0]['dimensions'])"; }
for scene in "ch2.mha render_ch2 ch2 MRI" "ct.mha render_ct 1 mm head CT"; do
  set -- $scene
  volume=$work/$1 tf=$here/$2.pv.json; shift 2
  read -r nx ny nz < <(dims "$volume")
  half="0,$((nx - 1)),0,$((ny / 2)),0,$((nz - 1))"
  most="2,$((nx - 3)),2,$((ny - 3)),2,$((nz - 3))"
  base=""
  for cut in "uncropped|" "box keeping half (front)|--crop $half" "box keeping nearly all|--crop $most" \
             "box scooped out (front half)|--crop $half --crop-outside" \
             "three planes, any removing|--plane 20,0,0,1,0,0 --plane 0,-20,0,0,-1,0.2 --plane 0,0,20,0,0,1" \
             "three planes, all removing (wedge)|--plane 20,0,0,1,0,0 --plane 0,-20,0,0,-1,0.2 --plane 0,0,20,0,0,1 --planes-remove all" \
             "Studio light kit (4 lights)|--lights studio"; do
    name=${cut%%|*} args=${cut#*|}
    # shellcheck disable=SC2086
    ours=$(run "$cli" bench-render --volume "$volume" --tf "$tf" --size 512 --step 0.5 --backend raycast --shading --frames "$frames" --json $args)
    o=$(field msPerFrame "$ours")
    [[ -z "$base" ]] && base=$o
    echo "| $* | $name | $o | $(/usr/bin/python3 -c "print(f'{$o/$base:.2f}x')") |"
  done
done
