#pragma once
#include "tfd/tfhost_export.h"
// Reading and writing 1D TFs in other tools' formats, so TFs move to and from ParaView, 3D Slicer,
// ImageVis3D and Voreen. Every format is written here by hand: each is a few lines of text, JSON
// or XML that Qt's own QJsonDocument / QXmlStreamReader already parse, and no Debian library reads
// them.
//
//   native      .json (object with "kind": "tf1d")      points in data units, exact
//   paraview    .json (array of colour maps)            RGBPoints x,r,g,b; Points x,alpha,midpoint,sharpness
//   slicer-vp   .vp                                     interpolation, shade, ambient, diffuse,
//                                                       specular, power, counted opacity,
//                                                       gradient opacity and colour lines
//   slicer-json .vp.json                                Slicer's volume-property schema 1.0.0
//   imagevis3d  .1dt                                    count, then "r g b a" lines spanning the range
//                                                       (written with one entry per unit, up to 4096)
//   voreen      .tfi                                    XML keys, intensities in [0, 1] of the domain
//   inviwo      .itf                                    XML points, positions in [0, 1] of the range
//                                                       (or in data units, type 1)
//
// ParaView maps are interpolated in their ColorSpace (RGB, HSV, Lab, Diverging, Step) with the
// opacity midpoints and sharpness honoured (ColourMaps.h), and come in as RGB points close
// enough to that curve; a preset file of several maps offers each by name.
//
// Formats that separate colour and opacity curves (ParaView, Slicer, Voreen) are merged into our
// RGBA points at the union of their positions; formats without data units (ImageVis3D, normalised
// Voreen domains) map through the data range given on import. Formats of other kinds (ParaView's
// 2D boxes, Slicer's gradient opacity as a separable 2D TF) come from the plugins that provide
// the kinds (KindFileFormats.h); no kind is named here.

#include "tfd/TransferFunction1D.h"

#include <QCoreApplication>
#include <QJsonDocument>
#include <QStringList>

#include <optional>

namespace tfd {

struct KindFileFormat;

// 3D Slicer's volume property keeps the shading with the TF: on or off, and the Phong
// coefficients. Ours are render settings, so they travel beside the TF: read from a Slicer file
// (slicerShading) and given when one is written (writeAny's `shading`).
struct SlicerShading {
    bool shade = true;
    float ambient = 0.2f, diffuse = 0.9f, specular = 0.3f, power = 10.f;
    bool operator==(const SlicerShading&) const = default;
};

class TFHOST_EXPORT TfFormats {
    Q_DECLARE_TR_FUNCTIONS(tfd::TfFormats)

public:
    enum class Format { Native, ParaView, SlicerVp, SlicerJson, ImageVis3D, Voreen, Inviwo };

    // By file name: ".vp.json", ".vp", ".1dt", ".tfi", ".pv.json" (ParaView), other ".json" (native).
    static std::optional<Format> formatForPath(const QString& path);
    static std::optional<Format> formatByName(const QString& name);  // "native", "paraview", ...
    static QString name(Format format);
    static QStringList nameFilters();

    // `range`: the data range for formats without data units (and the TF's range for all).
    static std::unique_ptr<TransferFunction1D> read(const QString& path, std::optional<ValueRange> range, QString* error,
                                                    std::optional<Format> format = std::nullopt);
    // `shading`: what a Slicer file records (Slicer's usual values when null); other formats ignore it.
    static bool write(const TransferFunction1D& tf, const QString& path, QString* error, std::optional<Format> format = std::nullopt,
                      const SlicerShading* shading = nullptr);

    // Any TF kind: the native format holds every registered kind (a plugin's too, read through
    // its factory); the other tools' formats are 1D: a kind with one colour per value goes as its
    // 1D table (TransferFunction::toOneDimensional, which needs `context`, the volume it is
    // designed for; the 1D kind needs none), and any other kind is refused with a message naming it.
    // `paraViewMap`: which map of a ParaView preset file (empty: the first).
    static std::unique_ptr<TransferFunction> readAny(const QString& path, std::optional<ValueRange> range, QString* error,
                                                     std::optional<Format> format = std::nullopt, const QString& paraViewMap = {});
    static bool writeAny(const TransferFunction& tf, const QString& path, QString* error, std::optional<Format> format = std::nullopt,
                         const SlicerShading* shading = nullptr, const ClassifyContext* context = nullptr);
    // The shading a Slicer .vp or .vp.json file records; nullopt for other files or none.
    static std::optional<SlicerShading> slicerShading(const QString& path);
    // With a format a plugin registered for its kind (KindFileFormats.h): `tf convert --format`
    // by name. readAny and writeAny pick these by file name before the 1D formats.
    static std::unique_ptr<TransferFunction> readWith(const KindFileFormat& format, const QString& path, QString* error);
    static bool writeWith(const KindFileFormat& format, const TransferFunction& tf, const QString& path, QString* error);
    // The maps of a ParaView preset file, by name, in file order (empty when it is not one).
    static QStringList paraViewMapNames(const QString& path);
    static QStringList paraViewMapNames(const QJsonDocument& doc);
    // One map of a ParaView preset file, by name (empty: the first).
    static std::unique_ptr<TransferFunction1D> readParaViewMap(const QString& path, const QString& mapName, std::optional<ValueRange> range,
                                                               QString* error);
    // What writing `tf` in `format` cannot keep, one phrase each (empty: nothing). The shell and
    // the CLI say it whenever they export.
    static QStringList lostIn(const TransferFunction& tf, Format format, const ClassifyContext* context = nullptr);
    // What a TF holds, in a few words ("12 points over [-1000, 3000]", "kind som-map").
    static QString describe(const TransferFunction& tf);

    // A TF file's bytes; nullopt, with the message, when it cannot be read or is over 64 MiB.
    static std::optional<QByteArray> readTfFile(const QString& path, QString* error);

    // In-memory forms, for tests and the CLI.
    static std::unique_ptr<TransferFunction1D> parse(const QByteArray& data, Format format, std::optional<ValueRange> range, QString* error);
    static QByteArray serialise(const TransferFunction1D& tf, Format format, const SlicerShading* shading = nullptr);
};

}  // namespace tfd
