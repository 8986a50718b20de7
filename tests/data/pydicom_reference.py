#!/usr/bin/python3
"""Every image in python3-pydicom's test files, decoded by TF Designer and by pydicom.

For each file: `tfdesigner-cli convert FILE -o out.nii` must either succeed with exactly the values
pydicom gives (its pixel_array through the modality LUT, i.e. RescaleSlope/Intercept, and
DoseGridScaling for RT dose), or fail with a message that names the file and the reason. Lossy
JPEG is compared with a tolerance: different conformant IDCTs may differ by a few grey levels,
and colour conversions from YBR round differently. The outcome of every file is printed.

usage: pydicom_reference.py CLI [TEST_FILES_DIR]
"""
import os
import subprocess
import sys
import tempfile

import numpy as np
import nibabel as nib
import pydicom
from pydicom.pixel_data_handlers.util import apply_modality_lut, convert_color_space

LOSSY = {"1.2.840.10008.1.2.4.50", "1.2.840.10008.1.2.4.51", "1.2.840.10008.1.2.4.81", "1.2.840.10008.1.2.4.91"}


def reference(path):
    """pydicom's values as (frames, rows, cols[, 3]) float64, or (None, why)."""
    try:
        ds = pydicom.dcmread(path)
    except Exception as e:  # pydicom cannot parse it either
        return None, "pydicom: %s" % e, None
    if "PixelData" not in ds:
        return None, "no pixel data", ds
    try:
        arr = ds.pixel_array
    except Exception as e:
        return None, "pydicom cannot decode: %s" % str(e).splitlines()[0], ds
    pi = str(ds.get("PhotometricInterpretation", ""))
    frames = int(ds.get("NumberOfFrames", 1) or 1)
    spp = int(ds.get("SamplesPerPixel", 1))
    if spp == 1:
        arr = apply_modality_lut(arr, ds).astype(np.float64)
        if "DoseGridScaling" in ds:
            arr = arr * float(ds.DoseGridScaling)
    else:
        # pydicom leaves YBR_FULL(_422) as stored; DCMTK, like a viewer, gives RGB.
        if pi in ("YBR_FULL", "YBR_FULL_422"):
            arr = convert_color_space(arr, pi, "RGB")
        arr = arr.astype(np.float64)
    if frames == 1:
        arr = arr[np.newaxis, ...]
    return arr, None, ds


def ours(cli, path, out):
    r = subprocess.run([cli, "convert", path, "-o", out], capture_output=True, text=True)
    if r.returncode != 0:
        return None, r.stderr.strip().splitlines()[-1] if r.stderr.strip() else "(no message)"
    img = nib.load(out)
    data = np.asarray(img.dataobj).astype(np.float64)  # x, y, z[, field]
    if data.ndim == 3:
        return np.transpose(data, (2, 1, 0)), None  # -> z, y, x
    # colour: fields luminance, red, green, blue -> z, y, x, 3
    return np.transpose(data[..., 1:4], (2, 1, 0, 3)), None


def main():
    cli = sys.argv[1]
    root = sys.argv[2] if len(sys.argv) > 2 else os.path.join(os.path.dirname(pydicom.__file__), "data", "test_files")
    files = sorted(os.path.join(d, f) for d, _, fs in os.walk(root) for f in fs)
    failures, counts = [], {"same": 0, "close": 0, "refused": 0, "no image": 0}
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "out.nii")
        for path in files:
            name = os.path.relpath(path, root)
            if os.path.basename(path) == "DICOMDIR":
                continue  # the DICOMDIR tests open these folders as a whole
            ref, why, ds = reference(path)
            got, message = ours(cli, path, out)
            if got is None:
                if os.path.basename(path) not in message and path not in message:
                    failures.append("%s: refused without naming the file: %s" % (name, message))
                key = "no image" if ref is None else "refused"
                counts[key] += 1
                print("%-48s %s: %s" % (name, key, message[len(path):].strip(": ") if message.startswith(path) else message))
                continue
            if ref is None:
                print("%-48s decoded here; pydicom: %s" % (name, why))
                counts["same"] += 1
                continue
            if got.shape != ref.shape:
                failures.append("%s: shape %s, pydicom %s" % (name, got.shape, ref.shape))
                print("%-48s SHAPE %s vs %s" % (name, got.shape, ref.shape))
                continue
            diff = float(np.max(np.abs(got - ref))) if got.size else 0.0
            scale = max(1.0, float(np.max(np.abs(ref))))
            lossy = ds.file_meta.get("TransferSyntaxUID", "") in LOSSY
            colour_converted = int(ds.get("SamplesPerPixel", 1)) == 3 and str(ds.get("PhotometricInterpretation", "")).startswith("YBR")
            if diff <= 1e-6 * scale:
                counts["same"] += 1
                print("%-48s same values (%s)" % (name, "x".join(map(str, ref.shape))))
            elif (lossy or colour_converted) and diff <= 8:
                counts["close"] += 1
                print("%-48s within %g (lossy JPEG or YBR->RGB rounding)" % (name, diff))
            else:
                failures.append("%s: max difference %g" % (name, diff))
                print("%-48s DIFFERENT by %g" % (name, diff))
    print("summary:", counts)
    for f in failures:
        print("FAIL", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
