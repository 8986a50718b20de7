#!/usr/bin/env pvpython
"""Writes resources/colourmaps/paraview-5.11.json: the colour maps TF Designer offers as presets,
taken from ParaView's own preset library (so they are exactly what a ParaView user picks), with
their creators, sources and licences as ParaView records them.

Run with ParaView 5.11's pvpython (Debian's `paraview` package):
    pvpython scripts/make-colourmaps.py resources/colourmaps/paraview-5.11.json
The file is committed; the build never runs this script."""
import json
import sys

from paraview import servermanager

# Sequential (perceptually uniform), diverging, and the classics users ask for by name. Between
# them they use every ColorSpace ParaView interpolates in: RGB, HSV, Lab, Diverging and Step.
WANTED = [
    "Viridis (matplotlib)", "Magma (matplotlib)", "Inferno (matplotlib)", "Plasma (matplotlib)",
    "Cividis", "Turbo", "Cool to Warm", "Cool to Warm (Extended)", "Warm to Cool",
    "Blue Orange (divergent)", "Black-Body Radiation", "X Ray", "Grayscale", "Rainbow Uniform",
    "Rainbow Desaturated", "Jet", "Blue to Red Rainbow", "Spectrum Step",
]

presets = servermanager.vtkSMTransferFunctionPresets.GetInstance()
names = [presets.GetPresetName(i) for i in range(presets.GetNumberOfPresets())]
out = []
for name in WANTED:
    preset = json.loads(presets.GetPresetAsString(names.index(name)))
    out.append({key: preset[key] for key in
                ("Name", "ColorSpace", "Creator", "Source", "License", "RGBPoints") if key in preset})
with open(sys.argv[1], "w") as f:
    json.dump(out, f, indent=1)
print(f"{len(out)} colour maps written to {sys.argv[1]}")
