#!/usr/bin/env bash
# The DICOM folder scan against dcm2niix (issue 24): a PACS-export-sized folder (bench/
# make_dicom_folder.py: 5,721 files, 61 MR series of 256 x 256, names shuffled) read by
# `tfdesigner-cli info` (scan, sort and read every series, with its value range) and by
# `convert --all` (the same, written as NIfTI), against dcm2niix's whole conversion (`-z n`),
# in one run: the median of RUNS alternating runs after a warm-up of each (page cache warm).
# Usage: bench/dicom_scan.sh BUILD_DIR [RUNS]
set -euo pipefail
build=${1:?usage: dicom_scan.sh BUILD_DIR [RUNS]}
runs=${2:-3}
here=$(cd "$(dirname "$0")" && pwd)
cli="$build/bin/tfdesigner-cli"
folder="$build/bench-data/dicom-5721"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
/usr/bin/python3 "$here/make_dicom_folder.py" "$folder" >/dev/null
timed() { /usr/bin/time -f "%e %U %M" -o "$work/t" "$@" >/dev/null 2>&1; cat "$work/t"; }
median() { printf '%s\n' "$@" | sort -n | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
declare -A wall user rss
for tool in info convert dcm2niix; do wall[$tool]=""; user[$tool]=""; rss[$tool]=""; done
for i in $(seq 0 "$runs"); do
  for tool in info convert dcm2niix; do
    rm -rf "$work/out"; mkdir "$work/out"
    case $tool in
      info) r=$(timed "$cli" info "$folder") ;;
      convert) r=$(timed "$cli" convert "$folder" --all -o "$work/out/{index}.nii") ;;
      dcm2niix) r=$(timed dcm2niix -z n -o "$work/out" "$folder") ;;
    esac
    [[ $i -eq 0 ]] && continue  # the warm-up
    set -- $r
    wall[$tool]+=" $1"; user[$tool]+=" $2"; rss[$tool]+=" $3"
  done
done
echo "machine: $(nproc) cores, $(lscpu | sed -n 's/^Model name: *//p'); $(dcm2niix -v 2>&1 | head -1 | cut -c1-60)"
echo
echo "| 5,721 files, 61 series | wall s | user CPU s | peak RSS MiB | wall vs dcm2niix |"
echo "|---|---|---|---|---|"
d=$(median ${wall[dcm2niix]})
for tool in info convert dcm2niix; do
  w=$(median ${wall[$tool]})
  echo "| $tool | $w | $(median ${user[$tool]}) | $(( $(median ${rss[$tool]}) / 1024 )) | $(/usr/bin/python3 -c "print(f'{$w/$d:.2f}x')") |"
done
