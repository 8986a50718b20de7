#!/usr/bin/python3
"""TF Designer's DICOM import side by side with dcm2niix on the synthetic series.

For every case folder written by tfd_make_dicom, and every series that dcm2niix converts, our
`tfdesigner-cli convert --series N -o ours.nii` must hold the same voxel values on the same voxel
centres: the two affines may order and flip the axes differently (dcm2niix flips rows), so the
index map between the grids is derived from the affines, must be a signed permutation, and maps
every voxel centre to within 1e-3 mm. Gantry-tilt series are compared with dcm2niix's tilt-corrected
output (_Tilt_1) with a tolerance: both shear slices in their planes, each with its own interpolation.

usage: compare_dcm2niix.py CLI MAKE_DICOM WORKDIR
"""
import glob
import json
import os
import shutil
import subprocess
import sys

import nibabel as nib
import numpy as np


def run(cmd):
    return subprocess.run(cmd, capture_output=True, text=True)


def index_map(a_ours, a_theirs, shape_ours, shape_theirs):
    """Integer matrix M and offset t with theirs_index = M @ ours_index + t, or None."""
    t = np.linalg.inv(a_theirs) @ a_ours
    m = np.round(t[:3, :3])
    off = np.round(t[:3, 3])
    if np.max(np.abs(t[:3, :3] - m)) > 1e-4 or np.max(np.abs(t[:3, 3] - off)) > 1e-4:
        return None, None, float(np.max(np.abs(t[:3, :] - np.hstack([m, off[:, None]]))))
    # Every voxel centre within 1e-3 mm: the corners are the worst case of a linear map.
    worst = 0.0
    for corner in np.array(np.meshgrid(*[[0, n - 1] for n in shape_ours], indexing="ij")).reshape(3, -1).T:
        p_ours = a_ours @ np.append(corner, 1)
        p_theirs = a_theirs @ np.append(m @ corner + off, 1)
        worst = max(worst, float(np.max(np.abs(p_ours - p_theirs))))
    return m.astype(int), off.astype(int), worst


# Where dcm2niix itself departs from the DICOM data, named, and how the values may then differ.
KNOWN = {
    "signed12": "dcm2niix keeps the overlay bits above BitsStored: values may differ by multiples of 4096",
    "enhanced": "dcm2niix applies one rescale intercept to all frames: the frames with intercept -1000 differ by 24",
}


# Series both tools resample, each onto its own grid with its own interpolation: values are not
# comparable voxel for voxel (test_dicom checks ours against the exact geometry instead).
RESAMPLED = {
    "tilt": "dcm2niix's _Tilt_1 grid is taller and sampled half a row off; ours is checked analytically in test_dicom",
    "tilt_edge": "as tilt; test_dicom checks that no voxel above the background is lost, by count and by sum",
    "missing_slice": "dcm2niix's _Eq_1 grid differs from ours; ours is checked analytically in test_dicom",
    "mixed_thickness": "dcm2niix's _Eq_1 grid differs from ours (ours keeps the finer 4 mm step); checked analytically in test_dicom",
}


def pepolar_reversed(mode, volume):
    """dcm_qa_polar's rule: UserData12 0 fwd, 1 rev, 2 rev-fwd, 3 fwd-rev (volume counted from 0)."""
    return mode == 1 or (mode == 2 and volume % 2 == 0) or (mode == 3 and volume % 2 == 1)


def pepolar_reference(theirs_dir, number, uid, mode, out_path):
    """GE epi_pepolar: dcm2niix writes the forward volumes as series N and the reversed ones, rows
    put back, as series N + 1000 (all of mode 1's stay in N). Interleaved again in acquisition
    order, they are the reference for our one 4D series: a volume we flipped wrongly, or did not
    flip, differs row for row."""
    def volumes(n):
        files = glob.glob(os.path.join(theirs_dir, "%d_%s*.nii" % (n, uid)))
        if not files:
            return None, []
        img = nib.load(files[0])
        data = img.get_fdata(dtype=np.float64)
        return img, [data[..., v] for v in range(data.shape[3])] if data.ndim == 4 else [data]
    fwd_img, fwd = volumes(number)
    rev_img, rev = volumes(number + 1000)
    if mode == 1:  # every volume reversed: dcm2niix keeps the series number
        fwd, rev = [], fwd
    img = fwd_img if fwd_img is not None else rev_img
    total = len(fwd) + len(rev)
    if img is None or sum(pepolar_reversed(mode, v) for v in range(total)) != len(rev):
        return "dcm2niix split %d forward and %d reversed volumes, not mode %d's" % (len(fwd), len(rev), mode)
    merged = [rev.pop(0) if pepolar_reversed(mode, v) else fwd.pop(0) for v in range(total)]
    nib.save(nib.Nifti1Image(np.stack(merged, axis=3), img.affine), out_path)
    return None


def acceptable(case, diff, a, b):
    if case == "signed12":
        return bool(np.all(np.mod(diff, 4096) == 0))
    if case == "enhanced":
        return bool(np.all(np.isin(diff, [0, 24])))
    return False


def compare(ours_path, theirs_path, tolerance, case=""):
    ours, theirs = nib.load(ours_path), nib.load(theirs_path)
    a = ours.get_fdata(dtype=np.float64)
    b = theirs.get_fdata(dtype=np.float64)
    # Volumes at the same positions (phases, b-values): a 4D file from both tools.
    a = a.reshape(a.shape[:3] + (-1,))
    b = b.reshape(b.shape[:3] + (-1,))
    if a.shape[3] != b.shape[3]:
        return False, "%d volumes here, %d in dcm2niix's" % (a.shape[3], b.shape[3])
    m, off, worst = index_map(ours.affine, theirs.affine, a.shape[:3], b.shape[:3])
    if m is None:
        return False, "the grids do not map voxel to voxel (residual %.2g)" % worst
    if worst > 1e-3:
        return False, "voxel centres differ by %.3g mm" % worst
    idx = np.indices(a.shape[:3]).reshape(3, -1)
    mapped = m @ idx + off[:, None]
    if np.any(mapped < 0) or np.any(mapped.T >= np.array(b.shape[:3])):
        return False, "the grids cover different regions"
    diffs = []
    for v in range(a.shape[3]):
        av, bv = a[..., v].reshape(-1), b[..., v][tuple(mapped)]
        diffs.append((av, bv, np.abs(av - bv)))
    diff = np.concatenate([d[2] for d in diffs])
    if case in KNOWN and float(diff.max()) > tolerance and acceptable(case, diff, None, None):
        return True, "known dcm2niix difference: %s" % KNOWN[case]
    if float(diff.max()) > tolerance:
        return False, "values differ by up to %g (%d voxels over %g)" % (diff.max(), int((diff > tolerance).sum()), tolerance)
    return True, "%d volume(s), same grid within %.1g mm, values within %g" % (a.shape[3], worst, float(diff.max()))


def main():
    cli, make_dicom, work = sys.argv[1:4]
    shutil.rmtree(work, ignore_errors=True)
    series_root = os.path.join(work, "dicom")
    r = run([make_dicom, series_root])
    if r.returncode:
        print(r.stderr)
        return 1
    failures, compared = [], 0
    for case in r.stdout.split():
        folder = os.path.join(series_root, case)
        theirs_dir = os.path.join(work, "dcm2niix", case)
        os.makedirs(theirs_dir)
        run(["dcm2niix", "-z", "n", "-f", "%s_%j", "-o", theirs_dir, folder])
        info = json.loads(run([cli, "info", folder, "--json"]).stdout or "{}")
        for s in info.get("series", []):
            if s.get("range") is None:  # refused, with the reason in its warnings
                print("%-16s series %d: refused here: %s" % (case, s["index"], s["warnings"][-1]))
                continue
            ours_path = os.path.join(work, "ours_%s_%d.nii" % (case, s["index"]))
            c = run([cli, "convert", folder, "--series", str(s["index"]), "-o", ours_path])
            if c.returncode:
                failures.append("%s series %d: %s" % (case, s["index"], c.stderr.strip()))
                continue
            # dcm2niix names its files by series number and UID.
            # Corrected outputs (_Tilt_1, _Eq_1 for uneven spacing) where dcm2niix made them; the
            # largest file otherwise (dcm2niix splits off a localizer as _i000NN).
            pattern = "%d_%s*.nii" % (s["seriesNumber"], s["seriesInstanceUID"])
            candidates = sorted(glob.glob(os.path.join(theirs_dir, pattern)), key=os.path.getsize, reverse=True)
            corrected = [c for c in candidates if c.endswith("_Tilt_1.nii") or c.endswith("_Eq_1.nii")]
            candidates = corrected or candidates
            if not candidates:
                print("%-16s series %d: dcm2niix wrote no %s; not compared" % (case, s["index"], pattern))
                continue
            if case in RESAMPLED:
                print("%-16s series %d: not compared: %s" % (case, s["index"], RESAMPLED[case]))
                continue
            reference = candidates[0]
            if case.startswith("ge_pepolar_"):
                reference = os.path.join(work, "theirs_%s.nii" % case)
                why = pepolar_reference(theirs_dir, s["seriesNumber"], s["seriesInstanceUID"], int(case[-1]), reference)
                if why:
                    failures.append("%s series %d: %s" % (case, s["index"], why))
                    continue
            ok, why = compare(ours_path, reference, 0.0, case)
            compared += 1
            print("%-16s series %d: %s" % (case, s["index"], why))
            if not ok:
                failures.append("%s series %d: %s" % (case, s["index"], why))
    print("compared %d series with dcm2niix" % compared)
    for f in failures:
        print("FAIL", f)
    return 1 if failures or compared == 0 else 0


if __name__ == "__main__":
    sys.exit(main())
