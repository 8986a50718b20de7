# Writes .vti / .vtk fixtures with ParaView 5.11's own VTK writers.
import sys
from paraview import vtk
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkIOXML import vtkXMLImageDataWriter
from vtkmodules.vtkIOLegacy import vtkStructuredPointsWriter
from vtkmodules.util import numpy_support
import numpy as np
out = sys.argv[1]
def image(dtype, arrays=1):
    img = vtkImageData()
    img.SetDimensions(7, 5, 4)
    img.SetSpacing(0.5, 0.75, 2.0)
    img.SetOrigin(-3.0, 10.0, 1.5)
    try:
        img.SetDirectionMatrix(0, -1, 0, 1, 0, 0, 0, 0, 1)
    except Exception as e:
        print("no direction", e)
    n = 7 * 5 * 4
    for k in range(arrays):
        v = (np.arange(n) * (3 + k) % 251).astype(dtype)
        if np.issubdtype(dtype, np.signedinteger): v = v - 100
        if np.issubdtype(dtype, np.floating): v = v * 0.25 - 7.5
        a = numpy_support.numpy_to_vtk(v, deep=1)
        a.SetName("field%d" % k)
        img.GetPointData().AddArray(a)
    return img
variants = [
    ("ascii-u8", np.uint8, 1, "ascii", None, None, 32),
    ("binary-i16", np.int16, 1, "binary", None, None, 32),
    ("binary-zlib-u16", np.uint16, 1, "binary", "zlib", None, 32),
    ("appended-raw-f32", np.float32, 1, "appended", None, False, 32),
    ("appended-raw-zlib-i32-two", np.int32, 2, "appended", "zlib", False, 64),
    ("appended-base64-f64", np.float64, 1, "appended", None, True, 64),
]
for name, dt, arrays, mode, comp, encode, header in variants:
    w = vtkXMLImageDataWriter()
    w.SetFileName("%s/%s.vti" % (out, name))
    w.SetInputData(image(dt, arrays))
    {"ascii": w.SetDataModeToAscii, "binary": w.SetDataModeToBinary, "appended": w.SetDataModeToAppended}[mode]()
    if comp == "zlib": w.SetCompressorTypeToZLib()
    else: w.SetCompressorTypeToNone()
    if encode is not None: w.SetEncodeAppendedData(1 if encode else 0)
    w.SetHeaderTypeToUInt64() if header == 64 else w.SetHeaderTypeToUInt32()
    w.Write()
for name, binary in (("legacy-ascii-i16", False), ("legacy-binary-f32", True)):
    w = vtkStructuredPointsWriter()
    w.SetFileName("%s/%s.vtk" % (out, name))
    w.SetInputData(image(np.int16 if not binary else np.float32))
    w.SetFileTypeToBinary() if binary else w.SetFileTypeToASCII()
    w.Write()
print("ok")
