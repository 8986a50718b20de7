#include "CropBoxHandles.h"

#include <algorithm>
#include <cmath>

namespace tfd::app {

CropBoxHandles::CropBoxHandles(const CropBox& box, const Camera& camera, const QVector3D& halfExtent, float radius, QSize size)
    : m_box(box.normalised()), m_half(halfExtent), m_size(size) {
    const float aspect = float(size.width()) / float(std::max(1, size.height()));
    m_viewProj = camera.projectionMatrix(radius, aspect) * camera.viewMatrix(radius);
}

std::optional<QPointF> CropBoxHandles::project(const QVector3D& p) const {
    const QVector4D clip = m_viewProj * QVector4D(p, 1.f);
    if (clip.w() <= 1e-6f) return std::nullopt;  // at or behind the eye
    const float x = clip.x() / clip.w(), y = clip.y() / clip.w();
    return QPointF((double(x) + 1.0) * 0.5 * m_size.width(), (1.0 - double(y)) * 0.5 * m_size.height());
}

std::array<QLineF, 12> CropBoxHandles::edges() const {
    const QVector3D lo = m_box.lowerMm(m_half), hi = m_box.upperMm(m_half);
    auto corner = [&](int i) { return QVector3D(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), i & 4 ? hi.z() : lo.z()); };
    static constexpr int pairs[12][2] = {{0, 1}, {2, 3}, {4, 5}, {6, 7}, {0, 2}, {1, 3}, {4, 6}, {5, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
    std::array<QLineF, 12> lines;
    for (std::size_t e = 0; e < 12; ++e) {
        const auto a = project(corner(pairs[e][0])), b = project(corner(pairs[e][1]));
        if (a && b) lines[e] = QLineF(*a, *b);
    }
    return lines;
}

QVector3D CropBoxHandles::faceCentre(const Face& face) const {
    const QVector3D lo = m_box.lowerMm(m_half), hi = m_box.upperMm(m_half);
    QVector3D c = (lo + hi) * 0.5f;
    c[face.axis] = face.upper ? hi[face.axis] : lo[face.axis];
    return c;
}

std::optional<QPointF> CropBoxHandles::handle(const Face& face) const { return project(faceCentre(face)); }

std::optional<CropBoxHandles::Face> CropBoxHandles::faceAt(QPointF point, double reach) const {
    std::optional<Face> best;
    double bestDistance = reach, bestDepth = 0.0;
    for (int i = 0; i < 6; ++i) {
        const Face face = faceOf(i);
        const auto at = handle(face);
        if (!at) continue;
        const double d = std::hypot(at->x() - point.x(), at->y() - point.y());
        // Handles on top of each other (the two faces of an axis that points at the viewer): the
        // one nearer the eye, which is the one drawn in front.
        const double depth = double((m_viewProj * QVector4D(faceCentre(face), 1.f)).w());
        const bool tie = best && std::abs(d - bestDistance) < 2.0;
        if ((d <= bestDistance && !tie) || (tie && depth < bestDepth)) {
            bestDistance = std::min(d, bestDistance);
            bestDepth = depth;
            best = face;
        }
    }
    return best;
}

CropBox CropBoxHandles::dragged(const Face& face, QPointF from, QPointF to, const std::array<int, 3>& dims) const {
    CropBox box = m_box;
    const int a = face.axis;
    const float length = 2.f * m_half[a];
    // The axis's image on screen: a tenth of the volume along it, from the face's centre.
    const QVector3D centre = faceCentre(face);
    QVector3D along;
    along[a] = 0.1f * length;
    const auto p0 = project(centre), p1 = project(centre + along);
    if (!p0 || !p1 || length <= 0.f) return box;
    const QPointF axis = *p1 - *p0;
    const double axisSquared = QPointF::dotProduct(axis, axis);
    if (axisSquared < 1.0) return box;                                              // the axis points at the viewer: no drag moves it sensibly
    const double moved = QPointF::dotProduct(to - from, axis) / axisSquared * 0.1;  // fraction of the extent
    const float voxel = 1.f / float(std::max(1, dims[std::size_t(a)]));
    if (face.upper)
        box.upper[a] = std::clamp(box.upper[a] + float(moved), box.lower[a] + voxel, 1.f);
    else
        box.lower[a] = std::clamp(box.lower[a] + float(moved), 0.f, box.upper[a] - voxel);
    return box;
}

}  // namespace tfd::app
