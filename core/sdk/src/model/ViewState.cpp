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

ClippingPlane ClippingPlane::flipped() const {
    ClippingPlane p = *this;
    p.normal = -normal;
    p.offset = -offset;
    return p;
}

QJsonObject ClippingPlane::toJson() const {
    QJsonObject json{{"enabled", enabled}, {"normal", QJsonArray{normal.x(), normal.y(), normal.z()}}, {"offset", offset}};
    if (!inset) json.insert("inset", false);
    return json;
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
    if (!std::isfinite(c.offset)) c.offset = 0.f;
    c.inset = j.value("inset").toBool(true);
    return c;
}

int ClippingPlanes::enabledCount() const {
    return int(std::count_if(planes.begin(), planes.end(), [](const ClippingPlane& p) { return p.enabled; }));
}

bool ClippingPlanes::removes(const QVector3D& p) const {
    int on = 0, removing = 0;
    for (const ClippingPlane& plane : planes) {
        if (!plane.enabled) continue;
        ++on;
        removing += plane.removes(p);
    }
    return combination == Combination::AnyRemoves ? removing > 0 : on > 0 && removing == on;
}

ClippingPlanes ClippingPlanes::normalised() const {
    ClippingPlanes n = *this;
    if (n.planes.empty()) n.planes.emplace_back();
    if (int(n.planes.size()) > kMaxPlanes) n.planes.resize(std::size_t(kMaxPlanes));
    n.active = std::clamp(n.active, 0, int(n.planes.size()) - 1);
    return n;
}

QString ClippingPlanes::combinationName(Combination c) { return c == Combination::AllRemove ? QStringLiteral("all") : QStringLiteral("any"); }

bool CropBox::contains(const QVector3D& p, const QVector3D& halfExtent) const {
    const QVector3D lo = lowerMm(halfExtent), hi = upperMm(halfExtent);
    return p.x() >= lo.x() && p.x() <= hi.x() && p.y() >= lo.y() && p.y() <= hi.y() && p.z() >= lo.z() && p.z() <= hi.z();
}

bool CropBox::isTrivial() const {
    const CropBox n = normalised();
    return !enabled || (keepInside && n.lower == QVector3D(0.f, 0.f, 0.f) && n.upper == QVector3D(1.f, 1.f, 1.f));
}

CropBox CropBox::normalised() const {
    CropBox n = *this;
    for (int a = 0; a < 3; ++a) {
        const float lo = std::clamp(std::isfinite(lower[a]) ? lower[a] : 0.f, 0.f, 1.f);
        const float hi = std::clamp(std::isfinite(upper[a]) ? upper[a] : 1.f, 0.f, 1.f);
        n.lower[a] = std::min(lo, hi);
        n.upper[a] = std::max(lo, hi);
    }
    return n;
}

std::array<int, 6> CropBox::voxelRange(const std::array<int, 3>& dims) const {
    const CropBox n = normalised();
    std::array<int, 6> r{};
    for (int a = 0; a < 3; ++a) {
        const int size = std::max(1, dims[std::size_t(a)]);
        // Voxel i is kept when its centre, (i + 0.5) / size, lies in the box: what the renderers'
        // samples at voxel centres see.
        const int first = int(std::ceil(double(n.lower[a]) * size - 0.5));
        const int last = int(std::floor(double(n.upper[a]) * size - 0.5));
        r[std::size_t(2 * a)] = std::clamp(first, 0, size - 1);
        r[std::size_t(2 * a + 1)] = std::clamp(std::max(last, first), 0, size - 1);
    }
    return r;
}

CropBox CropBox::fromVoxelRange(const std::array<int, 6>& range, const std::array<int, 3>& dims) {
    CropBox box;
    box.enabled = true;
    for (int a = 0; a < 3; ++a) {
        const int size = std::max(1, dims[std::size_t(a)]);
        const int first = std::clamp(std::min(range[std::size_t(2 * a)], range[std::size_t(2 * a + 1)]), 0, size - 1);
        const int last = std::clamp(std::max(range[std::size_t(2 * a)], range[std::size_t(2 * a + 1)]), 0, size - 1);
        // The faces between voxels: the box holds voxels first..last whole.
        box.lower[a] = float(first) / float(size);
        box.upper[a] = float(last + 1) / float(size);
    }
    return box;
}

QJsonObject CropBox::toJson() const {
    return {{"enabled", enabled},
            {"keep", keepInside ? "inside" : "outside"},
            {"lower", QJsonArray{lower.x(), lower.y(), lower.z()}},
            {"upper", QJsonArray{upper.x(), upper.y(), upper.z()}}};
}

CropBox CropBox::fromJson(const QJsonObject& j) {
    CropBox c;
    c.enabled = j.value("enabled").toBool(false);
    c.keepInside = j.value("keep").toString("inside") != QLatin1String("outside");
    const QJsonArray lo = j.value("lower").toArray(), hi = j.value("upper").toArray();
    if (lo.size() == 3) c.lower = QVector3D(float(lo[0].toDouble(0.0)), float(lo[1].toDouble(0.0)), float(lo[2].toDouble(0.0)));
    if (hi.size() == 3) c.upper = QVector3D(float(hi[0].toDouble(1.0)), float(hi[1].toDouble(1.0)), float(hi[2].toDouble(1.0)));
    return c.normalised();
}

QJsonObject ViewState::toJson() const {
    // "clip" is the active plane, as sessions from before several planes have it.
    QJsonObject json{{"camera", camera.toJson()}, {"clip", clip().toJson()}};
    if (clipping.planes.size() > 1 || clipping.combination != ClippingPlanes::Combination::AnyRemoves) {
        QJsonArray planes;
        for (const ClippingPlane& p : clipping.planes) planes.append(p.toJson());
        json.insert("planes", planes);
        json.insert("activePlane", clipping.active);
        json.insert("planeCombination", ClippingPlanes::combinationName(clipping.combination));
    }
    if (field != 0) json.insert("field", field);  // sessions of single-field volumes stay as they were
    if (crop != CropBox{}) json.insert("crop", crop.toJson());
    return json;
}

ViewState ViewState::fromJson(const QJsonObject& j) {
    ViewState v;
    v.camera = Camera::fromJson(j.value("camera").toObject());
    if (j.value("planes").isArray() && !j.value("planes").toArray().isEmpty()) {
        v.clipping.planes.clear();
        const QJsonArray planes = j.value("planes").toArray();
        for (const auto& p : planes) v.clipping.planes.push_back(ClippingPlane::fromJson(p.toObject()));
        v.clipping.active = j.value("activePlane").toInt(0);
        v.clipping.combination = j.value("planeCombination").toString() == QLatin1String("all") ? ClippingPlanes::Combination::AllRemove
                                                                                                : ClippingPlanes::Combination::AnyRemoves;
        v.clipping = v.clipping.normalised();
    } else {
        v.clipping.planes = {ClippingPlane::fromJson(j.value("clip").toObject())};
    }
    v.field = std::max(0, j.value("field").toInt(0));
    v.crop = CropBox::fromJson(j.value("crop").toObject());
    return v;
}

}  // namespace tfd
