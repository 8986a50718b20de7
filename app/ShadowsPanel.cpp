#include "ShadowsPanel.h"

#include "VolumeView.h"

#include <QCheckBox>
#include <QGridLayout>
#include <QLabel>
#include <QSlider>

#include <cmath>

namespace tfd::app {

namespace {

QSlider* strengthSlider(const QString& name, QWidget* parent) {
    auto* s = new QSlider(Qt::Horizontal, parent);
    s->setObjectName(name);
    s->setRange(0, 100);
    s->setPageStep(10);
    return s;
}

}  // namespace

ShadowsPanel::ShadowsPanel(VolumeView* view, QWidget* parent) : QGroupBox(tr("Occlusion and shadows"), parent), m_view(view) {
    setObjectName(QStringLiteral("shadowsPanel"));
    auto* grid = new QGridLayout(this);
    m_occlusion = new QCheckBox(tr("Ambient occlusion"), this);
    m_occlusion->setObjectName(QStringLiteral("occlusionEnabled"));
    m_occlusion->setToolTip(tr("Darkens pockets, folds and crevices by how much of their neighbourhood the visible tissue fills"));
    m_occlusionStrength = strengthSlider(QStringLiteral("occlusionStrength"), this);
    m_shadows = new QCheckBox(tr("Shadows from the key light"), this);
    m_shadows->setObjectName(QStringLiteral("shadowsEnabled"));
    m_shadows->setToolTip(tr("Soft shadows the visible tissue casts in the key light (Lights: Key)"));
    m_shadowStrength = strengthSlider(QStringLiteral("shadowStrength"), this);
    m_hint = new QLabel(tr("The key light is off: shadows come from it (turn it on in Lights, or choose the Studio preset)."), this);
    m_hint->setObjectName(QStringLiteral("shadowsHint"));
    m_hint->setWordWrap(true);
    grid->addWidget(m_occlusion, 0, 0);
    grid->addWidget(m_occlusionStrength, 0, 1);
    grid->addWidget(m_shadows, 1, 0);
    grid->addWidget(m_shadowStrength, 1, 1);
    grid->addWidget(m_hint, 2, 0, 1, 2);
    for (QCheckBox* box : {m_occlusion, m_shadows}) connect(box, &QCheckBox::toggled, this, &ShadowsPanel::applyTerms);
    for (QSlider* slider : {m_occlusionStrength, m_shadowStrength}) connect(slider, &QSlider::valueChanged, this, &ShadowsPanel::applyTerms);
    connect(m_view, &VolumeView::settingsChanged, this, &ShadowsPanel::showTerms);
    showTerms();
}

void ShadowsPanel::showTerms() {
    m_updating = true;
    const gl::RenderSettings& s = m_view->settings();
    const IlluminationTerms& t = s.lighting.illumination;
    m_occlusion->setChecked(t.occlusion);
    m_shadows->setChecked(t.shadows);
    m_occlusionStrength->setValue(int(std::lround(t.occlusionStrength * 100.f)));
    m_shadowStrength->setValue(int(std::lround(t.shadowStrength * 100.f)));
    m_occlusionStrength->setEnabled(t.occlusion);
    m_shadowStrength->setEnabled(t.shadows);
    const Light& key = s.lighting.light(LightRole::Key);
    m_hint->setVisible(t.shadows && !(key.enabled && key.intensity > 0.f));
    // Both shade: projections and unshaded frames have no use for them.
    setEnabled(s.shading && s.blend == BlendMode::Composite);
    m_updating = false;
}

void ShadowsPanel::applyTerms() {
    if (m_updating) return;
    gl::RenderSettings s = m_view->settings();
    IlluminationTerms& t = s.lighting.illumination;
    const IlluminationTerms before = t;
    t.occlusion = m_occlusion->isChecked();
    t.shadows = m_shadows->isChecked();
    t.occlusionStrength = float(m_occlusionStrength->value()) / 100.f;
    t.shadowStrength = float(m_shadowStrength->value()) / 100.f;
    if (t == before) return;
    const bool occlusionEdit = t.occlusion != before.occlusion || t.occlusionStrength != before.occlusionStrength;
    m_view->editSettings(s, occlusionEdit ? tr("Ambient occlusion") : tr("Shadows"));
}

}  // namespace tfd::app
