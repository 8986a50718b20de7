#include "CutOptions.h"
#include "CliOutput.h"

#include <QStringList>

#include <cmath>

namespace cli {

std::optional<CropRequest> parseCrop(const QString& value, bool outside, QString* error) {
    const QStringList parts = value.split(QLatin1Char(','));
    CropRequest r;
    r.outside = outside;
    bool ok = parts.size() == 6;
    for (int i = 0; ok && i < 6; ++i) r.range[std::size_t(i)] = parts[i].trimmed().toInt(&ok);
    if (!ok) {
        *error = text("--crop takes six voxel indices x0,x1,y0,y1,z0,z1 (first and last voxel kept along each axis), not \"%1\".").arg(value);
        return std::nullopt;
    }
    return r;
}

std::optional<tfd::CropBox> cropBoxFor(const CropRequest& request, const std::array<int, 3>& dims, QString* error) {
    static const char* const axes[3] = {"x", "y", "z"};
    for (int a = 0; a < 3; ++a) {
        const int first = request.range[std::size_t(2 * a)], last = request.range[std::size_t(2 * a + 1)];
        const int size = dims[std::size_t(a)];
        if (first < 0 || last >= size || first > last) {
            *error = text("--crop's %1 range %2-%3 does not fit the volume's %4 voxels along %1 (0-%5, first <= last).")
                         .arg(QLatin1String(axes[a]))
                         .arg(first)
                         .arg(last)
                         .arg(size)
                         .arg(size - 1);
            return std::nullopt;
        }
    }
    tfd::CropBox box = tfd::CropBox::fromVoxelRange(request.range, dims);
    box.keepInside = !request.outside;
    return box;
}

std::optional<tfd::ClippingPlanes> parsePlanes(const QStringList& values, const QString& remove, QString* error) {
    tfd::ClippingPlanes planes;
    if (remove != QLatin1String("any") && remove != QLatin1String("all")) {
        *error = text("--planes-remove is any (a voxel goes when any plane removes it) or all (only when every plane does), not \"%1\".").arg(remove);
        return std::nullopt;
    }
    planes.combination = remove == QLatin1String("all") ? tfd::ClippingPlanes::Combination::AllRemove : tfd::ClippingPlanes::Combination::AnyRemoves;
    if (values.size() > tfd::ClippingPlanes::kMaxPlanes) {
        *error = text("--plane is given %1 times; at most %2 planes cut.").arg(values.size()).arg(tfd::ClippingPlanes::kMaxPlanes);
        return std::nullopt;
    }
    planes.planes.clear();
    for (const QString& value : values) {
        const QStringList parts = value.split(QLatin1Char(','));
        std::array<double, 6> v{};
        bool ok = parts.size() == 6;
        for (int i = 0; ok && i < 6; ++i) {
            v[std::size_t(i)] = parts[i].trimmed().toDouble(&ok);
            ok = ok && std::isfinite(v[std::size_t(i)]);
        }
        const QVector3D point{float(v[0]), float(v[1]), float(v[2])}, normal{float(v[3]), float(v[4]), float(v[5])};
        if (!ok || normal.lengthSquared() < 1e-12f) {
            *error = text(
                         "--plane takes a point and a normal, x,y,z,nx,ny,nz (mm from the volume's centre; the normal points to the side removed, "
                         "not zero), not \"%1\".")
                         .arg(value);
            return std::nullopt;
        }
        tfd::ClippingPlane plane;
        plane.enabled = true;
        plane.normal = normal.normalized();
        plane.offset = QVector3D::dotProduct(point, plane.normal);
        planes.planes.push_back(plane);
    }
    if (planes.planes.empty()) planes.planes.emplace_back();
    planes.active = int(planes.planes.size()) - 1;
    return planes;
}

std::optional<tfd::IlluminationTerms> parseIllumination(const QString& occlusion, const QString& shadows, QString* error) {
    tfd::IlluminationTerms terms;
    auto strength = [&](const QString& value, const char* option, bool& on, float& level) {
        if (value.isEmpty()) return true;
        bool ok = false;
        const double v = value.toDouble(&ok);
        if (!ok || !(v >= 0.0 && v <= 1.0)) {
            *error = text("%1 takes a strength from 0 to 1, not \"%2\".").arg(QLatin1String(option), value);
            return false;
        }
        on = v > 0.0;
        level = float(v);
        return true;
    };
    if (!strength(occlusion, "--ao", terms.occlusion, terms.occlusionStrength) ||
        !strength(shadows, "--shadows", terms.shadows, terms.shadowStrength))
        return std::nullopt;
    return terms;
}

}  // namespace cli
