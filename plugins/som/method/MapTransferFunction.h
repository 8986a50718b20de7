#pragma once
// The SOM designer's TF kind ("som-map"): colour and opacity over the map, not over data values
// (thesis, section 5.4). A grid map's TF is an R x R RGBA image over map coordinates [0, 1]^2; a
// spherical map's is a cube map (6 faces of R x R, laid out and addressed exactly as OpenGL's
// cube-map textures, so the CPU and GL renderers look up the same texel). Voxels find their place
// on the map through a MapCoordinates volume that the TF names by id.
//
// The user designs it with Gaussians: opacity k * exp(-d^2 / (2 sigma^2)) around a centre on the
// map (d the Euclidean distance on the grid, the great-circle angle on the sphere), committed by
//   a_new = 1 - (1 - a_cur)(1 - a_gauss), colour = opacity-weighted mean of the two colours.

#include "SomMap.h"
#include "tfd/TransferFunction.h"

#include <QColor>
#include <QVector3D>

#include <array>
#include <cstdint>

namespace tfd::som {

struct MapGaussian {
    QVector3D centre{0.5f, 0.5f, 0.f};  // grid: (x, y, 0) in [0, 1]^2; sphere: a unit vector
    float sigma = 0.08f;                // grid: map units; sphere: radians
    float k = 0.5f;                     // peak opacity, [0, 1]
};

// ColourMap: a colour map (ColourMaps.h) over the first (red) signature element, so a Gaussian
// on soft tissue and one on bone differ as they would in a 1D TF with that map.
enum class MapColourSource { Constant, MapCoordinates, WeightElements, ColourMap };

struct MapColouring {
    MapColourSource source = MapColourSource::Constant;
    QColor colour{230, 200, 160};
    std::array<int, 3> elements{0, 1, 2};           // weight-vector elements feeding R, G, B (-1: none)
    QString colourMap = QStringLiteral("viridis");  // for MapColourSource::ColourMap
};

// Registers the kind's factory (the SOM plugin does in initialize(); tests do themselves).
void registerMapKind();

class MapTransferFunction final : public TransferFunction {
    Q_DECLARE_TR_FUNCTIONS(tfd::som::MapTransferFunction)

public:
    static QString kindName() { return QStringLiteral("som-map"); }
    static constexpr int kDefaultGridResolution = 128;
    static constexpr int kDefaultSphereResolution = 64;

    static int defaultResolution(SomTopology::Kind kind) {
        return kind == SomTopology::Kind::Grid ? kDefaultGridResolution : kDefaultSphereResolution;
    }

    // A fully transparent TF.
    MapTransferFunction(SomTopology::Kind kind, QString coordinatesId, int resolution = 0);

    QString kind() const override { return kindName(); }
    std::unique_ptr<TransferFunction> clone() const override;
    QJsonObject toJson() const override;
    bool equals(const TransferFunction& other) const override;
    // A CoordinateLookup through the voxels' map coordinates, which the document's derived data
    // holds under MapCoordinates::derivedKey(coordinatesId()); a refusal until they are there.
    Classification classify(const ClassifyContext& context) const override;
    static std::unique_ptr<MapTransferFunction> fromJsonMap(const QJsonObject& json, QString* error);

    SomTopology::Kind mapKind() const { return m_kind; }
    int resolution() const { return m_res; }
    const QString& coordinatesId() const { return m_coordinatesId; }
    void setCoordinatesId(const QString& id) { m_coordinatesId = id; }
    // Grid: R*R texels, row-major (y rows); sphere: 6 faces of R*R in GL face order (+X, -X, +Y, -Y, +Z, -Z).
    int texelCount() const { return int(m_texels.size()); }
    const Rgba& texel(int i) const { return m_texels[std::size_t(i)]; }
    Rgba& texel(int i) { return m_texels[std::size_t(i)]; }
    const std::vector<Rgba>& texels() const { return m_texels; }
    // Where a texel's centre lies on the map (grid (x, y, 0); sphere a unit vector).
    QVector3D texelPosition(int i) const;

    // Bilinear lookup at map coordinates (grid x, y in [0, 1]; sphere any non-zero vector).
    Rgba lookup(const QVector3D& coordinates) const;

    // A copy with the Gaussian committed. The weight-element colour source needs the map.
    MapTransferFunction withGaussian(const MapGaussian& gaussian, const MapColouring& colouring, const SomMap* map) const;

    static float gaussianOpacity(SomTopology::Kind kind, const MapGaussian& g, const QVector3D& p);
    static Rgba compose(const Rgba& current, const Rgba& added);
    // The map view's blending of opacity over the checkerboard: log(1 + 200 a) / log(201).
    static float blendedAlpha(float a);
    // The colour of a source at a map position (weight elements interpolated from nearby cells).
    static Rgba sourceColour(const MapColouring& colouring, SomTopology::Kind kind, const QVector3D& p, const SomMap* map);

private:
    SomTopology::Kind m_kind;
    int m_res;
    QString m_coordinatesId;
    std::vector<Rgba> m_texels;
};

// The weight vector of a map interpolated at a map position: bilinear between grid cells; on the
// sphere, inverse-distance weighting of the three nearest nodes.
std::vector<float> interpolateMapWeights(const SomMap& map, const QVector3D& p);

}  // namespace tfd::som
