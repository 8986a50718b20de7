#include "MapView.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

namespace tfd::som {

MapView::MapView(QWidget* parent) : QWidget(parent) {
    setObjectName(QStringLiteral("somMapView"));
    setMouseTracking(true);
    setFocusPolicy(Qt::StrongFocus);
    setMinimumSize(200, 200);
    setToolTip(
        tr("Move the circle over the map; wheel or +/- changes its width, Up/Down its opacity, Space commits it. "
           "Right-drag turns a spherical map."));
}

void MapView::setMap(std::shared_ptr<const SomMap> map, std::vector<std::uint32_t> histogram, int histogramResolution) {
    m_map = std::move(map);
    m_histogram = std::move(histogram);
    m_histogramRes = histogramResolution;
    m_gaussian = MapGaussian{};
    if (isSphere()) {
        m_gaussian.centre = QVector3D(0, 0, 1);
        m_gaussian.sigma = 0.25f;
    }
    m_cacheValid = false;
    update();
}

void MapView::setTransferFunction(std::shared_ptr<const MapTransferFunction> tf) {
    m_tf = std::move(tf);
    if (m_layer == Layer::TransferFunction) m_cacheValid = false;
    update();
}

void MapView::setLayer(Layer layer) {
    m_layer = layer;
    m_cacheValid = false;
    update();
}

void MapView::setElements(std::array<int, 3> elements) {
    m_elements = elements;
    m_cacheValid = false;
    update();
}

void MapView::setHoverMark(std::optional<QVector3D> p) {
    m_hover = p;
    update();
}

void MapView::setGaussian(const MapGaussian& g) {
    m_gaussian = g;
    m_gaussian.k = std::clamp(g.k, 0.f, 1.f);
    m_gaussian.sigma = std::clamp(g.sigma, 0.005f, isSphere() ? 1.5f : 0.5f);
    m_active = true;
    update();
    emit gaussianChanged();
}

QRectF MapView::mapRect() const {
    const double side = std::min(width(), height()) - 8.0;
    return {(width() - side) / 2.0, (height() - side) / 2.0, side, side};
}

std::optional<QVector3D> MapView::mapPositionAt(QPointF pixel) const {
    if (!m_map) return std::nullopt;
    const QRectF r = mapRect();
    const double u = (pixel.x() - r.left()) / r.width(), v = (pixel.y() - r.top()) / r.height();
    if (!isSphere()) {
        if (u < 0 || u > 1 || v < 0 || v > 1) return std::nullopt;
        return QVector3D(float(u), float(v), 0.f);
    }
    const float x = float(2 * u - 1), y = float(1 - 2 * v);
    const float r2 = x * x + y * y;
    if (r2 > 1.f) return std::nullopt;
    return m_rotation.inverted().rotatedVector(QVector3D(x, y, std::sqrt(1.f - r2))).normalized();
}

std::optional<QPointF> MapView::pixelOf(const QVector3D& p) const {
    if (!m_map) return std::nullopt;
    const QRectF r = mapRect();
    if (!isSphere()) return QPointF(r.left() + double(p.x()) * r.width(), r.top() + double(p.y()) * r.height());
    const QVector3D v = m_rotation.rotatedVector(p.normalized());
    if (v.z() < 0) return std::nullopt;  // on the far side
    return QPointF(r.left() + (double(v.x()) + 1) / 2 * r.width(), r.top() + (1 - double(v.y())) / 2 * r.height());
}

QImage MapView::renderLayer(int size) const {
    QImage img(size, size, QImage::Format_ARGB32_Premultiplied);
    img.fill(Qt::transparent);
    if (!m_map) return img;
    const QRectF r = mapRect();
    std::uint32_t maxCount = 1;
    for (auto c : m_histogram) maxCount = std::max(maxCount, c);
    const double logMax = std::log1p(double(maxCount));
    for (int y = 0; y < size; ++y) {
        auto* line = reinterpret_cast<QRgb*>(img.scanLine(y));
        for (int x = 0; x < size; ++x) {
            const QPointF pixel(r.left() + (x + 0.5) * r.width() / size, r.top() + (y + 0.5) * r.height() / size);
            const auto p = mapPositionAt(pixel);
            if (!p) continue;
            float cr = 0, cg = 0, cb = 0;
            switch (m_layer) {
                case Layer::Signature: {
                    const std::vector<float> w = interpolateMapWeights(*m_map, *p);
                    auto el = [&](int i) { return i >= 0 && i < int(w.size()) ? std::clamp(w[std::size_t(i)], 0.f, 1.f) : 0.f; };
                    cr = el(m_elements[0]);
                    cg = el(m_elements[1]);
                    cb = el(m_elements[2]);
                    break;
                }
                case Layer::TransferFunction: {
                    const bool dark = ((x / 12) + (y / 12)) % 2 == 0;
                    const float checker = dark ? 0.35f : 0.6f;
                    const Rgba c = m_tf ? m_tf->lookup(*p) : Rgba{};
                    const float a = MapTransferFunction::blendedAlpha(c.a);
                    cr = c.r * a + checker * (1 - a);
                    cg = c.g * a + checker * (1 - a);
                    cb = c.b * a + checker * (1 - a);
                    break;
                }
                case Layer::Histogram: {
                    if (m_histogram.empty()) break;
                    // The histogram's bins are laid out as a map TF's texels: find this pixel's bin.
                    int bin;
                    const int res = std::max(1, m_histogramRes);
                    if (!isSphere()) {
                        bin = std::clamp(int(p->y() * float(res)), 0, res - 1) * res + std::clamp(int(p->x() * float(res)), 0, res - 1);
                    } else {
                        int face;
                        float s, t;
                        cubeMapAddress(*p, face, s, t);
                        bin = face * res * res + std::clamp(int(t * float(res)), 0, res - 1) * res + std::clamp(int(s * float(res)), 0, res - 1);
                    }
                    if (std::size_t(bin) >= m_histogram.size()) break;
                    const float v = float(std::log1p(double(m_histogram[std::size_t(bin)])) / logMax);
                    cr = std::min(1.f, 3 * v);
                    cg = std::clamp(3 * v - 1, 0.f, 1.f);
                    cb = std::clamp(3 * v - 2, 0.f, 1.f);
                    break;
                }
            }
            line[x] = qRgb(int(cr * 255), int(cg * 255), int(cb * 255));
        }
    }
    return img;
}

void MapView::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.fillRect(rect(), palette().window());
    if (!m_map) {
        p.setPen(palette().text().color());
        p.drawText(rect().adjusted(12, 12, -12, -12), Qt::AlignCenter | Qt::TextWordWrap, tr("Train a map to lay the voxels' signatures out here."));
        return;
    }
    if (!m_cacheValid) {
        m_cache = renderLayer(192);
        m_cacheValid = true;
    }
    const QRectF r = mapRect();
    p.setRenderHint(QPainter::SmoothPixmapTransform);
    p.drawImage(r, m_cache);
    p.setRenderHint(QPainter::Antialiasing);
    p.setPen(QPen(palette().mid().color(), 1));
    p.setBrush(Qt::NoBrush);
    if (isSphere())
        p.drawEllipse(r);
    else
        p.drawRect(r);
    if (m_active) {
        if (const auto c = pixelOf(m_gaussian.centre)) {
            const double radius = isSphere() ? std::sin(std::min(double(m_gaussian.sigma), 1.5)) * r.width() / 2
                                             : double(m_gaussian.sigma) * r.width();
            const QColor colour = QColor::fromRgbF(m_gaussian.k, 0.15f, 1.f - m_gaussian.k);
            p.setPen(QPen(colour, 2));
            p.drawEllipse(*c, radius, radius);
            p.drawEllipse(*c, 2.0, 2.0);
        }
    }
    if (m_hover) {
        if (const auto c = pixelOf(*m_hover)) {
            p.setPen(QPen(Qt::white, 2));
            p.drawLine(*c - QPointF(7, 0), *c + QPointF(7, 0));
            p.drawLine(*c - QPointF(0, 7), *c + QPointF(0, 7));
        }
    }
    p.setPen(palette().text().color());
    p.drawText(rect().adjusted(6, 4, -6, -4), Qt::AlignBottom | Qt::AlignLeft,
               tr("sigma %1  k %2").arg(double(m_gaussian.sigma), 0, 'f', 3).arg(double(m_gaussian.k), 0, 'f', 2));
}

void MapView::mouseMoveEvent(QMouseEvent* event) {
    if (m_rotating) {
        const QPoint d = event->position().toPoint() - m_rotateFrom;
        m_rotateFrom = event->position().toPoint();
        const float scale = 180.f / float(std::max(1.0, mapRect().width()));
        m_rotation = QQuaternion::fromAxisAndAngle(0, 1, 0, float(d.x()) * scale) * QQuaternion::fromAxisAndAngle(1, 0, 0, float(d.y()) * scale) *
                     m_rotation;
        m_cacheValid = false;
        update();
        return;
    }
    if (const auto p = mapPositionAt(event->position())) {
        MapGaussian g = m_gaussian;
        g.centre = *p;
        setGaussian(g);
    }
}

void MapView::mousePressEvent(QMouseEvent* event) {
    setFocus();
    if (event->button() == Qt::RightButton && isSphere()) {
        m_rotating = true;
        m_rotateFrom = event->position().toPoint();
    }
}

void MapView::mouseReleaseEvent(QMouseEvent* event) {
    if (event->button() == Qt::RightButton) m_rotating = false;
    // A left click commits as Space does: the quickest way to add what the preview shows.
    if (event->button() == Qt::LeftButton && m_active && mapPositionAt(event->position())) emit commitRequested();
}

void MapView::changeSigma(float factor) {
    MapGaussian g = m_gaussian;
    g.sigma *= factor;
    setGaussian(g);
}

void MapView::changeK(float delta) {
    MapGaussian g = m_gaussian;
    g.k += delta;
    setGaussian(g);
}

void MapView::wheelEvent(QWheelEvent* event) {
    if (!m_map) return;
    changeSigma(event->angleDelta().y() > 0 ? 1.1f : 1.f / 1.1f);
    event->accept();
}

void MapView::keyPressEvent(QKeyEvent* event) {
    if (!m_map) return QWidget::keyPressEvent(event);
    switch (event->key()) {
        case Qt::Key_Plus:
        case Qt::Key_Equal: changeSigma(1.1f); break;
        case Qt::Key_Minus: changeSigma(1.f / 1.1f); break;
        case Qt::Key_Up: changeK(0.05f); break;
        case Qt::Key_Down: changeK(-0.05f); break;
        case Qt::Key_Space:
            if (m_active) emit commitRequested();
            break;
        default: QWidget::keyPressEvent(event); return;
    }
    event->accept();
}

void MapView::leaveEvent(QEvent*) {
    if (!m_rotating) emit gaussianLeft();
}

void MapView::resizeEvent(QResizeEvent*) { m_cacheValid = false; }

}  // namespace tfd::som
