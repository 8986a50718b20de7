#pragma once
// Dimensional reduction (thesis, section 5.3): multiquadric radial basis functions
// phi(r) = sqrt(r^2 + c^2), centred on the trained cells' weight vectors (r the same weighted
// distance the map trains with), interpolate the cells' map coordinates for any signature, so
// voxels land on a continuous map rather than on cells. The system is solved in double with
// Eigen's LU; the shape c is chosen among multiples of the centres' mean nearest-neighbour
// distance by Rippa's leave-one-out error, preferring well-conditioned shapes. For conditioning,
// cells whose weights (nearly) coincide are merged into one centre at the mean of their map
// positions: first those closer than a quarter of the median neighbour distance, then, while the
// system's reciprocal condition stays below 1e-7, at twice that distance (at most 4 times the
// median); where it is still numerically singular (below 1e-12) the smallest sufficient ridge is
// added to its diagonal. Well-spread maps merge nothing and interpolate exactly.
//
// Reducing a whole volume: the RBF is evaluated once per distinct signature (signatures are 16-bit
// per attribute, so real volumes repeat them many times), vectorised, on all cores: in float with
// sums across blocks in double when the system is well conditioned (within 1e-4 of direct double
// evaluation, measured), in double otherwise (the weights are then large and cancel). A coarser
// quantisation (quantBits < 16; forced for signatures too wide for 64-bit keys) evaluates value
// and Jacobian at bin centres and corrects each voxel to first order: fewer evaluations, but only
// as exact as the interpolant is smooth over a bin, and not faster where finding the distinct
// signatures dominates (docs/BENCHMARKS.md), so it is not the default.

#include "SomMap.h"
#include "SomSignatures.h"
#include "tfd/DerivedData.h"

#include <QString>

#include <memory>
#include <vector>

namespace tfd::som {

// The map coordinates of every voxel, three 16-bit channels per voxel:
//   grid:   x, y in [0, 1] and a foreground flag (1 = voxel on the map, 0 = background);
//   sphere: x, y, z in [-1, 1] (a unit vector); background voxels are the zero vector.
// The renderers fade background by a smooth step of the flag (grid) or of the vector's norm.
// The words live in a DerivedField (the render contract's CoordinateLookup reads it), kept in the
// document's derived data under derivedKey(id) and saved with the session: reopening a session
// needs neither training nor reduction.
class MapCoordinates {
public:
    // All voxels background. `uninitialised` skips the background fill, for producers that write
    // every voxel (the reduction).
    MapCoordinates(SomTopology::Kind kind, Volume::Dimensions dims, QString id, bool uninitialised = false);
    // Coordinates restored from derived data (a session); nullptr, with `error`, when the field is
    // not three 16-bit components or does not say its topology.
    static std::shared_ptr<MapCoordinates> fromField(std::shared_ptr<const DerivedField> field, QString* error = nullptr);
    // The derived-data key of the coordinates a map TF names by id.
    static QString derivedKey(const QString& id) { return QStringLiteral("map-coordinates:") + id; }

    SomTopology::Kind kind() const { return m_kind; }
    const Volume::Dimensions& dimensions() const { return m_field->dimensions(); }
    std::size_t voxelCount() const { return m_field->voxelCount(); }
    const QString& id() const { return m_id; }
    std::uint16_t* data() { return m_writable ? m_writable->words() : nullptr; }
    const std::uint16_t* data() const { return m_field->words(); }
    // The field the renderers read (persistent, with the topology and id in its meta).
    const std::shared_ptr<const DerivedField>& field() const { return m_field; }
    // Decoded channel c (0..2) of a voxel: grid [0, 1]; sphere [-1, 1].
    float channel(std::size_t voxel, int c) const;
    void set(std::size_t voxel, float c0, float c1, float c2);
    bool isBackground(std::size_t voxel) const;

private:
    MapCoordinates(SomTopology::Kind kind, QString id, std::shared_ptr<const DerivedField> field);
    SomTopology::Kind m_kind;
    QString m_id;
    std::shared_ptr<DerivedField> m_writable;  // while the producer fills it
    std::shared_ptr<const DerivedField> m_field;
};

class RbfMap {
public:
    // Fits the interpolant on the map's cells. shape > 0 forces c; otherwise leave-one-out picks it.
    explicit RbfMap(const SomMap& map, double shape = 0.0);

    double shape() const { return m_shape; }
    double leaveOneOutError() const { return m_looError; }
    double reciprocalCondition() const { return m_rcond; }
    int outputs() const { return m_outputs; }
    int dimension() const { return m_n; }
    int centreCount() const { return m_k; }
    // Cells merged into another because their weights (nearly) coincided.
    int mergedCells() const { return m_merged; }
    // The ridge added to the diagonal for conditioning (0: exact interpolation).
    double ridge() const { return m_ridge; }

    // Direct evaluation in double (the reference): `out` gets outputs() values (grid x, y; sphere
    // x, y, z before normalisation).
    void evaluate(const double* signature, double* out) const;
    // Float evaluation of value and Jacobian (outputs() x dimension(), row-major).
    void evaluateFloat(const float* signature, float* out, float* jacobian) const;

    // Map coordinates for every voxel of `signatures` (background voxels get background codes).
    std::shared_ptr<MapCoordinates> reduce(const Signatures& signatures, const QString& id, const JobControl* control = nullptr,
                                           int quantBits = 16) const;

private:
    void layoutForEvaluation();
    std::vector<float> evaluateKeys(const std::vector<std::uint64_t>& keys, const std::vector<std::uint8_t>& used, int quantBits,
                                    const JobControl* control) const;
    SomTopology::Kind m_kind;
    int m_n = 0, m_k = 0, m_outputs = 0, m_merged = 0;
    double m_shape = 0.0, m_looError = 0.0, m_rcond = 0.0, m_ridge = 0.0;
    std::vector<double> m_centres;  // k x n, case-major
    std::vector<double> m_lambda;   // k x outputs
    std::vector<double> m_attrWeights;
    std::vector<float> m_centresF;   // n x k, attribute-major (vectorised evaluation)
    std::vector<float> m_lambdaF;    // outputs x k
    std::vector<double> m_lambdaD;   // outputs x k, double
    std::vector<double> m_centresD;  // n x k, attribute-major, double
    std::vector<float> m_attrWeightsF;
};

// A trained map with what reducing a volume needs: the signature's attributes, weights and
// normalisation ranges. What the CLI's "som train" writes, "som reduce" reads and the designer
// keeps in sessions (so reopening does not retrain).
struct SomModel {
    SignatureParameters signature;
    std::vector<ValueRange> ranges;
    // The training volume's primary range, data units: rangesOver() restates the ranges for another
    // volume with it. Maps saved before it was kept have none, and read every volume with their
    // ranges as they are.
    std::optional<ValueRange> primaryRange;
    std::shared_ptr<SomMap> map;
    SomTrainingReport report;

    QJsonObject toJson() const;
    static std::optional<SomModel> fromJson(const QJsonObject& json, QString* error);
    // The normalisation ranges for `volume` (features::restateRanges).
    std::vector<ValueRange> rangesOver(const Volume& volume) const;
    // "som:<sha1>" of the map's weights and the signature: names the coordinates it produces.
    QString id(const QString& volumeChecksum) const;
};

// Writes the coordinates as a NRRD (3 x uint16 per voxel, raw, little-endian) with the volume's
// geometry, readable by teem, 3D Slicer and ITK. Returns false and sets *error on failure.
bool writeMapCoordinatesNrrd(const MapCoordinates& coordinates, const Volume& geometry, const QString& path, QString* error);

}  // namespace tfd::som
