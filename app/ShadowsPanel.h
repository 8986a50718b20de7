#pragma once
// The Rendering dock's "Occlusion and shadows" group: ambient occlusion and the key light's
// shadows (core/render Illumination.h), each on or off with a strength. Slider drags are one
// undo step each (the view merges edits with the same text).

#include <QGroupBox>

class QCheckBox;
class QLabel;
class QSlider;

namespace tfd::app {

class VolumeView;

class ShadowsPanel : public QGroupBox {
    Q_OBJECT
public:
    explicit ShadowsPanel(VolumeView* view, QWidget* parent = nullptr);

private:
    void showTerms();   // from the view into the controls
    void applyTerms();  // from the controls into the view

    VolumeView* m_view;
    bool m_updating = false;
    QCheckBox *m_occlusion, *m_shadows;
    QSlider *m_occlusionStrength, *m_shadowStrength;
    QLabel* m_hint;
};

}  // namespace tfd::app
