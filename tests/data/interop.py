#!/usr/bin/python3
"""NRRD, MetaImage and NIfTI files written by independent tools (nibabel, teem-unu) opened by
TF Designer, and TF Designer's own files read back by them: values exact, geometry within 1e-4 mm.
Also the real MRI ch2.nii.gz from mricron-data opens with nibabel's geometry.

usage: interop.py CLI WORKDIR
"""
import json
import os
import shutil
import subprocess
import sys

import nibabel as nib
import numpy as np

LPS = np.diag([-1.0, -1.0, 1.0])
failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


def run(cmd):
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode:
        print(" ".join(cmd), "\n", r.stderr)
    return r


def info(cli, path):
    r = run([cli, "info", path, "--json"])
    return json.loads(r.stdout)["series"][0] if r.returncode == 0 else None


def geometry_matches(series, affine):
    """Our LPS spacing/direction/origin against a RAS affine."""
    m = np.array(series["direction"]).reshape(3, 3) * np.array(series["spacing"])
    lps = LPS @ affine[:3, :3]
    return np.allclose(m, lps, atol=1e-4) and np.allclose(series["origin"], LPS @ affine[:3, 3], atol=1e-4)


def nrrd_raw_data(path, dtype, shape):
    data = open(path, "rb").read()
    return np.frombuffer(data[data.index(b"\n\n") + 2:], dtype=dtype).reshape(shape[::-1]).transpose()


def main():
    cli, work = sys.argv[1], sys.argv[2]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    rng = np.random.default_rng(3)
    data = rng.integers(-1000, 3000, size=(40, 30, 20), dtype=np.int16)
    c, s = np.cos(0.4), np.sin(0.4)
    affine = np.array([[0.9 * c, -0.8 * s, 0, 12.5], [0.9 * s, 0.8 * c, 0, -40.0], [0, 0, 2.5, 7.0], [0, 0, 0, 1]])

    # nibabel writes, we read; we write, nibabel reads.
    for ext in ("nii", "nii.gz"):
        src = os.path.join(work, "nib." + ext)
        nib.save(nib.Nifti1Image(data, affine), src)
        series = info(cli, src)
        check(series is not None and series["dimensions"] == [40, 30, 20] and geometry_matches(series, affine), "nibabel .%s geometry" % ext)
        for out_ext in ("nrrd", "mha", "nii.gz"):
            ours = os.path.join(work, "ours_from_%s.%s" % (ext.replace(".", "_"), out_ext))
            check(run([cli, "convert", src, "-o", ours]).returncode == 0, "convert .%s to .%s" % (ext, out_ext))
        back = os.path.join(work, "back.nii.gz")
        run([cli, "convert", os.path.join(work, "ours_from_%s.nrrd" % ext.replace(".", "_")), "-o", back])
        img = nib.load(back)
        check(np.array_equal(np.asarray(img.dataobj), data) and np.allclose(img.affine, affine, atol=1e-4), ".%s -> .nrrd -> .nii.gz round trip (nibabel reads it)" % ext)
        back_mha = os.path.join(work, "back_mha.nii")
        run([cli, "convert", os.path.join(work, "ours_from_%s.mha" % ext.replace(".", "_")), "-o", back_mha])
        img = nib.load(back_mha)
        check(np.array_equal(np.asarray(img.dataobj), data) and np.allclose(img.affine, affine, atol=1e-4), ".%s -> .mha -> .nii round trip" % ext)

    # teem-unu writes NRRD in several encodings and byte orders; we read.
    raw = os.path.join(work, "data.raw")
    for dtype, unu_type in ((np.int16, "short"), (np.uint8, "uchar"), (np.float32, "float")):
        values = data.astype(dtype)
        for endian in ("little", "big"):
            values.astype(values.dtype.newbyteorder("<" if endian == "little" else ">")).transpose().tofile(raw)
            for encoding in ("raw", "gzip"):
                out = os.path.join(work, "unu_%s_%s_%s.nrrd" % (unu_type, endian, encoding))
                r = run(["teem-unu", "make", "-i", raw, "-t", unu_type, "-s", "40", "30", "20", "-en", endian, "-e", encoding, "-sp", "0.5", "0.75", "2", "-o", out])
                if r.returncode:
                    check(False, "unu make %s" % out)
                    continue
                ours = os.path.join(work, "from_unu.nii")
                ok = run([cli, "convert", out, "-o", ours]).returncode == 0
                img = nib.load(ours) if ok else None
                check(ok and np.array_equal(np.asarray(img.dataobj), values) and np.allclose(np.diag(img.header.get_zooms()), np.diag([0.5, 0.75, 2.0])),
                      "unu %s %s-endian %s NRRD" % (unu_type, endian, encoding))
    # unu reads what we write.
    ours = os.path.join(work, "ours.nrrd")
    run([cli, "convert", os.path.join(work, "nib.nii"), "-o", ours])
    plain = os.path.join(work, "ours_by_unu.nrrd")
    r = run(["teem-unu", "save", "-i", ours, "-f", "nrrd", "-e", "raw", "-en", "little", "-o", plain])
    check(r.returncode == 0 and np.array_equal(nrrd_raw_data(plain, "<i2", (40, 30, 20)), data), "unu reads our gzip NRRD")

    # The real MRI template.
    ch2 = "/usr/share/mricron/templates/ch2.nii.gz"
    if os.path.exists(ch2):
        img = nib.load(ch2)
        series = info(cli, ch2)
        check(series is not None and series["dimensions"] == list(img.shape[:3]) and geometry_matches(series, img.affine), "ch2.nii.gz geometry matches nibabel's")
        ref = np.asarray(img.dataobj)
        check(series is not None and series["range"] == [float(ref.min()), float(ref.max())], "ch2.nii.gz value range %s" % (series and series["range"]))
    else:
        check(False, "mricron-data's ch2.nii.gz is missing (scripts/deps --test installs it)")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
