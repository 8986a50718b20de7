#pragma once
// View state shared by every renderer (GL and the CPU reference): the camera around the volume
// and the clipping plane. Geometry is in the volume's physical frame, centred on the volume.

#include "tfd/tfcore_export.h"

#include <QJsonObject>
#include <QMatrix4x4>
#include <QQuaternion>
#include <QVector3D>

#include <array>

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

    bool removes(const QVector3D& pointFromCentre) const { return enabled && QVector3D::dotProduct(pointFromCentre, normal) > offset; }
    QJsonObject toJson() const;
    static ClippingPlane fromJson(const QJsonObject& json);
    bool operator==(const ClippingPlane&) const = default;
};

struct TFCORE_EXPORT ViewState {
    Camera camera;
    ClippingPlane clip;
    // The field the designers, the slice views and the probe work on (a multivariate volume's, an
    // RGB image's channel). Saved with the session.
    int field = 0;
    QJsonObject toJson() const;
    static ViewState fromJson(const QJsonObject& json);
    bool operator==(const ViewState&) const = default;
};

}  // namespace tfd
