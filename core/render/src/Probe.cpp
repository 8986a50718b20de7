#include "tfd/Probe.h"
#include "tfd/CpuRenderer.h"

#include <algorithm>
#include <cmath>

namespace tfd {

namespace {

std::optional<ProbeSample> voxelAt(const Volume& volume, const QVector3D& p, int field) {
    const VolumeFrame frame(volume);
    const auto& s = volume.spacing();
    const auto& d = volume.dimensions();
    const int x = int(std::lround((p.x() + frame.halfExtent.x()) / float(s[0]) - 0.5f));
    const int y = int(std::lround((p.y() + frame.halfExtent.y()) / float(s[1]) - 0.5f));
    const int z = int(std::lround((p.z() + frame.halfExtent.z()) / float(s[2]) - 0.5f));
    if (x < 0 || y < 0 || z < 0 || x >= d[0] || y >= d[1] || z >= d[2]) return std::nullopt;
    const ScalarField& f = volume.field(std::clamp(field, 0, volume.fieldCount() - 1));
    return ProbeSample{QVector3D(float(x), float(y), float(z)), f.value(volume.index(x, y, z))};
}

}  // namespace

PlaneSlice PlaneSlice::compute(const Volume& volume, const ClippingPlane& clip, int size, int field) {
    PlaneSlice s;
    s.field = std::clamp(field, 0, std::max(0, volume.fieldCount() - 1));
    const VolumeFrame frame(volume);
    const QVector3D n = clip.normal.normalized();
    s.centre = n * clip.offset;
    // A frame on the plane: u along the projection of the volume's x (or y) axis.
    QVector3D ref = std::abs(n.x()) < 0.9f ? QVector3D(1, 0, 0) : QVector3D(0, 1, 0);
    s.u = (ref - n * QVector3D::dotProduct(ref, n)).normalized();
    s.v = QVector3D::crossProduct(n, s.u).normalized();
    s.halfSize = frame.radius;
    size = std::max(8, size);
    s.image = QImage(size, size, QImage::Format_RGB32);
    const ValueRange r = volume.field(s.field).range();
    for (int j = 0; j < size; ++j) {
        auto* line = reinterpret_cast<QRgb*>(s.image.scanLine(j));
        for (int i = 0; i < size; ++i) {
            const auto sample = s.probe(volume, QPointF(i + 0.5, j + 0.5));
            int grey = sample && r.span() > 0 ? int(std::clamp((sample->value - r.min) / r.span(), 0.0, 1.0) * 255.0) : 0;
            if (volume.invertedDisplay) grey = 255 - grey;  // MONOCHROME1: low values are shown white
            line[i] = sample ? qRgb(grey, grey, grey) : qRgb(0, 0, 0);
        }
    }
    return s;
}

std::optional<ProbeSample> PlaneSlice::probe(const Volume& volume, QPointF pixel) const {
    if (image.isNull()) return std::nullopt;
    const float a = float(2.0 * pixel.x() / image.width() - 1.0) * halfSize;
    const float b = float(1.0 - 2.0 * pixel.y() / image.height()) * halfSize;
    return voxelAt(volume, centre + u * a + v * b, field);
}

QPointF PlaneSlice::pixelOf(const Volume& volume, const QVector3D& voxel) const {
    const VolumeFrame frame(volume);
    const auto& s = volume.spacing();
    const QVector3D p((voxel.x() + 0.5f) * float(s[0]) - frame.halfExtent.x(), (voxel.y() + 0.5f) * float(s[1]) - frame.halfExtent.y(),
                      (voxel.z() + 0.5f) * float(s[2]) - frame.halfExtent.z());
    const float a = QVector3D::dotProduct(p - centre, u), b = QVector3D::dotProduct(p - centre, v);
    return {(a / halfSize + 1.0) * 0.5 * image.width(), (1.0 - b / halfSize) * 0.5 * image.height()};
}

std::optional<ProbeSample> probeClippingPlane(const Volume& volume, const ViewState& view, QPointF pixel, QSize size) {
    if (!view.clip().enabled || volume.fieldCount() == 0 || size.isEmpty()) return std::nullopt;
    const VolumeFrame frame(volume);
    const QMatrix4x4 inv =
        (view.camera.projectionMatrix(frame.radius, float(size.width()) / float(size.height())) * view.camera.viewMatrix(frame.radius)).inverted();
    const float ndcX = float(2.0 * pixel.x() / size.width() - 1.0), ndcY = float(1.0 - 2.0 * pixel.y() / size.height());
    const QVector3D pNear = inv.map(QVector3D(ndcX, ndcY, -1.f)), pFar = inv.map(QVector3D(ndcX, ndcY, 1.f));
    const QVector3D dir = (pFar - pNear).normalized();
    const float denom = QVector3D::dotProduct(dir, view.clip().normal);
    if (std::abs(denom) < 1e-6f) return std::nullopt;
    const float t = (view.clip().offset - QVector3D::dotProduct(pNear, view.clip().normal)) / denom;
    if (t < 0.f) return std::nullopt;
    return voxelAt(volume, pNear + dir * t, view.field);
}

}  // namespace tfd
