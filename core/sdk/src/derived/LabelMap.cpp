#include "tfd/LabelMap.h"

#include "tfd/Parallel.h"

#include <QCryptographicHash>
#include <QJsonArray>
#include <QJsonObject>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <map>

namespace tfd::labels {

std::shared_ptr<DerivedField> makeLabelField(const Volume::Dimensions& dims, const std::vector<std::uint16_t>& values,
                                             const std::vector<Segment>& segments, const QString& source) {
    auto field = std::make_shared<DerivedField>(dims, 1, DerivedField::Storage::UInt16);
    field->setRange(0, {0.0, 65535.0});  // a word is its label value
    std::copy(values.begin(), values.end(), field->words());
    QJsonArray list;
    for (const Segment& s : segments)
        list.append(QJsonObject{{QStringLiteral("value"), s.value}, {QStringLiteral("name"), s.name}, {QStringLiteral("colour"), s.colour.name()}});
    // Its identity, for what is derived from it (the surfaces): the voxels' hash, so the same labels
    // read again, or restored with a session, are the same map.
    const QByteArray id = QCryptographicHash::hash(QByteArrayView(reinterpret_cast<const char*>(field->words()), qsizetype(values.size() * 2)),
                                                   QCryptographicHash::Sha1)
                              .toHex()
                              .left(16);
    field->meta = QJsonObject{
        {QStringLiteral("segments"), list}, {QStringLiteral("source"), source}, {QStringLiteral("id"), QString::fromLatin1(id)}};
    field->description = QStringLiteral("label map");
    field->persistent = true;
    return field;
}

std::vector<Segment> segmentsOf(const DerivedField& labels) {
    std::vector<Segment> out;
    for (const auto& v : labels.meta.value(QStringLiteral("segments")).toArray()) {
        const QJsonObject o = v.toObject();
        out.push_back({o.value(QStringLiteral("value")).toInt(), o.value(QStringLiteral("name")).toString(),
                       QColor(o.value(QStringLiteral("colour")).toString())});
    }
    std::sort(out.begin(), out.end(), [](const Segment& a, const Segment& b) { return a.value < b.value; });
    return out;
}

QString sourceOf(const DerivedField& labels) { return labels.meta.value(QStringLiteral("source")).toString(); }

QColor defaultColour(int index) {
    // Golden-angle hues at two saturations: neighbours in the list never look alike.
    const double hue = std::fmod(0.1 + double(index) * 0.61803398875, 1.0);
    return QColor::fromHsvF(float(hue), index % 2 ? 0.55f : 0.75f, 0.95f);
}

std::vector<std::pair<int, std::size_t>> voxelCounts(const DerivedField& labels) {
    std::vector<std::size_t> counts(65536, 0);
    const std::uint16_t* w = labels.words();
    for (std::size_t i = 0, n = labels.voxelCount(); i < n; ++i) ++counts[w[i]];
    std::vector<std::pair<int, std::size_t>> out;
    for (int v = 1; v < 65536; ++v)
        if (counts[std::size_t(v)]) out.emplace_back(v, counts[std::size_t(v)]);
    return out;
}

namespace {

// Fade's edges at voxel centres (LabelSurface::kFadeLow/High): fully in, fully out.
constexpr std::uint8_t kInsideAtLeast = 153, kOutsideAtMost = 102;

// One pass of the binomial kernel 1 4 6 4 1 along `axis`, zero beyond the faces, on all cores by
// slices of the other two axes.
void blurAxis(std::vector<std::uint16_t>& data, const Volume::Dimensions& d, int axis, const JobControl* control) {
    const std::size_t sx = 1, sy = std::size_t(d[0]), sz = std::size_t(d[0]) * std::size_t(d[1]);
    const std::size_t stride = axis == 0 ? sx : axis == 1 ? sy : sz;
    const int n = d[std::size_t(axis)];
    // The lines along `axis`: indexed by the other two coordinates.
    const int a = axis == 0 ? 1 : 0, b = axis == 2 ? 1 : 2;
    const std::size_t strideA = a == 0 ? sx : sy, strideB = b == 1 ? sy : sz;
    const int na = d[std::size_t(a)], nb = d[std::size_t(b)];
    detail::parallelFor(nb, detail::threadCount(), [&](int b0, int b1) {
        std::vector<std::uint16_t> line(std::size_t(n) + 4, 0);
        for (int jb = b0; jb < b1; ++jb) {
            if (control && control->isCancelled()) return;
            for (int ja = 0; ja < na; ++ja) {
                const std::size_t base = std::size_t(ja) * strideA + std::size_t(jb) * strideB;
                for (int i = 0; i < n; ++i) line[std::size_t(i) + 2] = data[base + std::size_t(i) * stride];
                for (int i = 0; i < n; ++i) {
                    const std::uint16_t* l = &line[std::size_t(i)];
                    data[base + std::size_t(i) * stride] = std::uint16_t(l[0] + 4 * l[1] + 6 * l[2] + 4 * l[3] + l[4]);
                }
            }
        }
    });
    if (control) control->throwIfCancelled();
}

}  // namespace

// Every voxel (x, y, z, index) on all cores, a range of slices per worker, each worker with its
// own weights per row (kMaxRows, to be left zero after each use). Stops early when cancelled.
template <class Visit>
void forEachVoxelWithRowWeights(const Volume::Dimensions& d, const JobControl* control, Visit&& visit) {
    const std::size_t sy = std::size_t(d[0]), sz = std::size_t(d[0]) * std::size_t(d[1]);
    detail::parallelFor(d[2], detail::threadCount(), [&](int z0, int z1) {
        std::vector<float> weightOfRow(kMaxRows, 0.f);
        for (int z = z0; z < z1; ++z) {
            if (control && control->isCancelled()) return;
            for (int y = 0; y < d[1]; ++y)
                for (int x = 0; x < d[0]; ++x) visit(x, y, z, std::size_t(x) + std::size_t(y) * sy + std::size_t(z) * sz, weightOfRow);
        }
    });
}

// Where two visible rows come within two voxels of each other: each labelled voxel's other row
// there (the one weighing most; kept only next to it) and the share of the lower of the two rows,
// each row's indicator weighed by the binomial kernel 1 4 6 4 1 along each axis (the membership's
// blur). A cell whose
// nearest voxel has no other row within two voxels has all its corners in one row; one whose
// nearest has one has every corner within reach of it, so every corner carries the pair's share.
void LabelSurface::findWhereLabelsMeet(LabelSurface& surface, const JobControl* control) {
    const auto& rm = surface.m_rowAndMembership;
    const Volume::Dimensions d = surface.m_dims;
    const int nx = d[0], ny = d[1], nz = d[2];
    const std::size_t sy = std::size_t(nx), sz = std::size_t(nx) * std::size_t(ny);
    std::vector<std::array<std::uint8_t, 2>> meeting(rm.size(), {0, 255});  // dropped below if no labels meet
    std::atomic<bool> any{false};
    constexpr float kBinomial[5] = {1.f, 4.f, 6.f, 4.f, 1.f};
    forEachVoxelWithRowWeights(d, control, [&](int x, int y, int z, std::size_t i, std::vector<float>& weightOfRow) {
        const std::uint8_t own = rm[i][0];
        if (!own) return;
        std::uint8_t other = 0;
        float otherWeight = 0.f;
        bool adjacent = false;  // a voxel of another visible row among the 26 neighbours
        for (int dz = -2; dz <= 2; ++dz) {
            const std::size_t zz = std::size_t(std::clamp(z + dz, 0, nz - 1)) * sz;
            for (int dy = -2; dy <= 2; ++dy) {
                const std::size_t yy = zz + std::size_t(std::clamp(y + dy, 0, ny - 1)) * sy;
                for (int dx = -2; dx <= 2; ++dx) {
                    const std::uint8_t r = rm[yy + std::size_t(std::clamp(x + dx, 0, nx - 1))][0];
                    const float total = weightOfRow[r] += kBinomial[dx + 2] * kBinomial[dy + 2] * kBinomial[dz + 2];
                    if (r && r != own && total > otherWeight) otherWeight = total, other = r;
                    adjacent = adjacent || (r && r != own && std::abs(dx) <= 1 && std::abs(dy) <= 1 && std::abs(dz) <= 1);
                }
            }
        }
        const float ownWeight = weightOfRow[own];
        for (int dz = -2; dz <= 2; ++dz) {
            const std::size_t zz = std::size_t(std::clamp(z + dz, 0, nz - 1)) * sz;
            for (int dy = -2; dy <= 2; ++dy) {
                const std::size_t yy = zz + std::size_t(std::clamp(y + dy, 0, ny - 1)) * sy;
                for (int dx = -2; dx <= 2; ++dx) weightOfRow[rm[yy + std::size_t(std::clamp(x + dx, 0, nx - 1))][0]] = 0.f;
            }
        }
        if (!other) return;
        any = true;
        const float own01 = ownWeight / (ownWeight + otherWeight);
        // The other row is named only next to it (where a cell's corners can differ, so
        // the renderers blend no further than they need); the share, as a corner's,
        // wherever it is within reach.
        meeting[i] = {adjacent ? other : std::uint8_t(0), std::uint8_t(std::lround(255.f * (own < other ? own01 : 1.f - own01)))};
    });
    if (control) control->throwIfCancelled();
    if (any) surface.m_meeting = std::move(meeting);
}

std::shared_ptr<LabelSurface> LabelSurface::build(const DerivedField& labels, const Volume::Vector3& spacing,
                                                  const std::vector<std::uint8_t>& rowOfValue, const JobControl* control) {
    auto surface = std::make_shared<LabelSurface>();
    const Volume::Dimensions d = labels.dimensions();
    surface->m_dims = d;
    const std::size_t n = labels.voxelCount();
    const std::uint16_t* values = labels.words();
    auto rowOf = [&](std::size_t i) { return values[i] < rowOfValue.size() ? rowOfValue[values[i]] : std::uint8_t(0); };
    // The indicator, blurred along x, y and z: at most 16^3 = 4096, in 16 bits.
    std::vector<std::uint16_t> blurred(n);
    for (std::size_t i = 0; i < n; ++i) blurred[i] = rowOf(i) ? 1 : 0;
    for (int axis = 0; axis < 3; ++axis) blurAxis(blurred, d, axis, control);
    auto& rm = surface->m_rowAndMembership;
    rm.resize(n);
    const int nx = d[0], ny = d[1], nz = d[2];
    const std::size_t sy = std::size_t(nx), sz = std::size_t(nx) * std::size_t(ny);
    forEachVoxelWithRowWeights(d, control, [&](int x, int y, int z, std::size_t i, std::vector<float>& weightOfRow) {
        std::uint8_t m = std::uint8_t((std::uint32_t(blurred[i]) * 255u + 2048u) / 4096u);
        std::uint8_t row = rowOf(i);
        // A labelled voxel's centre stays inside the surface and any other's outside,
        // so the blur moves the surface between voxel centres but never takes a thin
        // label (a one-voxel vessel, whose blurred peak is 0.14) away.
        m = row ? std::max(m, kInsideAtLeast) : std::min(m, kOutsideAtMost);
        if (!row && m > 0) {
            // Outside every visible label but inside the blur's reach: the visible
            // label that weighs most within two voxels, nearer voxels weighing more.
            std::uint8_t best = 0;
            float bestWeight = 0.f;
            for (int dz = -2; dz <= 2; ++dz) {
                const int zz = z + dz;
                if (zz < 0 || zz >= nz) continue;
                for (int dy = -2; dy <= 2; ++dy) {
                    const int yy = y + dy;
                    if (yy < 0 || yy >= ny) continue;
                    for (int dx = -2; dx <= 2; ++dx) {
                        const int xx = x + dx;
                        if (xx < 0 || xx >= nx) continue;
                        const std::uint8_t r = rowOf(std::size_t(xx) + std::size_t(yy) * sy + std::size_t(zz) * sz);
                        if (!r) continue;
                        const float w = float((3 - std::abs(dx)) * (3 - std::abs(dy)) * (3 - std::abs(dz)));
                        const float total = weightOfRow[r] += w;
                        if (total > bestWeight) bestWeight = total, best = r;
                    }
                }
            }
            // Clear only what was touched.
            for (int dz = -2; dz <= 2; ++dz)
                for (int dy = -2; dy <= 2; ++dy)
                    for (int dx = -2; dx <= 2; ++dx) {
                        const int xx = x + dx, yy = y + dy, zz = z + dz;
                        if (xx >= 0 && xx < nx && yy >= 0 && yy < ny && zz >= 0 && zz < nz)
                            weightOfRow[rowOf(std::size_t(xx) + std::size_t(yy) * sy + std::size_t(zz) * sz)] = 0.f;
                    }
            row = best;
        }
        rm[i] = {row, m};
    });
    if (control) control->throwIfCancelled();
    blurred = {};
    findWhereLabelsMeet(*surface, control);
    // Normals of the membership, by central differences per millimetre (one-sided at the faces).
    auto& normals = surface->m_normals;
    normals.assign(n, {128, 128, 128, 0});
    const float hx = float(spacing[0]), hy = float(spacing[1]), hz = float(spacing[2]);
    const float minSpacing = std::min({hx, hy, hz});
    detail::parallelFor(nz, detail::threadCount(), [&](int z0, int z1) {
        for (int z = z0; z < z1; ++z)
            for (int y = 0; y < ny; ++y)
                for (int x = 0; x < nx; ++x) {
                    const std::size_t i = std::size_t(x) + std::size_t(y) * sy + std::size_t(z) * sz;
                    auto m = [&](int xx, int yy, int zz) {
                        return float(rm[std::size_t(std::clamp(xx, 0, nx - 1)) + std::size_t(std::clamp(yy, 0, ny - 1)) * sy +
                                        std::size_t(std::clamp(zz, 0, nz - 1)) * sz][1]);
                    };
                    const float gx = (m(x + 1, y, z) - m(x - 1, y, z)) / (2.f * hx);
                    const float gy = (m(x, y + 1, z) - m(x, y - 1, z)) / (2.f * hy);
                    const float gz = (m(x, y, z + 1) - m(x, y, z - 1)) / (2.f * hz);
                    const float len = std::sqrt(gx * gx + gy * gy + gz * gz);
                    if (len <= 1e-6f) continue;
                    // The change per (smallest) voxel, as a fraction of the membership's range.
                    const float trust = std::clamp(len * minSpacing / 255.f / 0.1f, 0.f, 1.f);
                    auto enc = [](float c) { return std::uint8_t(std::lround(std::clamp(c * 0.5f + 0.5f, 0.f, 1.f) * 255.f)); };
                    normals[i] = {enc(gx / len), enc(gy / len), enc(gz / len), std::uint8_t(std::lround(trust * 255.f))};
                }
    });
    return surface;
}

}  // namespace tfd::labels
