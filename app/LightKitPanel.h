#pragma once
// The Rendering dock's "Lights" group: the light kit of 3D Slicer's Lights module (key, fill,
// back and head lights, each on or off with azimuth, elevation, intensity and warmth), whether
// the kit follows the camera or stays fixed to the volume, and the presets Default, Studio and
// Flat. It edits the 3D view's lighting; the Shading group keeps the material's coefficients.

#include "tfd/RenderSupport.h"

#include <QGroupBox>

#include <array>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;

namespace tfd::app {

class VolumeView;

class LightKitPanel : public QGroupBox {
    Q_OBJECT
public:
    explicit LightKitPanel(VolumeView* view, QWidget* parent = nullptr);

private:
    void showLights();   // from the view into the controls
    void applyLights();  // from the controls into the view
    void applyPreset();

    struct Row {
        QCheckBox* on = nullptr;
        QDoubleSpinBox *azimuth = nullptr, *elevation = nullptr, *intensity = nullptr, *warmth = nullptr;
    };
    VolumeView* m_view;
    bool m_updating = false;
    QComboBox* m_preset;
    QCheckBox* m_followsCamera;
    std::array<Row, 4> m_rows;  // by LightRole
};

}  // namespace tfd::app
