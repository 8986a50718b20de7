#include "SomMap.h"

#include "SomKernels.h"

#include "tfd/Parallel.h"

#include <QCoreApplication>
#include <QJsonArray>
#include <QRegularExpression>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <numeric>
#include <random>
#include <set>
#include <tuple>

namespace tfd::som {

namespace {

// Explicit vector lanes (SomKernels.h), so the kernels vectorise without relying on the
// auto-vectoriser.
using kernels::Float16;
using kernels::Float8;
using kernels::Int16;
using kernels::Int8;
using kernels::withAttributeCount;
// Room for one block of eight past the last cell of the weight and norm arrays (updateSquareImpl).
constexpr std::size_t kSpill = 8;

// The best-matching unit by the expanded distance norm_j - 2 sum_a w_a x_a W_aj (the case's own
// norm is the same for every cell): coeff[a] = -2 w_a x_a. Two running minima over interleaved
// blocks of sixteen cells: with one, every compare-and-select waits for the one before it, and
// that chain, not the arithmetic, set the pace. N > 0 fixes the attribute count at compile time
// (the common small signatures keep their coefficients in registers); N == 0 reads it from n.
// Ties go to the lowest index, as a plain scan would choose.
template <int N>
[[gnu::always_inline]] inline int argminExpandedImpl(const float* norm, const float* w, int cells, int n, const float* coeff) {
    const int dims = N > 0 ? N : n;
    // Each minimum keeps the block start where it was found (one register, not a lane index per
    // accumulator, which spilled); the cell is that start + 16 k + lane. Sixteen lanes: one
    // AVX-512 register, two AVX2 ones, four SSE ones.
    constexpr int kAcc = 2, kLanes = 16, kBlock = kAcc * kLanes;
    Float16 best[kAcc];
    Int16 bestStart[kAcc];
    for (int k = 0; k < kAcc; ++k)
        for (int l = 0; l < kLanes; ++l) {
            best[k][l] = std::numeric_limits<float>::max();
            bestStart[k][l] = 0;
        }
    Int16 start = {};
    const Int16 step = start + kBlock;
    Float16 c[N > 0 ? N : 1];
    if constexpr (N > 0)
        for (int a = 0; a < N; ++a) c[a] = coeff[a] - Float16{};
    int j = 0;
    for (; j + kBlock <= cells; j += kBlock) {
        for (int k = 0; k < kAcc; ++k) {
            Float16 acc, wa;
            std::memcpy(&acc, norm + j + kLanes * k, sizeof acc);
            for (int a = 0; a < dims; ++a) {
                std::memcpy(&wa, w + std::size_t(a) * std::size_t(cells) + std::size_t(j + kLanes * k), sizeof wa);
                if constexpr (N > 0)
                    acc += c[a] * wa;
                else
                    acc += coeff[a] * wa;
            }
            const Int16 lower = acc < best[k];
            best[k] = lower ? acc : best[k];
            bestStart[k] = lower ? start : bestStart[k];
        }
        start += step;
    }
    float b = std::numeric_limits<float>::max();
    int bi = 0;
    for (int k = 0; k < kAcc; ++k)
        for (int l = 0; l < kLanes; ++l)
            if (const int cell = bestStart[k][l] + kLanes * k + l; best[k][l] < b || (best[k][l] == b && cell < bi)) {
                b = best[k][l];
                bi = cell;
            }
    for (; j < cells; ++j) {
        float acc = norm[j];
        for (int a = 0; a < dims; ++a) acc += coeff[a] * w[std::size_t(a) * std::size_t(cells) + std::size_t(j)];
        if (acc < b) {
            b = acc;
            bi = j;
        }
    }
    return bi;
}

TFD_WIDE512 int argminExpanded(const float* norm, const float* w, int cells, int n, const float* coeff) {
    return withAttributeCount(
        n, [&](auto dims) __attribute__((always_inline)) { return argminExpandedImpl<decltype(dims)::value>(norm, w, cells, n, coeff); });
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Topology

std::shared_ptr<const SomTopology> SomTopology::grid(int width, int height) {
    if (width < 2 || height < 2 || width * height > 4096) return nullptr;
    std::shared_ptr<SomTopology> t(new SomTopology);
    t->m_kind = Kind::Grid;
    t->m_width = width;
    t->m_height = height;
    t->m_cells = width * height;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) t->m_positions.emplace_back(float(x) / float(width - 1), float(y) / float(height - 1), 0.f);
    t->m_td2.resize(std::size_t(t->m_cells) * std::size_t(t->m_cells));
    for (int a = 0; a < t->m_cells; ++a)
        for (int b = 0; b < t->m_cells; ++b) {
            const int dx = a % width - b % width, dy = a / width - b / width;
            t->m_td2[std::size_t(a) * std::size_t(t->m_cells) + std::size_t(b)] = std::uint16_t(dx * dx + dy * dy);
        }
    t->finish();
    return t;
}

std::shared_ptr<const SomTopology> SomTopology::sphere(int f) {
    if (f < 1 || f > 40) return nullptr;
    // The icosahedron: 12 vertices (0, +-1, +-phi) and cyclic permutations; faces are the triples
    // of mutually adjacent vertices (edge length 2).
    const double phi = (1.0 + std::sqrt(5.0)) / 2.0;
    std::vector<QVector3D> ico;
    for (int s1 : {-1, 1})
        for (int s2 : {-1, 1}) {
            ico.emplace_back(0.f, float(s1), float(s2 * phi));
            ico.emplace_back(float(s1), float(s2 * phi), 0.f);
            ico.emplace_back(float(s2 * phi), 0.f, float(s1));
        }
    auto adjacent = [&](int i, int j) { return std::abs((ico[std::size_t(i)] - ico[std::size_t(j)]).length() - 2.f) < 1e-3f; };
    std::vector<std::array<int, 3>> faces;
    for (int i = 0; i < 12; ++i)
        for (int j = i + 1; j < 12; ++j)
            for (int k = j + 1; k < 12; ++k)
                if (adjacent(i, j) && adjacent(j, k) && adjacent(i, k)) faces.push_back({i, j, k});

    std::shared_ptr<SomTopology> t(new SomTopology);
    t->m_kind = Kind::Sphere;
    t->m_subdivisions = f;
    std::map<std::tuple<long, long, long>, int> ids;
    auto node = [&](const QVector3D& p) {
        const QVector3D u = p.normalized();
        const auto key = std::make_tuple(std::lround(u.x() * 1e5), std::lround(u.y() * 1e5), std::lround(u.z() * 1e5));
        auto it = ids.find(key);
        if (it != ids.end()) return it->second;
        const int id = int(t->m_positions.size());
        t->m_positions.push_back(u);
        ids.emplace(key, id);
        return id;
    };
    std::set<std::pair<int, int>> edges;
    auto edge = [&](int a, int b) { edges.emplace(std::min(a, b), std::max(a, b)); };
    for (const auto& face : faces) {
        const QVector3D A = ico[std::size_t(face[0])], B = ico[std::size_t(face[1])], C = ico[std::size_t(face[2])];
        std::vector<int> grid;  // (i, j) with i + j <= f, row-major by i
        auto at = [&](int i, int j) { return grid[std::size_t(i * (f + 1) + j)]; };
        grid.assign(std::size_t((f + 1) * (f + 1)), -1);
        for (int i = 0; i <= f; ++i)
            for (int j = 0; i + j <= f; ++j)
                grid[std::size_t(i * (f + 1) + j)] = node(A + (B - A) * (float(i) / float(f)) + (C - A) * (float(j) / float(f)));
        for (int i = 0; i <= f; ++i)
            for (int j = 0; i + j <= f; ++j) {
                if (i + j < f) {
                    edge(at(i, j), at(i + 1, j));
                    edge(at(i, j), at(i, j + 1));
                    edge(at(i + 1, j), at(i, j + 1));
                    t->m_triangles.push_back({at(i, j), at(i + 1, j), at(i, j + 1)});
                }
                if (i + j < f - 1) t->m_triangles.push_back({at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)});
            }
    }
    t->m_cells = int(t->m_positions.size());
    std::vector<std::vector<int>> adj(std::size_t(t->m_cells));
    for (const auto& [a, b] : edges) {
        adj[std::size_t(a)].push_back(b);
        adj[std::size_t(b)].push_back(a);
    }
    // Edge counts of shortest paths: a breadth-first search from every node.
    t->m_td2.assign(std::size_t(t->m_cells) * std::size_t(t->m_cells), 0);
    std::vector<int> hops(static_cast<std::size_t>(t->m_cells)), queue;
    for (int s = 0; s < t->m_cells; ++s) {
        std::fill(hops.begin(), hops.end(), -1);
        hops[std::size_t(s)] = 0;
        queue.assign(1, s);
        for (std::size_t h = 0; h < queue.size(); ++h)
            for (int nb : adj[std::size_t(queue[h])])
                if (hops[std::size_t(nb)] < 0) {
                    hops[std::size_t(nb)] = hops[std::size_t(queue[h])] + 1;
                    queue.push_back(nb);
                }
        for (int b = 0; b < t->m_cells; ++b)
            t->m_td2[std::size_t(s) * std::size_t(t->m_cells) + std::size_t(b)] = std::uint16_t(hops[std::size_t(b)] * hops[std::size_t(b)]);
    }
    t->finish();
    return t;
}

void SomTopology::finish() {
    const std::size_t n = std::size_t(m_cells);
    m_order.resize(n * n);
    m_maxTd2 = 0;
    for (std::size_t a = 0; a < n; ++a) {
        int* row = m_order.data() + a * n;
        std::iota(row, row + n, 0);
        const std::uint16_t* d = m_td2.data() + a * n;
        std::stable_sort(row, row + n, [d](int x, int y) { return d[x] < d[y]; });
        m_maxTd2 = std::max(m_maxTd2, int(d[row[n - 1]]));
    }
}

std::shared_ptr<const SomTopology> SomTopology::parse(const QString& text) {
    static const QRegularExpression gridRe(QStringLiteral("^grid:(\\d+)x(\\d+)$"));
    static const QRegularExpression sphereRe(QStringLiteral("^sphere:(\\d+)$"));
    const QString s = text.trimmed().toLower();
    if (auto m = gridRe.match(s); m.hasMatch()) return grid(m.captured(1).toInt(), m.captured(2).toInt());
    if (auto m = sphereRe.match(s); m.hasMatch()) return sphere(m.captured(1).toInt());
    return nullptr;
}

QString SomTopology::text() const {
    return m_kind == Kind::Grid ? QStringLiteral("grid:%1x%2").arg(m_width).arg(m_height) : QStringLiteral("sphere:%1").arg(m_subdivisions);
}

SomTrainingParameters SomTrainingParameters::defaultsFor(const SomTopology& topology) {
    SomTrainingParameters p;
    if (topology.kind() == SomTopology::Kind::Sphere) p.steps2 = 5'250'000;
    return p;
}

// ---------------------------------------------------------------------------------------------
// Map and training

SomMap::SomMap(std::shared_ptr<const SomTopology> topology, std::vector<float> attributeWeights, std::uint64_t seed)
    : m_topology(std::move(topology)),
      m_n(int(attributeWeights.size())),
      m_cells(m_topology->cellCount()),
      m_attrWeights(std::move(attributeWeights)) {
    if (m_n < 1 || m_n > 64)
        throw std::invalid_argument(QCoreApplication::translate("tfd::som", "A map needs 1 to 64 attributes, not %1.").arg(m_n).toStdString());
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<float> unit(0.f, 1.f);
    m_w.resize(std::size_t(m_n) * std::size_t(m_cells) + kSpill);
    for (int c = 0; c < m_cells; ++c)
        for (int a = 0; a < m_n; ++a) m_w[std::size_t(a) * std::size_t(m_cells) + std::size_t(c)] = unit(rng);
    m_norm.resize(std::size_t(m_cells) + kSpill);
    for (int c = 0; c < m_cells; ++c) updateNorm(c);
}

namespace {

// The grid update over the square [x0, x1) x [y0, y1) around the BMU (bx, by): each cell moves
// towards the case by rate * kernel[|y - by|] * kernel[|x - bx|], and its norm is refreshed.
// Rows go in whole blocks of eight cells from x0; lanes past x1 get a rate of exactly zero, so
// they store back the weights they read (w + 0 * (x - w) == w) and recompute the norm those
// weights already have. That spill (into the next row, or past the last cell: the arrays are
// padded) is what lets every block be one full vector operation: rows here are 3 to 27 cells, and
// a scalar tail per row and attribute cost more than the vector body.
template <int N>
[[gnu::always_inline]] inline void updateSquareImpl(float* w, float* norm, std::size_t cells, const float* attrWeights, int n, int width, int bx,
                                                    int by, int x0, int x1, int y0, int y1, const float* x, float rate, const float* kernel) {
    const int dims = N > 0 ? N : n;
    constexpr int kMaxDims = N > 0 ? N : 64;
    Float8 xa[kMaxDims], wa[kMaxDims];
    for (int a = 0; a < dims; ++a) {
        xa[a] = x[a] - Float8{};
        wa[a] = attrWeights[a] - Float8{};
    }
    for (int gs = x0; gs < x1; gs += 64) {
        const int ge = std::min(x1, gs + 64);
        const int blocks = (ge - gs + 7) / 8;
        Float8 kx[8];
        for (int c = 0; c < blocks; ++c)
            for (int l = 0; l < 8; ++l) {
                const int cx = gs + 8 * c + l;
                kx[c][l] = cx < ge ? kernel[std::abs(cx - bx)] : 0.f;
            }
        for (int y = y0; y < y1; ++y) {
            const float ry = rate * kernel[std::abs(y - by)];
            const std::size_t rowStart = std::size_t(y) * std::size_t(width) + std::size_t(gs);
            for (int c = 0; c < blocks; ++c) {
                const Float8 alpha = kx[c] * ry;
                Float8 nrm = {};
                for (int a = 0; a < dims; ++a) {
                    float* p = w + std::size_t(a) * cells + rowStart + std::size_t(8 * c);
                    Float8 v;
                    std::memcpy(&v, p, sizeof v);
                    v += alpha * (xa[a] - v);
                    std::memcpy(p, &v, sizeof v);
                    nrm += wa[a] * v * v;
                }
                std::memcpy(norm + rowStart + std::size_t(8 * c), &nrm, sizeof nrm);
            }
        }
    }
}

TFD_WIDE void updateSquare(float* w, float* norm, std::size_t cells, const float* attrWeights, int n, int width, int bx, int by, int x0, int x1,
                           int y0, int y1, const float* x, float rate, const float* kernel) {
    withAttributeCount(
        n, [&](auto dims) __attribute__((always_inline)) {
            updateSquareImpl<decltype(dims)::value>(w, norm, cells, attrWeights, n, width, bx, by, x0, x1, y0, y1, x, rate, kernel);
        });
}

// The sphere's update: the cells in order of distance from the BMU up to the cut-off, each moved
// by rate * lut[d^2]. The attribute count fixed at compile time for small signatures (the generic
// loop over attributes cost more than the arithmetic); the same operations in the same order.
template <int N>
[[gnu::always_inline]] inline void updateNeighboursImpl(float* w, float* norm, std::size_t cells, const float* attrWeights, int n, const int* order,
                                                        const std::uint16_t* td2, int cutoff2, const float* lut, const float* x, float rate) {
    const int dims = N > 0 ? N : n;
    for (std::size_t k = 0; k < cells; ++k) {
        const std::size_t cell = std::size_t(order[k]);
        const int d2 = td2[cell];
        if (d2 > cutoff2) break;
        const float alpha = rate * lut[d2];
        float nrm = 0.f;
        for (int a = 0; a < dims; ++a) {
            float& v = w[std::size_t(a) * cells + cell];
            v += alpha * (x[a] - v);
            nrm += attrWeights[a] * v * v;
        }
        norm[cell] = nrm;
    }
}

TFD_WIDE void updateNeighbours(float* w, float* norm, std::size_t cells, const float* attrWeights, int n, const int* order, const std::uint16_t* td2,
                               int cutoff2, const float* lut, const float* x, float rate) {
    withAttributeCount(
        n, [&](auto dims) __attribute__((always_inline)) {
            updateNeighboursImpl<decltype(dims)::value>(w, norm, cells, attrWeights, n, order, td2, cutoff2, lut, x, rate);
        });
}

}  // namespace

void SomMap::updateGridSquare(int bmu, const float* x, float rate, const std::vector<float>& kernel, int radius) {
    const int width = m_topology->width(), height = m_topology->height();
    const int bx = bmu % width, by = bmu / width;
    const int x0 = std::max(0, bx - radius), x1 = std::min(width, bx + radius + 1);
    const int y0 = std::max(0, by - radius), y1 = std::min(height, by + radius + 1);
    updateSquare(m_w.data(), m_norm.data(), std::size_t(m_cells), m_attrWeights.data(), m_n, width, bx, by, x0, x1, y0, y1, x, rate, kernel.data());
}

void SomMap::updateNorm(int cell) {
    float s = 0.f;
    for (int a = 0; a < m_n; ++a) {
        const float w = m_w[std::size_t(a) * std::size_t(m_cells) + std::size_t(cell)];
        s += m_attrWeights[std::size_t(a)] * w * w;
    }
    m_norm[std::size_t(cell)] = s;
}

std::vector<float> SomMap::cellWeights(int cell) const {
    std::vector<float> out(static_cast<std::size_t>(m_n));
    for (int a = 0; a < m_n; ++a) out[std::size_t(a)] = weight(cell, a);
    return out;
}

void SomMap::setCellWeights(int cell, const float* values) {
    for (int a = 0; a < m_n; ++a) m_w[std::size_t(a) * std::size_t(m_cells) + std::size_t(cell)] = values[a];
    updateNorm(cell);
}

int SomMap::bestMatch(const float* x, float* distanceSquared) const {
    float coeff[64] = {};  // the constructor caps attributes at 64
    for (int a = 0; a < m_n && a < 64; ++a) coeff[a] = -2.f * m_attrWeights[std::size_t(a)] * x[a];
    const int best = argminExpanded(m_norm.data(), m_w.data(), m_cells, std::min(m_n, 64), coeff);
    if (distanceSquared) {
        float d = 0.f;
        for (int a = 0; a < m_n; ++a) {
            const float diff = x[a] - weight(best, a);
            d += m_attrWeights[std::size_t(a)] * diff * diff;
        }
        *distanceSquared = d;
    }
    return best;
}

namespace {

// The two best cells of one case by exact weighted distance (not the expanded form: this is the
// measurement), eight cells at a time: per lane the best and second best, merged at the end.
TFD_WIDE void twoBest(const float* w, std::size_t cells, const float* attrWeights, int n, const float* x, float* d1, int* i1, int* i2) {
    Float8 b1, b2;
    Int8 j1 = {}, j2 = {};
    for (int l = 0; l < 8; ++l) b1[l] = b2[l] = std::numeric_limits<float>::max();
    Int8 index = {0, 1, 2, 3, 4, 5, 6, 7};
    const Int8 eight = {8, 8, 8, 8, 8, 8, 8, 8};
    std::size_t j = 0;
    for (; j + 8 <= cells; j += 8, index += eight) {
        Float8 d = {};
        for (int a = 0; a < n; ++a) {
            Float8 wa;
            std::memcpy(&wa, w + std::size_t(a) * cells + j, sizeof wa);
            const Float8 diff = x[a] - wa;
            d += attrWeights[a] * diff * diff;
        }
        const Int8 lt1 = d < b1, lt2 = d < b2;
        b2 = lt1 ? b1 : (lt2 ? d : b2);
        j2 = lt1 ? j1 : (lt2 ? index : j2);
        b1 = lt1 ? d : b1;
        j1 = lt1 ? index : j1;
    }
    float best = std::numeric_limits<float>::max(), second = best;
    int bi = 0, si = 0;
    auto offer = [&](float d, int i) {
        if (d < best || (d == best && i < bi)) {
            second = best;
            si = bi;
            best = d;
            bi = i;
        } else if (d < second || (d == second && i < si)) {
            second = d;
            si = i;
        }
    };
    for (int l = 0; l < 8; ++l) {
        if (b1[l] < std::numeric_limits<float>::max()) offer(b1[l], j1[l]);
        if (b2[l] < std::numeric_limits<float>::max()) offer(b2[l], j2[l]);
    }
    for (; j < cells; ++j) {
        float d = 0.f;
        for (int a = 0; a < n; ++a) {
            const float diff = x[a] - w[std::size_t(a) * cells + j];
            d += attrWeights[a] * diff * diff;
        }
        offer(d, int(j));
    }
    *d1 = best;
    *i1 = bi;
    *i2 = si;
}

}  // namespace

SomQuality SomMap::quality(const float* cases, std::size_t caseCount, std::size_t maxCases) const {
    SomQuality q;
    if (caseCount == 0) return q;
    const std::size_t stride = std::max<std::size_t>(1, caseCount / std::max<std::size_t>(1, maxCases));
    const std::size_t count = (caseCount + stride - 1) / stride;
    const int adjacentTd2 = m_topology->kind() == SomTopology::Kind::Grid ? 2 : 1;
    // Read-only over the map, so the cases split over the cores; each part sums on its own.
    const int threads = count >= 4096 ? detail::threadCount() : 1;
    std::vector<double> qe(std::size_t(threads), 0.0);
    std::vector<std::size_t> topoErrors(std::size_t(threads), 0);
    detail::parallelFor(threads, threads, [&](int t0, int t1) {
        for (int t = t0; t < t1; ++t)
            for (std::size_t k = count * std::size_t(t) / std::size_t(threads); k < count * std::size_t(t + 1) / std::size_t(threads); ++k) {
                float d1 = 0.f;
                int i1 = 0, i2 = 0;
                twoBest(m_w.data(), std::size_t(m_cells), m_attrWeights.data(), m_n, cases + k * stride * std::size_t(m_n), &d1, &i1, &i2);
                qe[std::size_t(t)] += std::sqrt(double(d1));
                if (m_topology->distanceSquared(i1, i2) > adjacentTd2) ++topoErrors[std::size_t(t)];
            }
    });
    double qeSum = 0.0;
    std::size_t errors = 0;
    for (int t = 0; t < threads; ++t) {
        qeSum += qe[std::size_t(t)];
        errors += topoErrors[std::size_t(t)];
    }
    q.quantizationError = qeSum / double(count);
    q.topographicError = double(errors) / double(count);
    return q;
}

void SomMap::trainStage(int stage, const float* cases, std::size_t caseCount, const SomTrainingParameters& p, JobControl* control,
                        double progressFrom, double progressTo, std::vector<double>* qeCurve) {
    if (caseCount == 0)
        throw std::runtime_error(QCoreApplication::translate("tfd::som", "There are no training cases (is everything background?).").toStdString());
    const long long steps = stage == 1 ? p.steps1 : p.steps2;
    if (steps <= 0) return;
    const SomTopology& topo = *m_topology;
    const double defaultSigma = topo.kind() == SomTopology::Kind::Grid ? std::max(topo.width(), topo.height()) / 6.0 : topo.subdivisions() / 2.0;
    const double s0 = stage == 1 ? (p.sigma1Start > 0 ? p.sigma1Start : std::max(1.0, defaultSigma)) : p.sigma2Start;
    const double s1 = stage == 1 ? p.sigma1End : p.sigma2End;
    const double eta0 = stage == 1 ? p.eta1 : p.eta2;
    std::mt19937_64 rng(p.seed * 2654435761u + std::uint64_t(stage));
    const int maxTd2 = topo.maxDistanceSquared();
    std::vector<float> lut(std::size_t(maxTd2) + 1);
    std::vector<float> coeff(static_cast<std::size_t>(m_n));
    const std::size_t n = std::size_t(m_n);
    int cutoff2 = 0;
    const int maxSide = std::max(topo.width(), topo.height());
    std::vector<float> gaussian1d(static_cast<std::size_t>(std::max(1, maxSide)));
    int radius = 0;
    float eta = float(eta0);
    constexpr long long kBlock = 1024;  // steps between schedule updates (sigma, eta, progress)
    const long long curvePoint = std::max(1LL, steps / 10);
    auto drawCase = [&] { return std::min(std::size_t(double(rng() >> 11) * 0x1.0p-53 * double(caseCount)), caseCount - 1); };
    std::size_t nextCase = drawCase();
    for (long long t = 0; t < steps; ++t) {
        if (t % kBlock == 0) {
            const double f = double(t) / double(steps);
            const double sigma = s0 * std::pow(s1 / s0, f);
            eta = float(eta0 * std::pow(p.etaCooling, f));
            // The grid's separable kernel per axis, or the sphere's kernel per squared edge count.
            if (topo.kind() == SomTopology::Kind::Grid) {
                radius = std::min(maxSide - 1, int(std::floor(p.cutoffSigmas * sigma)));
                for (int d = 0; d <= radius; ++d) gaussian1d[std::size_t(d)] = float(std::exp(-double(d * d) / (2.0 * sigma * sigma)));
            } else {
                cutoff2 = std::min(maxTd2, int(std::floor(p.cutoffSigmas * p.cutoffSigmas * sigma * sigma)));
                for (int d2 = 0; d2 <= cutoff2; ++d2) lut[std::size_t(d2)] = float(std::exp(-double(d2) / (2.0 * sigma * sigma)));
            }
            if (control && t % (kBlock * 16) == 0) {
                control->throwIfCancelled();
                control->setProgress(progressFrom + (progressTo - progressFrom) * f);
            }
        }
        if (qeCurve && t % curvePoint == 0) qeCurve->push_back(quality(cases, caseCount, 2000).quantizationError);
        // Cases are drawn one step ahead and prefetched: a random case out of a million is a cache
        // miss, and waiting for it was a sixth of the step. The draws are the same as before.
        const float* x = cases + nextCase * n;
        nextCase = drawCase();
        __builtin_prefetch(cases + nextCase * n);
        for (std::size_t a = 0; a < n; ++a) coeff[a] = -2.f * m_attrWeights[a] * x[a];
        const int bmu = argminExpanded(m_norm.data(), m_w.data(), m_cells, m_n, coeff.data());
        float rate = eta;
        if (stage == 2) {
            float d2 = 0.f;
            for (std::size_t a = 0; a < n; ++a) {
                const float diff = x[a] - m_w[a * std::size_t(m_cells) + std::size_t(bmu)];
                d2 += m_attrWeights[a] * diff * diff;
            }
            rate *= std::min(std::sqrt(d2), 1.f);
        }
        if (topo.kind() == SomTopology::Kind::Grid) {
            // The Gaussian is separable, so the grid updates a square of rows with a 1D kernel
            // per axis: contiguous, vectorised rows instead of a walk over a neighbour list.
            updateGridSquare(bmu, x, rate, gaussian1d, radius);
            continue;
        }
        updateNeighbours(m_w.data(), m_norm.data(), std::size_t(m_cells), m_attrWeights.data(), m_n, topo.neighboursByDistance(bmu),
                         topo.distancesFrom(bmu), cutoff2, lut.data(), x, rate);
    }
    if (qeCurve) qeCurve->push_back(quality(cases, caseCount, 2000).quantizationError);
    if (control) control->setProgress(progressTo);
}

SomTrainingReport SomMap::train(const float* cases, std::size_t caseCount, const SomTrainingParameters& p, JobControl* control) {
    using Clock = std::chrono::steady_clock;
    SomTrainingReport r;
    const double total = double(std::max(1LL, p.steps1 + p.steps2));
    const double split = double(p.steps1) / total;
    auto t0 = Clock::now();
    trainStage(1, cases, caseCount, p, control, 0.0, split, &r.qeCurve);
    r.seconds1 = std::chrono::duration<double>(Clock::now() - t0).count();
    r.afterStage1 = quality(cases, caseCount);
    t0 = Clock::now();
    trainStage(2, cases, caseCount, p, control, split, 1.0, &r.qeCurve);
    r.seconds2 = std::chrono::duration<double>(Clock::now() - t0).count();
    r.afterStage2 = p.steps2 > 0 ? quality(cases, caseCount) : r.afterStage1;
    return r;
}

QJsonObject SomMap::toJson() const {
    QJsonArray weights, attrWeights;
    for (int c = 0; c < m_cells; ++c)
        for (int a = 0; a < m_n; ++a) weights.append(double(weight(c, a)));
    for (float w : m_attrWeights) attrWeights.append(double(w));
    return {{"topology", m_topology->text()}, {"dimension", m_n}, {"attributeWeights", attrWeights}, {"weights", weights}};
}

std::optional<SomMap> SomMap::fromJson(const QJsonObject& json, QString* error) {
    auto fail = [&](const QString& message) {
        if (error) *error = message;
        return std::nullopt;
    };
    auto topo = SomTopology::parse(json.value("topology").toString());
    if (!topo)
        return fail(
            QCoreApplication::translate("tfd::som", "The map's topology \"%1\" is not grid:WxH or sphere:F.").arg(json.value("topology").toString()));
    const int n = json.value("dimension").toInt();
    const QJsonArray aw = json.value("attributeWeights").toArray();
    const QJsonArray w = json.value("weights").toArray();
    if (n < 1 || n > 64 || aw.size() != n || w.size() != qsizetype(n) * topo->cellCount())
        return fail(QCoreApplication::translate("tfd::som", "The map holds %1 weights for %2 cells of dimension %3.")
                        .arg(w.size())
                        .arg(topo->cellCount())
                        .arg(n));
    std::vector<float> attr;
    for (const auto& v : aw) attr.push_back(float(v.toDouble()));
    SomMap map(topo, attr, 0);
    std::vector<float> cell(static_cast<std::size_t>(n));
    for (int c = 0; c < topo->cellCount(); ++c) {
        for (int a = 0; a < n; ++a) {
            const double v = w[qsizetype(c) * n + a].toDouble(std::nan(""));
            if (!std::isfinite(v))
                return fail(QCoreApplication::translate("tfd::som", "The map's weight %1 of cell %2 is not a number.").arg(a).arg(c));
            cell[std::size_t(a)] = float(v);
        }
        map.setCellWeights(c, cell.data());
    }
    return map;
}

}  // namespace tfd::som
