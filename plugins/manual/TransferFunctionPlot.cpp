#include "TransferFunctionPlot.h"

#include <QColorDialog>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>

namespace tfd::plugins {

namespace {
constexpr double kPickRadius = 7.0;
constexpr int kHistogramBins = 256;
QColor toColor(const Rgba& c, float alpha = 1.f) { return QColor::fromRgbF(c.r, c.g, c.b, alpha); }
}  // namespace

TransferFunctionPlot::TransferFunctionPlot(Document* document, QWidget* parent) : QWidget(parent), m_doc(document) {
    setObjectName(QStringLiteral("transferFunctionPlot"));
    setMouseTracking(true);
    setFocusPolicy(Qt::StrongFocus);
    setMinimumSize(300, 140);
    setToolTip(tr("Click to add a point, drag to move it, double-click to choose its colour, right-click or Delete to remove it"));
    connect(m_doc, &Document::volumeChanged, this, [this] {
        m_selected = -1;
        recomputeHistogram();
        update();
    });
    connect(m_doc, &Document::transferFunctionChanged, this, [this] {
        if (tf() && m_selected >= int(tf()->points().size())) m_selected = -1;
        update();
    });
    recomputeHistogram();
}

QRectF TransferFunctionPlot::plotRect() const { return QRectF(8, 8, width() - 16, height() - 30); }

QPointF TransferFunctionPlot::toScreen(double value, double opacity) const {
    const QRectF r = plotRect();
    const ValueRange range = tf() ? tf()->range() : ValueRange{};
    return {r.left() + (value - range.min) / range.span() * r.width(), r.bottom() - opacity * r.height()};
}

double TransferFunctionPlot::valueAt(double x) const {
    const QRectF r = plotRect();
    const ValueRange range = tf() ? tf()->range() : ValueRange{};
    return range.min + std::clamp((x - r.left()) / r.width(), 0.0, 1.0) * range.span();
}

double TransferFunctionPlot::opacityAt(double y) const {
    const QRectF r = plotRect();
    return std::clamp((r.bottom() - y) / r.height(), 0.0, 1.0);
}

void TransferFunctionPlot::recomputeHistogram() {
    m_logHistogram.clear();
    const auto& volume = m_doc->volume();
    if (!volume || !tf()) return;
    const auto counts = volume->primary().histogram(kHistogramBins, tf()->range());
    double maxLog = 0.0;
    for (auto c : counts) maxLog = std::max(maxLog, std::log1p(double(c)));
    for (auto c : counts) m_logHistogram.push_back(maxLog > 0 ? std::log1p(double(c)) / maxLog : 0.0);
}

void TransferFunctionPlot::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    p.fillRect(rect(), QColor(30, 32, 38));
    const QRectF r = plotRect();
    p.fillRect(r, QColor(20, 21, 25));
    const TransferFunction1D* f = tf();
    if (!f) {
        p.setPen(Qt::lightGray);
        p.drawText(r, Qt::AlignCenter, tr("The active transfer function is not one-dimensional."));
        return;
    }
    // Histogram behind everything.
    if (!m_logHistogram.empty()) {
        const double w = r.width() / double(m_logHistogram.size());
        for (std::size_t i = 0; i < m_logHistogram.size(); ++i) {
            const double h = m_logHistogram[i] * r.height();
            p.fillRect(QRectF(r.left() + double(i) * w, r.bottom() - h, w + 0.5, h), QColor(70, 74, 84));
        }
    }
    // The area under the opacity curve, in the TF's colours, and the colour bar below the plot.
    const auto& table = f->table();
    const int columns = std::max(1, int(r.width()));
    for (int x = 0; x < columns; ++x) {
        const double value = valueAt(r.left() + x + 0.5);
        const Rgba c = table[std::size_t(f->binOf(value))];
        const double top = r.bottom() - double(c.a) * r.height();
        p.setPen(QPen(toColor(c, 0.75f), 1.0));
        p.drawLine(QPointF(r.left() + x + 0.5, r.bottom()), QPointF(r.left() + x + 0.5, top));
        p.setPen(QPen(toColor(c), 1.0));
        p.drawLine(QPointF(r.left() + x + 0.5, r.bottom() + 4), QPointF(r.left() + x + 0.5, height() - 4));
    }
    // The curve through the points.
    const auto& pts = f->points();
    if (!pts.empty()) {
        QPainterPath path(toScreen(f->range().min, pts.front().colour.a));
        for (const auto& pt : pts) path.lineTo(toScreen(pt.value, pt.colour.a));
        path.lineTo(toScreen(f->range().max, pts.back().colour.a));
        p.setPen(QPen(QColor(235, 235, 235), 1.5));
        p.setBrush(Qt::NoBrush);
        p.drawPath(path);
        // Tables edited as genes have a point per bin: drawing each would hide the curve.
        if (pts.size() <= 64) {
            for (int i = 0; i < int(pts.size()); ++i) {
                const QPointF c = toScreen(pts[std::size_t(i)].value, pts[std::size_t(i)].colour.a);
                p.setBrush(toColor(pts[std::size_t(i)].colour));
                p.setPen(QPen(i == m_selected ? QColor(255, 210, 60) : QColor(240, 240, 240), i == m_selected ? 2.5 : 1.2));
                p.drawEllipse(c, 5.0, 5.0);
            }
        }
    }
    p.setPen(QColor(150, 150, 160));
    p.setBrush(Qt::NoBrush);
    p.drawRect(r);
}

int TransferFunctionPlot::pointNear(const QPointF& pos) const {
    if (!tf()) return -1;
    const auto& pts = tf()->points();
    int best = -1;
    double bestDistance = kPickRadius;
    for (int i = 0; i < int(pts.size()); ++i) {
        const double d = QLineF(pos, toScreen(pts[std::size_t(i)].value, pts[std::size_t(i)].colour.a)).length();
        if (d <= bestDistance) {
            best = i;
            bestDistance = d;
        }
    }
    return best;
}

void TransferFunctionPlot::commitPoint(int index, ControlPoint point, EditPhase phase, const QString& text) {
    auto edited = std::make_unique<TransferFunction1D>(*tf());
    m_selected = edited->movePoint(index, point);
    m_doc->editTransferFunction(std::move(edited), text, phase);
}

void TransferFunctionPlot::mousePressEvent(QMouseEvent* event) {
    if (!tf()) return;
    const QPointF pos = event->position();
    const int hit = pointNear(pos);
    if (event->button() == Qt::RightButton) {
        if (hit < 0) return;
        auto edited = std::make_unique<TransferFunction1D>(*tf());
        edited->removePoint(hit);
        m_selected = -1;
        m_doc->editTransferFunction(std::move(edited), tr("Remove control point"));
        return;
    }
    if (event->button() != Qt::LeftButton) return;
    if (hit >= 0) {
        m_selected = hit;
    } else {
        const double value = valueAt(pos.x());
        Rgba colour = tf()->evaluate(value);
        colour.a = float(opacityAt(pos.y()));
        auto edited = std::make_unique<TransferFunction1D>(*tf());
        m_selected = edited->addPoint({value, colour});
        // The insertion opens a drag: moving before release refines it within the same command.
        m_doc->editTransferFunction(std::move(edited), tr("Add control point"), EditPhase::Dragging);
    }
    m_dragging = true;
    update();
}

void TransferFunctionPlot::mouseMoveEvent(QMouseEvent* event) {
    if (!tf()) return;
    const QPointF pos = event->position();
    const double value = valueAt(pos.x()), opacity = opacityAt(pos.y());
    const QString unit = m_doc->volume() && m_doc->volume()->modality == QLatin1String("CT") ? tr(" HU") : QString();
    emit hoverChanged(tr("value %1%2, opacity %3").arg(value, 0, 'f', 1).arg(unit).arg(opacity, 0, 'f', 2));
    if (!m_dragging || m_selected < 0) return;
    ControlPoint point = tf()->points()[std::size_t(m_selected)];
    point.value = value;
    point.colour.a = float(opacity);
    commitPoint(m_selected, point, EditPhase::Dragging, tr("Move control point"));
}

void TransferFunctionPlot::mouseReleaseEvent(QMouseEvent* event) {
    if (event->button() != Qt::LeftButton || !m_dragging) return;
    m_dragging = false;
    if (m_selected >= 0 && tf())
        commitPoint(m_selected, tf()->points()[std::size_t(m_selected)], EditPhase::Finished, tr("Move control point"));
}

void TransferFunctionPlot::mouseDoubleClickEvent(QMouseEvent* event) {
    const int hit = pointNear(event->position());
    if (hit < 0 || !tf()) return;
    ControlPoint point = tf()->points()[std::size_t(hit)];
    const QColor chosen = QColorDialog::getColor(toColor(point.colour), this, tr("Control Point Colour"));
    if (!chosen.isValid()) return;
    point.colour = {float(chosen.redF()), float(chosen.greenF()), float(chosen.blueF()), point.colour.a};
    commitPoint(hit, point, EditPhase::Single, tr("Change control point colour"));
}

void TransferFunctionPlot::keyPressEvent(QKeyEvent* event) {
    if ((event->key() == Qt::Key_Delete || event->key() == Qt::Key_Backspace) && m_selected >= 0 && tf()) {
        auto edited = std::make_unique<TransferFunction1D>(*tf());
        edited->removePoint(m_selected);
        m_selected = -1;
        m_doc->editTransferFunction(std::move(edited), tr("Remove control point"));
        return;
    }
    QWidget::keyPressEvent(event);
}

void TransferFunctionPlot::leaveEvent(QEvent*) { emit hoverChanged(QString()); }

}  // namespace tfd::plugins
