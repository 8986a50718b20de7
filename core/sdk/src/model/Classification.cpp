#include "tfd/Classification.h"
#include "tfd/LabelMap.h"

#include "tfd/Parallel.h"
#include "tfd/Translate.h"

#include <QCoreApplication>

#include <algorithm>
#include <cmath>
#include <limits>

namespace tfd {

namespace {

QString tr(const char* text) { return translateFirst({"tfd::Classification", "tfd"}, text); }

Rgba lerp(const Rgba& a, const Rgba& b, float f) {
    return {a.r + (b.r - a.r) * f, a.g + (b.g - a.g) * f, a.b + (b.b - a.b) * f, a.a + (b.a - a.a) * f};
}

float smoothStep(float e0, float e1, float x) {
    const float t = std::clamp((x - e0) / (e1 - e0), 0.f, 1.f);
    return t * t * (3.f - 2.f * t);
}

QString checkAxis(const TableAxis& axis, const Volume& volume, const char* name) {
    if (axis.derived) {
        if (axis.derived->dimensions() != volume.dimensions()) return tr("its %1 axis reads derived data of another grid").arg(QLatin1String(name));
    } else if (axis.field < 0 || axis.field >= volume.fieldCount()) {
        return tr("its %1 axis reads field %2, which the volume does not have").arg(QLatin1String(name)).arg(axis.field);
    }
    if (!(axis.range.span() > 0) || !std::isfinite(axis.range.min) || !std::isfinite(axis.range.max))
        return tr("its %1 axis has an empty range").arg(QLatin1String(name));
    return {};
}

}  // namespace

ValueRange TableAxis::dataRange(const Volume& volume) const {
    if (derived) return derived->range(0);
    return volume.field(field).range();
}

double TableAxis::valueAt(const Volume& volume, std::size_t voxel) const {
    if (derived) return derived->value(voxel, 0);
    return volume.field(field).value(voxel);
}

Rgba lookupTexels(const std::vector<Rgba>& texels, int res, CoordinateLookup::Space space, const QVector3D& p) {
    if (res <= 0 || texels.empty()) return {};
    int face = 0;
    float s = p.x(), t = p.y();
    if (space == CoordinateLookup::Space::Sphere) cubeMapAddress(p, face, s, t);
    const float fx = std::clamp(s * float(res) - 0.5f, 0.f, float(res - 1));
    const float fy = std::clamp(t * float(res) - 0.5f, 0.f, float(res - 1));
    const int x0 = std::min(int(fx), res - 1), y0 = std::min(int(fy), res - 1);
    const int x1 = std::min(x0 + 1, res - 1), y1 = std::min(y0 + 1, res - 1);
    const std::size_t base = std::size_t(face) * std::size_t(res) * std::size_t(res);
    auto at = [&](int x, int y) -> const Rgba& { return texels[base + std::size_t(y) * std::size_t(res) + std::size_t(x)]; };
    const float tx = fx - float(x0), ty = fy - float(y0);
    return lerp(lerp(at(x0, y0), at(x1, y0), tx), lerp(at(x0, y1), at(x1, y1), tx), ty);
}

Rgba CoordinateLookup::lookup(const QVector3D& p) const { return lookupTexels(texels, resolution, space, p); }

Rgba CoordinateLookup::classify(const float c[3]) const {
    float fade;
    Rgba rgba;
    if (space == Space::Sphere) {
        const QVector3D v(2.f * c[0] - 1.f, 2.f * c[1] - 1.f, 2.f * c[2] - 1.f);
        fade = smoothStep(0.25f, 0.75f, v.length());
        if (fade <= 0.f) return {};
        rgba = lookup(v);
    } else {
        fade = smoothStep(0.25f, 0.75f, c[2]);
        if (fade <= 0.f) return {};
        rgba = lookup(QVector3D(c[0], c[1], 0.f));
    }
    rgba.a *= fade;
    return rgba;
}

Classification Classification::refused(const QString& reason) {
    Classification c;
    c.m_refusal = reason;
    return c;
}

Classification::Kind Classification::kind() const {
    if (!m_value) return Kind::Refused;
    return Kind(m_value->index());
}

QString Classification::kindName(Kind kind) {
    switch (kind) {
        case Kind::Table1D: return tr("1D table");
        case Kind::Table2D: return tr("2D table");
        case Kind::CoordinateLookup: return tr("coordinate lookup");
        case Kind::VoxelColours: return tr("per-voxel colours");
        case Kind::LabelMap: return tr("label map");
        case Kind::Refused: return tr("refused");
    }
    return {};
}

ValidatedClassification ValidatedClassification::of(Classification classification, const Volume& volume) {
    QString problem = classification.validate(volume);
    return {std::move(classification), std::move(problem)};
}

QString Classification::validate(const Volume& volume) const {
    if (!m_value) return m_refusal;
    if (volume.fieldCount() == 0) return tr("the volume has no field");
    if (const auto* t = as<Table1D>()) {
        if (t->table.size() < 2) return tr("its table has fewer than two entries");
        return checkAxis(t->axis, volume, "value");
    }
    if (const auto* t = as<Table2D>()) {
        if (t->width < 2 || t->height < 2 || t->table.size() != std::size_t(t->width) * std::size_t(t->height))
            return tr("its %1 x %2 table holds %3 entries").arg(t->width).arg(t->height).arg(t->table.size());
        if (QString why = checkAxis(t->x, volume, "x"); !why.isEmpty()) return why;
        return checkAxis(t->y, volume, "y");
    }
    if (const auto* l = as<CoordinateLookup>()) {
        if (!l->coordinates || l->coordinates->dimensions() != volume.dimensions() || l->coordinates->components() != 3 ||
            l->coordinates->storage() != DerivedField::Storage::UInt16)
            return tr("its per-voxel coordinates do not fit the volume (three 16-bit components per voxel are needed)");
        const std::size_t faces = l->space == CoordinateLookup::Space::Sphere ? 6 : 1;
        if (l->resolution < 1 || l->texels.size() != faces * std::size_t(l->resolution) * std::size_t(l->resolution))
            return tr("its lookup texture holds %1 texels for resolution %2").arg(l->texels.size()).arg(l->resolution);
        return {};
    }
    if (const auto* v = as<VoxelColours>()) {
        if (!v->rgba || v->rgba->size() != volume.voxelCount()) return tr("its per-voxel colours do not cover the volume");
    }
    if (const auto* l = as<LabelMap>()) {
        if (!l->surface || l->surface->dimensions() != volume.dimensions()) return tr("its labels are not on the volume's grid");
        if (l->entries < 2 || l->rows.size() != std::size_t(labels::kMaxRows) * std::size_t(l->entries))
            return tr("its label tables hold %1 entries, not %2 rows of %3").arg(l->rows.size()).arg(labels::kMaxRows).arg(l->entries);
        return checkAxis(l->axis, volume, "value");
    }
    return {};
}

void cubeMapAddress(const QVector3D& d, int& face, float& s, float& t) {
    const float ax = std::abs(d.x()), ay = std::abs(d.y()), az = std::abs(d.z());
    float sc, tc, ma;
    if (ax >= ay && ax >= az) {
        ma = ax;
        face = d.x() >= 0 ? 0 : 1;
        sc = d.x() >= 0 ? -d.z() : d.z();
        tc = -d.y();
    } else if (ay >= az) {
        ma = ay;
        face = d.y() >= 0 ? 2 : 3;
        sc = d.x();
        tc = d.y() >= 0 ? d.z() : -d.z();
    } else {
        ma = az;
        face = d.z() >= 0 ? 4 : 5;
        sc = d.z() >= 0 ? d.x() : -d.x();
        tc = -d.y();
    }
    ma = std::max(ma, 1e-20f);
    s = 0.5f * (sc / ma + 1.f);
    t = 0.5f * (tc / ma + 1.f);
}

VoxelColours evaluatePerVoxel(const CoordinateLookup& lookup) {
    VoxelColours out;
    if (!lookup.coordinates) return out;
    const DerivedField& c = *lookup.coordinates;
    auto rgba = std::make_shared<std::vector<std::array<std::uint8_t, 4>>>(c.voxelCount());
    auto to8 = [](float v) { return std::uint8_t(std::lround(std::clamp(v, 0.f, 1.f) * 255.f)); };
    const std::uint16_t* words = c.words();
    const int n = int(std::min<std::size_t>(c.voxelCount(), std::size_t(std::numeric_limits<int>::max())));
    detail::parallelFor(n, detail::threadCount(), [&](int begin, int end) {
        for (int i = begin; i < end; ++i) {
            const std::size_t v = std::size_t(i);
            const float p[3] = {float(words[v * 3]) * (1.f / 65535.f), float(words[v * 3 + 1]) * (1.f / 65535.f),
                                float(words[v * 3 + 2]) * (1.f / 65535.f)};
            const Rgba x = lookup.classify(p);
            (*rgba)[v] = {to8(x.r), to8(x.g), to8(x.b), to8(x.a)};
        }
    });
    out.rgba = std::move(rgba);
    return out;
}

}  // namespace tfd
