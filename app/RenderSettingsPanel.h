#pragma once
// The "Rendering" dock: the 3D view's back-end, sample distance, pre-integration, shading, the
// light kit (LightKitPanel), the cropping box (CropBoxPanel), the clipping planes (ClippingPlanesPanel), and the
// camera's projection and standard views. It edits VolumeView's settings and the
// document's camera; it keeps no state of its own.

#include "tfd/ViewState.h"

#include <QWidget>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;

namespace tfd {
class Document;
}

namespace tfd::app {

class CropBoxPanel;
class VolumeView;

class RenderSettingsPanel : public QWidget {
    Q_OBJECT
public:
    RenderSettingsPanel(VolumeView* view, Document* document, QWidget* parent = nullptr);

    // What the dock's camera buttons and the View menu do: look from a patient side (pan reset),
    // or go back to the volume's home camera; both keep the projection and zoom as they are.
    static void lookFrom(Document& document, StandardView view);
    static void resetCamera(Document& document);
    CropBoxPanel* cropPanel() const { return m_cropPanel; }

private:
    void showSettings();   // from the view into the controls
    void applySettings();  // from the controls into the view

    VolumeView* m_view;
    Document* m_doc;
    bool m_updating = false;
    QComboBox *m_backend, *m_blend, *m_preIntegration;
    QDoubleSpinBox *m_step, *m_ambient, *m_diffuse, *m_specular, *m_shininess;
    QCheckBox *m_shading, *m_skipping, *m_jitter, *m_perspective;
    QLabel* m_samples;
    CropBoxPanel* m_cropPanel;
};

}  // namespace tfd::app
