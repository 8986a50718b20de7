#pragma once
// What the label tests share (plugins/labels/tests, the GL tests): a volume with a voxelised sphere for a label, the silhouette of a
// render measured against the analytic circle of that sphere, and label fields on a volume.

#include "tfd/CpuRenderer.h"
#include "tfd/LabelMap.h"
#include "tfd/ViewState.h"
#include "tfd/Volume.h"

#include <QImage>
#include <QMatrix4x4>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

namespace tfd::labels::test {

// A cube of `size` voxels (1 mm) whose value rises along x, and label 1 on the voxels whose
// centres lie within `radius` mm of the centre.
struct SphereScene {
    std::shared_ptr<Volume> volume;
    std::shared_ptr<DerivedField> labels;
    double radius = 0;
};

inline SphereScene sphereScene(int size, double radius) {
    SphereScene s;
    s.radius = radius;
    s.volume = std::make_shared<Volume>(Volume::Dimensions{size, size, size});
    auto* v = s.volume->addField(QStringLiteral("value"), ScalarType::UInt16).as<std::uint16_t>();
    std::vector<std::uint16_t> values(s.volume->voxelCount(), 0);
    const double c = 0.5 * (size - 1);
    for (int z = 0; z < size; ++z)
        for (int y = 0; y < size; ++y)
            for (int x = 0; x < size; ++x) {
                const std::size_t i = s.volume->index(x, y, z);
                v[i] = std::uint16_t(x * 100);
                values[i] = std::hypot(x - c, y - c, z - c) <= radius ? 1 : 0;
            }
    s.volume->field(0).invalidateStatistics();
    s.labels = makeLabelField(s.volume->dimensions(), values, {{1, QStringLiteral("sphere"), QColor(255, 255, 255)}}, QStringLiteral("sphere"));
    return s;
}

// How far the drawn silhouette strays from the analytic circle of a sphere of `radius` mm at the
// volume's centre, in pixels: each boundary pixel's distance from the projected centre against the
// circle's radius. `inside` tells a pixel of the sphere from the background.
struct Silhouette {
    double analyticRadius = 0, meanRadius = 0, maxDeviation = 0, rmsDeviation = 0;
    int boundaryPixels = 0;
};

template <class Inside>
Silhouette measureSilhouette(const QImage& image, const Volume& volume, const ViewState& view, double radius, Inside&& inside) {
    Silhouette out;
    const VolumeFrame frame(volume);
    const float aspect = float(image.width()) / float(image.height());
    const QMatrix4x4 viewM = view.camera.viewMatrix(frame.radius);
    const QMatrix4x4 toNdc = view.camera.projectionMatrix(frame.radius, aspect) * viewM;
    auto pixelOf = [&](const QVector3D& p) {
        const QVector3D ndc = toNdc.map(p);
        return QPointF((ndc.x() + 1.0) * 0.5 * image.width(), (1.0 - ndc.y()) * 0.5 * image.height());
    };
    // The circle of tangency seen from the eye (a perspective camera sees less than the equator).
    const QVector3D eye = viewM.inverted().map(QVector3D(0, 0, 0));
    const double d = double(eye.length()), r = radius;
    const QVector3D centre = eye * float(r * r / (d * d));
    const double rho = r * std::sqrt(std::max(0.0, 1.0 - r * r / (d * d)));
    QVector3D up = QVector3D::crossProduct(eye.normalized(), QVector3D(0, 0, 1));
    if (up.length() < 1e-3f) up = QVector3D::crossProduct(eye.normalized(), QVector3D(0, 1, 0));
    up.normalize();
    const QPointF c = pixelOf(centre);
    const QPointF edge = pixelOf(centre + up * float(rho));
    out.analyticRadius = std::hypot(edge.x() - c.x(), edge.y() - c.y());
    double sum = 0, sum2 = 0;
    for (int y = 1; y + 1 < image.height(); ++y)
        for (int x = 1; x + 1 < image.width(); ++x) {
            if (!inside(image.pixel(x, y))) continue;
            if (inside(image.pixel(x - 1, y)) && inside(image.pixel(x + 1, y)) && inside(image.pixel(x, y - 1)) && inside(image.pixel(x, y + 1)))
                continue;
            // The boundary between this pixel's centre and the outside one: half a pixel out.
            const double dist = std::hypot(x + 0.5 - c.x(), y + 0.5 - c.y()) + 0.5;
            const double dev = dist - out.analyticRadius;
            sum += dist;
            sum2 += dev * dev;
            out.maxDeviation = std::max(out.maxDeviation, std::abs(dev));
            ++out.boundaryPixels;
        }
    if (out.boundaryPixels) {
        out.meanRadius = sum / out.boundaryPixels;
        out.rmsDeviation = std::sqrt(sum2 / out.boundaryPixels);
    }
    return out;
}

// Two labels that meet on a curve: a sphere of `radius` mm at the centre of a `size` cube (1 mm),
// label 1 where a voxel centre lies within `rho` mm of the line through the centre along `axis`,
// label 2 in the rest of the sphere. Seen along `axis` with an orthographic camera, the labels meet
// on a circle of radius rho around the centre's image.
inline SphereScene cylinderInSphereScene(int size, double radius, double rho, const QVector3D& axis) {
    SphereScene s = sphereScene(size, radius);
    const QVector3D a = axis.normalized();
    std::vector<std::uint16_t> values(s.volume->voxelCount(), 0);
    const double c = 0.5 * (size - 1);
    for (int z = 0; z < size; ++z)
        for (int y = 0; y < size; ++y)
            for (int x = 0; x < size; ++x) {
                const QVector3D p(float(x - c), float(y - c), float(z - c));
                if (double(p.length()) > radius) continue;
                const QVector3D off = p - a * QVector3D::dotProduct(p, a);
                values[s.volume->index(x, y, z)] = double(off.length()) < rho ? 1 : 2;
            }
    s.labels = makeLabelField(s.volume->dimensions(), values,
                              {{1, QStringLiteral("core"), QColor(255, 0, 0)}, {2, QStringLiteral("rest"), QColor(0, 0, 255)}},
                              QStringLiteral("cylinder"));
    return s;
}

// The line where a render of cylinderInSphereScene turns from red to blue, against the analytic
// circle: found along 360 rays from the centre's image (red / (red + blue) crossing 0.5, between
// pixels by linear interpolation of the bilinearly read image), in voxels (1 mm). Against the
// circle and against the line's own mean over 11 degrees either side: a staircase is what the line
// does within a few voxels, a slow bulge is the voxelised cylinder's own shape (which no renderer
// can know to take away).
struct MeetingLine {
    int rays = 0;  // of 360 that found the line
    double maxDeviation = 0, rmsDeviation = 0, roughness = 0;
};

inline MeetingLine measureMeetingLine(const QImage& image, const Volume& volume, const ViewState& view, const QVector3D& axis, double rho) {
    const VolumeFrame frame(volume);
    const QMatrix4x4 toNdc = view.camera.projectionMatrix(frame.radius, float(image.width()) / float(image.height())) *
                             view.camera.viewMatrix(frame.radius);
    auto pixelOf = [&](const QVector3D& p) {
        const QVector3D ndc = toNdc.map(p);
        return QPointF((ndc.x() + 1.0) * 0.5 * image.width(), (1.0 - ndc.y()) * 0.5 * image.height());
    };
    const QVector3D side = QVector3D::crossProduct(axis.normalized(), QVector3D(0, 0, 1)).normalized();
    const QPointF centre = pixelOf(QVector3D()), edge = pixelOf(side * float(rho));
    const double pixelsPerMm = std::hypot(edge.x() - centre.x(), edge.y() - centre.y()) / rho;
    auto redness = [&](double x, double y) {
        const int x0 = int(std::floor(x - 0.5)), y0 = int(std::floor(y - 0.5));
        const double fx = x - 0.5 - x0, fy = y - 0.5 - y0;
        double r = 0, b = 0;
        for (int k = 0; k < 4; ++k) {
            const int px = std::clamp(x0 + (k & 1), 0, image.width() - 1), py = std::clamp(y0 + (k >> 1), 0, image.height() - 1);
            const double w = ((k & 1) ? fx : 1 - fx) * ((k >> 1) ? fy : 1 - fy);
            const QRgb c = image.pixel(px, py);
            r += w * qRed(c), b += w * qBlue(c);
        }
        return r + b > 0 ? r / (r + b) : 0.5;
    };
    std::vector<double> radii;
    for (int k = 0; k < 360; ++k) {
        const double t = 2 * M_PI * k / 360, dx = std::cos(t), dy = std::sin(t);
        double previous = redness(centre.x(), centre.y());
        for (double r = 0.25; r < 2.0 * rho * pixelsPerMm; r += 0.25) {
            const double now = redness(centre.x() + r * dx, centre.y() + r * dy);
            if (previous >= 0.5 && now < 0.5) {
                radii.push_back((r - 0.25 * (0.5 - now) / (previous - now)) / pixelsPerMm);
                break;
            }
            previous = now;
        }
    }
    MeetingLine out;
    out.rays = int(radii.size());
    if (radii.size() != 360) return out;
    double sum2 = 0;
    for (int k = 0; k < 360; ++k) {
        const double dev = radii[std::size_t(k)] - rho;
        out.maxDeviation = std::max(out.maxDeviation, std::abs(dev));
        sum2 += dev * dev;
        double local = 0;
        for (int j = -11; j <= 11; ++j) local += radii[std::size_t((k + j + 360) % 360)];
        out.roughness = std::max(out.roughness, std::abs(radii[std::size_t(k)] - local / 23));
    }
    out.rmsDeviation = std::sqrt(sum2 / 360);
    return out;
}

}  // namespace tfd::labels::test
