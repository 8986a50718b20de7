#pragma once
// Voxel signatures for the self-organizing-map designer (thesis, chapter 5): every voxel gets an
// n-dimensional vector of attributes, each normalised to [0, 1] and weighted in the distance.
// Attributes: the scalar value, gradient magnitude and second directional derivative (central
// differences of the primary field); local mean, standard deviation and cube root of the third
// central moment over a (2r+1)^3 box; normalised x, y or z; and any field of a multivariate
// volume. Background voxels (optional) are found by region growing from the volume's outer faces
// through voxels whose normalised primary value is at most a threshold; they are not trained on
// and render with zero opacity.
//
// Storage is 16 bits per attribute per voxel (interleaved), which keeps a 32.8 M-voxel volume
// with three attributes at 197 MB and is exact to 1.5e-5, far below the map's resolution.

#include "tfd/DerivedData.h"
#include "tfd/JobRunner.h"
#include "tfd/Volume.h"

#include <QJsonObject>
#include <QString>

#include <cstdint>
#include <optional>
#include <vector>

namespace tfd::som {

// Occlusion: the occlusion spectrum's field (core/sdk Occlusion.h), in [0, 1] as the position is.
enum class SomAttribute {
    Scalar,
    Gradient,
    SecondDerivative,
    LocalMean,
    LocalStdDev,
    LocalSkewness,
    PositionX,
    PositionY,
    PositionZ,
    Field,
    Occlusion
};

struct SomAttributeSpec {
    SomAttribute attribute = SomAttribute::Scalar;
    int field = 0;        // for Field: which field of the volume
    double weight = 1.0;  // in the weighted Euclidean distance: d^2 = sum w_i (a_i - b_i)^2
    bool operator==(const SomAttributeSpec&) const = default;
};

// "scalar", "gradient", "d2", "mean", "stddev", "skew", "x", "y", "z", "field:K" (K from 0), "occlusion".
QString somAttributeName(const SomAttributeSpec& spec);
std::optional<SomAttributeSpec> parseSomAttribute(const QString& name);

struct SignatureParameters {
    // The thesis's defaults: scalar, gradient and second derivative weighted 1.3, 1.0 and 0.7.
    std::vector<SomAttributeSpec> attributes{
        {SomAttribute::Scalar, 0, 1.3}, {SomAttribute::Gradient, 0, 1.0}, {SomAttribute::SecondDerivative, 0, 0.7}};
    int neighbourhoodRadius = 1;  // of the local statistics, voxels
    bool removeBackground = false;
    double backgroundThreshold = 0.05;  // normalised primary value
    // Derived attributes (derivatives, statistics) are normalised between these percentiles of
    // their values, so a few extreme gradients do not squeeze the rest into a corner of [0, 1].
    double clipPercentile = 0.1;

    QJsonObject toJson() const;
    static std::optional<SignatureParameters> fromJson(const QJsonObject& json, QString* error);
};

class Signatures {
public:
    // Computes every voxel's signature. `ranges` (one per attribute, from an earlier computation)
    // fixes the normalisation, as reducing a volume with a saved map needs; empty: measured here.
    // Throws VolumeError for attributes the volume cannot give (a missing field).
    static Signatures compute(const Volume& volume, const SignatureParameters& params, const std::vector<ValueRange>& ranges = {},
                              const JobControl* control = nullptr);
    // The same, taking the gradient magnitude and second derivative from the document's derived
    // data (unsmoothed, kernel 0), shared with the other designers, when `store` is given.
    static Signatures compute(const std::shared_ptr<const Volume>& volume, DerivedData* store, const SignatureParameters& params,
                              const std::vector<ValueRange>& ranges = {}, const JobControl* control = nullptr);

    int dimension() const { return m_n; }
    std::size_t voxelCount() const { return m_voxels; }
    const Volume::Dimensions& dimensions() const { return m_dims; }
    const SignatureParameters& parameters() const { return m_params; }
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
    SignatureParameters m_params;
    std::vector<ValueRange> m_ranges;
    std::vector<std::uint16_t> m_values;
    std::vector<std::uint8_t> m_background;
    std::size_t m_backgroundCount = 0;
};

// The background mask alone (1 = background), for previews on the slice views.
std::vector<std::uint8_t> growBackground(const Volume& volume, double threshold);

}  // namespace tfd::som
