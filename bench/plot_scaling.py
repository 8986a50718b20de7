#!/usr/bin/python3
"""The scaling curve of bench/clinical.sh --scaling (issue 24), as one PNG of three panels: the wall
time of each step (whole process), the frame times (ours beside VTK's mappers, from the rows'
notes), and the peak resident size of each step against the data's own size.
  plot_scaling.py clinical-scaling.csv out.png
"""
import csv
import re
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    rows = list(csv.DictReader(open(sys.argv[1])))
    steps = list(dict.fromkeys(r["step"] for r in rows))
    colour = {s: plt.get_cmap("tab20")(i % 20) for i, s in enumerate(steps)}
    seconds, mib, frames = defaultdict(list), defaultdict(list), defaultdict(list)
    for r in rows:
        x = int(r["voxels"]) / 1e6
        try:
            seconds[r["step"]].append((x, float(r["seconds"])))
            mib[r["step"]].append((x, float(r["mib"])))
        except ValueError:  # a failed step: nan
            continue
        if m := re.search(r"([\d.]+) ms/frame", r["note"]):
            frames[r["step"]].append((x, float(m.group(1))))
    fig, (left, middle, right) = plt.subplots(1, 3, figsize=(17, 6.4))

    def plot(ax, data, name):
        points = sorted(data[name])
        ax.plot([p[0] for p in points], [p[1] for p in points], "--" if name.startswith("VTK") else "-", marker="o",
                color=colour[name], label=name)

    for name in steps:
        if not name.startswith(("VTK", "full frame", "rotating")):
            plot(left, seconds, name)
        if name in frames:
            plot(middle, frames, name)
        plot(right, mib, name)
    voxels = sorted({int(r["voxels"]) / 1e6 for r in rows})
    right.plot(voxels, [v * 2 / 1.048576 for v in voxels], ":", color="black", label="the data (int16)")
    right.plot(voxels, [v * 12 / 1.048576 for v in voxels], ":", color="grey", label="6x the data")
    axis = "voxels (millions): the head CT tiled to 512 x 512 x N, int16"
    left.set(xlabel=axis, ylabel="s (one run, whole process)", title="Time per step")
    middle.set(xlabel=axis, ylabel="ms per frame, 512 x 512", title="Frame time: ours against VTK 9.2")
    right.set(xlabel=axis, ylabel="peak RSS, MiB", title="Peak memory per step")
    for ax in (left, middle, right):
        ax.grid(True, alpha=0.3)
    handles, labels = right.get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=4, fontsize=8, frameon=False)
    fig.suptitle("TF Designer at clinical sizes (bench/clinical.sh --scaling; 2-core VM, Mesa llvmpipe)")
    fig.tight_layout(rect=(0, 0.12, 1, 0.97))
    fig.savefig(sys.argv[2], dpi=100)
    return 0


if __name__ == "__main__":
    sys.exit(main())
