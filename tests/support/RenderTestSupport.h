#pragma once
// What the renderer tests share: a volume opened by source, a ball phantom with its TF, and the
// sample count an image drawn with RenderSettings::countSamples carries.

#include "tfd/TransferFunction1D.h"
#include "tfd/VolumeIO.h"

#include <QImage>
#include <QtGlobal>

#include <array>
#include <memory>

namespace tfd::test {

inline std::shared_ptr<Volume> load(const QString& source) {
    NullJobControl control;
    QString error;
    auto volume = VolumeIO::open(source, control, &error);
    if (!volume) qWarning("%s: %s", qPrintable(source), qPrintable(error));
    return std::shared_ptr<Volume>(std::move(volume));
}

// An n^3 Int16 volume: 1000 inside the ball (centre in voxel indices, radius in voxels), 0 outside.
inline std::shared_ptr<Volume> ballVolume(int n, std::array<double, 3> centre, double radius) {
    auto ball = std::make_shared<Volume>(Volume::Dimensions{n, n, n});
    auto* data = ball->addField(QStringLiteral("density"), ScalarType::Int16).as<std::int16_t>();
    for (int z = 0; z < n; ++z)
        for (int y = 0; y < n; ++y)
            for (int x = 0; x < n; ++x) {
                const double dx = x - centre[0], dy = y - centre[1], dz = z - centre[2];
                data[(std::size_t(z) * std::size_t(n) + std::size_t(y)) * std::size_t(n) + std::size_t(x)] =
                    dx * dx + dy * dy + dz * dz < radius * radius ? 1000 : 0;
            }
    return ball;
}

// For ballVolume: transparent up to 500, rising to `inside` at the ball's 1000.
inline TransferFunction1D ballTf(Rgba inside) {
    TransferFunction1D tf(ValueRange{0, 1000});
    tf.setPoints({{0, {inside.r, inside.g, inside.b, 0.f}}, {500, {inside.r, inside.g, inside.b, 0.f}}, {1000, inside}});
    return tf;
}

// The samples each ray classified, summed over an image drawn with RenderSettings::countSamples.
inline qint64 sampleTotal(const QImage& counts) {
    qint64 total = 0;
    for (int y = 0; y < counts.height(); ++y)
        for (int x = 0; x < counts.width(); ++x) total += qint64(counts.pixelColor(x, y).red()) * 256 + counts.pixelColor(x, y).green();
    return total;
}

}  // namespace tfd::test
