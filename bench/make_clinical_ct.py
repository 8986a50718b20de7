#!/usr/bin/python3
"""Clinical-size CT volumes for the memory and scaling benchmarks (issue 24), from the real
Philips head CT (28 axial slices of 512 x 512 int16, 0.451 mm pixels, 5 mm apart; read with
pydicom, rescaled to HU):

  make_clinical_ct.py OUT_DIR [--tiled SLICES]

- `ct-head-1mm-512x512x140-int16-0.451x0.451x1mm.raw`: the scan resampled to 1 mm along z
  (linear between slices): the "1 mm head CT" the issues quote, 36.7 M voxels, 73 MB.
- with --tiled N: `ct-tiled-512x512xN-int16-0.451x0.451x0.5mm.raw`, the scan resampled to 0.5 mm
  and mirror-tiled along z to N slices (1500: a 393 M voxel CT angiogram's size, 786 MB), with
  its air, soft tissue and bone.

The names carry the layout, so `tfdesigner-cli` and the app open them as they are; each file is
written once and kept while it is newer than this script.
"""
import glob
import os
import sys

import numpy as np
import pydicom

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.join(HERE, "..", "tests", "data", "real", "ct-philips-head-5mm")


def read_series(folder):
    slices = [pydicom.dcmread(f) for f in glob.glob(os.path.join(folder, "I*"))]
    slices.sort(key=lambda d: float(d.ImagePositionPatient[2]))
    z = np.array([float(d.ImagePositionPatient[2]) for d in slices])
    hu = np.stack([d.pixel_array.astype(np.float32) * float(d.RescaleSlope) + float(d.RescaleIntercept) for d in slices])
    return z, hu  # hu: (slices, rows, columns)


def resample_z(z, hu, step):
    targets = np.arange(z[0], z[-1] + 1e-6, step)
    out = np.empty((len(targets),) + hu.shape[1:], dtype=np.int16)
    for k, t in enumerate(targets):
        i = min(int(np.searchsorted(z, t, side="right")) - 1, len(z) - 2)
        w = (t - z[i]) / (z[i + 1] - z[i])
        out[k] = np.rint((1.0 - w) * hu[i] + w * hu[i + 1]).astype(np.int16)
    return out


def fresh(path):
    return os.path.exists(path) and os.path.getmtime(path) >= os.path.getmtime(__file__)


def main():
    out_dir = sys.argv[1] if len(sys.argv) > 1 else "."
    tiled = int(sys.argv[sys.argv.index("--tiled") + 1]) if "--tiled" in sys.argv else 0
    os.makedirs(out_dir, exist_ok=True)
    z, hu = read_series(SOURCE)
    one = resample_z(z, hu, 1.0)
    path = os.path.join(out_dir, "ct-head-1mm-%dx%dx%d-int16-0.451x0.451x1mm.raw" % (one.shape[2], one.shape[1], one.shape[0]))
    if not fresh(path):
        one.tofile(path)
    print(path)
    if tiled:
        half = resample_z(z, hu, 0.5)
        period = np.concatenate([half, half[::-1]])  # mirrored: no seam between copies
        reps = -(-tiled // len(period))
        path = os.path.join(out_dir, "ct-tiled-%dx%dx%d-int16-0.451x0.451x0.5mm.raw" % (half.shape[2], half.shape[1], tiled))
        if not fresh(path):
            with open(path, "wb") as f:
                for r in range(reps):
                    f.write(period[: min(len(period), tiled - r * len(period))].tobytes())
        print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
