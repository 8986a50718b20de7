#pragma once
#include "tfd/tfhost_export.h"
// What some TF files hold besides one TF: the maps of a ParaView preset file (to choose one, given
// as TfReadOptions::mapName) and the shading a 3D Slicer volume property records (to keep it, given
// as TfWriteOptions::shading).

#include "tfd/SlicerVolumeProperty.h"

#include <QJsonDocument>
#include <QStringList>

#include <optional>

namespace tfd {

/// The maps of a ParaView preset file, by name, in file order (empty when it is not one).
TFHOST_EXPORT QStringList paraViewMapNames(const QString& path);
TFHOST_EXPORT QStringList paraViewMapNames(const QJsonDocument& doc);
/// The shading a Slicer .vp or .vp.json file records; nullopt for other files or none.
TFHOST_EXPORT std::optional<SlicerShading> slicerShading(const QString& path);

}  // namespace tfd
