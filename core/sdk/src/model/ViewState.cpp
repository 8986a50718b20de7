#include "tfd/ViewState.h"

#include <QJsonArray>

#include <algorithm>
#include <cmath>

namespace tfd {

QVector3D Camera::eyePosition(float radius) const {
    const float a = qDegreesToRadians(azimuth), e = qDegreesToRadians(elevation);
    const float halfFov = qDegreesToRadians(fieldOfView) * 0.5f;
    const float distance = (perspective ? radius / std::sin(halfFov) : 3.f * radius) / std::max(zoom, 1e-3f);
    // y is up in the view; the volume's z axis maps to view y so axial slices lie horizontally.
    return QVector3D(distance * std::cos(e) * std::sin(a), distance * std::sin(e), distance * std::cos(e) * std::cos(a));
}

namespace {

// Volume frame (x right, y posterior, z superior) to the view's world frame (y up).
QMatrix4x4 volumeToWorld() { return QMatrix4x4(1, 0, 0, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1); }

QMatrix4x4 angleRotation(const Camera& c) {
    QMatrix4x4 r;
    r.rotate(c.roll, 0.f, 0.f, 1.f);
    r.rotate(c.elevation, 1.f, 0.f, 0.f);
    r.rotate(-c.azimuth, 0.f, 1.f, 0.f);
    return r;
}

// The angles of a rotation m = Rz(roll) * Rx(elevation) * Ry(-azimuth).
void setAngles(Camera& c, const QMatrix4x4& m) {
    const float se = std::clamp(m(2, 1), -1.f, 1.f);
    c.elevation = std::clamp(qRadiansToDegrees(std::asin(se)), -90.f, 90.f);
    if (std::abs(se) > 0.99999f) {
        // Looking straight along the vertical axis: azimuth and roll turn about the same axis;
        // put the whole turn into the azimuth.
        c.roll = 0.f;
        c.azimuth = -qRadiansToDegrees(std::atan2(m(0, 2), m(0, 0)));
    } else {
        c.azimuth = -qRadiansToDegrees(std::atan2(-m(2, 0), m(2, 2)));
        c.roll = qRadiansToDegrees(std::atan2(-m(0, 1), m(1, 1)));
    }
}

}  // namespace

QMatrix4x4 Camera::rotationMatrix() const { return angleRotation(*this) * volumeToWorld(); }

QMatrix4x4 Camera::viewMatrix(float radius) const {
    // The eye at eyePosition() looking at the centre, rolled: translate(-distance) * R.
    QMatrix4x4 view;
    view.translate(pan.x() * radius, pan.y() * radius, -eyePosition(radius).length());
    return view * rotationMatrix();
}

void Camera::rotateInView(const QQuaternion& rotation) {
    QMatrix4x4 q;
    q.rotate(rotation);
    setAngles(*this, q * angleRotation(*this));
}

void Camera::setStandardView(StandardView view, const std::array<double, 9>& d) {
    // Patient directions (LPS) as seen from the eye: where the eye sits, and which way is up.
    QVector3D eye, up(0, 0, 1);
    switch (view) {
        case StandardView::Anterior: eye = {0, -1, 0}; break;
        case StandardView::Posterior: eye = {0, 1, 0}; break;
        case StandardView::Left: eye = {1, 0, 0}; break;
        case StandardView::Right: eye = {-1, 0, 0}; break;
        case StandardView::Superior: eye = {0, 0, 1}, up = {0, -1, 0}; break;  // anterior at the top
        case StandardView::Inferior: eye = {0, 0, -1}, up = {0, -1, 0}; break;
    }
    // Into the grid's frame: v_grid = D^T v_lps (D's columns are the grid axes in LPS).
    auto toGrid = [&](const QVector3D& v) {
        return QVector3D(float(d[0] * v.x() + d[3] * v.y() + d[6] * v.z()), float(d[1] * v.x() + d[4] * v.y() + d[7] * v.z()),
                         float(d[2] * v.x() + d[5] * v.y() + d[8] * v.z()));
    };
    QVector3D e = toGrid(eye).normalized();
    QVector3D u = toGrid(up);
    u = (u - QVector3D::dotProduct(u, e) * e).normalized();  // Gram-Schmidt: sheared grids stay usable
    if (u.lengthSquared() < 0.5f) return;
    const QVector3D x = QVector3D::crossProduct(u, e);
    // W maps the grid frame to the view frame (rows x, u, e); R = W * volumeToWorld^-1.
    const QMatrix4x4 w(x.x(), x.y(), x.z(), 0, u.x(), u.y(), u.z(), 0, e.x(), e.y(), e.z(), 0, 0, 0, 0, 1);
    setAngles(*this, w * volumeToWorld().inverted());
}

QMatrix4x4 Camera::projectionMatrix(float radius, float aspect) const {
    QMatrix4x4 proj;
    const float distance = eyePosition(radius).length();
    const float nearPlane = std::max(distance - 2.f * radius, radius * 0.01f);
    const float farPlane = distance + 2.f * radius;
    if (perspective) {
        proj.perspective(fieldOfView, aspect, nearPlane, farPlane);
    } else {
        const float h = radius / std::max(zoom, 1e-3f);
        proj.ortho(-h * aspect, h * aspect, -h, h, nearPlane, farPlane);
    }
    return proj;
}

Camera Camera::home(const std::array<double, 9>& direction) {
    static constexpr std::array<double, 9> identity{1, 0, 0, 0, 1, 0, 0, 0, 1};
    Camera c;
    if (direction == identity) return c;
    // Camera{} is the anterior view of an LPS grid turned by its angles; turn the anterior view of
    // this grid the same way, in the view frame.
    const QMatrix4x4 turn = angleRotation(c);
    c.setStandardView(StandardView::Anterior, direction);
    setAngles(c, turn * angleRotation(c));
    return c;
}

QJsonObject Camera::toJson() const {
    return {{"azimuth", azimuth},         {"elevation", elevation},    {"roll", roll}, {"zoom", zoom}, {"pan", QJsonArray{pan.x(), pan.y()}},
            {"perspective", perspective}, {"fieldOfView", fieldOfView}};
}

Camera Camera::fromJson(const QJsonObject& j) {
    Camera c;
    c.azimuth = float(j.value("azimuth").toDouble(c.azimuth));
    c.elevation = std::clamp(float(j.value("elevation").toDouble(c.elevation)), -90.f, 90.f);
    c.roll = float(j.value("roll").toDouble(0.0));
    c.zoom = std::clamp(float(j.value("zoom").toDouble(c.zoom)), 0.05f, 50.f);
    const QJsonArray p = j.value("pan").toArray();
    if (p.size() == 2) c.pan = QVector2D(float(p[0].toDouble()), float(p[1].toDouble()));
    c.perspective = j.value("perspective").toBool(c.perspective);
    c.fieldOfView = std::clamp(float(j.value("fieldOfView").toDouble(c.fieldOfView)), 5.f, 120.f);
    return c;
}

QJsonObject ClippingPlane::toJson() const {
    return {{"enabled", enabled}, {"normal", QJsonArray{normal.x(), normal.y(), normal.z()}}, {"offset", offset}};
}

ClippingPlane ClippingPlane::fromJson(const QJsonObject& j) {
    ClippingPlane c;
    c.enabled = j.value("enabled").toBool(false);
    const QJsonArray n = j.value("normal").toArray();
    if (n.size() == 3) {
        QVector3D v(float(n[0].toDouble()), float(n[1].toDouble()), float(n[2].toDouble()));
        if (v.lengthSquared() > 1e-12f) c.normal = v.normalized();
    }
    c.offset = float(j.value("offset").toDouble(0.0));
    return c;
}

QJsonObject ViewState::toJson() const {
    QJsonObject json{{"camera", camera.toJson()}, {"clip", clip.toJson()}};
    if (field != 0) json.insert("field", field);  // sessions of single-field volumes stay as they were
    return json;
}

ViewState ViewState::fromJson(const QJsonObject& j) {
    return {Camera::fromJson(j.value("camera").toObject()), ClippingPlane::fromJson(j.value("clip").toObject()),
            std::max(0, j.value("field").toInt(0))};
}

}  // namespace tfd
