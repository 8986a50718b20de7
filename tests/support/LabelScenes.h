#pragma once
// What the label tests share (plugins/labels/tests, the GL tests): a volume with a voxelised sphere for a label, the silhouette of a
// render measured against the analytic circle of that sphere, and label fields on a volume.

#include "tfd/CpuRenderer.h"
#include "tfd/LabelMap.h"
#include "tfd/ViewState.h"
#include "tfd/Volume.h"

#include <QImage>
#include <QMatrix4x4>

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

}  // namespace tfd::labels::test
