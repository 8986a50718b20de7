#include "tfd/ParaViewExport.h"
#include "tfd/TfFormats.h"
#include "tfd/Version.h"
#include "tfd/VolumeIO.h"

#include <QDir>
#include <QFileInfo>
#include <QSaveFile>
#include <QtMath>

#include <cmath>

namespace tfd {

namespace {

QString number(double v) { return QString::number(v, 'g', 12); }
QString vec(const QVector3D& v) { return QStringLiteral("[%1, %2, %3]").arg(number(v.x()), number(v.y()), number(v.z())); }

// The camera in the volume's frame, relative to the centre of its box: where the eye is, where it
// looks and which way is up. Our view matrix is translate(pan, -distance) * R with R the rotation
// from the volume frame to the view frame (Camera::rotationMatrix), so the eye (the view's
// origin) is R^T (-pan, distance) and the focal point R^T (-pan, 0).
struct Pose {
    QVector3D position, focal, up;
};

Pose poseOf(const Camera& camera, float radius) {
    const QMatrix4x4 r = camera.rotationMatrix();
    const QMatrix4x4 back = r.transposed();
    const float distance = camera.eyePosition(radius).length();
    const QVector3D pan(-camera.pan.x() * radius, -camera.pan.y() * radius, 0.f);
    return {back.map(pan + QVector3D(0.f, 0.f, distance)), back.map(pan), back.mapVector(QVector3D(0.f, 1.f, 0.f)).normalized()};
}

QString pythonString(const QString& s) {
    QString out = s;
    out.replace(QLatin1Char('\\'), QStringLiteral("\\\\")).replace(QLatin1Char('"'), QStringLiteral("\\\""));
    return QLatin1Char('"') + out + QLatin1Char('"');
}

bool save(const QString& path, const QByteArray& bytes, QString* error) {
    QSaveFile file(path);
    if (file.open(QIODevice::WriteOnly) && file.write(bytes) == bytes.size() && file.commit()) return true;
    if (error) *error = ParaViewExport::tr("%1: cannot be written (%2).").arg(path, file.errorString());
    return false;
}

}  // namespace

bool ParaViewExport::paraViewReads(const QString& path) {
    const QString p = path.toLower();
    for (const char* suffix : {".vti", ".mha", ".mhd", ".nrrd", ".nhdr", ".vtk"})
        if (p.endsWith(QLatin1String(suffix))) return true;
    return false;
}

std::optional<ParaViewExportResult> ParaViewExport::write(const ParaViewExportRequest& q, QString* error) {
    auto fail = [&](const QString& why) -> std::optional<ParaViewExportResult> {
        if (error) *error = why;
        return std::nullopt;
    };
    if (!q.volume || !q.tf) return fail(tr("Export to ParaView needs a volume and a transfer function."));
    // Any kind with one colour per value goes as its 1D table (the 1D kind as its own points).
    const ClassifyContext context{*q.volume, nullptr};
    const std::unique_ptr<TransferFunction1D> one = q.tf->toOneDimensional(&context);
    if (!one)
        return fail(tr("ParaView's volume representation takes a 1D transfer function; this one is of kind \"%1\" (design a 1D TF, or "
                       "save this one as TF Designer .json).")
                        .arg(q.tf->kind()));
    const TransferFunction1D* tf = one.get();
    if (!QDir().mkpath(q.directory)) return fail(tr("%1: the folder cannot be made.").arg(q.directory));
    const QDir dir(q.directory);
    ParaViewExportResult result;

    // The data: the original file when ParaView reads it and the user asks, otherwise .vti.
    QString dataInScript;
    // A reduced copy is a design aid: ParaView gets the full-resolution file whenever it reads it.
    // Not for a box of the file (a reduced copy's Crop to Box, reduced again): the file is more.
    const bool reduced = q.volume->reducedBy > 1;
    bool wholeFile = true;  // the copy's blocks tile the whole file
    for (std::size_t a = 0; a < 3; ++a)
        wholeFile = wholeFile && q.volume->dimensions()[a] == (q.volume->fullDimensions[a] + q.volume->reducedBy - 1) / q.volume->reducedBy;
    const bool reference = (q.referenceOriginal || reduced) && (wholeFile || !reduced) && !q.sourcePath.isEmpty() && paraViewReads(q.sourcePath) &&
                           QFileInfo::exists(q.sourcePath);
    if (reference) {
        result.dataPath = QFileInfo(q.sourcePath).absoluteFilePath();
        dataInScript = pythonString(result.dataPath);
    } else {
        result.dataPath = dir.filePath(QStringLiteral("volume.vti"));
        QString why;
        if (!VolumeIO::write(*q.volume, result.dataPath, &why)) return fail(why);
        dataInScript = QStringLiteral("os.path.join(HERE, \"volume.vti\")");
    }
    if ((q.referenceOriginal || reduced) && !reference)
        result.notes << tr("ParaView cannot read %1 directly: the volume is written as volume.vti").arg(QFileInfo(q.sourcePath).fileName());
    if (reduced && !reference)
        result.notes << tr("the full resolution: volume.vti is the reduced copy (every %1^3 block averaged); give the script --data FILE for "
                           "the original")
                            .arg(q.volume->reducedBy);
    if (tf->field() != 0 && tf->field() < q.volume->fieldCount())
        result.notes << tr("the TF applies to field \"%1\"").arg(q.volume->field(tf->field()).name());

    result.tfPath = dir.filePath(QStringLiteral("transfer_function.json"));
    const auto paraView = TfFormats::formatByName(QStringLiteral("paraview"));
    if (!paraView || !TfFormats::write(*tf, result.tfPath, {}, error, paraView->name)) return std::nullopt;
    result.notes << TfFormats::lostIn(*q.tf, *paraView, &context);
    if (q.view.clipping.enabledCount() > 0) result.notes << tr("the clipping planes: ParaView's volume representation has none");
    // ParaView 5.11's volume representation blends as Composite, Isosurface or Slice: no projection.
    if (q.render.blend != BlendMode::Composite)
        result.notes << tr("the projection (%1): ParaView 5.11's volume representation composites; the script draws it composited")
                            .arg(blendModeName(q.render.blend));
    const auto& d = q.volume->direction();
    const bool identity = d == std::array<double, 9>{1, 0, 0, 0, 1, 0, 0, 0, 1};
    if (!identity && !reference) result.notes << tr("the direction matrix is written, and ParaView applies it; the camera is set in the grid's axes");

    const VolumeFrame frame(*q.volume);
    const Pose pose = poseOf(q.view.camera, frame.radius);
    const QString field = q.volume->field(std::clamp(tf->field(), 0, q.volume->fieldCount() - 1)).name();
    const Lighting& l = q.render.lighting;
    const QColor bg = q.render.background;
    QString s;
    s += QStringLiteral(
             "# Written by TF Designer %1: the volume rendering designed there, in ParaView.\n"
             "#   pvpython render.py --screenshot out.png       (one process)\n"
             "#   pvbatch render.py --screenshot out.png        (offscreen)\n"
             "#   mpiexec -n 4 pvbatch render.py --screenshot out.png   (distributed, IceT compositing)\n"
             "# Without --screenshot, pvpython opens an interactive window.\n"
             "import argparse\nimport json\nimport os\n\nfrom paraview.simple import *\n\n"
             "HERE = os.path.dirname(os.path.abspath(__file__))\n"
             "DATA = %2\n"
             "TF = os.path.join(HERE, \"transfer_function.json\")\n"
             "FIELD = %3\n\n")
             .arg(QStringLiteral(TFD_VERSION_STRING), dataInScript, pythonString(field));
    s += QStringLiteral(
             "parser = argparse.ArgumentParser()\n"
             "parser.add_argument(\"--screenshot\", help=\"PNG to write instead of opening a window\")\n"
             "parser.add_argument(\"--size\", type=int, nargs=2, default=[%1, %2])\n"
             "parser.add_argument(\"--data\", default=DATA, help=\"the volume file (e.g. the full-resolution original)\")\n"
             "args = parser.parse_args()\n\n")
             .arg(q.render.size.width())
             .arg(q.render.size.height());
    s += QStringLiteral(
             "reader = OpenDataFile(args.data)\n"
             "view = GetActiveViewOrCreate(\"RenderView\")\n"
             "view.ViewSize = args.size\n"
             "view.OrientationAxesVisibility = 0\n"
             "if hasattr(view, \"UseColorPaletteForBackground\"):\n"
             "    view.UseColorPaletteForBackground = 0\n"
             "view.Background = [%1, %2, %3]\n"
             "display = Show(reader, view)\n"
             "display.SetRepresentationType(\"Volume\")\n"
             "ColorBy(display, (\"POINTS\", FIELD))\n"
             "display.SetScalarBarVisibility(view, False)\n\n")
             .arg(number(bg.redF()), number(bg.greenF()), number(bg.blueF()));
    s += QStringLiteral(
             "# The TF, exactly: RGB points and opacity points in data units (ParaView JSON beside).\n"
             "with open(TF) as f:\n"
             "    tf = json.load(f)[0]\n"
             "lut = GetColorTransferFunction(FIELD)\n"
             "lut.AutomaticRescaleRangeMode = \"Never\"\n"
             "lut.ColorSpace = tf[\"ColorSpace\"]\n"
             "lut.RGBPoints = tf[\"RGBPoints\"]\n"
             "pwf = GetOpacityTransferFunction(FIELD)\n"
             "pwf.Points = tf[\"Points\"]\n\n"
             "# Opacity per %1 mm (the smallest voxel spacing), as TF Designer's renderers count it.\n"
             "display.ScalarOpacityUnitDistance = %1\n"
             "display.Shade = %2\n"
             "display.Ambient = %3\n"
             "display.Diffuse = %4\n"
             "display.Specular = %5\n"
             "display.SpecularPower = %6\n")
             .arg(number(frame.minSpacing), q.render.shading ? QStringLiteral("1") : QStringLiteral("0"), number(l.ambient), number(l.diffuse),
                  number(l.specular), number(l.shininess));
    s += QStringLiteral(
             "\n# The camera, relative to the centre of the data's box (TF Designer's azimuth %1, elevation %2,\n"
             "# roll %3, zoom %4).\n"
             "b = reader.GetDataInformation().GetBounds()\n"
             "centre = [(b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2]\n"
             "view.CameraFocalPoint = [c + o for c, o in zip(centre, %5)]\n"
             "view.CameraPosition = [c + o for c, o in zip(centre, %6)]\n"
             "view.CameraViewUp = %7\n"
             "view.CameraViewAngle = %8\n"
             "view.CameraParallelProjection = %9\n")
             .arg(number(q.view.camera.azimuth), number(q.view.camera.elevation), number(q.view.camera.roll), number(q.view.camera.zoom),
                  vec(pose.focal), vec(pose.position), vec(pose.up), number(q.view.camera.fieldOfView),
                  q.view.camera.perspective ? QStringLiteral("0") : QStringLiteral("1"));
    if (!q.view.camera.perspective)
        s += QStringLiteral("view.CameraParallelScale = %1\n").arg(number(frame.radius / std::max(q.view.camera.zoom, 1e-3f)));
    if (q.render.shading) {
        // The light kit, light by light (ParaView 5.11's Light proxy: Coords Headlight, Camera or
        // Scene; Type Directional): the head light at the eye, the others as camera lights
        // (positions in the camera's frame, VTK's: x right, y up, z towards the viewer) or, fixed
        // to the volume, as scene lights around the data's centre.
        s += QStringLiteral("\n# TF Designer's light kit (%1).\nview.UseLight = 0\n")
                 .arg(l.matchingPreset() ? Lighting::presetName(*l.matchingPreset()) : QStringLiteral("custom"));
        const std::vector<Lighting::Resolved> fixed = l.resolve(QMatrix4x4());  // volume-frame directions
        int resolvedIndex = 0;
        for (std::size_t i = 0; i < l.lights.size(); ++i) {
            const Light& light = l.lights[i];
            if (!light.enabled || light.intensity <= 0.f) continue;
            const Lighting::Resolved& r = fixed[std::size_t(resolvedIndex++)];
            const QVector3D c = light.colour() / std::max(light.intensity, 1e-6f);
            s += QStringLiteral("light = AddLight(view=view)\nlight.Intensity = %1\nlight.DiffuseColor = %2\n").arg(number(light.intensity), vec(c));
            if (LightRole(i) == LightRole::Head) {
                s += QStringLiteral("light.Coords = \"Headlight\"\n");
            } else if (l.followsCamera) {
                const float a = qDegreesToRadians(light.azimuth), e = qDegreesToRadians(light.elevation);
                s += QStringLiteral("light.Coords = \"Camera\"\nlight.Type = \"Directional\"\nlight.Position = %1\nlight.FocalPoint = [0, 0, 0]\n")
                         .arg(vec(QVector3D(std::cos(e) * std::sin(a), std::sin(e), std::cos(e) * std::cos(a))));
            } else {
                s += QStringLiteral(
                         "light.Coords = \"Scene\"\nlight.Type = \"Directional\"\nlight.Position = [c + %2 * d for c, d in zip(centre, %1)]\n"
                         "light.FocalPoint = centre\n")
                         .arg(vec(r.toLight), number(10.f * frame.radius));
            }
        }
    }
    if (q.render.shading && l.illumination.shadowAmount() > 0.f) {
        // VTK 9.2's volumetric shadows: the shadow rays cross half the volume (GlobalIlluminationReach
        // 0.5, the comparison; 1 costs VTK several times more), and the strength blends
        // gradient shading with the volumetric (0: gradient only, 1: an even blend).
        s += QStringLiteral(
                 "\n# TF Designer's shadows from the key light, strength %1: VTK's volumetric scattering.\n"
                 "display.GlobalIlluminationReach = 0.5\n"
                 "display.VolumetricScatteringBlending = %1\n")
                 .arg(number(l.illumination.shadowAmount()));
        result.notes << tr(
            "TF Designer's shadows exactly: VTK's volumetric scattering (GlobalIlluminationReach 0.5) stands in, and "
            "shadows every light, not only the key light");
    }
    if (q.render.shading && l.illumination.occlusionAmount() > 0.f)
        result.notes << tr("ambient occlusion: ParaView 5.11's volume representation has none");
    const CropBox crop = q.view.crop.normalised();
    if (!crop.isTrivial() && crop.keepInside) {
        if (!identity) result.notes << tr("the crop box, set on the data's bounds in ParaView's frame (the grid is turned there)");
        // ParaView's box is CroppingOrigin + CroppingScale * (the data's bounds), measured with
        // pvbatch 5.11; the bounds run between voxel centres, TF Designer's box between faces.
        const auto& dims = q.volume->dimensions();
        const auto& sp = q.volume->spacing();
        QStringList faces;
        for (int a = 0; a < 3; ++a) {
            const double n = dims[std::size_t(a)], step = sp[std::size_t(a)];
            faces << QStringLiteral("[%1, %2]")
                         .arg(number(float((double(crop.lower[a]) * n - 0.5) * step)), number(float((double(crop.upper[a]) * n - 0.5) * step)));
        }
        s += QStringLiteral(
                 "\n# The crop box, kept inside: mm along each axis from the first voxel's centre.\n"
                 "CROP = [%1]\n"
                 "lo = [min(max(b[2 * i] + CROP[i][0], b[2 * i]), b[2 * i + 1]) for i in range(3)]\n"
                 "hi = [min(max(b[2 * i] + CROP[i][1], b[2 * i]), b[2 * i + 1]) for i in range(3)]\n"
                 "scale = [(hi[i] - lo[i]) / (b[2 * i + 1] - b[2 * i]) if b[2 * i + 1] > b[2 * i] else 1.0 for i in range(3)]\n"
                 "display.UseCropping = 1\n"
                 "display.CroppingScale = scale\n"
                 "display.CroppingOrigin = [lo[i] - scale[i] * b[2 * i] for i in range(3)]\n")
                 .arg(faces.join(QStringLiteral(", ")));
    } else if (!crop.isTrivial()) {
        result.notes << tr("the crop box scooped out: ParaView's volume representation keeps a box's inside only");
    }
    s += QStringLiteral(
        "\nif args.screenshot:\n"
        "    Render(view)\n"
        "    SaveScreenshot(args.screenshot, view, ImageResolution=args.size)\n"
        "    ranks = servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()\n"
        "    print(f\"{args.screenshot}: rendered by {ranks} process(es)\")\n"
        "else:\n"
        "    Interact(view)\n");
    result.scriptPath = dir.filePath(QStringLiteral("render.py"));
    if (!save(result.scriptPath, s.toUtf8(), error)) return std::nullopt;
    return result;
}

}  // namespace tfd
