#include "ViewActions.h"

#include "RenderSettingsPanel.h"
#include "VolumeView.h"
#include "tfd/Document.h"

#include <QAction>
#include <QMenu>

namespace tfd::app {

void ViewActions::addTo(QMenu* menu, VolumeView* view, Document* doc) {
    menu->addAction(tr("&Reset Camera"), menu, [doc] { RenderSettingsPanel::resetCamera(*doc); })->setShortcut(QKeySequence(Qt::Key_Home));
    QAction* shading = menu->addAction(tr("&Shading"));
    shading->setCheckable(true);
    shading->setChecked(view->shading());
    QObject::connect(shading, &QAction::triggered, view, [view](bool on) {
        gl::RenderSettings s = view->settings();
        s.shading = on;
        view->editSettings(s, on ? tr("Shading on") : tr("Shading off"));
    });
    QAction* preIntegration = menu->addAction(tr("&Pre-integration"));
    preIntegration->setCheckable(true);
    preIntegration->setChecked(view->preIntegration());
    preIntegration->setToolTip(tr("Integrate the TF between samples: thin TF features show without rings"));
    QObject::connect(preIntegration, &QAction::triggered, view, [view](bool on) {
        gl::RenderSettings s = view->settings();
        s.preIntegration = on ? gl::PreIntegrationMode::Full : gl::PreIntegrationMode::Post;
        view->editSettings(s, on ? tr("Pre-integration on") : tr("Pre-integration off"));
    });
    QObject::connect(view, &VolumeView::settingsChanged, menu, [view, shading, preIntegration] {
        shading->setChecked(view->shading());
        preIntegration->setChecked(view->preIntegration());
    });
    QAction* mapHighQuality = menu->addAction(tr("High-Quality &Map TFs"));
    mapHighQuality->setObjectName(QStringLiteral("mapHighQualityAction"));
    mapHighQuality->setCheckable(true);
    mapHighQuality->setChecked(view->mapHighQuality());
    mapHighQuality->setToolTip(
        tr("Map TFs (looked up through per-voxel map coordinates): evaluate the TF at every voxel and "
           "shade with the opacity gradient (slower to update; the live preview keeps the fast path)"));
    QObject::connect(mapHighQuality, &QAction::toggled, view, &VolumeView::setMapHighQuality);
    QAction* clip = menu->addAction(tr("&Clipping Plane"));
    clip->setCheckable(true);
    clip->setToolTip(tr("Ctrl+drag in the view sweeps the plane"));
    QObject::connect(clip, &QAction::triggered, menu, [doc](bool on) {
        ClippingPlane c = doc->viewState().clip();
        c.enabled = on;
        doc->editClippingPlane(c, on ? tr("Enable clipping plane") : tr("Disable clipping plane"));
    });
    QObject::connect(doc, &Document::viewStateChanged, clip, [doc, clip] { clip->setChecked(doc->viewState().clip().enabled); });
    QAction* crop = menu->addAction(tr("Crop &Box"));
    crop->setObjectName(QStringLiteral("cropBoxAction"));
    crop->setCheckable(true);
    crop->setToolTip(tr("Show part of the volume: drag the box's handles in the view, or set its faces in the Rendering dock"));
    QObject::connect(crop, &QAction::triggered, menu, [doc](bool on) {
        CropBox c = doc->viewState().crop;
        c.enabled = on;
        doc->editCropBox(c, on ? tr("Show the crop box") : tr("Hide the crop box"));
    });
    QObject::connect(doc, &Document::viewStateChanged, crop, [doc, crop] { crop->setChecked(doc->viewState().crop.enabled); });
    QMenu* views = menu->addMenu(tr("Standard &Views"));
    const std::pair<StandardView, QString> named[] = {{StandardView::Anterior, tr("&Anterior")}, {StandardView::Posterior, tr("&Posterior")},
                                                      {StandardView::Left, tr("&Left")},         {StandardView::Right, tr("&Right")},
                                                      {StandardView::Superior, tr("&Superior")}, {StandardView::Inferior, tr("&Inferior")}};
    int key = 1;
    for (const auto& [standard, name] : named) {
        QAction* action = views->addAction(name, menu, [doc, v = standard] { RenderSettingsPanel::lookFrom(*doc, v); });
        action->setShortcut(QKeySequence(Qt::CTRL | Qt::ALT | Qt::Key(Qt::Key_0 + key++)));
    }
    QAction* perspective = menu->addAction(tr("P&erspective Projection"));
    perspective->setObjectName(QStringLiteral("perspectiveAction"));
    perspective->setCheckable(true);
    perspective->setChecked(doc->viewState().camera.perspective);
    QObject::connect(perspective, &QAction::toggled, menu, [doc](bool on) {
        Camera c = doc->viewState().camera;
        if (c.perspective == on) return;
        c.perspective = on;
        doc->setCamera(c);
    });
    QObject::connect(doc, &Document::viewStateChanged, perspective,
                     [doc, perspective] { perspective->setChecked(doc->viewState().camera.perspective); });
}

}  // namespace tfd::app
