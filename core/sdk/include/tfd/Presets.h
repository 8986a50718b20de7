#pragma once
// Built-in TF presets. CT presets are written in Hounsfield units (so they mean the same tissue on
// every scanner); MR presets, whose intensities have no absolute scale, in fractions of the data
// range. The default for a modality is applied when a volume is opened.

#include "tfd/TransferFunction1D.h"
#include "tfd/Volume.h"

#include <QCoreApplication>

#include <vector>

namespace tfd {

struct TFCORE_EXPORT TfPreset {
    Q_DECLARE_TR_FUNCTIONS(tfd::TfPreset)

public:
    enum class Units { Hounsfield, RangeFraction };
    QString id;
    QString name;      // translated
    QString modality;  // "CT", "MR", or empty for any
    Units units = Units::RangeFraction;
    std::vector<ControlPoint> points;

    // The preset over a field's value range.
    TransferFunction1D apply(const ScalarField& field, int tableSize = TransferFunction1D::kDefaultTableSize) const;

    static const std::vector<TfPreset>& all();
    // A window the data carries (DICOM WindowCenter/Width) as a preset, id "window:<index>": grey
    // from black to white and opacity from 0 to 0.6 across the window, in the data's own units
    // (white to black for MONOCHROME1 data, as its viewers show it).
    static TfPreset fromWindow(const Volume::DisplayWindow& window, int index, bool inverted);
    static const TfPreset* byId(const QString& id);
    // The preset applied by default for a modality ("CT" data must look like HU).
    static const TfPreset& defaultFor(const ScalarField& field, const QString& modality);
};

// The first TF for a volume, as the document gives it when the volume opens: the modality's
// default preset over the primary field (a 1D TF).
TFCORE_EXPORT std::unique_ptr<TransferFunction> defaultTransferFunction(const Volume& volume);

}  // namespace tfd
