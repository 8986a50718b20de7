#pragma once
// View state shared by every renderer (GL and the CPU reference): the camera around the volume,
// the clipping planes and the cropping box. Geometry is in the volume's physical frame, centred on the volume.

#include "tfd/tfcore_export.h"

#include <QJsonObject>
#include <QMatrix4x4>
#include <QQuaternion>
#include <QVector3D>

#include <algorithm>
#include <array>
#include <vector>

namespace tfd {

// The six views radiologists name, in patient LPS when the volume's direction matrix says how
// the grid lies in the patient (otherwise the grid's axes are taken as L, P, S).
enum class StandardView { Anterior, Posterior, Left, Right, Superior, Inferior };

struct TFCORE_EXPORT Camera {
    // The orientation as three angles (so sessions and the CLI stay readable): the eye turned by
    // `azimuth` about the volume's z axis, raised by `elevation`, then rolled about the view axis.
    float azimuth = 30.f;     // degrees around the volume's vertical axis
    float elevation = 20.f;   // degrees above the horizontal plane, -90 to 90
    float roll = 0.f;         // degrees about the view axis
    float zoom = 1.f;         // > 1 moves closer
    QVector2D pan{0.f, 0.f};  // in units of the bounding-sphere radius
    bool perspective = true;
    float fieldOfView = 30.f;  // vertical, degrees

    // The volume's bounding sphere (radius `radius`, centred at the origin) just fits the view at
    // zoom 1, whatever the angles.
    QMatrix4x4 viewMatrix(float radius) const;
    QMatrix4x4 projectionMatrix(float radius, float aspect) const;
    QVector3D eyePosition(float radius) const;
    // The rotation from the volume frame to the view frame (x right, y up, z to the viewer).
    QMatrix4x4 rotationMatrix() const;
    // Turns the volume by `rotation`, given in the view frame (the trackball), keeping the angles.
    void rotateInView(const QQuaternion& rotation);
    // Sets the angles to look at the volume from `view`; `direction` is Volume::direction()
    // (row-major, column i = grid axis i in LPS). Zoom, pan and projection stay.
    void setStandardView(StandardView view, const std::array<double, 9>& direction);
    // The camera a volume opens with (and Home returns to): the default oblique view from the
    // patient's front, left and above, superior up, for any direction matrix. For a grid already in
    // LPS this is Camera{}.
    static Camera home(const std::array<double, 9>& direction);

    QJsonObject toJson() const;
    static Camera fromJson(const QJsonObject& json);
    bool operator==(const Camera&) const = default;
};

struct TFCORE_EXPORT ClippingPlane {
    bool enabled = false;
    QVector3D normal{0.f, 0.f, 1.f};  // unit; voxels on the positive side are removed
    float offset = 0.f;               // signed distance of the plane from the volume centre, mm
    bool inset = true;                // its slice shown as an inset in the 3D view while it is on

    bool removes(const QVector3D& pointFromCentre) const { return enabled && QVector3D::dotProduct(pointFromCentre, normal) > offset; }
    // The same plane removing the other side.
    ClippingPlane flipped() const;
    QJsonObject toJson() const;
    static ClippingPlane fromJson(const QJsonObject& json);
    bool operator==(const ClippingPlane&) const = default;
};

// Up to six clipping planes. One is active: the probe, Ctrl+drags in the 3D view, a double-click
// in the slice views and the clipping-plane sweep act on it.
struct TFCORE_EXPORT ClippingPlanes {
    static constexpr int kMaxPlanes = 6;
    // AnyRemoves: a voxel goes when any enabled plane removes it (what stays is the intersection of
    // the kept half-spaces). AllRemove: only when every enabled plane removes it (a wedge scooped
    // out of the head, the union of the kept half-spaces).
    enum class Combination { AnyRemoves, AllRemove };

    std::vector<ClippingPlane> planes{ClippingPlane{}};  // 1 to kMaxPlanes
    int active = 0;
    Combination combination = Combination::AnyRemoves;

    const ClippingPlane& activePlane() const { return planes[std::size_t(std::clamp(active, 0, int(planes.size()) - 1))]; }
    ClippingPlane& activePlane() { return planes[std::size_t(std::clamp(active, 0, int(planes.size()) - 1))]; }
    int enabledCount() const;
    bool removes(const QVector3D& pointFromCentre) const;
    // One to six planes, the active one among them.
    ClippingPlanes normalised() const;
    static QString combinationName(Combination c);  // "any", "all"
    bool operator==(const ClippingPlanes&) const = default;
};

// An axis-aligned box of the grid that keeps what is inside it (or, keepInside false, scoops it
// out: VTK's cropping regions' two common cases). Bounds are fractions of the volume's extent
// along each grid axis (0: the grid's first face, 1: its last; voxel i spans [i, i + 1] / size),
// so a session's box fits any volume and the default is the whole volume.
struct TFCORE_EXPORT CropBox {
    bool enabled = false;
    bool keepInside = true;
    QVector3D lower{0.f, 0.f, 0.f};
    QVector3D upper{1.f, 1.f, 1.f};

    // `halfExtent`: half the volume's physical size (the renderers' centred frame, mm).
    QVector3D lowerMm(const QVector3D& halfExtent) const { return (2.f * lower - QVector3D(1.f, 1.f, 1.f)) * halfExtent; }
    QVector3D upperMm(const QVector3D& halfExtent) const { return (2.f * upper - QVector3D(1.f, 1.f, 1.f)) * halfExtent; }
    bool contains(const QVector3D& pointFromCentre, const QVector3D& halfExtent) const;
    bool removes(const QVector3D& pointFromCentre, const QVector3D& halfExtent) const {
        return enabled && contains(pointFromCentre, halfExtent) != keepInside;
    }
    // Whether it changes nothing: off, or keeping the whole volume.
    bool isTrivial() const;
    // The bounds ordered and clamped to [0, 1] (what sessions, the CLI and the dock store).
    CropBox normalised() const;
    // Voxel index ranges [first, last] per axis that the box keeps (keepInside), of a grid of `dims`.
    std::array<int, 6> voxelRange(const std::array<int, 3>& dims) const;
    static CropBox fromVoxelRange(const std::array<int, 6>& range, const std::array<int, 3>& dims);
    QJsonObject toJson() const;
    static CropBox fromJson(const QJsonObject& json);
    bool operator==(const CropBox&) const = default;
};

struct TFCORE_EXPORT ViewState {
    Camera camera;
    ClippingPlanes clipping;
    // The field the designers, the slice views and the probe work on (a multivariate volume's, an
    // RGB image's channel). Saved with the session.
    int field = 0;
    CropBox crop;
    // The active clipping plane (clipping.activePlane()).
    const ClippingPlane& clip() const { return clipping.activePlane(); }
    ClippingPlane& clip() { return clipping.activePlane(); }
    // Whether the planes or the crop box remove a point of the centred frame (`halfExtent`: the
    // volume's): what every renderer leaves out.
    bool removes(const QVector3D& pointFromCentre, const QVector3D& halfExtent) const {
        return clipping.removes(pointFromCentre) || crop.removes(pointFromCentre, halfExtent);
    }
    QJsonObject toJson() const;
    static ViewState fromJson(const QJsonObject& json);
    bool operator==(const ViewState&) const = default;
};

}  // namespace tfd
