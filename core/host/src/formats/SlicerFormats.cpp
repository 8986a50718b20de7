#include "BuiltInFormats.h"
#include "tfd/SlicerVolumeProperty.h"
#include "tfd/TfFileDetails.h"
#include "tfd/TfFormats.h"

// 3D Slicer's volume property as a 1D TF (the codec is the SDK's SlicerVolumeProperty). The
// gradient opacity is dropped on reading here: a 1D TF cannot hold it. A plugin whose kind can
// registers the same formats at a higher priority (the 2D designer does).

namespace tfd::formats {

namespace {

TfFileFormat slicerFormat(SlicerVolumeProperty::Layout layout) {
    const bool vp = layout == SlicerVolumeProperty::Layout::Vp;
    OneDimensionalCodec c;
    c.name = vp ? QStringLiteral("slicer-vp") : QStringLiteral("slicer-json");
    c.suffixes = {vp ? QStringLiteral(".vp") : QStringLiteral(".vp.json")};
    c.filter = vp ? TfFormats::tr("3D Slicer volume property (*.vp)") : TfFormats::tr("3D Slicer volume property JSON (*.vp.json)");
    c.parse = [layout](const QByteArray& bytes, const TfReadOptions& options, QString* error) {
        return SlicerVolumeProperty::read(bytes, layout, options.range, error);
    };
    c.serialise = [layout](const TransferFunction1D& tf, const TfWriteOptions& options) {
        return SlicerVolumeProperty::write(tf, layout, nullptr, options.shading ? &*options.shading : nullptr);
    };
    return oneDimensionalFormat(c);
}

}  // namespace

TfFileFormat slicerVpFormat() { return slicerFormat(SlicerVolumeProperty::Layout::Vp); }
TfFileFormat slicerJsonFormat() { return slicerFormat(SlicerVolumeProperty::Layout::Json); }

}  // namespace tfd::formats

namespace tfd {

std::optional<SlicerShading> slicerShading(const QString& path) {
    const QString p = path.toLower();
    const bool json = p.endsWith(QLatin1String(".vp.json"));
    if (!json && !p.endsWith(QLatin1String(".vp"))) return std::nullopt;
    const std::optional<QByteArray> bytes = TfFormats::readTfFile(path, nullptr);
    if (!bytes) return std::nullopt;
    return SlicerVolumeProperty::shading(*bytes, json ? SlicerVolumeProperty::Layout::Json : SlicerVolumeProperty::Layout::Vp);
}

}  // namespace tfd
