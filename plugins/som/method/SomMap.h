#pragma once
// Self-organizing maps after Kohonen, as the thesis trains them (section 5.2): a 2D grid of cells
// or a spherical map (a subdivided icosahedron), each cell holding a weight vector in signature
// space. Online training: random initial weights in [0, 1]; each step draws a case, finds the
// best-matching unit (BMU) by weighted Euclidean distance and moves every cell towards the case by
// a = eta(t) * nf(td), td the topological distance (grid: Euclidean distance of the integer cell
// coordinates; sphere: edge count of the shortest path).
//
// Stage 1: nf1 = exp(-td^2 / (2 sigma^2)), eta from 0.3. Stage 2: nf2 = min(d, 1) * nf1, d the
// distance of the case to its BMU's weights, eta from 0.5, so rare signatures far from their BMU
// pull harder and large homogeneous regions stop dominating the map.
//
// The thesis lost its neighbourhood widths; our schedule (documented in docs/SOM.md):
//   stage 1: sigma shrinks exponentially from max(W, H) / 6 (grid; sphere: subdivisions / 2) to 0.5;
//   stage 2: sigma shrinks exponentially from 1.5 to 0.5;
//   both: eta(t) = eta0 * 0.02^(t / T), a slow exponential cooling so the map settles;
//   nf is cut at 2.5 sigma (where the Gaussian is 4.4 %), which bounds the work per step; on the
//   grid the cut is a square of side 2 * 2.5 sigma + 1 (the Gaussian is separable, so rows
//   vectorise). Cutting at 3 sigma costs 40 % more time for no better QE on our benchmarks.

#include "tfd/JobRunner.h"

#include <QJsonObject>
#include <QVector3D>

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

namespace tfd::som {

class SomTopology {
public:
    enum class Kind { Grid, Sphere };
    static std::shared_ptr<const SomTopology> grid(int width, int height);
    // 10 f^2 + 2 nodes, f = subdivisions per icosahedron edge (>= 1).
    static std::shared_ptr<const SomTopology> sphere(int subdivisions);
    // "grid:32x32" or "sphere:10"; nullptr for anything else.
    static std::shared_ptr<const SomTopology> parse(const QString& text);
    QString text() const;

    Kind kind() const { return m_kind; }
    int cellCount() const { return m_cells; }
    int width() const { return m_width; }
    int height() const { return m_height; }
    int subdivisions() const { return m_subdivisions; }
    // The map coordinates of a cell: grid (x, y, 0) in [0, 1]^2; sphere a unit vector.
    const QVector3D& position(int cell) const { return m_positions[std::size_t(cell)]; }
    // Squared topological distance between two cells.
    int distanceSquared(int a, int b) const { return m_td2[std::size_t(a) * std::size_t(m_cells) + std::size_t(b)]; }
    // Squared topological distances from `cell` to every cell, by cell index.
    const std::uint16_t* distancesFrom(int cell) const { return m_td2.data() + std::size_t(cell) * std::size_t(m_cells); }
    // Sphere: the triangles of the subdivided icosahedron (cell indices), for interpolation.
    const std::vector<std::array<int, 3>>& triangles() const { return m_triangles; }
    // Cells in order of increasing distance from `cell`, and their squared distances.
    const int* neighboursByDistance(int cell) const { return m_order.data() + std::size_t(cell) * std::size_t(m_cells); }
    // Largest squared topological distance on the map.
    int maxDistanceSquared() const { return m_maxTd2; }

private:
    SomTopology() = default;
    void finish();  // sorts neighbour orders once m_td2 is filled

    Kind m_kind = Kind::Grid;
    int m_cells = 0, m_width = 0, m_height = 0, m_subdivisions = 0, m_maxTd2 = 0;
    std::vector<QVector3D> m_positions;
    std::vector<std::uint16_t> m_td2;
    std::vector<int> m_order;
    std::vector<std::array<int, 3>> m_triangles;
};

struct SomTrainingParameters {
    long long steps1 = 3'000'000;
    long long steps2 = 4'500'000;  // the thesis: 5,250,000 for the sphere (see defaultsFor)
    double eta1 = 0.3, eta2 = 0.5;
    double sigma1Start = 0.0;  // 0: max(W, H) / 6 (grid), subdivisions / 2 (sphere)
    double sigma1End = 0.5;
    double sigma2Start = 1.5, sigma2End = 0.5;
    double etaCooling = 0.02;  // eta ends at eta0 * etaCooling
    double cutoffSigmas = 2.5;
    std::uint64_t seed = 1;
    static SomTrainingParameters defaultsFor(const SomTopology& topology);
};

struct SomQuality {
    double quantizationError = 0.0;  // mean weighted distance of a case to its BMU's weights
    double topographicError = 0.0;   // fraction of cases whose two best units are not neighbours
};

struct SomTrainingReport {
    SomQuality afterStage1, afterStage2;
    double seconds1 = 0.0, seconds2 = 0.0;
    std::vector<double> qeCurve;  // QE at every tenth of stage 1, then of stage 2
};

class SomMap {
public:
    // Random weights in [0, 1] from the seed.
    SomMap(std::shared_ptr<const SomTopology> topology, std::vector<float> attributeWeights, std::uint64_t seed);

    const SomTopology& topology() const { return *m_topology; }
    std::shared_ptr<const SomTopology> topologyShared() const { return m_topology; }
    int dimension() const { return m_n; }
    const std::vector<float>& attributeWeights() const { return m_attrWeights; }
    float weight(int cell, int attribute) const { return m_w[std::size_t(attribute) * std::size_t(m_cells) + std::size_t(cell)]; }
    std::vector<float> cellWeights(int cell) const;
    void setCellWeights(int cell, const float* values);

    // The best-matching unit of a case and the squared weighted distance to it.
    int bestMatch(const float* signature, float* distanceSquared = nullptr) const;
    SomQuality quality(const float* cases, std::size_t caseCount, std::size_t maxCases = 20000) const;

    // One stage of online training on `cases` (case-major, dimension() floats each), cases drawn
    // at random. Stage 2 uses the distance-weighted neighbourhood. Progress goes to `control`,
    // which may cancel (JobCancelled).
    void trainStage(int stage, const float* cases, std::size_t caseCount, const SomTrainingParameters& params, JobControl* control = nullptr,
                    double progressFrom = 0.0, double progressTo = 1.0, std::vector<double>* qeCurve = nullptr);
    // Both stages, with quality after each.
    SomTrainingReport train(const float* cases, std::size_t caseCount, const SomTrainingParameters& params, JobControl* control = nullptr);

    QJsonObject toJson() const;
    static std::optional<SomMap> fromJson(const QJsonObject& json, QString* error);

private:
    void updateNorm(int cell);
    void updateGridSquare(int bmu, const float* x, float rate, const std::vector<float>& kernel, int radius);

    std::shared_ptr<const SomTopology> m_topology;
    int m_n = 0, m_cells = 0;
    std::vector<float> m_attrWeights;
    std::vector<float> m_w;     // attribute-major: m_w[a * cells + cell]
    std::vector<float> m_norm;  // sum_a w_a W_a^2 per cell, for the expanded distance
};

}  // namespace tfd::som
