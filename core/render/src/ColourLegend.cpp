#include "tfd/ColourLegend.h"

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

namespace {

// Colour and opacity at a value, from a table's entries at their bin centres (linear between
// them, the end entries held beyond), as the renderers read a 1D table.
Rgba sample(const Table1D& t, double v) {
    const int n = int(t.table.size());
    const double x = (v - t.axis.range.min) / t.axis.range.span() * n - 0.5;
    const int i = std::clamp(int(std::floor(x)), 0, n - 1), j = std::min(i + 1, n - 1);
    const float f = float(std::clamp(x - i, 0.0, 1.0));
    const Rgba& a = t.table[std::size_t(i)];
    const Rgba& b = t.table[std::size_t(j)];
    return {a.r + (b.r - a.r) * f, a.g + (b.g - a.g) * f, a.b + (b.b - a.b) * f, a.a + (b.a - a.a) * f};
}

// Where the table has opacity: from the bin before the first visible entry to the bin after the
// last (the ramps up and down), or the whole axis when nothing is visible.
ValueRange visibleRange(const Table1D& t) {
    const int n = int(t.table.size());
    int first = -1, last = -1;
    for (int i = 0; i < n; ++i)
        if (t.table[std::size_t(i)].a > 0.f) {
            if (first < 0) first = i;
            last = i;
        }
    if (first < 0) return t.axis.range;
    const double bin = t.axis.range.span() / n;
    return {t.axis.range.min + std::max(0, first - 1) * bin, t.axis.range.min + std::min(n, last + 2) * bin};
}

}  // namespace

std::optional<Table1D> legendTable(const TransferFunction& tf, const Volume& volume, const DerivedData* derived) {
    const Classification c = tf.classification({volume, derived});
    const Table1D* t = c.as<Table1D>();
    if (!t || t->table.empty() || !(t->axis.range.span() > 0) || t->axis.derived) return std::nullopt;
    return *t;
}

bool paintColourLegend(QImage& image, const TransferFunction& tf, const Volume& volume, const DerivedData* derived) {
    const auto table = legendTable(tf, volume, derived);
    return table && paintColourLegend(image, *table, legendTitle(volume, table->axis.field));
}

bool paintColourLegend(QImage& image, const Table1D& table, const QString& title) {
    if (image.isNull() || table.table.empty() || !(table.axis.range.span() > 0)) return false;
    const ValueRange r = visibleRange(table);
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
        const Rgba c = sample(table, v);
        p.fillRect(QRect(barLeft, barTop + y, barWidth, 1), QColor::fromRgbF(c.r, c.g, c.b));
    }
    // The opacity across the bar (0 at the left edge, 1 at the right).
    QPainterPath opacity;
    for (int y = 0; y < barHeight; ++y) {
        const double v = r.max - r.span() * (y + 0.5) / barHeight;
        const QPointF pt(barLeft + barWidth * double(std::clamp(sample(table, v).a, 0.f, 1.f)), barTop + y + 0.5);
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
