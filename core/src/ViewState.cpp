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

QMatrix4x4 Camera::viewMatrix(float radius) const {
    QMatrix4x4 view;
    const QVector3D eye = eyePosition(radius);
    QVector3D up(0.f, 1.f, 0.f);
    if (std::abs(std::cos(qDegreesToRadians(elevation))) < 1e-4f) up = QVector3D(0.f, 0.f, -1.f);
    view.lookAt(eye, QVector3D(0.f, 0.f, 0.f), up);
    QMatrix4x4 panning;
    panning.translate(pan.x() * radius, pan.y() * radius, 0.f);
    // Volume frame (x right, y posterior, z superior) to view frame (y up).
    QMatrix4x4 volumeToWorld(1, 0, 0, 0,
                             0, 0, 1, 0,
                             0, -1, 0, 0,
                             0, 0, 0, 1);
    return panning * view * volumeToWorld;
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

QJsonObject Camera::toJson() const {
    return {{"azimuth", azimuth}, {"elevation", elevation}, {"zoom", zoom},
            {"pan", QJsonArray{pan.x(), pan.y()}}, {"perspective", perspective}, {"fieldOfView", fieldOfView}};
}

Camera Camera::fromJson(const QJsonObject& j) {
    Camera c;
    c.azimuth = float(j.value("azimuth").toDouble(c.azimuth));
    c.elevation = float(j.value("elevation").toDouble(c.elevation));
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

QJsonObject ViewState::toJson() const { return {{"camera", camera.toJson()}, {"clip", clip.toJson()}}; }

ViewState ViewState::fromJson(const QJsonObject& j) {
    return {Camera::fromJson(j.value("camera").toObject()), ClippingPlane::fromJson(j.value("clip").toObject())};
}

}  // namespace tfd
