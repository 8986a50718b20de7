#!/usr/bin/python3
"""The renderer benchmark's peer: VTK 9.1 (python3-vtk9) on the scene tfdesigner-cli bench-render
draws. Same volume (MetaImage), TF (ParaView JSON: the opacity points and colours), image size,
sample distance (in voxels of the smallest spacing), opacity unit distance (that spacing),
shading coefficients and camera: perspective, 30 degree view angle, looking at the volume centre
from the distance where the bounding sphere just fits, turned by --azimuth degrees per frame
about the volume's z axis, starting from the -y side with z up (TF Designer's camera at
azimuth 0, elevation 0). Prints one JSON object: the median ms/frame."""
import argparse
import json
import math
import statistics
import sys
import time

import vtk


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--volume", required=True)
    p.add_argument("--tf", required=True)
    p.add_argument("--size", type=int, default=512)
    p.add_argument("--step", type=float, default=0.5)
    p.add_argument("--shading", action="store_true")
    p.add_argument("--frames", type=int, default=30)
    p.add_argument("--azimuth", type=float, default=2.0)
    p.add_argument("--mapper", choices=["gpu", "cpu"], default="gpu")
    p.add_argument("--save", help="PNG of the last frame")
    p.add_argument("--blend", choices=["composite", "mip", "minip", "average"], default="composite",
                   help="the mapper's blend mode (average: the GPU mapper only)")
    p.add_argument("--gi-reach", type=float, default=0.0,
                   help="the GPU mapper's GlobalIlluminationReach (VTK 9.2's volumetric shadows; 0: none)")
    p.add_argument("--scattering", type=float, default=1.0,
                   help="with --gi-reach: VolumetricScatteringBlending (0 gradient shading to 2 volumetric)")
    p.add_argument("--key-light", action="store_true",
                   help="a key light where the Studio preset has it (azimuth 10, elevation 50) instead of VTK's head light")
    a = p.parse_args()

    reader = vtk.vtkMetaImageReader()
    reader.SetFileName(a.volume)
    reader.Update()
    image = reader.GetOutput()
    spacing = image.GetSpacing()
    dims = image.GetDimensions()
    extent = [dims[i] * spacing[i] for i in range(3)]
    # Centre the box on the origin, as TF Designer's renderers do (voxel centres at (i + 0.5) s).
    change = vtk.vtkImageChangeInformation()
    change.SetInputData(image)
    change.SetOutputOrigin(*[-extent[i] / 2 + spacing[i] / 2 for i in range(3)])
    change.Update()

    tf = json.load(open(a.tf))
    tf = tf[0] if isinstance(tf, list) else tf
    opacity = vtk.vtkPiecewiseFunction()
    pts = tf["Points"]
    for i in range(0, len(pts), 4):
        opacity.AddPoint(pts[i], pts[i + 1], pts[i + 2], pts[i + 3])
    colour = vtk.vtkColorTransferFunction()
    rgb = tf["RGBPoints"]
    for i in range(0, len(rgb), 4):
        colour.AddRGBPoint(rgb[i], rgb[i + 1], rgb[i + 2], rgb[i + 3])

    prop = vtk.vtkVolumeProperty()
    prop.SetScalarOpacity(opacity)
    prop.SetColor(colour)
    prop.SetInterpolationTypeToLinear()
    min_spacing = min(spacing)
    prop.SetScalarOpacityUnitDistance(min_spacing)
    if a.shading:
        prop.ShadeOn()
        prop.SetAmbient(0.25)
        prop.SetDiffuse(0.75)
        prop.SetSpecular(0.3)
        prop.SetSpecularPower(32.0)

    if a.mapper == "gpu":
        mapper = vtk.vtkGPUVolumeRayCastMapper()
        mapper.SetAutoAdjustSampleDistances(0)
        mapper.SetSampleDistance(a.step * min_spacing)
    else:
        mapper = vtk.vtkFixedPointVolumeRayCastMapper()
        mapper.SetAutoAdjustSampleDistances(0)
        mapper.SetSampleDistance(a.step * min_spacing)
        mapper.SetImageSampleDistance(1.0)
        mapper.SetNumberOfThreads(vtk.vtkMultiThreader.GetGlobalDefaultNumberOfThreads())
    if a.gi_reach > 0.0:
        if a.mapper != "gpu":
            sys.exit("--gi-reach needs the GPU mapper")
        mapper.SetGlobalIlluminationReach(a.gi_reach)
        mapper.SetVolumetricScatteringBlending(a.scattering)
    mapper.SetInputConnection(change.GetOutputPort())
    {"composite": mapper.SetBlendModeToComposite, "mip": mapper.SetBlendModeToMaximumIntensity,
     "minip": mapper.SetBlendModeToMinimumIntensity, "average": mapper.SetBlendModeToAverageIntensity}[a.blend]()

    volume = vtk.vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(prop)
    renderer = vtk.vtkRenderer()
    renderer.AddVolume(volume)
    renderer.SetBackground(24 / 255, 26 / 255, 32 / 255)
    if a.key_light:
        key = vtk.vtkLight()
        key.SetLightTypeToCameraLight()
        key.SetPosition(0.1116, 0.766, 0.633)  # camera frame (right, up, towards the viewer): azimuth 10, elevation 50
        key.SetFocalPoint(0, 0, 0)
        key.SetPositional(False)
        renderer.AddLight(key)
        renderer.AutomaticLightCreationOff()
    window = vtk.vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(a.size, a.size)
    window.AddRenderer(renderer)

    radius = 0.5 * math.sqrt(sum(e * e for e in extent))
    distance = radius / math.sin(math.radians(15.0))
    camera = renderer.GetActiveCamera()
    camera.SetViewAngle(30.0)
    camera.SetFocalPoint(0, 0, 0)
    camera.SetViewUp(0, 0, 1)
    camera.SetClippingRange(max(distance - 2 * radius, 0.01 * radius), distance + 2 * radius)

    def place(azimuth):
        t = math.radians(azimuth)
        camera.SetPosition(distance * math.sin(t), -distance * math.cos(t), 0.0)
        camera.SetClippingRange(max(distance - 2 * radius, 0.01 * radius), distance + 2 * radius)

    finish = getattr(window, "WaitForCompletion", None)
    place(0.0)
    for _ in range(2):  # upload and shader compilation
        window.Render()
        if finish:
            finish()
    times = []
    for i in range(a.frames):
        place(a.azimuth * (i + 1))
        t0 = time.perf_counter()
        window.Render()
        if finish:
            finish()
        times.append((time.perf_counter() - t0) * 1000.0)
    if a.save:
        grab = vtk.vtkWindowToImageFilter()
        grab.SetInput(window)
        grab.Update()
        writer = vtk.vtkPNGWriter()
        writer.SetFileName(a.save)
        writer.SetInputConnection(grab.GetOutputPort())
        writer.Write()
    ms = statistics.median(times)
    print(json.dumps({"peer": "vtk " + vtk.vtkVersion.GetVTKVersion(), "mapper": a.mapper, "msPerFrame": ms,
                      "fps": 1000.0 / ms if ms > 0 else 0.0, "volume": list(dims), "size": a.size,
                      "shading": a.shading, "step": a.step, "globalIlluminationReach": a.gi_reach}))


if __name__ == "__main__":
    sys.exit(main())
