#include "MapTransferFunction.h"
#include "SomReduction.h"
#include "tfd/ColourMaps.h"

#include <QByteArray>
#include <QJsonObject>

#include <algorithm>
#include <cmath>
#include <limits>

namespace tfd::som {

namespace {

// The direction through a texel centre of a cube-map face (the inverse of cubeMapAddress).
QVector3D cubeDirection(int face, float s, float t) {
    const float sc = 2.f * s - 1.f, tc = 2.f * t - 1.f;
    switch (face) {
        case 0: return {1.f, -tc, -sc};
        case 1: return {-1.f, -tc, sc};
        case 2: return {sc, 1.f, tc};
        case 3: return {sc, -1.f, -tc};
        case 4: return {sc, -tc, 1.f};
        default: return {-sc, -tc, -1.f};
    }
}

}  // namespace

void registerMapKind() {
    TransferFunction::registerKind(MapTransferFunction::kindName(), [](const QJsonObject& json, QString* error) {
        return std::unique_ptr<TransferFunction>(MapTransferFunction::fromJsonMap(json, error));
    });
}

MapTransferFunction::MapTransferFunction(SomTopology::Kind kind, QString coordinatesId, int resolution)
    : m_kind(kind),
      m_res(std::clamp(resolution > 0 ? resolution : defaultResolution(kind), 8, 512)),
      m_coordinatesId(std::move(coordinatesId)),
      m_texels(std::size_t(m_res) * std::size_t(m_res) * (kind == SomTopology::Kind::Grid ? 1u : 6u)) {}

std::unique_ptr<TransferFunction> MapTransferFunction::clone() const { return std::make_unique<MapTransferFunction>(*this); }

QJsonObject MapTransferFunction::toJson() const {
    // 16 bits per channel, zlib-compressed: a 128 x 128 map of sparse Gaussians is a few kB.
    QByteArray raw(qsizetype(m_texels.size() * 8), Qt::Uninitialized);
    auto* out = reinterpret_cast<unsigned char*>(raw.data());
    auto put = [&](std::size_t at, float v) {
        const auto u = std::uint16_t(std::lround(std::clamp(v, 0.f, 1.f) * 65535.f));
        out[at] = static_cast<unsigned char>(u & 0xff);
        out[at + 1] = static_cast<unsigned char>(u >> 8);
    };
    for (std::size_t i = 0; i < m_texels.size(); ++i) {
        put(i * 8, m_texels[i].r);
        put(i * 8 + 2, m_texels[i].g);
        put(i * 8 + 4, m_texels[i].b);
        put(i * 8 + 6, m_texels[i].a);
    }
    return {{"kind", kindName()},
            {"map", m_kind == SomTopology::Kind::Grid ? QStringLiteral("grid") : QStringLiteral("sphere")},
            {"resolution", m_res},
            {"coordinates", m_coordinatesId},
            {"rgba16", QString::fromLatin1(qCompress(raw, 9).toBase64())}};
}

std::unique_ptr<MapTransferFunction> MapTransferFunction::fromJsonMap(const QJsonObject& json, QString* error) {
    auto fail = [&](const QString& m) {
        if (error) *error = m;
        return nullptr;
    };
    const QString map = json.value("map").toString();
    if (map != QLatin1String("grid") && map != QLatin1String("sphere"))
        return fail(tr("A map TF's \"map\" must be grid or sphere, not \"%1\".").arg(map));
    const int res = json.value("resolution").toInt();
    if (res < 8 || res > 512) return fail(tr("A map TF's resolution %1 is outside 8 to 512.").arg(res));
    auto tf = std::make_unique<MapTransferFunction>(map == QLatin1String("grid") ? SomTopology::Kind::Grid : SomTopology::Kind::Sphere,
                                                    json.value("coordinates").toString(), res);
    const QByteArray raw = qUncompress(QByteArray::fromBase64(json.value("rgba16").toString().toLatin1()));
    if (raw.size() != qsizetype(tf->m_texels.size() * 8))
        return fail(tr("A map TF holds %1 bytes of texels where %2 are needed.").arg(raw.size()).arg(tf->m_texels.size() * 8));
    const auto* in = reinterpret_cast<const unsigned char*>(raw.constData());
    auto get = [&](std::size_t at) { return float(unsigned(in[at]) | (unsigned(in[at + 1]) << 8)) / 65535.f; };
    for (std::size_t i = 0; i < tf->m_texels.size(); ++i) tf->m_texels[i] = {get(i * 8), get(i * 8 + 2), get(i * 8 + 4), get(i * 8 + 6)};
    return tf;
}

bool MapTransferFunction::equals(const TransferFunction& other) const {
    const auto* o = dynamic_cast<const MapTransferFunction*>(&other);
    return o && o->m_kind == m_kind && o->m_res == m_res && o->m_coordinatesId == m_coordinatesId && o->m_texels == m_texels;
}

QVector3D MapTransferFunction::texelPosition(int i) const {
    const int face = i / (m_res * m_res), rem = i % (m_res * m_res);
    const float s = (float(rem % m_res) + 0.5f) / float(m_res),
                t = (float(rem / m_res) + 0.5f) / float(m_res);  // NOLINT(bugprone-integer-division): the row index, meant
    if (m_kind == SomTopology::Kind::Grid) return {s, t, 0.f};
    return cubeDirection(face, s, t).normalized();
}

Rgba MapTransferFunction::lookup(const QVector3D& p) const {
    return lookupTexels(m_texels, m_res, m_kind == SomTopology::Kind::Grid ? CoordinateLookup::Space::Plane : CoordinateLookup::Space::Sphere, p);
}

Classification MapTransferFunction::classify(const ClassifyContext& context) const {
    const auto field = context.derived ? context.derived->find<DerivedField>(MapCoordinates::derivedKey(m_coordinatesId)) : nullptr;
    if (!field)
        return Classification::refused(tr("the voxels' map coordinates (%1) are not computed for this volume: train the map, "
                                          "or open the session that holds them.")
                                           .arg(m_coordinatesId));
    CoordinateLookup lookup;
    lookup.space = m_kind == SomTopology::Kind::Grid ? CoordinateLookup::Space::Plane : CoordinateLookup::Space::Sphere;
    lookup.coordinates = field;
    lookup.resolution = m_res;
    lookup.texels = m_texels;
    return lookup;
}

float MapTransferFunction::gaussianOpacity(SomTopology::Kind kind, const MapGaussian& g, const QVector3D& p) {
    float d;
    if (kind == SomTopology::Kind::Grid) {
        d = QVector2D(p.x() - g.centre.x(), p.y() - g.centre.y()).length();
    } else {
        const float c = std::clamp(QVector3D::dotProduct(p.normalized(), g.centre.normalized()), -1.f, 1.f);
        d = std::acos(c);
    }
    const float sigma = std::max(g.sigma, 1e-4f);
    return std::clamp(g.k, 0.f, 1.f) * std::exp(-d * d / (2.f * sigma * sigma));
}

Rgba MapTransferFunction::compose(const Rgba& cur, const Rgba& add) {
    const float a = 1.f - (1.f - cur.a) * (1.f - add.a);
    const float wsum = cur.a + add.a;
    if (wsum <= 0.f) return {cur.r, cur.g, cur.b, a};
    return {(cur.a * cur.r + add.a * add.r) / wsum, (cur.a * cur.g + add.a * add.g) / wsum, (cur.a * cur.b + add.a * add.b) / wsum, a};
}

float MapTransferFunction::blendedAlpha(float a) { return std::log(1.f + 200.f * std::clamp(a, 0.f, 1.f)) / std::log(201.f); }

Rgba MapTransferFunction::sourceColour(const MapColouring& c, SomTopology::Kind kind, const QVector3D& p, const SomMap* map) {
    switch (c.source) {
        case MapColourSource::Constant: return {float(c.colour.redF()), float(c.colour.greenF()), float(c.colour.blueF()), 1.f};
        case MapColourSource::MapCoordinates:
            if (kind == SomTopology::Kind::Grid) return {p.x(), p.y(), 1.f - 0.5f * (p.x() + p.y()), 1.f};
            return {0.5f * (p.x() + 1.f), 0.5f * (p.y() + 1.f), 0.5f * (p.z() + 1.f), 1.f};
        case MapColourSource::WeightElements: {
            if (!map) return {0.5f, 0.5f, 0.5f, 1.f};
            const std::vector<float> w = interpolateMapWeights(*map, p);
            auto el = [&](int i) { return i >= 0 && i < int(w.size()) ? std::clamp(w[std::size_t(i)], 0.f, 1.f) : 0.f; };
            return {el(c.elements[0]), el(c.elements[1]), el(c.elements[2]), 1.f};
        }
        case MapColourSource::ColourMap: {
            const ColourMap* colours = ColourMap::byId(c.colourMap);
            if (!map || !colours) return {0.5f, 0.5f, 0.5f, 1.f};
            const std::vector<float> w = interpolateMapWeights(*map, p);
            const int e = c.elements[0];
            const Rgb rgb = colours->at(e >= 0 && e < int(w.size()) ? std::clamp(double(w[std::size_t(e)]), 0.0, 1.0) : 0.0);
            return {rgb[0], rgb[1], rgb[2], 1.f};
        }
    }
    return {};
}

MapTransferFunction MapTransferFunction::withGaussian(const MapGaussian& g, const MapColouring& colouring, const SomMap* map) const {
    MapTransferFunction out = *this;
    for (int i = 0; i < texelCount(); ++i) {
        const QVector3D p = texelPosition(i);
        const float a = gaussianOpacity(m_kind, g, p);
        if (a < 1e-5f) continue;
        Rgba c = sourceColour(colouring, m_kind, p, map);
        c.a = a;
        out.m_texels[std::size_t(i)] = compose(m_texels[std::size_t(i)], c);
    }
    return out;
}

std::vector<float> interpolateMapWeights(const SomMap& map, const QVector3D& p) {
    const SomTopology& t = map.topology();
    const int n = map.dimension();
    std::vector<float> out(std::size_t(n), 0.f);
    if (t.kind() == SomTopology::Kind::Grid) {
        const float fx = std::clamp(p.x(), 0.f, 1.f) * float(t.width() - 1), fy = std::clamp(p.y(), 0.f, 1.f) * float(t.height() - 1);
        const int x0 = std::min(int(fx), t.width() - 2), y0 = std::min(int(fy), t.height() - 2);
        const float tx = fx - float(x0), ty = fy - float(y0);
        const int c00 = y0 * t.width() + x0;
        for (int a = 0; a < n; ++a) {
            const float top = map.weight(c00, a) + (map.weight(c00 + 1, a) - map.weight(c00, a)) * tx;
            const float bottom = map.weight(c00 + t.width(), a) + (map.weight(c00 + t.width() + 1, a) - map.weight(c00 + t.width(), a)) * tx;
            out[std::size_t(a)] = top + (bottom - top) * ty;
        }
        return out;
    }
    // Sphere: the three nearest nodes, weighted by inverse angular distance.
    const QVector3D u = p.normalized();
    int best[3] = {0, 0, 0};
    float dots[3] = {-2.f, -2.f, -2.f};
    for (int c = 0; c < t.cellCount(); ++c) {
        const float d = QVector3D::dotProduct(u, t.position(c));
        for (int k = 0; k < 3; ++k)
            if (d > dots[k]) {
                for (int m = 2; m > k; --m) {
                    dots[m] = dots[m - 1];
                    best[m] = best[m - 1];
                }
                dots[k] = d;
                best[k] = c;
                break;
            }
    }
    float wsum = 0.f, w[3];
    for (int k = 0; k < 3; ++k) {
        w[k] = 1.f / (std::acos(std::clamp(dots[k], -1.f, 1.f)) + 1e-4f);
        wsum += w[k];
    }
    for (int a = 0; a < n; ++a) {
        float v = 0.f;
        for (int k = 0; k < 3; ++k) v += w[k] * map.weight(best[k], a);
        out[std::size_t(a)] = v / wsum;
    }
    return out;
}

}  // namespace tfd::som
