#include "LightKitPanel.h"

#include "VolumeView.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QLabel>

namespace tfd::app {

namespace {

QDoubleSpinBox* spin(double lo, double hi, double step, int decimals, const QString& name, QWidget* parent) {
    auto* s = new QDoubleSpinBox(parent);
    s->setRange(lo, hi);
    s->setSingleStep(step);
    s->setDecimals(decimals);
    s->setObjectName(name);
    s->setKeyboardTracking(false);
    return s;
}

constexpr int kCustom = -1;

}  // namespace

LightKitPanel::LightKitPanel(VolumeView* view, QWidget* parent) : QGroupBox(tr("Lights"), parent), m_view(view) {
    setObjectName(QStringLiteral("lightKitPanel"));
    auto* grid = new QGridLayout(this);
    m_preset = new QComboBox(this);
    m_preset->setObjectName(QStringLiteral("lightPreset"));
    m_preset->addItem(tr("Default (head light)"), int(LightPreset::Default));
    m_preset->addItem(tr("Studio (key, fill, back, head)"), int(LightPreset::Studio));
    m_preset->addItem(tr("Flat (even, matte)"), int(LightPreset::Flat));
    m_preset->addItem(tr("Custom"), kCustom);
    grid->addWidget(new QLabel(tr("Preset:"), this), 0, 0);
    grid->addWidget(m_preset, 0, 1, 1, 4);
    m_followsCamera = new QCheckBox(tr("Lights follow the camera"), this);
    m_followsCamera->setObjectName(QStringLiteral("lightsFollowCamera"));
    m_followsCamera->setToolTip(
        tr("On: key, fill and back lights turn with the view. Off: they stay fixed to the volume, which shows its other sides "
           "in shadow as it turns (the head light is always at the eye)"));
    grid->addWidget(m_followsCamera, 1, 0, 1, 5);
    const QString headers[4] = {tr("azimuth"), tr("elevation"), tr("intensity"), tr("warmth")};
    for (int c = 0; c < 4; ++c) grid->addWidget(new QLabel(headers[c], this), 2, 1 + c, Qt::AlignCenter);
    const QString names[4] = {tr("Key"), tr("Fill"), tr("Back"), tr("Head")};
    static const char* const ids[4] = {"Key", "Fill", "Back", "Head"};
    for (int i = 0; i < 4; ++i) {
        Row& row = m_rows[std::size_t(i)];
        const QString id = QLatin1String(ids[i]);
        row.on = new QCheckBox(names[i], this);
        row.on->setObjectName(QStringLiteral("light%1On").arg(id));
        row.azimuth = spin(-180, 180, 5, 0, QStringLiteral("light%1Azimuth").arg(id), this);
        row.elevation = spin(-90, 90, 5, 0, QStringLiteral("light%1Elevation").arg(id), this);
        row.intensity = spin(0, 2, 0.05, 2, QStringLiteral("light%1Intensity").arg(id), this);
        row.warmth = spin(0, 1, 0.05, 2, QStringLiteral("light%1Warmth").arg(id), this);
        row.warmth->setToolTip(tr("0: cool (blue-white), 0.5: white, 1: warm (yellow-white)"));
        grid->addWidget(row.on, 3 + i, 0);
        int column = 1;
        for (QDoubleSpinBox* s : {row.azimuth, row.elevation, row.intensity, row.warmth}) {
            grid->addWidget(s, 3 + i, column++);
            connect(s, qOverload<double>(&QDoubleSpinBox::valueChanged), this, &LightKitPanel::applyLights);
        }
        connect(row.on, &QCheckBox::toggled, this, &LightKitPanel::applyLights);
    }
    connect(m_followsCamera, &QCheckBox::toggled, this, &LightKitPanel::applyLights);
    connect(m_preset, qOverload<int>(&QComboBox::currentIndexChanged), this, &LightKitPanel::applyPreset);
    connect(m_view, &VolumeView::settingsChanged, this, &LightKitPanel::showLights);
    showLights();
}

void LightKitPanel::showLights() {
    m_updating = true;
    const Lighting& l = m_view->settings().lighting;
    const auto preset = l.matchingPreset();
    m_preset->setCurrentIndex(m_preset->findData(preset ? int(*preset) : kCustom));
    m_followsCamera->setChecked(l.followsCamera);
    for (int i = 0; i < 4; ++i) {
        const Light& light = l.lights[std::size_t(i)];
        Row& row = m_rows[std::size_t(i)];
        row.on->setChecked(light.enabled);
        row.azimuth->setValue(double(light.azimuth));
        row.elevation->setValue(double(light.elevation));
        row.intensity->setValue(double(light.intensity));
        row.warmth->setValue(double(light.warmth));
        const bool directional = LightRole(i) != LightRole::Head;  // the head light is at the eye
        row.azimuth->setEnabled(light.enabled && directional);
        row.elevation->setEnabled(light.enabled && directional);
        row.intensity->setEnabled(light.enabled);
        row.warmth->setEnabled(light.enabled);
    }
    // Lights only matter to shaded frames.
    setEnabled(m_view->settings().shading && m_view->settings().blend == BlendMode::Composite);
    m_updating = false;
}

void LightKitPanel::applyLights() {
    if (m_updating) return;
    gl::RenderSettings s = m_view->settings();
    s.lighting.followsCamera = m_followsCamera->isChecked();
    for (int i = 0; i < 4; ++i) {
        const Row& row = m_rows[std::size_t(i)];
        Light& light = s.lighting.lights[std::size_t(i)];
        light.enabled = row.on->isChecked();
        light.azimuth = float(row.azimuth->value());
        light.elevation = float(row.elevation->value());
        light.intensity = float(row.intensity->value());
        light.warmth = float(row.warmth->value());
    }
    m_view->editSettings(s, tr("Change the lights"));
}

void LightKitPanel::applyPreset() {
    if (m_updating) return;
    const int choice = m_preset->currentData().toInt();
    if (choice == kCustom) return;  // "Custom" is what the controls say
    gl::RenderSettings s = m_view->settings();
    const float shininess = s.lighting.shininess;
    const bool follows = s.lighting.followsCamera;
    const IlluminationTerms terms = s.lighting.illumination;  // the Shadows group's, not the kit's
    s.lighting = Lighting::preset(LightPreset(choice));
    s.lighting.shininess = shininess;
    s.lighting.followsCamera = follows;
    s.lighting.illumination = terms;
    m_view->editSettings(s, tr("Light preset: %1").arg(m_preset->currentText()));
}

}  // namespace tfd::app
