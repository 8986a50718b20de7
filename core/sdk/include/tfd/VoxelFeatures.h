#pragma once
/// @file
/// Voxel features: every voxel gets an n-dimensional vector of attributes, each normalised to
/// [0, 1] and weighted. The SOM designer's signatures (thesis, chapter 5) and the paint
/// classifier's features (issue 27) are both these, so a map and a classifier read one definition.
/// Attributes: the scalar value, gradient magnitude and second directional derivative (the
/// document's shared derived fields of the primary field); local mean, standard deviation and cube
/// root of the third central moment over a (2r+1)^3 box (r per attribute, or the parameters'
/// radius); normalised x, y or z; any field of a multivariate volume; the occlusion spectrum's
/// field. Background voxels (optional) are found by region growing from the volume's outer faces
/// through voxels whose normalised primary value is at most a threshold.
///
/// Storage is 16 bits per attribute per voxel (interleaved), which keeps a 32.8 M-voxel volume
/// with three attributes at 197 MB and is exact to 1.5e-5, far below a map's or a classifier's
/// resolution. The normalisation ranges are kept, so a second volume of the same modality can be
/// normalised as the first was (a saved map, a saved classifier).

#include "tfd/DerivedData.h"
#include "tfd/JobRunner.h"
#include "tfd/Volume.h"
#include "tfd/tfcore_export.h"

#include <QJsonObject>
#include <QString>

#include <cstdint>
#include <optional>
#include <vector>

namespace tfd::features {

// Occlusion: the occlusion spectrum's field (core/sdk Occlusion.h), in [0, 1] as the position is.
enum class Attribute { Scalar, Gradient, SecondDerivative, LocalMean, LocalStdDev, LocalSkewness, PositionX, PositionY, PositionZ, Field, Occlusion };

struct AttributeSpec {
    Attribute attribute = Attribute::Scalar;
    int field = 0;        // for Field: which field of the volume
    double weight = 1.0;  // in the weighted Euclidean distance: d^2 = sum w_i (a_i - b_i)^2
    int radius = 0;       // local statistics' box radius, voxels; 0: the parameters' neighbourhoodRadius
    bool operator==(const AttributeSpec&) const = default;
};

// "scalar", "gradient", "d2", "mean", "stddev", "skew", "x", "y", "z", "field:K" (K from 0), "occlusion";
// a local statistic with its own radius R as "mean:R", "stddev:R", "skew:R".
TFCORE_EXPORT QString attributeName(const AttributeSpec& spec);
TFCORE_EXPORT std::optional<AttributeSpec> parseAttribute(const QString& name);

struct TFCORE_EXPORT FeatureParameters {
    // The SOM thesis's defaults: scalar, gradient and second derivative weighted 1.3, 1.0 and 0.7.
    std::vector<AttributeSpec> attributes{{Attribute::Scalar, 0, 1.3}, {Attribute::Gradient, 0, 1.0}, {Attribute::SecondDerivative, 0, 0.7}};
    int neighbourhoodRadius = 1;  // of the local statistics, voxels
    bool removeBackground = false;
    double backgroundThreshold = 0.05;  // normalised primary value
    // Derived attributes (derivatives, statistics) are normalised between these percentiles of
    // their values, so a few extreme gradients do not squeeze the rest into a corner of [0, 1].
    double clipPercentile = 0.1;

    bool operator==(const FeatureParameters&) const = default;
    QJsonObject toJson() const;
    static std::optional<FeatureParameters> fromJson(const QJsonObject& json, QString* error);
};

class TFCORE_EXPORT FeatureSet {
public:
    // Computes every voxel's signature. `ranges` (one per attribute, from an earlier computation)
    // fixes the normalisation, as reducing a volume with a saved map needs; empty: measured here.
    // Throws VolumeError for attributes the volume cannot give (a missing field).
    static FeatureSet compute(const Volume& volume, const FeatureParameters& params, const std::vector<ValueRange>& ranges = {},
                              const JobControl* control = nullptr);
    // The same, taking the gradient magnitude and second derivative from the document's derived
    // data (unsmoothed, kernel 0), shared with the other designers, when `store` is given.
    static FeatureSet compute(const std::shared_ptr<const Volume>& volume, DerivedData* store, const FeatureParameters& params,
                              const std::vector<ValueRange>& ranges = {}, const JobControl* control = nullptr);

    int dimension() const { return m_n; }
    std::size_t voxelCount() const { return m_voxels; }
    const Volume::Dimensions& dimensions() const { return m_dims; }
    const FeatureParameters& parameters() const { return m_params; }
    // The raw attribute values that map to 0 and 1.
    const std::vector<ValueRange>& ranges() const { return m_ranges; }
    std::vector<float> weights() const;

    const std::uint16_t* voxel(std::size_t index) const { return m_values.data() + index * std::size_t(m_n); }
    float value(std::size_t index, int attribute) const {
        return float(m_values[index * std::size_t(m_n) + std::size_t(attribute)]) * (1.f / 65535.f);
    }
    bool isBackground(std::size_t index) const { return !m_background.empty() && m_background[index] != 0; }
    std::size_t backgroundCount() const { return m_backgroundCount; }

    // Up to `maxCases` signatures of non-background voxels drawn at random (seeded), as floats,
    // case-major: the training set.
    std::vector<float> sampleCases(std::size_t maxCases, std::uint64_t seed) const;

private:
    int m_n = 0;
    std::size_t m_voxels = 0;
    Volume::Dimensions m_dims{0, 0, 0};
    FeatureParameters m_params;
    std::vector<ValueRange> m_ranges;
    std::vector<std::uint16_t> m_values;
    std::vector<std::uint8_t> m_background;
    std::size_t m_backgroundCount = 0;
};

/// Normalisation ranges measured on a volume whose primary field spanned `measuredOn` (data
/// units), restated for `volume`: the attributes on the value axis (scalar, local mean) through
/// data units, those per unit of the value range (derivatives, spread, skewness) rescaled, the rest
/// (positions, other fields, occlusion) as they are. So a saved map or classifier reads another scan
/// of the same modality in its own units (a HU means the HU it meant). Since SDK 4.5.
TFCORE_EXPORT std::vector<ValueRange> restateRanges(const FeatureParameters& params, const std::vector<ValueRange>& ranges,
                                                    const ValueRange& measuredOn, const Volume& volume);

// The background mask alone (1 = background), for previews on the slice views.
TFCORE_EXPORT std::vector<std::uint8_t> growBackground(const Volume& volume, double threshold);

}  // namespace tfd::features
