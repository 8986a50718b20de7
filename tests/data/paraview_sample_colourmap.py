"""Samples maps of a ParaView preset file as ParaView itself reads them (pvpython, Debian's
paraview): colour and opacity at N points across each named map (its first to last RGBPoints x), one "r g b a" line
each, after a "# NAME" line.

    pvpython paraview_sample_colourmap.py PRESETS.json N NAME [NAME ...]

The presets are imported through ParaView's preset manager and applied to a colour and an opacity
transfer function proxy, as ParaView's GUI does, so ColorSpace, HSVWrap, midpoints and sharpness
are ParaView's reading of the file, not ours. A map without opacity points prints alpha 1."""
import json
import sys

from paraview import servermanager
from paraview.simple import GetColorTransferFunction, GetOpacityTransferFunction

path, n, names = sys.argv[1], int(sys.argv[2]), sys.argv[3:]
with open(path) as f:
    maps = json.load(f)
maps = {m["Name"]: m for m in (maps if isinstance(maps, list) else [maps])}
presets = servermanager.vtkSMTransferFunctionPresets.GetInstance()
if not presets.ImportPresets(path):
    sys.exit(f"ParaView could not import {path}")
for name in names:
    colour = GetColorTransferFunction("tfd")
    colour.Discretize = 0  # ParaView's default bins the map into 256 entries; we compare the curve
    opacity = GetOpacityTransferFunction("tfd")
    if not colour.ApplyPreset(name, False):
        sys.exit(f"no preset named {name!r}")
    xs = maps[name]["RGBPoints"][0::4]
    lo, hi = min(xs), max(xs)
    with_opacity = "Points" in maps[name]
    if with_opacity:
        opacity.ApplyPreset(name, False)
    ctf, pwf = colour.GetClientSideObject(), opacity.GetClientSideObject()
    print(f"# {name}")
    for i in range(n):
        x = lo + (hi - lo) * i / (n - 1)
        rgb = [0.0, 0.0, 0.0]
        ctf.GetColor(x, rgb)
        a = pwf.GetValue(x) if with_opacity else 1.0
        print(f"{rgb[0]:.7f} {rgb[1]:.7f} {rgb[2]:.7f} {a:.7f}")
