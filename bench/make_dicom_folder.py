#!/usr/bin/python3
"""A PACS-export-sized DICOM folder for the import benchmark (issue 24): SERIES MR series of 256 x
256 uint16 slices (FILES files in all, 5721 by default: the size of the Canon validation folder
the issue measured), every file with its own SOPInstanceUID, names shuffled across one flat
folder, written with pydicom (explicit little endian, with meta header).

  make_dicom_folder.py OUT_DIR [--files N] [--series S]
"""
import os
import random
import sys

import numpy as np
from pydicom.dataset import FileDataset, FileMetaDataset
from pydicom.uid import ExplicitVRLittleEndian, MRImageStorage, generate_uid


def main():
    out = sys.argv[1]
    files = int(sys.argv[sys.argv.index("--files") + 1]) if "--files" in sys.argv else 5721
    series = int(sys.argv[sys.argv.index("--series") + 1]) if "--series" in sys.argv else 61
    os.makedirs(out, exist_ok=True)
    if len(os.listdir(out)) == files:
        print(out)
        return 0
    rng = random.Random(5721)
    names = list(range(files))
    rng.shuffle(names)
    study = generate_uid()
    yy, xx = np.mgrid[0:256, 0:256]
    k = 0
    for s in range(series):
        uid = generate_uid()
        count = files // series + (1 if s < files % series else 0)
        for z in range(count):
            meta = FileMetaDataset()
            meta.MediaStorageSOPClassUID = MRImageStorage
            meta.MediaStorageSOPInstanceUID = generate_uid()
            meta.TransferSyntaxUID = ExplicitVRLittleEndian
            ds = FileDataset(None, {}, file_meta=meta, preamble=b"\0" * 128)
            ds.is_little_endian, ds.is_implicit_VR = True, False
            ds.SOPClassUID, ds.SOPInstanceUID = MRImageStorage, meta.MediaStorageSOPInstanceUID
            ds.Modality, ds.Manufacturer = "MR", "CANON_MEC"
            ds.PatientName, ds.PatientID = "Bench^Import", "5721"
            ds.StudyInstanceUID, ds.SeriesInstanceUID = study, uid
            ds.SeriesNumber, ds.InstanceNumber = s + 1, z + 1
            ds.SeriesDescription = "series %d" % (s + 1)
            ds.ImagePositionPatient = [-120.0, -120.0, 3.0 * z]
            ds.ImageOrientationPatient = [1, 0, 0, 0, 1, 0]
            ds.PixelSpacing = [0.9375, 0.9375]
            ds.SliceThickness = 3.0
            ds.Rows = ds.Columns = 256
            ds.SamplesPerPixel, ds.PhotometricInterpretation = 1, "MONOCHROME2"
            ds.BitsAllocated, ds.BitsStored, ds.HighBit, ds.PixelRepresentation = 16, 12, 11, 0
            img = ((np.hypot(xx - 128, yy - 128) < 100 + z % 20) * (800 + 10 * s) + (xx + yy + z) % 64).astype(np.uint16)
            ds.PixelData = img.tobytes()
            ds.save_as(os.path.join(out, "IM%05d" % names[k]), write_like_original=False)
            k += 1
    print(out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
