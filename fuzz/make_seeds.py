#!/usr/bin/python3
"""Seed corpora for the fuzz targets: small valid files of every format and encoding.
usage: make_seeds.py OUT"""
import gzip
import os
import shutil
import sys
import zlib

import nibabel as nib
import numpy as np

out = sys.argv[1]
for d in ("nrrd", "mha", "nifti", "dicom", "rawname", "vti", "vtk"):
    os.makedirs(os.path.join(out, d), exist_ok=True)
# VTK: the fixtures ParaView's own writers made (tests/data/vtk), every encoding of both formats.
vtk_fixtures = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "data", "vtk")
for name in sorted(os.listdir(vtk_fixtures)):
    if name.endswith(".vti") or name.endswith(".vtk"):
        shutil.copy(os.path.join(vtk_fixtures, name), os.path.join(out, name[-3:], name))
data = (np.arange(4 * 3 * 2) * 37 % 251).astype(np.uint8).reshape(2, 3, 4)
short = (np.arange(4 * 3 * 2) * 1000 - 9000).astype(np.int16).reshape(2, 3, 4)


def write(name, content):
    with open(os.path.join(out, name), "wb") as f:
        f.write(content)


head = b"NRRD0004\ntype: uchar\ndimension: 3\nsizes: 4 3 2\nspace: left-posterior-superior\nspace directions: (1,0,0) (0,1.5,0) (0,0,2)\nspace origin: (1,2,3)\n"
write("nrrd/raw.nrrd", head + b"encoding: raw\n\n" + data.tobytes())
write("nrrd/gzip.nrrd", head + b"encoding: gzip\n\n" + gzip.compress(data.tobytes()))
write("nrrd/big.nrrd", b"NRRD0004\ntype: short\ndimension: 3\nsizes: 4 3 2\nendian: big\nencoding: raw\nspacings: 1 1 2\n\n" + short.astype(">i2").tobytes())
write("nrrd/fields.nrrd", b"NRRD0004\ntype: uchar\ndimension: 4\nsizes: 4 3 2 2\nencoding: raw\n\n" + data.tobytes() * 2)
mhead = b"ObjectType = Image\nNDims = 3\nDimSize = 4 3 2\nElementSpacing = 1 1 2\nOffset = 0 0 0\nTransformMatrix = 1 0 0 0 1 0 0 0 1\nElementType = MET_UCHAR\n"
write("mha/raw.mha", mhead + b"ElementDataFile = LOCAL\n" + data.tobytes())
write("mha/zlib.mha", mhead.replace(b"NDims", b"CompressedData = True\nNDims") + b"ElementDataFile = LOCAL\n" + zlib.compress(data.tobytes()))
for name, arr in (("u8", data), ("i16", short), ("f32", short.astype(np.float32) / 7)):
    img = nib.Nifti1Image(arr.transpose(), np.diag([0.5, 0.7, 2.0, 1.0]))
    nib.save(img, os.path.join(out, "nifti", name + ".nii"))
nib.save(nib.Nifti2Image(short.transpose(), np.eye(4)), os.path.join(out, "nifti", "v2.nii"))
nib.save(nib.Nifti1Image(np.stack([data.transpose()] * 2, axis=-1), np.eye(4)), os.path.join(out, "nifti", "4d.nii"))
pydicom_files = "/usr/lib/python3/dist-packages/pydicom/data/test_files"
for f in ("CT_small.dcm", "MR_small_RLE.dcm", "MR_small_jpeg_ls_lossless.dcm", "JPEG-lossy.dcm", "rtdose_rle_1frame.dcm",
          "MR_small_bigendian.dcm", "SC_rgb_rle.dcm", "MR_small_implicit.dcm", "SC_rgb_small_odd_jpeg.dcm", "JPEG2000.dcm"):
    if os.path.exists(os.path.join(pydicom_files, f)):
        shutil.copy(os.path.join(pydicom_files, f), os.path.join(out, "dicom", f))
for i, n in enumerate(("engine_256x256x128_uint8.raw", "head-512x512x300-int16-be-0.5x0.5x1mm.raw", "foot_64x64x64.raw", "x_1x1x1mm_2x3x4_float.raw", "v.raw")):
    write("rawname/%d" % i, n.encode())
