#pragma once
// The phantoms the ambient occlusion and shadow tests draw (CPU in tests/core, GL in tests/gui):
// built in the frame of an orthographic camera looking straight along a volume axis, so "the
// front" is towards the eye whatever axis that is. A slab at the back; in front of it either a
// ball (whose shadow a side light throws on the slab) or nothing but a narrow pit cut into the
// slab's face (a concave pocket beside a flat face).

#include "tfd/CpuRenderer.h"
#include "tfd/TransferFunction1D.h"
#include "tfd/ViewState.h"
#include "tfd/Volume.h"

#include <QImage>
#include <QVector3D>

#include <cmath>
#include <functional>
#include <memory>

namespace tfd::test {

struct IlluminationScene {
    std::shared_ptr<Volume> volume;
    ViewState view;
    int depthAxis = 0;       // the volume axis towards the eye
    float slabFront = 0.f;   // the slab's front face, mm along the depth axis towards the eye (centred frame)
    QVector3D ballCentre;    // centred frame, mm (ball scenes)
    float ballRadius = 0.f;  // mm
    QVector3D pitCentre;     // the pit's axis meets the slab's face here (pit scenes)
    float pitRadius = 0.f;

    // Where the ray of pixel (x, y) of a `size` image meets the slab's front face (the CPU
    // renderer's rays: through the pixel centre).
    QVector3D slabPoint(int x, int y, QSize size) const {
        const VolumeFrame frame(*volume);
        const QMatrix4x4 inv = (view.camera.projectionMatrix(frame.radius, float(size.width()) / float(size.height())) *
                                view.camera.viewMatrix(frame.radius))
                                   .inverted();
        const float ndcX = 2.f * (float(x) + 0.5f) / float(size.width()) - 1.f, ndcY = 1.f - 2.f * (float(y) + 0.5f) / float(size.height());
        const QVector3D nearP = inv.map(QVector3D(ndcX, ndcY, -1.f)), farP = inv.map(QVector3D(ndcX, ndcY, 1.f));
        const QVector3D d = farP - nearP;
        const float t = (slabFront - nearP[depthAxis]) / d[depthAxis];
        return nearP + d * t;
    }
};

inline TransferFunction1D opaqueTissueTf() {
    TransferFunction1D tf(ValueRange{0, 1000});
    tf.setPoints({{0, {0.9f, 0.9f, 0.9f, 0.f}}, {500, {0.9f, 0.9f, 0.9f, 0.f}}, {1000, {0.9f, 0.9f, 0.9f, 1.f}}});
    return tf;
}

// An n^3 volume of 1 mm voxels, tissue (1000) where inside(u, v, w) says, in voxel coordinates
// with w the depth towards the eye (0 at the back) and u, v the other two axes.
inline IlluminationScene illuminationScene(int n, const std::function<bool(double u, double v, double w)>& inside) {
    IlluminationScene scene;
    scene.view.camera.azimuth = 0.f;
    scene.view.camera.elevation = 0.f;
    scene.view.camera.perspective = false;
    const QVector3D toEye = scene.view.camera.rotationMatrix().inverted().mapVector(QVector3D(0, 0, 1));
    int a = 0;
    for (int i = 1; i < 3; ++i)
        if (std::abs(toEye[i]) > std::abs(toEye[a])) a = i;
    scene.depthAxis = a;
    const bool frontHigh = toEye[a] > 0.f;
    scene.volume = std::make_shared<Volume>(Volume::Dimensions{n, n, n});
    auto* data = scene.volume->addField(QStringLiteral("density"), ScalarType::Int16).as<std::int16_t>();
    const int ua = a == 0 ? 1 : 0, va = a == 2 ? 1 : 2;
    for (int z = 0; z < n; ++z)
        for (int y = 0; y < n; ++y)
            for (int x = 0; x < n; ++x) {
                const int c[3] = {x, y, z};
                const double w = frontHigh ? c[a] : n - 1 - c[a];
                data[scene.volume->index(x, y, z)] = inside(c[ua] + 0.5, c[va] + 0.5, w + 0.5) ? 1000 : 0;
            }
    return scene;
}

// A point given in (u, v, w) voxel coordinates, in the centred frame (mm).
inline QVector3D scenePoint(const IlluminationScene& scene, double u, double v, double w) {
    const int n = scene.volume->dimensions()[0];
    const int a = scene.depthAxis, ua = a == 0 ? 1 : 0, va = a == 2 ? 1 : 2;
    const QVector3D toEye = scene.view.camera.rotationMatrix().inverted().mapVector(QVector3D(0, 0, 1));
    QVector3D p;
    p[ua] = float(u);
    p[va] = float(v);
    p[a] = float(toEye[a] > 0.f ? w : n - w);
    return p - QVector3D(float(n), float(n), float(n)) * 0.5f;
}

// A slab 8 voxels thick at the back of a 96^3 volume, and a ball of radius 9 in front of it, 24
// voxels before the slab's face (a light at 45 degrees throws its shadow 24 voxels aside).
inline IlluminationScene ballBeforeSlab() {
    constexpr int n = 96;
    IlluminationScene scene = illuminationScene(n, [](double u, double v, double w) {
        const double du = u - 48, dv = v - 48, dw = w - 36;
        return (w >= 4 && w < 12) || du * du + dv * dv + dw * dw < 81.0;
    });
    scene.ballCentre = scenePoint(scene, 48, 48, 36);
    scene.ballRadius = 9.f;
    scene.slabFront = scenePoint(scene, 0, 0, 12)[scene.depthAxis];
    return scene;
}

// A slab 20 voxels thick with a pit of radius 4 and depth 10 cut into the middle of its face.
inline IlluminationScene pitInSlab() {
    constexpr int n = 64;
    IlluminationScene scene = illuminationScene(n, [](double u, double v, double w) {
        const double du = u - 32, dv = v - 32;
        const bool pit = du * du + dv * dv < 16.0 && w >= 12;
        return w >= 2 && w < 22 && !pit;
    });
    scene.pitCentre = scenePoint(scene, 32, 32, 22);
    scene.pitRadius = 4.f;
    scene.slabFront = scene.pitCentre[scene.depthAxis];
    return scene;
}

// The mean grey of the pixels `which` picks (and their count).
inline std::pair<double, int> meanGrey(const QImage& image, const std::function<bool(int x, int y)>& which) {
    double sum = 0;
    int count = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x)
            if (which(x, y)) {
                sum += qGray(image.pixel(x, y));
                ++count;
            }
    return {count ? sum / count : 0.0, count};
}

// The ball scene's slab pixels: in the ball's umbra (the ray from the slab towards the light
// passes well inside the ball), or well lit (well outside it, and the ball not in front).
enum class SlabPixel { Umbra, Lit, Other };
inline SlabPixel classifySlabPixel(const IlluminationScene& scene, const QVector3D& toLight, int x, int y, QSize size) {
    const QVector3D p = scene.slabPoint(x, y, size);
    const int n = scene.volume->dimensions()[0];
    for (int i = 0; i < 3; ++i)
        if (i != scene.depthAxis && std::abs(p[i]) > float(n) * 0.5f - 4.f) return SlabPixel::Other;  // the volume's edges
    const QVector3D toBall = scene.ballCentre - p;
    const float along = QVector3D::dotProduct(toBall, toLight);
    const float off = (toBall - toLight * along).length();
    // The eye's ray, along the depth axis: does it pass the ball?
    QVector3D lateral = toBall;
    lateral[scene.depthAxis] = 0.f;
    if (lateral.length() < scene.ballRadius + 2.f) return SlabPixel::Other;
    if (along > 0.f && off < scene.ballRadius - 3.f) return SlabPixel::Umbra;
    if (along < 0.f || off > scene.ballRadius + 5.f) return SlabPixel::Lit;
    return SlabPixel::Other;
}

}  // namespace tfd::test
