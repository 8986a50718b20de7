#include "tfd/SomReduction.h"

#include "Parallel.h"

#include <Eigen/Dense>

#include <QCoreApplication>
#include <QCryptographicHash>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <deque>
#include <limits>
#include <mutex>

namespace tfd {

namespace {

QString tr(const char* text) { return QCoreApplication::translate("tfd::som", text); }

// Value and Jacobian of the multiquadric interpolant at x, in T (float for interactive lookups,
// double for whole-volume reduction, where a map with large opposing weights would lose digits).
template <class T>
void rbfKernelT(const T* centres, const T* lambda, const T* attrWeights, int k, int n, int outputs, T c2, const T* x, T* value,
                T* jacobian, bool withJacobian = true) {
    for (int m = 0; m < outputs; ++m) value[m] = 0;
    for (int i = 0; i < outputs * n; ++i) jacobian[i] = 0;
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
            value[m] += v;
            for (int a = 0; a < n && withJacobian; ++a) {
                const T* da = diff[a];
                T g = 0;
                for (int j = 0; j < len; ++j) g += lm[j] * da[j] * inv[j];
                jacobian[m * n + a] += g * attrWeights[a];
            }
        }
    }
}

TFD_WIDE void rbfKernel(const float* centres, const float* lambda, const float* attrWeights, int k, int n, int outputs, float c2,
                        const float* x, float* value, float* jacobian) {
    rbfKernelT(centres, lambda, attrWeights, k, n, outputs, c2, x, value, jacobian);
}

TFD_WIDE void rbfKernel(const double* centres, const double* lambda, const double* attrWeights, int k, int n, int outputs, double c2,
                        const double* x, double* value, double* jacobian, bool withJacobian) {
    rbfKernelT(centres, lambda, attrWeights, k, n, outputs, c2, x, value, jacobian, withJacobian);
}

struct Registry {
    std::mutex mutex;
    std::deque<std::shared_ptr<const MapCoordinates>> entries;
};
Registry& registry() {
    static Registry r;
    return r;
}

}  // namespace

// ---------------------------------------------------------------------------------------------

MapCoordinates::MapCoordinates(SomTopology::Kind kind, Volume::Dimensions dims, QString id)
    : m_kind(kind), m_dims(dims), m_id(std::move(id)), m_data(Volume::checkedVoxelCount(dims) * 3, 0) {}

float MapCoordinates::channel(std::size_t voxel, int c) const {
    const float u = float(m_data[voxel * 3 + std::size_t(c)]) * (1.f / 65535.f);
    return m_kind == SomTopology::Kind::Grid ? u : 2.f * u - 1.f;
}

void MapCoordinates::set(std::size_t voxel, float c0, float c1, float c2) {
    const float v[3] = {c0, c1, c2};
    for (int c = 0; c < 3; ++c) {
        const float u = m_kind == SomTopology::Kind::Grid ? v[c] : 0.5f * (v[c] + 1.f);
        m_data[voxel * 3 + std::size_t(c)] = std::uint16_t(std::lround(std::clamp(u, 0.f, 1.f) * 65535.f));
    }
}

bool MapCoordinates::isBackground(std::size_t voxel) const {
    if (m_kind == SomTopology::Kind::Grid) return m_data[voxel * 3 + 2] < 32768;
    float n2 = 0.f;
    for (int c = 0; c < 3; ++c) n2 += channel(voxel, c) * channel(voxel, c);
    return n2 < 0.25f;
}

void MapCoordinates::publish(std::shared_ptr<const MapCoordinates> coordinates) {
    if (!coordinates) return;
    Registry& r = registry();
    std::lock_guard lock(r.mutex);
    std::erase_if(r.entries, [&](const auto& e) { return e->id() == coordinates->id(); });
    r.entries.push_front(std::move(coordinates));
    while (r.entries.size() > 4) r.entries.pop_back();
}

std::shared_ptr<const MapCoordinates> MapCoordinates::find(const QString& id) {
    Registry& r = registry();
    std::lock_guard lock(r.mutex);
    for (const auto& e : r.entries)
        if (e->id() == id) return e;
    return nullptr;
}

// ---------------------------------------------------------------------------------------------

RbfMap::RbfMap(const SomMap& map, double shape) : m_kind(map.topology().kind()) {
    const SomTopology& topo = map.topology();
    m_n = map.dimension();
    m_outputs = m_kind == SomTopology::Kind::Grid ? 2 : 3;
    for (float w : map.attributeWeights()) m_attrWeights.push_back(double(w));
    // Cells that converged onto the same signature (large homogeneous regions do that) would make
    // the system singular: they become one centre at the mean of their map positions.
    // "The same" is relative: closer than a quarter of the median distance between neighbouring cells.
    std::vector<double> w(static_cast<std::size_t>(m_n));
    std::vector<double> all(std::size_t(topo.cellCount()) * std::size_t(m_n));
    for (int c = 0; c < topo.cellCount(); ++c)
        for (int i = 0; i < m_n; ++i) all[std::size_t(c) * std::size_t(m_n) + std::size_t(i)] = double(map.weight(c, i));
    std::vector<double> nearest(std::size_t(topo.cellCount()), std::numeric_limits<double>::max());
    for (int a = 0; a < topo.cellCount(); ++a)
        for (int b = 0; b < a; ++b) {
            double d2 = 0.0;
            for (int i = 0; i < m_n; ++i) {
                const double d = all[std::size_t(a) * std::size_t(m_n) + std::size_t(i)] - all[std::size_t(b) * std::size_t(m_n) + std::size_t(i)];
                d2 += m_attrWeights[std::size_t(i)] * d * d;
            }
            nearest[std::size_t(a)] = std::min(nearest[std::size_t(a)], d2);
            nearest[std::size_t(b)] = std::min(nearest[std::size_t(b)], d2);
        }
    std::nth_element(nearest.begin(), nearest.begin() + std::ptrdiff_t(nearest.size() / 2), nearest.end());
    const double mergeTolerance2 = std::max(1e-16, 0.0625 * nearest[nearest.size() / 2]);
    std::vector<std::vector<double>> targets;
    std::vector<int> members;
    auto dist2 = [&](const double* a, const double* b) {
        double s2 = 0.0;
        for (int i = 0; i < m_n; ++i) s2 += m_attrWeights[std::size_t(i)] * (a[i] - b[i]) * (a[i] - b[i]);
        return s2;
    };
    for (int c = 0; c < topo.cellCount(); ++c) {
        for (int i = 0; i < m_n; ++i) w[std::size_t(i)] = all[std::size_t(c) * std::size_t(m_n) + std::size_t(i)];
        int found = -1;
        for (int kept = 0; kept < int(members.size()) && found < 0; ++kept)
            if (dist2(w.data(), m_centres.data() + std::size_t(kept) * std::size_t(m_n)) < mergeTolerance2) found = kept;
        const QVector3D& p = topo.position(c);
        if (found < 0) {
            m_centres.insert(m_centres.end(), w.begin(), w.end());
            targets.push_back({double(p.x()), double(p.y()), double(p.z())});
            members.push_back(1);
        } else {
            auto& t = targets[std::size_t(found)];
            const double m = members[std::size_t(found)]++;
            for (int o = 0; o < 3; ++o) t[std::size_t(o)] = (t[std::size_t(o)] * m + double(p[o])) / (m + 1.0);
        }
    }
    m_k = int(members.size());
    m_merged = topo.cellCount() - m_k;

    const int k = m_k;
    Eigen::MatrixXd r2(k, k);
    for (int i = 0; i < k; ++i)
        for (int j = i; j < k; ++j)
            r2(i, j) = r2(j, i) = dist2(m_centres.data() + std::size_t(i) * std::size_t(m_n), m_centres.data() + std::size_t(j) * std::size_t(m_n));
    Eigen::MatrixXd y(k, m_outputs);
    for (int c = 0; c < k; ++c)
        for (int m = 0; m < m_outputs; ++m) y(c, m) = targets[std::size_t(c)][std::size_t(m)];
    // The centres' typical spacing: mean distance to the nearest other centre.
    double h = 0.0;
    for (int i = 0; i < k; ++i) {
        double best = std::numeric_limits<double>::max();
        for (int j = 0; j < k; ++j)
            if (j != i) best = std::min(best, r2(i, j));
        h += std::sqrt(best);
    }
    h = std::max(h / k, 1e-6);

    std::vector<double> candidates;
    if (shape > 0.0) candidates = {shape};
    else candidates = {0.5 * h, h, 2.0 * h, 4.0 * h};
    Eigen::MatrixXd bestLambda;
    double bestError = std::numeric_limits<double>::max();
    for (double c : candidates) {
        Eigen::MatrixXd a = (r2.array() + c * c).sqrt().matrix();
        Eigen::PartialPivLU<Eigen::MatrixXd> lu(a);
        double rcond = lu.rcond();
        // Still too ill-conditioned (centres crowded along a line or a plane): a small ridge turns
        // interpolation into the nearest well-posed smoothing, raised until the system is sound.
        double ridge = 0.0;
        for (int attempt = 0; rcond < 1e-12 && attempt < 8; ++attempt) {
            ridge = ridge == 0.0 ? 1e-10 * a.cwiseAbs().maxCoeff() : ridge * 10.0;
            a.diagonal().array() += ridge - (attempt == 0 ? 0.0 : ridge / 10.0);
            lu.compute(a);
            rcond = lu.rcond();
        }
        // Too ill-conditioned to trust the weights to double precision: skip (unless forced).
        const Eigen::MatrixXd lambda = lu.solve(y);
        double err = 0.0;
        if (candidates.size() > 1) {
            // Rippa's leave-one-out error: e_i = lambda_i / (A^-1)_ii.
            const Eigen::MatrixXd inv = lu.inverse();
            for (int i = 0; i < k; ++i) err += lambda.row(i).squaredNorm() / (inv(i, i) * inv(i, i));
            err = std::sqrt(err / k);
        }
        if (!std::isfinite(err)) continue;
        if (err < bestError || bestLambda.size() == 0) {
            bestError = err;
            bestLambda = lambda;
            m_shape = c;
            m_rcond = rcond;
            m_ridge = ridge;
        }
    }
    m_looError = bestError;
    m_lambda.resize(std::size_t(k) * std::size_t(m_outputs));
    for (int i = 0; i < k; ++i)
        for (int m = 0; m < m_outputs; ++m) m_lambda[std::size_t(i) * std::size_t(m_outputs) + std::size_t(m)] = bestLambda(i, m);

    m_centresF.resize(m_centres.size());
    for (int c = 0; c < k; ++c)
        for (int a = 0; a < m_n; ++a)
            m_centresF[std::size_t(a) * std::size_t(k) + std::size_t(c)] = float(m_centres[std::size_t(c) * std::size_t(m_n) + std::size_t(a)]);
    m_lambdaF.resize(m_lambda.size());
    for (int c = 0; c < k; ++c)
        for (int m = 0; m < m_outputs; ++m)
            m_lambdaF[std::size_t(m) * std::size_t(k) + std::size_t(c)] = float(m_lambda[std::size_t(c) * std::size_t(m_outputs) + std::size_t(m)]);
    for (double aw : m_attrWeights) m_attrWeightsF.push_back(float(aw));
    m_centresT.resize(m_centresF.size());
    for (std::size_t i = 0; i < m_centresF.size(); ++i) m_centresT[i] = 0.0;
    for (int c = 0; c < k; ++c)
        for (int a = 0; a < m_n; ++a)
            m_centresT[std::size_t(a) * std::size_t(k) + std::size_t(c)] = m_centres[std::size_t(c) * std::size_t(m_n) + std::size_t(a)];
    m_lambdaT.resize(m_lambda.size());
    for (int c = 0; c < k; ++c)
        for (int m = 0; m < m_outputs; ++m)
            m_lambdaT[std::size_t(m) * std::size_t(k) + std::size_t(c)] = m_lambda[std::size_t(c) * std::size_t(m_outputs) + std::size_t(m)];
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
    rbfKernel(m_centresF.data(), m_lambdaF.data(), m_attrWeightsF.data(), m_k, m_n, m_outputs, float(m_shape * m_shape), x, out, j);
}

std::shared_ptr<MapCoordinates> RbfMap::reduce(const Signatures& sig, const QString& id, const JobControl* control,
                                               int quantBits) const {
    if (sig.dimension() != m_n)
        throw std::runtime_error(tr("The signatures have %1 attributes but the map was trained on %2.")
                                     .arg(sig.dimension()).arg(m_n).toStdString());
    auto coords = std::make_shared<MapCoordinates>(m_kind, sig.dimensions(), id);
    const std::size_t voxels = sig.voxelCount();
    const int n = m_n;
    const int q = quantBits > 0 ? std::clamp(quantBits, 2, 16) : 16;
    const int shift = 16 - q;
    const int bits = q * n;
    auto* progress = const_cast<JobControl*>(control);
    auto keyOf = [&](const std::uint16_t* s) {
        std::uint64_t key = 0;
        for (int a = 0; a < n; ++a) key = (key << q) | std::uint64_t(s[a] >> shift);
        return key;
    };
    // 1. The distinct quantised signatures of the foreground (dense table when it fits in 2^24).
    std::vector<std::uint64_t> uniqueKeys;
    std::vector<std::int32_t> dense;
    if (bits <= 24) {
        dense.assign(std::size_t(1) << bits, -1);
        for (std::size_t i = 0; i < voxels; ++i)
            if (!sig.isBackground(i)) dense[keyOf(sig.voxel(i))] = 0;
        for (std::size_t kk = 0; kk < dense.size(); ++kk)
            if (dense[kk] == 0) {
                dense[kk] = std::int32_t(uniqueKeys.size());
                uniqueKeys.push_back(kk);
            }
    } else if (bits <= 64) {
        for (std::size_t i = 0; i < voxels; ++i)
            if (!sig.isBackground(i)) uniqueKeys.push_back(keyOf(sig.voxel(i)));
        std::sort(uniqueKeys.begin(), uniqueKeys.end());
        uniqueKeys.erase(std::unique(uniqueKeys.begin(), uniqueKeys.end()), uniqueKeys.end());
    } else {
        throw std::runtime_error(tr("Signatures of %1 attributes are too wide to reduce.").arg(n).toStdString());
    }
    if (control) control->throwIfCancelled();
    if (progress) progress->setProgress(0.1);

    // 2. Value and Jacobian at every distinct bin centre.
    const int outs = m_outputs;
    const std::size_t per = std::size_t(outs) * std::size_t(1 + n);
    std::vector<double> table(uniqueKeys.size() * per);
    const float binScale = float(1 << shift) / 65535.f;
    const double binScaleD = double(1 << shift) / 65535.0;
    const int uniqueCount = int(uniqueKeys.size());
    detail::parallelFor(uniqueCount, detail::threadCount(), [&](int begin, int end) {
        double x[64];
        for (int u = begin; u < end; ++u) {
            if (control && (u & 1023) == 0 && control->isCancelled()) return;
            std::uint64_t key = uniqueKeys[std::size_t(u)];
            for (int a = n - 1; a >= 0; --a) {
                x[a] = q == 16 ? double(key & 0xffffu) / 65535.0 : (double(key & ((1u << q) - 1)) + 0.5) * binScaleD;
                key >>= q;
            }
            double* entry = table.data() + std::size_t(u) * per;
            if (n <= 8) rbfKernel(m_centresT.data(), m_lambdaT.data(), m_attrWeights.data(), m_k, n, outs, m_shape * m_shape, x, entry, entry + outs, q < 16);
            else {
                evaluate(x, entry);
                std::fill(entry + outs, entry + per, 0.0);
            }
        }
    });
    if (control) control->throwIfCancelled();
    if (progress) progress->setProgress(0.6);

    // 3. Every voxel: bin value plus the Jacobian times its offset from the bin centre.
    const bool sphere = m_kind == SomTopology::Kind::Sphere;
    const int zCount = sig.dimensions()[2];
    const std::size_t slice = voxels / std::size_t(std::max(1, zCount));
    detail::parallelFor(zCount, detail::threadCount(), [&](int z0, int z1) {
        for (std::size_t i = std::size_t(z0) * slice; i < std::size_t(z1) * slice; ++i) {
            if (sig.isBackground(i)) {
                coords->set(i, 0.f, 0.f, 0.f);
                continue;
            }
            const std::uint16_t* s = sig.voxel(i);
            const std::uint64_t key = keyOf(s);
            const std::size_t u = dense.empty()
                                      ? std::size_t(std::lower_bound(uniqueKeys.begin(), uniqueKeys.end(), key) - uniqueKeys.begin())
                                      : std::size_t(dense[key]);
            const double* entry = table.data() + u * per;
            float v[3] = {0.f, 0.f, 0.f};
            for (int m = 0; m < outs; ++m) {
                double val = entry[m];
                for (int a = 0; a < n && q < 16; ++a) {
                    const float centre = (float(s[a] >> shift) + 0.5f) * binScale;
                    val += entry[outs + m * n + a] * double(float(s[a]) * (1.f / 65535.f) - centre);
                }
                v[m] = float(val);
            }
            if (sphere) {
                const float len = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
                if (len > 1e-6f) coords->set(i, v[0] / len, v[1] / len, v[2] / len);
                else coords->set(i, 1.f, 0.f, 0.f);
            } else {
                coords->set(i, v[0], v[1], 1.f);
            }
        }
    });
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
    return {{"format", QStringLiteral("tfdesigner-som")},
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
}

std::optional<SomModel> SomModel::fromJson(const QJsonObject& json, QString* error) {
    if (json.value("format").toString() != QLatin1String("tfdesigner-som")) {
        if (error) *error = tr("This is not a TF Designer map (no \"format\": \"tfdesigner-som\").");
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
    if (m.ranges.size() != m.signature.attributes.size()) {
        if (error) *error = tr("The map has %1 normalisation ranges for %2 attributes.").arg(m.ranges.size()).arg(m.signature.attributes.size());
        return std::nullopt;
    }
    auto map = SomMap::fromJson(json.value("map").toObject(), error);
    if (!map) return std::nullopt;
    if (map->dimension() != int(m.signature.attributes.size())) {
        if (error) *error = tr("The map's cells have %1 weights for %2 attributes.").arg(map->dimension()).arg(m.signature.attributes.size());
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
        if (error) *error = tr("Cannot write %1: %2").arg(path, f.errorString());
        return false;
    }
    const auto& d = c.dimensions();
    const auto& s = geometry.spacing();
    const auto& dir = geometry.direction();
    const auto& o = geometry.origin();
    auto vec = [&](int axis) {
        return QStringLiteral("(%1,%2,%3)").arg(dir[0 * 3 + std::size_t(axis)] * s[std::size_t(axis)], 0, 'g', 17)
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
        if (error) *error = tr("Cannot write %1: %2").arg(path, f.errorString());
        return false;
    }
    return true;
}

}  // namespace tfd
