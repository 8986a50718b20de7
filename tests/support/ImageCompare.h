#pragma once
// Image distances for the renderer tests: PSNR over RGB (99 dB for identical images) and the RMS
// difference in 8-bit levels.

#include <QColor>
#include <QImage>

#include <cmath>

namespace tfd::test {

inline double meanSquaredError(const QImage& a, const QImage& b) {
    double se = 0.0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x) {
            const QColor p = a.pixelColor(x, y), q = b.pixelColor(x, y);
            se += std::pow(p.red() - q.red(), 2) + std::pow(p.green() - q.green(), 2) + std::pow(p.blue() - q.blue(), 2);
        }
    return se / (3.0 * a.width() * a.height());
}

inline double psnr(const QImage& a, const QImage& b) {
    const double mse = meanSquaredError(a, b);
    return mse > 0 ? 10.0 * std::log10(255.0 * 255.0 / mse) : 99.0;
}

inline double rmsDifference(const QImage& a, const QImage& b) { return std::sqrt(meanSquaredError(a, b)); }

// Pixels of two images of one size whose red, green and blue differences add up to more than `levels`.
inline int pixelsDiffering(const QImage& a, const QImage& b, int levels = 8) {
    int n = 0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x) {
            const QColor p = a.pixelColor(x, y), q = b.pixelColor(x, y);
            n += std::abs(p.red() - q.red()) + std::abs(p.green() - q.green()) + std::abs(p.blue() - q.blue()) > levels;
        }
    return n;
}

inline int pixelsShowingVolume(const QImage& image, QColor background = QColor(24, 26, 32)) {
    int lit = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) lit += image.pixelColor(x, y) != background;
    return lit;
}

}  // namespace tfd::test
