#include "tfd/Probe.h"
#include "tfd/CpuRenderer.h"

#include <cmath>

namespace tfd {

std::optional<ProbeSample> probeClippingPlane(const Volume& volume, const ViewState& view, QPointF pixel, QSize size) {
    if (!view.clip.enabled || volume.fieldCount() == 0 || size.isEmpty()) return std::nullopt;
    const VolumeFrame frame(volume);
    const QMatrix4x4 inv = (view.camera.projectionMatrix(frame.radius, float(size.width()) / float(size.height())) *
                            view.camera.viewMatrix(frame.radius)).inverted();
    const float ndcX = float(2.0 * pixel.x() / size.width() - 1.0), ndcY = float(1.0 - 2.0 * pixel.y() / size.height());
    const QVector3D pNear = inv.map(QVector3D(ndcX, ndcY, -1.f)), pFar = inv.map(QVector3D(ndcX, ndcY, 1.f));
    const QVector3D dir = (pFar - pNear).normalized();
    const float denom = QVector3D::dotProduct(dir, view.clip.normal);
    if (std::abs(denom) < 1e-6f) return std::nullopt;
    const float t = (view.clip.offset - QVector3D::dotProduct(pNear, view.clip.normal)) / denom;
    if (t < 0.f) return std::nullopt;
    const QVector3D p = pNear + dir * t;
    const auto& s = volume.spacing();
    const auto& d = volume.dimensions();
    const QVector3D grid((p.x() + frame.halfExtent.x()) / float(s[0]) - 0.5f, (p.y() + frame.halfExtent.y()) / float(s[1]) - 0.5f,
                         (p.z() + frame.halfExtent.z()) / float(s[2]) - 0.5f);
    const int x = int(std::lround(grid.x())), y = int(std::lround(grid.y())), z = int(std::lround(grid.z()));
    if (x < 0 || y < 0 || z < 0 || x >= d[0] || y >= d[1] || z >= d[2]) return std::nullopt;
    return ProbeSample{QVector3D(float(x), float(y), float(z)), volume.primary().value(volume.index(x, y, z))};
}

}  // namespace tfd
