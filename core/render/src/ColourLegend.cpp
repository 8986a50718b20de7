#include "tfd/ColourLegend.h"
#include "tfd/ColourMaps.h"

#include <QFont>
#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>

namespace tfd {

QString legendTitle(const Volume& volume, int field) {
    const int f = std::clamp(field, 0, volume.fieldCount() - 1);
    const QString name = volume.field(f).name();
    if (f == 0 && volume.modality == QLatin1String("CT")) return (name.isEmpty() ? QStringLiteral("CT") : name) + QStringLiteral(" (HU)");
    return name.isEmpty() ? QStringLiteral("value") : name;
}

std::vector<double> legendTicks(double lo, double hi, int count) {
    std::vector<double> ticks;
    if (!(hi > lo) || count < 1) return ticks;
    const double raw = (hi - lo) / count;
    const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
    double step = magnitude;
    for (double m : {1.0, 2.0, 5.0, 10.0})
        if (m * magnitude >= raw) {
            step = m * magnitude;
            break;
        }
    for (double v = std::ceil(lo / step) * step; v <= hi + 1e-9 * step; v += step) ticks.push_back(std::abs(v) < 1e-12 * step ? 0.0 : v);
    return ticks;
}

std::unique_ptr<TransferFunction1D> legendTransferFunction(const TransferFunction& tf, const Volume& volume, const DerivedData* derived) {
    const ClassifyContext context{volume, derived};
    return tf.toOneDimensional(&context);
}

bool paintColourLegend(QImage& image, const TransferFunction& tf, const Volume& volume, const DerivedData* derived) {
    const auto one = legendTransferFunction(tf, volume, derived);
    return one && paintColourLegend(image, *one, legendTitle(volume, one->field()));
}

bool paintColourLegend(QImage& image, const TransferFunction1D& tf, const QString& title) {
    if (image.isNull()) return false;
    const ValueRange r = visibleRange(tf);
    const int h = image.height(), w = image.width();
    const int barHeight = std::max(16, int(h * 0.6)), barWidth = std::max(6, int(std::min(w, h) * 0.035));
    const int fontPixels = std::max(8, int(std::min(w, h) * 0.028));
    QFont font;
    font.setPixelSize(fontPixels);
    const QFontMetrics metrics(font);
    const std::vector<double> ticks = legendTicks(r.min, r.max);
    int labelWidth = 0;
    for (double t : ticks) labelWidth = std::max(labelWidth, metrics.horizontalAdvance(QString::number(t, 'g', 6)));
    const int margin = fontPixels;
    const int barLeft = w - margin - labelWidth - fontPixels / 2 - barWidth, barTop = (h - barHeight) / 2;

    QPainter p(&image);
    p.setRenderHint(QPainter::Antialiasing);
    p.setFont(font);
    // The colours, top = the high end, as scalar bars read.
    for (int y = 0; y < barHeight; ++y) {
        const double v = r.max - r.span() * (y + 0.5) / barHeight;
        const Rgba c = tf.evaluate(v);
        p.fillRect(QRect(barLeft, barTop + y, barWidth, 1), QColor::fromRgbF(c.r, c.g, c.b));
    }
    // The opacity across the bar (0 at the left edge, 1 at the right).
    QPainterPath opacity;
    for (int y = 0; y < barHeight; ++y) {
        const double v = r.max - r.span() * (y + 0.5) / barHeight;
        const QPointF pt(barLeft + barWidth * double(std::clamp(tf.evaluate(v).a, 0.f, 1.f)), barTop + y + 0.5);
        if (y == 0)
            opacity.moveTo(pt);
        else
            opacity.lineTo(pt);
    }
    p.setPen(QPen(QColor(255, 255, 255, 200), std::max(1.0, barWidth / 8.0)));
    p.drawPath(opacity);
    p.setPen(QPen(QColor(230, 230, 230), 1));
    p.setBrush(Qt::NoBrush);
    p.drawRect(QRectF(barLeft - 0.5, barTop - 0.5, barWidth + 1, barHeight + 1));
    for (double t : ticks) {
        const double y = barTop + barHeight * (r.max - t) / r.span();
        p.drawLine(QPointF(barLeft + barWidth, y), QPointF(barLeft + barWidth + fontPixels / 3.0, y));
        p.drawText(QPointF(barLeft + barWidth + fontPixels / 2.0, y + metrics.ascent() / 2.5), QString::number(t, 'g', 6));
    }
    const int titleWidth = metrics.horizontalAdvance(title);
    p.drawText(QPointF(std::max(0, std::min(barLeft, w - margin - titleWidth)), barTop - fontPixels * 0.7), title);
    return true;
}

}  // namespace tfd
