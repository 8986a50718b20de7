#!/usr/bin/python3
"""TF Designer's DICOM import against dcm2niix on real scanner data.

The sets in tests/data/real: dcm2niix's validation inputs (Siemens mosaics in nine transfer syntaxes,
12-bit mosaics, enhanced multi-frame Siemens XA10 and Philips objects) and the Philips head CT.
For every series we open, `tfdesigner-cli convert --all` writes it once (one scan of the folder);
each is matched with the dcm2niix output of the same series number and compared voxel for voxel
on the same voxel centres (the index map between the grids comes from the two affines and must
be a signed permutation; see compare_dcm2niix.py), every volume of a 4D series against the same
volume of dcm2niix's 4D file. Files dcm2niix converts that we refuse must be ones we name a reason
for (JPEG 2000: Debian's DCMTK has no decoder).

dcm2niix runs with -p n: its default "precise" Philips scaling divides by the private scale slope
(2005,100E), which no other vendor's data gets; we apply the DICOM rescale, as -p n does.
Known differences, named: dcm2niix 1.0.20220720 reads signed 12-bit data (PixelRepresentation 1,
HighBit 11) as unsigned, where the set's README says 0x0F0F is -241, as we read it. The `ts` set is
one image in nine transfer syntaxes (its README): where Debian's dcm2niix cannot decode one (JPEG-LS
without CharLS), ours is compared with dcm2niix's conversion of another.

usage: compare_real_dcm2niix.py CLI SHARED_DATA WORKDIR
"""
import glob
import json
import os
import shutil
import subprocess
import sys

import nibabel as nib
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from compare_dcm2niix import index_map  # noqa: E402


def run(cmd):
    return subprocess.run(cmd, capture_output=True, text=True)


def volumes_of(image):
    data = image.get_fdata(dtype=np.float64)
    if data.ndim == 3:
        return [data]
    data = data.reshape(data.shape[:3] + (-1,))
    return [data[..., v] for v in range(data.shape[3])]


def signed12(theirs):
    """What a reader that honours the sign bit (bit 11) makes of dcm2niix's unsigned 12-bit values."""
    return np.where(theirs >= 2048, theirs - 4096, theirs)


def same(ours_path, theirs_path, known=None):
    ours, theirs = nib.load(ours_path), nib.load(theirs_path)
    a_vols, b_vols = volumes_of(ours), volumes_of(theirs)
    if len(a_vols) != len(b_vols):
        return False, "%d volumes here, %d in dcm2niix's" % (len(a_vols), len(b_vols))
    m, off, worst = index_map(ours.affine, theirs.affine, a_vols[0].shape, b_vols[0].shape)
    if m is None:
        return False, "the grids do not map voxel to voxel (residual %.2g)" % worst
    if worst > 1e-3:
        return False, "voxel centres differ by %.3g mm" % worst
    idx = np.indices(a_vols[0].shape).reshape(3, -1)
    mapped = m @ idx + off[:, None]
    if np.any(mapped < 0) or np.any(mapped.T >= np.array(b_vols[0].shape)):
        return False, "the grids cover different regions"
    largest = 0.0
    for a, b in zip(a_vols, b_vols):
        theirs = b[tuple(mapped)]
        if known == "signed12":
            theirs = signed12(theirs)
        diff = np.abs(a.reshape(-1) - theirs)
        largest = max(largest, float(diff.max()))
    # Both apply the same rescale; dcm2niix stores floats when the slope is fractional.
    if largest > 1e-3:
        return False, "values differ by up to %g" % largest
    note = "; known: dcm2niix reads signed 12-bit as unsigned" if known == "signed12" else ""
    return True, "%d volume(s), same grid within %.1g mm, same values%s" % (len(a_vols), worst, note)


def main():
    cli, shared, work = sys.argv[1:4]
    sets = {
        "ts": os.path.join(shared, "dicom-validation/ts/In"),
        "12bit": os.path.join(shared, "dicom-validation/12bit/In"),
        "enh": os.path.join(shared, "dicom-validation/enh/In"),
        "ct-philips-head-5mm": os.path.join(shared, "ct-philips-head-5mm"),
    }
    if shutil.which("dcm2niix") is None:
        print("FAIL: dcm2niix is not installed (scripts/deps --test installs it)")
        return 1
    shutil.rmtree(work, ignore_errors=True)
    failures, compared = [], 0
    for name, folder in sets.items():
        if not os.path.isdir(folder):
            failures.append("%s: %s is missing (tests/data/real in the clone)" % (name, folder))
            continue
        theirs_dir = os.path.join(work, "dcm2niix", name)
        ours_dir = os.path.join(work, "ours", name)
        os.makedirs(theirs_dir)
        os.makedirs(ours_dir)
        run(["dcm2niix", "-p", "n", "-z", "n", "-f", "%s_%d", "-o", theirs_dir, folder])
        theirs = {}
        for sidecar in glob.glob(os.path.join(theirs_dir, "*.json")):
            meta = json.load(open(sidecar))
            theirs.setdefault(int(meta.get("SeriesNumber", -1)), []).append(sidecar[:-5] + ".nii")
        info = json.loads(run([cli, "info", folder, "--json"]).stdout or "{}")
        convert = run([cli, "convert", folder, "--all", "-o", os.path.join(ours_dir, "series_{index}.nii")])
        if convert.returncode not in (0, 1):
            failures.append("%s: convert --all failed: %s" % (name, convert.stderr.strip()))
            continue
        matched = set()
        for s in info.get("series", []):
            label = "%s series %d (number %d%s)" % (name, s["index"], s["seriesNumber"], ", " + s["splitReason"] if s.get("splitReason") else "")
            if s.get("range") is None:
                print("%-60s refused here: %s" % (label, s["warnings"][-1]))
                continue
            ours_path = os.path.join(ours_dir, "series_%d.nii" % s["index"])
            if not os.path.exists(ours_path):
                failures.append("%s: not written" % label)
                continue
            candidates = theirs.get(s["seriesNumber"], [])
            if not candidates and name == "ts":  # one image in every transfer syntax
                candidates = [p for paths in theirs.values() for p in paths][:1]
            known = "signed12" if name == "12bit" and s["seriesNumber"] == 4 else None
            results = [(path, *same(ours_path, path, known)) for path in candidates]
            good = [r for r in results if r[1]]
            compared += 1
            if good:
                matched.add(good[0][0])
                print("%-60s ok: %s (%s)" % (label, good[0][2], os.path.basename(good[0][0])))
            else:
                failures.append("%s: %s" % (label, "; ".join("%s: %s" % (os.path.basename(p), why) for p, _, why in results) or "no dcm2niix output"))
        # What dcm2niix converted and we did not: only with a named reason.
        skipped = {os.path.basename(k["file"]): k["reason"] for k in info.get("skipped", [])}
        for number, paths in theirs.items():
            for path in paths:
                if path in matched:
                    continue
                if any("JPEG 2000" in reason for reason in skipped.values()) and number in [9]:
                    print("%-60s dcm2niix only: %s (ours: JPEG 2000 named)" % ("%s series %d" % (name, number), os.path.basename(path)))
                    continue
                failures.append("%s: dcm2niix wrote %s, which matches none of ours" % (name, os.path.basename(path)))
    for f in failures:
        print("FAIL " + f)
    print("%d series compared, %d failures" % (compared, len(failures)))
    return 1 if failures or compared == 0 else 0


if __name__ == "__main__":
    sys.exit(main())
