#pragma once
// The cropping box as the 3D view draws it: its twelve edges and six face handles projected with
// the view's camera, which handle lies under the pointer, and where a drag of one moves its face.
// Pure geometry (no widget), so the view and the tests share it.

#include "tfd/ViewState.h"

#include <QLineF>
#include <QPointF>
#include <QSize>
#include <QVector3D>

#include <array>
#include <optional>

namespace tfd::app {

class CropBoxHandles {
public:
    // A face: grid axis 0-2 and the lower (false) or upper (true) side.
    struct Face {
        int axis = 0;
        bool upper = false;
        bool operator==(const Face&) const = default;
    };

    // `halfExtent`, `radius`: the volume's frame (VolumeFrame); `size`: the view's, in pixels.
    CropBoxHandles(const CropBox& box, const Camera& camera, const QVector3D& halfExtent, float radius, QSize size);

    std::array<QLineF, 12> edges() const;
    // Where face i's handle is drawn (i = 2 * axis + upper); nullopt when it is behind the eye.
    std::optional<QPointF> handle(const Face& face) const;
    // The handle within `reach` pixels of `point`, the nearest (of two on top of each other, the
    // one nearer the eye).
    std::optional<Face> faceAt(QPointF point, double reach = 9.0) const;
    // The box with `face` moved by a pointer drag from `from` to `to`: along the face's axis by the
    // drag's component along the axis's image on screen. The face stays at least one voxel of a
    // grid of `dims` from the opposite one and within the volume.
    CropBox dragged(const Face& face, QPointF from, QPointF to, const std::array<int, 3>& dims) const;

    static Face faceOf(int index) { return {index / 2, index % 2 == 1}; }

private:
    std::optional<QPointF> project(const QVector3D& pointMm) const;
    QVector3D faceCentre(const Face& face) const;

    CropBox m_box;
    QVector3D m_half;
    QMatrix4x4 m_viewProj;
    QSize m_size;
};

}  // namespace tfd::app
