#pragma once
// The main window's layout as one service: the 3D view in the centre with a banner above it for
// designers' messages (level 2's way back to the gallery), the default arrangement of the docks
// around the view (View > Reset Layout), and the panel focus designers ask for
// (WorkspaceServices).

#include "tfd/PluginInterface.h"

#include <QByteArray>

#include <optional>

class QFrame;
class QHBoxLayout;
class QLabel;
class QMainWindow;
class QWidget;

namespace tfd::app {

class WorkspaceLayout final : public WorkspaceServices {
public:
    // Puts `view` in the window's centre, under the (hidden) banner.
    WorkspaceLayout(QMainWindow* window, QWidget* view);

    // Once the docks exist: gives them their default sizes (the view keeps at least half the
    // width) and remembers that arrangement for resetLayout().
    void captureDefault();
    void resetLayout();
    QFrame* banner() const { return m_banner; }

    void focusPanels(const QStringList& front, const QStringList& hidden) override;
    void restoreLayout() override;
    void showBanner(const QString& message, const QList<QAction*>& actions) override;

private:
    void applyDefaultSizes();

    QMainWindow* m_window;
    QFrame* m_banner;
    QLabel* m_bannerText;
    QHBoxLayout* m_bannerButtons;
    QByteArray m_default;
    std::optional<QByteArray> m_beforeFocus;
};

}  // namespace tfd::app
