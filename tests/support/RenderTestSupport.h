#pragma once
// What the renderer tests share: an offscreen GL context with the scans their rows name, a
// volume opened by source, a ball phantom with its TF, and the sample count an image drawn with
// RenderSettings::countSamples carries.

#include "TestData.h"
#include "render/OffscreenRenderer.h"

#include "tfd/TransferFunction1D.h"
#include "tfd/VolumeIO.h"

#include <QTest>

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

// The GL tests' fixture: the context, and the built-in sample, mricron's ch2 MRI and the Philips
// head CT, each read once (TFD_OPEN_GL_SCANS in initTestCase).
struct GlScans {
    gl::OffscreenRenderer gl;
    std::shared_ptr<Volume> sample, ch2, ct;

    // "sample", "ch2" or "ct".
    const std::shared_ptr<Volume>& scan(const QString& name) const {
        return name == QLatin1String("sample") ? sample : name == QLatin1String("ch2") ? ch2 : ct;
    }
    QImage render(const Volume& volume, const TransferFunction& tf, const ViewState& view, const gl::RenderSettings& s, QSize size) {
        return gl.render(volume, tf.classification({volume, nullptr}), view, s, size);
    }
};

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

// The GL context and the three scans, each required (a missing one names its package).
#define TFD_OPEN_GL_SCANS(scans)                                                         \
    do {                                                                                 \
        QString glError;                                                                 \
        QVERIFY2((scans).gl.initialize(&glError), qPrintable(glError));                  \
        qInfo("GL: %s", qPrintable((scans).gl.description()));                           \
        (scans).sample = ::tfd::test::load(::tfd::VolumeIO::sampleSource());             \
        QVERIFY((scans).sample);                                                         \
        TFD_REQUIRE_FILE(::tfd::test::ch2Path(), "Debian's mricron-data");               \
        (scans).ch2 = ::tfd::test::load(::tfd::test::ch2Path());                         \
        QVERIFY((scans).ch2);                                                            \
        TFD_REQUIRE_FILE(::tfd::test::philipsCtFolder(), "the clone's tests/data/real"); \
        (scans).ct = ::tfd::test::load(::tfd::test::philipsCtFolder());                  \
        QVERIFY((scans).ct);                                                             \
    } while (false)
