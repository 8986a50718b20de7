#pragma once
// The SOM designer's map: a grid (a square) or a sphere (an orthographic disc that turns with the
// right mouse button) showing one of three layers: signature elements as RGB, the current TF over
// a checkerboard (opacity blended by log(1 + 200 a) / log(201)), or a log-scale histogram of the
// voxels over the map. A circle follows the mouse: its centre is the Gaussian's peak, its radius
// sigma, its colour k from blue (0) to red (1). Wheel, +/- change sigma; Up/Down change k; Space
// commits. A cross marks the map position of the voxel probed in the 3D view.

#include "MapTransferFunction.h"
#include "SomReduction.h"

#include <QImage>
#include <QQuaternion>
#include <QWidget>

#include <memory>
#include <optional>

namespace tfd::som {

class MapView : public QWidget {
    Q_OBJECT
public:
    enum class Layer { Signature, TransferFunction, Histogram };

    explicit MapView(QWidget* parent = nullptr);

    // The trained map and the voxel histogram over the map (MapTransferFunction's texel layout).
    void setMap(std::shared_ptr<const SomMap> map, std::vector<std::uint32_t> histogram, int histogramResolution);
    const SomMap* map() const { return m_map.get(); }
    void setTransferFunction(std::shared_ptr<const MapTransferFunction> tf);
    void setLayer(Layer layer);
    Layer layer() const { return m_layer; }
    void setElements(std::array<int, 3> elements);
    void setHoverMark(std::optional<QVector3D> mapPosition);

    const MapGaussian& gaussian() const { return m_gaussian; }
    void setGaussian(const MapGaussian& g);
    bool isGaussianActive() const { return m_active; }

    // Widget pixel <-> map position (nullopt outside the map).
    std::optional<QVector3D> mapPositionAt(QPointF pixel) const;
    std::optional<QPointF> pixelOf(const QVector3D& mapPosition) const;

signals:
    void gaussianChanged();
    void gaussianLeft();
    void commitRequested();

protected:
    void paintEvent(QPaintEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void leaveEvent(QEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;
    QSize sizeHint() const override { return {320, 320}; }

private:
    bool isSphere() const { return m_map && m_map->topology().kind() == SomTopology::Kind::Sphere; }
    QRectF mapRect() const;
    QImage renderLayer(int size) const;
    void changeSigma(float factor);
    void changeK(float delta);

    std::shared_ptr<const SomMap> m_map;
    std::shared_ptr<const MapTransferFunction> m_tf;
    std::vector<std::uint32_t> m_histogram;
    int m_histogramRes = 0;
    Layer m_layer = Layer::Signature;
    std::array<int, 3> m_elements{0, 1, 2};
    QQuaternion m_rotation;
    MapGaussian m_gaussian;
    bool m_active = false;
    std::optional<QVector3D> m_hover;
    mutable QImage m_cache;
    mutable bool m_cacheValid = false;
    QPoint m_rotateFrom;
    bool m_rotating = false;
};

}  // namespace tfd::som
