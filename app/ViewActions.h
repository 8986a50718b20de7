#pragma once
// The View menu's own actions over the 3D view and the document: reset camera, shading,
// pre-integration, high-quality map TFs, the clipping plane, the crop box, the standard views and
// perspective.
// Each follows the state it toggles, whoever changes it (the Rendering dock, undo, a session).

#include <QCoreApplication>

class QMenu;

namespace tfd {
class Document;
}

namespace tfd::app {

class VolumeView;

class ViewActions {
    Q_DECLARE_TR_FUNCTIONS(tfd::app::ViewActions)
public:
    static void addTo(QMenu* menu, VolumeView* view, Document* doc);
};

}  // namespace tfd::app
