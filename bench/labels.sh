#!/usr/bin/env bash
# Label maps (issue 27): what a label-map frame costs against a 1D-TF frame of the same picture on
# the same volume, in the same run (target: at most 1.2x). The 1 mm head CT (512 x 512 x 136) with
# two labels cut at the 1D TF's own thresholds (bone above 300 HU, soft tissue 20 to 200 HU), and
# ch2 with two labels by intensity; each label opaque at 0.6 in the 1D TF's colour for its range.
# bench-render at 512 x 512 (40 frames: the VM varies), shaded and not; the 1D TF post-classified (as labels are) and with
# the view's default full pre-integration.
# Usage: bench/labels.sh BUILD_DIR
set -euo pipefail
build=${1:-build/release}
source "$(cd "$(dirname "$0")" && pwd)/lib.sh"
bench_scans
/usr/bin/python3 - "$work" <<'PY'
import json, sys, zlib
import numpy as np
work = sys.argv[1]
types = {"MET_SHORT": np.int16, "MET_USHORT": np.uint16, "MET_UCHAR": np.uint8, "MET_FLOAT": np.float32, "MET_CHAR": np.int8}

def read_mha(path):
    raw = open(path, "rb").read()
    head, pos = [], 0
    while True:
        end = raw.index(b"\n", pos)
        line = raw[pos:end].decode()
        head.append(line)
        pos = end + 1
        if line.startswith("ElementDataFile"):
            break
    keys = {l.split("=")[0].strip(): l.split("=", 1)[1].strip() for l in head}
    body = raw[pos:]
    if keys.get("CompressedData", "False") == "True":
        body = zlib.decompress(body)
    data = np.frombuffer(body, dtype=types[keys["ElementType"]])
    return head, keys, data

def write_labels(path, head, labels):
    out = [l if not l.startswith("ElementType") else "ElementType = MET_UCHAR" for l in head]
    out = [l for l in out if not l.startswith(("ElementNumberOfChannels", "CompressedData"))]
    open(path, "wb").write(("\n".join(out) + "\n").encode() + labels.astype(np.uint8).tobytes())

def scene(name, cuts, colours):
    head, keys, data = read_mha(f"{work}/{name}.mha")
    labels = np.zeros(data.shape, np.uint8)
    for value, (lo, hi) in enumerate(cuts, start=1):
        labels[(data > lo) & (data <= hi)] = value
    write_labels(f"{work}/{name}-labels.mha", head, labels)
    lo, hi = float(data.min()), float(data.max())
    points, eps = [], (hi - lo) * 1e-4
    for (a, b), c in zip(cuts, colours):
        a, b = max(a, lo), min(b, hi)
        points += [[a, *c, 0], [a + eps, *c, 0.6], [b - eps, *c, 0.6], [b, *c, 0]]
    json.dump({"kind": "tf1d", "range": [lo, hi], "tableSize": 4096, "points": points}, open(f"{work}/{name}-1d.json", "w"))
    styles = [{"value": v, "name": f"label {v}", "colour": "#%02x%02x%02x" % tuple(int(255 * x) for x in c), "opacity": 0.6, "visible": True}
              for v, c in enumerate(colours, start=1)]
    json.dump({"kind": "label-map", "field": 0, "labels": styles}, open(f"{work}/{name}-labels.json", "w"))
    # The same picture with a TF inside each label (the 1D TF itself, opacity 1): rows that vary with
    # the value, so the shaders read the value too.
    tf = json.load(open(f"{work}/{name}-1d.json"))
    for s in styles:
        s.update(opacity=1.0, tf=tf)
    json.dump({"kind": "label-map", "field": 0, "labels": styles}, open(f"{work}/{name}-labels-tf.json", "w"))
    print(name, "labelled voxels:", int((labels > 0).sum()), "of", labels.size, file=sys.stderr)

scene("ct", [(300, 1e9), (20, 200)], [(0.95, 0.9, 0.8), (0.8, 0.3, 0.25)])
_, _, ch2 = read_mha(f"{work}/ch2.mha")
q = np.quantile(ch2[ch2 > 0], [0.45, 0.75])
scene("ch2", [(float(q[1]), 1e9), (float(q[0]), float(q[1]))], [(0.95, 0.9, 0.8), (0.8, 0.3, 0.25)])
PY
ms() { field msPerFrame "$1"; }
echo "| volume | shading | 1D post ms/frame | 1D full ms/frame | label map ms/frame | label / 1D post | label / 1D full | labels with a TF each ms/frame | with a TF / 1D full |"
echo "|---|---|---|---|---|---|---|---|---|"
for v in ct ch2; do
  for shading in "" "--shading"; do
    bench() { run "$cli" bench-render --volume "$work/$v.mha" --size 512 --frames 40 $shading --json "$@"; }
    post=$(ms "$(bench --tf "$work/$v-1d.json" --preintegration post)")
    full=$(ms "$(bench --tf "$work/$v-1d.json" --preintegration full)")
    labels=$(ms "$(bench --tf "$work/$v-labels.json" --labels "$work/$v-labels.mha")")
    withtf=$(ms "$(bench --tf "$work/$v-labels-tf.json" --labels "$work/$v-labels.mha")")
    label=unshaded; [[ -n "$shading" ]] && label=shaded
    echo "| $v | $label | $post | $full | $labels | $(ratio "$labels" "$post") | $(ratio "$labels" "$full") | $withtf | $(ratio "$withtf" "$full") |"
  done
done
# Preparing the surface (the blur, the rows at the surface, where labels meet, the normals) for the
# CT's two labels: render --labels at 64 x 64 against the same render with the 1D TF, time and peak
# resident memory.
peak() { /usr/bin/time -f "%e %M" "$@" 2>&1 >/dev/null | tail -1; }
with=$(peak "$cli" render "$work/ct.mha" --labels "$work/ct-labels.mha" --label-tf "$work/ct-labels.json" --size 64x64 -o "$work/l.png")
without=$(peak "$cli" render "$work/ct.mha" --tf "$work/ct-1d.json" --size 64x64 -o "$work/o.png")
echo "render at 64 x 64, 1 mm CT: with labels ${with% *} s, ${with#* } KiB peak; with the 1D TF ${without% *} s, ${without#* } KiB peak"
