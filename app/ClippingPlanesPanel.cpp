#include "ClippingPlanesPanel.h"

#include "tfd/CpuRenderer.h"  // VolumeFrame
#include "tfd/Document.h"

#include <QButtonGroup>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QLabel>
#include <QPushButton>
#include <QRadioButton>
#include <QVBoxLayout>

namespace tfd::app {

ClippingPlanesPanel::ClippingPlanesPanel(Document* document, QWidget* parent) : QGroupBox(tr("Clipping planes"), parent), m_doc(document) {
    setObjectName(QStringLiteral("clippingPlanesPanel"));
    auto* layout = new QVBoxLayout(this);
    m_rows = new QGridLayout;
    layout->addLayout(m_rows);
    m_activeGroup = new QButtonGroup(this);
    auto* form = new QFormLayout;
    m_offset = new QDoubleSpinBox(this);
    m_offset->setObjectName(QStringLiteral("clipOffset"));
    m_offset->setDecimals(1);
    m_offset->setSuffix(tr(" mm"));
    m_offset->setKeyboardTracking(false);
    m_offset->setToolTip(tr("The active plane's distance from the volume's centre along its normal (Ctrl+drag in the 3D view sweeps it)"));
    form->addRow(tr("Active plane at:"), m_offset);
    m_combination = new QComboBox(this);
    m_combination->setObjectName(QStringLiteral("clipCombination"));
    m_combination->addItem(tr("Remove what any plane removes"), int(ClippingPlanes::Combination::AnyRemoves));
    m_combination->addItem(tr("Remove only what all planes remove (a wedge)"), int(ClippingPlanes::Combination::AllRemove));
    m_combination->setToolTip(tr("Several planes: keep what every plane keeps, or cut out only the part every plane removes"));
    form->addRow(tr("Planes:"), m_combination);
    layout->addLayout(form);
    m_add = new QPushButton(tr("Add Plane"), this);
    m_add->setObjectName(QStringLiteral("clipAdd"));
    m_add->setToolTip(tr("A plane through the centre facing you, its near half removed (or Shift+double-click in a slice view)"));
    layout->addWidget(m_add);

    connect(m_add, &QPushButton::clicked, this, [this] { addPlaneFacingTheViewer(*m_doc); });
    connect(m_offset, qOverload<double>(&QDoubleSpinBox::valueChanged), this, [this](double mm) {
        if (m_updating) return;
        ClippingPlanes planes = m_doc->viewState().clipping;
        planes.activePlane().offset = float(mm);
        edit(planes, tr("Move clipping plane"));
    });
    connect(m_combination, qOverload<int>(&QComboBox::currentIndexChanged), this, [this] {
        if (m_updating) return;
        ClippingPlanes planes = m_doc->viewState().clipping;
        planes.combination = ClippingPlanes::Combination(m_combination->currentData().toInt());
        edit(planes, planes.combination == ClippingPlanes::Combination::AllRemove ? tr("Clip only what all planes remove")
                                                                                  : tr("Clip what any plane removes"));
    });
    connect(m_doc, &Document::viewStateChanged, this, &ClippingPlanesPanel::showPlanes);
    connect(m_doc, &Document::volumeChanged, this, &ClippingPlanesPanel::showPlanes);
    showPlanes();
}

void ClippingPlanesPanel::addPlaneFacingTheViewer(Document& document) {
    ClippingPlanes planes = document.viewState().clipping;
    if (int(planes.planes.size()) >= ClippingPlanes::kMaxPlanes) return;
    ClippingPlane plane;
    plane.enabled = true;
    // Towards the eye, in the volume's frame: the view's z axis.
    plane.normal = document.viewState().camera.rotationMatrix().inverted().mapVector(QVector3D(0, 0, 1)).normalized();
    // A first plane that is off is used rather than kept beside the new one.
    if (planes.planes.size() == 1 && !planes.planes[0].enabled)
        planes.planes[0] = plane;
    else
        planes.planes.push_back(plane);
    planes.active = int(planes.planes.size()) - 1;
    document.editClippingPlanes(planes, tr("Add a clipping plane"));
}

void ClippingPlanesPanel::edit(const ClippingPlanes& planes, const QString& text) { m_doc->editClippingPlanes(planes, text); }

void ClippingPlanesPanel::rebuildRows(int count) {
    for (QWidget* w : m_rowWidgets) delete w;
    m_rowWidgets.clear();
    for (int i = 0; i < count; ++i) {
        const QString n = QString::number(i + 1);
        auto* active = new QRadioButton(tr("Plane %1").arg(n), this);
        active->setObjectName(QStringLiteral("clipActive") + n);
        active->setToolTip(tr("Make plane %1 the active one").arg(n));
        m_activeGroup->addButton(active, i);
        auto* on = new QCheckBox(tr("on"), this);
        on->setObjectName(QStringLiteral("clipOn") + n);
        auto* inset = new QCheckBox(tr("inset"), this);
        inset->setObjectName(QStringLiteral("clipInset") + n);
        inset->setToolTip(tr("Show the plane's slice over the 3D view"));
        auto* flip = new QPushButton(tr("Flip"), this);
        flip->setObjectName(QStringLiteral("clipFlip") + n);
        flip->setToolTip(tr("Remove the other side"));
        auto* remove = new QPushButton(tr("Remove"), this);
        remove->setObjectName(QStringLiteral("clipRemove") + n);
        int column = 0;
        for (QWidget* w : std::initializer_list<QWidget*>{active, on, inset, flip, remove}) {
            m_rows->addWidget(w, i, column++);
            m_rowWidgets.push_back(w);
        }
        connect(active, &QRadioButton::toggled, this, [this, i](bool checked) {
            if (m_updating || !checked) return;
            ClippingPlanes planes = m_doc->viewState().clipping;
            planes.active = i;
            edit(planes, tr("Make plane %1 active").arg(i + 1));
        });
        connect(on, &QCheckBox::toggled, this, [this, i](bool checked) {
            if (m_updating) return;
            ClippingPlanes planes = m_doc->viewState().clipping;
            planes.planes[std::size_t(i)].enabled = checked;
            edit(planes, checked ? tr("Enable clipping plane %1").arg(i + 1) : tr("Disable clipping plane %1").arg(i + 1));
        });
        connect(inset, &QCheckBox::toggled, this, [this, i](bool checked) {
            if (m_updating) return;
            ClippingPlanes planes = m_doc->viewState().clipping;
            planes.planes[std::size_t(i)].inset = checked;
            edit(planes, checked ? tr("Show plane %1's slice").arg(i + 1) : tr("Hide plane %1's slice").arg(i + 1));
        });
        connect(flip, &QPushButton::clicked, this, [this, i] {
            ClippingPlanes planes = m_doc->viewState().clipping;
            planes.planes[std::size_t(i)] = planes.planes[std::size_t(i)].flipped();
            edit(planes, tr("Flip clipping plane %1").arg(i + 1));
        });
        connect(remove, &QPushButton::clicked, this, [this, i] {
            ClippingPlanes planes = m_doc->viewState().clipping;
            if (planes.planes.size() <= 1) {
                planes.planes[0] = ClippingPlane{};  // the last one goes off rather than away
            } else {
                planes.planes.erase(planes.planes.begin() + i);
                if (planes.active >= i && planes.active > 0) --planes.active;
            }
            edit(planes, tr("Remove clipping plane %1").arg(i + 1));
        });
    }
    m_rowCount = count;
}

void ClippingPlanesPanel::showPlanes() {
    m_updating = true;
    const ClippingPlanes& planes = m_doc->viewState().clipping;
    const int count = int(planes.planes.size());
    if (count != m_rowCount) rebuildRows(count);
    for (int i = 0; i < count; ++i) {
        const ClippingPlane& p = planes.planes[std::size_t(i)];
        const QString n = QString::number(i + 1);
        findChild<QRadioButton*>(QStringLiteral("clipActive") + n)->setChecked(i == planes.active);
        findChild<QCheckBox*>(QStringLiteral("clipOn") + n)->setChecked(p.enabled);
        auto* inset = findChild<QCheckBox*>(QStringLiteral("clipInset") + n);
        inset->setChecked(p.inset);
        inset->setEnabled(p.enabled);
        findChild<QPushButton*>(QStringLiteral("clipFlip") + n)->setEnabled(p.enabled);
        findChild<QRadioButton*>(QStringLiteral("clipActive") + n)
            ->setToolTip(tr("Normal (%1, %2, %3), %4 mm from the centre")
                             .arg(double(p.normal.x()), 0, 'f', 2)
                             .arg(double(p.normal.y()), 0, 'f', 2)
                             .arg(double(p.normal.z()), 0, 'f', 2)
                             .arg(double(p.offset), 0, 'f', 1));
    }
    const float radius = m_doc->volume() ? VolumeFrame(*m_doc->volume()).radius : 1000.f;
    m_offset->setRange(-double(radius), double(radius));
    m_offset->setValue(double(planes.activePlane().offset));
    m_offset->setEnabled(m_doc->volume() && planes.activePlane().enabled);
    m_combination->setCurrentIndex(planes.combination == ClippingPlanes::Combination::AllRemove ? 1 : 0);
    m_combination->setEnabled(planes.enabledCount() > 1);
    m_add->setEnabled(m_doc->volume() && count < ClippingPlanes::kMaxPlanes);
    m_updating = false;
}

}  // namespace tfd::app
