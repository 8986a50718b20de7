#include "Histogram2DView.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

namespace tfd::tf2d {

namespace {

constexpr double kHandleRadius = 5.0;
const QColor kPalette[] = {QColor(240, 200, 150), QColor(110, 170, 255), QColor(250, 120, 100), QColor(140, 230, 140), QColor(230, 230, 110)};

QColor colourOf(const Rgba& c, int alpha) { return QColor::fromRgbF(c.r, c.g, c.b, float(alpha) / 255.f); }

// The outline of a widget in plot coordinates.
std::vector<QPointF> outline(const tf2d::Widget& w, double aspect) {
    using Shape = tf2d::Widget::Shape;
    if (w.shape == Shape::Rectangle) return {{w.x0, w.y0}, {w.x1, w.y0}, {w.x1, w.y1}, {w.x0, w.y1}};
    if (w.shape == Shape::Triangle) {
        const double low = std::max(0.0, w.y0), hwLow = w.y1 > 0 ? w.halfWidth * low / w.y1 : 0.0;
        return {{w.centreX - hwLow, low}, {w.centreX + hwLow, low}, {w.centreX + w.halfWidth, w.y1}, {w.centreX - w.halfWidth, w.y1}};
    }
    // The Gaussian's 2-sigma ellipse: axes sigmaX and sigmaY / aspect in the turned plane.
    std::vector<QPointF> pts;
    const double a = w.angleDegrees * M_PI / 180.0, c = std::cos(a), s = std::sin(a);
    for (int k = 0; k < 48; ++k) {
        const double t = 2.0 * M_PI * k / 48.0;
        const double u = 2.0 * w.sigmaX * std::cos(t), v = 2.0 * (w.sigmaY / aspect) * std::sin(t);
        const double X = c * u - s * v, Y = s * u + c * v;
        pts.emplace_back(w.centreX + X, w.centreY + Y * aspect);
    }
    return pts;
}

}  // namespace

Histogram2DView::Histogram2DView(Document* document, InteractionState* interaction, QWidget* parent)
    : QWidget(parent), m_doc(document), m_interaction(interaction) {
    setObjectName(QStringLiteral("histogram2DView"));
    setMouseTracking(true);
    setFocusPolicy(Qt::StrongFocus);
    setMinimumSize(320, 160);
    setToolTip(
        tr("Double-click: add a widget · drag: move · drag a handle: resize · Shift+drag a Gaussian: turn it · "
           "Delete: remove · wheel: zoom · middle or Alt+drag: pan"));
    connect(m_doc, &Document::transferFunctionChanged, this, [this] {
        if (!tf() || m_selected >= int(tf()->widgets().size())) select(-1);
        update();
    });
    if (m_interaction) {
        connect(m_interaction, &InteractionState::probeChanged, this, qOverload<>(&QWidget::update));
        connect(m_interaction, &InteractionState::viewVisibilityChanged, this, qOverload<>(&QWidget::update));
    }
}

const tf2d::TransferFunction2D* Histogram2DView::tf() const { return dynamic_cast<const tf2d::TransferFunction2D*>(&m_doc->transferFunction()); }

void Histogram2DView::setHistogram(std::shared_ptr<const tf2d::Histogram2D> histogram) {
    const bool first = !m_histogram || !histogram || m_histogram->x.span() != histogram->x.span() || m_histogram->y.span() != histogram->y.span();
    m_histogram = std::move(histogram);
    m_histogramImage = m_histogram ? m_histogram->image() : QImage();
    if (first) fitToHistogram();
    update();
}

void Histogram2DView::fitToHistogram() {
    if (m_histogram) {
        m_viewX = m_histogram->x;
        m_viewY = m_histogram->y;
    }
    update();
}

void Histogram2DView::select(int widget) {
    if (widget == m_selected) return;
    m_selected = widget;
    emit selectionChanged();
    update();
}

QRectF Histogram2DView::plotRect() const { return QRectF(58, 8, std::max(10.0, width() - 66.0), std::max(10.0, height() - 44.0)); }

QPointF Histogram2DView::toScreen(double x, double y) const {
    const QRectF r = plotRect();
    return {r.left() + (x - m_viewX.min) / m_viewX.span() * r.width(), r.bottom() - (y - m_viewY.min) / m_viewY.span() * r.height()};
}

QPointF Histogram2DView::toPlot(QPointF s) const {
    const QRectF r = plotRect();
    return {m_viewX.min + (s.x() - r.left()) / r.width() * m_viewX.span(), m_viewY.min + (r.bottom() - s.y()) / r.height() * m_viewY.span()};
}

std::vector<QPointF> Histogram2DView::handles(int index) const {
    const auto* t = tf();
    if (!t || index < 0 || index >= int(t->widgets().size())) return {};
    const tf2d::Widget& w = t->widgets()[std::size_t(index)];
    using Shape = tf2d::Widget::Shape;
    if (w.shape == Shape::Rectangle) return {toScreen(w.x0, w.y0), toScreen(w.x1, w.y0), toScreen(w.x1, w.y1), toScreen(w.x0, w.y1)};
    if (w.shape == Shape::Triangle) return {toScreen(w.centreX + w.halfWidth, w.y1), toScreen(w.centreX, std::max(0.0, w.y0))};
    const double a = w.angleDegrees * M_PI / 180.0, c = std::cos(a), s = std::sin(a), k = t->aspect();
    return {toScreen(w.centreX + c * w.sigmaX, w.centreY + s * w.sigmaX * k), toScreen(w.centreX - s * w.sigmaY / k, w.centreY + c * w.sigmaY)};
}

void Histogram2DView::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    p.fillRect(rect(), QColor(20, 22, 26));
    const QRectF r = plotRect();
    p.fillRect(r, QColor(8, 8, 10));
    if (!m_histogramImage.isNull()) {
        p.save();
        p.setClipRect(r);
        const QRectF target(toScreen(m_histogram->x.min, m_histogram->y.max), toScreen(m_histogram->x.max, m_histogram->y.min));
        p.drawImage(target, m_histogramImage);
        p.restore();
    }
    paintAxes(p, r);
    p.save();
    p.setClipRect(r);
    paintVisibility(p);
    paintWidgets(p);
    paintProbe(p);
    p.restore();
    if (!tf()) {
        p.setPen(QColor(200, 200, 210));
        p.drawText(r, Qt::AlignCenter, tr("The active transfer function is not a 2D TF: New 2D TF starts one."));
    }
}

void Histogram2DView::paintVisibility(QPainter& p) const {
    // The view's visibility per 2D bin (issue 26), in orange over the histogram, when the 3D view
    // drew this TF's attributes: bins in the derived fields' units, scaled to the plot's.
    const auto h = m_interaction ? m_interaction->viewVisibility() : nullptr;
    const auto* f = tf();
    const auto& volume = m_doc->volume();
    if (!h || !h->isTwoDimensional() || !f || !volume || h->xLabel != f->x().name() || h->yLabel != f->y().name()) return;
    const double top = *std::max_element(h->bins.begin(), h->bins.end());
    if (top <= 0.0) return;
    const double sx = f->x().isDerived() ? tf2d::TransferFunction2D::unitScale(f->x(), *volume) : 1.0;
    const double sy = f->y().isDerived() ? tf2d::TransferFunction2D::unitScale(f->y(), *volume) : 1.0;
    const double wx = h->x.span() / h->width, wy = h->y.span() / h->height;
    for (int j = 0; j < h->height; ++j)
        for (int i = 0; i < h->width; ++i) {
            const double v = h->bins[std::size_t(j) * std::size_t(h->width) + std::size_t(i)];
            if (v <= 0.0) continue;
            const QPointF a = toScreen((h->x.min + i * wx) * sx, (h->y.min + (j + 1) * wy) * sy);
            const QPointF b = toScreen((h->x.min + (i + 1) * wx) * sx, (h->y.min + j * wy) * sy);
            p.fillRect(QRectF(a, b), QColor(255, 150, 40, 40 + int(200.0 * std::sqrt(v / top))));
        }
    p.setPen(QColor(255, 190, 120));
    p.drawText(plotRect().adjusted(6, 4, -6, -4), Qt::AlignTop | Qt::AlignRight, tr("orange: visibility in the view"));
}

void Histogram2DView::paintAxes(QPainter& p, const QRectF& r) const {
    p.setPen(QColor(150, 150, 160));
    p.drawRect(r);
    const QString xName = m_histogram ? m_histogram->xAttribute.name() : QStringLiteral("value");
    const QString yName = m_histogram ? m_histogram->yAttribute.name() : QStringLiteral("gradient-magnitude");
    QFont f = p.font();
    f.setPixelSize(10);
    p.setFont(f);
    for (int k = 0; k <= 4; ++k) {
        const double x = m_viewX.min + k * m_viewX.span() / 4, y = m_viewY.min + k * m_viewY.span() / 4;
        const QPointF sx = toScreen(x, m_viewY.min), sy = toScreen(m_viewX.min, y);
        p.drawLine(sx, sx + QPointF(0, 4));
        p.drawText(QRectF(sx.x() - 40, r.bottom() + 4, 80, 14), Qt::AlignHCenter | Qt::AlignTop, QString::number(x, 'g', 4));
        p.drawLine(sy, sy - QPointF(4, 0));
        p.drawText(QRectF(0, sy.y() - 7, r.left() - 6, 14), Qt::AlignRight | Qt::AlignVCenter, QString::number(y, 'g', 3));
    }
    const QString xUnit = xName == QLatin1String("value") ? tr("data units") : QString();
    const QString yUnit = yName == QLatin1String("gradient-magnitude")  ? tr("per mm")
                          : yName == QLatin1String("second-derivative") ? tr("per mm²")
                                                                        : QString();
    p.drawText(QRectF(r.left(), r.bottom() + 18, r.width(), 14), Qt::AlignCenter,
               xUnit.isEmpty() ? xName : QStringLiteral("%1 (%2)").arg(xName, xUnit));
    p.save();
    p.translate(10, r.center().y());
    p.rotate(-90);
    p.drawText(QRectF(-r.height() / 2, -8, r.height(), 14), Qt::AlignCenter, yUnit.isEmpty() ? yName : QStringLiteral("%1 (%2)").arg(yName, yUnit));
    p.restore();
}

void Histogram2DView::paintWidgets(QPainter& p) const {
    const auto* t = tf();
    if (!t) return;
    for (int i = 0; i < int(t->widgets().size()); ++i) {
        const tf2d::Widget& w = t->widgets()[std::size_t(i)];
        QPolygonF poly;
        for (const QPointF& q : outline(w, t->aspect())) poly << toScreen(q.x(), q.y());
        p.setBrush(colourOf(w.colour, int(40 + 120 * w.colour.a)));
        p.setPen(QPen(i == m_selected ? QColor(Qt::white) : colourOf(w.colour, 255), i == m_selected ? 2.0 : 1.2));
        p.drawPolygon(poly);
        if (i != m_selected) continue;
        p.setBrush(Qt::white);
        for (const QPointF& h : handles(i)) p.drawRect(QRectF(h.x() - 3.5, h.y() - 3.5, 7, 7));
    }
}

void Histogram2DView::paintProbe(QPainter& p) const {
    const auto* t = tf();
    const auto& volume = m_doc->volume();
    if (!t || !volume || !m_interaction || !m_interaction->probe()) return;
    const auto& probe = *m_interaction->probe();
    const auto& d = volume->dimensions();
    const int vx = std::clamp(int(std::lround(probe.voxel.x())), 0, d[0] - 1), vy = std::clamp(int(std::lround(probe.voxel.y())), 0, d[1] - 1),
              vz = std::clamp(int(std::lround(probe.voxel.z())), 0, d[2] - 1);
    const std::size_t i = volume->index(vx, vy, vz);
    double coords[2];
    const tf2d::Attribute* attrs[2] = {&t->x(), &t->y()};
    for (int k = 0; k < 2; ++k) {
        const tf2d::Attribute& a = *attrs[k];
        if (!a.isDerived()) {
            const int f = a.kind == tf2d::Attribute::Kind::Value ? t->field() : a.field;
            if (f >= volume->fieldCount()) return;
            coords[k] = volume->field(f).value(i);
            continue;
        }
        const auto field = m_doc->derived().find<DerivedField>(t->derivedKey(a));
        if (!field) return;
        coords[k] = field->value(i) * tf2d::TransferFunction2D::unitScale(a, *volume);
    }
    const QPointF c = toScreen(coords[0], coords[1]);
    p.setBrush(Qt::NoBrush);
    p.setPen(QPen(Qt::white, 2));
    p.drawRect(QRectF(c.x() - 4, c.y() - 4, 8, 8));
}

int Histogram2DView::widgetAt(QPointF screen) const {
    const auto* t = tf();
    if (!t) return -1;
    // The last drawn (on top) first.
    for (int i = int(t->widgets().size()) - 1; i >= 0; --i) {
        QPolygonF poly;
        for (const QPointF& q : outline(t->widgets()[std::size_t(i)], t->aspect())) poly << toScreen(q.x(), q.y());
        if (poly.containsPoint(screen, Qt::OddEvenFill)) return i;
    }
    return -1;
}

int Histogram2DView::handleAt(QPointF screen) const {
    const auto hs = handles(m_selected);
    for (int k = 0; k < int(hs.size()); ++k)
        if (QLineF(hs[std::size_t(k)], screen).length() <= kHandleRadius + 1) return k;
    return -1;
}

void Histogram2DView::commit(std::vector<tf2d::Widget> widgets, const QString& text, EditPhase phase) {
    const auto* t = tf();
    if (!t) return;
    auto edited = std::make_unique<tf2d::TransferFunction2D>(*t);
    edited->setWidgets(std::move(widgets));
    m_doc->editTransferFunction(std::move(edited), text, phase);
}

int Histogram2DView::addWidget(double x, double y) {
    const auto* t = tf();
    if (!t) return -1;
    using Shape = tf2d::Widget::Shape;
    tf2d::Widget w;
    w.shape = m_shape;
    const double sx = m_viewX.span(), sy = m_viewY.span();
    const QColor c = kPalette[t->widgets().size() % std::size(kPalette)];
    w.colour = {float(c.redF()), float(c.greenF()), float(c.blueF()), 0.5f};
    w.falloff = 0.3f;
    if (m_shape == Shape::Rectangle) {
        w.x0 = x - 0.04 * sx, w.x1 = x + 0.04 * sx, w.y0 = std::max(m_viewY.min, y - 0.1 * sy), w.y1 = y + 0.1 * sy;
    } else if (m_shape == Shape::Triangle) {
        w.centreX = x;
        w.y1 = std::max(y, m_viewY.min + 0.3 * sy);
        w.y0 = 0.0;
        w.halfWidth = 0.05 * sx;
    } else {
        w.centreX = x, w.centreY = y, w.sigmaX = 0.03 * sx, w.sigmaY = 0.08 * sy;
    }
    std::vector<tf2d::Widget> widgets = t->widgets();
    widgets.push_back(w);
    const int index = int(widgets.size()) - 1;
    commit(std::move(widgets),
           tr("Add %1").arg(m_shape == Shape::Rectangle  ? tr("rectangle")
                            : m_shape == Shape::Triangle ? tr("triangle")
                                                         : tr("Gaussian")),
           EditPhase::Single);
    select(index);
    return index;
}

void Histogram2DView::removeSelected() {
    const auto* t = tf();
    if (!t || m_selected < 0 || m_selected >= int(t->widgets().size())) return;
    std::vector<tf2d::Widget> widgets = t->widgets();
    widgets.erase(widgets.begin() + m_selected);
    select(-1);
    commit(std::move(widgets), tr("Remove widget"), EditPhase::Single);
}

void Histogram2DView::mousePressEvent(QMouseEvent* event) {
    const QPointF pos = event->position();
    m_lastScreen = pos;
    m_pressPlot = toPlot(pos);
    m_pressViewX = m_viewX, m_pressViewY = m_viewY;
    if (event->button() == Qt::MiddleButton || (event->button() == Qt::LeftButton && event->modifiers() & Qt::AltModifier)) {
        m_drag = Drag::Pan;
        return;
    }
    if (event->button() != Qt::LeftButton || !tf()) return;
    if (const int h = handleAt(pos); h >= 0) {
        m_drag = Drag::Handle;
        m_handle = h;
    } else if (const int w = widgetAt(pos); w >= 0) {
        select(w);
        const bool gaussian = tf()->widgets()[std::size_t(w)].shape == tf2d::Widget::Shape::Gaussian;
        m_drag = gaussian && (event->modifiers() & Qt::ShiftModifier) ? Drag::Rotate : Drag::Move;
    } else {
        select(-1);
        m_drag = Drag::None;
        return;
    }
    m_pressWidget = tf()->widgets()[std::size_t(m_selected)];
}

void Histogram2DView::dragTo(QPointF screen, EditPhase phase) {
    const auto* t = tf();
    if (!t || m_selected < 0 || m_selected >= int(t->widgets().size())) return;
    using Shape = tf2d::Widget::Shape;
    const QPointF at = toPlot(screen);
    const double dx = at.x() - m_pressPlot.x(), dy = at.y() - m_pressPlot.y(), k = t->aspect();
    tf2d::Widget w = m_pressWidget;
    QString text;
    if (m_drag == Drag::Move) {
        text = tr("Move widget");
        w.x0 += dx, w.x1 += dx, w.centreX += dx, w.centreY += dy;
        // A triangle's apex stays at zero gradient: its gradient band moves.
        const double shift = w.shape == Shape::Triangle ? std::max(dy, -w.y0) : dy;
        w.y0 += shift, w.y1 += shift;
    } else if (m_drag == Drag::Rotate) {
        text = tr("Turn Gaussian");
        auto angleOf = [&](QPointF q) { return std::atan2((q.y() - w.centreY) / k, q.x() - w.centreX); };
        w.angleDegrees = m_pressWidget.angleDegrees + (angleOf(at) - angleOf(m_pressPlot)) * 180.0 / M_PI;
    } else {
        text = tr("Resize widget");
        if (w.shape == Shape::Rectangle) {
            (m_handle == 0 || m_handle == 3 ? w.x0 : w.x1) = at.x();
            (m_handle <= 1 ? w.y0 : w.y1) = at.y();
            if (w.x0 > w.x1) std::swap(w.x0, w.x1);
            if (w.y0 > w.y1) std::swap(w.y0, w.y1);
        } else if (w.shape == Shape::Triangle) {
            if (m_handle == 0) {
                w.halfWidth = std::max(std::abs(at.x() - w.centreX), 1e-9);
                w.y1 = std::max(at.y(), w.y0 + 1e-9);
            } else {
                w.y0 = std::clamp(at.y(), 0.0, w.y1 - 1e-9);
            }
        } else {
            const double a = w.angleDegrees * M_PI / 180.0, c = std::cos(a), s = std::sin(a);
            const double X = at.x() - w.centreX, Y = (at.y() - w.centreY) / k;
            if (m_handle == 0)
                w.sigmaX = std::max(std::abs(c * X + s * Y), 1e-9);
            else
                w.sigmaY = std::max(std::abs(-s * X + c * Y) * k, 1e-9);
        }
    }
    std::vector<tf2d::Widget> widgets = t->widgets();
    widgets[std::size_t(m_selected)] = w;
    commit(std::move(widgets), text, phase);
}

void Histogram2DView::mouseMoveEvent(QMouseEvent* event) {
    const QPointF pos = event->position();
    if (m_drag == Drag::Pan) {
        const QRectF r = plotRect();
        const double dx = (pos.x() - m_lastScreen.x()) / r.width() * m_viewX.span(), dy = (pos.y() - m_lastScreen.y()) / r.height() * m_viewY.span();
        m_viewX = {m_viewX.min - dx, m_viewX.max - dx};
        m_viewY = {m_viewY.min + dy, m_viewY.max + dy};
        m_lastScreen = pos;
        update();
        return;
    }
    if (m_drag != Drag::None) {
        dragTo(pos, EditPhase::Dragging);
        return;
    }
    const QPointF at = toPlot(pos);
    if (plotRect().contains(pos) && m_histogram) {
        const std::uint32_t n = m_histogram->count(m_histogram->binX(at.x()), m_histogram->binY(at.y()));
        emit hoverChanged(tr("%1 %2, %3 %4: %n voxel(s)", nullptr, int(std::min<std::uint32_t>(n, INT32_MAX)))
                              .arg(m_histogram->xAttribute.name())
                              .arg(at.x(), 0, 'g', 5)
                              .arg(m_histogram->yAttribute.name())
                              .arg(at.y(), 0, 'g', 4));
    }
    setCursor(handleAt(pos) >= 0 ? Qt::SizeAllCursor : widgetAt(pos) >= 0 ? Qt::OpenHandCursor : Qt::CrossCursor);
}

void Histogram2DView::mouseReleaseEvent(QMouseEvent* event) {
    if (m_drag == Drag::Move || m_drag == Drag::Handle || m_drag == Drag::Rotate) dragTo(event->position(), EditPhase::Finished);
    m_drag = Drag::None;
    m_handle = -1;
}

void Histogram2DView::mouseDoubleClickEvent(QMouseEvent* event) {
    if (event->button() != Qt::LeftButton || !plotRect().contains(event->position()) || widgetAt(event->position()) >= 0) return;
    const QPointF at = toPlot(event->position());
    addWidget(at.x(), at.y());
}

void Histogram2DView::wheelEvent(QWheelEvent* event) {
    const double steps = event->angleDelta().y() / 120.0;
    if (steps == 0) return;
    const double f = std::pow(0.85, steps);
    const QPointF at = toPlot(event->position());
    const bool onlyX = event->modifiers() & Qt::ControlModifier, onlyY = event->modifiers() & Qt::ShiftModifier;
    if (!onlyY) m_viewX = {at.x() - (at.x() - m_viewX.min) * f, at.x() + (m_viewX.max - at.x()) * f};
    if (!onlyX) m_viewY = {at.y() - (at.y() - m_viewY.min) * f, at.y() + (m_viewY.max - at.y()) * f};
    update();
}

void Histogram2DView::keyPressEvent(QKeyEvent* event) {
    if (event->key() == Qt::Key_Delete || event->key() == Qt::Key_Backspace) {
        removeSelected();
        return;
    }
    QWidget::keyPressEvent(event);
}

}  // namespace tfd::tf2d
