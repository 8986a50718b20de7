#include "MprPanel.h"

#include "tfd/CpuRenderer.h"  // VolumeFrame

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QJsonObject>
#include <QLabel>
#include <QMouseEvent>
#include <QPainter>
#include <QPen>
#include <QSignalBlocker>
#include <QVBoxLayout>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

namespace tfd::app {

namespace {
constexpr Mpr::Plane kPlanes[3] = {Mpr::Plane::Axial, Mpr::Plane::Coronal, Mpr::Plane::Sagittal};
const QColor kPlaneColours[3] = {QColor(80, 160, 255), QColor(90, 220, 120), QColor(255, 150, 60)};

int planeIndex(Mpr::Plane p) { return p == Mpr::Plane::Axial ? 0 : p == Mpr::Plane::Coronal ? 1 : 2; }
}  // namespace

MprPanel::MprPanel(Document* document, InteractionState* interaction, QWidget* parent)
    : QWidget(parent), m_doc(document), m_interaction(interaction) {
    setObjectName(QStringLiteral("mprPanel"));
    auto* grid = new QGridLayout(this);
    grid->setContentsMargins(2, 2, 2, 2);
    grid->setSpacing(2);
    for (int i = 0; i < 3; ++i) {
        m_views[i] = new SliceView(document, this, kPlanes[i], this);
        grid->addWidget(m_views[i], i / 2, i % 2);
    }
    auto* controls = new QWidget(this);
    auto* column = new QVBoxLayout(controls);
    m_presets = new QComboBox(controls);
    m_presets->setObjectName(QStringLiteral("mprWindowPresets"));
    m_label = new QLabel(controls);
    m_label->setObjectName(QStringLiteral("mprWindowLabel"));
    m_label->setWordWrap(true);
    column->addWidget(new QLabel(tr("Window / level: right-drag in a view, or"), controls));
    column->addWidget(m_presets);
    column->addWidget(m_label);
    // Thick-slab MIP / MinIP / mean: CT angiography and lung are read on slabs, not single slices.
    auto* slabRow = new QHBoxLayout;
    m_slabMode = new QComboBox(controls);
    m_slabMode->setObjectName(QStringLiteral("mprSlabMode"));
    m_slabMode->addItem(tr("Slice"), int(Mpr::SlabMode::Off));
    m_slabMode->addItem(tr("Slab MIP"), int(Mpr::SlabMode::Maximum));
    m_slabMode->addItem(tr("Slab MinIP"), int(Mpr::SlabMode::Minimum));
    m_slabMode->addItem(tr("Slab mean"), int(Mpr::SlabMode::Mean));
    m_slabMode->setToolTip(tr("Show the highest, lowest or mean value of the slices within the slab around each slice"));
    m_slabThickness = new QDoubleSpinBox(controls);
    m_slabThickness->setObjectName(QStringLiteral("mprSlabThickness"));
    m_slabThickness->setRange(0.5, 200.0);
    m_slabThickness->setDecimals(1);
    m_slabThickness->setSuffix(tr(" mm"));
    m_slabThickness->setValue(m_slab.thicknessMm);
    m_slabThickness->setEnabled(false);
    m_slabThickness->setToolTip(tr("Slab thickness along each view's slice direction"));
    slabRow->addWidget(m_slabMode, 1);
    slabRow->addWidget(m_slabThickness);
    column->addLayout(slabRow);
    auto applySlab = [this] {
        Mpr::Slab slab;
        slab.mode = Mpr::SlabMode(m_slabMode->currentData().toInt());
        slab.thicknessMm = m_slabThickness->value();
        setSlab(slab);
    };
    connect(m_slabMode, qOverload<int>(&QComboBox::currentIndexChanged), this, applySlab);
    connect(m_slabThickness, qOverload<double>(&QDoubleSpinBox::valueChanged), this, applySlab);
    column->addWidget(
        new QLabel(tr("Click: move the crosshair. Wheel: next slice.\nDouble-click: clipping plane here (Shift: another one)."), controls));
    column->addStretch();
    grid->addWidget(controls, 1, 1);
    for (int i = 0; i < 2; ++i) grid->setRowStretch(i, 1), grid->setColumnStretch(i, 1);
    controls->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Ignored);
    connect(m_presets, &QComboBox::activated, this, [this](int index) {
        const auto& volume = m_doc->volume();
        if (!volume) return;
        if (index < int(volume->windows.size()))
            setWindow(volume->windows[std::size_t(index)].centre, volume->windows[std::size_t(index)].width);
        else {  // the full range
            const ValueRange r = volume->field(m_field).range();
            setWindow((r.min + r.max) / 2.0 + 0.5, std::max(1.0, r.span() + 1.0));
        }
    });
    connect(m_doc, &Document::volumeChanged, this, &MprPanel::volumeChanged);
    // Another field chosen: its window, the slices redrawn.
    connect(m_doc, &Document::viewStateChanged, this, [this] {
        if (m_doc->activeField() == m_field || !m_doc->volume()) return;
        m_field = m_doc->activeField();
        fillPresets();
        emit cursorChanged();
    });
    volumeChanged();
}

SliceView* MprPanel::view(Mpr::Plane plane) const { return m_views[planeIndex(plane)]; }

void MprPanel::setCursor(const Mpr::Voxel& voxel) {
    const auto& volume = m_doc->volume();
    if (!volume) return;
    Mpr::Voxel v = voxel;
    for (int a = 0; a < 3; ++a) v[std::size_t(a)] = std::clamp(v[std::size_t(a)], 0, volume->dimensions()[std::size_t(a)] - 1);
    if (v == m_cursor) return;
    m_cursor = v;
    emit cursorChanged();
}

void MprPanel::setWindow(double centre, double width) {
    m_centre = centre;
    m_width = std::max(1.0, width);
    updateLabel();
    emit windowChanged();
}

void MprPanel::setSlab(const Mpr::Slab& slab) {
    m_slab = slab;
    m_slab.thicknessMm = std::clamp(slab.thicknessMm, 0.5, 200.0);
    // The controls follow (a session's slab); their signals come back here with the same slab.
    const QSignalBlocker blockMode(m_slabMode), blockThickness(m_slabThickness);
    m_slabMode->setCurrentIndex(std::max(0, m_slabMode->findData(int(m_slab.mode))));
    m_slabThickness->setValue(m_slab.thicknessMm);
    m_slabThickness->setEnabled(m_slab.mode != Mpr::SlabMode::Off);
    emit windowChanged();  // the views redraw
}

QJsonObject MprPanel::slabToJson() const {
    static const char* const modes[4] = {"off", "mip", "minip", "mean"};
    return {{"mode", QLatin1String(modes[int(m_slab.mode)])}, {"thickness", m_slab.thicknessMm}};
}

void MprPanel::slabFromJson(const QJsonObject& json) {
    static const char* const modes[4] = {"off", "mip", "minip", "mean"};
    Mpr::Slab slab;
    for (int i = 0; i < 4; ++i)
        if (json.value("mode").toString() == QLatin1String(modes[i])) slab.mode = Mpr::SlabMode(i);
    const double thickness = json.value("thickness").toDouble(slab.thicknessMm);
    if (std::isfinite(thickness)) slab.thicknessMm = thickness;
    setSlab(slab);
}

void MprPanel::volumeChanged() {
    const auto& volume = m_doc->volume();
    m_presets->clear();
    if (!volume) return;
    const auto& d = volume->dimensions();
    m_cursor = {d[0] / 2, d[1] / 2, d[2] / 2};
    m_field = m_doc->activeField();
    fillPresets();
    emit cursorChanged();
}

// The data's window presets (the primary field's, as DICOM gives them) and the full range.
void MprPanel::fillPresets() {
    const auto& volume = m_doc->volume();
    m_presets->clear();
    if (m_field == 0)
        for (const auto& w : volume->windows) m_presets->addItem(tr("%1 (C %2, W %3)").arg(w.name).arg(w.centre).arg(w.width));
    m_presets->addItem(tr("Full range"));
    const auto [c, w] = Mpr::defaultWindow(*volume, m_field);
    setWindow(c, w);
}

void MprPanel::updateLabel() { m_label->setText(tr("Centre %1, width %2").arg(m_centre, 0, 'g', 5).arg(m_width, 0, 'g', 5)); }

SliceView::SliceView(Document* document, MprPanel* panel, Mpr::Plane plane, QWidget* parent)
    : QWidget(parent), m_doc(document), m_panel(panel), m_plane(plane) {
    setObjectName(QStringLiteral("mpr") + Mpr::name(plane));
    setMinimumSize(120, 120);
    setMouseTracking(true);
    setAttribute(Qt::WA_OpaquePaintEvent);
    connect(panel, &MprPanel::cursorChanged, this, &SliceView::refresh);
    connect(panel, &MprPanel::windowChanged, this, &SliceView::refresh);
    connect(document, &Document::viewStateChanged, this, qOverload<>(&QWidget::update));  // the crop outline
    connect(panel->interaction(), &InteractionState::labelOverlayChanged, this, qOverload<>(&QWidget::update));
    connect(panel->interaction(), &InteractionState::brushChanged, this, [this] {
        setCursor(m_panel->interaction()->brush() ? Qt::CrossCursor : Qt::ArrowCursor);
        update();
    });
}

int SliceView::slice() const {
    const auto& volume = m_doc->volume();
    return volume ? Mpr::sliceOf(*volume, m_plane, m_panel->cursor()) : 0;
}

void SliceView::refresh() {
    const auto& volume = m_doc->volume();
    m_image = volume ? Mpr::render(*volume, m_plane, slice(), m_panel->windowCentre(), m_panel->windowWidth(), m_panel->field(), m_panel->slab())
                     : QImage();
    update();
}

QRectF SliceView::imageRect() const {
    const auto& volume = m_doc->volume();
    if (!volume || m_image.isNull()) return {};
    // Physical proportions: a pixel is pixelAspect() as wide as it is tall.
    const double w = m_image.width() * Mpr::pixelAspect(*volume, m_plane), h = m_image.height();
    const double scale = std::min(width() / w, (height() - 16) / h);
    const QSizeF size(w * scale, h * scale);
    return QRectF(QPointF((width() - size.width()) / 2.0, 16 + (height() - 16 - size.height()) / 2.0), size);
}

QPointF SliceView::widgetPointOf(QPoint pixel) const {
    const QRectF r = imageRect();
    return {r.left() + (pixel.x() + 0.5) * r.width() / m_image.width(), r.top() + (pixel.y() + 0.5) * r.height() / m_image.height()};
}

QPoint SliceView::pixelAt(QPointF p) const {
    const QRectF r = imageRect();
    if (r.isEmpty()) return {};
    return {int(std::floor((p.x() - r.left()) / r.width() * m_image.width())), int(std::floor((p.y() - r.top()) / r.height() * m_image.height()))};
}

void SliceView::paintEvent(QPaintEvent*) {
    QPainter painter(this);
    painter.fillRect(rect(), QColor(10, 10, 12));
    const QColor colour = kPlaneColours[planeIndex(m_plane)];
    const auto& volume = m_doc->volume();
    painter.setPen(colour);
    QString title = volume ? tr("%1  %2 / %3").arg(Mpr::name(m_plane)).arg(slice() + 1).arg(Mpr::sliceCount(*volume, m_plane)) : Mpr::name(m_plane);
    if (volume && m_panel->slab().mode != Mpr::SlabMode::Off) {
        // A slab is not the slice: say which slices it spans.
        const auto [first, last] = Mpr::slabSlices(*volume, m_plane, slice(), m_panel->slab());
        const Mpr::SlabMode mode = m_panel->slab().mode;
        title += tr("  · %1 of %2-%3")
                     .arg(mode == Mpr::SlabMode::Maximum   ? tr("MIP")
                          : mode == Mpr::SlabMode::Minimum ? tr("MinIP")
                                                           : tr("mean"))
                     .arg(first + 1)
                     .arg(last + 1);
    }
    painter.drawText(QRect(4, 0, width() - 8, 16), Qt::AlignLeft | Qt::AlignVCenter, title);
    if (m_image.isNull()) return;
    const QRectF r = imageRect();
    painter.drawImage(r, m_image);
    // The crosshair: the other two planes through the cursor, in their colours.
    const QPointF c = widgetPointOf(Mpr::pixelOf(*volume, m_plane, m_panel->cursor()));
    for (Mpr::Plane other : kPlanes) {
        if (other == m_plane) continue;
        painter.setPen(QPen(kPlaneColours[planeIndex(other)], 1));
        const Mpr::Mapping mine = Mpr::mapping(*volume, m_plane), theirs = Mpr::mapping(*volume, other);
        if (theirs.sliceAxis == mine.xAxis)
            painter.drawLine(QPointF(c.x(), r.top()), QPointF(c.x(), r.bottom()));
        else
            painter.drawLine(QPointF(r.left(), c.y()), QPointF(r.right(), c.y()));
    }
    paintLabels(painter);
    paintCropOutline(painter);
    paintBrush(painter);
    // Orientation letters (radiological convention).
    painter.setPen(QColor(200, 200, 200));
    const QString left = m_plane == Mpr::Plane::Sagittal ? QStringLiteral("A") : QStringLiteral("R");
    const QString top = m_plane == Mpr::Plane::Axial ? QStringLiteral("A") : QStringLiteral("S");
    painter.drawText(QRectF(r.left() + 2, r.center().y() - 8, 16, 16), Qt::AlignCenter, left);
    painter.drawText(QRectF(r.center().x() - 8, r.top() + 2, 16, 16), Qt::AlignCenter, top);
}

// The 3D view's cropping box where it cuts this slice: solid on slices it holds, dotted on the
// others (the box's outline seen through them); dashed when the box is scooped out.
void SliceView::paintCropOutline(QPainter& painter) const {
    const auto& volume = m_doc->volume();
    const CropBox box = m_doc->viewState().crop.normalised();
    if (!volume || !box.enabled || box.isTrivial()) return;
    const auto range = box.voxelRange(volume->dimensions());
    const Mpr::Voxel first{range[0], range[2], range[4]}, last{range[1], range[3], range[5]};
    const QPointF a = widgetPointOf(Mpr::pixelOf(*volume, m_plane, first)), b = widgetPointOf(Mpr::pixelOf(*volume, m_plane, last));
    const QRectF image = imageRect();
    const double halfX = image.width() / m_image.width() / 2.0, halfY = image.height() / m_image.height() / 2.0;
    const QRectF outline(QPointF(std::min(a.x(), b.x()) - halfX, std::min(a.y(), b.y()) - halfY),
                         QPointF(std::max(a.x(), b.x()) + halfX, std::max(a.y(), b.y()) + halfY));
    const int axis = Mpr::mapping(*volume, m_plane).sliceAxis;
    const int here = slice();
    // slice() counts along the view's slice direction, which may run against the grid's axis.
    const int voxel = Mpr::voxelAt(*volume, m_plane, here, QPoint(0, 0))[std::size_t(axis)];
    const bool holds = voxel >= range[std::size_t(2 * axis)] && voxel <= range[std::size_t(2 * axis + 1)];
    QPen pen(QColor(255, 210, 60), holds ? 1.5 : 1.0);
    pen.setStyle(!holds ? Qt::DotLine : box.keepInside ? Qt::SolidLine : Qt::DashLine);
    painter.save();
    painter.setPen(pen);
    painter.setBrush(Qt::NoBrush);
    painter.drawRect(outline);
    painter.restore();
}

// The interaction state's label layers on this slice (a label map, painted strokes), bottom first,
// each label in its colour over the grey.
void SliceView::paintLabels(QPainter& painter) const {
    for (const auto& overlay : m_panel->interaction()->labelOverlays()) paintLabelLayer(painter, *overlay);
}

void SliceView::paintLabelLayer(QPainter& painter, const LabelOverlay& layer) const {
    const LabelOverlay* overlay = &layer;
    const auto& volume = m_doc->volume();
    if (!overlay->labels || !volume || overlay->labels->size() != volume->voxelCount()) return;
    const std::vector<std::uint8_t>& labels = *overlay->labels;
    QImage image(m_image.size(), QImage::Format_ARGB32_Premultiplied);
    image.fill(Qt::transparent);
    bool any = false;
    const int here = slice();
    std::vector<std::optional<QRgb>> colours(256);
    for (int l = 1; l < 256; ++l)
        if (const auto c = overlay->colourOf(std::uint8_t(l))) colours[std::size_t(l)] = qPremultiply(c->rgba());
    for (int y = 0; y < image.height(); ++y) {
        auto* line = reinterpret_cast<QRgb*>(image.scanLine(y));
        for (int x = 0; x < image.width(); ++x) {
            const Mpr::Voxel v = Mpr::voxelAt(*volume, m_plane, here, QPoint(x, y));
            if (const auto& c = colours[labels[volume->index(v[0], v[1], v[2])]]) {
                line[x] = *c;
                any = true;
            }
        }
    }
    if (!any) return;
    painter.save();
    painter.setOpacity(overlay->opacity);
    painter.drawImage(imageRect(), image);
    painter.restore();
}

// The brush's disc under the pointer, in millimetres on this slice's two axes.
void SliceView::paintBrush(QPainter& painter) const {
    const auto& brush = m_panel->interaction()->brush();
    const auto& volume = m_doc->volume();
    if (!brush || !m_pointer || !volume || !imageRect().contains(*m_pointer)) return;
    const Mpr::Mapping m = Mpr::mapping(*volume, m_plane);
    const QRectF r = imageRect();
    const double rx = brush->radiusMm / volume->spacing()[std::size_t(m.xAxis)] * r.width() / m_image.width();
    const double ry = brush->radiusMm / volume->spacing()[std::size_t(m.yAxis)] * r.height() / m_image.height();
    painter.save();
    painter.setPen(QPen(brush->colour, 1.5, brush->erase ? Qt::DashLine : Qt::SolidLine));
    painter.setBrush(Qt::NoBrush);
    painter.drawEllipse(*m_pointer, rx, ry);
    painter.restore();
}

bool SliceView::dabAt(QPointF at, int phase) {
    const auto& volume = m_doc->volume();
    const auto& brush = m_panel->interaction()->brush();
    if (!volume || !brush || m_image.isNull()) return false;
    const QRectF r = imageRect();
    if (!r.contains(at) && phase == int(BrushDab::Phase::Begin)) return false;
    const QPoint pixel(std::clamp(pixelAt(at).x(), 0, m_image.width() - 1), std::clamp(pixelAt(at).y(), 0, m_image.height() - 1));
    const Mpr::Voxel v = Mpr::voxelAt(*volume, m_plane, slice(), pixel);
    BrushDab dab;
    dab.centre = QVector3D(float(v[0]), float(v[1]), float(v[2]));
    dab.axis = Mpr::mapping(*volume, m_plane).sliceAxis;
    dab.brush = *brush;
    dab.phase = BrushDab::Phase(phase);
    m_panel->interaction()->paint(dab);
    return true;
}

void SliceView::probeAt(QPointF at) {
    const auto& volume = m_doc->volume();
    if (!volume || m_image.isNull() || !imageRect().contains(at)) return m_panel->interaction()->setProbe(std::nullopt);
    const Mpr::Voxel v = Mpr::voxelAt(*volume, m_plane, slice(), pixelAt(at));
    m_panel->interaction()->setProbe(
        ProbeSample{QVector3D(float(v[0]), float(v[1]), float(v[2])), volume->field(m_panel->field()).value(volume->index(v[0], v[1], v[2]))});
}

void SliceView::mousePressEvent(QMouseEvent* event) {
    const auto& volume = m_doc->volume();
    if (!volume) return;
    m_dragStart = event->position().toPoint();
    m_dragCentre = m_panel->windowCentre();
    m_dragWidth = m_panel->windowWidth();
    if (event->button() == Qt::LeftButton && m_panel->interaction()->brush()) {
        m_painting = dabAt(event->position(), int(BrushDab::Phase::Begin));
        return;
    }
    if (event->button() == Qt::LeftButton && imageRect().contains(event->position()))
        m_panel->setCursor(Mpr::voxelAt(*volume, m_plane, slice(), pixelAt(event->position())));
}

void SliceView::mouseMoveEvent(QMouseEvent* event) {
    const auto& volume = m_doc->volume();
    if (!volume) return;
    if (event->buttons() & Qt::RightButton) {
        // Window/level as on a PACS workstation: right-left changes the width, up-down the centre,
        // in steps that scale with the data's range.
        const double unit = std::max(1.0, volume->field(m_panel->field()).range().span()) / 500.0;
        const QPoint d = event->position().toPoint() - m_dragStart;
        m_panel->setWindow(m_dragCentre - d.y() * unit, std::max(1.0, m_dragWidth + d.x() * unit));
        return;
    }
    m_pointer = event->position();
    if (m_painting && (event->buttons() & Qt::LeftButton)) {
        dabAt(event->position(), int(BrushDab::Phase::Continue));
        probeAt(event->position());
        update();
        return;
    }
    if ((event->buttons() & Qt::LeftButton) && imageRect().contains(event->position()) && !m_panel->interaction()->brush())
        m_panel->setCursor(Mpr::voxelAt(*volume, m_plane, slice(), pixelAt(event->position())));
    probeAt(event->position());
    if (m_panel->interaction()->brush()) update();  // the brush outline follows the pointer
}

void SliceView::mouseReleaseEvent(QMouseEvent* event) {
    if (event->button() != Qt::LeftButton || !m_painting) return;
    m_painting = false;
    // A stroke always ends, even when the brush was put down meanwhile, so it lands as one step.
    if (!dabAt(event->position(), int(BrushDab::Phase::End))) {
        BrushDab end;
        end.phase = BrushDab::Phase::End;
        end.axis = -1;
        m_panel->interaction()->paint(end);
    }
}

void SliceView::mouseDoubleClickEvent(QMouseEvent* event) {
    const auto& volume = m_doc->volume();
    // With a brush, a quick second click is a second dab, not a clipping plane.
    if (m_panel->interaction()->brush()) return mousePressEvent(event);
    if (!volume || event->button() != Qt::LeftButton) return;
    // The clipping plane through this slice (voxel centres), removing what lies beyond it.
    const Mpr::Mapping m = Mpr::mapping(*volume, m_plane);
    const VolumeFrame frame(*volume);
    const int a = m.sliceAxis;
    const double s = volume->spacing()[std::size_t(a)];
    const float half = a == 0 ? frame.halfExtent.x() : a == 1 ? frame.halfExtent.y() : frame.halfExtent.z();
    ClippingPlane clip;
    clip.enabled = true;
    clip.normal = QVector3D(a == 0, a == 1, a == 2);
    clip.offset = float((slice() + 0.5) * s) - half;
    // Shift: another plane beside the ones there are (up to six), which becomes the active one.
    ClippingPlanes planes = m_doc->viewState().clipping;
    if ((event->modifiers() & Qt::ShiftModifier) && int(planes.planes.size()) < ClippingPlanes::kMaxPlanes) {
        planes.planes.push_back(clip);
        planes.active = int(planes.planes.size()) - 1;
        m_doc->editClippingPlanes(planes, tr("Add a clipping plane at the %1 slice").arg(Mpr::name(m_plane).toLower()));
        return;
    }
    clip.inset = planes.activePlane().inset;
    m_doc->editClippingPlane(clip, tr("Clip at the %1 slice").arg(Mpr::name(m_plane).toLower()));
}

void SliceView::wheelEvent(QWheelEvent* event) {
    const auto& volume = m_doc->volume();
    if (!volume) return;
    const int steps = event->angleDelta().y() / 120;
    if (steps == 0) return;
    if (auto brush = m_panel->interaction()->brush(); brush && (event->modifiers() & Qt::ControlModifier)) {
        // Ctrl+wheel: the brush 15 % larger or smaller a notch, from half a millimetre to 5 cm.
        brush->radiusMm = std::clamp(brush->radiusMm * std::pow(1.15, steps), 0.5, 50.0);
        m_panel->interaction()->setBrush(brush);
        event->accept();
        return;
    }
    Mpr::Voxel v = m_panel->cursor();
    v[std::size_t(Mpr::mapping(*volume, m_plane).sliceAxis)] += steps;
    m_panel->setCursor(v);
    event->accept();
}

void SliceView::leaveEvent(QEvent*) {
    m_panel->interaction()->setProbe(std::nullopt);
    m_pointer.reset();
    update();
}

}  // namespace tfd::app
