#include "RenderSettingsPanel.h"

#include "ClippingPlanesPanel.h"
#include "CropBoxPanel.h"
#include "LightKitPanel.h"
#include "ShadowsPanel.h"
#include "VolumeView.h"

#include "tfd/CpuRenderer.h"
#include "tfd/Document.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

#include <cmath>

namespace tfd::app {

namespace {

QDoubleSpinBox* coefficient(double max, double step, int decimals, QWidget* parent) {
    auto* spin = new QDoubleSpinBox(parent);
    spin->setRange(0.0, max);
    spin->setSingleStep(step);
    spin->setDecimals(decimals);
    return spin;
}

}  // namespace

RenderSettingsPanel::RenderSettingsPanel(VolumeView* view, Document* document, QWidget* parent) : QWidget(parent), m_view(view), m_doc(document) {
    setObjectName(QStringLiteral("renderSettings"));
    auto* layout = new QVBoxLayout(this);

    auto* quality = new QGroupBox(tr("Rendering"), this);
    auto* form = new QFormLayout(quality);
    m_backend = new QComboBox(quality);
    m_backend->setObjectName(QStringLiteral("backend"));
    m_backend->addItem(tr("Ray casting (faster)"), int(gl::Backend::RayCast));
    m_backend->addItem(tr("View-aligned slices"), int(gl::Backend::Slicer));
    m_backend->setToolTip(
        tr("Ray casting stops at opaque material and skips empty blocks; the slicer is the source "
           "system's 3D-texture method"));
    form->addRow(tr("Back-end:"), m_backend);
    m_blend = new QComboBox(quality);
    m_blend->setObjectName(QStringLiteral("blendMode"));
    m_blend->addItem(tr("Composite (volume rendering)"), int(BlendMode::Composite));
    m_blend->addItem(tr("Maximum intensity (MIP)"), int(BlendMode::Maximum));
    m_blend->addItem(tr("Minimum intensity (MinIP)"), int(BlendMode::Minimum));
    m_blend->addItem(tr("Average intensity"), int(BlendMode::Average));
    m_blend->setToolTip(
        tr("MIP, MinIP and average project one value per ray (the highest, the lowest or the mean) and show the TF's colour "
           "and opacity for it: CT angiography, lung, bone. They apply to 1D TFs and are drawn by ray casting, unshaded; "
           "other TF kinds are composited"));
    form->addRow(tr("Projection:"), m_blend);
    m_step = coefficient(8.0, 0.05, 2, quality);
    m_step->setObjectName(QStringLiteral("sampleDistance"));
    m_step->setMinimum(0.05);
    m_step->setSuffix(tr(" voxel"));
    m_step->setToolTip(tr("Distance between samples (or slices); while you rotate, the view takes four times this"));
    form->addRow(tr("Sample distance:"), m_step);
    m_samples = new QLabel(quality);
    m_samples->setObjectName(QStringLiteral("sampleCount"));
    form->addRow(QString(), m_samples);
    m_preIntegration = new QComboBox(quality);
    m_preIntegration->setObjectName(QStringLiteral("preIntegration"));
    m_preIntegration->addItem(tr("Full pre-integration"), int(gl::PreIntegrationMode::Full));
    m_preIntegration->addItem(tr("Simplified pre-integration"), int(gl::PreIntegrationMode::Simplified));
    m_preIntegration->addItem(tr("Post-classification"), int(gl::PreIntegrationMode::Post));
    m_preIntegration->setToolTip(
        tr("Pre-integration integrates the TF between samples, so thin features show at few "
           "samples; full pre-integration also attenuates inside each slab"));
    form->addRow(tr("Classification:"), m_preIntegration);
    m_skipping = new QCheckBox(tr("Skip empty space"), quality);
    m_skipping->setObjectName(QStringLiteral("skipping"));
    m_jitter = new QCheckBox(tr("Jitter ray starts"), quality);
    m_jitter->setObjectName(QStringLiteral("jitter"));
    m_jitter->setToolTip(tr("Turns wood-grain rings at large sample distances into fine noise"));
    form->addRow(m_skipping);
    form->addRow(m_jitter);
    layout->addWidget(quality);

    auto* lighting = new QGroupBox(tr("Shading"), this);
    auto* lform = new QFormLayout(lighting);
    m_shading = new QCheckBox(tr("Blinn-Phong shading"), lighting);
    m_shading->setObjectName(QStringLiteral("shadingEnabled"));
    lform->addRow(m_shading);
    m_ambient = coefficient(1.0, 0.05, 2, lighting);
    m_ambient->setObjectName(QStringLiteral("ambient"));
    m_diffuse = coefficient(1.0, 0.05, 2, lighting);
    m_diffuse->setObjectName(QStringLiteral("diffuse"));
    m_specular = coefficient(1.0, 0.05, 2, lighting);
    m_specular->setObjectName(QStringLiteral("specular"));
    m_shininess = coefficient(512.0, 4.0, 0, lighting);
    m_shininess->setObjectName(QStringLiteral("shininess"));
    m_shininess->setMinimum(1.0);
    lform->addRow(tr("Ambient:"), m_ambient);
    lform->addRow(tr("Diffuse:"), m_diffuse);
    lform->addRow(tr("Specular:"), m_specular);
    lform->addRow(tr("Shininess:"), m_shininess);
    layout->addWidget(lighting);
    layout->addWidget(new LightKitPanel(m_view, this));
    layout->addWidget(new ShadowsPanel(m_view, this));

    m_cropPanel = new CropBoxPanel(m_doc, this);
    layout->addWidget(m_cropPanel);
    layout->addWidget(new ClippingPlanesPanel(m_doc, this));

    auto* camera = new QGroupBox(tr("Camera"), this);
    auto* grid = new QGridLayout(camera);
    m_perspective = new QCheckBox(tr("Perspective projection"), camera);
    m_perspective->setObjectName(QStringLiteral("perspective"));
    grid->addWidget(m_perspective, 0, 0, 1, 3);
    const std::pair<StandardView, QString> views[] = {{StandardView::Anterior, tr("Anterior")}, {StandardView::Posterior, tr("Posterior")},
                                                      {StandardView::Left, tr("Left")},         {StandardView::Right, tr("Right")},
                                                      {StandardView::Superior, tr("Superior")}, {StandardView::Inferior, tr("Inferior")}};
    int i = 0;
    for (const auto& [standard, name] : views) {
        auto* button = new QPushButton(name, camera);
        button->setObjectName(QStringLiteral("view%1").arg(int(standard)));
        button->setToolTip(tr("Look at the patient from the %1 side (patient LPS where the volume knows it)").arg(name.toLower()));
        connect(button, &QPushButton::clicked, this, [this, v = standard] { lookFrom(*m_doc, v); });
        grid->addWidget(button, 1 + i / 3, i % 3);
        ++i;
    }
    auto* reset = new QPushButton(tr("Reset"), camera);
    reset->setObjectName(QStringLiteral("resetCamera"));
    connect(reset, &QPushButton::clicked, this, [this] { resetCamera(*m_doc); });
    grid->addWidget(reset, 3, 0, 1, 3);
    layout->addWidget(camera);
    layout->addStretch(1);

    for (QComboBox* combo : {m_backend, m_blend, m_preIntegration})
        connect(combo, qOverload<int>(&QComboBox::currentIndexChanged), this, &RenderSettingsPanel::applySettings);
    for (QDoubleSpinBox* spin : {m_step, m_ambient, m_diffuse, m_specular, m_shininess})
        connect(spin, qOverload<double>(&QDoubleSpinBox::valueChanged), this, &RenderSettingsPanel::applySettings);
    for (QCheckBox* box : {m_shading, m_skipping, m_jitter}) connect(box, &QCheckBox::toggled, this, &RenderSettingsPanel::applySettings);
    connect(m_perspective, &QCheckBox::toggled, this, [this](bool on) {
        if (m_updating) return;
        Camera c = m_doc->viewState().camera;
        c.perspective = on;
        m_doc->setCamera(c);
    });
    connect(m_view, &VolumeView::settingsChanged, this, &RenderSettingsPanel::showSettings);
    connect(m_doc, &Document::viewStateChanged, this, &RenderSettingsPanel::showSettings);
    connect(m_doc, &Document::volumeChanged, this, &RenderSettingsPanel::showSettings);
    showSettings();
}

void RenderSettingsPanel::lookFrom(Document& document, StandardView view) {
    if (!document.volume()) return;
    Camera c = document.viewState().camera;
    c.setStandardView(view, document.volume()->direction());
    c.pan = QVector2D(0, 0);
    document.setCamera(c);
}

void RenderSettingsPanel::resetCamera(Document& document) {
    Camera c = document.volume() ? Camera::home(document.volume()->direction()) : Camera{};
    c.perspective = document.viewState().camera.perspective;
    document.setCamera(c);
}

void RenderSettingsPanel::showSettings() {
    m_updating = true;
    const gl::RenderSettings& s = m_view->settings();
    m_backend->setCurrentIndex(m_backend->findData(int(s.backend)));
    m_preIntegration->setCurrentIndex(m_preIntegration->findData(int(s.preIntegration)));
    m_blend->setCurrentIndex(m_blend->findData(int(s.blend)));
    // A projection has one value per ray: no classification between samples, no shading.
    const bool composite = s.blend == BlendMode::Composite;
    m_preIntegration->setEnabled(composite);
    m_step->setValue(double(s.stepVoxels));
    m_skipping->setChecked(s.emptySpaceSkipping);
    m_skipping->setEnabled(s.backend == gl::Backend::RayCast && composite);
    m_jitter->setChecked(s.jitter);
    m_jitter->setEnabled(s.backend == gl::Backend::RayCast);
    m_shading->setChecked(s.shading);
    m_shading->setEnabled(composite);
    m_ambient->setValue(double(s.lighting.ambient));
    m_diffuse->setValue(double(s.lighting.diffuse));
    m_specular->setValue(double(s.lighting.specular));
    m_shininess->setValue(double(s.lighting.shininess));
    for (QWidget* w : std::initializer_list<QWidget*>{m_ambient, m_diffuse, m_specular, m_shininess}) w->setEnabled(s.shading && composite);
    m_perspective->setChecked(m_doc->viewState().camera.perspective);
    if (const auto& volume = m_doc->volume()) {
        // Samples along the longest ray, the diagonal: what the step costs.
        const VolumeFrame frame(*volume);
        const int samples = int(std::ceil(2.f * frame.radius / (s.stepVoxels * frame.minSpacing)));
        m_samples->setText(s.backend == gl::Backend::Slicer ? tr("up to %1 slices").arg(samples) : tr("up to %1 samples a ray").arg(samples));
    } else {
        m_samples->clear();
    }
    m_updating = false;
}

void RenderSettingsPanel::applySettings() {
    if (m_updating) return;
    gl::RenderSettings s = m_view->settings();
    s.backend = gl::Backend(m_backend->currentData().toInt());
    s.preIntegration = gl::PreIntegrationMode(m_preIntegration->currentData().toInt());
    s.blend = BlendMode(m_blend->currentData().toInt());
    s.stepVoxels = float(m_step->value());
    s.emptySpaceSkipping = m_skipping->isChecked();
    s.jitter = m_jitter->isChecked();
    s.shading = m_shading->isChecked();
    s.lighting.ambient = float(m_ambient->value());
    s.lighting.diffuse = float(m_diffuse->value());
    s.lighting.specular = float(m_specular->value());
    s.lighting.shininess = float(m_shininess->value());
    // One undo step per control (clicks on one spin box in a row merge), named as the dock names it.
    QString control;
    if (auto* box = qobject_cast<QCheckBox*>(sender())) control = box->text();
    for (auto* form : findChildren<QFormLayout*>())
        if (auto* label = qobject_cast<QLabel*>(form->labelForField(qobject_cast<QWidget*>(sender())))) control = label->text();
    control.remove(QLatin1Char(':'));
    m_view->editSettings(s, control.isEmpty() ? tr("Change the rendering") : tr("Change %1").arg(control.toLower()));
}

}  // namespace tfd::app
