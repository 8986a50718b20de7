#pragma once
// The host's TF file formats, one file each, all behind TfFileFormat (TfFileFormat.h). TfFormats
// registers them before its first dispatch; a plugin's formats join the same registry.
//
//   native      .json      TF Designer's own: every registered kind, exact (NativeFormat.cpp)
//   paraview    .pv.json   ParaView's colour-map presets: RGBPoints and Points (ParaViewFormat.cpp);
//                          a ".json" that holds ParaView maps is read as one too
//   slicer-vp   .vp        3D Slicer's volume property, text (SlicerFormats.cpp)
//   slicer-json .vp.json   3D Slicer's volume property, schema 1.0.0 (SlicerFormats.cpp)
//   imagevis3d  .1dt       ImageVis3D's table (ImageVis3DFormat.cpp)
//   voreen      .tfi       Voreen's XML keys (VoreenFormat.cpp)
//   inviwo      .itf       Inviwo's XML points (InviwoFormat.cpp)
//
// Every other tool's format here is 1D: a kind that is a 1D table (TransferFunction::
// toOneDimensional) is written as that table, and OneDimensionalFormat.cpp says so once for all.

#include "tfd/TfFileFormat.h"
#include "tfd/TransferFunction1D.h"

#include <QJsonDocument>

#include <functional>
#include <memory>
#include <optional>
#include <vector>

namespace tfd::formats {

QString fmt(double v);  // 10 significant digits: what every format here writes
std::unique_ptr<TransferFunction1D> makeTf(std::vector<ControlPoint> points, std::optional<ValueRange> range,
                                           int tableSize = TransferFunction1D::kDefaultTableSize);

// A 1D format's own parts; oneDimensionalFormat() adds the conversion of other kinds and the losses
// every 1D format shares.
struct OneDimensionalCodec {
    QString name;
    QStringList suffixes;
    QString filter;
    std::function<std::unique_ptr<TransferFunction1D>(const QByteArray& bytes, const TfReadOptions& options, QString* error)> parse;
    std::function<QByteArray(const TransferFunction1D& tf, const TfWriteOptions& options)> serialise;
    std::function<QStringList(const TransferFunction1D& tf)> losses;  // what this format drops of any 1D TF
    bool keepsTableSize = false;                                      // a table format keeps its size
};
TfFileFormat oneDimensionalFormat(const OneDimensionalCodec& codec);

TfFileFormat nativeFormat();
TfFileFormat paraViewFormat();
TfFileFormat slicerVpFormat();
TfFileFormat slicerJsonFormat();
TfFileFormat imageVis3DFormat();
TfFileFormat voreenFormat();
TfFileFormat inviwoFormat();

// One map of a ParaView preset document (`options.mapName`, empty: the first); the native format
// reads a ".json" of ParaView maps through it.
std::unique_ptr<TransferFunction1D> readParaViewMap(const QJsonDocument& doc, const TfReadOptions& options, QString* error);
bool holdsParaViewMaps(const QJsonDocument& doc);

}  // namespace tfd::formats
