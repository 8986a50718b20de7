#include "SomReduction.h"

#include "SomKernels.h"

#include "tfd/Parallel.h"

#include <Eigen/Dense>

#include <QCoreApplication>
#include <QCryptographicHash>
#include <QElapsedTimer>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <deque>
#include <limits>
#include <mutex>

namespace tfd::som {

namespace {

// Value and Jacobian of the multiquadric interpolant at x, in T.
template <class T>
inline __attribute__((always_inline)) void rbfKernelT(const T* centres, const T* lambda, const T* attrWeights, int k, int n, int outputs, T c2,
                                                      const T* x, T* valueOut, T* jacobianOut, bool withJacobian = true) {
    // Sums over blocks of 64 centres in T (vectorised), across blocks in double: a float kernel
    // then loses no more than one block's rounding, whatever the number of centres.
    double value[3] = {0, 0, 0}, jacobian[3 * 8] = {};
    constexpr int B = 64;
    T phi[B], inv[B], diff[8][B];
    for (int j0 = 0; j0 < k; j0 += B) {
        const int len = std::min(B, k - j0);
        for (int j = 0; j < len; ++j) phi[j] = c2;
        for (int a = 0; a < n; ++a) {
            const T* ca = centres + std::size_t(a) * std::size_t(k) + std::size_t(j0);
            const T xa = x[a], wa = attrWeights[a];
            T* da = diff[a];
            for (int j = 0; j < len; ++j) {
                da[j] = xa - ca[j];
                phi[j] += wa * da[j] * da[j];
            }
        }
        for (int j = 0; j < len; ++j) phi[j] = std::sqrt(phi[j]);
        if (withJacobian)
            for (int j = 0; j < len; ++j) inv[j] = T(1) / phi[j];
        for (int m = 0; m < outputs; ++m) {
            const T* lm = lambda + std::size_t(m) * std::size_t(k) + std::size_t(j0);
            T v = 0;
            for (int j = 0; j < len; ++j) v += lm[j] * phi[j];
            value[m] += double(v);
            for (int a = 0; a < n && withJacobian; ++a) {
                const T* da = diff[a];
                T g = 0;
                for (int j = 0; j < len; ++j) g += lm[j] * da[j] * inv[j];
                jacobian[m * n + a] += double(g * attrWeights[a]);
            }
        }
    }
    for (int m = 0; m < outputs; ++m) valueOut[m] = T(value[m]);
    if (withJacobian)
        for (int i = 0; i < outputs * n; ++i) jacobianOut[i] = T(jacobian[i]);
}

using kernels::Float8;

// Values only (the exact reduction's case), N attributes and M outputs fixed: one pass over the
// centres eight at a time, distance, root and weighted sums in registers. The general kernel
// above goes through block arrays in memory and reduces every output per block, which cost
// three times this. Same summation shape: float within a block of 64 centres, double across.
// GCC 12 reports the lanes of r2 as maybe uninitialised once this is inlined for four attributes
// and three outputs; every lane is set from c2v before use.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
template <int N, int M>
[[gnu::always_inline]] inline void rbfValuesImpl(const float* centres, const float* lambda, const float* attrWeights, int k, float c2, const float* x,
                                                 float* out) {
    constexpr int B = 64;
    double total[M] = {};
    Float8 xa[N], wa[N];
    for (int a = 0; a < N; ++a) {
        xa[a] = x[a] - Float8{};
        wa[a] = attrWeights[a] - Float8{};
    }
    const Float8 c2v = {c2, c2, c2, c2, c2, c2, c2, c2};
    for (int j0 = 0; j0 < k; j0 += B) {
        const int end = std::min(k, j0 + B);
        Float8 acc[M] = {};
        int j = j0;
        for (; j + 8 <= end; j += 8) {
            Float8 r2 = c2v;
            for (int a = 0; a < N; ++a) {
                Float8 ca;
                std::memcpy(&ca, centres + std::size_t(a) * std::size_t(k) + std::size_t(j), sizeof ca);
                const Float8 d = xa[a] - ca;
                r2 += wa[a] * d * d;
            }
            Float8 phi;
            for (int l = 0; l < 8; ++l) phi[l] = std::sqrt(r2[l]);
            for (int m = 0; m < M; ++m) {
                Float8 lm;
                std::memcpy(&lm, lambda + std::size_t(m) * std::size_t(k) + std::size_t(j), sizeof lm);
                acc[m] += lm * phi;
            }
        }
        float block[M];
        for (int m = 0; m < M; ++m) {
            block[m] = 0.f;
            for (int l = 0; l < 8; ++l) block[m] += acc[m][l];
        }
        for (; j < end; ++j) {
            float r2 = c2;
            for (int a = 0; a < N; ++a) {
                const float d = x[a] - centres[std::size_t(a) * std::size_t(k) + std::size_t(j)];
                r2 += attrWeights[a] * d * d;
            }
            const float phi = std::sqrt(r2);
            for (int m = 0; m < M; ++m) block[m] += lambda[std::size_t(m) * std::size_t(k) + std::size_t(j)] * phi;
        }
        for (int m = 0; m < M; ++m) total[m] += double(block[m]);
    }
    for (int m = 0; m < M; ++m) out[m] = float(total[m]);
}

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

TFD_WIDE void rbfKernel(const float* centres, const float* lambda, const float* attrWeights, int k, int n, int outputs, float c2, const float* x,
                        float* value, float* jacobian, bool withJacobian) {
    if (!withJacobian) {
        // Fused for 1 to 4 attributes and 2 or 3 outputs; anything else takes the general kernel.
        const bool fused = kernels::withAttributeCount(
            n, [&](auto dims) __attribute__((always_inline)) {
                constexpr int N = decltype(dims)::value;
                if constexpr (N == 0) {
                    return false;
                } else {
                    if (outputs == 2) rbfValuesImpl<N, 2>(centres, lambda, attrWeights, k, c2, x, value);
                    if (outputs == 3) rbfValuesImpl<N, 3>(centres, lambda, attrWeights, k, c2, x, value);
                    return outputs == 2 || outputs == 3;
                }
            });
        if (fused) return;
    }
    rbfKernelT(centres, lambda, attrWeights, k, n, outputs, c2, x, value, jacobian, withJacobian);
}

// Whole-volume reduction in double: the weights of a map folded over large homogeneous regions
// are large and cancel, so float evaluation there loses every digit. Vectorised four lanes wide
// with AVX2; the table it fills is float.
TFD_WIDE void rbfKernel(const double* centres, const double* lambda, const double* attrWeights, int k, int n, int outputs, double c2, const double* x,
                        float* valueOut, float* jacobianOut) {
    double value[3], jacobian[3 * 8];
    rbfKernelT(centres, lambda, attrWeights, k, n, outputs, c2, x, value, jacobian, jacobianOut != nullptr);
    for (int m = 0; m < outputs; ++m) valueOut[m] = float(value[m]);
    if (jacobianOut)
        for (int i = 0; i < outputs * n; ++i) jacobianOut[i] = float(jacobian[i]);
}

}  // namespace

// ---------------------------------------------------------------------------------------------

MapCoordinates::MapCoordinates(SomTopology::Kind kind, Volume::Dimensions dims, QString id, bool uninitialised)
    : m_kind(kind), m_id(std::move(id)), m_writable(std::make_shared<DerivedField>(dims, 3, DerivedField::Storage::UInt16)) {
    m_field = m_writable;
    m_writable->description = QCoreApplication::translate("tfd::MapCoordinates", "map coordinates (%1)").arg(m_id);
    m_writable->meta = {{"topology", kind == SomTopology::Kind::Grid ? "grid" : "sphere"}, {"id", m_id}};
    m_writable->persistent = true;
    // Background: grid flag 0 (the zeroed words); sphere the zero vector (32768 encodes 0 in [-1, 1]).
    if (!uninitialised && kind == SomTopology::Kind::Sphere)
        std::fill(m_writable->words(), m_writable->words() + m_writable->voxelCount() * 3, std::uint16_t(32768));
}

MapCoordinates::MapCoordinates(SomTopology::Kind kind, QString id, std::shared_ptr<const DerivedField> field)
    : m_kind(kind), m_id(std::move(id)), m_field(std::move(field)) {}

std::shared_ptr<MapCoordinates> MapCoordinates::fromField(std::shared_ptr<const DerivedField> field, QString* error) {
    auto fail = [&](const QString& why) -> std::shared_ptr<MapCoordinates> {
        if (error) *error = why;
        return nullptr;
    };
    if (!field || field->components() != 3 || field->storage() != DerivedField::Storage::UInt16)
        return fail(QCoreApplication::translate("tfd::MapCoordinates", "map coordinates need three 16-bit components per voxel"));
    const QString topology = field->meta.value("topology").toString();
    if (topology != QLatin1String("grid") && topology != QLatin1String("sphere"))
        return fail(QCoreApplication::translate("tfd::MapCoordinates", "map coordinates of unknown topology \"%1\"").arg(topology));
    const auto kind = topology == QLatin1String("grid") ? SomTopology::Kind::Grid : SomTopology::Kind::Sphere;
    QString id = field->meta.value("id").toString();
    return std::shared_ptr<MapCoordinates>(new MapCoordinates(kind, std::move(id), std::move(field)));
}

float MapCoordinates::channel(std::size_t voxel, int c) const {
    const float u = float(m_field->words()[voxel * 3 + std::size_t(c)]) * (1.f / 65535.f);
    return m_kind == SomTopology::Kind::Grid ? u : 2.f * u - 1.f;
}

void MapCoordinates::set(std::size_t voxel, float c0, float c1, float c2) {
    const float v[3] = {c0, c1, c2};
    std::uint16_t* words = m_writable->words();
    for (int c = 0; c < 3; ++c) {
        const float u = m_kind == SomTopology::Kind::Grid ? v[c] : 0.5f * (v[c] + 1.f);
        words[voxel * 3 + std::size_t(c)] = std::uint16_t(std::lround(std::clamp(u, 0.f, 1.f) * 65535.f));
    }
}

bool MapCoordinates::isBackground(std::size_t voxel) const {
    if (m_kind == SomTopology::Kind::Grid) return m_field->words()[voxel * 3 + 2] < 32768;
    float n2 = 0.f;
    for (int c = 0; c < 3; ++c) n2 += channel(voxel, c) * channel(voxel, c);
    return n2 < 0.25f;
}

// ---------------------------------------------------------------------------------------------

// Below this reciprocal condition the system is numerically singular in double; a ridge keeps
// the interpolant well-posed.
constexpr double kMinRcond = 1e-12;
// From here on the weights are small enough for float evaluation to stay within 1e-4 (measured).
constexpr double kWellConditioned = 1e-7;

namespace {

// The squared weighted distance between two signatures.
double weightedDistance2(const double* a, const double* b, const std::vector<double>& weights) {
    double s2 = 0.0;
    for (std::size_t i = 0; i < weights.size(); ++i) s2 += weights[i] * (a[i] - b[i]) * (a[i] - b[i]);
    return s2;
}

// The median over cells of the squared distance to the nearest other cell: what "close" means.
double medianNearestDistance2(const std::vector<double>& cells, int count, const std::vector<double>& weights) {
    const std::size_t n = weights.size();
    std::vector<double> nearest(std::size_t(count), std::numeric_limits<double>::max());
    for (int a = 0; a < count; ++a)
        for (int b = 0; b < a; ++b) {
            const double d2 = weightedDistance2(&cells[std::size_t(a) * n], &cells[std::size_t(b) * n], weights);
            nearest[std::size_t(a)] = std::min(nearest[std::size_t(a)], d2);
            nearest[std::size_t(b)] = std::min(nearest[std::size_t(b)], d2);
        }
    std::nth_element(nearest.begin(), nearest.begin() + std::ptrdiff_t(nearest.size() / 2), nearest.end());
    return std::max(1e-16, nearest[nearest.size() / 2]);
}

// The interpolation problem: centres (merged cells), their squared distances, the map positions
// they map to, and the centres' typical spacing h.
struct RbfSystem {
    std::vector<double> centres;  // k x n
    Eigen::MatrixXd r2, y;
    double h = 0.0;
    int k = 0;
};

// Merges cells closer than sqrt(factor) times the median neighbour distance into one centre at
// the mean of their map positions, and sets up the system.
RbfSystem buildSystem(const SomTopology& topo, const std::vector<double>& cells, const std::vector<double>& weights, double factor,
                      double medianNearest2, int outputs) {
    const std::size_t n = weights.size();
    RbfSystem sys;
    std::vector<std::array<double, 3>> targets;
    std::vector<int> members;
    for (int c = 0; c < topo.cellCount(); ++c) {
        const double* w = &cells[std::size_t(c) * n];
        int found = -1;
        for (int kept = 0; kept < int(members.size()) && found < 0; ++kept)
            if (weightedDistance2(w, sys.centres.data() + std::size_t(kept) * n, weights) < factor * medianNearest2) found = kept;
        const QVector3D& p = topo.position(c);
        if (found < 0) {
            sys.centres.insert(sys.centres.end(), w, w + n);
            targets.push_back({double(p.x()), double(p.y()), double(p.z())});
            members.push_back(1);
        } else {
            auto& t = targets[std::size_t(found)];
            const double m = members[std::size_t(found)]++;
            for (int o = 0; o < 3; ++o) t[std::size_t(o)] = (t[std::size_t(o)] * m + double(p[o])) / (m + 1.0);
        }
    }
    const int k = sys.k = int(members.size());
    sys.r2.resize(k, k);
    for (int i = 0; i < k; ++i)
        for (int j = i; j < k; ++j)
            sys.r2(i, j) = sys.r2(j, i) = weightedDistance2(sys.centres.data() + std::size_t(i) * n, sys.centres.data() + std::size_t(j) * n,
                                                            weights);
    sys.y.resize(k, outputs);
    for (int c = 0; c < k; ++c)
        for (int m = 0; m < outputs; ++m) sys.y(c, m) = targets[std::size_t(c)][std::size_t(m)];
    for (int i = 0; i < k; ++i) {
        double best = std::numeric_limits<double>::max();
        for (int j = 0; j < k; ++j)
            if (j != i) best = std::min(best, sys.r2(i, j));
        sys.h += std::sqrt(best);
    }
    sys.h = std::max(sys.h / std::max(1, k), 1e-6);
    return sys;
}

// Cells that converged onto (nearly) the same signature, as large homogeneous regions make them,
// fold the map so steeply that the system is near-singular. Start by merging cells closer than a
// quarter of the median neighbour distance; while the system at c = h is still worse
// conditioned than kWellConditioned, merge at twice the distance (at most 4 times the median).
// Well-spread maps merge nothing.
RbfSystem mergeUntilConditioned(const SomTopology& topo, const std::vector<double>& cells, const std::vector<double>& weights, int outputs) {
    const double medianNearest2 = medianNearestDistance2(cells, topo.cellCount(), weights);
    double factor = 0.0625;
    RbfSystem sys = buildSystem(topo, cells, weights, factor, medianNearest2, outputs);
    while (factor < 16.0) {
        Eigen::PartialPivLU<Eigen::MatrixXd> probe((sys.r2.array() + sys.h * sys.h).sqrt().matrix());
        if (probe.rcond() >= kWellConditioned) break;
        factor *= 4.0;
        sys = buildSystem(topo, cells, weights, factor, medianNearest2, outputs);
    }
    return sys;
}

struct ShapeFit {
    Eigen::MatrixXd lambda;
    double shape = 0.0, rcond = 0.0, ridge = 0.0, error = std::numeric_limits<double>::max();
};

// Solves the system for one shape c; with `leaveOneOut`, Rippa's leave-one-out error
// e_i = lambda_i / (A^-1)_ii. A system still too ill-conditioned (centres crowded along a line
// or a plane) gets a small ridge, raised until it is sound: interpolation becomes the nearest
// well-posed smoothing.
ShapeFit fitShape(const RbfSystem& sys, double c, bool leaveOneOut) {
    ShapeFit fit;
    fit.shape = c;
    Eigen::MatrixXd a = (sys.r2.array() + c * c).sqrt().matrix();
    Eigen::PartialPivLU<Eigen::MatrixXd> lu(a);
    fit.rcond = lu.rcond();
    for (int attempt = 0; fit.rcond < kMinRcond && attempt < 12; ++attempt) {
        fit.ridge = fit.ridge == 0.0 ? 1e-10 * a.cwiseAbs().maxCoeff() : fit.ridge * 10.0;
        a.diagonal().array() += fit.ridge - (attempt == 0 ? 0.0 : fit.ridge / 10.0);
        lu.compute(a);
        fit.rcond = lu.rcond();
    }
    fit.lambda = lu.solve(sys.y);
    fit.error = 0.0;
    if (leaveOneOut) {
        const Eigen::MatrixXd inv = lu.inverse();
        for (int i = 0; i < sys.k; ++i) fit.error += fit.lambda.row(i).squaredNorm() / (inv(i, i) * inv(i, i));
        fit.error = std::sqrt(fit.error / sys.k);
    }
    return fit;
}

// The shape: the one given, or among multiples of h the one with the smallest leave-one-out
// error, preferring shapes whose system is well conditioned (float evaluation is exact enough).
ShapeFit chooseShape(const RbfSystem& sys, double shape) {
    const std::vector<double> candidates = shape > 0.0 ? std::vector<double>{shape}
                                                       : std::vector<double>{0.5 * sys.h, sys.h, 2.0 * sys.h, 4.0 * sys.h};
    ShapeFit best;
    bool found = false;
    for (double c : candidates) {
        ShapeFit fit = fitShape(sys, c, candidates.size() > 1);
        if (!std::isfinite(fit.error)) continue;
        const bool wellConditioned = fit.rcond >= kWellConditioned, bestWell = best.rcond >= kWellConditioned;
        if (!found || (wellConditioned && !bestWell) || (wellConditioned == bestWell && fit.error < best.error)) {
            best = std::move(fit);
            found = true;
        }
    }
    return best;
}

}  // namespace

RbfMap::RbfMap(const SomMap& map, double shape) : m_kind(map.topology().kind()) {
    const SomTopology& topo = map.topology();
    m_n = map.dimension();
    m_outputs = m_kind == SomTopology::Kind::Grid ? 2 : 3;
    for (float w : map.attributeWeights()) m_attrWeights.push_back(double(w));
    std::vector<double> cells(std::size_t(topo.cellCount()) * std::size_t(m_n));
    for (int c = 0; c < topo.cellCount(); ++c)
        for (int i = 0; i < m_n; ++i) cells[std::size_t(c) * std::size_t(m_n) + std::size_t(i)] = double(map.weight(c, i));
    const RbfSystem sys = mergeUntilConditioned(topo, cells, m_attrWeights, m_outputs);
    m_centres = sys.centres;
    m_k = sys.k;
    m_merged = topo.cellCount() - m_k;
    const ShapeFit fit = chooseShape(sys, shape);
    m_shape = fit.shape;
    m_rcond = fit.rcond;
    m_ridge = fit.ridge;
    m_looError = fit.error;
    m_lambda.resize(std::size_t(m_k) * std::size_t(m_outputs));
    for (int i = 0; i < m_k; ++i)
        for (int m = 0; m < m_outputs; ++m) m_lambda[std::size_t(i) * std::size_t(m_outputs) + std::size_t(m)] = fit.lambda(i, m);
    layoutForEvaluation();
}

// Attribute-major (and output-major) copies of the centres and weights, in float and double,
// for the vectorised evaluation.
void RbfMap::layoutForEvaluation() {
    const int k = m_k;
    m_centresF.resize(m_centres.size());
    m_centresD.resize(m_centres.size());
    for (int c = 0; c < k; ++c)
        for (int a = 0; a < m_n; ++a) {
            const double v = m_centres[std::size_t(c) * std::size_t(m_n) + std::size_t(a)];
            m_centresD[std::size_t(a) * std::size_t(k) + std::size_t(c)] = v;
            m_centresF[std::size_t(a) * std::size_t(k) + std::size_t(c)] = float(v);
        }
    m_lambdaD.resize(m_lambda.size());
    m_lambdaF.resize(m_lambda.size());
    for (int c = 0; c < k; ++c)
        for (int m = 0; m < m_outputs; ++m) {
            const double v = m_lambda[std::size_t(c) * std::size_t(m_outputs) + std::size_t(m)];
            m_lambdaD[std::size_t(m) * std::size_t(k) + std::size_t(c)] = v;
            m_lambdaF[std::size_t(m) * std::size_t(k) + std::size_t(c)] = float(v);
        }
    m_attrWeightsF.clear();
    for (double aw : m_attrWeights) m_attrWeightsF.push_back(float(aw));
}

void RbfMap::evaluate(const double* x, double* out) const {
    for (int m = 0; m < m_outputs; ++m) out[m] = 0.0;
    const double c2 = m_shape * m_shape;
    for (int i = 0; i < m_k; ++i) {
        double r2 = 0.0;
        for (int a = 0; a < m_n; ++a) {
            const double d = x[a] - m_centres[std::size_t(i) * std::size_t(m_n) + std::size_t(a)];
            r2 += m_attrWeights[std::size_t(a)] * d * d;
        }
        const double phi = std::sqrt(r2 + c2);
        for (int m = 0; m < m_outputs; ++m) out[m] += m_lambda[std::size_t(i) * std::size_t(m_outputs) + std::size_t(m)] * phi;
    }
}

void RbfMap::evaluateFloat(const float* x, float* out, float* jacobian) const {
    float jac[3 * 8];
    float* j = jacobian ? jacobian : jac;
    if (m_n > 8) {
        // The kernel keeps 8 attribute rows on the stack; wider signatures evaluate in double.
        std::vector<double> xd(x, x + m_n);
        double o[3];
        evaluate(xd.data(), o);
        for (int m = 0; m < m_outputs; ++m) out[m] = float(o[m]);
        if (jacobian) std::fill(jacobian, jacobian + m_outputs * m_n, 0.f);
        return;
    }
    rbfKernel(m_centresF.data(), m_lambdaF.data(), m_attrWeightsF.data(), m_k, m_n, m_outputs, float(m_shape * m_shape), x, out, j, true);
}

namespace {

// Distinct keys and a compact id for each: open addressing with linear probing, grown at half load.
// (std::unordered_map allocates per node, which costs more than the RBF for millions of voxels.)
// Key and id share one 16-byte slot, so a probe is one cache line, and callers hash ahead and
// prefetch (slotAddress) so that the misses of many voxels overlap instead of queueing: with
// millions of distinct signatures the table is far out of cache and the misses were the cost.
class KeyIndex {
public:
    KeyIndex() { rehash(std::size_t(1) << 16); }
    static std::size_t hash(std::uint64_t x) {
        x ^= x >> 33;
        x *= 0xff51afd7ed558ccdULL;
        x ^= x >> 33;
        return std::size_t(x);
    }
    const void* slotAddress(std::size_t h) const { return &m_slots[h & m_mask]; }
    std::uint32_t idOf(std::uint64_t key, std::size_t h) {
        std::size_t slot = h & m_mask;
        while (m_slots[slot].id != kEmpty) {
            if (m_slots[slot].key == key) return m_slots[slot].id;
            slot = (slot + 1) & m_mask;
        }
        const auto id = std::uint32_t(m_order.size());
        m_slots[slot] = {key, id};
        m_order.push_back(key);
        if (m_order.size() * 2 > m_slots.size()) rehash(m_slots.size() * 2);
        return id;
    }
    const std::vector<std::uint64_t>& keys() const { return m_order; }

private:
    static constexpr std::uint32_t kEmpty = 0xffffffffu;
    struct alignas(16) Slot {
        std::uint64_t key = 0;
        std::uint32_t id = kEmpty;
    };
    void rehash(std::size_t capacity) {
        m_slots.assign(capacity, Slot{});
        m_mask = capacity - 1;
        for (std::uint32_t id = 0; id < m_order.size(); ++id) {
            std::size_t slot = hash(m_order[id]) & m_mask;
            while (m_slots[slot].id != kEmpty) slot = (slot + 1) & m_mask;
            m_slots[slot] = {m_order[id], id};
        }
    }
    std::vector<Slot> m_slots;
    std::vector<std::uint64_t> m_order;
    std::size_t m_mask = 0;
};

}  // namespace

namespace {

constexpr std::uint32_t kBackgroundId = 0xffffffffu;

// How signatures become 64-bit keys: q bits per attribute (16: exact; fewer for wide signatures,
// corrected to first order per voxel).
struct Quantisation {
    int n = 0, q = 16, shift = 0;
    bool exact = true;
    Quantisation(int attributes, int quantBits)
        : n(attributes), q(std::min(std::clamp(quantBits, 2, 16), 64 / attributes)), shift(16 - q), exact(q == 16) {}
    std::uint64_t keyOf(const std::uint16_t* s) const {
        std::uint64_t key = 0;
        for (int a = 0; a < n; ++a) key = (key << q) | std::uint64_t(s[a] >> shift);
        return key;
    }
    // Normalised attribute values of a key: exact, or the bin centres.
    void valuesOf(std::uint64_t key, float* x) const {
        const std::uint64_t mask = (std::uint64_t(1) << q) - 1;
        for (int a = n - 1; a >= 0; --a) {
            x[a] = exact ? float(double(key & mask) / 65535.0) : (float(key & mask) + 0.5f) * binScale();
            key >>= q;
        }
    }
    float binScale() const { return float(1 << shift) / 65535.f; }
};

// A voxel's id lives in its first two output channels until the coordinates overwrite them (no
// second voxel-sized buffer: page faults cost more than the hashing on virtual machines).
void storeId(std::uint16_t* out, std::size_t i, std::uint32_t v) {
    out[i * 3] = std::uint16_t(v & 0xffffu);
    out[i * 3 + 1] = std::uint16_t(v >> 16);
}
std::uint32_t loadId(const std::uint16_t* out, std::size_t i) { return std::uint32_t(out[i * 3]) | (std::uint32_t(out[i * 3 + 1]) << 16); }

struct DistinctKeys {
    std::vector<std::uint64_t> keys;  // by id
    std::vector<std::uint8_t> used;   // ids interleave the shards, leaving gaps
};

// Step 1: the distinct (quantised) signatures of the foreground, and each voxel's id. The keys
// are split between the threads by bits of their hash, each thread indexing its part.
DistinctKeys indexSignatures(const Signatures& sig, const Quantisation& quant, std::uint16_t* out, const JobControl* control) {
    const std::size_t voxels = sig.voxelCount();
    const int shards = std::clamp(detail::threadCount(), 1, 8);
    std::vector<KeyIndex> indices(static_cast<std::size_t>(shards));
    auto shardOf = [shards](std::uint64_t key) { return int(((key * 0x9e3779b97f4a7c15ULL) >> 61) % std::uint64_t(shards)); };
    std::atomic<bool> cancelled{false};
    detail::parallelFor(shards, shards, [&](int s0, int s1) {
        // Voxels go in chunks: the first pass makes the chunk's keys and prefetches their slots,
        // the second looks them up in voxel order (the prefetched lines have arrived by then).
        constexpr std::size_t kChunk = 2048;
        enum : std::uint8_t { kNotMine, kSameAsBefore, kLookUp };
        std::vector<std::uint8_t> kinds(kChunk);
        std::vector<std::uint64_t> keys(kChunk);
        std::vector<std::size_t> hashes(kChunk);
        for (int shard = s0; shard < s1; ++shard) {
            KeyIndex& index = indices[std::size_t(shard)];
            // Neighbouring voxels often share a signature (homogeneous regions): remember the last.
            bool hasPrevious = false;
            std::uint64_t previous = 0;
            std::uint32_t lastId = 0;
            for (std::size_t c0 = 0; c0 < voxels; c0 += kChunk) {
                if ((c0 & 0xfffff) == 0 && control && control->isCancelled()) {
                    cancelled = true;
                    return;
                }
                const std::size_t c1 = std::min(voxels, c0 + kChunk);
                for (std::size_t i = c0; i < c1; ++i) {
                    std::uint8_t& kind = kinds[i - c0];
                    if (sig.isBackground(i)) {
                        if (shard == 0) storeId(out, i, kBackgroundId);
                        kind = kNotMine;
                        continue;
                    }
                    const std::uint64_t key = quant.keyOf(sig.voxel(i));
                    if (hasPrevious && key == previous) {
                        kind = kSameAsBefore;
                        continue;
                    }
                    if (shardOf(key) != shard) {
                        kind = kNotMine;
                        continue;
                    }
                    hasPrevious = true;
                    previous = key;
                    kind = kLookUp;
                    keys[i - c0] = key;
                    hashes[i - c0] = KeyIndex::hash(key);
                    __builtin_prefetch(index.slotAddress(hashes[i - c0]));
                }
                for (std::size_t i = c0; i < c1; ++i) {
                    const std::uint8_t kind = kinds[i - c0];
                    if (kind == kNotMine) continue;
                    if (kind == kLookUp) lastId = index.idOf(keys[i - c0], hashes[i - c0]) * std::uint32_t(shards) + std::uint32_t(shard);
                    storeId(out, i, lastId);
                }
            }
        }
    });
    if (cancelled) throw JobCancelled{};
    // Ids interleave the shards (id * shards + shard): the table is laid out the same way.
    std::size_t largest = 0;
    for (const auto& ix : indices) largest = std::max(largest, ix.keys().size());
    DistinctKeys d;
    d.keys.assign(largest * std::size_t(shards), 0);
    d.used.assign(d.keys.size(), 0);
    for (int shard = 0; shard < shards; ++shard)
        for (std::size_t u = 0; u < indices[std::size_t(shard)].keys().size(); ++u) {
            d.keys[u * std::size_t(shards) + std::size_t(shard)] = indices[std::size_t(shard)].keys()[u];
            d.used[u * std::size_t(shards) + std::size_t(shard)] = 1;
        }
    return d;
}

// Step 3: every voxel its signature's value, or its bin's value plus Jacobian x offset.
void writeCoordinates(const Signatures& sig, const Quantisation& quant, const std::vector<float>& table, int outs, bool sphere,
                      MapCoordinates& coords) {
    const std::size_t voxels = sig.voxelCount(), per = quant.exact ? std::size_t(outs) : std::size_t(outs) * std::size_t(1 + quant.n);
    const int n = quant.n, zCount = sig.dimensions()[2];
    const float binScale = quant.binScale();
    const std::size_t slice = voxels / std::size_t(std::max(1, zCount));
    const std::uint16_t* ids = coords.data();
    detail::parallelFor(zCount, detail::threadCount(), [&](int z0, int z1) {
        for (std::size_t i = std::size_t(z0) * slice; i < std::size_t(z1) * slice; ++i) {
            const std::uint32_t vid = loadId(ids, i);
            if (vid == kBackgroundId) {
                coords.set(i, 0.f, 0.f, 0.f);
                continue;
            }
            const float* entry = table.data() + std::size_t(vid) * per;
            float v[3] = {0.f, 0.f, 0.f};
            for (int m = 0; m < outs; ++m) v[m] = entry[m];
            if (!quant.exact) {
                const std::uint16_t* s = sig.voxel(i);
                for (int m = 0; m < outs; ++m)
                    for (int a = 0; a < n; ++a) {
                        const float centre = (float(s[a] >> quant.shift) + 0.5f) * binScale;
                        v[m] += entry[outs + m * n + a] * (float(s[a]) * (1.f / 65535.f) - centre);
                    }
            }
            if (sphere) {
                const float len = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
                if (len > 1e-6f)
                    coords.set(i, v[0] / len, v[1] / len, v[2] / len);
                else
                    coords.set(i, 1.f, 0.f, 0.f);
            } else {
                coords.set(i, v[0], v[1], 1.f);
            }
        }
    });
}

}  // namespace

// Step 2: the RBF at every distinct signature (exact) or bin centre (value and Jacobian), in
// float where the system is well conditioned, in double otherwise.
std::vector<float> RbfMap::evaluateKeys(const std::vector<std::uint64_t>& keys, const std::vector<std::uint8_t>& used, int quantBits,
                                        const JobControl* control) const {
    const Quantisation quant(m_n, quantBits);
    const int n = m_n, outs = m_outputs;
    const std::size_t per = quant.exact ? std::size_t(outs) : std::size_t(outs) * std::size_t(1 + n);
    std::vector<float> table(keys.size() * per);
    detail::parallelFor(int(keys.size()), detail::threadCount(), [&](int begin, int end) {
        float x[32];
        double xd[32], outD[3];
        for (int u = begin; u < end; ++u) {
            if (control && (u & 1023) == 0 && control->isCancelled()) return;
            if (!used[std::size_t(u)]) continue;
            quant.valuesOf(keys[std::size_t(u)], x);
            float* entry = table.data() + std::size_t(u) * per;
            if (n <= 8 && m_rcond >= kWellConditioned) {
                rbfKernel(m_centresF.data(), m_lambdaF.data(), m_attrWeightsF.data(), m_k, n, outs, float(m_shape * m_shape), x, entry, entry + outs,
                          !quant.exact);
            } else if (n <= 8) {
                for (int a = 0; a < n; ++a) xd[a] = double(x[a]);
                rbfKernel(m_centresD.data(), m_lambdaD.data(), m_attrWeights.data(), m_k, n, outs, m_shape * m_shape, xd, entry,
                          quant.exact ? nullptr : entry + outs);
            } else {
                for (int a = 0; a < n; ++a) xd[a] = double(x[a]);
                evaluate(xd, outD);
                for (int m = 0; m < outs; ++m) entry[m] = float(outD[m]);
                std::fill(entry + outs, entry + per, 0.f);
            }
        }
    });
    if (control) control->throwIfCancelled();
    return table;
}

std::shared_ptr<MapCoordinates> RbfMap::reduce(const Signatures& sig, const QString& id, const JobControl* control, int quantBits) const {
    if (sig.dimension() != m_n)
        throw std::runtime_error(QCoreApplication::translate("tfd::som", "The signatures have %1 attributes but the map was trained on %2.")
                                     .arg(sig.dimension())
                                     .arg(m_n)
                                     .toStdString());
    if (m_n > 32)
        throw std::runtime_error(
            QCoreApplication::translate("tfd::som", "Signatures of %1 attributes are too wide to reduce.").arg(m_n).toStdString());
    auto coords = std::make_shared<MapCoordinates>(m_kind, sig.dimensions(), id, true);
    // Keys must fit 64 bits: wide signatures are quantised (and then corrected to first order).
    const Quantisation quant(m_n, quantBits);
    auto* progress = const_cast<JobControl*>(control);
    const DistinctKeys distinct = indexSignatures(sig, quant, coords->data(), control);
    if (progress) progress->setProgress(0.2);
    const std::vector<float> table = evaluateKeys(distinct.keys, distinct.used, quant.q, control);
    if (progress) progress->setProgress(0.8);
    writeCoordinates(sig, quant, table, m_outputs, m_kind == SomTopology::Kind::Sphere, *coords);
    if (control) control->throwIfCancelled();
    if (progress) progress->setProgress(1.0);
    return coords;
}

// ---------------------------------------------------------------------------------------------

QJsonObject SomModel::toJson() const {
    QJsonArray r;
    for (const auto& range : ranges) r.append(QJsonArray{range.min, range.max});
    QJsonArray curve;
    for (double q : report.qeCurve) curve.append(q);
    QJsonObject out{{"format", QStringLiteral("tfdesigner-som")},
                    {"version", 1},
                    {"signature", signature.toJson()},
                    {"ranges", r},
                    {"map", map ? map->toJson() : QJsonObject()},
                    {"training", QJsonObject{{"qe1", report.afterStage1.quantizationError},
                                             {"te1", report.afterStage1.topographicError},
                                             {"qe2", report.afterStage2.quantizationError},
                                             {"te2", report.afterStage2.topographicError},
                                             {"seconds1", report.seconds1},
                                             {"seconds2", report.seconds2},
                                             {"qeCurve", curve}}}};
    if (primaryRange) out.insert("primaryRange", QJsonArray{primaryRange->min, primaryRange->max});
    return out;
}

std::vector<ValueRange> SomModel::rangesOver(const Volume& volume) const {
    return primaryRange ? features::restateRanges(signature, ranges, *primaryRange, volume) : ranges;
}

std::optional<SomModel> SomModel::fromJson(const QJsonObject& json, QString* error) {
    if (json.value("format").toString() != QLatin1String("tfdesigner-som")) {
        if (error) *error = QCoreApplication::translate("tfd::som", "This is not a TF Designer map (no \"format\": \"tfdesigner-som\").");
        return std::nullopt;
    }
    SomModel m;
    auto sig = SignatureParameters::fromJson(json.value("signature").toObject(), error);
    if (!sig) return std::nullopt;
    m.signature = *sig;
    for (const auto& v : json.value("ranges").toArray()) {
        const QJsonArray a = v.toArray();
        m.ranges.push_back({a.at(0).toDouble(), a.at(1).toDouble()});
    }
    if (const QJsonArray pr = json.value("primaryRange").toArray(); pr.size() == 2 && pr.at(1).toDouble() > pr.at(0).toDouble())
        m.primaryRange = ValueRange{pr.at(0).toDouble(), pr.at(1).toDouble()};
    if (m.ranges.size() != m.signature.attributes.size()) {
        if (error)
            *error = QCoreApplication::translate("tfd::som", "The map has %1 normalisation ranges for %2 attributes.")
                         .arg(m.ranges.size())
                         .arg(m.signature.attributes.size());
        return std::nullopt;
    }
    auto map = SomMap::fromJson(json.value("map").toObject(), error);
    if (!map) return std::nullopt;
    if (map->dimension() != int(m.signature.attributes.size())) {
        if (error)
            *error = QCoreApplication::translate("tfd::som", "The map's cells have %1 weights for %2 attributes.")
                         .arg(map->dimension())
                         .arg(m.signature.attributes.size());
        return std::nullopt;
    }
    m.map = std::make_shared<SomMap>(std::move(*map));
    const QJsonObject t = json.value("training").toObject();
    m.report.afterStage1 = {t.value("qe1").toDouble(), t.value("te1").toDouble()};
    m.report.afterStage2 = {t.value("qe2").toDouble(), t.value("te2").toDouble()};
    m.report.seconds1 = t.value("seconds1").toDouble();
    m.report.seconds2 = t.value("seconds2").toDouble();
    for (const auto& v : t.value("qeCurve").toArray()) m.report.qeCurve.push_back(v.toDouble());
    return m;
}

QString SomModel::id(const QString& volumeChecksum) const {
    QCryptographicHash h(QCryptographicHash::Sha1);
    h.addData(QJsonDocument(signature.toJson()).toJson(QJsonDocument::Compact));
    if (map) h.addData(QJsonDocument(map->toJson()).toJson(QJsonDocument::Compact));
    h.addData(volumeChecksum.toUtf8());
    return QStringLiteral("som:") + QString::fromLatin1(h.result().toHex());
}

bool writeMapCoordinatesNrrd(const MapCoordinates& c, const Volume& geometry, const QString& path, QString* error) {
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly)) {
        if (error) *error = QCoreApplication::translate("tfd::som", "Cannot write %1: %2").arg(path, f.errorString());
        return false;
    }
    const auto& d = c.dimensions();
    const auto& s = geometry.spacing();
    const auto& dir = geometry.direction();
    const auto& o = geometry.origin();
    auto vec = [&](int axis) {
        return QStringLiteral("(%1,%2,%3)")
            .arg(dir[0 * 3 + std::size_t(axis)] * s[std::size_t(axis)], 0, 'g', 17)
            .arg(dir[1 * 3 + std::size_t(axis)] * s[std::size_t(axis)], 0, 'g', 17)
            .arg(dir[2 * 3 + std::size_t(axis)] * s[std::size_t(axis)], 0, 'g', 17);
    };
    QString header = QStringLiteral("NRRD0005\n# TF Designer map coordinates (%1): %2\n")
                         .arg(c.kind() == SomTopology::Kind::Grid ? QStringLiteral("grid: x, y in [0,1] and foreground flag")
                                                                  : QStringLiteral("sphere: x, y, z in [-1,1], background = 0"),
                              c.id());
    header += QStringLiteral("type: uint16\ndimension: 4\nspace: left-posterior-superior\nsizes: 3 %1 %2 %3\n").arg(d[0]).arg(d[1]).arg(d[2]);
    header += QStringLiteral("space directions: none %1 %2 %3\n").arg(vec(0), vec(1), vec(2));
    header += QStringLiteral("kinds: vector domain domain domain\nendian: little\nencoding: raw\n");
    header += QStringLiteral("space origin: (%1,%2,%3)\n\n").arg(o[0], 0, 'g', 17).arg(o[1], 0, 'g', 17).arg(o[2], 0, 'g', 17);
    f.write(header.toLatin1());
    static_assert(Q_BYTE_ORDER == Q_LITTLE_ENDIAN, "the raw writer assumes a little-endian host");
    const qint64 bytes = qint64(c.voxelCount() * 3 * sizeof(std::uint16_t));
    if (f.write(reinterpret_cast<const char*>(c.data()), bytes) != bytes) {
        if (error) *error = QCoreApplication::translate("tfd::som", "Cannot write %1: %2").arg(path, f.errorString());
        return false;
    }
    return true;
}

}  // namespace tfd::som
