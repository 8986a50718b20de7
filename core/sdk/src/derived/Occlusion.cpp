#include "tfd/Occlusion.h"

#include "tfd/JobRunner.h"
#include "tfd/Parallel.h"

#include <QCoreApplication>

#include <algorithm>
#include <atomic>
#include <cmath>

namespace tfd::derived {

QString occlusionKey(int field) { return QStringLiteral("occlusion:f%1").arg(field); }
QString occlusionKey(int field, int radius) { return QStringLiteral("occlusion:f%1:r%2").arg(field).arg(radius); }

namespace {

// A row offset of the sphere: the rows (y + dy, z + dz) it reads, and the half-width along x.
struct RowOffset {
    int dy, dz, halfWidth;
};

std::vector<RowOffset> sphereRows(int r) {
    std::vector<RowOffset> rows;
    for (int dz = -r; dz <= r; ++dz)
        for (int dy = -r; dy <= r; ++dy) {
            const int left = r * r - dy * dy - dz * dz;
            if (left >= 0) rows.push_back({dy, dz, int(std::floor(std::sqrt(double(left))))});
        }
    return rows;
}

}  // namespace

std::shared_ptr<DerivedField> computeOcclusion(const Volume& volume, const OcclusionParameters& p, JobControl* control) {
    const int r = std::clamp(p.radius, 1, 32);
    const ScalarField& field = volume.field(p.field);
    const std::vector<std::uint16_t>& words = field.normalised16();
    const auto& d = volume.dimensions();
    const int nx = d[0], ny = d[1], nz = d[2];
    const std::size_t plane = std::size_t(nx) * std::size_t(ny);
    std::vector<float> occupancy = p.occupancy;
    if (occupancy.size() != 65536) {
        occupancy.resize(65536);
        for (std::size_t i = 0; i < occupancy.size(); ++i) occupancy[i] = float(double(i) / 65535.0);
    }
    const std::vector<RowOffset> rows = sphereRows(r);
    std::size_t cells = 0;
    for (const RowOffset& row : rows) cells += std::size_t(2 * row.halfWidth + 1);
    const double perCell = 1.0 / double(cells);

    auto out = std::make_shared<DerivedField>(d, 1, DerivedField::Storage::UInt16);
    out->setRange(0, {0.0, 1.0});
    std::uint16_t* result = out->words();
    std::atomic<int> planesDone{0};
    std::atomic<bool> cancelled{false};
    const int workers = std::min(detail::threadCount(), std::max(1, nz));
    // Each worker sweeps its own planes in order with a ring of 2r + 1 planes of running sums along
    // x (entry x + 1 holds the sum of occupancy over [0, x]; double, so long rows lose nothing).
    detail::parallelFor(nz, workers, [&](int z0, int z1) {
        const int ringSize = 2 * r + 1;
        const std::size_t rowLength = std::size_t(nx) + 1;
        std::vector<double> ring(std::size_t(ringSize) * std::size_t(ny) * rowLength, 0.0);
        std::vector<int> held(std::size_t(ringSize), -1);  // which plane each slot holds
        auto planeSums = [&](int z) -> const double* {
            const std::size_t slot = std::size_t(((z % ringSize) + ringSize) % ringSize);
            double* sums = ring.data() + slot * std::size_t(ny) * rowLength;
            if (held[slot] != z) {
                held[slot] = z;
                const std::uint16_t* src = words.data() + std::size_t(z) * plane;
                for (int y = 0; y < ny; ++y) {
                    double* row = sums + std::size_t(y) * rowLength;
                    row[0] = 0.0;
                    for (int x = 0; x < nx; ++x) row[x + 1] = row[x] + double(occupancy[src[std::size_t(y) * std::size_t(nx) + std::size_t(x)]]);
                }
            }
            return sums;
        };
        std::vector<double> acc(plane);
        for (int z = z0; z < z1; ++z) {
            if (cancelled.load(std::memory_order_relaxed)) return;
            if (control && control->isCancelled()) {
                cancelled = true;
                return;
            }
            std::fill(acc.begin(), acc.end(), 0.0);
            for (int dz = -r; dz <= r; ++dz) {
                const int zz = z + dz;
                if (zz < 0 || zz >= nz) continue;  // outside the grid: empty
                const double* sums = planeSums(zz);
                for (const RowOffset& row : rows) {
                    if (row.dz != dz) continue;
                    for (int y = 0; y < ny; ++y) {
                        const int yy = y + row.dy;
                        if (yy < 0 || yy >= ny) continue;
                        const double* s = sums + std::size_t(yy) * rowLength;
                        double* a = acc.data() + std::size_t(y) * std::size_t(nx);
                        const int w = row.halfWidth;
                        for (int x = 0; x < nx; ++x) a[x] += s[std::min(x + w, nx - 1) + 1] - s[std::max(x - w, 0)];
                    }
                }
            }
            std::uint16_t* dst = result + std::size_t(z) * plane;
            for (std::size_t i = 0; i < plane; ++i) dst[i] = std::uint16_t(std::lround(std::clamp(acc[i] * perCell, 0.0, 1.0) * 65535.0));
            const int done = ++planesDone;
            if (control && z0 == 0) control->setProgress(double(done) / double(nz));  // one worker reports
        }
    });
    if (cancelled) throw JobCancelled();
    out->description = QCoreApplication::translate("tfd::derived", "occlusion (radius %1 voxels, occupancy: %2)").arg(r).arg(p.occupancyName);
    out->meta = QJsonObject{{"radius", r}, {"occupancy", p.occupancyName}, {"field", p.field}};
    out->persistent = true;
    return out;
}

std::shared_ptr<const DerivedField> occlusion(DerivedData* store, const std::shared_ptr<const Volume>& volume, const OcclusionParameters& p,
                                              JobControl* control) {
    if (!store) return computeOcclusion(*volume, p, control);
    const QString key = occlusionKey(p.field);
    if (auto have = store->find<DerivedField>(key))
        if (have->meta.value("radius").toInt() == std::clamp(p.radius, 1, 32) && have->meta.value("occupancy").toString() == p.occupancyName)
            return have;
    auto computed = computeOcclusion(*volume, p, control);
    store->insert(volume, key, computed);
    return computed;
}

namespace {

// The occlusion over the grid coarsened by 2: each coarse voxel the mean of the fine voxels'
// normalised words in its 2 x 2 x 2 block (a partial block at an odd end averages what it has),
// the ball at half the radius there, then each fine voxel interpolated at its place in the coarse
// grid (fine x at coarse x / 2 - 0.25, clamped to the grid).
std::shared_ptr<DerivedField> coarseOcclusion(const Volume& volume, int field, int radius, JobControl* control) {
    const auto& d = volume.dimensions();
    const std::array<int, 3> c{(d[0] + 1) / 2, (d[1] + 1) / 2, (d[2] + 1) / 2};
    const std::vector<std::uint16_t>& words = volume.field(field).normalised16();
    Volume coarse(Volume::Dimensions{c[0], c[1], c[2]});
    auto* means = coarse.addField(QStringLiteral("coarse"), ScalarType::UInt16).as<std::uint16_t>();
    detail::parallelFor(c[2], detail::threadCount(), [&](int z0, int z1) {
        for (int z = z0; z < z1; ++z)
            for (int y = 0; y < c[1]; ++y)
                for (int x = 0; x < c[0]; ++x) {
                    std::uint32_t sum = 0, n = 0;
                    for (int k = 2 * z; k < std::min(2 * z + 2, d[2]); ++k)
                        for (int j = 2 * y; j < std::min(2 * y + 2, d[1]); ++j)
                            for (int i = 2 * x; i < std::min(2 * x + 2, d[0]); ++i, ++n) sum += words[volume.index(i, j, k)];
                    means[coarse.index(x, y, z)] = std::uint16_t((sum + n / 2) / n);
                }
    });
    // The coarse field is normalised over its own range again: the occupancy maps that back.
    const ValueRange r = coarse.primary().range();
    OcclusionParameters p;
    p.radius = std::max(1, (radius + 1) / 2);
    p.occupancy.resize(65536);
    for (std::size_t i = 0; i < p.occupancy.size(); ++i) p.occupancy[i] = float((r.min + double(i) / 65535.0 * r.span()) / 65535.0);
    const auto low = computeOcclusion(coarse, p, control);
    const std::uint16_t* lw = low->words();
    auto out = std::make_shared<DerivedField>(d, 1, DerivedField::Storage::UInt16);
    out->setRange(0, {0.0, 1.0});
    std::uint16_t* result = out->words();
    auto at = [&](int axis, int fine, int& i0, int& i1, double& t) {
        const double u = std::clamp(0.5 * fine - 0.25, 0.0, double(c[std::size_t(axis)] - 1));
        i0 = int(std::floor(u));
        i1 = std::min(i0 + 1, c[std::size_t(axis)] - 1);
        t = u - i0;
    };
    detail::parallelFor(d[2], detail::threadCount(), [&](int z0, int z1) {
        for (int z = z0; z < z1; ++z) {
            int k0, k1;
            double tz;
            at(2, z, k0, k1, tz);
            for (int y = 0; y < d[1]; ++y) {
                int j0, j1;
                double ty;
                at(1, y, j0, j1, ty);
                for (int x = 0; x < d[0]; ++x) {
                    int i0, i1;
                    double tx;
                    at(0, x, i0, i1, tx);
                    auto w = [&](int i, int j, int k) { return double(lw[coarse.index(i, j, k)]); };
                    const double a = (1 - tx) * w(i0, j0, k0) + tx * w(i1, j0, k0), b = (1 - tx) * w(i0, j1, k0) + tx * w(i1, j1, k0);
                    const double e = (1 - tx) * w(i0, j0, k1) + tx * w(i1, j0, k1), f = (1 - tx) * w(i0, j1, k1) + tx * w(i1, j1, k1);
                    const double v = (1 - tz) * ((1 - ty) * a + ty * b) + tz * ((1 - ty) * e + ty * f);
                    result[volume.index(x, y, z)] = std::uint16_t(std::lround(std::clamp(v, 0.0, 65535.0)));
                }
            }
        }
    });
    out->description = QCoreApplication::translate("tfd::derived", "occlusion (radius %1 voxels, over a grid coarsened by 2)").arg(radius);
    out->meta = QJsonObject{{"radius", radius}, {"occupancy", QStringLiteral("value")}, {"field", field}, {"coarse", true}};
    out->persistent = true;
    return out;
}

}  // namespace

std::shared_ptr<const DerivedField> occlusionAtRadius(DerivedData* store, const std::shared_ptr<const Volume>& volume, int field, int radius,
                                                      JobControl* control) {
    radius = std::clamp(radius, 1, 32);
    const QString key = occlusionKey(field, radius);
    if (store)
        if (auto have = store->find<DerivedField>(key)) return have;
    std::shared_ptr<DerivedField> computed;
    if (radius >= kCoarseOcclusionRadius) {
        computed = coarseOcclusion(*volume, field, radius, control);
    } else {
        OcclusionParameters p;
        p.field = field;
        p.radius = radius;
        computed = computeOcclusion(*volume, p, control);
    }
    if (store) store->insert(volume, key, computed);
    return computed;
}

std::shared_ptr<const DerivedField> anyOcclusion(DerivedData* store, const std::shared_ptr<const Volume>& volume, int field, JobControl* control) {
    if (store)
        if (auto have = store->find<DerivedField>(occlusionKey(field))) return have;
    OcclusionParameters p;
    p.field = field;
    return occlusion(store, volume, p, control);
}

}  // namespace tfd::derived
