#include "TransferFunctionPlot.h"

#include <QColorDialog>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

namespace tfd::manual {

namespace {
constexpr double kPickRadius = 7.0;
constexpr int kHistogramBins = 512;
constexpr std::size_t kMaxDrawnPoints = 64;  // tables edited bin by bin have a point per bin
QColor toColor(const Rgba& c, float alpha = 1.f) { return QColor::fromRgbF(c.r, c.g, c.b, alpha); }
Rgba toRgba(const QColor& c, float alpha) { return {float(c.redF()), float(c.greenF()), float(c.blueF()), alpha}; }
}  // namespace

TransferFunctionPlot::TransferFunctionPlot(Document* document, InteractionState* interaction, QWidget* parent)
    : QWidget(parent), m_doc(document), m_interaction(interaction) {
    setObjectName(QStringLiteral("transferFunctionPlot"));
    setMouseTracking(true);
    setFocusPolicy(Qt::StrongFocus);
    setMinimumSize(320, 150);
    setToolTip(
        tr("Points mode: click adds a point, drag moves it, double-click picks its colour, right-click removes it.\n"
           "Draw mode: drag to draw the opacity.\nRight-drag: select an interval (Up/Down scale its opacity).\n"
           "Wheel: zoom · Middle or Alt+drag: pan"));
    connect(m_doc, &Document::volumeChanged, this, [this] {
        m_selected = -1;
        m_interval.reset();
        resetView();
        recomputeHistogram();
        update();
        emit selectionChanged();
    });
    connect(m_doc, &Document::transferFunctionChanged, this, [this] {
        if (!tf() || m_selected >= int(tf()->points().size()) || !pointsVisible()) select(-1);
        if (tf() && (m_counts.empty() || !(tf()->range() == m_histogramRange) || tf()->field() != m_histogramField)) recomputeHistogram();
        update();
        emit selectionChanged();
    });
    if (m_interaction) {
        connect(m_interaction, &InteractionState::probeChanged, this, qOverload<>(&QWidget::update));
        connect(m_interaction, &InteractionState::viewVisibilityChanged, this, qOverload<>(&QWidget::update));
        connect(m_interaction, &InteractionState::rayVisibilityChanged, this, qOverload<>(&QWidget::update));
        // The dual-domain click: raise the opacity at the probed value.
        connect(m_interaction, &InteractionState::probeClicked, this, [this](const ProbeSample& s) {
            if (tf()) commit(manual::raiseOpacityAt(*tf(), s.value, 0.15f), tr("Raise opacity at probed value"));
        });
    }
    resetView();
    recomputeHistogram();
}

void TransferFunctionPlot::setMode(Mode mode) {
    m_mode = mode;
    update();
}

void TransferFunctionPlot::setLogHistogram(bool on) {
    m_logHistogram = on;
    update();
}

void TransferFunctionPlot::resetView() {
    if (tf()) m_view = tf()->range();
}

void TransferFunctionPlot::setViewRange(ValueRange range) {
    if (!(range.max > range.min) || !std::isfinite(range.min) || !std::isfinite(range.max)) return;
    // Never zoom closer than a tenth of a table bin: there is nothing to see below that.
    const double minSpan = tf() ? tf()->range().span() / tf()->tableSize() * 0.1 : 1e-9;
    if (range.span() < minSpan) {
        const double c = 0.5 * (range.min + range.max);
        range = {c - 0.5 * minSpan, c + 0.5 * minSpan};
    }
    m_view = range;
    update();
}

void TransferFunctionPlot::fitToWindow() {
    resetView();
    update();
}

void TransferFunctionPlot::fitToData() {
    const auto& volume = m_doc->volume();
    if (!volume || !tf()) return;
    const ScalarField& field = volume->field(std::min(tf()->field(), volume->fieldCount() - 1));
    const ValueRange r = field.range();
    const auto counts = field.histogram(kHistogramBins, r);
    std::uint64_t total = 0;
    for (auto c : counts) total += c;
    if (total == 0) return;
    const std::uint64_t cut = total / 1000;  // 0.1 % at each end
    std::size_t lo = 0, hi = counts.size() - 1;
    for (std::uint64_t acc = 0; lo < counts.size() && (acc += counts[lo]) <= cut;) ++lo;
    for (std::uint64_t acc = 0; hi > lo && (acc += counts[hi]) <= cut;) --hi;
    const double w = r.span() / double(counts.size());
    setViewRange({r.min + double(lo) * w, r.min + double(hi + 1) * w});
}

void TransferFunctionPlot::setInterval(std::optional<Interval> interval) {
    if (interval && interval->hi < interval->lo) std::swap(interval->lo, interval->hi);
    m_interval = interval;
    if (m_interaction)
        m_interaction->setSelectedRange(interval && interval->hi > interval->lo ? std::optional<ValueRange>(ValueRange{interval->lo, interval->hi})
                                                                                : std::nullopt);
    update();
    emit selectionChanged();
}

void TransferFunctionPlot::setShowVisibility(bool on) {
    m_showVisibility = on;
    update();
}

std::optional<double> TransferFunctionPlot::visibilityShareAt(double value) const {
    const auto histogram = m_interaction ? m_interaction->viewVisibility() : nullptr;
    if (!histogram || histogram->isEmpty() || histogram->isTwoDimensional()) return std::nullopt;
    const double total = histogram->total();
    if (total <= 0.0) return 0.0;
    return histogram->bins[std::size_t(histogram->xBin(value))] / total;
}

void TransferFunctionPlot::commit(TransferFunction1D edited, const QString& text, EditPhase phase) {
    m_doc->editTransferFunction(std::make_unique<TransferFunction1D>(std::move(edited)), text, phase);
}

void TransferFunctionPlot::paintInterval(const QColor& colour) {
    if (!tf() || !m_interval || !colour.isValid()) return;
    commit(manual::paintInterval(*tf(), m_interval->lo, m_interval->hi, toRgba(colour, 1.f)), tr("Paint interval"));
}

void TransferFunctionPlot::scaleInterval(float factor) {
    if (!tf() || !m_interval) return;
    commit(manual::scaleOpacity(*tf(), m_interval->lo, m_interval->hi, factor), tr("Scale interval opacity"));
}

void TransferFunctionPlot::insertShape(manual::Shape shape, float peak) {
    if (!tf()) return;
    const Interval where = m_interval.value_or(Interval{m_view.min + m_view.span() / 3.0, m_view.max - m_view.span() / 3.0});
    commit(manual::insertShape(*tf(), shape, where.lo, where.hi, peak), tr("Insert shape"));
}

void TransferFunctionPlot::editSelectedPoint(double value, float opacity, const QColor& colour) {
    if (!tf() || m_selected < 0) return;
    TransferFunction1D edited = *tf();
    m_selected = edited.movePoint(m_selected, {value, toRgba(colour, opacity)});
    commit(std::move(edited), tr("Edit control point"));
    emit selectionChanged();
}

QRectF TransferFunctionPlot::plotRect() const { return QRectF(8, 8, width() - 16, height() - 30); }

QPointF TransferFunctionPlot::toScreen(double value, double opacity) const {
    const QRectF r = plotRect();
    return {r.left() + (value - m_view.min) / m_view.span() * r.width(), r.bottom() - opacity * r.height()};
}

double TransferFunctionPlot::valueAt(double x) const {
    const QRectF r = plotRect();
    return m_view.min + (x - r.left()) / r.width() * m_view.span();
}

double TransferFunctionPlot::opacityAt(double y) const {
    const QRectF r = plotRect();
    return std::clamp((r.bottom() - y) / r.height(), 0.0, 1.0);
}

void TransferFunctionPlot::recomputeHistogram() {
    m_counts.clear();
    const auto& volume = m_doc->volume();
    if (!volume || !tf()) return;
    m_histogramRange = tf()->range();
    m_histogramField = tf()->field();
    m_counts = volume->field(std::min(m_histogramField, volume->fieldCount() - 1)).histogram(kHistogramBins, m_histogramRange);
}

bool TransferFunctionPlot::pointsVisible() const { return tf() && tf()->points().size() <= kMaxDrawnPoints; }

void TransferFunctionPlot::select(int index) {
    if (index == m_selected) return;
    m_selected = index;
    emit selectionChanged();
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
    p.save();
    p.setClipRect(r.adjusted(0, -1, 0, 30));
    const int columns = std::max(1, int(r.width()));
    // Histogram: one bar per screen column, from the bins that column covers.
    if (!m_counts.empty()) {
        double maxValue = 0.0;
        auto transform = [&](double c) { return m_logHistogram ? std::log1p(c) : c; };
        for (auto c : m_counts) maxValue = std::max(maxValue, transform(double(c)));
        const double binWidth = m_histogramRange.span() / double(m_counts.size());
        for (int x = 0; x < columns && maxValue > 0; ++x) {
            const double v0 = valueAt(r.left() + x), v1 = valueAt(r.left() + x + 1);
            const auto b0 = std::clamp<long>(long((v0 - m_histogramRange.min) / binWidth), 0, long(m_counts.size()) - 1);
            const auto b1 = std::clamp<long>(long((v1 - m_histogramRange.min) / binWidth), b0, long(m_counts.size()) - 1);
            if (v1 < m_histogramRange.min || v0 > m_histogramRange.max) continue;
            std::uint64_t c = 0;
            for (long b = b0; b <= b1; ++b) c = std::max(c, m_counts[std::size_t(b)]);
            const double h = transform(double(c)) / maxValue * r.height();
            p.fillRect(QRectF(r.left() + x, r.bottom() - h, 1.0, h), QColor(70, 74, 84));
        }
    }
    // Visibility: the view's (orange area) and one pixel's ray (green bars), each scaled to its
    // own largest bin, over the data histogram and under the TF.
    auto drawVisibility = [&](const VisibilityHistogram& h, const QColor& fill, const QColor& line, bool bars) {
        const std::vector<double> profile = h.profile();
        const double top = *std::max_element(profile.begin(), profile.end());
        if (top <= 0.0) return;
        QPainterPath area;
        area.moveTo(r.left(), r.bottom());
        for (int x = 0; x < columns; ++x) {
            const double v0 = valueAt(r.left() + x), v1 = valueAt(r.left() + x + 1);
            double peak = 0.0;
            if (v1 >= h.x.min && v0 <= h.x.max)
                for (int b = h.xBin(v0); b <= h.xBin(v1); ++b) peak = std::max(peak, profile[std::size_t(b)]);
            const double y = r.bottom() - 0.9 * peak / top * r.height();
            if (bars && peak > 0.0) p.fillRect(QRectF(r.left() + x, y, 1.0, r.bottom() - y), fill);
            area.lineTo(r.left() + x + 0.5, y);
        }
        area.lineTo(r.right(), r.bottom());
        if (!bars) {
            p.setPen(QPen(line, 1.2));
            p.setBrush(fill);
            p.drawPath(area);
            p.setBrush(Qt::NoBrush);
        }
    };
    const auto viewVisibility = m_interaction && m_showVisibility ? m_interaction->viewVisibility() : nullptr;
    if (viewVisibility && !viewVisibility->isTwoDimensional() && !viewVisibility->isEmpty())
        drawVisibility(*viewVisibility, QColor(255, 150, 40, 70), QColor(255, 160, 60, 200), false);
    const auto ray = m_interaction ? m_interaction->rayVisibility() : nullptr;
    if (ray && !ray->isTwoDimensional() && !ray->isEmpty()) drawVisibility(*ray, QColor(90, 230, 120, 170), QColor(90, 230, 120), true);
    // The interval of influence.
    if (m_interval) {
        const double x0 = toScreen(m_interval->lo, 0).x(), x1 = toScreen(m_interval->hi, 0).x();
        p.fillRect(QRectF(QPointF(x0, r.top()), QPointF(x1, r.bottom())), QColor(90, 140, 255, 45));
        p.setPen(QPen(QColor(120, 160, 255), 1, Qt::DashLine));
        p.drawLine(QPointF(x0, r.top()), QPointF(x0, r.bottom()));
        p.drawLine(QPointF(x1, r.top()), QPointF(x1, r.bottom()));
    }
    // The area under the opacity curve in the TF's colours, the colour bar below, and the curve.
    const auto& table = f->table();
    QPainterPath curve;
    for (int x = 0; x < columns; ++x) {
        const double value = valueAt(r.left() + x + 0.5);
        const Rgba c = table[std::size_t(f->binOf(value))];
        const double top = r.bottom() - double(c.a) * r.height();
        p.setPen(QPen(toColor(c, 0.75f), 1.0));
        p.drawLine(QPointF(r.left() + x + 0.5, r.bottom()), QPointF(r.left() + x + 0.5, top));
        p.setPen(QPen(toColor(c), 1.0));
        p.drawLine(QPointF(r.left() + x + 0.5, r.bottom() + 4), QPointF(r.left() + x + 0.5, height() - 4));
        const QPointF at(r.left() + x + 0.5, r.bottom() - double(f->evaluate(value).a) * r.height());
        if (x == 0)
            curve.moveTo(at);
        else
            curve.lineTo(at);
    }
    p.setPen(QPen(QColor(235, 235, 235), 1.5));
    p.setBrush(Qt::NoBrush);
    p.drawPath(curve);
    if (pointsVisible()) {
        const auto& pts = f->points();
        for (int i = 0; i < int(pts.size()); ++i) {
            const QPointF c = toScreen(pts[std::size_t(i)].value, pts[std::size_t(i)].colour.a);
            p.setBrush(toColor(pts[std::size_t(i)].colour));
            p.setPen(QPen(i == m_selected ? QColor(255, 210, 60) : QColor(240, 240, 240), i == m_selected ? 2.5 : 1.2));
            p.drawEllipse(c, 5.0, 5.0);
        }
    }
    // The probed voxel's value: a white square on the curve.
    if (const auto* probe = m_interaction && m_interaction->probe() ? &*m_interaction->probe() : nullptr) {
        const QPointF c = toScreen(probe->value, f->evaluate(probe->value).a);
        p.setPen(QPen(Qt::black, 1));
        p.setBrush(Qt::white);
        p.drawRect(QRectF(c.x() - 4, c.y() - 4, 8, 8));
    }
    // The value under the cursor, in a small box beside it (thesis 4.3.5).
    if (m_hover && r.contains(*m_hover)) {
        const QString text = QString::number(valueAt(m_hover->x()), 'f', 1);
        const QRectF box = QFontMetricsF(font()).boundingRect(text).adjusted(-4, -2, 4, 2);
        QRectF placed = box.translated(*m_hover + QPointF(12, -10) - box.topLeft());
        if (placed.right() > r.right()) placed.moveRight(m_hover->x() - 12);
        p.setPen(QColor(20, 20, 24));
        p.setBrush(QColor(250, 240, 190));
        p.drawRoundedRect(placed, 3, 3);
        p.drawText(placed, Qt::AlignCenter, text);
    }
    p.restore();
    p.setPen(QColor(150, 150, 160));
    p.setBrush(Qt::NoBrush);
    p.drawRect(r);
    p.setPen(QColor(190, 190, 200));
    p.drawText(QRectF(r.left() + 4, r.top() + 2, 200, 16), Qt::AlignLeft, QString::number(m_view.min, 'f', 1));
    p.drawText(QRectF(r.right() - 204, r.top() + 2, 200, 16), Qt::AlignRight, QString::number(m_view.max, 'f', 1));
    p.drawText(QRectF(r.left(), r.top() + 2, r.width(), 16), Qt::AlignHCenter, m_mode == Mode::Draw ? tr("Draw") : tr("Points"));
    if (viewVisibility || ray) {
        QStringList legend;
        if (viewVisibility) legend << tr("orange: visibility in the view");
        if (ray) legend << tr("green: this pixel's ray");
        p.setPen(QColor(255, 190, 120));
        p.drawText(QRectF(r.left() + 4, r.top() + 18, r.width() - 8, 16), Qt::AlignLeft, legend.join(QStringLiteral(" · ")));
    }
}

int TransferFunctionPlot::pointNear(const QPointF& pos) const {
    if (!pointsVisible()) return -1;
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

void TransferFunctionPlot::mousePressEvent(QMouseEvent* event) {
    if (!tf()) return;
    const QPointF pos = event->position();
    m_dragLast = pos;
    if (event->button() == Qt::MiddleButton || (event->button() == Qt::LeftButton && (event->modifiers() & Qt::AltModifier))) {
        m_drag = Drag::Pan;
        return;
    }
    const int hit = m_mode == Mode::Points ? pointNear(pos) : -1;
    if (event->button() == Qt::RightButton) {
        if (hit >= 0) {
            TransferFunction1D edited = *tf();
            edited.removePoint(hit);
            select(-1);
            commit(std::move(edited), tr("Remove control point"));
            return;
        }
        m_drag = Drag::Interval;
        m_intervalAnchor = valueAt(pos.x());
        setInterval(Interval{m_intervalAnchor, m_intervalAnchor});
        return;
    }
    if (event->button() != Qt::LeftButton) return;
    if (m_mode == Mode::Draw) {
        m_drag = Drag::Draw;
        const double v = valueAt(pos.x());
        const float a = float(opacityAt(pos.y()));
        commit(manual::drawOpacity(*tf(), v, a, v, a), tr("Draw opacity"), EditPhase::Dragging);
        return;
    }
    if (hit >= 0) {
        select(hit);
    } else {
        const double value = std::clamp(valueAt(pos.x()), tf()->range().min, tf()->range().max);
        Rgba colour = tf()->evaluate(value);
        colour.a = float(opacityAt(pos.y()));
        TransferFunction1D edited = *tf();
        const int index = edited.addPoint({value, colour});
        // The insertion opens a drag: moving before release refines it within the same command.
        commit(std::move(edited), tr("Add control point"), EditPhase::Dragging);
        select(index);
    }
    m_drag = Drag::Point;
    update();
}

void TransferFunctionPlot::mouseMoveEvent(QMouseEvent* event) {
    if (!tf()) return;
    const QPointF pos = event->position();
    const double value = valueAt(pos.x()), opacity = opacityAt(pos.y());
    const QString unit = m_doc->volume() && m_doc->volume()->modality == QLatin1String("CT") ? tr(" HU") : QString();
    m_hover = pos;
    update();
    QString hover =
        tr("value %1%2, opacity %3 (TF %4)").arg(value, 0, 'f', 1).arg(unit).arg(opacity, 0, 'f', 2).arg(double(tf()->evaluate(value).a), 0, 'f', 2);
    if (const auto share = visibilityShareAt(value)) hover += tr(", visibility %1 % of the view in this bin").arg(100.0 * *share, 0, 'f', 2);
    emit hoverChanged(hover);
    switch (m_drag) {
        case Drag::None: return;
        case Drag::Pan: {
            const double dv = valueAt(m_dragLast.x()) - value;
            setViewRange({m_view.min + dv, m_view.max + dv});
            break;
        }
        case Drag::Interval: setInterval(Interval{m_intervalAnchor, value}); break;
        case Drag::Draw:
            commit(manual::drawOpacity(*tf(), valueAt(m_dragLast.x()), float(opacityAt(m_dragLast.y())), value, float(opacity)), tr("Draw opacity"),
                   EditPhase::Dragging);
            break;
        case Drag::Point: {
            if (m_selected < 0) break;
            ControlPoint point = tf()->points()[std::size_t(m_selected)];
            point.value = std::clamp(value, tf()->range().min, tf()->range().max);
            point.colour.a = float(opacity);
            TransferFunction1D edited = *tf();
            m_selected = edited.movePoint(m_selected, point);
            commit(std::move(edited), tr("Move control point"), EditPhase::Dragging);
            emit selectionChanged();
            break;
        }
    }
    m_dragLast = pos;
}

void TransferFunctionPlot::mouseReleaseEvent(QMouseEvent*) {
    const Drag drag = std::exchange(m_drag, Drag::None);
    if (!tf()) return;
    if (drag == Drag::Point) commit(*tf(), tr("Move control point"), EditPhase::Finished);
    if (drag == Drag::Draw) commit(*tf(), tr("Draw opacity"), EditPhase::Finished);
    if (drag == Drag::Interval && m_interval && m_interval->hi - m_interval->lo <= 0.0) setInterval(std::nullopt);
}

void TransferFunctionPlot::mouseDoubleClickEvent(QMouseEvent* event) {
    const int hit = m_mode == Mode::Points ? pointNear(event->position()) : -1;
    if (hit < 0 || !tf()) return;
    const ControlPoint point = tf()->points()[std::size_t(hit)];
    const QColor chosen = QColorDialog::getColor(toColor(point.colour), this, tr("Control Point Colour"));
    if (!chosen.isValid()) return;
    select(hit);
    editSelectedPoint(point.value, point.colour.a, chosen);
}

void TransferFunctionPlot::wheelEvent(QWheelEvent* event) {
    // Zoom about the cursor: the value under it stays where it is.
    const double anchor = valueAt(event->position().x());
    const double factor = std::pow(0.999, double(event->angleDelta().y()));
    setViewRange({anchor - (anchor - m_view.min) * factor, anchor + (m_view.max - anchor) * factor});
    event->accept();
}

void TransferFunctionPlot::keyPressEvent(QKeyEvent* event) {
    switch (event->key()) {
        case Qt::Key_Delete:
        case Qt::Key_Backspace:
            if (m_selected >= 0 && tf()) {
                TransferFunction1D edited = *tf();
                edited.removePoint(m_selected);
                select(-1);
                commit(std::move(edited), tr("Remove control point"));
                return;
            }
            break;
        case Qt::Key_Up:
        case Qt::Key_Plus:
            if (m_interval) return scaleInterval(1.1f);
            break;
        case Qt::Key_Down:
        case Qt::Key_Minus:
            if (m_interval) return scaleInterval(1.f / 1.1f);
            break;
        case Qt::Key_Escape:
            if (m_interval) return setInterval(std::nullopt);
            break;
        default: break;
    }
    QWidget::keyPressEvent(event);
}

void TransferFunctionPlot::leaveEvent(QEvent*) {
    m_hover.reset();
    update();
    emit hoverChanged(QString());
}

}  // namespace tfd::manual
